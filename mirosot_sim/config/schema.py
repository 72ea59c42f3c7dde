"""Frozen config objects. Keys spell their unit where it is not SI (``_cm``, ``_mm``)."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from mirosot_sim.config.fields import choice, num

GRAVITY = 9.81  # m/s^2


@dataclass(frozen=True)
class PitchConfig:
    """FIRA MiroSot pitch geometry, Law 1 (centimetres as in the laws)."""

    width_cm: float = num(220.0, 50.0, 1000.0)  # goal line to goal line (x)
    height_cm: float = num(180.0, 50.0, 1000.0)  # side wall to side wall (y)
    wall_height_cm: float = num(5.0, 1.0, 50.0)
    wall_thickness_cm: float = num(2.5, 0.5, 20.0)
    corner_cm: float = num(7.0, 0.0, 30.0)  # legs of the corner triangles
    goal_width_cm: float = num(40.0, 5.0, 200.0)
    goal_depth_cm: float = num(15.0, 1.0, 50.0)
    goal_wall_elasticity: float = num(0.3, 0.0, 1.0)  # inside the goal box (padded back)
    goal_area_width_cm: float = num(50.0, 5.0, 300.0)
    goal_area_depth_cm: float = num(15.0, 1.0, 100.0)
    penalty_area_width_cm: float = num(80.0, 5.0, 400.0)
    penalty_area_depth_cm: float = num(35.0, 1.0, 200.0)
    penalty_arc_width_cm: float = num(25.0, 0.0, 200.0)
    penalty_arc_depth_cm: float = num(5.0, 0.0, 100.0)
    centre_circle_radius_cm: float = num(25.0, 1.0, 200.0)
    free_ball_from_goal_line_cm: float = num(55.0, 1.0, 500.0)
    free_ball_from_side_cm: float = num(30.0, 1.0, 500.0)
    penalty_spot_from_goal_line_cm: float = num(37.5, 1.0, 500.0)


@dataclass(frozen=True)
class RobotConfig:
    """A two-wheeled MiroSot robot: body, wheels, motors and floor contact."""

    name: str = "mirosot"
    mass_kg: float = num(0.55, 0.05, 5.0)
    size_cm: float = num(7.5, 2.0, 7.5)  # Law 2: at most a 7.5 cm cube
    wheel_radius_cm: float = num(2.5, 0.5, 5.0)
    axle_length_cm: float = num(6.6, 1.0, 7.5)  # distance between the wheel contact points
    max_wheel_speed_rad_s: float = num(80.0, 1.0, 1000.0)  # set-points are clipped to this
    motor_time_constant_s: float = num(0.03, 0.001, 1.0)  # first-order speed loop
    max_wheel_accel_rad_s2: float = num(240.0, 1.0, 10000.0)  # torque limit, unloaded
    wheel_friction: float = num(0.9, 0.05, 3.0)  # tyre-floor coefficient (friction circle)
    rolling_resistance: float = num(0.02, 0.0, 0.5)  # coefficient: deceleration = c * g
    elasticity: float = num(0.4, 0.0, 1.0)
    contact_friction: float = num(0.3, 0.0, 2.0)  # body against body or wall


@dataclass(frozen=True)
class BallConfig:
    """The orange golf ball, Law 1."""

    name: str = "golf"
    diameter_mm: float = num(42.7, 10.0, 200.0)
    mass_kg: float = num(0.046, 0.001, 2.0)
    rolling_resistance: float = num(0.06, 0.0, 1.0)  # deceleration = c * g
    wall_restitution: float = num(0.7, 0.0, 1.0)  # against the side walls
    contact_friction: float = num(0.1, 0.0, 2.0)


@dataclass(frozen=True)
class PhysicsConfig:
    """Rates and solver settings."""

    control_hz: float = num(60.0, 1.0, 1000.0)
    substeps: int = num(8, 1, 100)
    solver_iterations: int = num(10, 1, 100)
    collision_slop_mm: float = num(0.5, 0.0, 10.0)


@dataclass(frozen=True)
class RulesConfig:
    """Match rules (the referee reads these)."""

    half_seconds: float = num(300.0, 1.0, 3600.0)
    halves: int = num(2, 1, 4)
    stalemate_seconds: float = num(10.0, 0.5, 120.0)  # ball held still this long: restart
    stalemate_radius_cm: float = num(5.0, 0.5, 50.0)  # "still": within this of where it was
    # Law 8, counted by robot centres (the goal behind an area counts as part of it): more
    # than goal_area_max_defenders of a team in its goal area for crowding_seconds, or more
    # than penalty_area_max_defenders in its penalty area for penalty_area_crowding_seconds,
    # is a penalty kick; more than goal_area_max_attackers of a team in the other's goal
    # area for attacker_crowding_seconds is a goal kick for the defenders
    crowding_seconds: float = num(1.0, 0.0, 30.0)
    goal_area_max_defenders: int = num(1, 0, 11)
    penalty_area_crowding_seconds: float = num(1.0, 0.0, 30.0)
    penalty_area_max_defenders: int = num(3, 0, 11)
    attacker_crowding_seconds: float = num(1.0, 0.0, 30.0)
    goal_area_max_attackers: int = num(1, 0, 11)
    stuck_seconds: float = num(3.0, 0.5, 60.0)  # a robot pinned this long is separated
    stuck_radius_cm: float = num(1.0, 0.1, 20.0)  # "pinned": moved less than this
    # a pinned robot this close to a ball held since before it was pinned is in a scrum:
    # left for the free ball (Law 13), not separated
    scrum_radius_cm: float = num(15.0, 0.0, 100.0)
    free_ball_robot_distance_cm: float = num(25.0, 5.0, 100.0)  # Law 13 placement
    # a restart (kick-off, free ball, goal kick, penalty) lasts until the ball is this far
    # from its spot, or for restart_seconds at most; then it is play (the teams' game state)
    restart_distance_cm: float = num(5.0, 0.5, 100.0)
    restart_seconds: float = num(5.0, 0.1, 120.0)


Slots = tuple[tuple[float, float], ...]


@dataclass(frozen=True)
class FormationsConfig:
    """Where robots stand at a kick-off (Law 6), robot 0 first.

    (x, y) as fractions of (half_length, half_width) for the team defending -x; the team
    defending +x stands mirrored. A team uses the first n slots.
    """

    kickoff_attack: Slots = num(
        ((-0.90, 0.0), (-0.10, 0.0), (-0.45, 0.40), (-0.45, -0.40), (-0.70, 0.0)), -1.0, 1.0
    )
    kickoff_defend: Slots = num(
        ((-0.90, 0.0), (-0.35, 0.10), (-0.45, 0.40), (-0.45, -0.40), (-0.70, 0.0)), -1.0, 1.0
    )


@dataclass(frozen=True)
class MatchConfig:
    """What the teams see: vision noise on every robot and the ball (per frame, seeded)."""

    vision_noise_mm: float = num(1.0, 0.0, 50.0)
    vision_noise_deg: float = num(0.5, 0.0, 30.0)


@dataclass(frozen=True)
class VisionConfig:
    """The overhead camera a team's software reads, one frame per control frame."""

    latency_frames: int = num(0, 0, 30)  # frames between the scene and its detections
    robot_dropout: float = num(0.0, 0.0, 1.0)  # chance a robot is missed in a frame
    ball_dropout: float = num(0.0, 0.0, 1.0)  # chance the ball is missed in a frame
    # exact: the camera hands out true velocities (ideal); estimated: positions only, and
    # each team's estimator (mirosot_sim.team.perception) works the velocities out
    velocities: str = choice("exact", "exact", "estimated")


@dataclass(frozen=True)
class EstimatorConfig:
    """A team's alpha-beta filter on the detections (gains per frame, dimensionless)."""

    robot_alpha: float = num(0.5, 0.01, 1.0)  # position correction
    robot_beta: float = num(0.2, 0.0, 2.0)  # velocity correction
    heading_alpha: float = num(0.5, 0.01, 1.0)
    heading_beta: float = num(0.2, 0.0, 2.0)
    ball_alpha: float = num(0.7, 0.01, 1.0)
    ball_beta: float = num(0.4, 0.0, 2.0)
    gate_cm: float = num(15.0, 1.0, 500.0)  # a jump larger than this in a frame restarts a track


@dataclass(frozen=True)
class CalibrationConfig:
    """A team's online calibration of its robots' wheels (``mirosot_sim.team.calibration``);
    used where the team has a camera (``vision.velocities = "estimated"``)."""

    window_frames: int = num(0, 0, 120)  # frames between the two pictures of a fit; 0: off
    memory_s: float = num(30.0, 0.1, 1e6)  # the fit forgets with this time constant
    prior: float = num(0.05, 0.001, 1.0)  # ε = 0 ± this before any motion is seen
    reject: float = num(0.15, 0.01, 0.5)  # |ε| bound: motion further off is left out


@dataclass(frozen=True)
class RadioConfig:
    """The link from a team's computer to its robots."""

    delay_frames: int = num(0, 0, 30)  # wheel commands act this many frames after they are sent


@dataclass(frozen=True)
class DriveConfig:
    """How the wheels push: ``grip`` (each wheel's traction limited by its tyre alone) or
    ``torque`` (by the smaller of its motor's force and its tyre; see physics/drive.py)."""

    model: str = choice("grip", "grip", "torque")


@dataclass(frozen=True)
class SpreadConfig:
    """How much robots differ: each wheel's value is nominal × (1 + u), u uniform in
    [-spread, spread], drawn per wheel when the world is reset (seeded)."""

    wheel_radius: float = num(0.0, 0.0, 0.2)
    motor_gain: float = num(0.0, 0.0, 0.5)  # achieved / commanded wheel speed
    top_speed: float = num(0.0, 0.0, 0.5)  # the wheel's own speed limit


Range = tuple[float, float]
IntRange = tuple[int, int]


@dataclass(frozen=True)
class RandomisationConfig:
    """Domain randomisation of an env: each value drawn uniformly from [lo, hi] per episode
    (integers: each whole number in the range equally likely)."""

    wheel_friction: Range = num((0.6, 1.1), 0.05, 3.0)
    robot_mass_kg: Range = num((0.45, 0.65), 0.05, 5.0)
    ball_mass_kg: Range = num((0.040, 0.052), 0.001, 2.0)
    ball_rolling_resistance: Range = num((0.04, 0.08), 0.0, 1.0)
    vision_latency_frames: IntRange = num((1, 4), 0, 30)
    radio_delay_frames: IntRange = num((0, 2), 0, 30)
    vision_noise_mm: Range = num((0.5, 2.0), 0.0, 50.0)
    vision_noise_deg: Range = num((0.25, 1.0), 0.0, 30.0)
    robot_dropout: Range = num((0.0, 0.05), 0.0, 1.0)
    ball_dropout: Range = num((0.0, 0.1), 0.0, 1.0)
    wheel_radius_spread: Range = num((0.0, 0.03), 0.0, 0.2)
    motor_gain_spread: Range = num((0.0, 0.08), 0.0, 0.5)
    top_speed_spread: Range = num((0.0, 0.08), 0.0, 0.5)


@dataclass(frozen=True)
class PresetConfig:
    """How real the world is: vision, radio, motors under load, robots that differ.

    ``ideal`` (the defaults here) is exact velocities without delay, grip-limited wheels and
    identical robots; ``real`` is configs/presets/real.toml.
    """

    name: str = "ideal"
    vision: VisionConfig = field(default_factory=VisionConfig)
    estimator: EstimatorConfig = field(default_factory=EstimatorConfig)
    calibration: CalibrationConfig = field(default_factory=CalibrationConfig)
    radio: RadioConfig = field(default_factory=RadioConfig)
    drive: DriveConfig = field(default_factory=DriveConfig)
    spread: SpreadConfig = field(default_factory=SpreadConfig)
    randomisation: RandomisationConfig = field(default_factory=RandomisationConfig)

    @property
    def ideal(self) -> bool:
        """True where nothing differs from the ideal world (the match's fast, old path)."""
        v, s = self.vision, self.spread
        return (
            v.latency_frames == 0
            and v.robot_dropout == 0.0
            and v.ball_dropout == 0.0
            and v.velocities == "exact"
            and self.radio.delay_frames == 0
            and self.drive.model == "grip"
            and s.wheel_radius == s.motor_gain == s.top_speed == 0.0
        )


@dataclass(frozen=True)
class LeagueConfig:
    """A league: pitch, team size, rules, physics and the robot and ball it plays with."""

    name: str
    team_size: int = num(5, 0, 11)
    robot: RobotConfig = field(default_factory=RobotConfig)
    ball: BallConfig = field(default_factory=BallConfig)
    pitch: PitchConfig = field(default_factory=PitchConfig)
    rules: RulesConfig = field(default_factory=RulesConfig)
    physics: PhysicsConfig = field(default_factory=PhysicsConfig)
    formations: FormationsConfig = field(default_factory=FormationsConfig)
    match: MatchConfig = field(default_factory=MatchConfig)
    preset: PresetConfig = field(default_factory=PresetConfig)
    source: Path | None = None
