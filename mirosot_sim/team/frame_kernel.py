"""A team's whole control frame in one compiled call: preparation, planning, control.

For a team whose robots all use one compiled Bézier-family planner, ``Team.frame`` calls
:func:`team_frame` instead of the three steps a frame otherwise takes (``Team.prepare``,
``plan_teams``, ``drive``): the same compiled functions in the same order on the same
arrays, so the same numbers, without the Python between them (~60 µs of a 3-a-side
frame went to packing, unpacking and dispatching three kernels that compute for ~35).
Imported only when :func:`planners.accel.enabled`.
"""

from __future__ import annotations

import numba
import numpy as np

from mirosot_sim.team import prepare_kernel
from mirosot_sim.team.prepare_kernel import prepare
from planners import accel, bezier_kernel, controller_kernel
from planners.bezier_kernel import plan
from planners.controller_kernel import command, sanitise

# the three kernels are frozen into this module's cached machine code, and what they
# depend on with them (their own guards list it)
accel.guard_cache(
    __file__,
    *(m.__file__ for m in (prepare_kernel, bezier_kernel, controller_kernel)),
    *prepare_kernel.DEPENDS,
    *bezier_kernel.DEPENDS,
)

_jit = numba.njit(cache=True, nogil=True, error_model="numpy")


@_jit
def team_frame(
    own, others, ball, side, tp, game, state, back_to, striker, idx, poses,
    faces, lam_rows, stacks, fp, ip, cfp, top_speed, dt,
    goals_out, points, trio, per, ints, ctrl, wheels,
):  # fmt: skip
    """``prepare_kernel.prepare`` (the first eleven arguments), then ``bezier_kernel.plan``
    of its requests with the faces each robot drove on last (``faces``, read only) into
    the PathBatch arrays ``goals_out`` … ``ctrl``, then ``controller_kernel.command`` of
    those paths into ``wheels`` (n, 2) rad/s, its measurements made safe by
    ``controller_kernel.sanitise`` as the controller's are. Returns what ``prepare``
    returns."""
    goals, arrive, run_in, starts, obstacles, touch, keep, striker = prepare(
        own, others, ball, side, tp, game, state, back_to, striker, idx, poses
    )
    plan(
        starts, goals, obstacles, run_in, faces, keep, touch, lam_rows, stacks, fp, ip,
        goals_out, points, trio, per, ints, ctrl,
    )  # fmt: skip
    n, M = own.shape[0], points.shape[1]
    meas = np.empty((n, 6))  # as drive() builds them
    for i in range(n):
        for c in range(4):
            meas[i, c] = starts[i, c]
        meas[i, 4] = own[i, 5]
        meas[i, 5] = arrive[i]
    sanitise(meas, top_speed)
    count = np.full(n, M, dtype=np.int64)  # rows are padded: every sample is valid
    command(
        cfp, points, trio[0], trio[1], trio[2], count, goals_out, ints[2], per[1], per[2],
        per[3], meas, dt, wheels,
    )  # fmt: skip
    return goals, arrive, run_in, starts, obstacles, touch, keep, striker
