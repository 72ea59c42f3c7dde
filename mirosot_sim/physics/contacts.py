"""Who touched whom during a step, from pymunk's collision callbacks.

Robot-robot and robot-ball contacts are recorded as they begin and end (pymunk calls
``begin`` and ``separate`` once per contact, at the substep they happen, so a touch
shorter than a control frame is not missed). Robot-robot impulses are read once a frame
for all contacts at once (``pymunk.batch``): the impulse of the frame's last substep,
times the substeps. (A Python ``post_solve`` callback, called every substep for every
contact, cost a pushing match more than its whole physics.) Shapes carry an ``entity``
attribute: the robot's index (blue first), or :data:`BALL`. The log and the callbacks
are plain picklable objects, so a pickled space (``World.copy``) keeps them and each
copy logs on its own.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from types import MappingProxyType

import numpy as np

BALL = -1


class ContactLog:
    """What happened since the last :meth:`take` (filled by the callbacks below)."""

    def __init__(self) -> None:
        self.clear()
        self.touching: set[tuple[int, int]] = set()  # robot pairs (i < j) in contact now
        # world time at the start of the current substep (s), in an array that a compiled
        # substep loop writes (physics.ccall)
        self.clock = np.zeros(1)

    @property
    def t(self) -> float:
        return float(self.clock[0])

    @t.setter
    def t(self, value: float) -> None:
        self.clock[0] = value

    def clear(self) -> None:
        self.begins: list[tuple[int, int, float]] = []  # (a, b, t): a < b, or (BALL, robot)
        self.ends: list[tuple[int, int, float]] = []
        self.impulse: dict[tuple[int, int], float] = {}  # N·s per robot pair this step

    def take(self) -> Contacts:
        """The contacts since the last call, as a snapshot; the log starts afresh."""
        if not (self.begins or self.ends or self.impulse or self.touching):
            return NO_CONTACTS  # the usual frame: nothing touched (the log is clear)
        out = Contacts(
            begins=tuple(self.begins),
            ends=tuple(self.ends),
            impulse=dict(self.impulse),
            touching=frozenset(self.touching),
        )
        self.clear()
        return out


@dataclass(frozen=True)
class Contacts:
    """Contacts during the last ``World.step``: ``begins`` and ``ends`` as (a, b, t) with
    a < b robot indices (blue first) or a = :data:`BALL` for the ball, t the world time (s)
    of the substep; ``impulse`` N·s summed per robot pair; ``touching`` robot pairs in
    contact at the end."""

    begins: tuple[tuple[int, int, float], ...] = ()
    ends: tuple[tuple[int, int, float], ...] = ()
    impulse: dict[tuple[int, int], float] | None = None  # N·s, estimated (see the module)
    touching: frozenset[tuple[int, int]] = frozenset()

    def ball_touches(self) -> list[int]:
        """Robots whose contact with the ball began during the step, in order."""
        return [b for a, b, _ in self.begins if a == BALL]


# a step in which nothing touched (shared: its impulses a read-only mapping)
NO_CONTACTS = Contacts(impulse=MappingProxyType({}))  # type: ignore[arg-type]


def _pair(arbiter) -> tuple[int, int]:
    a, b = arbiter.shapes[0].entity, arbiter.shapes[1].entity
    return (a, b) if a < b else (b, a)


def robot_begin(arbiter, space, log: ContactLog) -> None:
    pair = _pair(arbiter)
    log.touching.add(pair)
    log.begins.append((*pair, log.t))


def robot_separate(arbiter, space, log: ContactLog) -> None:
    pair = _pair(arbiter)
    log.touching.discard(pair)
    log.ends.append((*pair, log.t))


class ImpulseReader:
    """Reads every robot-robot contact's impulse in one batched call (per frame)."""

    def __init__(self, space, robot_ids: list[int]) -> None:
        import pymunk.batch as pb

        F = pb.ArbiterFields
        self._pb, self._space, self._buf = pb, space, pb.Buffer()
        self._fields = F.BODY_A_ID | F.BODY_B_ID | F.TOTAL_IMPULSE
        layout = pb.get_arbiter_layout(self._fields)
        self._ia, self._ib = layout[F.BODY_A_ID][0], layout[F.BODY_B_ID][0]
        self._jx = layout[F.TOTAL_IMPULSE][0]
        self._int_stride, self._float_stride = layout.int_stride, layout.float_stride
        self._index = {body: i for i, body in enumerate(robot_ids)}

    def add(self, log: ContactLog, scale: float) -> None:
        """Add each touching robot pair's impulse (N·s), times ``scale``, to the log."""
        if not log.touching:
            return
        buf = self._buf
        buf.clear()
        self._pb.get_space_arbiters(self._space, self._fields, buf)
        ints = memoryview(buf.int_buf()).cast("Q")
        floats = memoryview(buf.float_buf()).cast("d")
        index = self._index
        for k in range(len(ints) // self._int_stride):
            a = index.get(ints[k * self._int_stride + self._ia])
            b = index.get(ints[k * self._int_stride + self._ib])
            if a is None or b is None:
                continue
            jx = floats[k * self._float_stride + self._jx]
            jy = floats[k * self._float_stride + self._jx + 1]
            pair = (a, b) if a < b else (b, a)
            log.impulse[pair] = log.impulse.get(pair, 0.0) + scale * (jx * jx + jy * jy) ** 0.5


def ball_begin(arbiter, space, log: ContactLog) -> None:
    log.begins.append((*_pair(arbiter), log.t))


def ball_separate(arbiter, space, log: ContactLog) -> None:
    log.ends.append((*_pair(arbiter), log.t))


def install(space, log: ContactLog, ball_type: int, robot_type: int) -> None:
    """Register the callbacks on a space, logging into ``log``."""
    space.on_collision(
        robot_type,
        robot_type,
        begin=robot_begin,
        separate=robot_separate,
        data=log,
    )
    space.on_collision(ball_type, robot_type, begin=ball_begin, separate=ball_separate, data=log)


def log_of(space, robot_type: int) -> ContactLog:
    """The log a space's callbacks write to (after unpickling, the copy's own)."""
    return space._handlers[(robot_type, robot_type)].data["begin"]


class EpisodeCounter:
    """Counts contact episodes per pair: a contact that begins again within ``hold`` s of
    its end continues the same episode (pymunk reports a pushing contact that chatters
    as many short ones)."""

    def __init__(self, hold: float = 0.25) -> None:
        self.hold = hold
        self._ended: dict[tuple[int, int], float] = {}  # pair -> time its contact ended
        self._open: set[tuple[int, int]] = set()

    def update(self, contacts: Contacts) -> list[tuple[int, int]]:
        """The pairs whose new episodes began in this step, in order."""
        new = []
        events = sorted(
            [(t, 0, (a, b)) for a, b, t in contacts.begins]
            + [(t, 1, (a, b)) for a, b, t in contacts.ends]
        )
        for t, kind, pair in events:
            if kind == 0:
                if pair not in self._open and t - self._ended.get(pair, -math.inf) > self.hold:
                    new.append(pair)
                self._open.add(pair)
            else:
                self._open.discard(pair)
                self._ended[pair] = t
        return new
