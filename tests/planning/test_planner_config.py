"""configs/planners.toml mirrors the in-code defaults and loads into every planner."""

import dataclasses
import pathlib
import tomllib

from planners import WheelSpeedController, get_planner, list_planners
from planners.controller import ControllerConfig
from planners.guard import GuardConfig
from planners.registry import default_params

CONFIG = pathlib.Path(__file__).resolve().parents[2] / "configs" / "planners.toml"


def test_toml_tables_match_code_defaults():
    data = tomllib.loads(CONFIG.read_text())
    assert sorted(set(data) - {"controller", "guard"}) == list_planners()
    for name in list_planners():
        # the field keys come from the league's pitch, not from this file
        code = {k: v for k, v in default_params(name).items() if not k.startswith("field_")}
        assert data[name] == code, name
        get_planner(name, **data[name])  # every key is accepted
    ctrl = {f.name: f.default for f in dataclasses.fields(ControllerConfig)}
    assert data["controller"] == ctrl
    WheelSpeedController(**data["controller"])
    # the guard's own numbers (the robot's size, wheels and motors come from its spec)
    own = {"horizon", "steps", "gap", "back_speed"}
    assert data["guard"] == {
        f.name: f.default for f in dataclasses.fields(GuardConfig) if f.name in own
    }
