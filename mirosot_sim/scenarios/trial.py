"""Run strike scenes in the physics world, through a planner and the project's controller.

Every frame the striker follows the documented call sequence (``planners.strike``):
``strike_goal`` → ``planner.plan`` (the other robots as obstacles, the ball it plays, the
run-in, the last face, the robots contesting the ball that it may push, by the team's
rule: ``mirosot_sim.team.striking.contesting``; the others are all opponents) →
``controller.command`` with the strike speed → the command guard (``planners.guard``,
against the other robots but those it may push, as the team's) → the world's wheels.
The other robots stand or wander under random wheel commands. A trial ends at the
striker's first touch of the ball (judged when the ball leaves its face), when another robot
touches the ball first (void), when the striker stalls, or at the time limit.

Under a preset other than ``ideal`` the striker's software sees what a team's does: its
camera (delayed, noisy, missed detections), its estimator's output, and its commands
reach it over the radio's delay (the same pipeline as a match's, ``mirosot_sim.match``);
the world's drive and the robots' spread are the preset's too.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass

import numpy as np

from mirosot_sim.config import GRAVITY, LeagueConfig, load_league, with_preset
from mirosot_sim.match.radio import Radio
from mirosot_sim.physics import World
from mirosot_sim.physics.contacts import BALL, EpisodeCounter
from mirosot_sim.physics.drive import RobotSpec
from mirosot_sim.pitch import Pitch
from mirosot_sim.scenarios.metrics import Tracker, TrialMetrics
from mirosot_sim.scenarios.strike import StrikeScene, StrikeSuite
from mirosot_sim.scenarios.wander import Wanderers
from mirosot_sim.state import WorldState
from mirosot_sim.team.calibration import WheelCalibration, calibration_drive
from mirosot_sim.team.perception import DriveModel, Perception
from mirosot_sim.team.striking import FIELD_MARGIN, contesting, strike_config
from mirosot_sim.vision import Camera
from planners import (
    CommandGuard,
    Path,
    StrikeConfig,
    WheelSpeedController,
    get_planner,
    strike_goal,
)
from planners.controller import ControllerConfig

OUTCOMES = ("hit", "off_angle", "timeout", "stalled", "void")
STALL_SECONDS = 1.5  # no progress for this long (m below) while not at the ball: stalled
STALL_MOVE = 0.03
LEAVE_SECONDS = 0.3  # the ball's direction is read when it leaves the face, or after this
PRIME_SECONDS = 1.0  # of the scene's past the striker's camera, estimator and radio have seen
WARM_UP_SECONDS = 3.0  # of a calibration drive before a trial, under a preset that calibrates


@dataclass(frozen=True)
class StrikeResult:
    """One trial. ``angle_deg``: the ball's direction when it left the striker, against
    the aim from where it was touched (nan without a touch); ``contacts``: robot-robot
    contacts the striker was in; ``plan_us``: mean wall time per replan (µs)."""

    family: str
    seed: int
    planner: str
    outcome: str
    angle_deg: float
    time_s: float
    contacts: int
    distance_m: float
    plan_us: float
    replans: int

    def success(self, degrees: float) -> bool:
        return self.outcome in ("hit", "off_angle") and abs(self.angle_deg) <= degrees

    def to_dict(self) -> dict:
        return asdict(self)


class StrikeRunner:
    """Plays strike scenes for one planner (a registry name and its parameters).

    Under a preset whose teams calibrate their robots' wheels (``[calibration]``), each
    trial's robot (its own spread, drawn from the scene's seed) is first calibrated as a
    match calibrates it by the time it strikes: ``WARM_UP_SECONDS`` of the calibration
    drive in the middle of the pitch, the others and the ball out of the way, through
    its camera and the team's fit; ``warm=False`` starts the fit from nothing at the
    trial's first frame instead (a robot calibrated only as it drives to the ball).
    Under a preset with a camera, each trial starts with the striker's camera, estimator
    and radio as ``PRIME_SECONDS`` of the scene's past left them (:meth:`_prime`).
    ``guard``: overrides of the command guard's parameters (``{"horizon": 0}``: none).
    """

    def __init__(
        self,
        planner: str,
        params: dict | None = None,
        league: str | LeagueConfig = "middle",
        suite: StrikeSuite | None = None,
        strike: StrikeConfig | None = None,
        preset: str | None = None,
        warm: bool = True,
        guard: dict | None = None,
    ) -> None:
        self.league = league if isinstance(league, LeagueConfig) else load_league(league)
        self.warm = warm
        if preset is not None:
            self.league = with_preset(self.league, preset)
        self.preset = self.league.preset.name
        self._worlds: dict[int, World] = {}
        world = self._world(0)
        spec = world.robot
        field = world.pitch.planner_field(FIELD_MARGIN)
        self.name = planner
        self.planner = get_planner(planner, **{**field, **(params or {})})
        pre = self.league.preset
        delay = pre.radio.delay_frames
        self.controller = WheelSpeedController(
            wheel_radius=spec.wheel_radius,
            axle_length=spec.axle_length,
            max_wheel_speed=spec.max_wheel_speed,
            max_accel=spec.max_accel,
            # without an estimator (which predicts over the radio's delay itself) the pose
            # is predicted over the delay here (README: presets)
            latency=ControllerConfig.latency
            + (delay * world.control_dt if pre.vision.velocities == "exact" else 0.0),
        )
        self._estimated = pre.vision.velocities == "estimated"
        self.guard = CommandGuard.for_robot(spec, **(guard or {}))  # as the team's
        m = self.league.match  # the camera's noise (m, rad)
        self._noise = (m.vision_noise_mm / 1000.0, math.radians(m.vision_noise_deg))
        self._delay = delay
        self.suite = suite or StrikeSuite()
        self.strike = strike or strike_config(self.league)

    @property
    def pitch(self) -> Pitch:
        """The pitch the trials are played on."""
        return self._world(0).pitch

    @property
    def robot(self) -> RobotSpec:
        """The robots' spec (size, wheels, motors)."""
        return self._world(0).robot

    def _world(self, others: int) -> World:
        if others not in self._worlds:
            self._worlds[others] = World(self.league, blue=1, yellow=others)
        return self._worlds[others]

    def _senses(self, world: World, seed: int):
        """The striker's camera, estimator and wheel calibration (or None: exact states)
        and its radio."""
        pre = self.league.preset
        cam = est = cal = None
        if self._estimated:
            noise = self._noise
            cam = self._camera(world, np.random.default_rng([seed, 0xC4]))
            own = np.zeros((1, world.n_robots), dtype=bool)
            own[0, 0] = True  # the striker's software knows the striker's commands
            model = DriveModel.nominal(world.robot, self._delay)
            est = Perception(
                pre.estimator, world.n_robots, world.control_dt, pre.vision.latency_frames, 1,
                own, model,
            )  # fmt: skip
            if pre.calibration.window_frames:
                view = np.full(world.n_robots, -1)
                view[0] = 0  # the striker's team calibrates the striker
                cal = WheelCalibration.for_world(world, view, noise, model)
        radio = Radio(1, self._delay) if self._delay else None
        return cam, est, cal, radio

    def _camera(self, world: World, rng: np.random.Generator) -> Camera:
        """The striker's team's camera on ``world``, its noise drawn from ``rng``."""
        return Camera(world.n_robots, self.league.preset.vision, *self._noise, rng, views=1)

    def _warm_up(self, world: World, cal: WheelCalibration, scene: StrikeScene) -> None:
        """Calibrate the striker by the calibration drive from (-0.5, 0), the others
        along the far touch line and the ball in a far corner (fit kept, motion dropped)."""
        world.place_ball(0.9, -0.75)
        world.place_robot("blue", 0, -0.5, 0.0, 0.0)
        for i in range(len(scene.others)):
            world.place_robot("yellow", i, -0.6 + 0.3 * i, 0.8, 0.0)
        cam = self._camera(world, np.random.default_rng([scene.seed, 0xCA]))  # its own stream
        radio = Radio(1, self._delay)
        meant = np.zeros((world.n_robots, 2))
        for _ in range(int(round(WARM_UP_SECONDS / world.control_dt))):
            s = world.state()
            cal.observe(*cam.capture(s.all_robots(), s.ball))
            meant[0] = calibration_drive(s.t)
            out = radio.send(cal.send(meant)[:1])[0]
            world.set_wheel_speeds("blue", 0, out[0], out[1])
            world.step(1)
        cal.restart()

    def _prime(self, world: World, scene: StrikeScene, cam, est, cal, radio) -> None:
        """The striker's software as it stands when the scene begins in a match: its camera
        has been watching, its estimator tracking and its radio sending for ``PRIME_SECONDS``
        of the scene's past (the striker driving straight at its speed, the others at rest,
        the ball rolling to where it is), so that pictures and commands are in flight and a
        moving striker is not taken for one at rest. Only the senses run: the world is not
        stepped."""
        dt, r = world.control_dt, world.robot.wheel_radius
        x, y, th, v = scene.robot
        robots = world.state().all_robots().copy()
        ball0 = np.array(scene.ball, dtype=float)
        speed = math.hypot(ball0[2], ball0[3])
        along = ball0[2:] / speed if speed > 0 else np.zeros(2)
        decel = self.league.ball.rolling_resistance * GRAVITY
        meant = np.zeros((world.n_robots, 2))
        meant[0] = v / r  # straight on at its speed
        sent = meant[:1] / cal.factors[:1] if cal is not None else meant[:1]
        ball = np.empty(4)
        frames = int(round(PRIME_SECONDS / dt))
        for k in range(frames, 0, -1):
            t = k * dt  # seconds before the scene
            robots[0, 0], robots[0, 1] = x - v * t * math.cos(th), y - v * t * math.sin(th)
            was = speed + decel * t  # the ball was faster, as it has rolled since
            ball[:2] = ball0[:2] - along * (speed * t + 0.5 * decel * t * t)
            ball[2:] = along * was
            est.update(*cam.capture(robots, ball))
            est.sent(meant)
            if radio is not None:
                radio.send(sent)

    def _guarded(self, left: float, right: float, seen: np.ndarray, push: list[int]):
        """The striker's set-points through the command guard, as the team's
        (``Team.guard``): against every other robot but those it may push at the ball."""
        others = seen[1:]
        if push:
            others = np.delete(others, push, axis=0)
        return self.guard.command((left, right), seen[0], others)

    def run(self, scene: StrikeScene) -> StrikeResult:
        """Play one scene: the strike's outcome."""
        return self.measure(scene)[0]

    def measure(
        self, scene: StrikeScene, observe: Callable[[WorldState, Path | None], None] | None = None
    ) -> tuple[StrikeResult, TrialMetrics, float]:
        """Play one scene: the outcome, the shared trial metrics and the heading error at
        the touch (deg, either face, against the aim; nan without a touch). ``observe``,
        if given, sees every frame's state after the step and the path the striker drove
        (None once it has touched the ball)."""
        world = self._world(len(scene.others))
        _set_scene(world, scene)
        x, y = scene.robot[:2]
        others = Wanderers(
            scene.wander,
            scene.seed,
            self.suite.wander_speed,
            self.suite.wander_period,
            world.robot.wheel_radius,
        )
        tracker = Tracker((x, y), world.robot.size)
        heading_err = math.nan
        dt = world.control_dt
        frames = int(round(self.suite.seconds / dt))
        face, plan_s, replans, contacts, distance = 0, 0.0, 0, 0, 0.0
        path = None
        anchor, anchor_t = np.array([x, y]), 0.0
        touch = None  # (frame, aim direction) of the striker's first touch
        episodes = EpisodeCounter()
        outcome, angle, t_touch = "timeout", math.nan, math.nan
        pitch = world.pitch
        cam, est, cal, radio = self._senses(world, scene.seed)
        if cal is not None and self.warm:
            self._warm_up(world, cal, scene)
            _set_scene(world, scene)  # the same robots, the scene's start, bit for bit
        if cam is not None:
            self._prime(world, scene, cam, est, cal, radio)
        for frame in range(frames):
            s = world.state()
            seen, ball = s.all_robots(), s.ball
            if cam is not None:  # what the striker's software sees
                poses, found = cam.capture(seen, ball)
                views, balls = est.update(poses, found)
                if cal is not None:
                    cal.observe(poses, found)
                seen, ball = views[0], balls[0]
            r = seen[0]
            start = (r[0], r[1], r[2], r[3] * math.cos(r[2]) + r[4] * math.sin(r[2]))
            if touch is None:
                t0 = time.perf_counter()
                with tracker.plan_timer():
                    goal, run_in, speed = strike_goal(start, ball, scene.aim, self.strike)
                    push = contesting(ball[0], ball[1], seen[1:].tolist(), 1, pitch)
                    path = self.planner.plan(
                        start,
                        goal,
                        seen[1:, :2],
                        ball=ball[:2],
                        run_in=run_in,
                        face=face,
                        push=push,
                    )
                    left, right = self.controller.command(
                        path, start[:3], start[3], speed, dt, r[5]
                    )
                    left, right = self._guarded(left, right, seen, push)
                plan_s += time.perf_counter() - t0
                replans += 1
                face = path.face
                if est is not None:
                    sent = np.zeros((world.n_robots, 2))
                    sent[0] = left, right
                    est.sent(sent)
                    if cal is not None:
                        left, right = cal.send(sent)[0]
                if radio is not None:  # on its way: it acts delay frames from now
                    left, right = radio.send(np.array([[left, right]]))[0]
                world.set_wheel_speeds("blue", 0, left, right)
            others.drive(world, s.t)
            world.step(1)
            c = world.contacts
            after = world.state()
            if observe is not None:
                observe(after, path if touch is None else None)
            tracker.update(after.robots["blue"][0], after.robots["yellow"], c)
            was = s.robots["blue"][0]  # the true pose (``r`` is what the software sees)
            distance += math.hypot(
                after.robots["blue"][0][0] - was[0], after.robots["blue"][0][1] - was[1]
            )
            contacts += sum(1 for a, b in episodes.update(c) if a == 0 and b != BALL)
            if touch is None:
                toucher = c.ball_touches()
                if abs(after.ball[0]) > world.pitch.half_length:
                    outcome = "void"  # it rolled into a goal untouched
                    break
                if toucher:
                    if toucher[0] != 0:
                        outcome = "void"
                        break
                    bx, by = after.ball[0], after.ball[1]
                    aim = math.atan2(scene.aim[1] - by, scene.aim[0] - bx)
                    touch = (frame, aim)
                    t_touch = after.t
                    heading_err = face_error(after.robots["blue"][0][2], aim)
                    world.set_wheel_speeds("blue", 0, *after.commands["blue"][0])
                else:
                    here = after.robots["blue"][0][:2]
                    if math.hypot(*(here - anchor)) > STALL_MOVE:
                        anchor, anchor_t = here.copy(), after.t
                    elif after.t - anchor_t > STALL_SECONDS:
                        outcome = "stalled"
                        break
            if touch is not None:
                left_face = any(a == BALL and b == 0 for a, b, _ in c.ends)
                if left_face or (frame - touch[0]) * dt >= LEAVE_SECONDS or frame == frames - 1:
                    vx, vy = after.ball[2], after.ball[3]
                    angle = math.degrees(math.remainder(math.atan2(vy, vx) - touch[1], 2 * math.pi))
                    outcome = "hit" if abs(angle) <= 30.0 else "off_angle"
                    break
        result = StrikeResult(
            family=scene.family,
            seed=scene.seed,
            planner=self.name,
            outcome=outcome,
            angle_deg=angle,
            time_s=t_touch,
            contacts=contacts,
            distance_m=distance,
            plan_us=1e6 * plan_s / max(replans, 1),
            replans=replans,
        )
        return result, tracker.finish(), heading_err


def _set_scene(world: World, scene: StrikeScene) -> None:
    """The scene's start: the world reset by its seed (the robots' spread, where the
    preset has one), the ball and the robots placed."""
    world.reset(seed=scene.seed)
    world.place_ball(*scene.ball)
    x, y, th, v = scene.robot
    world.place_robot("blue", 0, x, y, th, speed=v)
    for i, (ox, oy, oth) in enumerate(scene.others):
        world.place_robot("yellow", i, ox, oy, oth)


def face_error(heading: float, direction: float) -> float:
    """Degrees between a direction and the nearer of a robot's two faces (it drives both
    ways), in [0, 90]."""
    d = abs(math.remainder(direction - heading, math.pi))
    return math.degrees(d)
