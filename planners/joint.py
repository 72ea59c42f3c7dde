"""Several planning requests in as few vectorised calls as their planners allow.

At a match's sizes a planner's cost is per call, not per robot, so the two teams'
robots are planned together whenever their planners can share a call (the Bézier
planners can when their configs differ only in λ).
"""

from __future__ import annotations

from collections.abc import Sequence

from .base import Request, make_request
from .path import PathBatch


def plan_together(requests: Sequence[tuple]) -> list[PathBatch]:
    """One PathBatch per request (planner, starts (B, 4), goals (B, 3), obstacles (B, k, 2)
    [, run_in (B,) [, faces (B,)]]) or (planner, Request) (already validated), in order;
    requests with equal ``planner.joint_key()`` and k are planned in one call, with
    exactly the result of planning them apart."""
    out: list[PathBatch | None] = [None] * len(requests)
    groups: dict[tuple, list[tuple[int, object, object]]] = {}
    for i, (planner, *arrays) in enumerate(requests):
        req = (
            arrays[0]
            if len(arrays) == 1 and isinstance(arrays[0], Request)
            else (make_request(*arrays))
        )
        key = planner.joint_key()
        if key is None or len(req) == 0:
            out[i] = planner._plan_arrays(req)
        else:
            groups.setdefault((key, req.obstacles.shape[1]), []).append((i, planner, req))
    for members in groups.values():
        if len(members) == 1:
            i, planner, req = members[0]
            out[i] = planner._plan_arrays(req)
            continue
        batches = type(members[0][1])._plan_joint([(p, r) for _, p, r in members])
        for (i, _, _), batch in zip(members, batches, strict=True):
            out[i] = batch
    return out  # type: ignore[return-value]
