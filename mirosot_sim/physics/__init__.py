"""The pymunk physics: walls, ball and wheel-force differential-drive robots."""

from mirosot_sim.physics.drive import RobotSpec
from mirosot_sim.physics.world import World

__all__ = ["RobotSpec", "World"]
