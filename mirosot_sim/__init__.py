"""mirosot-sim: a pymunk MiroSot robot-soccer simulator."""

from mirosot_sim.config import ConfigError, load_league
from mirosot_sim.match import Match, MatchResult
from mirosot_sim.physics import RobotSpec, World
from mirosot_sim.pitch import Pitch
from mirosot_sim.referee import Event, Referee
from mirosot_sim.state import TEAMS, WorldState

__version__ = "0.1.0"

__all__ = [
    "TEAMS",
    "ConfigError",
    "Event",
    "Match",
    "MatchResult",
    "Pitch",
    "Referee",
    "RobotSpec",
    "World",
    "WorldState",
    "load_league",
]

# last: the env ids (gymnasium.make("MiroSot/...")) exist once mirosot_sim is imported
from mirosot_sim.envs.registration import register_envs  # noqa: E402

register_envs()
