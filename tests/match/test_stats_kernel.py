"""The statistics' compiled frame geometry (``stats_kernel``) is the numpy reference: two
keepers fed the same frames of a match count the same, to the last bit."""

from __future__ import annotations

import pytest

from mirosot_sim.match import Match
from mirosot_sim.match.stats import StatsKeeper
from planners import accel


@pytest.mark.skipif(not accel.available(), reason="compiled kernels are off")
def test_the_compiled_frame_geometry_counts_what_numpy_counts():
    match = Match.from_config("middle", blue="bezier_like", yellow="straight", seed=2)
    w = match.world
    args = (w.pitch, w.team_sizes, w.robot.size, w.robot.radius, w.ball_radius, w.control_dt)
    keepers = [StatsKeeper(*args, compiled=c) for c in (True, False)]
    assert keepers[0]._kernel is not None and keepers[1]._kernel is None
    real = match.stats.update

    def update(*a, **k):
        for keeper in keepers:
            keeper.update(*a, **k)
        real(*a, **k)

    match.stats.update = update
    match.run(seconds=120.0)
    clocks = {t: (0.0, 0) for t in ("blue", "yellow")}
    got, ref = (k.finish(match.referee.score, clocks) for k in keepers)
    assert got == ref
    for team in ("blue", "yellow"):
        assert ref[team]["distance_m"] > 10.0 and ref[team]["shots"] > 0
    assert 0.0 < ref["blue"]["possession"] < 1.0


@pytest.mark.skipif(not accel.available(), reason="compiled kernels are off")
def test_the_compiled_goal_area_count_follows_the_plans_roles():
    from types import SimpleNamespace

    import numpy as np

    from mirosot_sim.pitch import Pitch
    from mirosot_sim.state import WorldState
    from mirosot_sim.team.roles import Role

    match = Match.from_config("middle", seed=0)
    w = match.world
    pitch: Pitch = w.pitch
    args = (pitch, w.team_sizes, w.robot.size, w.robot.radius, w.ball_radius, w.control_dt)
    keepers = [StatsKeeper(*args, compiled=c) for c in (True, False)]
    rng = np.random.default_rng(0)
    hl, hw = pitch.half_length, pitch.half_width
    depth = pitch.goal_area_depth

    def snap(rows):
        return WorldState(
            t=0.0, frame=0, ball=np.array([0.1, 0.0, 0.0, 0.0]),
            robots={"blue": rows[:5].copy(), "yellow": rows[5:].copy()},
            wheels={t: np.zeros((5, 2)) for t in ("blue", "yellow")},
            commands={t: np.zeros((5, 2)) for t in ("blue", "yellow")},
        )  # fmt: skip

    rows = np.zeros((10, 6))
    for f in range(400):
        before = snap(rows)
        rows = rows.copy()
        rows[:, 0] = rng.uniform(-hl, hl, 10)
        rows[:, 1] = rng.uniform(-hw, hw, 10)
        k = rng.integers(0, 10, 4)  # some in the goal areas at either end
        rows[k, 0] = rng.choice([-1, 1], 4) * rng.uniform(hl - depth, hl, 4)
        rows[k, 1] = rng.uniform(-0.2, 0.2, 4)
        roles = list(rng.choice(list(Role), 5))
        plans = None if f % 3 == 0 else {"blue": SimpleNamespace(roles=roles, batches=[])}
        sides = {"blue": -1, "yellow": 1} if f < 200 else {"blue": 1, "yellow": -1}
        for keeper in keepers:
            keeper.update(before, snap(rows), sides, None, plans)
    clocks = {t: (0.0, 0) for t in ("blue", "yellow")}
    got, ref = (k.finish({"blue": 0, "yellow": 0}, clocks) for k in keepers)
    assert got == ref
    assert ref["blue"]["own_goal_area_s"] > 0.5 and ref["yellow"]["own_goal_area_s"] > 0.5
