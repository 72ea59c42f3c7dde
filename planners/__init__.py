"""Path planners and the wheel-speed controller for MiroSot robots: numpy only.

from planners import get_planner
path = get_planner("bezier_like", lam=-0.8).plan((x, y, theta, v), (x, y, theta), obstacles)
"""

from .bezier_planner import BezierLikePlanner, BezierPlanner, PathBatch
from .controller import ControllerConfig, WheelSpeedController
from .joint import plan_together
from .kinematics import body_velocity, wheel_speeds
from .path import Path
from .registry import get_planner, list_planners

__all__ = [
    "BezierLikePlanner",
    "BezierPlanner",
    "ControllerConfig",
    "Path",
    "PathBatch",
    "WheelSpeedController",
    "body_velocity",
    "get_planner",
    "list_planners",
    "plan_together",
    "wheel_speeds",
]
