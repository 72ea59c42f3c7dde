"""What a batch writes, one row per trial or game, and the CSV file that holds them.

Rows are frozen dataclasses; the file is plain CSV (floats written with ``repr``, so they
read back bit for bit; booleans ``true``/``false``, a void success empty), rewritten whole
to a temporary file and renamed into place (``os.replace``), so a run killed at any
moment leaves the last complete file.
"""

from __future__ import annotations

import csv
import dataclasses
import math
import os
import tempfile
import typing
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

# columns that hold wall-clock measurements: everything else is deterministic
TIMING_FIELDS = ("plan_us_mean", "plan_us_p95", "wall_seconds", "workers", "backend")


@dataclass(frozen=True)
class TrialRecord:
    """One scenario trial (SI units; µs for planning times). ``success`` is empty (None)
    for a void trial or one that raised (``status`` ``error``, ``error`` its traceback)."""

    key: str
    suite: str
    planner: str  # the configuration's label, e.g. bezier_like:lam=-0.8
    seed: int
    status: str  # ok | error
    success: bool | None
    outcome: str
    time_s: float  # to the target: the strike's touch, or reaching the pose
    distance_m: float
    heading_err_deg: float  # on arrival, against the target heading (either face)
    angle_deg: float  # strikes: the ball's direction against the aim
    contacts: int  # robot-robot contact episodes of the robot under test
    contact_impulse: float  # N·s, summed over them
    min_clearance_m: float  # smallest gap between its body and another robot's (0: touching)
    max_curvature: float  # 1/m, of the driven path
    plan_us_mean: float  # wall time per replan, under the run's parallel load
    plan_us_p95: float
    replans: int
    workers: int  # trials running in parallel when this one was measured
    backend: str
    error: str = ""
    preset: str = ""  # what it played under (ideal, real, a preset file's name)


@dataclass(frozen=True)
class GameRecord:
    """One tournament game between configurations ``a`` and ``b``, ``a`` playing
    ``a_colour`` (blue kicks off and starts at the -x end)."""

    key: str
    a: str
    b: str
    seed: int
    a_colour: str
    seconds: float
    status: str
    a_goals: int
    b_goals: int
    a_shots: int
    b_shots: int
    a_possession: float
    collisions: int
    sim_seconds: float
    wall_seconds: float
    workers: int
    backend: str
    error: str = ""
    preset: str = ""  # what it played under (ideal, real, a preset file's name)


def _cell(v: object) -> str:
    if v is None:
        return ""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return repr(v)
    return str(v)


def _parse(text: str, tp: object) -> object:
    if tp == bool | None:
        return None if text == "" else text == "true"
    if tp is bool:
        return text == "true"
    if tp is int:
        return int(text)
    if tp is float:
        return float(text) if text else math.nan
    return text


class ResultStore:
    """The rows of one batch, keyed by ``key``, loaded from and saved to ``path``."""

    def __init__(self, path: str | Path, row: type) -> None:
        self.path = Path(path)
        self.row = row
        self.columns = [f.name for f in dataclasses.fields(row)]
        self._types = typing.get_type_hints(row)
        self.rows: dict[str, object] = {}
        if self.path.exists():
            self._load()

    def _load(self) -> None:
        with open(self.path, newline="") as fh:
            reader = csv.DictReader(fh)
            if reader.fieldnames != self.columns:
                raise ValueError(
                    f"{self.path} holds other results (its columns differ): use another --out"
                )
            for raw in reader:
                rec = self.row(**{k: _parse(raw[k], self._types[k]) for k in self.columns})
                self.rows[rec.key] = rec

    def done(self) -> set[str]:
        """Keys of the rows that finished without raising (those are not run again)."""
        return {k for k, r in self.rows.items() if r.status == "ok"}

    def add(self, rec: object) -> None:
        self.rows[rec.key] = rec

    def ordered(self, keys: Iterable[str] = ()) -> list:
        """The rows in the order of ``keys`` (a batch's jobs), then any others."""
        first = [self.rows[k] for k in keys if k in self.rows]
        seen = {r.key for r in first}
        return first + [r for k, r in self.rows.items() if k not in seen]

    def save(self, keys: Iterable[str] = ()) -> None:
        """Write every row atomically: a temporary file beside the target, then a rename."""
        self.path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=self.path.parent, prefix=".results-", suffix=".csv")
        os.fchmod(fd, 0o644)  # mkstemp makes it private; results are for sharing
        try:
            with os.fdopen(fd, "w", newline="") as fh:
                w = csv.writer(fh)
                w.writerow(self.columns)
                for rec in self.ordered(keys):
                    w.writerow([_cell(getattr(rec, c)) for c in self.columns])
                fh.flush()
                os.fsync(fh.fileno())
            os.replace(tmp, self.path)
        except BaseException:
            Path(tmp).unlink(missing_ok=True)
            raise


def write_text_atomic(path: str | Path, text: str) -> None:
    """``text`` to ``path`` through a temporary file and a rename."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}-")
    os.fchmod(fd, 0o644)
    try:
        with os.fdopen(fd, "w") as fh:
            fh.write(text)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
