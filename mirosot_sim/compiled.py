"""Whether mirosot_sim's own compiled kernels run: numba importable and ``MIROSOT_NUMPY=1``
not set, the same switch as ``planners.accel`` (which the physics, the pitch and the
vision may not import: the planners stand alone). A leaf module: it imports nothing of
the package; it imports numba to ask (the kernels it answers for import it anyway)."""

from __future__ import annotations

import importlib
import os
from functools import cache
from types import ModuleType


@cache
def available() -> bool:
    """numba can be imported and MIROSOT_NUMPY=1 is not set (decided once a process)."""
    if os.environ.get("MIROSOT_NUMPY", "") == "1":
        return False
    try:
        import numba  # noqa: F401
    except ImportError:
        return False
    return True


@cache
def kernels(name: str) -> ModuleType:
    """The compiled kernels' module ``name``, imported on its first use (numba is loaded
    only then): in a frame's hot path a cached call costs less than an import statement."""
    return importlib.import_module(name)
