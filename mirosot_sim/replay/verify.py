"""Verify a replay: play its match again from the metadata and compare every row.

A match replay is re-run from its league, team sizes, seed, planners and parameters; an
env episode through ``gymnasium.make`` with the episode's reset seed and its recorded
actions. Rows are compared bit for bit (floats by their IEEE bits), and the event logs
call for call; the first difference found is reported with its row and field.
"""

from __future__ import annotations

import importlib
import platform
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from mirosot_sim.replay.recorder import Recorder, code_used, versions
from mirosot_sim.replay.replay import FIELDS, Replay

COLUMNS = {
    "ball": ("x", "y", "vx", "vy"),
    "robots": ("x", "y", "theta", "vx", "vy", "omega"),
    "wheels": ("left", "right"),
    "commands": ("left", "right"),
    "targets": ("x", "y", "theta"),
    "score": ("blue", "yellow"),
}
CHUNK = 600  # rows re-run between comparisons (a mismatch stops the run soon after)


class CannotRerun(Exception):
    """The replay holds no way to play its match again here; the message says why."""


@dataclass(frozen=True)
class Difference:
    """The first place where the re-run and the replay part."""

    row: int
    t: float
    field: str
    recorded: Any
    rerun: Any

    def __str__(self) -> str:
        return (
            f"row {self.row} (t = {self.t:.4f} s): {self.field}: replay {self.recorded!r}, "
            f"re-run {self.rerun!r}"
        )


@dataclass(frozen=True)
class Verdict:
    rows: int  # rows found identical
    events: int  # events found identical
    difference: Difference | None

    @property
    def identical(self) -> bool:
        return self.difference is None


# --- what differs from when the replay was made -------------------------------------------


def environment_notes(meta: dict[str, Any], code: dict[str, str]) -> list[str]:
    """One line per way this machine's code differs from the one that made the replay
    (versions, compiled or numpy code, platform); ``code`` is what runs here."""
    notes = []
    here = versions(tuple(k for k in meta.get("versions", {}) if k != "python"))
    for name, then in meta.get("versions", {}).items():
        now = here.get(name)
        if then != now:
            notes.append(f"the replay was made with {name} {then}; this is {name} {now}")
    for part, then in meta.get("code", {}).items():
        if part in code and code[part] != then:
            notes.append(
                f"the replay's {part} ran {then} code; here they run {code[part]} "
                f"(MIROSOT_NUMPY=1 selects numpy)"
            )
    made = meta.get("platform", {})
    now_platform = {"system": platform.system(), "machine": platform.machine()}
    if made and made != now_platform:
        notes.append(
            f"the replay was made on {made.get('system')} {made.get('machine')}; this is "
            f"{now_platform['system']} {now_platform['machine']}"
        )
    return notes


# --- re-running ---------------------------------------------------------------------------


class _MatchRerun:
    """The replay's match, built as ``Match.from_config`` builds it, recording from the
    frame the replay starts at."""

    def __init__(self, replay: Replay):
        from mirosot_sim.match import Match
        from mirosot_sim.physics import World

        meta = replay.meta
        sizes = replay.team_sizes
        world = World(replay.league, blue=sizes["blue"], yellow=sizes["yellow"])
        world.reset(seed=meta["seed"])
        self.match = Match(
            world,
            meta["planners"],
            seed=meta["seed"],
            planner_params=meta["planner_params"],
            team_params=meta.get("team_params"),
        )
        while world.frame < meta.get("start_frame", 0) and not self.match.finished:
            self.match.step()
        self.recorder = Recorder(self.match, path_points=meta["path_points"])
        self.match.recorder = self.recorder
        self.code = code_used(world)

    def advance(self) -> bool:
        if self.match.finished:
            return False
        self.match.step()
        return True


class _EnvRerun:
    """The replay's env episode: ``gymnasium.make`` from its spec, reset with its seed,
    stepped with its actions, recorded by the same wrapper."""

    def __init__(self, replay: Replay):
        env_meta = replay.meta.get("env") or {}
        env_id = env_meta.get("id")
        if not env_id:
            raise CannotRerun(
                "the episode's env has no registered id (gymnasium spec): it cannot be made again"
            )
        if env_meta.get("reset_seed") is None:
            raise CannotRerun(
                "the episode was reset without a seed, so its randomness came from earlier "
                "episodes: it cannot be re-run alone (reset with a seed to make it verifiable)"
            )
        if env_meta.get("kwargs") is None:
            raise CannotRerun(f"env {env_id}'s arguments were not JSON data: cannot make it again")
        import gymnasium

        from mirosot_sim.replay.wrapper import RecordReplay

        try:
            if env_id not in gymnasium.registry and env_meta.get("module"):
                importlib.import_module(env_meta["module"])  # registers its envs
            base = gymnasium.make(env_id, **env_meta["kwargs"])
        except (ImportError, gymnasium.error.Error) as exc:
            raise CannotRerun(
                f"env {env_id} cannot be made here ({' '.join(str(exc).split())})"
            ) from None
        self.env = RecordReplay(base, directory=None, path_points=replay.meta["path_points"])
        self.env.reset(seed=env_meta["reset_seed"], options=env_meta.get("reset_options"))
        self.recorder = self.env.recorder
        self.space = self.env.action_space
        self.actions = replay.arrays["actions"]
        self.step = 0
        self.done = False
        self.code = code_used(self.env.unwrapped.match.world)

    def advance(self) -> bool:
        if self.done or self.step >= len(self.actions):
            return False
        from gymnasium.spaces import unflatten

        action = unflatten(self.space, self.actions[self.step])
        _, _, terminated, truncated, _ = self.env.step(action)
        self.step += 1
        self.done = terminated or truncated
        return True


def rerun(replay: Replay):
    """Something that plays the replay's match again: ``.recorder``, ``.advance()``."""
    if replay.meta.get("source") == "env":
        return _EnvRerun(replay)
    if replay.meta.get("source") != "match":
        raise CannotRerun(f"unknown replay source {replay.meta.get('source')!r}")
    return _MatchRerun(replay)


# --- comparing ----------------------------------------------------------------------------


def _bits(a: np.ndarray) -> np.ndarray:
    """(rows, C) values comparable bit for bit (NaN equals itself, -0.0 is not 0.0)."""
    a = a.reshape(a.shape[0], -1)
    return a.view(np.uint64) if a.dtype.kind == "f" else a


_PER_ROBOT = {"robots": 6, "wheels": 2, "commands": 2, "roles": 1, "targets": 3}


def _field_name(name: str, col: int, sizes: dict[str, int], k: int) -> str:
    """Column ``col`` of a (rows, C) flattened array, in words: "robots yellow 2 vx"."""
    if name in ("t", "frame"):
        return name
    if name in ("ball", "score"):
        return f"{name} {COLUMNS[name][col]}"
    robot, sub = divmod(col, 2 * k if name == "paths" else _PER_ROBOT[name])
    team = "blue" if robot < sizes["blue"] else "yellow"
    where = f"{name} {team} {robot if team == 'blue' else robot - sizes['blue']}"
    if name == "roles":
        return where
    if name == "paths":
        point, axis = divmod(sub, 2)
        return f"{where} point {point} {'xy'[axis]}"
    return f"{where} {COLUMNS[name][sub]}"


def first_difference(
    recorded: dict[str, np.ndarray],
    rerun: dict[str, np.ndarray],
    start: int,
    stop: int,
    sizes: dict[str, int],
    k: int,
) -> Difference | None:
    """The earliest differing row in ``start:stop`` (ties: the first field of FIELDS);
    ``sizes`` the team sizes and ``k`` the path points, to name the field."""
    best: Difference | None = None
    for name in FIELDS:
        a = _bits(recorded[name][start:stop])
        b = _bits(rerun[name][start:stop])
        rows = np.flatnonzero((a != b).any(axis=1))
        if not rows.size or (best is not None and start + rows[0] >= best.row):
            continue
        row = int(rows[0])
        col = int(np.flatnonzero(a[row] != b[row])[0])
        va = recorded[name][start + row].reshape(-1)[col].item()
        vb = rerun[name][start + row].reshape(-1)[col].item()
        field = _field_name(name, col, sizes, k)
        best = Difference(start + row, float(recorded["t"][start + row]), field, va, vb)
    return best


def _event_difference(recorded: list, rerun: list, upto: int, t: np.ndarray):
    """The first call (made before row ``upto``) on which the two logs disagree."""
    mine = [e for e in recorded if e["row"] < upto]
    theirs = [e for e in rerun if e["row"] < upto]
    for i in range(max(len(mine), len(theirs))):
        a = mine[i] if i < len(mine) else None
        b = theirs[i] if i < len(theirs) else None
        if a != b:
            row = min(e["row"] for e in (a, b) if e is not None)
            return Difference(row, float(t[row]), f"event {i}", a, b)
    return None


def verify(
    replay: Replay,
    progress: Callable[[int], None] | None = None,
    notes: Callable[[list[str]], None] | None = None,
    run=None,
) -> Verdict:
    """Re-run ``replay``'s match and compare it row by row; ``notes`` first receives how
    this machine's code differs from the replay's, ``progress`` the rows checked so far;
    ``run``: a :func:`rerun` of it already built. Raises :class:`CannotRerun` when the
    replay holds no way to play its match again."""
    run = rerun(replay) if run is None else run
    if notes is not None:
        notes(environment_notes(replay.meta, run.code))
    rec, total, sizes = run.recorder, len(replay), replay.team_sizes
    checked = 0
    while True:
        target = min(total, rec.rows + CHUNK)
        going = True
        while rec.rows < target and (going := run.advance()):
            pass
        ended = rec.rows >= total or not going
        # a row's plan arrives with the next step: compare the last row only at the end
        upto = min(rec.rows if ended else rec.rows - 1, total)
        ours = rec.columns(0, upto)
        diff = first_difference(replay.arrays, ours, checked, upto, sizes, rec.k)
        event = _event_difference(replay.events, rec.events, upto, replay.t)
        if event is not None and (diff is None or event.row <= diff.row):
            diff = event
        if diff is None and ended and rec.rows < total:
            diff = Difference(
                rec.rows,
                float(replay.t[rec.rows]),
                "length",
                f"{total} rows",
                f"the re-run stopped after {rec.rows} rows",
            )
        if (
            diff is None
            and ended
            and "action_rows" in replay.arrays
            and not np.array_equal(rec.action_rows, replay.arrays["action_rows"])
        ):  # as many frames per action as when it was recorded
            diff = Difference(0, replay.start, "action_rows", "as recorded", "other rows")
        if diff is not None:
            good = sum(1 for e in replay.events if e["row"] < diff.row)
            return Verdict(rows=diff.row, events=good, difference=diff)
        checked = upto
        if progress is not None:
            progress(checked)
        if ended:
            return Verdict(rows=total, events=len(replay.events), difference=None)
