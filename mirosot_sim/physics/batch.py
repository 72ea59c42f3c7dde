"""Read and write every body of a space in one C call each.

This is ``pymunk.batch`` with its per-call set-up (a cffi struct allocated on every call)
hoisted out of the physics loop, which runs eight times per control frame. It uses pymunk's
own cffi handles; where those are missing it falls back to the public ``pymunk.batch``.
"""

from __future__ import annotations

from functools import partial

import numpy as np
import pymunk
import pymunk.batch as pb


class BodyIO:
    """Batched reads into a numpy view and batched writes from a numpy array."""

    def __init__(
        self,
        space: pymunk.Space,
        read_fields: pb.BodyFields,
        write_fields: pb.BodyFields,
        write_from: np.ndarray,
        fast: bool = True,
    ) -> None:
        self.space, self.read_fields, self.write_fields = space, read_fields, write_fields
        self._get, self._set = pb.Buffer(), pb.Buffer()
        self._set.set_float_buf(write_from.reshape(-1))  # zero-copy: writes read this array
        self.fast = False
        if fast:
            try:
                from pymunk._chipmunk_cffi import ffi, lib

                rd, wr = ffi.new("pmBatchedData *"), ffi.new("pmBatchedData *")
                for data, fields, buf in (
                    (rd, read_fields, self._get),
                    (wr, write_fields, self._set),
                ):
                    data.fields = fields.value
                    data.floatArray = buf._float_arr
                    data.intArray = buf._int_arr
                self._rd, self._wr = rd, wr
                self._get_fn = ffi.addressof(lib, "pmSpaceBodyGetIteratorFuncBatched")
                self._set_fn = ffi.addressof(lib, "pmSpaceBodySetIteratorFuncBatched")
                self._each, self._cspace = lib.cpSpaceEachBody, space._space
                self._get_arr, self._set_arr = self._get._float_arr, self._set._float_arr
                self.fast = True
            except (ImportError, AttributeError):
                pass
        self.read()
        self.view = np.frombuffer(self._get.float_buf())
        self.columns, self.stride = read_layout(read_fields)

    def read(self) -> None:
        """Refill ``self.view`` with the read fields of every body."""
        if self.fast:
            self._get_arr.num = 0
            self._each(self._cspace, self._get_fn, self._rd)
        else:
            self._get.clear()
            pb.get_space_bodies(self.space, self.read_fields, self._get)

    def write(self) -> None:
        """Write the write fields of every body from ``write_from``."""
        if self.fast:
            arr = self._set_arr
            full = arr.num
            arr.num = 0  # the setter walks the array from its start
            self._each(self._cspace, self._set_fn, self._wr)
            arr.num = full
        else:
            pb.set_space_bodies(self.space, self.write_fields, self._set)


def read_layout(fields: pb.BodyFields) -> tuple[dict[pb.BodyFields, int], int]:
    """Column of each field in a batch record, and the record length (floats).

    pymunk 7.4 packs fields in its own order and says where (``get_body_layout``); 7.3
    packed them in flag order.
    """
    floats = [
        (pb.BodyFields.POSITION, 2), (pb.BodyFields.ANGLE, 1), (pb.BodyFields.VELOCITY, 2),
        (pb.BodyFields.ANGULAR_VELOCITY, 1), (pb.BodyFields.FORCE, 2), (pb.BodyFields.TORQUE, 1),
    ]  # fmt: skip
    get_layout = getattr(pb, "get_body_layout", None)
    if get_layout is not None:
        layout = get_layout(fields)
        return {f: layout[f][0] for f, _ in floats if f in fields}, layout.float_stride
    columns, at = {}, 0
    for f, width in floats:
        if f in fields:
            columns[f] = at
            at += width
    return columns, at


# what Space.step does besides stepping, when there is any of it
PENDING = ("_bodies_to_check", "_add_later", "_remove_later", "_post_step_callbacks")


class SpaceStepper:
    """``space.step`` without its per-call Python bookkeeping, for a space stepped many
    times a frame (~2 µs a step of a ~6 µs step).

    pymunk's ``Space.step`` checks new bodies' masses, locks the space, calls chipmunk,
    then adds, removes and calls back what the step's callbacks deferred. A run of steps
    goes straight to chipmunk only when nothing is pending (no new bodies to check,
    nothing deferred, no post-step callbacks) and pymunk's handles are there; the space
    stays locked over the run, as it is over one step, and leaving the run does what a
    callback deferred meanwhile, as ``Space.step`` would have after its step.
    """

    def __init__(self, space: pymunk.Space, fast: bool = True) -> None:
        self.space = space
        self._run = False
        self.step = None  # the C step, (cpSpace *, dt), when the handles are there
        if fast and not getattr(space, "threaded", False):
            try:
                from pymunk._chipmunk_cffi import lib

                self._cspace = space._space
                for name in PENDING + ("_removed_shapes", "_locked"):
                    getattr(space, name)  # the attributes this relies on
                self.step = lib.cpSpaceStep
            except (ImportError, AttributeError):
                self.step = None

    @property
    def direct(self) -> bool:
        """Inside a run (``with``) that goes straight to chipmunk's step."""
        return self._run

    def _pending(self) -> bool:
        s = self.space
        return bool(s._bodies_to_check or s._add_later or s._remove_later or s._post_step_callbacks)

    def __enter__(self):
        """The step function, called with dt (s), for a run of steps (``with stepper as
        step:``)."""
        if self.step is None or self._pending():
            self._run = False
            return self.space.step
        self.space._locked = True
        self._run = True
        return partial(self.step, self._cspace)

    def __exit__(self, *exc) -> None:
        """After the run: unlock, and do what was deferred (as ``Space.step`` would)."""
        if not self._run:
            return
        self._run = False
        s = self.space
        s._locked = False
        s._removed_shapes.clear()
        if s._add_later or s._remove_later or s._post_step_callbacks:
            s.add(*s._add_later)
            s._add_later.clear()
            while s._remove_later:
                s.remove(s._remove_later.popitem()[0])
            for callback in list(s._post_step_callbacks.values()):
                callback(s)
            s._post_step_callbacks.clear()
