"""What a team's overhead camera reports: delayed, noisy poses, sometimes a missed object."""

from mirosot_sim.vision.camera import Camera

__all__ = ["Camera"]
