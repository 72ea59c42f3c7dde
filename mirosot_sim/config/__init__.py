"""Configs: TOML files loaded into frozen, typed, range-checked objects."""

from mirosot_sim.config.fields import ConfigError
from mirosot_sim.config.loader import (
    available,
    config_dir,
    load_league,
    load_planner_params,
    with_preset,
)
from mirosot_sim.config.schema import (
    GRAVITY,
    BallConfig,
    DriveConfig,
    EstimatorConfig,
    FormationsConfig,
    LeagueConfig,
    MatchConfig,
    PhysicsConfig,
    PitchConfig,
    PresetConfig,
    RadioConfig,
    RandomisationConfig,
    RobotConfig,
    RulesConfig,
    SpreadConfig,
    VisionConfig,
)

__all__ = [
    "GRAVITY",
    "BallConfig",
    "ConfigError",
    "DriveConfig",
    "EstimatorConfig",
    "FormationsConfig",
    "LeagueConfig",
    "MatchConfig",
    "PhysicsConfig",
    "PitchConfig",
    "PresetConfig",
    "RadioConfig",
    "RandomisationConfig",
    "RobotConfig",
    "RulesConfig",
    "SpreadConfig",
    "VisionConfig",
    "available",
    "config_dir",
    "load_league",
    "load_planner_params",
    "with_preset",
]
