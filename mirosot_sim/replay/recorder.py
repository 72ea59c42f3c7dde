"""Record a match frame by frame: ``Match(..., record=True)`` or ``Recorder(match)``.

The match calls ``recorder.capture(match, events)`` at the end of every ``step()``; the
recorder copies the new state into growing arrays and the plan the teams made this frame
into the row before (the state it was made from). Targets and paths are kept as float32
while recording and rounded to the stored units in one pass when they are read out:
rounding them every frame cost a match about 5 % more.
"""

from __future__ import annotations

import dataclasses
import importlib.metadata
import json
import os
import platform
from pathlib import Path
from typing import Any

import numpy as np

from mirosot_sim.replay.replay import (
    ACTION_FIELDS,
    FIELDS,
    FORMAT,
    PATH_POINTS,
    PATH_UNIT,
    TARGET_UNIT,
    VERSION,
    Replay,
)
from mirosot_sim.state import TEAMS, WorldState
from mirosot_sim.team.roles import Role
from planners import accel

ROLE_NAMES = [r.name.lower() for r in sorted(Role)]  # index = the stored role number

# drawn-only arrays, held as float32 in metres and radians until read out
_ROUNDED = {"targets": (TARGET_UNIT, 2e9), "paths": (PATH_UNIT, 32767.0)}

# the packages whose code decides how a match plays (a re-run elsewhere may differ)
PACKAGES = ("mirosot-sim", "numpy", "pymunk", "numba")


def versions(packages: tuple[str, ...] = PACKAGES) -> dict[str, str | None]:
    out: dict[str, str | None] = {"python": platform.python_version()}
    for name in packages:
        try:
            out[name] = importlib.metadata.version(name)
        except importlib.metadata.PackageNotFoundError:
            out[name] = None
    return out


def league_dict(league) -> dict[str, Any]:
    """A :class:`~mirosot_sim.config.LeagueConfig` as JSON-ready data (every value as
    loaded, defaults included)."""
    out = dataclasses.asdict(league)
    out["source"] = None if league.source is None else str(league.source)
    return out


def code_used(world) -> dict[str, str]:
    """Which code plays: the compiled kernels or the numpy reference, per part."""
    return {
        "planners": "compiled" if accel.enabled() else "numpy",
        "physics": "compiled" if world.compiled else "numpy",
    }


def match_meta(match) -> dict[str, Any]:
    """What a replay says about the match it holds: enough to play it again."""
    world = match.world
    used = {n for t in TEAMS for n in match.teams[t].planner_names}
    params = match.planner_params
    meta = {
        "format": FORMAT,
        "version": VERSION,
        "source": "match",
        "league": league_dict(world.league),
        "preset": world.league.preset.name,  # its every value: league.preset
        "team_sizes": dict(world.team_sizes),
        "seed": match.seed,
        "planners": dict(match.planners),
        "planner_params": {
            k: v for k, v in params.items() if k in used or k in ("controller", "guard")
        },
        **({"team_params": match.team_params} if match.team_params else {}),
        "control_dt": world.control_dt,
        "start_frame": world.frame,
        "path_points": PATH_POINTS,
        "roles": ROLE_NAMES,
        "code": {**code_used(world), "MIROSOT_NUMPY": os.environ.get("MIROSOT_NUMPY", "")},
        "versions": versions(),
        "platform": {"system": platform.system(), "machine": platform.machine()},
    }
    return json.loads(json.dumps(meta))  # as the file will hold it (tuples become lists)


class Recorder:
    """Records ``match`` from its current state on; ``capture`` after every step (the
    match does it once ``match.recorder`` is set); ``replay()`` or ``save(path)`` at the end.

    ``meta`` may be extended before the end (an env wrapper adds ``env``).
    """

    def __init__(self, match, path_points: int = PATH_POINTS):
        world = match.world
        self.meta = match_meta(match)
        self.meta["path_points"] = self.k = int(path_points)
        self._n = world.n_robots
        self._offset = {"blue": 0, "yellow": world.team_sizes["blue"]}
        self._buf: dict[str, np.ndarray] = {}
        self.rows = 0
        self._actions: list[np.ndarray] = []
        self._action_rows: list[int] = []
        self._grow(1024)
        self._index: dict[tuple, np.ndarray] = {}  # sample picks, per path length
        s = world.state()
        # the calls made at this instant (a kick-off) open the log
        self.events = [
            {**e.to_dict(), "row": 0} for e in match.referee.events if abs(e.t - s.t) < 1e-9
        ]
        self._append(s)

    # --- buffers ------------------------------------------------------------------------

    def _shape(self, name: str) -> tuple[int, ...]:
        dims = {"N": self._n, "K": self.k}
        return tuple(dims[d] if isinstance(d, str) else d for d in FIELDS[name].shape)

    def _grow(self, cap: int) -> None:
        for name, f in FIELDS.items():
            dtype = np.float32 if name in _ROUNDED else f.dtype
            new = np.zeros((cap, *self._shape(name)), dtype=dtype)
            if name == "roles":
                new[:] = -1
            if name in self._buf:
                new[: self.rows] = self._buf[name][: self.rows]
            self._buf[name] = new
        self._cap = cap

    def _append(self, s: WorldState) -> None:
        if self.rows == self._cap:
            self._grow(2 * self._cap)
        k, b, o = self.rows, self._buf, self._offset["yellow"]
        b["t"][k] = s.t
        b["frame"][k] = s.frame
        b["ball"][k] = s.ball
        for name, part in (("robots", s.robots), ("wheels", s.wheels), ("commands", s.commands)):
            b[name][k, :o] = part["blue"]
            b[name][k, o:] = part["yellow"]
        b["score"][k] = (s.score["blue"], s.score["yellow"])
        self.rows += 1

    # --- the match's hook -----------------------------------------------------------------

    def capture(self, match, events) -> None:
        """After a step: this frame's plan goes to the row it was made from, the new state
        and the frame's calls to a new row."""
        row = self.rows - 1
        for team in TEAMS:
            self._plan(row, team, match.teams[team].last)
        self._append(match.world.state())
        self.events.extend({**e.to_dict(), "row": self.rows - 1} for e in events)

    def record_action(self, action: np.ndarray) -> None:
        """An agent's (flattened) action, taken at the latest row (before its step)."""
        self._actions.append(np.asarray(action, dtype=np.float64).ravel())
        self._action_rows.append(self.rows - 1)

    def _plan(self, row: int, team: str, plan) -> None:
        o = self._offset[team]
        n = (self._offset["yellow"] if team == "blue" else self._n) - o
        if plan is None or n == 0 or len(plan.roles) != n:
            return  # no plan, or not one for every robot (an agent drives them)
        b = self._buf
        b["roles"][row, o : o + n] = [int(r) for r in plan.roles]
        b["targets"][row, o : o + n] = plan.goals[:, :3]
        dest = b["paths"][row]
        for batch, idx in plan.batches:
            points = getattr(batch, "points", None)
            if points is None:  # a list of Path objects: the slow way
                rows = range(len(batch)) if idx is None else idx
                for j, i in enumerate(rows):
                    dest[o + i] = self._sample(batch[j].points[None])[0]
                continue
            picked = self._sample(points, getattr(batch, "count", None))
            if idx is None:
                dest[o : o + len(picked)] = picked
            else:
                dest[o + np.asarray(idx)] = picked

    def _sample(self, points: np.ndarray, count: np.ndarray | None = None) -> np.ndarray:
        """(B, K, 2): K samples evenly spread over each path's own points (a padded batch
        holds ``count`` real samples per row)."""
        m = points.shape[1]
        if count is None:
            pick = self._index.get((m,))
            if pick is None:
                pick = self._index[(m,)] = np.rint(np.linspace(0, m - 1, self.k)).astype(int)
            return points[:, pick]
        last = np.asarray(count).reshape(-1, 1) - 1
        pick = np.rint(np.linspace(0.0, 1.0, self.k)[None] * last).astype(int)
        return np.take_along_axis(points, pick[:, :, None], axis=1)

    @property
    def action_rows(self) -> np.ndarray:
        """The row each recorded action was taken at."""
        return np.array(self._action_rows, dtype=np.int64)

    # --- the result -----------------------------------------------------------------------

    def columns(self, start: int = 0, stop: int | None = None) -> dict[str, np.ndarray]:
        """Rows ``start:stop`` of every array as the file stores them (targets and paths
        rounded to their units, the others views of the buffers)."""
        stop = self.rows if stop is None else min(stop, self.rows)
        out = {}
        for name, a in self._buf.items():
            part = a[start:stop]
            if name in _ROUNDED:
                unit, most = _ROUNDED[name]
                q = np.rint(part.astype(np.float64) / unit)
                part = np.clip(q, -most, most, out=q).astype(FIELDS[name].dtype)
            out[name] = part
        return out

    def replay(self, result: dict[str, Any] | None = None) -> Replay:
        """What has been recorded so far, as a :class:`Replay` (copies)."""
        arrays = {name: np.array(a) for name, a in self.columns().items()}
        if self._actions or "env" in self.meta:
            width = self._actions[0].size if self._actions else 0
            arrays["actions"] = (
                np.stack(self._actions) if self._actions else np.zeros((0, width))
            ).astype(ACTION_FIELDS["actions"].dtype)
            arrays["action_rows"] = self.action_rows
        meta = dict(self.meta)
        if result is not None:
            meta["result"] = result
        return Replay(meta=meta, events=list(self.events), arrays=arrays)

    def save(self, path: str | os.PathLike, result: dict[str, Any] | None = None) -> Replay:
        """Write what has been recorded to ``path`` (atomically) and return it."""
        from mirosot_sim.replay.io import save

        replay = self.replay(result)
        save(replay, Path(path))
        return replay
