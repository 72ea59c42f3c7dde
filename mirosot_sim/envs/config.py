"""Env configs: each env's ``default_config()`` merged with the keyword arguments given to
``gymnasium.make`` (as HighwayEnv does), into frozen, checked objects."""

from __future__ import annotations

import dataclasses
import math
import numbers
from dataclasses import dataclass, field
from typing import Any

from mirosot_sim.state import TEAMS

ACTION_TYPES = ("wheels", "target")
OBSERVATION_TYPES = ("vector", "dict")


@dataclass(frozen=True)
class RewardWeights:
    """Weight of every reward term (each term's unit is in README "Reward terms").

    ``goal_for`` / ``goal_against``: per goal scored / conceded; ``ball_progress``: per metre
    the ball came nearer the attacked goal's centre; ``approach``: per metre the nearest
    driven robot came nearer the ball; ``energy``: per second at full wheel set-points
    (mean of (set-point / max)² over the driven robots); ``contacts``: per robot-robot
    contact begun by or against the agent's team; ``penalty_conceded``: per penalty kick
    given against it; ``success``: per success of a drill (GoToBall); ``hit_point``: per
    metre the first driven robot came nearer the hitting point behind the ball;
    ``alignment``: per unit change of its heading's alignment with ball→goal, near the ball.
    A positive weight rewards goals for, progress, approach, success and alignment and
    penalises goals against, energy, contacts and penalties (signs are built in).
    """

    goal_for: float = 1.0
    goal_against: float = 1.0
    ball_progress: float = 0.0
    approach: float = 0.0
    energy: float = 0.0
    contacts: float = 0.0
    penalty_conceded: float = 0.0
    success: float = 0.0
    hit_point: float = 0.0
    alignment: float = 0.0


@dataclass(frozen=True)
class EnvConfig:
    """Everything an env is made from; see README "Environments" for every key."""

    league: str = "middle"
    team: str = "blue"  # the team the agent plays
    controlled: tuple[int, ...] | None = None  # the agent's robots; None: the whole team
    team_size: int | None = None  # agent's team; None: the league's
    opponents: int | None = None  # opponent team size; None: the league's
    action_type: str = "wheels"
    observation_type: str = "vector"
    ego: bool = False  # vector / dict relative to the first driven robot
    planner: str = "bezier_like"  # the agent team's planner (target actions, teammates)
    opponent: str = "bezier"  # the built-in opponent's planner
    frame_skip: int = 2  # control frames (1/60 s) per env step
    vision_noise_mm: float | None = None  # None: the league's
    vision_noise_deg: float | None = None
    preset: str | None = None  # ideal, real or a preset TOML path; None: the league's
    # per episode, draw friction, masses, latency, noise and the robots' spread from the
    # preset's ranges (True), or from those ranges with some replaced ({key: (lo, hi)})
    domain_randomisation: bool | dict = False
    half_seconds: float | None = None  # None: the league's
    episode_seconds: float | None = None  # None: to full time
    terminate_on_goal: bool = False
    reward: RewardWeights = field(default_factory=RewardWeights)
    render_width: int = 640  # px of rgb_array frames and of the human window
    # drills
    wander: bool = False  # GoToBall: the other robots drive to random points
    hit_angle_deg: float = 30.0  # GoToBall: largest miss of the hitting angle

    def __post_init__(self) -> None:
        def bad(key: str, want: str) -> ValueError:
            return ValueError(f"env config key {key!r} must be {want}, got {getattr(self, key)!r}")

        if self.team not in TEAMS:
            raise bad("team", f"one of {TEAMS}")
        if self.action_type not in ACTION_TYPES:
            raise bad("action_type", f"one of {ACTION_TYPES}")
        if self.observation_type not in OBSERVATION_TYPES:
            raise bad("observation_type", f"one of {OBSERVATION_TYPES}")
        if not isinstance(self.league, str) or not self.league:
            raise bad("league", "a league name or a .toml path")
        for key in ("planner", "opponent"):
            if not isinstance(getattr(self, key), str):
                raise bad(key, "a planner name (or a comma list)")
        if self.preset is not None and (not isinstance(self.preset, str) or not self.preset):
            raise bad("preset", "None, 'ideal', 'real' or a preset .toml path")
        dr = self.domain_randomisation
        if not isinstance(dr, bool | dict):
            raise bad("domain_randomisation", "True, False or a dict of {key: (low, high)}")
        for key in ("ego", "terminate_on_goal", "wander"):
            if not isinstance(getattr(self, key), bool):
                raise bad(key, "True or False")
        if not _whole(self.frame_skip) or not 1 <= self.frame_skip <= 600:
            raise bad("frame_skip", "a whole number in [1, 600]")
        if not _whole(self.render_width) or not 64 <= self.render_width <= 8192:
            raise bad("render_width", "a whole number of pixels in [64, 8192]")
        for key in ("team_size", "opponents"):
            v = getattr(self, key)
            if v is not None and (not _whole(v) or v < 0):
                raise bad(key, "None or a whole number >= 0")
        if self.controlled is not None:
            c = self.controlled
            if not isinstance(c, tuple) or not c or not all(_whole(i) and i >= 0 for i in c):
                raise bad("controlled", "None or a non-empty tuple of robot indices")
            if len(set(c)) != len(c):
                raise bad("controlled", "robot indices without repeats")
        for key, lo, hi in (
            ("vision_noise_mm", 0.0, 50.0),
            ("vision_noise_deg", 0.0, 30.0),
            ("half_seconds", 1.0, 3600.0),
            ("episode_seconds", 0.01, 36000.0),
            ("hit_angle_deg", 0.0, 90.0),
        ):
            v = getattr(self, key)
            if v is None and key != "hit_angle_deg":
                continue
            if not _real(v) or not lo <= v <= hi:
                raise bad(
                    key,
                    f"a number in [{lo:g}, {hi:g}]"
                    + ("" if key == "hit_angle_deg" else " or None"),
                )
        if not isinstance(self.reward, RewardWeights):
            raise bad("reward", "RewardWeights")


def _whole(v: Any) -> bool:
    return isinstance(v, numbers.Integral) and not isinstance(v, bool)


def _real(v: Any) -> bool:
    return isinstance(v, numbers.Real) and not isinstance(v, bool) and math.isfinite(v)


def merge(defaults: dict[str, Any], overrides: dict[str, Any]) -> EnvConfig:
    """``defaults`` updated with ``overrides`` (``reward`` merged term by term) as a checked
    :class:`EnvConfig`; an unknown key is refused with the keys allowed."""
    keys = [f.name for f in dataclasses.fields(EnvConfig)]
    for source in (defaults, overrides):
        unknown = sorted(set(source) - set(keys))
        if unknown:
            raise ValueError(f"unknown env config key(s) {unknown}; allowed: {', '.join(keys)}")
    cfg = {**defaults, **overrides}
    terms = [f.name for f in dataclasses.fields(RewardWeights)]
    weights: dict[str, Any] = {}
    for part in (defaults.get("reward"), overrides.get("reward")):
        if part is None:
            continue
        if isinstance(part, RewardWeights):
            part = dataclasses.asdict(part)
        if not isinstance(part, dict):
            raise ValueError(f"env config key 'reward' must be a dict of weights, got {part!r}")
        unknown = sorted(set(part) - set(terms))
        if unknown:
            raise ValueError(f"unknown reward term(s) {unknown}; terms: {', '.join(terms)}")
        for k, v in part.items():
            if not _real(v):
                raise ValueError(f"reward weight {k!r} must be a finite number, got {v!r}")
        weights.update(part)
    cfg["reward"] = RewardWeights(**{k: float(v) for k, v in weights.items()})
    if isinstance(cfg.get("controlled"), list | range):
        cfg["controlled"] = tuple(cfg["controlled"])
    return EnvConfig(**cfg)
