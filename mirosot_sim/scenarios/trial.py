"""Run strike scenes in the physics world, through a planner and the project's controller.

Every frame the striker follows the documented call sequence (``planners.strike``):
``strike_goal`` → ``planner.plan`` (the other robots as obstacles, the ball it plays, the
run-in, the last face) → ``controller.command`` with the strike speed → the world's wheels. The
other robots stand or wander under random wheel commands. A trial ends at the striker's
first touch of the ball (judged when the ball leaves its face), when another robot
touches the ball first (void), when the striker stalls, or at the time limit.
"""

from __future__ import annotations

import math
import time
from dataclasses import asdict, dataclass

import numpy as np

from mirosot_sim.config import LeagueConfig, load_league
from mirosot_sim.physics import World
from mirosot_sim.physics.contacts import BALL, EpisodeCounter
from mirosot_sim.scenarios.metrics import Tracker, TrialMetrics
from mirosot_sim.scenarios.strike import StrikeScene, StrikeSuite
from mirosot_sim.scenarios.wander import Wanderers
from mirosot_sim.team.striking import FIELD_MARGIN, strike_config
from planners import StrikeConfig, WheelSpeedController, get_planner, strike_goal

OUTCOMES = ("hit", "off_angle", "timeout", "stalled", "void")
STALL_SECONDS = 1.5  # no progress for this long (m below) while not at the ball: stalled
STALL_MOVE = 0.03
LEAVE_SECONDS = 0.3  # the ball's direction is read when it leaves the face, or after this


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
    """Plays strike scenes for one planner (a registry name and its parameters)."""

    def __init__(
        self,
        planner: str,
        params: dict | None = None,
        league: str | LeagueConfig = "middle",
        suite: StrikeSuite | None = None,
        strike: StrikeConfig | None = None,
    ) -> None:
        self.league = league if isinstance(league, LeagueConfig) else load_league(league)
        self._worlds: dict[int, World] = {}
        world = self._world(0)
        spec = world.robot
        field = world.pitch.planner_field(FIELD_MARGIN)
        self.name = planner
        self.planner = get_planner(planner, **{**field, **(params or {})})
        self.controller = WheelSpeedController(
            wheel_radius=spec.wheel_radius,
            axle_length=spec.axle_length,
            max_wheel_speed=spec.max_wheel_speed,
            max_accel=spec.max_accel,
        )
        self.suite = suite or StrikeSuite()
        self.strike = strike or strike_config(self.league)

    def _world(self, others: int) -> World:
        if others not in self._worlds:
            self._worlds[others] = World(self.league, blue=1, yellow=others)
        return self._worlds[others]

    def run(self, scene: StrikeScene) -> StrikeResult:
        """Play one scene: the strike's outcome."""
        return self.measure(scene)[0]

    def measure(self, scene: StrikeScene) -> tuple[StrikeResult, TrialMetrics, float]:
        """Play one scene: the outcome, the shared trial metrics and the heading error at
        the touch (deg, either face, against the aim; nan without a touch)."""
        world = self._world(len(scene.others))
        world.reset()
        world.place_ball(*scene.ball)
        x, y, th, v = scene.robot
        world.place_robot("blue", 0, x, y, th, speed=v)
        for i, (ox, oy, oth) in enumerate(scene.others):
            world.place_robot("yellow", i, ox, oy, oth)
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
        anchor, anchor_t = np.array([x, y]), 0.0
        touch = None  # (frame, aim direction) of the striker's first touch
        episodes = EpisodeCounter()
        outcome, angle, t_touch = "timeout", math.nan, math.nan
        for frame in range(frames):
            s = world.state()
            r = s.robots["blue"][0]
            start = (r[0], r[1], r[2], r[3] * math.cos(r[2]) + r[4] * math.sin(r[2]))
            ball = s.ball
            if touch is None:
                t0 = time.perf_counter()
                with tracker.plan_timer():
                    goal, run_in, speed = strike_goal(start, ball, scene.aim, self.strike)
                    path = self.planner.plan(
                        start,
                        goal,
                        s.robots["yellow"][:, :2],
                        ball=ball[:2],
                        run_in=run_in,
                        face=face,
                    )
                    left, right = self.controller.command(
                        path, start[:3], start[3], speed, dt, r[5]
                    )
                plan_s += time.perf_counter() - t0
                replans += 1
                face = path.face
                world.set_wheel_speeds("blue", 0, left, right)
            others.drive(world, s.t)
            world.step(1)
            c = world.contacts
            after = world.state()
            tracker.update(after.robots["blue"][0], after.robots["yellow"], c)
            distance += math.hypot(
                after.robots["blue"][0][0] - r[0], after.robots["blue"][0][1] - r[1]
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


def face_error(heading: float, direction: float) -> float:
    """Degrees between a direction and the nearer of a robot's two faces (it drives both
    ways), in [0, 90]."""
    d = abs(math.remainder(direction - heading, math.pi))
    return math.degrees(d)
