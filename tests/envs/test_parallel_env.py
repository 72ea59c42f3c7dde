"""The PettingZoo env: the parallel API test, any mix of agents and built-in robots."""

from __future__ import annotations

import numpy as np
import pytest
from pettingzoo.test import parallel_api_test

from mirosot_sim.envs import parallel_env
from mirosot_sim.envs.mirror import pose_to_world


def test_every_robot_an_agent_passes_the_parallel_api_test():
    env = parallel_env(league="middle", episode_seconds=2.0)
    assert env.possible_agents == [f"{t}_{i}" for t in ("blue", "yellow") for i in range(5)]
    parallel_api_test(env, num_cycles=100)  # 60 steps: the episode ends inside the test


def test_a_mix_of_agents_and_built_in_robots_passes_it_too():
    env = parallel_env(
        league="small",
        agents=["yellow_0", "blue_1"],
        action_type="target",
        observation_type="dict",
        episode_seconds=1.0,
    )
    assert env.possible_agents == ["blue_1", "yellow_0"]
    parallel_api_test(env, num_cycles=40)
    obs, _ = env.reset(seed=0)
    assert set(obs["blue_1"]) == {"ball", "controlled", "teammates", "opponents", "goal"}
    blue = env.match.teams["blue"]
    env.step({a: env.action_space(a).sample() for a in env.agents})
    assert blue.last is not None  # the rest of blue is played by its team


def test_both_teams_see_a_symmetric_position_alike_and_bad_input_is_refused():
    env = parallel_env(league="small", vision_noise_mm=0.0, vision_noise_deg=0.0)
    env.reset(seed=0)
    w = env.match.world
    poses = [(-0.6, 0.1, 0.3), (-0.2, -0.3, 2.0), (0.25, 0.4, -1.0)]
    for i, (x, y, th) in enumerate(poses):
        w.place_robot("blue", i, x, y, th)
        w.place_robot("yellow", i, *pose_to_world(x, y, th, +1))
    w.place_ball(0.0, 0.0)
    obs = env._observe()
    for i in range(3):
        assert np.allclose(obs[f"blue_{i}"], obs[f"yellow_{i}"], atol=1e-6)
    actions = {a: np.zeros(2, dtype=np.float32) for a in env.agents}
    actions["yellow_2"] = np.array([0.0, np.nan], dtype=np.float32)
    with pytest.raises(ValueError, match="robot yellow 2"):
        env.step(actions)
    del actions["yellow_2"]
    with pytest.raises(ValueError, match=r"missing \['yellow_2'\]"):
        env.step(actions)
    assert w.frame == 0
    with pytest.raises(ValueError, match="unknown: \\['red_0'\\]"):
        parallel_env(league="small", agents=["red_0"])
