"""The pymunk world: pitch walls, the ball and wheel-force driven robots."""

from __future__ import annotations

import copy
import math
import numbers
import pickle
from pathlib import Path

import numpy as np
import pymunk
import pymunk.batch as pb

from mirosot_sim.compiled import available
from mirosot_sim.config import GRAVITY, LeagueConfig, load_league
from mirosot_sim.formation import formation_poses
from mirosot_sim.physics import contacts as contact_log
from mirosot_sim.physics.batch import BodyIO, SpaceStepper, read_layout
from mirosot_sim.physics.drive import (
    RobotSpec,
    loaded_substep,
    motor_frame,
    motor_gain,
    rolling_wheels,
    wheel_set,
)
from mirosot_sim.pitch import Pitch
from mirosot_sim.state import TEAMS, WorldState, wrap_angle

# wall blocks reach this far outside the field so that nothing fast passes through them
_COLLISION_THICKNESS = 0.10  # m

_STATE_FIELDS = (
    pb.BodyFields.POSITION
    | pb.BodyFields.ANGLE
    | pb.BodyFields.VELOCITY
    | pb.BodyFields.ANGULAR_VELOCITY
)

# the torque drive writes the floor bodies' positions and headings too (physics/drive.py)
_LOADED_FIELDS = pb.BodyFields.POSITION | pb.BodyFields.ANGLE | pb.BodyFields.VELOCITY

# the torque drive's pin anchors on a floor body lie this far from the contact point (m):
# far enough that a substep's drift cannot turn the constraint's direction
_PIN_REACH = 1.0

# shape collision types, for whoever wants to listen to contacts
BALL, ROBOT, WALL, GOAL_BACK = 1, 2, 3, 4


def _compiled_default() -> bool:
    """Compiled substeps unless MIROSOT_NUMPY=1 or numba cannot be imported."""
    return available()


class World:
    """A MiroSot pitch with a ball and two teams of two-wheeled robots.

    Units are SI; the origin is the centre spot; blue defends -x. Robots are driven
    only through wheel-speed set-points (rad/s), which the motor model tracks.
    """

    def __init__(self, league: LeagueConfig, blue: int | None = None, yellow: int | None = None):
        self.league = league
        self.pitch = Pitch.from_config(league.pitch)
        self.robot = RobotSpec.from_config(league.robot)
        sizes = {}
        most = min(len(league.formations.kickoff_attack), len(league.formations.kickoff_defend))
        for team, n in (("blue", blue), ("yellow", yellow)):
            n = league.team_size if n is None else n
            if isinstance(n, bool) or not isinstance(n, numbers.Integral) or not 0 <= n <= most:
                raise ValueError(
                    f"team size for {team} must be an integer in 0..{most} (the league's "
                    f"formations have {most} slots), got {n!r}"
                )
            sizes[team] = int(n)
        self.team_sizes: dict[str, int] = sizes
        self.n_robots = sizes["blue"] + sizes["yellow"]
        phys = league.physics
        self.control_dt = 1.0 / phys.control_hz
        self.substeps = phys.substeps
        self.dt = self.control_dt / phys.substeps
        self.ball_radius = league.ball.diameter_mm / 2000.0
        self._offset = {"blue": 0, "yellow": sizes["blue"]}
        preset = league.preset
        self.preset = preset.name
        # torque: traction bounded by the motors as well as the tyres (physics/drive.py)
        self.torque = preset.drive.model == "torque"
        sp = preset.spread
        self._spread = (sp.wheel_radius, sp.motor_gain, sp.top_speed)
        # the ideal drive runs the original substeps, bit for bit; any other the general ones
        self.loaded = self.torque or any(self._spread)
        # Each substep's arithmetic compiled (physics.kernels) or in numpy (the reference);
        # the same switch as the planners': MIROSOT_NUMPY=1 selects numpy.
        self.compiled: bool = _compiled_default()
        self._build()
        self.reset()

    @classmethod
    def from_config(
        cls,
        league: str | Path | LeagueConfig = "middle",
        blue: int | None = None,
        yellow: int | None = None,
    ) -> World:
        """A world for a league name (``middle``, ``small``), a league TOML path or config.

        ``blue`` / ``yellow`` override the league's team size (0 allowed).
        """
        cfg = league if isinstance(league, LeagueConfig) else load_league(league)
        return cls(cfg, blue=blue, yellow=yellow)

    # --- construction ------------------------------------------------------------------

    def _build(self) -> None:
        lg, spec, n = self.league, self.robot, self.n_robots
        space = pymunk.Space()
        space.iterations = lg.physics.solver_iterations
        space.collision_slop = lg.physics.collision_slop_mm / 1000.0
        space.collision_persistence = 1  # 0 would switch collisions off in pymunk 7.3
        space.sleep_time_threshold = math.inf
        for kind, poly in self.pitch.wall_blocks(_COLLISION_THICKNESS):
            shape = pymunk.Poly(space.static_body, [tuple(p) for p in poly])
            shape.elasticity = 1.0 if kind == "wall" else lg.pitch.goal_wall_elasticity
            shape.friction = 1.0
            shape.collision_type = WALL if kind == "wall" else GOAL_BACK
            space.add(shape)
        for tri in self.pitch.corner_triangles():
            shape = pymunk.Poly(space.static_body, [tuple(p) for p in tri])
            shape.elasticity, shape.friction, shape.collision_type = 1.0, 1.0, WALL
            space.add(shape)

        ball = pymunk.Body(lg.ball.mass_kg, math.inf)  # its spin plays no part in 2D
        bshape = pymunk.Circle(ball, self.ball_radius)
        bshape.elasticity = lg.ball.wall_restitution
        bshape.friction = lg.ball.contact_friction
        bshape.collision_type = BALL
        bshape.entity = contact_log.BALL
        space.add(ball, bshape)

        robots, wheels, joints = [], [], []
        moment = pymunk.moment_for_box(spec.mass, (spec.size, spec.size))
        for i in range(n):
            body = pymunk.Body(spec.mass, moment)
            shape = pymunk.Poly.create_box(body, (spec.size, spec.size))
            shape.elasticity = spec.elasticity
            shape.friction = spec.contact_friction
            shape.collision_type = ROBOT
            shape.entity = i  # the contact log's name for it (blue first)
            space.add(body, shape)
            robots.append(body)
        for body in robots:
            for side in (1.0, -1.0):  # left wheel at +y in the robot frame, then right
                floor = pymunk.Body(body_type=pymunk.Body.KINEMATIC)
                contact = (0.0, side * spec.axle_length / 2)
                if self.torque:
                    # traction along the heading: a one-dimensional constraint with its own
                    # cap (set per wheel in reset). Side grip: one constraint across the
                    # heading at the axle's centre, from the left wheel's floor, capped at
                    # both tyres' grip: the wheels share one axle, so a side force at either
                    # contact point has no lever arm and the two are one constraint
                    parts = [(pymunk.PinJoint(floor, body, (_PIN_REACH, 0.0), contact), 1.0)]
                    if side > 0:
                        side_grip = pymunk.PinJoint(floor, body, (0.0, _PIN_REACH), (0.0, 0.0))
                        parts.insert(0, (side_grip, 2.0))
                else:
                    parts = [(pymunk.PivotJoint(body, floor, contact, (0, 0)), 1.0)]
                space.add(floor)
                for joint, tyres in parts:
                    joint.max_bias = 0.0  # a velocity constraint only: no positional pull
                    joint.max_force = tyres * spec.grip_force
                    joint.collide_bodies = False
                    space.add(joint)
                    joints.append(joint)
                wheels.append(floor)
        # rolling resistance: a velocity constraint to the ground whose force is capped at
        # c·m·g, so a body decelerates at c·g, stops, and never creeps back
        for body, c in [(ball, lg.ball.rolling_resistance)] + [
            (b, spec.rolling_resistance) for b in robots
        ]:
            drag = pymunk.PivotJoint(body, space.static_body, (0.0, 0.0), (0.0, 0.0))
            drag.max_bias = 0.0
            drag.max_force = c * body.mass * GRAVITY
            space.add(drag)
        contact_log.install(space, contact_log.ContactLog(), BALL, ROBOT)
        self.space, self._ball, self._robots = space, ball, robots
        self._floors, self._joints = wheels, joints
        self.wheels = wheel_set(spec, n, self.torque, self._spread)  # redrawn by reset
        self._wheel = np.zeros((n, 2))  # the motors' speeds [left, right], rad/s
        # the torque drive's real wheel speeds (a stalled wheel's ~0); else _wheel's
        self._reading = self._wheel if not self.loaded else np.zeros((n, 2))
        self._cmd = np.zeros((n, 2))  # set-points, rad/s
        self.t, self.frame = 0.0, 0
        self.score = {t: 0 for t in TEAMS}
        # the space as built, for reset(): a played space keeps its joints' accumulated
        # impulses (warm starts), cached contacts and collision-tree layout, so placing the
        # bodies back alone would not replay a run bit for bit
        self._pristine = pickle.dumps(
            (space, ball, robots, wheels, joints), protocol=pickle.HIGHEST_PROTOCOL
        )
        self._bind_buffers()

    def _bind_buffers(self) -> None:
        """Batch buffers and their numpy views; body order: ball, robots, floors, static."""
        n = self.n_robots
        order = [self._ball.id] + [b.id for b in self._robots] + [f.id for f in self._floors]
        ids = pb.Buffer()
        pb.get_space_bodies(self.space, pb.BodyFields.BODY_ID, ids)
        got = list(memoryview(ids.int_buf()).cast("P"))
        if got[: len(order)] != order or len(got) != len(order) + 1:
            raise RuntimeError("pymunk body order is not the one the batch buffers assume")
        nb = len(got)
        self._vel = np.zeros((nb, 2))
        if self.loaded:
            wcols, wstride = read_layout(_LOADED_FIELDS)
            self._out = np.zeros((nb, wstride))
            self._io = BodyIO(self.space, _STATE_FIELDS, _LOADED_FIELDS, self._out)
            F = pb.BodyFields
            self._out_cols = (wcols[F.POSITION], wcols[F.ANGLE], wcols[F.VELOCITY])
            ws = self.wheels  # packed for the kernel: its dispatch costs per argument
            self._per_wheel = np.ascontiguousarray(np.stack([ws.radius, ws.gain, ws.top]))
        else:
            self._io = BodyIO(self.space, _STATE_FIELDS, pb.BodyFields.VELOCITY, self._vel)
        self._stepper = SpaceStepper(self.space)  # the substeps straight to chipmunk
        cols, stride = self._io.columns, self._io.stride
        self._snap = self._io.view.reshape(nb, stride)  # every read refills it
        F = pb.BodyFields
        p, a, v, w = cols[F.POSITION], cols[F.ANGLE], cols[F.VELOCITY], cols[F.ANGULAR_VELOCITY]
        self._col_angle, self._col_omega, self._col_vel = a, w, v
        self._ccols = np.array([a, w, v], dtype=np.int64)
        self._handles = None  # set by _warm_up when the substeps are compiled
        self._col_pos = p
        self._robot_cols = np.array([p, p + 1, a, v, v + 1, w])  # -> [x, y, θ, vx, vy, ω]
        if self.loaded:
            self._kcols = np.array([p, a, w, v, *self._out_cols], dtype=np.int64)
        self._ball_cols = np.array([p, p + 1, v, v + 1])  # -> [x, y, vx, vy]
        self._floor_vel = self._vel[1 + n : 1 + 3 * n].reshape(n, 2, 2)  # [robot, wheel, xy]
        self._cs = np.zeros((n, 2))
        self._gain, self._limit = motor_gain(self.robot, self.dt)
        self._log = contact_log.log_of(self.space, ROBOT)
        self._impulses = contact_log.ImpulseReader(self.space, [b.id for b in self._robots])
        self.contacts = contact_log.Contacts()
        if self.compiled:
            self._warm_up()

    def _warm_up(self) -> None:
        """Compile the substep kernels (or load them from numba's cache) now, on the real
        buffers' types, so that the first timed step does not pay for it. Writes only the
        velocity buffer, which every substep refills before writing it to the bodies."""
        from . import ccall, kernels

        # the substep loops in one compiled call each, where pymunk's handles allow
        h = ccall.Handles(self.space, self._io)
        self._handles = h if h.ok else None
        if h.ok:  # no substeps: compiled, nothing stepped
            counts, clock = h.counts, self._log.clock.copy()
            snap, empty = self._snap, np.zeros((0, self.n_robots, 2))
            ccall.substeps(
                h.ptrs, *counts, snap, self._ccols, self.dt, empty, self._vel, clock, 0.0
            )
            if self.loaded:
                ccall.loaded_substeps(
                    h.ptrs, *counts, snap, self._kcols, np.zeros(4), self._wheel.copy(),
                    self._cmd, self._per_wheel, self._out, clock, 0.0, 0,
                )  # fmt: skip
        n = self.n_robots
        kernels.snapshot(
            self._snap, self._ball_cols, self._robot_cols, n, np.empty(4), np.empty((n, 6))
        )
        rims = np.zeros((1, self.n_robots, 2))
        kernels.motor_rims(self._wheel.copy(), self._cmd.copy(), 0.0, 0.0, 1.0, rims)
        kernels.substep_velocities(
            self._snap, self._col_angle, self._col_omega, self._col_vel, self.dt, rims[0],
            self._vel,
        )  # fmt: skip
        if self.loaded:
            ws, cols = self.wheels, self._cols4()
            kernels.loaded_substep(
                self._snap, self._kcols, np.zeros(4), self._wheel.copy(), self._cmd,
                self._per_wheel, self._out,
            )  # fmt: skip
            kernels.rolling_wheels(
                self._snap, *cols, 0.5, self._wheel, ws.radius, ws.rolls, self._reading.copy()
            )

    def _cols4(self) -> tuple[int, int, int, int]:
        """Columns of position, angle, angular velocity and velocity in ``self._snap``."""
        return self._col_pos, self._col_angle, self._col_omega, self._col_vel

    def _refresh(self) -> None:
        """Re-read every body's state into ``self._snap``."""
        self._io.read()
        self._state = None

    # --- set-up ------------------------------------------------------------------------

    def reset(self, seed: int | None = None) -> WorldState:
        """Kick-off formation (blue kicks off), ball on the centre spot, motors stopped, clock 0.

        ``seed`` seeds ``self.np_random`` for callers and draws the robots' spread of wheel
        radius, motor gain and top speed (the preset's ``[spread]``; None draws seed 0's):
        the physics has no other randomness. The space is re-seated from its state as built
        (same world object, same compiled kernels), so whatever was played before, the
        same set-points replay bit for bit.
        """
        self.np_random = np.random.default_rng(seed)
        parts = pickle.loads(self._pristine)
        self.space, self._ball, self._robots, self._floors, self._joints = parts
        self._wheel[...] = 0.0
        self._reading[...] = 0.0
        self._cmd[...] = 0.0
        self.wheels = wheel_set(self.robot, self.n_robots, self.torque, self._spread, seed)
        for a in vars(self.wheels).values():
            a.flags.writeable = False
        if self.torque:  # each wheel's traction cap: its motor's force or its grip
            traction = [j for k, j in enumerate(self._joints) if k % 3]  # [side, left, right]
            for joint, cap in zip(traction, self.wheels.traction.ravel(), strict=True):
                joint.max_force = float(cap)
        self._bind_buffers()
        self.t, self.frame = 0.0, 0
        self.score = {t: 0 for t in TEAMS}
        f = self.league.formations
        for team, side, slots in (("blue", -1, f.kickoff_attack), ("yellow", 1, f.kickoff_defend)):
            poses = formation_poses(self.pitch, slots, self.team_sizes[team], side)
            for i, (x, y, th) in enumerate(poses):
                self._place(self._offset[team] + i, x, y, th)
        self._ball.position = (0.0, 0.0)
        self._ball.velocity = (0.0, 0.0)
        self._refresh()
        return self.state()

    def _index(self, team: str, index: int) -> int:
        if team not in self._offset:
            raise ValueError(f"unknown team {team!r}; teams are 'blue' and 'yellow'")
        n = self.team_sizes[team]
        if (
            isinstance(index, bool)
            or not isinstance(index, numbers.Integral)
            or not (0 <= index < n)
        ):
            raise ValueError(f"no robot {team} {index!r}: {team} has robots 0..{n - 1}")
        return self._offset[team] + int(index)

    def _check_finite(self, what: str, **values: float) -> None:
        for key, v in values.items():
            if isinstance(v, bool) or not isinstance(v, numbers.Real) or not math.isfinite(v):
                raise ValueError(f"{what}: {key} must be a finite number, got {v!r}")

    def place_ball(self, x: float, y: float, vx: float = 0.0, vy: float = 0.0) -> None:
        """Put the ball at (x, y) m with velocity (vx, vy) m/s."""
        self._check_finite("place_ball", x=x, y=y, vx=vx, vy=vy)
        if not self.pitch.is_inside_playable(np.array([x, y]), self.ball_radius * 0.999):
            raise ValueError(f"place_ball: ({x}, {y}) is not inside the pitch or a goal")
        self._ball.position = (float(x), float(y))
        self._ball.velocity = (float(vx), float(vy))
        self._refresh()

    def place_robot(
        self, team: str, index: int, x: float, y: float, theta: float, speed: float = 0.0
    ) -> None:
        """Put a robot at (x, y) m facing θ rad, moving straight at ``speed`` m/s along θ
        (negative: backwards) with its wheels turning and commanded to match (0: at rest,
        motors stopped)."""
        i = self._index(team, index)
        self._check_finite(f"place_robot {team} {index}", x=x, y=y, theta=theta, speed=speed)
        if not self.pitch.is_inside_playable(np.array([x, y]), self.robot.size / 2 * 0.999):
            raise ValueError(f"place_robot {team} {index}: ({x}, {y}) is not inside the pitch")
        if abs(speed) > self.robot.max_speed:
            raise ValueError(
                f"place_robot {team} {index}: speed must be within ±{self.robot.max_speed:g} "
                f"m/s (the top speed), got {speed!r}"
            )
        self._place(i, float(x), float(y), float(theta), float(speed))
        self._refresh()

    def _place(self, i: int, x: float, y: float, theta: float, speed: float = 0.0) -> None:
        body = self._robots[i]
        vx, vy = speed * math.cos(theta), speed * math.sin(theta)
        body.position, body.angle = (x, y), theta
        body.velocity, body.angular_velocity = (vx, vy), 0.0
        half = self.robot.axle_length / 2
        for k, side in ((2 * i, 1.0), (2 * i + 1, -1.0)):
            self._floors[k].position = body.local_to_world((0.0, side * half))
            self._floors[k].velocity = (vx, vy)
            if self.loaded:
                self._floors[k].angle = theta
        self._wheel[i] = speed / (self.wheels.radius[i] if self.loaded else self.robot.wheel_radius)
        self._reading[i] = self._wheel[i]
        self._cmd[i] = speed / self.robot.wheel_radius

    # --- control -----------------------------------------------------------------------

    def set_wheel_speeds(self, team: str, index: int, left: float, right: float) -> None:
        """Wheel-speed set-points in rad/s, held until changed; clipped to ±max_wheel_speed."""
        i = self._index(team, index)
        self._check_finite(f"robot {team} {index}", left=left, right=right)
        m = self.robot.max_wheel_speed
        self._cmd[i] = np.clip((left, right), -m, m)
        self._state = None

    def set_team_wheel_speeds(self, team: str, speeds: np.ndarray) -> None:
        """All set-points of one team at once: (n, 2) [left, right] rad/s."""
        if team not in self._offset:
            raise ValueError(f"unknown team {team!r}; teams are 'blue' and 'yellow'")
        n = self.team_sizes[team]
        speeds = np.asarray(speeds, dtype=float)
        if speeds.shape != (n, 2):
            raise ValueError(f"{team} wheel speeds must have shape ({n}, 2), got {speeds.shape}")
        bad = np.flatnonzero(~np.isfinite(speeds).all(axis=1))
        if bad.size:
            raise ValueError(
                f"robot {team} {bad[0]}: wheel speeds must be finite, got {speeds[bad[0]].tolist()}"
            )
        o = self._offset[team]
        m = self.robot.max_wheel_speed
        np.clip(speeds, -m, m, out=self._cmd[o : o + n])
        self._state = None

    def _set_commands(self, speeds: np.ndarray) -> None:
        """:meth:`set_all_wheel_speeds` for a caller whose set-points are an (N, 2) float64
        array (a match's): only the finite check (which raises as it does there)."""
        m = self.robot.max_wheel_speed
        if self.compiled:
            from . import kernels

            if not kernels.clip_commands(speeds, m, self._cmd):
                self.set_all_wheel_speeds(speeds)  # raises, naming the robot
        else:
            if not math.isfinite(float(speeds.sum())):
                self.set_all_wheel_speeds(speeds)  # raises, naming the robot
            np.clip(speeds, -m, m, out=self._cmd)
        self._state = None

    def set_all_wheel_speeds(self, speeds: np.ndarray) -> None:
        """Set-points of every robot, blue first: (n_blue + n_yellow, 2) [left, right] rad/s."""
        speeds = np.asarray(speeds, dtype=float)
        if speeds.shape != (self.n_robots, 2):
            raise ValueError(
                f"wheel speeds must have shape ({self.n_robots}, 2), got {speeds.shape}"
            )
        nb = self.team_sizes["blue"]
        # validate both teams before applying either (a finite sum: all finite, cheaply)
        if not math.isfinite(float(speeds.sum())) and not np.isfinite(speeds).all():
            bad = int(np.flatnonzero(~np.isfinite(speeds).all(axis=1))[0])
            team, idx = ("blue", bad) if bad < nb else ("yellow", bad - nb)
            raise ValueError(
                f"robot {team} {idx}: wheel speeds must be finite, got {speeds[bad].tolist()}"
            )
        m = self.robot.max_wheel_speed
        np.clip(speeds, -m, m, out=self._cmd)
        self._state = None

    # --- stepping ----------------------------------------------------------------------

    def step(self, frames: int = 1) -> None:
        """Advance whole control frames of ``substeps`` fixed physics steps each.

        The step never varies: pymunk warm-starts contacts with last step's impulse scaled
        by the ratio of the steps but keeps the unscaled sum, so a changing step pumps
        energy into a bouncing contact (a 2 m/s ball left a wall at 0.95 m/s, not 0.39).
        """
        if isinstance(frames, bool) or not isinstance(frames, numbers.Integral) or frames < 0:
            raise ValueError(f"frames must be a whole number >= 0, got {frames!r}")
        self._log.clear()
        for _ in range(int(frames)):
            self._substeps(self.substeps)
            self._impulses.add(self._log, float(self.substeps))
            self.frame += 1
        self._state = None
        self.t = self.frame * self.control_dt
        self.contacts = self._log.take()

    def _substeps(self, k: int) -> None:
        if self.loaded:
            self._substeps_loaded(k)
        elif self.compiled:
            self._substeps_compiled(k)
        else:
            self._substeps_numpy(k)

    def _substeps_loaded(self, k: int) -> None:
        """The torque / spread drive (physics/drive.py): each substep one call fills the
        write buffer (the motors advanced from the wheels' rolling speeds), one batched
        write, the step, one batched read; the rolling wheels read their contact speed at
        the end."""
        read, write, dt = self._io.read, self._io.write, self.dt
        snap, out, wheel, cmd, ws = self._snap, self._out, self._wheel, self._cmd, self.wheels
        cols, wc, half = self._cols4(), self._out_cols, self.robot.axle_length / 2
        gain, limit = self._gain, self._limit
        log, t0 = self._log, self.frame * self.control_dt
        if self.compiled:
            from . import ccall, kernels

            fill, kcols, per_wheel = kernels.loaded_substep, self._kcols, self._per_wheel
            params = np.array([dt, half, gain, limit])
            with self._stepper as space_step:
                h = self._handles
                if h is not None and h.io is self._io and self._stepper.direct:
                    ccall.loaded_substeps(
                        h.ptrs, *h.counts, snap, kcols, params, wheel, cmd, per_wheel, out,
                        log.clock, t0, k,
                    )  # fmt: skip
                else:
                    for j in range(k):
                        fill(snap, kcols, params, wheel, cmd, per_wheel, out)
                        write()
                        log.t = t0 + j * dt
                        space_step(dt)
                        read()
            kernels.rolling_wheels(snap, *cols, half, wheel, ws.radius, ws.rolls, self._reading)
            return
        with self._stepper as space_step:
            for j in range(k):
                loaded_substep(snap, cols, wc, dt, half, wheel, cmd, gain, limit, ws, out)
                write()
                log.t = t0 + j * dt
                space_step(dt)
                read()
        rolling_wheels(snap, cols, half, wheel, ws, self._reading)

    def _substeps_compiled(self, k: int) -> None:
        """_substeps_numpy with each substep's arithmetic in one compiled call, and the
        whole loop in one (``ccall.substeps``) where pymunk's handles allow."""
        from . import ccall, kernels

        rims = np.empty((k, self.n_robots, 2))
        kernels.motor_rims(
            self._wheel, self._cmd, self._gain, self._limit, self.robot.wheel_radius, rims
        )
        read, write, dt = self._io.read, self._io.write, self.dt
        fill, snap, vel = kernels.substep_velocities, self._snap, self._vel
        ca, co, cv = self._col_angle, self._col_omega, self._col_vel
        log, t0 = self._log, self.frame * self.control_dt
        with self._stepper as space_step:
            h = self._handles
            if h is not None and h.io is self._io and self._stepper.direct:
                ccall.substeps(h.ptrs, *h.counts, snap, self._ccols, dt, rims, vel, log.clock, t0)
                return
            for j in range(k):
                fill(snap, ca, co, cv, dt, rims[j], vel)
                write()
                log.t = t0 + j * dt
                space_step(dt)
                read()

    def _substeps_numpy(self, k: int) -> None:
        n, dt, io = self.n_robots, self.dt, self._io
        read, write = io.read, io.write
        vel, fvel = self._vel, self._floor_vel
        # the motors over the whole frame at once: the set-points hold for the frame
        wheels = motor_frame(self._wheel, self._cmd, self._gain, self._limit, k)
        rims = (wheels * self.robot.wheel_radius)[:, :, :, None]  # (k, n, 2, 1) m/s
        cos_out, sin_out = self._cs[:, 0], self._cs[:, 1]
        cs3 = self._cs[:, None, :]
        snap = self._snap  # refilled in place by every read
        theta, omega, moving, out = (
            snap[1 : 1 + n, self._col_angle],
            snap[1 : 1 + n, self._col_omega],
            snap[: 1 + n, self._col_vel : self._col_vel + 2],
            vel[: 1 + n],
        )
        heading = np.zeros(n)
        mul, add = np.multiply, np.add
        log, t0 = self._log, self.frame * self.control_dt
        with self._stepper as space_step:
            for j in range(k):
                log.t = t0 + j * dt
                # the heading at the end of the substep: the solved velocity then lies along the
                # heading the body ends the step with, so eq. 12 holds exactly in a steady turn
                mul(omega, dt, out=heading)
                add(heading, theta, out=heading)
                np.cos(heading, out=cos_out)
                np.sin(heading, out=sin_out)
                mul(rims[j], cs3, out=fvel)
                out[...] = moving  # the batch write covers every body: keep theirs
                write()
                space_step(dt)
                read()
        self._wheel[...] = wheels[-1]

    def set_score(self, score: dict[str, int]) -> None:
        """Record the score (kept by the referee) so that snapshots carry it."""
        self.score = {t: int(score[t]) for t in TEAMS}
        self._state = None

    # --- reading -----------------------------------------------------------------------

    def state(self) -> WorldState:
        """A snapshot of the ball, the robots and their wheels (copies, read-only).

        Snapshots are immutable, so the same one is handed out until the world changes.
        """
        if self._state is not None:
            return self._state
        snap = self._snap
        n = self.n_robots
        if self.compiled:
            from . import kernels

            ball, rob = np.empty(4), np.empty((n, 6))
            kernels.snapshot(snap, self._ball_cols, self._robot_cols, n, ball, rob)
        else:
            ball = snap[0, self._ball_cols]
            rob = snap[1 : 1 + n][:, self._robot_cols]
            rob[:, 2] = wrap_angle(rob[:, 2])
        reading, cmd = self._reading.copy(), self._cmd.copy()  # each team's rows: views
        for a in (ball, rob, reading, cmd):  # and so are the views
            a.flags.writeable = False
        robots, wheels, cmds = {}, {}, {}
        for team in TEAMS:
            o, k = self._offset[team], self.team_sizes[team]
            robots[team] = rob[o : o + k]
            wheels[team] = reading[o : o + k]
            cmds[team] = cmd[o : o + k]
        self._state = WorldState.of_read_only(
            self.t, self.frame, ball, robots, wheels, cmds, dict(self.score)
        )
        if self._offset["blue"] == 0:  # the teams are rows of one array, blue first
            self._state.__dict__["_all"] = rob
        return self._state

    def copy(self) -> World:
        """An independent world that continues bit-identically to this one.

        pymunk's pickled spaces drop the solver's cached contact impulses, so a copy alone
        would drift apart. Both this world and the copy are therefore re-seated from the same
        pickled state: the two continue identically, and a run that copies at the same frames
        is itself reproducible.
        """
        parts = (self.space, self._ball, self._robots, self._floors, self._joints)
        blob = pickle.dumps(parts, protocol=pickle.HIGHEST_PROTOCOL)
        new = copy.copy(self)
        for world in (self, new):
            world.space, world._ball, world._robots, world._floors, world._joints = pickle.loads(
                blob
            )
            world._bind_buffers()
        new._wheel, new._cmd = self._wheel.copy(), self._cmd.copy()
        new._reading = new._wheel if not self.loaded else self._reading.copy()
        new.wheels = self.wheels  # read-only arrays: shared
        new.np_random = copy.deepcopy(self.np_random)
        return new
