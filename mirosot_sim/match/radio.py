"""The radio link: wheel commands reach the robots a fixed number of frames after they
are sent (a team sends at the control rate; the packet arrives and is applied later)."""

from __future__ import annotations

import numpy as np


class Radio:
    """A delay line of ``delay_frames`` frames for (n, 2) wheel set-points; before the
    first command has arrived the robots hold the set-points they started with (0)."""

    def __init__(self, n_robots: int, delay_frames: int):
        self.delay = delay_frames
        self._line = np.zeros((delay_frames + 1, n_robots, 2))
        self.sent = 0

    def reset(self) -> None:
        self._line[...] = 0.0
        self.sent = 0

    def send(self, setpoints: np.ndarray) -> np.ndarray:
        """Send this frame's (n, 2) set-points; the ones that arrive now."""
        slots = self.delay + 1
        self._line[self.sent % slots] = setpoints
        self.sent += 1
        return self._line[self.sent % slots] if self.delay else self._line[0]
