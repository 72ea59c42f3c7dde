"""Run go-to-pose scenes in the physics world, through a planner and the project's controller.

Every frame: the planner plans from the robot's measured state to the target pose (the
other robots and the ball as obstacles, the last face as a hint) → the controller turns the
path into wheel set-points with arrival speed 0 → the world's wheels. A trial succeeds when
the robot is within the position and heading tolerances of the target (either face: the
robot drives both ways); it fails when it stalls (no progress for 1.5 s away from the
target) or at the time limit.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from mirosot_sim.config import LeagueConfig, load_league, with_preset
from mirosot_sim.physics import World
from mirosot_sim.scenarios.metrics import Tracker, TrialMetrics
from mirosot_sim.scenarios.pose import PassageSuite, PoseScene, PoseSuite
from mirosot_sim.scenarios.trial import STALL_MOVE, STALL_SECONDS, face_error
from mirosot_sim.scenarios.wander import Wanderers
from mirosot_sim.team.striking import FIELD_MARGIN
from planners import WheelSpeedController, get_planner

POSE_OUTCOMES = ("reached", "timeout", "stalled")


@dataclass(frozen=True)
class PoseResult:
    """One trial: ``outcome`` one of :data:`POSE_OUTCOMES`; ``time_s`` when the pose was
    reached (nan if not); ``heading_err_deg`` on the first arrival within the position
    tolerance (nan if it never came that near)."""

    outcome: str
    time_s: float
    heading_err_deg: float

    @property
    def success(self) -> bool:
        return self.outcome == "reached"


class PoseRunner:
    """Plays go-to-pose scenes for one planner (a registry name and its parameters)."""

    def __init__(
        self,
        planner: str,
        params: dict | None = None,
        league: str | LeagueConfig = "middle",
        suite: PoseSuite | PassageSuite | None = None,
        preset: str | None = None,
    ) -> None:
        """``preset`` (None: the league's): the world's drive and the robots' spread; a
        pose trial's robot sees its own state exactly and commands it undelayed."""
        self.league = league if isinstance(league, LeagueConfig) else load_league(league)
        if preset is not None:
            self.league = with_preset(self.league, preset)
        self.preset = self.league.preset.name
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
        self.suite = suite or PoseSuite()

    def _world(self, others: int) -> World:
        if others not in self._worlds:
            self._worlds[others] = World(self.league, blue=1, yellow=others)
        return self._worlds[others]

    def measure(self, scene: PoseScene) -> tuple[PoseResult, TrialMetrics]:
        suite = self.suite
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
            suite.wander_speed,
            suite.wander_period,
            world.robot.wheel_radius,
        )
        tracker = Tracker((x, y), world.robot.size)
        target = scene.target
        dt = world.control_dt
        frames = int(round(suite.seconds / dt))
        face = 0
        anchor, anchor_t = np.array([x, y]), 0.0
        outcome, t_reached, heading_on_arrival = "timeout", math.nan, math.nan
        for _ in range(frames):
            s = world.state()
            r = s.robots["blue"][0]
            start = (r[0], r[1], r[2], r[3] * math.cos(r[2]) + r[4] * math.sin(r[2]))
            obstacles = np.vstack([s.robots["yellow"][:, :2], s.ball[None, :2]])
            with tracker.plan_timer():
                path = self.planner.plan(start, target, obstacles, face=face)
                left, right = self.controller.command(path, start[:3], start[3], 0.0, dt, r[5])
            face = path.face
            world.set_wheel_speeds("blue", 0, left, right)
            others.drive(world, s.t)
            world.step(1)
            after = world.state()
            here = after.robots["blue"][0]
            tracker.update(here, after.robots["yellow"], world.contacts)
            miss = math.hypot(here[0] - target[0], here[1] - target[1])
            turn = face_error(here[2], target[2])
            if miss <= suite.position_tolerance:
                if math.isnan(heading_on_arrival):
                    heading_on_arrival = turn
                if turn <= suite.heading_tolerance_deg:
                    outcome, t_reached = "reached", after.t
                    break
            elif math.hypot(*(here[:2] - anchor)) > STALL_MOVE:
                anchor, anchor_t = here[:2].copy(), after.t
            elif after.t - anchor_t > STALL_SECONDS:
                outcome = "stalled"
                break
        return PoseResult(outcome, t_reached, heading_on_arrival), tracker.finish()
