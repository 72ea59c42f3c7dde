"""Scenario suites by name: a generator, its parameters from ``configs/scenarios/NAME.toml``
(overridable), and the runner that plays its scenes.

``load_suite("pose", {"max_others": 2})`` → a :class:`Suite`; ``suite.scene(seed)`` is a
frozen scene, ``suite.runner(planner, params, league).run(scene)`` a :class:`Outcome`.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path
from typing import Any

from mirosot_sim.config import ConfigError, LeagueConfig, load_league
from mirosot_sim.config.fields import from_table
from mirosot_sim.config.loader import config_dir, read_toml
from mirosot_sim.pitch import Pitch
from mirosot_sim.scenarios.fig4 import Fig4Suite, fig4_scene
from mirosot_sim.scenarios.metrics import TrialMetrics
from mirosot_sim.scenarios.pose import PassageSuite, PoseSuite, passage_scene, pose_scene
from mirosot_sim.scenarios.pose_trial import PoseRunner
from mirosot_sim.scenarios.strike import FAMILIES, StrikeSuite, _scene
from mirosot_sim.scenarios.trial import StrikeRunner

GENERATORS: dict[str, type] = {
    "strike": StrikeSuite,
    "pose": PoseSuite,
    "passage": PassageSuite,
    "fig4": Fig4Suite,
}


@dataclass(frozen=True)
class Outcome:
    """One trial of any suite: ``success`` by the suite's rule (None: void, left out of
    success rates), ``outcome`` the runner's word for it, ``time_s`` to the target (the
    touch, or reaching the pose; nan if never), ``heading_err_deg`` on arrival (either
    face), ``angle_deg`` the struck ball's direction against the aim (strikes), and the
    shared :class:`TrialMetrics`."""

    success: bool | None
    outcome: str
    time_s: float
    heading_err_deg: float
    angle_deg: float
    metrics: TrialMetrics


def available_suites() -> list[str]:
    """Names of the shipped suites (``configs/scenarios/*.toml``)."""
    return sorted(p.stem for p in (config_dir() / "scenarios").glob("*.toml"))


@dataclass(frozen=True)
class Suite:
    """A named scenario suite with its parameters (``config``: the generator's dataclass)."""

    name: str
    generator: str
    family: str
    config: Any
    label: str  # the name and any overridden parameters, as given
    overrides: tuple[tuple[str, Any], ...] = ()

    @cached_property
    def _pitch(self) -> Pitch:
        return Pitch.from_config(load_league("middle").pitch)

    def scene(self, seed: int, pitch: Pitch | None = None):
        """Scene ``seed`` (same seed, same scene) on ``pitch`` (default: the middle league)."""
        pitch = pitch or self._pitch
        if self.generator == "strike":
            return _scene(self.family, seed, pitch, self.config, 0.075, 0.02135)
        if self.generator == "pose":
            return pose_scene(seed, pitch, self.config)
        if self.generator == "passage":
            return passage_scene(seed, pitch, self.config)
        return fig4_scene(seed, pitch, self.config)

    def runner(
        self,
        planner: str,
        params: dict | None = None,
        league: str | LeagueConfig = "middle",
        preset: str | None = None,
    ) -> SuiteRunner:
        """A runner under ``preset`` (``ideal``, ``real``, a preset TOML path; None: the
        league's)."""
        return SuiteRunner(self, planner, params, league, preset)


class SuiteRunner:
    """Plays a suite's scenes for one planner configuration."""

    def __init__(
        self,
        suite: Suite,
        planner: str,
        params: dict | None,
        league: str | LeagueConfig,
        preset: str | None = None,
    ) -> None:
        self.suite = suite
        cfg = suite.config
        if suite.generator in ("strike", "fig4"):
            strike_suite = cfg if isinstance(cfg, StrikeSuite) else StrikeSuite(seconds=cfg.seconds)
            self._strike = StrikeRunner(planner, params, league, suite=strike_suite, preset=preset)
            self.pitch = self._strike._world(0).pitch
            self.preset = self._strike.preset
        else:
            self._pose = PoseRunner(planner, params, league, suite=cfg, preset=preset)
            self.pitch = self._pose._world(0).pitch
            self.preset = self._pose.preset

    def run(self, seed: int) -> Outcome:
        """Scene ``seed`` of the suite, played."""
        scene = self.suite.scene(seed, self.pitch)
        if self.suite.generator in ("strike", "fig4"):
            r, metrics, heading = self._strike.measure(scene)
            success = None if r.outcome == "void" else r.outcome == "hit"
            return Outcome(success, r.outcome, r.time_s, heading, r.angle_deg, metrics)
        p, metrics = self._pose.measure(scene)
        return Outcome(p.success, p.outcome, p.time_s, p.heading_err_deg, math.nan, metrics)


def load_suite(name: str, overrides: dict[str, Any] | None = None) -> Suite:
    """A shipped suite by name (or a TOML path) with ``overrides`` of its ``[scenes]``
    parameters; an unknown suite or parameter raises ``ConfigError`` listing valid ones."""
    path = Path(name)
    if not (name.endswith(".toml") or "/" in name):
        path = config_dir() / "scenarios" / f"{name}.toml"
        if not path.exists():
            raise ConfigError(
                f"unknown suite {name!r}; valid suites: {', '.join(available_suites())}"
            )
    raw = read_toml(path)
    unknown = sorted(set(raw) - {"generator", "family", "scenes"})
    if unknown:
        raise ConfigError(f"{path}: unknown key {unknown[0]!r}; allowed: family, generator, scenes")
    generator = raw.get("generator")
    if generator not in GENERATORS:
        raise ConfigError(f"{path}: generator must be one of {', '.join(GENERATORS)}")
    family = raw.get("family", "open")
    if generator == "strike" and family not in FAMILIES:
        raise ConfigError(f"{path}: family must be one of {', '.join(FAMILIES)}")
    cls = GENERATORS[generator]
    table = {**raw.get("scenes", {}), **(overrides or {})}
    valid = [f.name for f in dataclasses.fields(cls)]
    for key in overrides or {}:
        if key not in valid:
            raise ConfigError(
                f"suite {path.stem}: unknown parameter {key!r}; valid: {', '.join(valid)}"
            )
    config = from_table(cls, table, path, "scenes.")
    given = tuple((overrides or {}).items())
    label = path.stem + "".join(f":{k}={v}" for k, v in given)
    # a shipped suite by its name, another by its path: what a worker loads it by again
    shipped = path.parent == config_dir() / "scenarios"
    return Suite(path.stem if shipped else str(path), generator, family, config, label, given)
