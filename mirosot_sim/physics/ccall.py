"""Chipmunk's step and batched body access called from compiled code (numba).

A control frame is eight physics substeps, each a write of every body's velocity, a
chipmunk step and a read of every body's state. From Python each of those is a call
through cffi with its own bookkeeping (~2 µs a substep besides chipmunk's own work);
:func:`substeps` runs the whole frame's loop in one compiled call, calling chipmunk's
C functions through their addresses. The addresses come from pymunk's own cffi handles
(:class:`Handles`); where those are missing the world keeps its Python loop.

The C functions called are ``cpSpaceStep`` and ``cpSpaceEachBody`` with pymunk's
batched getter and setter, exactly what ``SpaceStepper`` and ``BodyIO`` call. A step
still calls pymunk's collision callbacks (Python, through cffi, which holds the GIL:
these kernels never release it).
"""

from __future__ import annotations

import numba
import numpy as np
from llvmlite import ir
from numba import types
from numba.extending import intrinsic

from mirosot_sim.physics import kernels
from planners.accel import guard_cache

# kernels' functions are frozen into this module's cached machine code
guard_cache(__file__, kernels.__file__)

_jit = numba.njit(cache=True, error_model="numpy")  # not nogil: the callbacks need the GIL


@intrinsic
def _call_pd(typingctx, fn, p, d):
    """Call the C function at address fn as void f(void *p, double d)."""
    sig = types.void(types.intp, types.intp, types.float64)

    def codegen(context, builder, signature, args):
        vp = ir.IntType(8).as_pointer()
        fnty = ir.FunctionType(ir.VoidType(), [vp, ir.DoubleType()])
        f = builder.inttoptr(args[0], fnty.as_pointer())
        builder.call(f, [builder.inttoptr(args[1], vp), args[2]])
        return context.get_dummy_value()

    return sig, codegen


@intrinsic
def _call_ppp(typingctx, fn, a, b, c):
    """Call the C function at address fn as void f(void *a, void *b, void *c)."""
    sig = types.void(types.intp, types.intp, types.intp, types.intp)

    def codegen(context, builder, signature, args):
        vp = ir.IntType(8).as_pointer()
        fnty = ir.FunctionType(ir.VoidType(), [vp, vp, vp])
        f = builder.inttoptr(args[0], fnty.as_pointer())
        ptrs = [builder.inttoptr(x, vp) for x in args[1:]]
        builder.call(f, ptrs)
        return context.get_dummy_value()

    return sig, codegen


# Handles.ptrs: [cpSpaceStep, cpSpaceEachBody, the space, batched getter, its data,
# batched setter, its data]
P_STEP, P_EACH, P_SPACE, P_GET, P_GET_DATA, P_SET, P_SET_DATA = range(7)


class Handles:
    """The C addresses of one space's step and batched body access (``ptrs``, int64) and
    the two batch arrays' element counts as int32 views (``counts`` [read, write]), or
    ``ok`` False where pymunk's cffi handles are not there."""

    def __init__(self, space, io) -> None:
        self.ok = False
        self.io = io  # the handles are this BodyIO's buffers
        try:
            from pymunk._chipmunk_cffi import ffi, lib

            if not io.fast or ffi.offsetof("pmFloatArray", "num") != 0:
                return  # not the batch arrays this reads (their count first, an int)
            if ffi.typeof("pmFloatArray").fields[0][1].type != ffi.typeof("int"):
                return

            def addr(x) -> int:
                return int(ffi.cast("uintptr_t", x))

            self.ptrs = np.array(
                [
                    addr(ffi.addressof(lib, "cpSpaceStep")),
                    addr(ffi.addressof(lib, "cpSpaceEachBody")),
                    addr(space._space),
                    addr(io._get_fn),
                    addr(io._rd),
                    addr(io._set_fn),
                    addr(io._wr),
                ],
                dtype=np.int64,
            )
            # pmFloatArray starts with its int count: a view of it, kept alive with the
            # arrays (the buffers own them)
            self._bufs = [ffi.buffer(a, ffi.sizeof("int")) for a in (io._get_arr, io._set_arr)]
            self.counts = [np.frombuffer(b, dtype=np.int32) for b in self._bufs]
            self.ok = True
        except (ImportError, AttributeError, TypeError):
            self.ok = False


@_jit
def _write(ptrs, count):
    full = count[0]
    count[0] = 0  # the setter walks the array from its start
    _call_ppp(ptrs[P_EACH], ptrs[P_SPACE], ptrs[P_SET], ptrs[P_SET_DATA])
    count[0] = full


@_jit
def _read(ptrs, count):
    count[0] = 0
    _call_ppp(ptrs[P_EACH], ptrs[P_SPACE], ptrs[P_GET], ptrs[P_GET_DATA])


@_jit
def substeps(ptrs, get_count, set_count, snap, cols, dt, rims, vel, clock, t0):
    """A frame's substeps for the ideal drive: per substep the write buffer ``vel``
    filled (``kernels.substep_velocities`` with ``rims[j]``), written, the space stepped
    by dt s with ``clock[0]`` the substep's start time (the contact log's), and every
    body read back into ``snap``. ``cols``: snap's [angle, angular velocity, velocity]
    columns."""
    ca, co, cv = cols[0], cols[1], cols[2]
    for j in range(rims.shape[0]):
        kernels.substep_velocities(snap, ca, co, cv, dt, rims[j], vel)
        _write(ptrs, set_count)
        clock[0] = t0 + j * dt
        _call_pd(ptrs[P_STEP], ptrs[P_SPACE], dt)
        _read(ptrs, get_count)


@_jit
def loaded_substeps(ptrs, get_count, set_count, snap, kcols, params, wheel, cmd, per_wheel,
                    out, clock, t0, k):  # fmt: skip
    """``substeps`` for the torque drive: ``kernels.loaded_substep`` fills ``out``."""
    dt = params[0]
    for j in range(k):
        kernels.loaded_substep(snap, kcols, params, wheel, cmd, per_wheel, out)
        _write(ptrs, set_count)
        clock[0] = t0 + j * dt
        _call_pd(ptrs[P_STEP], ptrs[P_SPACE], dt)
        _read(ptrs, get_count)
