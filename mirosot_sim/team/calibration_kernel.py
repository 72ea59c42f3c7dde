"""``calibration.WheelCalibration`` compiled with numba: the reference's own per-robot
functions (``calibration.fit`` and ``calibration.advance``), compiled where they stand.

In plain Python their loops over ten robots cost some hundreds of µs a frame; compiled, a
few. Tests hold the two to each other; ``MIROSOT_NUMPY=1`` runs the reference.
"""

from __future__ import annotations

import numba

from mirosot_sim.team import calibration
from planners import accel

accel.guard_cache(__file__, calibration.__file__)

_jit = numba.njit(cache=True, nogil=True, error_model="numpy")

fit = _jit(calibration.fit)
advance = _jit(calibration.advance)
