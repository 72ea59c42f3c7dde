"""The referee: judges the laws a simulation can judge, frame by frame, and restarts play.

It reads ``world.state()`` (or a state the caller already holds) and acts on the world only
through ``world.place_ball`` and ``world.place_robot`` (which also stop the placed robots'
motors). Per frame, in this order, at most one call:

- goal (Law 10): the whole ball past a goal line inside the mouth; a kick-off follows;
- end of a half (Law 5) at ``half_seconds * half``: ends swap, the other team kicks off;
- penalty kick (Law 8): more than ``goal_area_max_defenders`` robots of a team with their
  centres in its own goal area (or in the goal behind it) for ``crowding_seconds``, or more
  than ``penalty_area_max_defenders`` in its own penalty area (rectangle, arc or goal) for
  ``penalty_area_crowding_seconds``;
- goal kick: more than ``goal_area_max_attackers`` robots of a team in the other team's
  goal area for ``attacker_crowding_seconds``;
- free ball (Law 13) or goal kick: the ball within ``stalemate_radius_cm`` of one point for
  ``stalemate_seconds``, outside or inside a goal area;
- separation: a robot with its wheels commanded that moved less than ``stuck_radius_cm``
  for ``stuck_seconds`` while touching a robot or a wall, where no law applies: not one
  within ``scrum_radius_cm`` of a ball held (by the stalemate rule's measure) since before
  the robot was pinned, which the free ball breaks up (judged at about 10 Hz).

A restart places the ball and the robots its law names (and any in their way) and restarts
the stalemate and area clocks, and the stuck clocks of the robots it placed only.

The game state the teams are told (:attr:`Referee.game`, a
:class:`~mirosot_sim.state.GameState`) is the restart from the referee's placement until the
ball is ``restart_distance_cm`` from its spot (or ``restart_seconds`` have passed), then play.
"""

from __future__ import annotations

import math
from collections.abc import Iterable

import numpy as np

from mirosot_sim.formation import formation_poses
from mirosot_sim.referee import laws
from mirosot_sim.referee.events import Event
from mirosot_sim.referee.placement import Placer
from mirosot_sim.state import TEAMS, GameState, WorldState

CM = 0.01
_EPS = 1e-9  # s: clock comparisons (world time is frame * dt)
_GAP = 0.005  # m: clearance added to every placement
_GATE = 0.5  # s: a robot still this long (or half the stuck time) is checked for contact
_STUCK_HZ = 10.0  # stuck robots are judged at about this rate (every 6th frame at 60 Hz)


def _other(team: str) -> str:
    return "yellow" if team == "blue" else "blue"


class Referee:
    """Judges a :class:`~mirosot_sim.physics.World` with the league's rules and formations.

    Call :meth:`start` once (the first-half kick-off), then :meth:`update` after every
    ``world.step(1)``. ``sides[team]`` is the goal (-1 or +1) the team defends now.
    """

    def __init__(self, world):
        self.world = world
        self.pitch = pitch = world.pitch
        self.rules = rules = world.league.rules
        self.formations = world.league.formations
        spec = world.robot
        self._size = spec.size
        self._team_size = dict(world.team_sizes)
        nb, ny = self._team_size["blue"], self._team_size["yellow"]
        self._nb, self._n = nb, nb + ny
        self._team_of = ["blue"] * nb + ["yellow"] * ny
        self._index_of = list(range(nb)) + list(range(ny))
        self._ball_r = world.ball_radius
        # rules in SI
        self._half_s = rules.half_seconds
        self._stale_s = rules.stalemate_seconds
        self._stale_r2 = (rules.stalemate_radius_cm * CM) ** 2
        self._crowd_s = rules.crowding_seconds
        self._crowd_max = rules.goal_area_max_defenders
        self._pen_s = rules.penalty_area_crowding_seconds
        self._pen_max = rules.penalty_area_max_defenders
        self._att_s = rules.attacker_crowding_seconds
        self._att_max = rules.goal_area_max_attackers
        self._scrum_r2 = (rules.scrum_radius_cm * CM) ** 2
        self._restart_r2 = (rules.restart_distance_cm * CM) ** 2
        self._restart_s = rules.restart_seconds
        self._stuck_s = rules.stuck_seconds
        self._stuck_r2 = (rules.stuck_radius_cm * CM) ** 2
        self._gate = min(_GATE, rules.stuck_seconds / 2)
        self._stuck_every = max(1, round(world.league.physics.control_hz / _STUCK_HZ))
        self._fb_d = rules.free_ball_robot_distance_cm * CM
        # geometry for the per-frame checks
        self._goal_x = pitch.half_length + self._ball_r
        self._goal_hw = pitch.goal_half_width
        self._area_x = pitch.half_length - pitch.goal_area_depth
        self._area_hw = pitch.goal_area_half_width
        self._pen_front = pitch.half_length - pitch.penalty_area_depth
        self._pen_hw = pitch.penalty_area_half_width
        self._arc_depth = pitch.penalty_arc_depth
        self._arc_half_width = pitch.penalty_arc_half_width
        # as far from the goal line as the penalty area reaches (its arc included)
        self._pen_reach = self._pen_front - max(pitch.penalty_arc_depth, 0.0)
        self.placer = Placer(
            pitch,
            robot_radius=spec.radius,
            ball_radius=self._ball_r,
            wall_margin=max(spec.radius, laws.TOUCH_WALL * spec.size) + _GAP,
            gap=_GAP,
        )
        self._started = False
        self._reset_match()
        self._clocks_idle = True  # no area law's clock running
        # the area counts compiled where the world's substeps are (the same switch)
        self._area_kernel = None
        if world.compiled:
            from mirosot_sim.referee import areas_kernel

            self._area_kernel = areas_kernel.area_counts
            self._area_p = np.array(
                [self._area_x, self._area_hw, self._pen_reach, self._pen_front, self._pen_hw,
                 self._arc_depth, self._arc_half_width]
            )  # fmt: skip
            self._area_out = np.zeros((3, 2), dtype=np.int64)
            rows = np.zeros((self._n, 6))
            rows.flags.writeable = False  # as snapshots' rows, viewed as centres
            self._area_kernel(rows[:, :2], self._own, self._nb, self._area_p, self._area_out)

    # --- public state --------------------------------------------------------------------

    @property
    def sides(self) -> dict[str, int]:
        """The goal each team defends now: -1 (the goal at -x) or +1."""
        return dict(self._sides)

    @property
    def score(self) -> dict[str, int]:
        return dict(self._score)

    @property
    def half(self) -> int:
        return self._half

    @property
    def finished(self) -> bool:
        return self._finished

    @property
    def events(self) -> list[Event]:
        """Every call so far, in order."""
        return list(self._events)

    @property
    def game(self) -> GameState:
        """The game state now: the restart being taken, or play (see the module)."""
        return self._game

    @property
    def kicking_team(self) -> str | None:
        """The team that took the last kick-off or restart (None: a free ball, or none yet)."""
        return self._kicking

    @property
    def half_end(self) -> float:
        """World time (s) at which the current half ends."""
        return self._half_s * self._half

    # --- match flow ----------------------------------------------------------------------

    def _reset_match(self) -> None:
        self._sides = {"blue": -1, "yellow": 1}
        self._score = {"blue": 0, "yellow": 0}
        self._half = 1
        self._half_end = self._half_s - _EPS
        self._finished = False
        self._events: list[Event] = []
        self._kicking: str | None = None
        self._game = GameState("play", since=self.world.t)  # until start() kicks off
        self._first_kicker = "blue"
        self._own = np.ones(self._n)  # the side each robot defends
        self._update_own()

    def _update_own(self) -> None:
        self._own[: self._nb] = self._sides["blue"]
        self._own[self._nb :] = self._sides["yellow"]
        self._own_list = self._own.tolist()

    def start(self) -> list[Event]:
        """The first-half kick-off: blue kicks off and defends -x. Clears the score and the
        log; touches the world only to place the ball and the robots for the kick-off."""
        self._reset_match()
        self._started = True
        self._reset_timers()
        return self._kickoff(self._first_kicker, self.world.t)

    def update(self, state: WorldState | None = None) -> list[Event]:
        """Judge the frame just stepped; returns this frame's events (usually none).

        ``state`` may be passed by a caller that already read ``world.state()`` this frame.
        """
        if self._finished:
            return []
        if not self._started:
            raise RuntimeError("Referee.update() before start(): call start() once first")
        s = self.world.state() if state is None else state
        t = s.t
        bx, by, _, _ = s.ball.tolist()
        game = self._game
        if game.spot is not None:  # a restart: play once the ball has been played
            dx, dy = bx - game.spot[0], by - game.spot[1]
            if dx * dx + dy * dy >= self._restart_r2 or t - game.since >= self._restart_s - _EPS:
                self._game = GameState("play", since=t)
        # Law 10: a goal
        if abs(bx) >= self._goal_x and abs(by) <= self._goal_hw:
            return self._goal(1 if bx > 0 else -1, t, bx, by)
        # Law 5: the end of a half
        if t >= self._half_end:
            return self._end_of_half(t, bx, by)
        n = self._n
        if n:
            rob = s.all_robots()
            xy = rob[:, :2]
            # Law 8 and the attackers' goal kick: robots counted in areas
            out = self._areas(xy, t, by)
            if out:
                return out
        # Law 13: a ball held still
        dx, dy = bx - self._stale_xy[0], by - self._stale_xy[1]
        if dx * dx + dy * dy > self._stale_r2:
            self._stale_xy = (bx, by)
            self._stale_t = t
        elif t - self._stale_t >= self._stale_s - _EPS:
            return self._stalemate(t, bx, by)
        if n and s.frame % self._stuck_every == 0:
            # stuck robots (a law over seconds, sampled at ~10 Hz): commanded, not moving,
            # touching a robot or a wall
            d = xy - self._anchor
            moved = np.einsum("ij,ij->i", d, d) > self._stuck_r2
            cmd = np.concatenate((s.commands["blue"], s.commands["yellow"]))
            idle = np.abs(cmd).max(1) <= laws.COMMANDED
            reset = moved | idle
            np.copyto(self._anchor, xy, where=reset[:, None])
            np.copyto(self._anchor_t, t, where=reset)
            if t - self._anchor_t.min() >= self._gate - _EPS:
                return self._stuck(rob, t)
        return []

    # --- timers --------------------------------------------------------------------------

    def _reset_timers(self, placed: Iterable[int] | None = None) -> None:
        """Restart the ball's and the areas' clocks, and the stuck clocks of the robots
        ``placed`` (None: all): a robot the restart left where it was stays as pinned as it
        was (a restart elsewhere does not free it)."""
        s = self.world.state()
        t = s.t
        self._stale_xy = (float(s.ball[0]), float(s.ball[1]))
        self._stale_t = t
        # when each team began breaking each area law (None: it is not)
        self._area_since: dict[str, dict[str, float | None]] = {
            law: {"blue": None, "yellow": None} for law in ("goal_area", "penalty_area", "attack")
        }
        self._clocks_idle = True
        xy = s.all_robots()[:, :2]
        if placed is None:
            self._anchor = xy.copy()
            self._anchor_t = np.full(self._n, t)
            return
        idx = np.fromiter(placed, dtype=np.intp)
        self._anchor[idx] = xy[idx]
        self._anchor_t[idx] = t

    def _emit(self, events: list[Event]) -> list[Event]:
        self._events.extend(events)
        return events

    # --- the laws --------------------------------------------------------------------------

    def _goal(self, side: int, t: float, bx: float, by: float) -> list[Event]:
        conceded = "blue" if self._sides["blue"] == side else "yellow"
        scorer = _other(conceded)
        self._score[scorer] += 1
        sc = self._score
        ev = Event(t, "goal", scorer, bx, by, f"blue {sc['blue']} - {sc['yellow']} yellow")
        self._emit([ev])
        if t >= self._half_end:  # the ball went in as the half ended: it counts, then the whistle
            return [ev, *self._end_of_half(t, bx, by)]
        return [ev, *self._kickoff(conceded, t)]

    def _end_of_half(self, t: float, bx: float, by: float) -> list[Event]:
        sc = self._score
        detail = f"blue {sc['blue']} - {sc['yellow']} yellow"
        if self._half >= self.rules.halves:
            self._finished = True
            return self._emit([Event(t, "full_time", None, bx, by, detail)])
        ev = Event(t, "half_time", None, bx, by, f"end of half {self._half}: {detail}")
        self._emit([ev])
        self._half += 1
        self._half_end = self._half_s * self._half - _EPS
        self._sides = {team: -side for team, side in self._sides.items()}
        self._update_own()
        kicker = self._first_kicker if self._half % 2 else _other(self._first_kicker)
        return [ev, *self._kickoff(kicker, t)]

    def _kickoff(self, team: str, t: float) -> list[Event]:
        """Law 6: ball on the centre spot, ``team`` in the attack formation, the other team
        in the defence formation, each mirrored for the goal it defends now."""
        f = self.formations
        ball = np.zeros(2)
        priority, heading = [], {}
        for k in TEAMS:
            slots = f.kickoff_attack if k == team else f.kickoff_defend
            poses = formation_poses(self.pitch, slots, self._team_size[k], self._sides[k])
            o = 0 if k == "blue" else self._nb
            for i, (x, y, th) in enumerate(poses):
                priority.append((o + i, np.array([x, y])))
                heading[o + i] = th
        self._restart(ball, priority, (), heading)
        self._kicking = team
        self._game = GameState("kickoff", team, (0.0, 0.0), t)
        return self._emit([Event(t, "kickoff", team, 0.0, 0.0, f"half {self._half}")])

    def _area_counts(self, xy: np.ndarray) -> tuple[list[int], list[int], list[int]]:
        """Per team [blue, yellow]: robot centres in its own goal area, in its own penalty
        area (rectangle, arc, or the goal behind either) and in the other team's goal area.
        As :func:`laws.in_own_goal_area` and :func:`laws.in_penalty_area_grown`, in plain
        floats: ten robots cost less so than as arrays."""
        goal_area, penalty_area, attack = [0, 0], [0, 0], [0, 0]
        area_x, area_hw, reach = self._area_x, self._area_hw, self._pen_reach
        front, pen_hw = self._pen_front, self._pen_hw
        arc_d, arc_w = self._arc_depth, self._arc_half_width
        nb = self._nb
        for k, ((x, y), side) in enumerate(zip(xy.tolist(), self._own_list, strict=True)):
            u = x * side  # towards its own goal
            team = 0 if k < nb else 1
            if u >= reach:
                ay = abs(y)
                if u >= front:
                    if ay <= pen_hw:
                        penalty_area[team] += 1
                        if u >= area_x and ay <= area_hw:
                            goal_area[team] += 1
                elif arc_d > 0 and arc_w > 0:
                    a, b = (front - u) / arc_d, y / arc_w
                    if a * a + b * b <= 1.0:
                        penalty_area[team] += 1
            elif u <= -area_x and abs(y) <= area_hw:
                attack[team] += 1
        return goal_area, penalty_area, attack

    def _areas(self, xy: np.ndarray, t: float, by: float) -> list[Event]:
        """Law 8 (penalty kicks) and the attackers' goal kick, from robot centres."""
        if self._area_kernel is not None:
            out = self._area_out
            self._area_kernel(xy, self._own, self._nb, self._area_p, out)
            goal_area, penalty_area, attack = out.tolist()
        else:
            goal_area, penalty_area, attack = self._area_counts(xy)
        if (
            self._clocks_idle
            and max(goal_area) <= self._crowd_max
            and max(penalty_area) <= self._pen_max
            and max(attack) <= self._att_max
        ):
            return []  # nobody breaks a law now, nor has been
        laws_now = (  # (law, robots in its area per team, most allowed, seconds)
            ("goal_area", goal_area, self._crowd_max, self._crowd_s),
            ("penalty_area", penalty_area, self._pen_max, self._pen_s),
            ("attack", attack, self._att_max, self._att_s),
        )
        due = None
        for law, counts, most, seconds in laws_now:
            clocks = self._area_since[law]
            for team, count in zip(TEAMS, counts, strict=True):
                if count <= most:
                    clocks[team] = None
                    continue
                since = clocks[team]
                if since is None:
                    since = clocks[team] = t
                if due is None and t - since >= seconds - _EPS:
                    due = (law, team, count)  # the first due, in the order of laws_now
        self._clocks_idle = all(
            c is None for clocks in self._area_since.values() for c in clocks.values()
        )
        if due is None:
            return []
        law, team, count = due
        side = self._sides[team]
        if law == "goal_area":
            return self._penalty(_other(team), side, t, f"{count} {team} robots in their goal area")
        if law == "penalty_area":
            detail = f"{count} {team} robots in their penalty area"
            return self._penalty(_other(team), side, t, detail)
        detail = f"{count} {team} robots in {_other(team)}'s goal area"
        return self._goal_kick(-side, t, by, detail)

    def resume_play(self) -> None:
        """Play on from now, every law's clock restarted (drills that place the robots and
        the ball themselves: ``mirosot_sim.scenarios.defence``); no call is made."""
        self._game = GameState("play", since=self.world.t)
        self._reset_timers()

    def award_penalty(self, team: str, detail: str = "awarded") -> list[Event]:
        """Award ``team`` ('blue' or 'yellow') a penalty kick at the other team's goal now,
        as Law 8 does for crowding (drills: ``mirosot_sim.scenarios.penalty``); places
        the ball and the robots and returns the call."""
        if team not in ("blue", "yellow"):
            raise ValueError(f"team must be 'blue' or 'yellow', got {team!r}")
        defender = _other(team)
        return self._penalty(team, self._sides[defender], self.world.t, detail)

    def _penalty(self, attacker: str, side: int, t: float, detail: str) -> list[Event]:
        """Law 8: a penalty for ``attacker`` at the goal on ``side``."""
        pitch, placer = self.pitch, self.placer
        spot = pitch.penalty_spot(side)
        xy = self.world.state().all_robots()[:, :2]
        defender = _other(attacker)
        priority, heading, moves = [], {}, []
        face_goal = 0.0 if side > 0 else math.pi
        ids = self._ids(attacker)
        taker = None
        if ids:
            taker = ids[int(np.argmin(((xy[ids] - spot) ** 2).sum(1)))]
            back = placer.robot_radius + placer.ball_radius + 2 * _GAP
            priority.append((taker, spot - np.array([side * back, 0.0])))
            heading[taker] = face_goal
        keeper = None
        if self._team_size[defender]:
            keeper = self._ids(defender)[0]
            priority.append((keeper, np.array([side * pitch.half_length, 0.0])))
            heading[keeper] = math.pi - face_goal
        m = placer.robot_radius + _GAP

        def away(p: np.ndarray) -> np.ndarray:
            return p[:, 0] * side <= -m

        for j in range(self._n):
            if j in (taker, keeper):
                continue
            x, y = xy[j]
            target = np.array([x if x * side <= -m else -side * m, y])
            moves.append((j, target, away))
        self._restart(spot, priority, moves, heading)
        self._kicking = attacker
        self._game = GameState("penalty_kick", attacker, (spot[0], spot[1]), t)
        return self._emit([Event(t, "penalty_kick", attacker, spot[0], spot[1], detail)])

    def _stalemate(self, t: float, bx: float, by: float) -> list[Event]:
        side = laws.ball_goal_area_side(self.pitch, np.array([bx, by]))
        if side:
            return self._goal_kick(side, t, by, "the ball held in the goal area")
        return self._free_ball(t, bx, by)

    def _goal_kick(self, side: int, t: float, by: float, detail: str = "") -> list[Event]:
        """The defending team of the goal on ``side`` restarts from its goal area, on the
        side of the ball's ``by``; the attacking robots leave the penalty area."""
        defender = "blue" if self._sides["blue"] == side else "yellow"
        attacker = _other(defender)
        spot = laws.goal_kick_spot(self.pitch, side, by)
        xy = self.world.state().all_robots()[:, :2]
        grow = self.placer.robot_radius
        pitch = self.pitch

        def outside(p: np.ndarray) -> np.ndarray:
            return ~laws.in_penalty_area_grown(pitch, p, side, grow)

        ids = self._ids(attacker)
        inside = laws.in_penalty_area_grown(pitch, xy[ids], side, grow) if ids else []
        moves = [(j, xy[j], outside) for j, k in zip(ids, inside, strict=True) if k]
        self._restart(spot, (), moves, {})
        self._kicking = defender
        self._game = GameState("goal_kick", defender, (spot[0], spot[1]), t)
        return self._emit([Event(t, "goal_kick", defender, spot[0], spot[1], detail)])

    def _free_ball(self, t: float, bx: float, by: float) -> list[Event]:
        """Law 13: ball on the free-ball spot of its quarter; each team's robot nearest it
        ``free_ball_robot_distance_cm`` away on the side of the goal it defends, facing it;
        any other robot that close moves clear."""
        spot = laws.free_ball_spot(self.pitch, np.array([bx, by]))
        xy = self.world.state().all_robots()[:, :2]
        d = self._fb_d
        d2 = ((xy - spot) ** 2).sum(1)
        priority, heading = [], {}
        for team in TEAMS:
            ids = self._ids(team)
            if not ids:
                continue
            j = ids[int(np.argmin(d2[ids]))]
            side = self._sides[team]
            priority.append((j, spot + np.array([side * d, 0.0])))
            heading[j] = 0.0 if side < 0 else math.pi
        takers = {j for j, _ in priority}

        def clear(p: np.ndarray) -> np.ndarray:
            return ((p - spot) ** 2).sum(1) >= d * d

        moves = [(j, xy[j], clear) for j in range(self._n) if j not in takers and d2[j] < d * d]
        self._restart(spot, priority, moves, heading)
        self._kicking = None
        self._game = GameState("free_ball", None, (spot[0], spot[1]), t)
        return self._emit([Event(t, "free_ball", None, spot[0], spot[1])])

    def _stuck(self, rob: np.ndarray, t: float) -> list[Event]:
        """Robots still for the gate time: check contact; separate those stuck long enough."""
        xy = rob[:, :2]
        age = t - self._anchor_t
        cand = age >= self._gate - _EPS
        near_robot, near_wall = laws.touching(self.pitch, xy, self._size)
        loose = cand & ~(near_robot | near_wall)
        self._anchor[loose] = xy[loose]
        self._anchor_t[loose] = t
        due = cand & ~loose & (age >= self._stuck_s - _EPS)
        if not due.any():
            return []
        # a scrum at a held ball is Law 13's: left for the free ball, which comes at most
        # stalemate_seconds after the robot was pinned (the ball was held since before)
        ball = self.world.state().ball[:2]
        d = xy - ball
        scrum = (np.einsum("ij,ij->i", d, d) <= self._scrum_r2) & (
            self._stale_t <= self._anchor_t + _EPS
        )
        due = np.flatnonzero(due & ~scrum)
        if not due.size:
            return []
        moves = []
        for i in due:
            step = laws.separation_direction(self.pitch, xy, int(i), self._size) * self._size
            moves.append((int(i), xy[i] + step, None))
        placed = self.placer.arrange(xy, ball, (), moves, bump=False)
        events = []
        for i in due:
            i = int(i)
            p = placed[i]
            team, k = self._team_of[i], self._index_of[i]
            self.world.place_robot(team, k, float(p[0]), float(p[1]), float(rob[i, 2]))
            self._anchor[i] = p
            self._anchor_t[i] = t
            detail = f"robot {k} to ({p[0]:.3f}, {p[1]:.3f})"
            events.append(Event(t, "separation", team, float(xy[i, 0]), float(xy[i, 1]), detail))
        return self._emit(events)

    # --- placement -------------------------------------------------------------------------

    def _ids(self, team: str) -> list[int]:
        o = 0 if team == "blue" else self._nb
        return list(range(o, o + self._team_size[team]))

    def _restart(self, ball: np.ndarray, priority, moves, heading: dict[int, float]) -> None:
        """Place the ball at rest at ``ball`` and the robots as the law says, then restart
        every clock."""
        s = self.world.state()
        rob = s.all_robots()
        placed = self.placer.arrange(rob[:, :2], ball, priority, moves)
        self.world.place_ball(float(ball[0]), float(ball[1]))
        for i, p in placed.items():
            th = heading.get(i, float(rob[i, 2]))
            self.world.place_robot(
                self._team_of[i], self._index_of[i], float(p[0]), float(p[1]), th
            )
        self._reset_timers(placed)
