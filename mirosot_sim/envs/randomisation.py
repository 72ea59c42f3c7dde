"""Domain randomisation: a league whose physics, vision and robots are drawn per episode.

Each value is drawn uniformly from its range in the league preset's ``[randomisation]``
table (integers: every whole number in the range equally likely), from the env's seeded
generator, so a seeded reset draws the same episode. The camera then always leaves the
velocities to the teams' estimators (a randomised latency needs them).
"""

from __future__ import annotations

import dataclasses
from typing import Any

import numpy as np

from mirosot_sim.config import ConfigError, LeagueConfig, RandomisationConfig
from mirosot_sim.config.fields import from_table


def ranges(league: LeagueConfig, overrides: dict[str, Any] | None = None) -> RandomisationConfig:
    """The league preset's ranges, with ``overrides`` ({key: [low, high]}) checked as a
    config table would be (``ConfigError`` names the key and the allowed range)."""
    base = league.preset.randomisation
    if not overrides:
        return base
    table = {k: list(v) for k, v in dataclasses.asdict(base).items()}
    for k, v in overrides.items():
        table[k] = list(v) if isinstance(v, tuple | list) else v
    where = "env config 'domain_randomisation'"
    got = from_table(RandomisationConfig, table, where)
    for f in dataclasses.fields(got):
        lo, hi = getattr(got, f.name)
        if lo > hi:
            raise ConfigError(
                f"{where}: key '{f.name}' must be [low, high] with low <= high, "
                f"got [{lo:g}, {hi:g}]"
            )
    return got


def draw(
    league: LeagueConfig, rng: np.random.Generator, span: RandomisationConfig
) -> tuple[LeagueConfig, dict[str, float | int]]:
    """A league with every randomised value drawn from ``span`` (its preset named
    ``<preset>+randomised``), and the values drawn."""
    drawn: dict[str, float | int] = {}
    for f in dataclasses.fields(span):
        lo, hi = getattr(span, f.name)
        if isinstance(lo, int) and isinstance(hi, int) and f.name.endswith("_frames"):
            drawn[f.name] = int(rng.integers(lo, hi + 1))
        else:
            drawn[f.name] = float(rng.uniform(lo, hi))
    d = drawn
    preset = league.preset
    preset = dataclasses.replace(
        preset,
        name=f"{preset.name}+randomised",
        vision=dataclasses.replace(
            preset.vision,
            latency_frames=d["vision_latency_frames"],
            robot_dropout=d["robot_dropout"],
            ball_dropout=d["ball_dropout"],
            velocities="estimated",
        ),
        radio=dataclasses.replace(preset.radio, delay_frames=d["radio_delay_frames"]),
        spread=dataclasses.replace(
            preset.spread,
            wheel_radius=d["wheel_radius_spread"],
            motor_gain=d["motor_gain_spread"],
            top_speed=d["top_speed_spread"],
        ),
    )
    out = dataclasses.replace(
        league,
        robot=dataclasses.replace(
            league.robot, wheel_friction=d["wheel_friction"], mass_kg=d["robot_mass_kg"]
        ),
        ball=dataclasses.replace(
            league.ball, mass_kg=d["ball_mass_kg"], rolling_resistance=d["ball_rolling_resistance"]
        ),
        match=dataclasses.replace(
            league.match,
            vision_noise_mm=d["vision_noise_mm"],
            vision_noise_deg=d["vision_noise_deg"],
        ),
        preset=preset,
    )
    return out, drawn


__all__ = ["ConfigError", "draw", "ranges"]
