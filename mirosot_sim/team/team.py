"""A team: roles → targets → each robot's planner (every frame) → wheel set-points."""

from __future__ import annotations

import math
import time
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from mirosot_sim.physics.drive import RobotSpec
from mirosot_sim.pitch import Pitch
from mirosot_sim.state import GameState
from mirosot_sim.team.restarts import hold, penalty_aim
from mirosot_sim.team.roles import Role, RoleKeeper, time_to_ball
from mirosot_sim.team.striking import CONTEST, FIELD_MARGIN, contesting
from mirosot_sim.team.tactics import Tactics, must_leave
from planners import (
    StrikeConfig,
    WheelSpeedController,
    accel,
    get_planner,
    list_planners,
    plan_together,
)
from planners.base import Request
from planners.bezier_planner import BezierPlanner, _lams
from planners.field import keep_out_box
from planners.guard import GuardConfig, guard_wheels


@dataclass
class PlannerClock:
    """Wall time spent planning, for the match statistics (a fused team's whole frame:
    :meth:`Team.frame`)."""

    seconds: float = 0.0
    replans: int = 0

    @property
    def per_replan_us(self) -> float:
        return 1e6 * self.seconds / self.replans if self.replans else 0.0


@dataclass
class TeamPlan:
    """What a team decided this frame (for replays and statistics)."""

    roles: list[Role]
    goals: np.ndarray  # (n, 3) target poses
    batches: list = field(default_factory=list)  # (paths, robot indices or None for all)
    # what is to be planned: (planner, robot indices or None, starts, goals, obstacles)
    requests: list = field(default_factory=list)
    starts: np.ndarray | None = None  # (n, 4) [x, y, θ, forward speed] as planned from
    arrive: np.ndarray | None = None  # (n,) arrival speeds, m/s
    run_in: np.ndarray | None = None  # (n,) run-in lengths, m (strikes)
    omega: np.ndarray | None = None  # (n,) measured yaw rates, rad/s
    keep: np.ndarray | None = None  # (n,) the side of each robot's keep-out box (0: none)

    @property
    def paths(self) -> list[np.ndarray]:
        """Each robot's planned path, (m, 2) points (m differs between planners)."""
        out: list[np.ndarray] = [np.zeros((0, 2))] * len(self.roles)
        for batch, idx in self.batches:
            rows = range(len(batch)) if idx is None else idx
            for j, i in enumerate(rows):
                out[i] = batch.points[j] if hasattr(batch, "points") else batch[j].points
        return out


def planner_names(spec: str | Sequence[str], n: int, team: str) -> list[str]:
    """One planner name per robot from a name, a comma list or a sequence."""
    names = [s.strip() for s in spec.split(",")] if isinstance(spec, str) else list(spec)
    if len(names) == 1:
        names = names * n
    if len(names) != n:
        raise ValueError(f"team {team}: {len(names)} planner names for {n} robots")
    valid = list_planners()
    for name in names:
        if name not in valid:
            raise ValueError(f"team {team}: unknown planner {name!r}; valid names: {valid}")
    return names


class Team:
    """Plays one side: every robot replans with its own planner every control frame."""

    def __init__(
        self,
        name: str,
        n: int,
        pitch: Pitch,
        robot: RobotSpec,
        ball_radius: float,
        ball_rolling_resistance: float,
        planners: str | Sequence[str] = "bezier_like",
        planner_params: dict[str, dict] | None = None,
        controller_params: dict | None = None,
        strike: StrikeConfig | None = None,
        roles: Sequence[Role] | None = None,
        free_ball_distance: float = 0.25,
        guard: dict | None = None,
        penalty_area_max: int = 3,
    ):
        """``free_ball_distance``: Law 13's distance (m) of the robots from a free ball's
        spot, kept by those that wait while it is taken; ``guard``: overrides of the
        command guard's parameters (``planners.guard.GuardConfig``; ``{"horizon": 0}``
        turns it off); ``penalty_area_max``: the most of its robots the laws allow in its
        own penalty area (``tactics.must_leave``)."""
        self.name, self.n = name, n
        self.free_ball_distance = free_ball_distance
        self.planner_names = planner_names(planners, n, name)
        params = planner_params or {}
        field = pitch.planner_field(FIELD_MARGIN)  # every path stays on this pitch
        self._groups: dict[str, tuple[object, np.ndarray]] = {}
        for pname in dict.fromkeys(self.planner_names):
            idx = np.array([i for i, nm in enumerate(self.planner_names) if nm == pname])
            planner = get_planner(pname, **{**field, **params.get(pname, {})})
            self._groups[pname] = (planner, idx)
        self._faces = np.zeros(n, dtype=np.intp)  # the face each robot drove on last
        ctrl = dict(controller_params or {})
        ctrl.update(
            wheel_radius=robot.wheel_radius,
            axle_length=robot.axle_length,
            max_wheel_speed=robot.max_wheel_speed,
            max_accel=robot.max_accel,
        )
        self.controller = WheelSpeedController(**ctrl)
        self.guard_config = GuardConfig.for_robot(robot, **(guard or {}))
        self._guard_vector = self.guard_config.vector()
        self._free = np.zeros(n, dtype=np.bool_)  # the compiled guard's robots let go
        # the keep-out box the planners keep the field robots out of (front, half width)
        groups = list(self._groups.values())
        self._keep_out = keep_out_box(groups[0][0].config, 1)[1:] if groups else (math.inf, 0.0)
        self.roles = RoleKeeper(n, fixed=None if roles is None else list(roles))
        self.tactics = Tactics(
            pitch,
            robot.radius,
            ball_radius,
            ball_rolling_resistance,
            robot.max_speed,
            strike,
            penalty_area_max,
        )
        self.robot = robot
        self.turn_rate = 2 * robot.max_speed / robot.axle_length
        self.clock = PlannerClock()
        self.last: TeamPlan | None = None
        self.game: GameState | None = None
        # what a team remembers from frame to frame, as arrays both the Python and the
        # compiled preparation read and write: per robot its role, the frames it has been
        # blocked short of its target, the frames left of backing off, whether its
        # standing target is turned round; and where each backs off to
        self._state = np.zeros((4, n), dtype=np.int64)
        self._state[0] = self.roles.roles
        self._back_to = np.zeros((n, 3))
        self._pitch = pitch
        self._other_rows: dict[int, np.ndarray] = {}
        self._orders: dict[tuple, np.ndarray] = {}  # obstacle orders for contested balls
        self._kernel = None  # the compiled preparation (prepare_kernel) and its numbers
        self._fused = None  # the compiled whole frame (frame_kernel) and its inputs
        if accel.enabled() and n > 0:
            self._kernel = _compiled_preparation(self)
            self._fused = _compiled_frame(self)

    # a robot blocked this long backs off for a moment, as a team's own software would,
    # rather than pushing until the referee has to separate it
    STALL_FRAMES = 45
    BACK_FRAMES = 20
    BACK_DISTANCE = 0.15  # m

    def _unjam(self, rows: list, goals: list, arrive: list, run_in: list):
        """Send robots that are blocked short of their targets backwards, away from whatever
        blocks them (in place on the rows of ``goals``, ``arrive`` and ``run_in``)."""
        state, back_to, limit = self._state, self._back_to, self.STALL_FRAMES
        stalled, backing = state[1].tolist(), state[2].tolist()
        for i, row in enumerate(rows):
            if backing[i] == 0:
                x, y, th = row[0], row[1], row[2]
                gx, gy = goals[i][0], goals[i][1]
                far = math.hypot(gx - x, gy - y) > 0.05
                slow = math.hypot(row[3], row[4]) < 0.05
                stalled[i] = stalled[i] + 1 if (far and slow) else 0
                if stalled[i] < limit:
                    continue
                stalled[i] = 0
                backing[i] = self.BACK_FRAMES
                # straight back along the heading, whichever face points away from the goal
                ux, uy = math.cos(th), math.sin(th)
                if ux * (gx - x) + uy * (gy - y) > 0:
                    ux, uy = -ux, -uy
                bx, by = x + ux * self.BACK_DISTANCE, y + uy * self.BACK_DISTANCE
                m = self.robot.radius + 0.01
                bx = min(max(bx, -self._pitch.half_length + m), self._pitch.half_length - m)
                by = min(max(by, -self._pitch.half_width + m), self._pitch.half_width - m)
                back_to[i] = (bx, by, th)
            backing[i] -= 1
            goals[i] = tuple(back_to[i].tolist())
            arrive[i] = 0.0
            run_in[i] = 0.0
        state[1], state[2] = stalled, backing

    # a standing target's heading is turned to the way of arrival beyond this cosine
    # (hysteresis either side of square to it) and farther than this (m)
    AXIS_COS, AXIS_NEAR = 0.2, 0.05

    def _axes(self, rows: list, goals: list, arrive: list, run_in: list):
        """A target a robot stops at has a heading *axis*, not a direction: the robot may
        end on either face (the controller aligns either). Point it the way the robot
        arrives, so that its path does not curl round to come in the other way (in
        place on the rows of ``goals``)."""
        flipped, near, axis = (
            [bool(f) for f in self._state[3].tolist()],
            self.AXIS_NEAR,
            self.AXIS_COS,
        )
        for i, row in enumerate(rows):
            if arrive[i] > 0.0 or run_in[i] > 0.0:
                flipped[i] = False  # a strike: the heading is the hitting angle
                continue
            gx, gy, th = goals[i]
            th = float(th)
            dx, dy = gx - row[0], gy - row[1]
            d = math.hypot(dx, dy)
            if d > near:
                c = (math.cos(th) * dx + math.sin(th) * dy) / d
                if c < -axis:
                    flipped[i] = True
                elif c > axis:
                    flipped[i] = False
            if flipped[i]:
                goals[i] = (gx, gy, math.remainder(th + math.pi, 2.0 * math.pi))
        self._state[3] = flipped

    CONTEST = CONTEST  # m, centres: an opponent this close to the ball contests it

    def _contest(self, obstacles, others: list, ball, striking: list, side: int) -> np.ndarray:
        """(n,) how many of each robot's last obstacles it may touch at its goal: the
        ball, and for a robot ``striking`` it the opponents at the ball (moved just before
        it), which it may push to play it; never a team mate, nor a robot in the other
        team's goal area (its keeper: charging it is a foul). In place on ``obstacles``.

        ``others``: the other robots' rows, ``ball`` (x, y, ...): plain floats (a handful
        of robots: numpy's per-call cost would be most of the work)."""
        touch = np.ones(self.n, dtype=np.intp)
        if not striking or not others:
            return touch
        near = tuple(contesting(ball[0], ball[1], others, -side, self._pitch, self.CONTEST))
        if not near:
            return touch
        order = self._contest_order(obstacles.shape[1], len(others), near)
        for i in striking:
            obstacles[i] = obstacles[i, order]
            touch[i] = 1 + len(near)
        return touch

    def _contest_order(self, k: int, m: int, near: tuple[int, ...]) -> np.ndarray:
        """The obstacle columns reordered to put the opponents ``near`` the ball just
        before the ball (the last of k columns; the m opponents' after the team mates),
        cached: the same few sets recur frame after frame."""
        key = (k, m, near)
        order = self._orders.get(key)
        if order is None:
            first = k - 1 - m  # the opponents' columns: after the n - 1 team mates
            rest = [first + j for j in range(m) if j not in near]
            order = np.array([*range(first), *rest, *(first + j for j in near), k - 1])
            self._orders[key] = order
        return order

    def _obstacle_rows(self, total: int) -> np.ndarray:
        """(n, total - 1) rows into the (total,) points [own robots, other robots, ball]:
        for each own robot i every robot but itself, then the ball."""
        rows = self._other_rows.get(total)
        if rows is None:
            rows = np.array(
                [[j for j in range(total - 1) if j != i] + [total - 1] for i in range(self.n)]
            )
            self._other_rows[total] = rows
        return rows

    def prepare(
        self,
        own: np.ndarray,
        others: np.ndarray,
        ball: np.ndarray,
        side: int,
        targets: tuple[np.ndarray, np.ndarray] | None = None,
        *,
        game: GameState | None = None,
    ) -> TeamPlan:
        """Roles, targets and the planning requests (not yet planned) from the observed
        (n, 6) own robots, (m, 6) other robots and the ball [x, y, vx, vy].

        ``targets``: robot indices (k,) and (k, 4) [x, y, θ, arrival speed] that replace
        what the tactics chose for those robots (an agent's orders), planned as any other.
        """
        self.game = game  # the referee's game state (restart or play), for the tactics
        n = self.n
        if n == 0:
            plan = TeamPlan(
                roles=[],
                goals=np.zeros((0, 3)),
                starts=np.zeros((0, 4)),
                arrive=np.zeros(0),
                run_in=np.zeros(0),
                omega=np.zeros(0),
            )
            self.last = plan
            return plan
        if self._kernel is not None and accel.enabled():
            plan = self._prepare_compiled(own, others, ball, side, targets, game)
            self.last = plan
            return plan
        # plain floats and lists up to the requests: a team has a handful of robots
        rows = own.tolist()
        b = tuple(ball.tolist())
        cost = time_to_ball(rows, b, -side, self.robot.max_speed, self.turn_rate)
        hl = self.tactics.pitch.half_length
        depth = [hl - side * r[0] for r in rows]
        roles = self.roles.assign(cost, depth)
        self._state[0] = roles
        aim = None  # a penalty kick is aimed past the keeper (when there is one to beat)
        penalty = game is not None and game.phase == "penalty_kick" and game.takes(self.name)
        if penalty and len(others):
            aim = penalty_aim(others.tolist(), -side, self._pitch)
        goals, arrive, run_in = self.tactics.target_rows(roles, rows, b, side, aim)
        hold(
            game, self.name, side, roles, goals, arrive, run_in,
            self._pitch, self.robot.radius, self.free_ball_distance, rows,
        )  # fmt: skip
        self._unjam(rows, goals, arrive, run_in)
        self._axes(rows, goals, arrive, run_in)
        goals = np.array(goals, dtype=np.float64).reshape(n, 3)
        arrive, run_in = np.array(arrive, dtype=np.float64), np.array(run_in, dtype=np.float64)
        if targets is not None:  # an agent's orders: poses to reach, no strike run-in
            idx, poses = targets
            goals[idx], arrive[idx], run_in[idx] = poses[:, :3], poses[:, 3], 0.0
        # [x, y, θ, forward speed]
        cos, sin = math.cos, math.sin
        starts = np.array(
            [(r[0], r[1], r[2], r[3] * cos(r[2]) + r[4] * sin(r[2])) for r in rows]
        ).reshape(n, 4)
        # every other robot and the ball (a strike's run-in may touch the ball it strikes)
        points = np.concatenate([own[:, :2], others[:, :2], ball[None, :2]])
        obstacles = points[self._obstacle_rows(len(points))]
        striking = [i for i, r in enumerate(run_in.tolist()) if r > 0.0]
        touch = self._contest(obstacles, others.tolist() if striking else [], b, striking, side)
        # field robots keep out of their own goal area (a second robot in it is a penalty
        # kick); the keeper may go in
        keeper = Role.GOALKEEPER  # looked up once (an enum member lookup is not free)
        keep = np.array([0 if r == keeper or n == 1 else side for r in roles], np.intp)
        plan = self._plan(roles, goals, arrive, run_in, starts, obstacles, touch, keep, own)
        self.last = plan
        return plan

    def _prepare_compiled(self, own, others, ball, side, targets, game) -> TeamPlan:
        """:meth:`prepare` in one compiled call (``prepare_kernel``), from the roles to
        the obstacles; the same arithmetic, to rounding."""
        kernel, tp, _ = self._kernel
        idx, poses = self._target_arrays(targets)
        rk = self.roles
        striker = -1 if rk.striker is None else rk.striker
        goals, arrive, run_in, starts, obstacles, touch, keep, striker = kernel.prepare(
            own, others, ball, float(side), tp, self._game_vector(game), self._state,
            self._back_to, striker, idx, poses,
        )  # fmt: skip
        roles = self._striker_and_roles(striker)
        return self._plan(roles, goals, arrive, run_in, starts, obstacles, touch, keep, own)

    def _game_vector(self, game: GameState | None) -> np.ndarray:
        """The compiled preparation's vector of a game state (cached per state object)."""
        kernel, _, games = self._kernel
        gv = games.get(id(game)) if game is not None else (None, kernel.PLAY_VECTOR)
        if gv is None or gv[0] is not game:
            gv = (game, kernel.game_vector(game, self.name))
            if len(games) > 8:
                games.clear()
            games[id(game)] = gv  # the state kept alive with it: its id is not reused
        return gv[1]

    def _target_arrays(self, targets) -> tuple[np.ndarray, np.ndarray]:
        """An agent's orders as the compiled preparation takes them: (k,) robot indices
        and (k, 4) poses."""
        if targets is None:
            return _NO_IDX, _NO_POSES
        idx, poses = targets
        # fresh arrays: one compiled signature whatever the caller's flags
        idx = np.array(idx, dtype=np.intp).reshape(-1)
        poses = np.array(poses, dtype=np.float64).reshape(len(idx), 4)
        if len(idx) and (idx.min() < -self.n or idx.max() >= self.n):  # numba won't check
            raise IndexError(f"team {self.name}: robot indices {idx} for {self.n} robots")
        return idx % self.n, poses

    def _striker_and_roles(self, striker: int) -> list[Role]:
        """After a compiled preparation: the role keeper told the striker and the roles."""
        rk = self.roles
        rk.striker = None if striker < 0 else striker
        rk.roles = roles = [_ROLES[c] for c in self._state[0].tolist()]
        return roles

    @property
    def fused(self) -> bool:
        """Whether :meth:`frame` is one compiled call: the compiled kernels are on and every
        robot of the team uses one compiled Bézier-family planner."""
        return self._fused is not None and accel.enabled()

    def frame(
        self,
        own: np.ndarray,
        others: np.ndarray,
        ball: np.ndarray,
        side: int,
        targets: tuple[np.ndarray, np.ndarray] | None = None,
        *,
        game: GameState | None = None,
        dt: float,
    ) -> tuple[TeamPlan, np.ndarray]:
        """A whole control frame: (the planned TeamPlan, (n, 2) wheel set-points rad/s)
        for a frame of ``dt`` s. Where :attr:`fused`, one compiled call (``frame_kernel``)
        does what :meth:`prepare`, :func:`plan_teams` and :func:`drive` do, with the same
        numbers; else those three. The call's whole time goes to the planner clock."""
        if not self.fused:
            plan = self.prepare(own, others, ball, side, targets, game=game)
            if self.n == 0:
                return plan, np.zeros((0, 2))
            plan_teams([self], [plan])
            wheels = drive(self.controller, [plan], dt)[0]
            return plan, self.guard(wheels, own, others, ball, side, plan.run_in, plan.keep)
        self.game = game
        fk, planner, (fp, ip, M, N, rows, stacks, values), cfp, top, bk = self._fused
        as_batch, batch_buffers = bk.as_batch, bk.batch_buffers
        kernel, tp, _ = self._kernel
        idx, poses = self._target_arrays(targets)
        rk = self.roles
        n = self.n
        out = batch_buffers(n, M, N)
        wheels = np.empty((n, 2))
        t0 = time.perf_counter()
        goals, arrive, run_in, starts, obstacles, touch, keep, striker = fk.team_frame(
            own, others, ball, float(side), tp, self._game_vector(game), self._state,
            self._back_to, -1 if rk.striker is None else rk.striker, idx, poses,
            self._faces, rows, stacks, fp, ip, cfp, top, float(dt), *out, wheels,
        )  # fmt: skip
        self.guard(wheels, own, others, ball, side, run_in, keep)
        clock = self.clock
        clock.seconds += time.perf_counter() - t0
        clock.replans += n
        roles = self._striker_and_roles(striker)
        batch = as_batch(planner, values, out)
        self._faces[:] = batch.face  # remembered for the faces' hysteresis
        plan = TeamPlan(
            roles=roles,
            goals=goals,
            batches=[(batch, None)],
            starts=starts,
            arrive=arrive,
            run_in=run_in,
            omega=own[:, 5].copy(),
            keep=keep,
        )
        self.last = plan
        return plan, wheels

    def _plan(self, roles, goals, arrive, run_in, starts, obstacles, touch, keep, own) -> TeamPlan:
        """The TeamPlan of a prepared frame, with a planning request per planner group
        (planner, robot indices or None for all, Request)."""
        n, faces = self.n, self._faces
        requests = []
        for planner, idx in self._groups.values():
            # the team's own arrays are well formed: no validation on the way
            if len(idx) == n:  # one planner for the whole team: no gathers
                req = Request(starts, goals, obstacles, run_in, faces.copy(), keep, touch)
                requests.append((planner, None, req))
            else:
                req = Request(
                    starts[idx],
                    goals[idx],
                    obstacles[idx],
                    run_in[idx],
                    faces[idx],
                    keep[idx],
                    touch[idx],
                )
                requests.append((planner, idx, req))
        return TeamPlan(
            roles=roles,
            goals=goals,
            starts=starts,
            arrive=arrive,
            run_in=run_in,
            omega=own[:, 5].copy(),
            keep=keep,
            requests=requests,
        )

    def plan(self, own: np.ndarray, others: np.ndarray, ball: np.ndarray, side: int) -> TeamPlan:
        """:meth:`prepare`, then every robot's path (see :func:`plan_teams`)."""
        plan = self.prepare(own, others, ball, side)
        plan_teams([self], [plan])
        return plan

    def act(
        self, own: np.ndarray, others: np.ndarray, ball: np.ndarray, side: int, dt: float
    ) -> np.ndarray:
        """(n, 2) wheel set-points [left, right] rad/s: :meth:`plan`, then the controller."""
        if self.n == 0:
            return np.zeros((0, 2))
        plan = self.plan(own, others, ball, side)
        wheels = drive(self.controller, [plan], dt)[0]
        return self.guard(wheels, own, others, ball, side, plan.run_in, plan.keep)

    def guard(
        self,
        wheels: np.ndarray,
        own: np.ndarray,
        others: np.ndarray,
        ball: np.ndarray,
        side: int,
        run_in: np.ndarray | None,
        keep: np.ndarray | None,
    ) -> np.ndarray:
        """The team's set-points ``wheels`` (n, 2) rad/s, changed in place by the command
        guard (``planners.guard``) where they would drive a robot into another within its
        horizon: every robot against every other (rows x, y, θ, vx, vy, ω), except that a
        robot striking (``run_in`` > 0 m) may push the opponents contesting the ball, as
        its path may (:meth:`_contest`); what the guard commands instead never takes a
        robot into the keep-out box its planner keeps it out of (``keep`` (n,): the box's
        side, 0 for none, as planned); and a robot where staying is a penalty kick is not
        guarded (``tactics.must_leave``)."""
        cfg = self.guard_config
        if not cfg.on or self.n == 0:
            return wheels
        striking = np.zeros(self.n) if run_in is None else run_in
        boxes = np.zeros(self.n, dtype=np.intp) if keep is None else keep
        front, half = self._keep_out
        if accel.enabled() and self._kernel is not None:
            from planners.guard_kernel import guard_team

            kernel, tp, _ = self._kernel
            free = self._free
            kernel.free_robots(own, boxes, float(side), tp, front, half, free)
            pitch = self._pitch
            guard_team(
                self._guard_vector, wheels, own, others, ball, striking, boxes, free,
                float(side), self.CONTEST, pitch.half_length - pitch.goal_area_depth,
                pitch.goal_area_half_width, front, half,
            )  # fmt: skip
            return wheels
        rows, opp = own.tolist(), others.tolist()
        limit = self.tactics.crowd_limit
        free = must_leave(rows, boxes.tolist(), side, self._pitch, limit, front, half)
        near = set(contesting(ball[0], ball[1], opp, -side, self._pitch, self.CONTEST))
        for i in range(self.n):
            if free[i]:
                continue
            bodies = [r for j, r in enumerate(rows) if j != i]
            bodies += [r for j, r in enumerate(opp) if not (striking[i] > 0.0 and j in near)]
            box = (float(boxes[i]), front, half)
            wheels[i] = guard_wheels(cfg, wheels[i], rows[i], bodies, box)
        return wheels


_ROLES = tuple(Role)  # by value
_NO_IDX = np.zeros(0, dtype=np.intp)
_NO_POSES = np.zeros((0, 4))


def _warm_scenes(n: int) -> list[tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """(own, others, ball) to compile a team kernel on: writable, as a match's copies, and
    read-only, as world snapshots (two signatures)."""
    rows = np.zeros((n, 6))
    rows[:, 0] = np.linspace(-0.5, 0.5, n)
    out = []
    for writeable in (True, False):
        own, others, ball = rows.copy(), rows.copy(), np.zeros(4)
        for a in (own, others, ball):
            a.flags.writeable = writeable
        out.append((own, others, ball))
    return out


def _compiled_preparation(team: Team) -> tuple:
    """(prepare_kernel, the team's numbers, a cache of game-state vectors), the kernel
    called once so that it is compiled (or loaded from numba's cache) before any clock
    runs."""
    from mirosot_sim.team import prepare_kernel as kernel

    tp = kernel.team_params(team)
    n = team.n
    for own, others, ball in _warm_scenes(n):
        kernel.prepare(
            own, others, ball, -1.0, tp, kernel.PLAY_VECTOR, team._state.copy(),
            team._back_to.copy(), -1, _NO_IDX, _NO_POSES,
        )  # fmt: skip
    return kernel, tp, {}


def _compiled_frame(team: Team) -> tuple | None:
    """(frame_kernel, the planner, its kernel inputs, the controller's vector, top speed,
    bezier_kernel) for a team whose robots all use one compiled Bézier-family planner
    (else None), the kernel called once so that it is compiled (or loaded from numba's
    cache)."""
    if len(team._groups) != 1:
        return None
    planner, _ = next(iter(team._groups.values()))
    if not isinstance(planner, BezierPlanner):
        return None
    from mirosot_sim.team import frame_kernel as fk
    from planners import bezier_kernel as bk

    n = team.n
    inputs = bk.planner_inputs(planner, _lams(((planner.config.lam_value, n),)))
    cfp, top = team.controller.kernel_params(), float(team.controller.config.max_speed)
    kernel, tp, _ = team._kernel
    _, _, M, N, rows, stacks, _ = inputs
    fp, ip = inputs[0], inputs[1]
    for own, others, ball in _warm_scenes(n):
        fk.team_frame(
            own, others, ball, -1.0, tp, kernel.PLAY_VECTOR, team._state.copy(),
            team._back_to.copy(), -1, _NO_IDX, _NO_POSES, team._faces.copy(), rows, stacks,
            fp, ip, cfp, top, 1 / 60, *bk.batch_buffers(n, M, N), np.empty((n, 2)),
        )  # fmt: skip
    return fk, planner, inputs, cfp, top, bk  # bk: no import statement in the frame


def plan_teams(teams: Sequence[Team], plans: Sequence[TeamPlan]) -> None:
    """Plan every prepared request of every team, in as few planner calls as possible
    (:func:`planners.plan_together`); fills each plan's ``batches`` and charges each team's
    clock its robots' share of the time."""
    owners, requests = [], []
    for t, plan in enumerate(plans):
        for planner, idx, *arrays in plan.requests:
            owners.append((t, idx))
            requests.append((planner, *arrays))
    if not requests:
        return
    t0 = time.perf_counter()
    batches = plan_together(requests)
    elapsed = time.perf_counter() - t0
    total = sum(len(r[1]) for r in requests)
    for (t, idx), batch in zip(owners, batches, strict=True):
        plans[t].batches.append((batch, idx))
        faces = teams[t]._faces  # remembered for the faces' hysteresis
        if idx is None:
            faces[:] = batch.face
        else:
            faces[idx] = batch.face
        clock = teams[t].clock
        clock.seconds += elapsed * len(batch) / total
        clock.replans += len(batch)


def drive(controller: WheelSpeedController, plans: Sequence[TeamPlan], dt: float) -> list:
    """Wheel set-points [left, right] (n, 2) for each plan, from one controller call.

    Every team's paths go through the controller together: at these sizes its cost is
    per call, not per robot.
    """
    parts, sizes = [], []
    for plan in plans:
        sizes.append(len(plan.roles))
        parts.extend((batch, idx, plan) for batch, idx in plan.batches)
    if not parts:
        return [np.zeros((n, 2)) for n in sizes]
    # every robot's [x, y, θ, v, ω, arrival speed] in one array, in the batches' order
    meas = np.empty((sum(len(p[0]) for p in parts), 6))
    row = 0
    for batch, idx, plan in parts:
        rows, k = slice(None) if idx is None else idx, len(batch)
        meas[row : row + k, :4] = plan.starts[rows]
        meas[row : row + k, 4] = plan.omega[rows]
        meas[row : row + k, 5] = plan.arrive[rows]
        row += k
    paths = [p[0] for p in parts]  # the controller stacks them (one joint call: as is)
    wheels = controller.command_rows(paths, meas, dt)
    out, row = [], 0
    for plan, n in zip(plans, sizes, strict=True):
        if len(plan.batches) == 1 and plan.batches[0][1] is None:  # the whole team at once
            out.append(wheels[row : row + n])
            row += n
            continue
        mine = np.zeros((n, 2))
        for batch, idx in plan.batches:
            k = len(batch)
            if idx is None:
                mine[:] = wheels[row : row + k]
            else:
                mine[idx] = wheels[row : row + k]
            row += k
        out.append(mine)
    return out
