"""Path planners and the wheel-speed controller for MiroSot robots: numpy only.

from planners import get_planner
path = get_planner("bezier_like", lam=-0.8).plan((x, y, theta, v), (x, y, theta), obstacles)
"""

from .base import ClearanceConfig, Planner
from .bezier_planner import BezierLikePlanner, BezierPlanner
from .controller import ControllerConfig, WheelSpeedController
from .field import Field
from .guard import CommandGuard, GuardConfig
from .joint import plan_together
from .kinematics import body_velocity, wheel_speeds
from .path import Path, PathBatch
from .registry import get_planner, list_planners
from .strike import StrikeConfig, strike_goal, strike_goals

__all__ = [
    "BezierLikePlanner",
    "BezierPlanner",
    "ClearanceConfig",
    "CommandGuard",
    "ControllerConfig",
    "Field",
    "GuardConfig",
    "Path",
    "PathBatch",
    "Planner",
    "StrikeConfig",
    "WheelSpeedController",
    "body_velocity",
    "get_planner",
    "list_planners",
    "plan_together",
    "strike_goal",
    "strike_goals",
    "wheel_speeds",
]
