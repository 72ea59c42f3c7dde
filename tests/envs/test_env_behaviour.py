"""What the envs do: seeding, vectorising, bad input, the agent's frame, target actions,
reward terms, termination and truncation. Real play, asserted on the physics."""

from __future__ import annotations

import math

import gymnasium as gym
import numpy as np
import pytest

import mirosot_sim  # noqa: F401
from mirosot_sim.envs.mirror import pose_to_world

QUIET = {"vision_noise_mm": 0.0, "vision_noise_deg": 0.0}


def play(env, seed: int, steps: int, actions_seed: int = 0):
    rng = np.random.default_rng(actions_seed)
    obs, _ = env.reset(seed=seed)
    out = [obs]
    for _ in range(steps):
        a = rng.uniform(-1, 1, env.action_space.shape).astype(np.float32)
        obs, *_ = env.step(a)
        out.append(obs)
    return np.array(out)


@pytest.mark.parametrize("env_id", ["MiroSot/GoToBall-v0", "MiroSot/Match3v3-v0"])
def test_seeded_resets_reproduce_bit_identical_observations(env_id):
    env = gym.make(env_id)
    a = play(env, seed=7, steps=60)
    b = play(env, seed=7, steps=60)  # same env, after play
    c = play(gym.make(env_id), seed=7, steps=60)  # a fresh env
    assert np.array_equal(a, b) and np.array_equal(a, c)
    assert not np.array_equal(a, play(env, seed=8, steps=60))


@pytest.mark.parametrize("mode", ["sync", "async"])
def test_make_vec_steps_four_envs(mode):
    envs = gym.make_vec("MiroSot/Match3v3-v0", num_envs=4, vectorization_mode=mode)
    try:
        obs, _ = envs.reset(seed=0)
        assert obs.shape == (4, *envs.single_observation_space.shape)
        first = obs.copy()
        for _ in range(5):
            obs, reward, term, trunc, info = envs.step(envs.action_space.sample())
        assert reward.shape == (4,) and obs.dtype == np.float32
        assert not np.array_equal(first, obs)
        assert set(info["reward_terms"]) >= {"goal_for", "energy"}
    finally:
        envs.close()


def test_a_nan_action_names_the_robot_and_changes_nothing():
    env = gym.make("MiroSot/Match3v3-v0")
    twin = gym.make("MiroSot/Match3v3-v0")
    env.reset(seed=1)
    twin.reset(seed=1)
    bad = np.zeros(6, dtype=np.float32)
    bad[3] = np.nan  # robot 1's right wheel
    with pytest.raises(ValueError, match=r"robot blue 1 \(entries 2\.\.\.3\)"):
        env.step(bad)
    assert env.unwrapped.match.world.frame == 0
    good = np.full(6, 0.5, dtype=np.float32)
    assert np.array_equal(env.step(good)[0], twin.step(good)[0])


def test_a_wrongly_shaped_action_says_the_shape_expected():
    env = gym.make("MiroSot/Match5v5-v0")
    env.reset(seed=0)
    with pytest.raises(ValueError, match=r"shape \(10,\) \(\[left, right\] for each of 5"):
        env.step(np.zeros(8))
    target = gym.make("MiroSot/GoToBall-v0", action_type="target")
    target.reset(seed=0)
    with pytest.raises(ValueError, match=r"shape \(4,\) \(\[x, y, theta, speed\]"):
        target.step(np.zeros((1, 4)))


def test_out_of_range_actions_are_clipped():
    envs = [gym.make("MiroSot/GoToBall-v0", **QUIET) for _ in range(2)]
    for e in envs:
        e.reset(seed=3)
    for _ in range(10):
        big = envs[0].step(np.array([7.0, -3.0]))[0]
        unit = envs[1].step(np.array([1.0, -1.0]))[0]
        assert np.array_equal(big, unit)
    cmd = envs[0].unwrapped.match.world.state().commands["blue"][0]
    assert cmd.tolist() == [80.0, -80.0]  # ±1 is the wheels' top speed


def place_symmetric(match):
    """Blue robot i at p_i, yellow robot i at p_i turned 180° about the centre; ball still
    on the centre spot: a position that looks the same from either side."""
    w = match.world
    poses = [(-0.6, 0.1, 0.3), (-0.2, -0.3, 2.0), (0.25, 0.4, -1.0)]
    for i, (x, y, th) in enumerate(poses):
        w.place_robot("blue", i, x, y, th)
        w.place_robot("yellow", i, *pose_to_world(x, y, th, +1))
    w.place_ball(0.0, 0.0)


@pytest.mark.parametrize("ego", [False, True])
def test_the_mirrored_observation_of_a_symmetric_position_is_the_same_for_both_teams(ego):
    obs = {}
    for team in ("blue", "yellow"):
        env = gym.make("MiroSot/Match3v3-v0", team=team, ego=ego, **QUIET).unwrapped
        env.reset(seed=0)
        place_symmetric(env.match)
        obs[team] = env._observe()
    assert np.allclose(obs["blue"], obs["yellow"], atol=1e-6)
    assert not np.allclose(obs["blue"][4:6], 0)  # robots really are in it


def test_ends_swap_at_half_time_and_the_agents_frame_swaps_with_them():
    env = gym.make("MiroSot/Match3v3-v0", half_seconds=1.0, **QUIET)
    obs, _ = env.reset(seed=0)
    keeper_x = obs[4]  # blue robot 0's x: its own goal is always at -x in its frame
    world = env.unwrapped.match.world
    assert keeper_x < -0.8 and world.state().robots["blue"][0, 0] < 0
    events = []
    while not any(e["kind"] == "half_time" for e in events):
        obs, r, term, trunc, info = env.step(np.zeros(6, dtype=np.float32))
        events = info["events"]
    assert world.state().robots["blue"][0, 0] > 0  # blue now defends +x
    assert obs[4] < -0.8  # and still sees its goal at -x
    assert env.unwrapped.sides["blue"] == 1


@pytest.mark.parametrize("team", ["blue", "yellow"])
def test_target_actions_move_the_robot_to_the_target(team):
    env = gym.make("MiroSot/GoToBall-v0", action_type="target", team=team, **QUIET)
    env.reset(seed=2)
    u = env.unwrapped
    p = u.match.world.pitch
    target = np.array([0.4, -0.5, 0.5, -1.0], dtype=np.float32)  # stop at (0.4 L, -0.5 W)
    for _ in range(60):  # 4 s
        obs, r, term, trunc, info = env.step(target)
        if term or trunc:
            break
    x, y, th = u.match.world.state().robots[team][0, :3]
    gx, gy, gth = pose_to_world(
        0.4 * p.half_length, -0.5 * p.half_width, 0.5 * math.pi, u.sides[team]
    )
    assert math.hypot(x - gx, y - gy) < 0.05, (x, y, gx, gy)
    assert abs(math.sin(th - gth)) < math.sin(math.radians(20))


def test_a_goal_pays_its_term_and_terminates_the_shoot_drill():
    env = gym.make("MiroSot/Shoot-v0", **QUIET)
    env.reset(seed=0)
    u = env.unwrapped
    L = u.match.world.pitch.half_length
    for i in range(u.match.world.team_sizes["yellow"]):  # the keeper out of the way
        u.match.world.place_robot("yellow", i, L - 0.06, 0.5, 0.0)
    u.match.world.place_ball(L - 0.1, 0.0, vx=2.0)
    obs, reward, term, trunc, info = env.step(np.zeros(2, dtype=np.float32))
    assert term and not trunc and info["is_success"]
    assert info["reward_terms"]["goal_for"] == 10.0 and info["score"] == {"for": 1, "against": 0}
    assert [e["kind"] for e in info["events"]][:1] == ["goal"]


def test_time_truncates_an_episode_at_the_registered_length():
    env = gym.make("MiroSot/GoToBall-v0", opponents=0)
    env.reset(seed=0)
    steps, term, trunc = 0, False, False
    while not (term or trunc):
        _, _, term, trunc, info = env.step(np.zeros(2, dtype=np.float32))
        steps += 1
    assert trunc and not term and not info["is_success"]
    assert steps == env.spec.max_episode_steps == 120
    assert math.isclose(info["t"], 8.0)


def test_energy_and_approach_terms():
    env = gym.make("MiroSot/GoToBall-v0", opponents=0, **QUIET)
    env.reset(seed=0)
    u = env.unwrapped
    u.match.world.place_robot("blue", 0, -0.5, 0.0, 0.0)
    u.match.world.place_ball(0.3, 0.0)
    u.rewards.reset()
    _, reward, _, _, info = env.step(np.array([1.0, 1.0], dtype=np.float32))
    terms = info["reward_terms"]
    seconds = 4 / 60
    assert math.isclose(terms["energy"], -0.1 * seconds, rel_tol=1e-9)  # full set-points
    assert terms["hit_point"] > 0 and terms["approach"] == 0  # GoToBall pays the hit point
    assert math.isclose(reward, sum(terms.values()))


def test_contacts_and_penalties_conceded_are_charged():
    env = gym.make("MiroSot/Match3v3-v0", reward={"contacts": 1.0}, **QUIET)
    env.reset(seed=0)
    u = env.unwrapped
    w = u.match.world
    L = w.pitch.half_length
    # three blue robots in their own goal area: a penalty after crowding_seconds
    for i, y in enumerate((-0.15, 0.0, 0.15)):
        w.place_robot("blue", i, -L + 0.07, y, 0.0)
    w.place_ball(0.5, 0.5)
    got = {"penalty_conceded": 0.0, "contacts": 0.0}
    for _ in range(90):
        _, _, _, _, info = env.step(np.zeros(6, dtype=np.float32))
        for k in got:
            got[k] += info["reward_terms"][k]
        if any(e["kind"] == "penalty_kick" for e in info["events"]):
            break
    assert got["penalty_conceded"] == -0.3
    env.reset(seed=0)
    w.place_robot("blue", 1, 0.0, 0.3, 0.0)
    w.place_robot("yellow", 1, 0.2, 0.3, 0.0)
    w.place_ball(-0.5, -0.5)
    total = 0.0
    for _ in range(20):
        _, _, _, _, info = env.step(np.array([0, 0, 1, 1, 0, 0], dtype=np.float32))
        total += info["reward_terms"]["contacts"]
    assert total <= -1.0


def test_go_to_ball_success_is_reachable_and_paid():
    env = gym.make("MiroSot/GoToBall-v0", action_type="target", ego=False, **QUIET)
    u = env.unwrapped
    p = u.match.world.pitch
    wins = 0
    for seed in range(6):
        obs, _ = env.reset(seed=seed)
        done = False
        while not done:
            bx, by = obs[0], obs[1]
            th = math.atan2(-by * p.half_width, p.half_length - bx * p.half_length)
            obs, r, term, trunc, info = env.step(np.array([bx, by, th / math.pi, 0.0]))
            done = term or trunc
        if info["is_success"]:
            wins += 1
            assert term and info["reward_terms"]["success"] == 10.0
    assert wins >= 2


@pytest.mark.parametrize("team", ["blue", "yellow"])
def test_the_fast_absolute_vector_is_the_plain_one(team):
    env = gym.make("MiroSot/Match5v5-v0", team=team, controlled=(3, 1)).unwrapped
    env.reset(seed=4)
    obs = env.observer
    for _ in range(40):
        env.step(env.action_space.sample())
        robots, ball, wheels = env.camera.look(env.match, env.np_random)
        for side in (-1, 1):
            fast = obs.vector(robots, ball, wheels, side)
            plain = obs.vector_reference(robots, ball, wheels, side)
            assert np.allclose(fast, plain, atol=1e-6)
