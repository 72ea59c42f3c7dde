"""A kernel module's numba cache goes when a file its machine code depends on changes."""

from __future__ import annotations

import subprocess
import sys
import textwrap

from planners import accel


def _cache(folder, stem: str) -> set[str]:
    return {p.name for p in (folder / "__pycache__").glob(f"{stem}.*.nb*")}


def test_the_cache_is_dropped_when_a_dependency_changes_and_kept_otherwise(tmp_path):
    kernel, dep = tmp_path / "kern.py", tmp_path / "consts.py"
    kernel.write_text("")
    dep.write_text("LIMIT = 1.0\n")
    cache = tmp_path / "__pycache__"
    cache.mkdir()
    files = ["kern.f-3.py311.nbi", "kern.f-3.py311.1.nbc", "kern.cpython-311.pyc"]
    other = "kernel2.f-3.py311.nbi"  # another module's, with a name that starts alike
    for name in [*files, other]:
        (cache / name).write_text("x")
    accel.guard_cache(str(kernel), str(dep))  # first sight: nothing to compare with
    assert _cache(tmp_path, "kern") == set()
    assert {p.name for p in cache.iterdir()} >= {"kern.cpython-311.pyc", other}
    for name in files[:2]:  # compiled again
        (cache / name).write_text("x")
    accel.guard_cache(str(kernel), str(dep))  # unchanged: kept
    assert _cache(tmp_path, "kern") == set(files[:2])
    dep.write_text("LIMIT = 2.0\n")
    accel.guard_cache(str(kernel), str(dep))  # changed: dropped
    assert _cache(tmp_path, "kern") == set()
    assert (cache / other).exists()


def test_a_changed_constant_reaches_a_cached_kernel(tmp_path):
    """The stale-cache trap itself: a constant imported from another module changes, the
    kernel's own file does not; its next run must see the new value."""
    (tmp_path / "consts.py").write_text("LIMIT = 1.0\n")
    (tmp_path / "kern.py").write_text(
        textwrap.dedent(
            """
            import numba
            import consts
            from planners import accel
            from consts import LIMIT
            accel.guard_cache(__file__, consts.__file__)

            @numba.njit(cache=True)
            def f():
                return LIMIT
            """
        )
    )
    run = [sys.executable, "-c", "import kern; print(kern.f())"]

    def value() -> str:
        out = subprocess.run(run, cwd=tmp_path, capture_output=True, text=True, check=True)
        return out.stdout.strip()

    assert value() == "1.0"
    assert value() == "1.0"  # from the cache
    assert _cache(tmp_path, "kern")
    (tmp_path / "consts.py").write_text("LIMIT = 2.0\n")
    assert value() == "2.0"
