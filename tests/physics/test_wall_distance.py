"""``Pitch.wall_distance`` compiled (``pitch_kernel``) is its numpy reference, to the last
bit and the sign of zero, for points anywhere (on the outline's edges and vertices too),
and keeps the reference's shapes."""

from __future__ import annotations

import numpy as np
import pytest

from mirosot_sim.config import load_league
from mirosot_sim.physics import World
from mirosot_sim.pitch import _compiled


@pytest.mark.skipif(not _compiled(), reason="compiled kernels are off")
@pytest.mark.parametrize("league", ["middle", "small"])
def test_the_compiled_wall_distance_is_the_numpy_one(league):
    pitch = World(load_league(league), blue=1, yellow=1).pitch
    a, b = pitch._edges()
    rng = np.random.default_rng(4)
    hl, hw = pitch.half_length + pitch.goal_depth + 0.1, pitch.half_width + 0.1
    xy = np.column_stack([rng.uniform(-hl, hl, 50_000), rng.uniform(-hw, hw, 50_000)])
    xy[:5000] = np.round(xy[:5000], 2)  # on the walls' lines, at their corners
    xy[5000:5016] = pitch.outline
    got, ref = pitch.wall_distance(xy), pitch._wall_distance_numpy(xy, a, b)
    np.testing.assert_array_equal(got, ref)
    assert np.array_equal(np.signbit(got), np.signbit(ref))
    assert (got > 0).any() and (got < 0).any()
    assert pitch.wall_distance(np.array([0.0, 0.0])).shape == ()
    assert float(pitch.wall_distance(np.array([0.0, 0.0]))) == pytest.approx(pitch.half_width)
    assert pitch.wall_distance(xy[:12].reshape(3, 4, 2)).shape == (3, 4)
    with pytest.raises(ValueError, match=r"\(\.\.\., 2\)"):
        pitch.wall_distance(np.zeros((4, 3)))
