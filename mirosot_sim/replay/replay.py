"""A recorded match in memory: per-frame arrays, the event log and the metadata.

Row k of every per-frame array is one control frame: the world's state at the end of
world frame ``frame[k]`` (after any referee placement), and the plan each team made from
that state for the next frame (``roles`` -1: no plan, e.g. the last row). The arrays, their
units and encodings are :data:`FIELDS` (``N`` robots, blue first; ``K`` path points;
``A`` an env's flattened action size); ``README.md`` lists them too.
"""

from __future__ import annotations

import bisect
import dataclasses
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from mirosot_sim.config import LeagueConfig
from mirosot_sim.config.fields import from_table
from mirosot_sim.frame import Frame, latest_call
from mirosot_sim.state import TEAMS, WorldState

FORMAT = "mirosot-replay"
VERSION = 1
SUFFIX = ".mrsreplay"
TARGET_UNIT = 1e-4  # targets are stored in 0.1 mm and 0.1 mrad
PATH_UNIT = 1e-3  # path points are stored in mm
PATH_POINTS = 8  # points kept of each planned path (evenly spread along its samples)


@dataclass(frozen=True)
class Field:
    dtype: str
    shape: tuple  # per row; "N", "K", "A" stand for the sizes named above
    codec: str
    doc: str


FIELDS: dict[str, Field] = {
    "t": Field("<f8", (), "xor", "world time, s"),
    "frame": Field("<i8", (), "delta", "world control frame number"),
    "ball": Field("<f8", (4,), "xor", "ball [x, y, vx, vy], m and m/s"),
    "robots": Field("<f8", ("N", 6), "xor", "robots [x, y, θ, vx, vy, ω], m, rad, m/s, rad/s"),
    "wheels": Field("<f8", ("N", 2), "xor", "actual wheel speeds [left, right], rad/s"),
    "commands": Field("<f8", ("N", 2), "xor", "wheel set-points [left, right], rad/s"),
    "score": Field("<i2", (2,), "delta", "goals [blue, yellow]"),
    "roles": Field("<i1", ("N",), "delta", "role: index into meta roles, -1 none"),
    "targets": Field("<i4", ("N", 3), "delta", "target pose [x, y, θ], 0.1 mm and 0.1 mrad"),
    "paths": Field("<i2", ("N", "K", 2), "delta", "planned path, K points [x, y], mm"),
}
# an env episode's agent actions, in the order taken
ACTION_FIELDS: dict[str, Field] = {
    "actions": Field("<f8", ("A",), "xor", "the env's action, flattened (gymnasium)"),
    "action_rows": Field("<i8", (), "delta", "the row each action was taken at"),
}


def league_from_dict(table: dict[str, Any]) -> LeagueConfig:
    """The :class:`~mirosot_sim.config.LeagueConfig` a replay's metadata holds (checked as
    a config file would be)."""
    table = dict(table)
    source = table.pop("source", None)
    cfg = from_table(LeagueConfig, table, "the replay's league")
    return dataclasses.replace(cfg, source=None if source is None else Path(source))


class ReplayError(ValueError):
    """A file that is not a readable replay; the message is one line naming the problem."""


@dataclass(frozen=True, eq=False)
class Replay:
    """``meta``: JSON metadata (league, seed, planners, versions, ...); ``events``: the
    referee's calls as dicts with the ``row`` they were made at; ``arrays``: :data:`FIELDS`
    (and :data:`ACTION_FIELDS` for an env episode), each (rows, ...)."""

    meta: dict[str, Any]
    events: list[dict[str, Any]]
    arrays: dict[str, np.ndarray]

    def __post_init__(self) -> None:
        for a in self.arrays.values():
            a.flags.writeable = False
        # per event: its row, and the half being played once it has been made
        rows, halves, half = [], [1], 1
        for e in self.events:
            rows.append(e["row"])
            half += e["kind"] == "half_time"
            halves.append(half)
        object.__setattr__(self, "_event_rows", rows)
        object.__setattr__(self, "_halves", halves)

    # --- sizes --------------------------------------------------------------------------

    def __len__(self) -> int:
        return int(self.arrays["t"].shape[0])

    @property
    def team_sizes(self) -> dict[str, int]:
        return {t: int(self.meta["team_sizes"][t]) for t in TEAMS}

    @property
    def league(self) -> LeagueConfig:
        """The league the match was played in, as it was loaded then."""
        return league_from_dict(self.meta["league"])

    @property
    def t(self) -> np.ndarray:
        return self.arrays["t"]

    @property
    def start(self) -> float:
        return float(self.arrays["t"][0])

    @property
    def end(self) -> float:
        return float(self.arrays["t"][-1])

    @property
    def dt(self) -> float:
        """Seconds per row (one control frame)."""
        return float(self.meta["control_dt"])

    def row_at(self, t: float) -> int:
        """The last row at or before match time ``t`` (s), clamped to the recording."""
        k = int(np.searchsorted(self.arrays["t"], t + 1e-9, side="right")) - 1
        return min(max(k, 0), len(self) - 1)

    # --- one row ------------------------------------------------------------------------

    def state(self, row: int) -> WorldState:
        """The world as it was at ``row``."""
        a, sizes = self.arrays, self.team_sizes
        split = {"blue": slice(0, sizes["blue"]), "yellow": slice(sizes["blue"], None)}
        score = a["score"][row]
        return WorldState(
            t=float(a["t"][row]),
            frame=int(a["frame"][row]),
            ball=a["ball"][row].copy(),
            robots={t: a["robots"][row, s].copy() for t, s in split.items()},
            wheels={t: a["wheels"][row, s].copy() for t, s in split.items()},
            commands={t: a["commands"][row, s].copy() for t, s in split.items()},
            score={"blue": int(score[0]), "yellow": int(score[1])},
        )

    def frame(self, row: int, progress: bool = True) -> Frame:
        """What a viewer draws at ``row``: the state, each team's plan from it (none where
        roles are -1), the latest referee call and, with ``progress``, where the row lies."""
        a, sizes = self.arrays, self.team_sizes
        names = self.meta["roles"]
        roles, targets, paths = {}, {}, {}
        o = 0
        for team in TEAMS:
            n = sizes[team]
            r = a["roles"][row, o : o + n]
            if n and (r >= 0).all():
                roles[team] = tuple(names[i] for i in r.tolist())
                targets[team] = a["targets"][row, o : o + n] * TARGET_UNIT
                paths[team] = tuple(a["paths"][row, o : o + n] * PATH_UNIT)
            o += n
        seen = bisect.bisect_right(self._event_rows, row)  # type: ignore[attr-defined]
        call, at = latest_call(self.events[max(0, seen - 8) : seen])
        t = float(a["t"][row])
        span = len(self) - 1
        return Frame(
            state=self.state(row),
            roles=roles,
            targets=targets,
            paths=paths,
            call=call,
            call_age=t - at if call else math.inf,
            half=self._halves[seen],  # type: ignore[attr-defined]
            progress=(row / span if span else 1.0) if progress else None,
        )
