"""The other robots of a scene: standing still, or wandering under random wheel commands."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from mirosot_sim.physics import World


class Wanderers:
    """Gives each wandering yellow robot new random wheel speeds (rim speed up to ``speed``
    m/s) every ``period`` = (lo, hi) s, drawn from the scene's own seeded generator."""

    def __init__(
        self,
        wander: Sequence[bool],
        seed: int,
        speed: float,
        period: tuple[float, float],
        wheel_radius: float,
    ) -> None:
        self.wander = tuple(wander)
        self.rng = np.random.default_rng([seed, 7])
        self.next_change = np.zeros(len(self.wander))
        self.top = speed / wheel_radius
        self.period = period

    def drive(self, world: World, t: float) -> None:
        """Before the step at world time ``t`` (s)."""
        for i, on in enumerate(self.wander):
            if on and t >= self.next_change[i]:
                lo, hi = self.period
                self.next_change[i] = t + self.rng.uniform(lo, hi)
                world.set_wheel_speeds("yellow", i, *self.rng.uniform(-self.top, self.top, 2))
