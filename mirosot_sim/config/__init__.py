"""Configs: TOML files loaded into frozen, typed, range-checked objects."""

from mirosot_sim.config.fields import ConfigError
from mirosot_sim.config.loader import available, config_dir, load_league, load_planner_params
from mirosot_sim.config.schema import (
    GRAVITY,
    BallConfig,
    FormationsConfig,
    LeagueConfig,
    MatchConfig,
    PhysicsConfig,
    PitchConfig,
    RobotConfig,
    RulesConfig,
)

__all__ = [
    "GRAVITY",
    "BallConfig",
    "ConfigError",
    "FormationsConfig",
    "LeagueConfig",
    "MatchConfig",
    "PhysicsConfig",
    "PitchConfig",
    "RobotConfig",
    "RulesConfig",
    "available",
    "config_dir",
    "load_league",
    "load_planner_params",
]
