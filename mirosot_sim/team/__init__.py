"""Teams: roles, tactics and the per-robot planners that turn them into wheel set-points."""

from mirosot_sim.team.roles import Role, RoleKeeper, layout
from mirosot_sim.team.tactics import Tactics
from mirosot_sim.team.team import PlannerClock, Team, TeamPlan, drive, plan_teams, planner_names

__all__ = [
    "PlannerClock",
    "Role",
    "RoleKeeper",
    "Tactics",
    "Team",
    "TeamPlan",
    "drive",
    "layout",
    "plan_teams",
    "planner_names",
]
