"""Whether the compiled kernels run: numba when it is installed, the numpy code when not.

The planners run on numpy alone (a team can take them to a robot that has nothing else);
numba, a dependency of the simulator, compiles the per-robot loops of the Bézier planner
and the controller so that a match's ten replans a frame cost microseconds, and the field
planners' shared finish (run-in, clamp, clearance report) and Jolly's candidate choice. The numpy
code stays the reference: tests hold the two to each other. ``MIROSOT_NUMPY=1`` runs
numpy even where numba is installed. A leaf module: it imports nothing of the package.
"""

from __future__ import annotations

import contextlib
import hashlib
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


def guard_cache(module_file: str, *depends_on: str) -> None:
    """Drop the numba cache of the kernel module ``module_file`` when a file it depends on
    has changed since the cache was written.

    numba stamps a cached kernel with its own module's source file only: a constant it
    imports, or a compiled function of another module it calls, is frozen into the
    machine code, and a change there would run stale until the cache went. Call this at
    the top of a kernel module, before any of its kernels is called, with the files it
    depends on. The cache in the module's ``__pycache__`` is what it drops (numba's
    first choice; a read-only install falls back to a user cache this cannot see).
    """
    folder = os.path.join(os.path.dirname(os.path.abspath(module_file)), "__pycache__")
    stem = os.path.splitext(os.path.basename(module_file))[0]
    digest = hashlib.sha256()
    for path in depends_on:
        with open(path, "rb") as f:
            digest.update(f.read())
    stamp, marker = digest.hexdigest(), os.path.join(folder, f"{stem}.depends")
    try:
        with open(marker) as f:
            if f.read() == stamp:
                return
    except OSError:
        pass
    try:
        os.makedirs(folder, exist_ok=True)
        for name in os.listdir(folder):
            if name.startswith(stem + ".") and name.endswith((".nbi", ".nbc")):
                with contextlib.suppress(FileNotFoundError):  # another process got there
                    os.remove(os.path.join(folder, name))
        tmp = f"{marker}.{os.getpid()}.tmp"
        with open(tmp, "w") as f:
            f.write(stamp)
        os.replace(tmp, marker)
    except OSError:  # no cache folder yet (nothing to drop) or not writable
        pass
