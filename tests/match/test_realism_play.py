"""Team play under the real preset: the built-in team compensates the camera's latency and
the radio's delay, so its strikers still reach the ball as under the ideal preset (the
bounds of tests/match/test_match_play.py)."""

from __future__ import annotations

import numpy as np

from mirosot_sim.match import Match

SEEDS = range(10)


def test_under_real_the_striker_reaches_a_loose_ball_within_5_s():
    reached = 0
    rng = np.random.default_rng(99)
    for seed in SEEDS:
        match = Match.from_config("middle", seed=seed, preset="real")
        w = match.world
        match.step()
        w.place_ball(rng.uniform(-0.8, 0.8), rng.uniform(-0.7, 0.7))
        touch = w.robot.size / 2 + w.ball_radius + 0.01
        for _ in range(int(5.0 / w.control_dt)):
            match.step()
            s = w.state()
            if np.hypot(*(s.robots["blue"][:, :2] - s.ball[:2]).T).min() < touch:
                reached += 1
                break
    assert reached >= 9


def test_under_real_the_striker_reaches_the_ball_from_kick_off_within_5_s():
    reached = 0
    for seed in SEEDS:
        match = Match.from_config("middle", seed=seed, preset="real")
        w = match.world
        touch = w.robot.size / 2 + w.ball_radius + 0.01
        for _ in range(int(5.0 / w.control_dt)):
            match.step()
            s = w.state()
            gap = np.hypot(*(s.robots["blue"][:, :2] - s.ball[:2]).T)
            if gap.min() < touch or np.hypot(*s.ball[:2]) > 0.05:
                reached += 1
                break
    assert reached >= 9
