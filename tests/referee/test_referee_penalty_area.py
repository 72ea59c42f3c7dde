"""Law 8, the penalty area: more than ``penalty_area_max_defenders`` robots of a team with
their centres in its own penalty area (rectangle, arc or goal) give a penalty kick."""

from __future__ import annotations

import math

import numpy as np
from referee_helpers import park_all, run
from test_referee_penalty import assert_penalty_placement

from mirosot_sim.referee import laws


def wall(world, team: str, side: int, n: int, arc: bool = False) -> np.ndarray:
    """Robots 0..n-1 of ``team`` across the penalty area of the goal on ``side``, in front
    of its goal area (none in the goal area itself); with ``arc`` the last one stands in
    the arc, in front of the rectangle. Returns their centres."""
    p = world.pitch
    u = p.half_length - (p.goal_area_depth + p.penalty_area_depth) / 2  # between both lines
    ys = np.linspace(-p.penalty_area_half_width + 0.06, p.penalty_area_half_width - 0.06, n)
    pts = [(side * u, float(y)) for y in ys]
    if arc:
        pts[-1] = (side * (p.half_length - p.penalty_area_depth - p.penalty_arc_depth / 2), 0.0)
    for i, (x, y) in enumerate(pts):
        world.place_robot(team, i, x, y, math.pi / 2)
    xy = world.state().robots[team][:n, :2]
    own = np.full(n, side)
    assert laws.in_penalty_area_grown(p, xy, side, 0.0).all()
    assert not laws.in_own_goal_area(p, xy, own).any()
    return xy


def test_four_defenders_in_their_penalty_area_give_a_penalty_after_its_time(match):
    world, ref = match(penalty_area_crowding_seconds=0.8)
    park_all(world)
    wall(world, "yellow", 1, 4)
    dt = world.control_dt
    assert run(world, ref, 0.8 - dt) == []  # a frame short of the time: nothing
    (e,) = run(world, ref, 2 * dt)
    assert (e.kind, e.team) == ("penalty_kick", "blue")
    assert (e.x, e.y) == tuple(world.pitch.penalty_spot(1))
    assert "4 yellow robots in their penalty area" in e.detail
    assert_penalty_placement(world, ref, "blue", "yellow", 1)


def test_three_defenders_in_their_penalty_area_are_allowed(match):
    world, ref = match()
    park_all(world)
    wall(world, "blue", -1, 3)
    assert run(world, ref, world.league.rules.penalty_area_crowding_seconds + 1.0) == []


def test_the_arc_is_part_of_the_penalty_area_and_just_outside_it_is_not(match):
    world, ref = match()
    rules, p = world.league.rules, world.pitch
    park_all(world)
    wall(world, "blue", -1, 4, arc=True)
    events = run(world, ref, rules.penalty_area_crowding_seconds + 2 * world.control_dt)
    assert [(e.kind, e.team) for e in events] == [("penalty_kick", "yellow")]
    world, ref = match()
    park_all(world)
    wall(world, "blue", -1, 4, arc=True)
    # the fourth robot a centimetre beyond the arc's apex
    x = -(p.half_length - p.penalty_area_depth - p.penalty_arc_depth - 0.01)
    world.place_robot("blue", 3, x, 0.0, 0.0)
    assert not laws.in_penalty_area_grown(p, np.array([[x, 0.0]]), -1, 0.0).any()
    assert run(world, ref, rules.penalty_area_crowding_seconds + 1.0) == []


def test_the_keeper_in_its_goal_area_counts_in_the_penalty_area(match):
    world, ref = match()
    park_all(world)
    p = world.pitch
    wall(world, "yellow", 1, 3)
    world.place_robot("yellow", 4, p.half_length - 0.05, 0.0, math.pi)  # in the goal area
    events = run(world, ref, world.league.rules.penalty_area_crowding_seconds + 0.1)
    assert [(e.kind, e.team) for e in events] == [("penalty_kick", "blue")]
    assert "4 yellow robots in their penalty area" in events[0].detail


def test_attackers_in_a_penalty_area_are_not_counted(match):
    world, ref = match()
    park_all(world)
    wall(world, "blue", 1, 4)  # blue in yellow's penalty area, none in its goal area
    assert run(world, ref, world.league.rules.penalty_area_crowding_seconds + 1.0) == []


def test_the_number_allowed_in_the_penalty_area_is_configured(match):
    world, ref = match(penalty_area_max_defenders=2)
    park_all(world)
    wall(world, "blue", -1, 2)
    assert run(world, ref, world.league.rules.penalty_area_crowding_seconds + 0.5) == []
    wall(world, "blue", -1, 3)
    events = run(world, ref, world.league.rules.penalty_area_crowding_seconds + 0.5)
    assert [(e.kind, e.team) for e in events] == [("penalty_kick", "yellow")]


def test_leaving_the_penalty_area_in_time_restarts_its_clock(match):
    world, ref = match(penalty_area_crowding_seconds=1.0)
    park_all(world)
    for _ in range(3):
        wall(world, "yellow", 1, 4)
        assert run(world, ref, 0.8) == []
        world.place_robot("yellow", 3, 0.3, 0.0, 0.0)
        assert run(world, ref, 0.3) == []


def test_penalty_area_crowding_after_half_time_is_judged_at_the_swapped_goal(match):
    world, ref = match(half_seconds=2.0, penalty_area_crowding_seconds=0.5)
    while ref.half == 1:
        world.step(1)
        ref.update()
    park_all(world)
    wall(world, "yellow", -1, 4)  # -x is yellow's goal now
    events = run(world, ref, 1.0)
    assert [(e.kind, e.team) for e in events] == [("penalty_kick", "blue")]
    assert_penalty_placement(world, ref, "blue", "yellow", -1)


def test_the_referees_area_counts_are_the_laws_geometry(match):
    """The per-frame counts (plain floats) agree with the vectorised area functions on
    random centres, near the areas' edges included, for both ends and both teams."""
    world, ref = match()
    p = world.pitch
    rng = np.random.default_rng(5)
    n = world.n_robots
    own = np.array([ref.sides["blue"]] * 5 + [ref.sides["yellow"]] * 5, dtype=float)
    hl, hw = p.half_length, p.half_width
    for _ in range(400):
        xy = np.column_stack([rng.uniform(-hl - 0.1, hl + 0.1, n), rng.uniform(-hw, hw, n)])
        edge = rng.random(n) < 0.5  # half of them on an area's edge, to the rounding
        xs = np.array([hl - p.goal_area_depth, hl - p.penalty_area_depth, hl])
        xy[edge, 0] = rng.choice(xs, edge.sum()) * rng.choice([-1, 1], edge.sum())
        goal_area, penalty_area, attack = ref._area_counts(xy)
        ga = laws.in_own_goal_area(p, xy, own)
        pa = laws.in_penalty_area_grown(p, xy, own, 0.0)
        at = laws.in_own_goal_area(p, xy, -own)
        for k, part in enumerate((slice(0, 5), slice(5, 10))):
            assert goal_area[k] == np.count_nonzero(ga[part])
            assert penalty_area[k] == np.count_nonzero(pa[part])
            assert attack[k] == np.count_nonzero(at[part])
        if ref._area_kernel is not None:  # the compiled counts are the plain floats'
            out = np.zeros((3, 2), dtype=np.int64)
            ref._area_kernel(xy, own, ref._nb, ref._area_p, out)
            assert out.tolist() == [goal_area, penalty_area, attack]
