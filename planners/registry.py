"""Planner registry: get_planner(name, **params) and list_planners()."""

from __future__ import annotations

import dataclasses
from typing import Any

from .apf import APFPlanner
from .base import Planner
from .bezier_planner import BezierLikePlanner, BezierPlanner
from .jolly import JollyCubicPlanner
from .straight import StraightPlanner
from .univector import UnivectorPlanner

_REGISTRY: dict[str, type[Planner]] = {
    cls.name: cls
    for cls in (
        BezierPlanner,
        BezierLikePlanner,
        JollyCubicPlanner,
        APFPlanner,
        UnivectorPlanner,
        StraightPlanner,
    )
}


def list_planners() -> list[str]:
    """Names accepted by get_planner, sorted."""
    return sorted(_REGISTRY)


def get_planner(name: str, **params: Any) -> Planner:
    """A planner by name; unknown names or parameters raise ValueError listing valid ones."""
    try:
        cls = _REGISTRY[name]
    except (KeyError, TypeError):
        raise ValueError(f"unknown planner {name!r}; valid names: {list_planners()}") from None
    return cls(**params)


def default_params(name: str) -> dict[str, Any]:
    """The default parameters of a planner (what configs/planners.toml mirrors)."""
    cls = get_planner(name).Config
    return {f.name: f.default for f in dataclasses.fields(cls)}
