"""Optional compiled kernels: numba when it is installed, the numpy code when it is not.

The planners run on numpy alone (a team can take them to a robot that has nothing
else); numba, a dependency of the simulator, compiles the per-robot loops of the hot
planners so that a match's ten replans a frame cost microseconds instead of the ~100
numpy calls each pass of the vectorised code makes. The numpy code stays the reference:
tests check that both give the same paths. Set ``MIROSOT_NUMPY=1`` to use numpy even
where numba is installed.
"""

from __future__ import annotations

import contextlib
import os

_enabled: bool | None = None


def enabled() -> bool:
    """True when the compiled kernels are used (numba importable, not switched off)."""
    global _enabled
    if _enabled is None:  # decided on first use: importing numba takes ~0.2 s
        _enabled = False
        if os.environ.get("MIROSOT_NUMPY", "") != "1":
            try:
                import numba  # noqa: F401
            except ImportError:
                pass
            else:
                _enabled = True
    return _enabled


def describe() -> str:
    """Which code runs, for benchmark and log lines."""
    if not enabled():
        return "numpy (MIROSOT_NUMPY=1 or numba missing)"
    import numba

    return f"compiled by numba {numba.__version__} (MIROSOT_NUMPY=1 for numpy)"


def warm_up() -> None:
    """Compile the kernels now (or load them from numba's on-disk cache), so that no
    timed call pays for it: a fresh install compiles for a few seconds, once."""
    if not enabled():
        return
    import numpy as np

    from .controller import WheelSpeedController
    from .registry import get_planner

    path = get_planner("bezier").plan_batch(
        np.zeros((1, 4)), np.array([[1.0, 0.0, 0.0]]), np.array([[[0.5, 0.02]]])
    )
    WheelSpeedController().command_batch(path, np.zeros((1, 3)), np.zeros(1), np.zeros(1))


@contextlib.contextmanager
def forced(on: bool):
    """Run the block on the compiled kernels (on=True, which needs them available) or on
    the numpy reference (on=False); benchmarks time both in one run."""
    global _enabled
    was = enabled()
    if on and not was:
        raise RuntimeError("the compiled kernels are off (MIROSOT_NUMPY=1 or numba missing)")
    _enabled = on
    try:
        yield
    finally:
        _enabled = was
