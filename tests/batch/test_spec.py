"""Planner configurations: parsing, sweeps, errors that list the valid names, and two
configurations of one planner playing each other."""

from __future__ import annotations

import pytest

from mirosot_sim.batch.spec import PlannerSpec, parse_planners
from mirosot_sim.match import Match
from planners import list_planners


def test_a_sweep_expands_into_one_configuration_per_value():
    specs = parse_planners("bezier,bezier_like:lam=-1,-0.8,-0.5,0,straight")
    assert [s.name for s in specs] == ["bezier"] + ["bezier_like"] * 4 + ["straight"]
    assert [s.kwargs.get("lam") for s in specs[1:5]] == [-1.0, -0.8, -0.5, 0.0]
    assert len({s.label for s in specs}) == 6


def test_two_swept_parameters_give_every_combination():
    specs = parse_planners("bezier_like:lam=-1,-0.8:margin=0.01,0.02")
    assert {(s.kwargs["lam"], s.kwargs["margin"]) for s in specs} == {
        (-1.0, 0.01),
        (-1.0, 0.02),
        (-0.8, 0.01),
        (-0.8, 0.02),
    }


def test_a_label_parses_back_to_the_same_configuration():
    spec = PlannerSpec.parse("bezier_like:lam=-0.8:repair=false")
    assert spec.kwargs == {"lam": -0.8, "repair": False}
    assert PlannerSpec.parse(spec.label) == spec


@pytest.mark.parametrize(
    "text, words",
    [
        ("fast_planner", list_planners()),
        ("bezier_like:lamda=0.1", ["lam", "margin", "num_points"]),
    ],
)
def test_an_unknown_planner_or_parameter_lists_the_valid_ones(text, words):
    with pytest.raises(ValueError) as info:
        parse_planners(text)
    assert all(w in str(info.value) for w in words)


@pytest.mark.parametrize("text", ["bezier_like:lam=2", "straight:num_points=2.5", "apf:k_att=x"])
def test_a_bad_value_is_refused(text):
    with pytest.raises(ValueError):
        parse_planners(text)


def test_two_configurations_of_one_planner_play_each_other():
    match = Match.from_config(
        "small", blue="bezier_like:lam=-0.8", yellow="bezier_like", yellow_params={"lam": 0.3}
    )
    lams = {t: [p.config.lam for p, _ in match.teams[t]._groups.values()] for t in match.teams}
    assert lams == {"blue": [-0.8], "yellow": [0.3]}
    result = match.run(seconds=1)
    assert result.extra["team_params"] == {"blue": {"lam": -0.8}, "yellow": {"lam": 0.3}}
