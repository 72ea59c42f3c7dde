"""Whether the compiled kernels run: numba when it is installed, the numpy code when not.

The planners run on numpy alone (a team can take them to a robot that has nothing else);
numba, a dependency of the simulator, compiles the per-robot loops of the Bézier planner
and the controller so that a match's ten replans a frame cost microseconds. The numpy
code stays the reference: tests hold the two to each other. ``MIROSOT_NUMPY=1`` runs
numpy even where numba is installed. A leaf module: it imports nothing of the package.
"""

from __future__ import annotations

import contextlib
import os

_enabled: bool | None = None


def available() -> bool:
    """numba can be imported and MIROSOT_NUMPY=1 is not set (the environment's choice)."""
    if os.environ.get("MIROSOT_NUMPY", "") == "1":
        return False
    try:
        import numba  # noqa: F401
    except ImportError:
        return False
    return True


def enabled() -> bool:
    """True when the compiled kernels are used."""
    global _enabled
    if _enabled is None:  # decided on first use: importing numba takes ~0.2 s
        _enabled = available()
    return _enabled


def describe() -> str:
    """Which code runs, for benchmark and log lines."""
    if not enabled():
        return "numpy (MIROSOT_NUMPY=1 or numba missing)"
    import numba

    return f"compiled by numba {numba.__version__} (MIROSOT_NUMPY=1 for numpy)"


@contextlib.contextmanager
def forced(on: bool):
    """Run the block on the compiled kernels (on=True, which needs them available) or on
    the numpy reference (on=False); benchmarks and tests time or compare both."""
    global _enabled
    was = enabled()
    if on and not available():
        raise RuntimeError("the compiled kernels are off (MIROSOT_NUMPY=1 or numba missing)")
    _enabled = on
    try:
        yield
    finally:
        _enabled = was
