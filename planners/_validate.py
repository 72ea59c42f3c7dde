"""Input checks shared by all planners: every bad value raises ValueError naming it."""

from __future__ import annotations

import math

import numpy as np


def _all_finite(arr: np.ndarray) -> bool:
    """Whether every value of a float64 array is finite; a single robot's few numbers in
    plain floats (there numpy's per-call cost is most of a replan's checks)."""
    if arr.size <= 64:
        return all(map(math.isfinite, arr.ravel().tolist()))
    return bool(np.isfinite(arr).all())


def _row(value, name: str, size: int) -> np.ndarray:
    """``value`` as a (1, size) float64 copy of its own (the caller may change theirs)."""
    try:
        arr = np.array(value, dtype=np.float64, ndmin=2)
        if arr.shape != (1, size):
            arr = arr.reshape(1, -1)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name} must be {size} numbers, got {value!r}") from exc
    if arr.shape[1] != size:
        raise ValueError(f"{name} must have {size} values, got {value!r}")
    if not all(map(math.isfinite, arr.tolist()[0])):
        raise ValueError(f"{name} must be finite, got {value!r}")
    return arr


def obstacles(obs, batch: int | None = None) -> np.ndarray:
    """Obstacle centres as float64 ``(k, 2)`` (or ``(B, k, 2)`` when batch is given)."""
    if obs is None:
        obs = np.zeros((0, 2)) if batch is None else np.zeros((batch, 0, 2))
    arr = np.asarray(obs, dtype=np.float64)
    if batch is None:
        if arr.size == 0:
            arr = arr.reshape(0, 2)
        if arr.ndim != 2 or arr.shape[1] != 2:
            raise ValueError(f"obstacles must have shape (k, 2), got {arr.shape}")
    else:
        if arr.size == 0:
            arr = arr.reshape(batch, 0, 2)
        if arr.ndim == 2 and arr.shape[1] == 2:  # the same obstacles for every robot
            arr = np.broadcast_to(arr, (batch, *arr.shape))
        if arr.ndim != 3 or arr.shape[0] != batch or arr.shape[2] != 2:
            raise ValueError(f"obstacles must have shape (B={batch}, k, 2), got {arr.shape}")
    if not _all_finite(arr):
        raise ValueError(f"obstacles must be finite, got {arr[~np.isfinite(arr)][:3]!r}")
    return arr


def balls(value, batch: int) -> np.ndarray:
    """Ball centres (B, 2) m from (2,) (the same for every robot) or (B, 2), finite."""
    try:
        arr = np.array(value, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"ball must be (x, y) numbers, got {value!r}") from exc
    if arr.shape == (2,):
        arr = np.broadcast_to(arr, (batch, 2))
    if arr.shape != (batch, 2):
        raise ValueError(f"ball must be (x, y) or have shape (B={batch}, 2), got {arr.shape}")
    if not np.isfinite(arr).all():
        raise ValueError(f"ball must be finite, got {arr.tolist()}")
    return arr


def push_rows(push, k: int, has_ball: bool) -> list[int]:
    """The obstacle rows a robot may push at its goal: distinct indices into its k
    obstacles, and only with a ball (what it pushes is what contests the ball)."""
    try:
        items = list(push)
        rows = [int(j) for j in items]
        if any(isinstance(v, bool | np.bool_) or j != v for j, v in zip(rows, items, strict=True)):
            raise TypeError
    except (TypeError, ValueError) as exc:
        raise ValueError(f"push must be obstacle indices (integers), got {push!r}") from exc
    if rows and not has_ball:
        raise ValueError("push needs the ball: it names the robots contesting it")
    for j in rows:
        if not 0 <= j < k:
            raise ValueError(f"push index {j} is not an obstacle row (0..{k - 1})")
    if len(set(rows)) != len(rows):
        raise ValueError(f"push lists an obstacle twice: {rows}")
    return rows


def push_mask(push, batch: int, k: int, has_ball: bool) -> np.ndarray:
    """(B, k) booleans from (B, k) or (k,): which obstacles each robot may push at its
    goal, and only with a ball."""
    arr = np.asarray(push)
    if arr.dtype != np.bool_:
        raise ValueError(f"push must be booleans of shape (B, k) or (k,), got dtype {arr.dtype}")
    if arr.shape == (k,):
        arr = np.broadcast_to(arr, (batch, k))
    if arr.shape != (batch, k):
        raise ValueError(f"push must have shape (B={batch}, k={k}) or ({k},), got {arr.shape}")
    if arr.any() and not has_ball:
        raise ValueError("push needs the balls: it names the robots contesting them")
    return arr


def one_robot(start, goal, obs, ball, run_in_m, face, keep_out, push=()) -> tuple[np.ndarray, ...]:
    """One robot's request as the arrays a batch of one holds, each its own copy: start
    (1, 4), goal (1, 3), obstacles (1, k, 2) with the rows in ``push`` (indices) moved
    just before the ball (if any), which is last, run_in (1,) m, face hint, keep-out side
    and touch count (1,) int (a replan every frame pays for these checks, so they are
    kept to the few that name a bad value)."""
    s, g = _row(start, "start (x, y, theta, v)", 4), _row(goal, "goal (x, y, theta)", 3)
    o, touch = obstacles(obs), 0
    # the default (an empty tuple) costs no call: plan() runs every frame
    pushed = (
        push_rows(push, o.shape[0], ball is not None) if type(push) is not tuple or push else []
    )
    if pushed:
        pushed.sort()  # in obstacle order, as a batch's mask gives them
        rest = [j for j in range(o.shape[0]) if j not in pushed]
        o = o[rest + pushed]  # a copy: fancy indexing
    if ball is None:
        o = np.array(o, order="C")  # a copy of the caller's, C-ordered as the kernel reads it
    else:
        o, touch = np.concatenate([o, balls(ball, 1)]), 1 + len(pushed)
    return (
        s,
        g,
        o[None],
        run_in(run_in_m, 1),
        faces(face, 1, "face"),
        faces(keep_out, 1, "keep_out"),
        np.array([touch], dtype=np.intp),
    )


def batch_arrays(starts, goals) -> tuple[np.ndarray, np.ndarray]:
    s = np.asarray(starts, dtype=np.float64)
    g = np.asarray(goals, dtype=np.float64)
    if s.ndim != 2 or s.shape[1] != 4:
        raise ValueError(f"starts must have shape (B, 4) = (x, y, theta, v), got {s.shape}")
    if g.shape != (s.shape[0], 3):
        raise ValueError(f"goals must have shape (B={s.shape[0]}, 3), got {g.shape}")
    if not (_all_finite(s) and _all_finite(g)):
        raise ValueError("starts and goals must be finite (found NaN or inf)")
    return s, g


def run_in(value, batch: int) -> np.ndarray:
    """Run-in lengths (B,) in m: None (none), a scalar or (B,) finite values >= 0."""
    if value is None:
        return np.zeros(batch)
    if isinstance(value, int | float):
        if not (math.isfinite(value) and value >= 0):
            raise ValueError(f"run_in must be finite and >= 0 (m), got {value!r}")
        return np.array([float(value)]) if batch == 1 else np.full(batch, float(value))
    arr = np.asarray(value, dtype=np.float64)
    if arr.ndim == 0:
        arr = np.full(batch, float(arr))
    if arr.shape != (batch,):
        raise ValueError(f"run_in must be a number or have shape (B={batch},), got {arr.shape}")
    if not (np.isfinite(arr).all() and (arr >= 0).all()):
        raise ValueError(f"run_in must be finite and >= 0 (m), got {arr.tolist()}")
    return arr


_SCALAR_FACES = {v: np.array([v], dtype=np.intp) for v in (-1, 0, 1)}


def faces(value, batch: int, name: str = "faces") -> np.ndarray:
    """Face hints (or keep-out sides) (B,) in {-1, 0, +1}: None (0), a scalar or (B,)."""
    if value is None:
        return np.zeros(batch, dtype=np.intp)
    if isinstance(value, int) and value in (-1, 0, 1):
        return _SCALAR_FACES[value].copy() if batch == 1 else np.full(batch, value, dtype=np.intp)
    arr = np.asarray(value)
    if arr.ndim == 0:
        arr = np.full(batch, arr)
    if arr.shape != (batch,):
        raise ValueError(f"{name} must be a number or have shape (B={batch},), got {arr.shape}")
    out = arr.astype(np.intp)
    if not (np.array_equal(out, arr) and max(out.tolist(), default=0) <= 1
            and min(out.tolist(), default=0) >= -1):  # fmt: skip
        raise ValueError(f"{name} must be -1, 0 or +1, got {arr.tolist()}")
    return out
