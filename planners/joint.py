"""Several planning requests in as few vectorised calls as their planners allow.

At a match's sizes a planner's cost is per call, not per robot, so the two teams'
robots are planned together whenever their planners can share a call (the Bézier
planners can when their configs differ only in λ).
"""

from __future__ import annotations

from collections.abc import Sequence

from . import _validate
from .path import PathBatch


def plan_together(requests: Sequence[tuple]) -> list[PathBatch]:
    """One PathBatch per request (planner, starts (B, 4), goals (B, 3), obstacles (B, k, 2)),
    in order; requests with equal ``planner.joint_key()`` and k are planned in one call."""
    out: list[PathBatch | None] = [None] * len(requests)
    groups: dict[tuple, list[tuple[int, tuple]]] = {}
    for i, (planner, starts, goals, obstacles) in enumerate(requests):
        s, g = _validate.batch_arrays(starts, goals)
        o = _validate.obstacles(obstacles, batch=s.shape[0])
        key = planner.joint_key()
        if key is None or s.shape[0] == 0:
            out[i] = planner._plan_arrays(s, g, o)
        else:
            groups.setdefault((key, o.shape[1]), []).append((i, (planner, s, g, o)))
    for members in groups.values():
        if len(members) == 1:
            i, (planner, s, g, o) = members[0]
            out[i] = planner._plan_arrays(s, g, o)
            continue
        batches = type(members[0][1][0])._plan_joint([part for _, part in members])
        for (i, _), batch in zip(members, batches, strict=True):
            out[i] = batch
    return out  # type: ignore[return-value]
