"""Envs under a preset, and domain randomisation drawn per episode from the env's seed."""

from __future__ import annotations

import dataclasses

import gymnasium as gym
import numpy as np
import pytest

import mirosot_sim  # noqa: F401  (registers the ids)
from mirosot_sim.config import ConfigError, RandomisationConfig, load_league, with_preset
from mirosot_sim.envs import parallel_env


def test_the_preset_is_chosen_by_keyword_and_reported():
    ideal = gym.make("MiroSot/Shoot-v0")
    real = gym.make("MiroSot/Shoot-v0", preset="real")
    _, info_i = ideal.reset(seed=2)
    _, info_r = real.reset(seed=2)
    assert info_i["preset"] == "ideal" and info_r["preset"] == "real"
    m = real.unwrapped.match
    assert m.estimates and m.world.torque and "randomisation" not in info_r
    for env in (ideal, real):
        for _ in range(10):
            *_, info = env.step(env.action_space.sample())
    assert info["preset"] == "real"


def test_domain_randomisation_draws_every_value_in_its_range_from_the_seed():
    span = RandomisationConfig()
    env = gym.make("MiroSot/GoToBall-v0", preset="real", domain_randomisation=True)
    draws = []
    for seed in range(6):
        _, info = env.reset(seed=seed)
        d = info["randomisation"]
        draws.append(d)
        for key, value in d.items():
            lo, hi = getattr(span, key)
            assert lo <= value <= hi, (key, value)
        # the episode's world is the drawn one
        m = env.unwrapped.match
        lg = m.world.league
        assert (
            lg.robot.wheel_friction == d["wheel_friction"]
            and m.world.robot.mass == d["robot_mass_kg"]
        )
        assert lg.ball.mass_kg == d["ball_mass_kg"]
        assert lg.preset.vision.latency_frames == d["vision_latency_frames"]
        assert lg.preset.radio.delay_frames == d["radio_delay_frames"]
        assert lg.match.vision_noise_mm == d["vision_noise_mm"]
        assert lg.preset.spread.motor_gain == d["motor_gain_spread"]
        assert m.preset == "real+randomised"
        obs, *_, info = env.step(env.action_space.sample())
        assert info["randomisation"] == d
    assert len({d["wheel_friction"] for d in draws}) == len(draws)
    assert len({d["vision_latency_frames"] for d in draws}) > 1  # integers drawn too
    first, _ = env.reset(seed=3)
    again = gym.make("MiroSot/GoToBall-v0", preset="real", domain_randomisation=True)
    obs, info = again.reset(seed=3)
    assert info["randomisation"] == draws[3]
    np.testing.assert_array_equal(obs, first)
    for _ in range(20):
        a = env.action_space.sample()
        o1, r1, *_ = env.step(a)
        o2, r2, *_ = again.step(a)
        np.testing.assert_array_equal(o1, o2)
        assert r1 == r2


def test_ranges_can_be_narrowed_by_keyword_and_bad_ones_are_refused():
    env = gym.make("MiroSot/GoToBall-v0", domain_randomisation={"wheel_friction": (0.3, 0.35)})
    _, info = env.reset(seed=0)
    assert 0.3 <= info["randomisation"]["wheel_friction"] <= 0.35
    with pytest.raises(ConfigError, match=r"'wheel_friction'.*low <= high"):
        gym.make("MiroSot/GoToBall-v0", domain_randomisation={"wheel_friction": (0.9, 0.3)})
    with pytest.raises(ConfigError, match=r"'robot_dropout\[1\]'.*\[0, 1\]"):
        gym.make("MiroSot/GoToBall-v0", domain_randomisation={"robot_dropout": (0.0, 2.0)})
    with pytest.raises(ValueError, match="preset"):
        gym.make("MiroSot/GoToBall-v0", preset="nonsense")


def test_the_agent_sees_its_teams_estimate_under_real():
    env = gym.make("MiroSot/Match3v3-v0", preset="real", observation_type="dict")
    env.reset(seed=1)
    for _ in range(30):
        obs, *_ = env.step(env.action_space.sample())
    m = env.unwrapped.match
    robots, _ = m.perceive()
    truth = m.world.state().robots["blue"]
    seen = obs["controlled"]
    L = m.world.pitch.half_length
    np.testing.assert_allclose(seen[:, 0] * L, robots[0][:3, 0], rtol=1e-5, atol=1e-6)
    assert np.abs(seen[:, 0] * L - truth[:, 0]).max() > 0  # not the truth


def test_parallel_env_under_real_and_no_randomisation_there():
    env = parallel_env(league="small", preset="real")
    obs, _ = env.reset(seed=0)
    actions = {a: env.action_space(a).sample() for a in env.agents}
    obs, *_ = env.step(actions)
    assert set(obs) == set(env.agents)
    with pytest.raises(ValueError, match="domain_randomisation"):
        parallel_env(league="small", domain_randomisation=True)


def test_shipped_real_preset_ranges_are_the_documented_defaults():
    real = with_preset(load_league("middle"), "real").preset.randomisation
    assert dataclasses.asdict(real) == dataclasses.asdict(RandomisationConfig())
