"""Per-team match statistics, accumulated frame by frame from world snapshots, the physics'
contact log, the teams' plans and the referee's calls.

Robot-robot contacts are the physics' own (pymunk's collision callbacks, in
``world.contacts``), merged per robot pair into episodes by
:class:`~mirosot_sim.physics.contacts.EpisodeCounter`: a contact that begins again within
its ``hold`` of ending is the same episode. An episode between two robots of one team is
that team's own contact. An episode between robots of both teams is counted once, for the
team whose robot drove into the other faster (the larger closing speed along the line of
centres at the start of the frame it began; a tie goes to the faster robot, then to blue),
and so is the impulse of every frame of it.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import asdict, dataclass

import numpy as np

from mirosot_sim.physics.contacts import BALL, Contacts, EpisodeCounter
from mirosot_sim.pitch import Pitch
from mirosot_sim.referee.events import Event
from mirosot_sim.state import TEAMS, WorldState
from mirosot_sim.team.roles import Role, layout

# a contact that begins again within this of its end is the same episode (s): pymunk
# reports a pushing contact that chatters as many short ones
EPISODE_HOLD_S = 0.25


@dataclass
class TeamStats:
    """One team's numbers over a match (counts, metres, seconds, N·s)."""

    goals: int = 0
    own_goals: int = 0  # goals it conceded with the ball last touched by one of its robots
    own_goals_keeper: int = 0  # of those, the ball last touched by its goalkeeper
    shots: int = 0  # kicks whose line runs into the opponent's goal mouth
    possession: float = 0.0  # share of the frames in which either team had the ball
    distance_m: float = 0.0  # travelled by all its robots
    own_contacts: int = 0  # contact episodes between two of its own robots
    own_contact_impulse: float = 0.0  # N·s over those episodes
    opponent_contacts: int = 0  # episodes with an opponent charged to it (see the module)
    opponent_contact_impulse: float = 0.0  # N·s over those episodes
    # every episode its robots were in, own and opponent pairs, whoever drove in (an
    # opponent pair is in both teams' figure: a per-team exposure, not a match total)
    collisions: int = 0
    penalties_conceded: int = 0
    goal_kicks_awarded: int = 0
    goal_kicks_conceded: int = 0  # goal kicks awarded to the other team
    free_balls: int = 0  # free balls called in the half it defends
    separations: int = 0  # of its robots, by the referee
    paths: int = 0  # paths its robots planned (one per robot per frame it planned)
    paths_not_clear: int = 0  # of those, paths the planner marked not clear
    not_clear_share: float = 0.0  # paths_not_clear / paths
    own_goal_area_s: float = 0.0  # robot-seconds its field robots' centres were in its goal area
    # µs a robot a frame: its planning; for a team fused into one compiled frame
    # (Team.frame), that call's whole time (preparation, planning, control)
    planner_us_per_replan: float = 0.0
    replans: int = 0

    def to_dict(self) -> dict:
        return asdict(self)


class StatsKeeper:
    """Updates :class:`TeamStats` from consecutive snapshots of the same play
    (:meth:`update`) and from the referee's calls (:meth:`called`)."""

    def __init__(
        self,
        pitch: Pitch,
        sizes: dict[str, int],
        robot_size: float,
        robot_radius: float,
        ball_radius: float,
        frame_seconds: float = 1.0 / 60.0,
        compiled: bool | None = None,
    ):
        """``compiled``: the frame's geometry by the compiled kernel (None: where the
        compiled kernels are on) or by the numpy reference."""
        self.pitch = pitch
        self.teams = {t: TeamStats() for t in TEAMS}
        self._sizes = dict(sizes)
        self._owner = np.array([0] * sizes["blue"] + [1] * sizes["yellow"], dtype=np.intp)
        self._owner_of = self._owner.tolist()
        self.touch = robot_radius + ball_radius + 0.02  # m: "has the ball"
        self._dt = frame_seconds
        self._held = [0, 0]
        self._episodes = EpisodeCounter(hold=EPISODE_HOLD_S)
        self._charged: dict[tuple[int, int], int] = {}  # opponent pair -> team index charged
        self._on_ball: dict[int, float] = {}  # robots touching the ball -> when it began
        self.last_touch: int | None = None  # robot (blue first) that touched the ball last
        self._area_x = pitch.half_length - pitch.goal_area_depth
        self._area_hw = pitch.goal_area_half_width
        self._roles: dict[str, list] = {}  # each team's roles as last planned
        self._own_key: tuple[int, int] | None = None
        self._own: list[float] = []
        self._keepers: dict[str, np.ndarray] = {  # no plan: the roles' layout
            t: np.array([r == Role.GOALKEEPER for r in layout(sizes[t])], dtype=bool) for t in TEAMS
        }
        # the frame's geometry in one compiled call (stats_kernel) unless told otherwise
        self._kernel = None
        if compiled is None:
            from planners import accel

            compiled = accel.enabled()
        if compiled:
            from mirosot_sim.match import stats_kernel

            self._kernel = stats_kernel.frame_geometry
            n = len(self._owner)
            self._out = np.zeros(4)
            self._mask_key: list | None = None
            rows, ball = np.zeros((n, 6)), np.zeros(4)
            for a in (rows, ball):  # compiled (or loaded) now, for snapshots' read-only rows
                a.flags.writeable = False
            flags = np.zeros(n, dtype=np.bool_)
            self._kernel(rows, rows, self._owner, np.ones(n), flags, ball, 0.0, 0.0, 0.0, self._out)

    def update(
        self,
        before: WorldState,
        after: WorldState,
        sides: dict[str, int],
        contacts: Contacts | None = None,
        plans: Mapping[str, object] | None = None,
    ) -> None:
        """Count one frame of play from ``before`` to ``after`` (no restart in between):
        ``contacts`` is the world's contact log of the step, ``plans`` each team's plan
        made for it (``TeamPlan`` or None when it did not plan)."""
        a, b = before.all_robots(), after.all_robots()
        if contacts is not None:
            self._contacts(contacts, a)
        if plans is not None:
            self._plans(plans)
            for team in TEAMS:
                plan = plans.get(team)
                if plan is not None and len(plan.roles) == self._sizes[team]:
                    self._roles[team] = plan.roles
        if len(b) == 0:
            return
        ball_x, ball_y, vx, vy = after.ball.tolist()
        if self._kernel is not None:
            out = self._out
            holder = self._kernel(
                a, b, self._owner, self._own_array(sides), self._keeper_mask(plans),
                after.ball, self.touch, self._area_x, self._area_hw, out,
            )  # fmt: skip
            if holder >= 0:
                self._held[holder] += 1
            m0, m1, in0, in1 = out.tolist()
            blue, yellow = self.teams["blue"], self.teams["yellow"]
            blue.distance_m += m0
            yellow.distance_m += m1
            for st, count in ((blue, in0), (yellow, in1)):
                for _ in range(int(count)):  # one frame each, as the reference adds them
                    st.own_goal_area_s += self._dt
        else:
            bx, by = b[:, 0], b[:, 1]
            weights = np.hypot(bx - a[:, 0], by - a[:, 1])
            moved = np.bincount(self._owner, weights=weights, minlength=2)
            gap = np.hypot(bx - ball_x, by - ball_y)
            near = int(gap.argmin())
            holder = int(self._owner[near]) if gap[near] < self.touch else -1
            if holder >= 0:
                self._held[holder] += 1
            for k, team in enumerate(TEAMS):
                self.teams[team].distance_m += float(moved[k])
            self._goal_area(b, sides, plans)
        kicked = math.hypot(vx, vy) - math.hypot(before.ball[2], before.ball[3]) > 0.3
        if kicked and holder >= 0:
            team = TEAMS[holder]
            line = -sides[team] * self.pitch.half_length  # the goal it attacks
            if vx != 0 and (line - ball_x) / vx > 0:
                y_at = ball_y + vy * (line - ball_x) / vx
                if abs(y_at) < self.pitch.goal_half_width:
                    self.teams[team].shots += 1

    def _contacts(self, contacts: Contacts, rob: np.ndarray) -> None:
        owner, teams = self._owner_of, [self.teams[t] for t in TEAMS]
        for i, j in self._episodes.update(contacts):
            if i == BALL:
                continue
            ti, tj = owner[i], owner[j]
            teams[ti].collisions += 1
            if ti == tj:
                teams[ti].own_contacts += 1
                continue
            teams[tj].collisions += 1
            k = self._charged[(i, j)] = self._charge(i, j, rob)
            teams[k].opponent_contacts += 1
        if contacts.impulse:
            for (i, j), impulse in contacts.impulse.items():
                ti, tj = owner[i], owner[j]
                if ti == tj:
                    teams[ti].own_contact_impulse += impulse
                    continue
                k = self._charged.get((i, j))
                if k is None:  # a contact under way when counting began
                    k = self._charged[(i, j)] = self._charge(i, j, rob)
                teams[k].opponent_contact_impulse += impulse
        if contacts.begins or contacts.ends:
            self._ball_touches(contacts)

    def _charge(self, i: int, j: int, rob: np.ndarray) -> int:
        """The team index an opponent contact between robots i and j is charged to: the
        one closing faster along the line of centres, in the rows ``rob`` (N, 6)."""
        d = rob[j, :2] - rob[i, :2]
        n = d / max(float(np.hypot(*d)), 1e-12)
        vi, vj = rob[i, 3:5], rob[j, 3:5]
        ci, cj = float(vi @ n), -float(vj @ n)
        if ci == cj:  # as fast into each other (both still: placed touching)
            ci, cj = float(np.hypot(*vi)), float(np.hypot(*vj))
        if ci == cj:
            return 0
        return self._owner_of[i] if ci > cj else self._owner_of[j]

    def _ball_touches(self, contacts: Contacts) -> None:
        """Who touched the ball last: the robot whose contact began last, or, once that one
        lets go, the latest of those still touching."""
        events = sorted(
            [(t, 0, r) for a, r, t in contacts.begins if a == BALL]
            + [(t, 1, r) for a, r, t in contacts.ends if a == BALL]
        )
        on = self._on_ball
        for t, kind, robot in events:
            if kind == 0:
                on[robot] = t
                self.last_touch = robot
            else:
                on.pop(robot, None)
                if robot == self.last_touch and on:
                    self.last_touch = max(on, key=lambda r: (on[r], r))

    def _plans(self, plans: Mapping[str, object]) -> None:
        for team in TEAMS:
            plan = plans.get(team)
            if plan is None:
                continue
            st = self.teams[team]
            for batch, _ in plan.batches:
                # a PathBatch holds stacked arrays; a list of Path objects one per robot
                # (a list's own ``clear`` is its method: ask for the arrays by ``points``);
                # plain lists: five robots cost less so than as arrays
                stacked = hasattr(batch, "points")
                clear = batch.clear.tolist() if stacked else [bool(p.clear) for p in batch]
                st.paths += len(clear)
                st.paths_not_clear += clear.count(False)

    def _goal_area(self, xy: np.ndarray, sides: dict[str, int], plans) -> None:
        """Field robots' seconds in their own goal area (the goal behind it included), from
        the (N, ≥2) robot rows ``xy``."""
        own = self._sides_of(sides)
        area_x, area_hw = self._area_x, self._area_hw
        inside = [
            k
            for k, (x, y, *_), u in zip(range(len(own)), xy.tolist(), own, strict=True)
            if x * u >= area_x and abs(y) <= area_hw
        ]
        self._count_in_area(inside, plans)

    def _count_in_area(self, inside: list[int], plans) -> None:
        """Add a frame's seconds for each robot of ``inside`` (blue first) that is not its
        team's goalkeeper."""
        nb = self._sizes["blue"]
        for k in inside:
            team, i = ("blue", k) if k < nb else ("yellow", k - nb)
            plan = None if plans is None else plans.get(team)
            if plan is not None and len(plan.roles) == self._sizes[team]:
                keeper = plan.roles[i] == Role.GOALKEEPER
            else:
                keeper = bool(self._keepers[team][i])
            if not keeper:
                self.teams[team].own_goal_area_s += self._dt

    def _keeper_mask(self, plans) -> np.ndarray:
        """(N,) bool, blue first: the goalkeepers by each team's plan of this frame, or by
        the roles' layout for a team without one (cached while the roles hold)."""
        key = []
        for team in TEAMS:
            plan = None if plans is None else plans.get(team)
            ok = plan is not None and len(plan.roles) == self._sizes[team]
            key.append(plan.roles if ok else None)
        if key != self._mask_key:
            keeper = Role.GOALKEEPER
            self._mask = np.concatenate(
                [
                    self._keepers[t] if r is None else np.array([x == keeper for x in r], bool)
                    for t, r in zip(TEAMS, key, strict=True)
                ]
            )
            self._mask_key = [None if r is None else list(r) for r in key]
        return self._mask

    def _own_array(self, sides: dict[str, int]) -> np.ndarray:
        """:meth:`_sides_of` as an (N,) float array (the kernel's input)."""
        self._sides_of(sides)
        return self._own_a

    def _sides_of(self, sides: dict[str, int]) -> list[float]:
        """(N,) the goal each robot defends, cached per ends (also as an array)."""
        key = (sides["blue"], sides["yellow"])
        if self._own_key != key:
            self._own = [float(key[0] if o == 0 else key[1]) for o in self._owner_of]
            self._own_a = np.array(self._own)
            self._own_key = key
        return self._own

    def called(self, events: list[Event], sides: dict[str, int]) -> None:
        """Count the referee's calls of a frame (after :meth:`update` of that frame);
        ``sides``: the goal each team defends after them."""
        for e in events:
            kind, team = e.kind, e.team
            if kind == "goal":
                conceded, last = _other(team), self.last_touch
                if last is not None and TEAMS[self._owner_of[last]] == conceded:
                    st = self.teams[conceded]
                    st.own_goals += 1
                    st.own_goals_keeper += int(self._is_keeper(conceded, last))
            elif kind == "penalty_kick":
                self.teams[_other(team)].penalties_conceded += 1
            elif kind == "goal_kick":
                self.teams[team].goal_kicks_awarded += 1
                self.teams[_other(team)].goal_kicks_conceded += 1
            elif kind == "free_ball":
                for t in TEAMS:
                    if e.x * sides[t] > 0:
                        self.teams[t].free_balls += 1
            elif kind == "separation":
                self.teams[team].separations += 1
            if kind in ("kickoff", "free_ball", "goal_kick", "penalty_kick"):
                self.last_touch = None  # the ball placed: nobody has touched it since
                self._on_ball.clear()

    def _is_keeper(self, team: str, robot: int) -> bool:
        """Whether ``robot`` (blue first) played goalkeeper in its team's last plan (or by
        the roles' layout, without one)."""
        i = robot - (0 if team == "blue" else self._sizes["blue"])
        roles = self._roles.get(team)
        if roles is not None:
            return roles[i] == Role.GOALKEEPER
        return bool(self._keepers[team][i])

    def finish(self, goals: dict[str, int], clocks: dict[str, tuple[float, int]]) -> dict:
        """Final per-team statistics as plain dicts."""
        held = sum(self._held)
        for k, team in enumerate(TEAMS):
            s = self.teams[team]
            s.goals = goals[team]
            s.possession = float(self._held[k] / held) if held else 0.0
            s.not_clear_share = s.paths_not_clear / s.paths if s.paths else 0.0
            us, n = clocks[team]
            s.planner_us_per_replan, s.replans = us, n
        return {t: s.to_dict() for t, s in self.teams.items()}


def _other(team: str) -> str:
    return "yellow" if team == "blue" else "blue"
