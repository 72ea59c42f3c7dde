"""The array encodings are lossless, bit for bit."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from mirosot_sim.replay.codec import decode, encode


@settings(max_examples=60, deadline=None)
@given(
    rows=st.integers(1, 40),
    cols=st.integers(0, 5),
    seed=st.integers(0, 2**32 - 1),
)
def test_xor_round_trips_any_float64_bits(rows, cols, seed):
    rng = np.random.default_rng(seed)
    bits = rng.integers(0, 2**64, (rows, cols, 2), dtype=np.uint64, endpoint=False)
    a = bits.view(np.float64)  # every bit pattern: NaNs, infinities, subnormals, -0.0
    out = decode(encode(a, "xor"), "xor", a.dtype, a.shape)
    assert out.shape == a.shape and np.array_equal(out.view(np.uint64), bits)


@pytest.mark.parametrize("dtype", ["<i1", "<i2", "<i4", "<i8"])
def test_delta_round_trips_and_wraps(dtype):
    info = np.iinfo(dtype)
    a = np.array([[info.min, 0], [info.max, -1], [info.min, 1], [3, info.max]], dtype=dtype)
    out = decode(encode(a, "delta"), "delta", a.dtype, a.shape)
    assert out.dtype == a.dtype and np.array_equal(out, a)


def test_smooth_rows_leave_high_byte_planes_empty():
    t = np.arange(600) / 60.0
    a = np.stack([np.sin(t), np.cos(t)], axis=1)
    planes = encode(a, "xor")
    assert planes.shape == (8, 2, 600)
    assert np.count_nonzero(planes[7, :, 1:]) < 0.05 * 2 * 599  # sign and exponent repeat


def test_wrong_inputs_are_refused():
    with pytest.raises(TypeError):
        encode(np.zeros((3, 2), dtype=np.int16), "xor")
    with pytest.raises(TypeError):
        encode(np.zeros((3, 2)), "delta")
    with pytest.raises(ValueError, match="codec"):
        encode(np.zeros((3, 2)), "zip")
    with pytest.raises(ValueError, match="byte planes"):
        decode(np.zeros((8, 2, 3), np.uint8), "xor", "<f8", (4, 2))
