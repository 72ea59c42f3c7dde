"""Lossless array encodings that make frame-by-frame data compress (then zip's deflate).

Consecutive frames are close, so each row is stored as its difference from the row before,
and the bytes are regrouped into planes: byte b of every value of a column, frame after
frame. The high bytes of a difference are nearly all equal, so those planes compress to
almost nothing; only the low bytes (the physics' least significant digits) cost space.

- ``xor`` (float64): the IEEE bits of row k XOR those of row k-1 (row 0 as is). Exact for
  every value, NaN, infinities and -0.0 included.
- ``delta`` (integers): row k minus row k-1 in the array's own integer type (wrapping), so
  decoding is a cumulative sum in that type.

Either way the stored array is uint8 of shape (itemsize, C, F) for F rows of C values
(little-endian bytes), and decoding needs the dtype and shape recorded beside it.
"""

from __future__ import annotations

import math

import numpy as np

CODECS = ("xor", "delta")


def _columns(a: np.ndarray) -> tuple[int, int]:
    rows = a.shape[0]
    return rows, math.prod(a.shape[1:])


def encode(a: np.ndarray, codec: str) -> np.ndarray:
    """``a`` (F, …) as byte planes (itemsize, C, F) uint8."""
    rows, cols = _columns(a)
    if codec == "xor":
        if a.dtype.kind != "f" or a.dtype.itemsize != 8:
            raise TypeError(f"codec xor is for float64 arrays, got {a.dtype}")
        bits = np.ascontiguousarray(a, dtype="<f8").reshape(rows, cols).view("<u8")
        diff = bits.copy()
        np.bitwise_xor(bits[1:], bits[:-1], out=diff[1:])
    elif codec == "delta":
        if a.dtype.kind not in "iu":
            raise TypeError(f"codec delta is for integer arrays, got {a.dtype}")
        vals = np.ascontiguousarray(a, dtype=a.dtype.newbyteorder("<")).reshape(rows, cols)
        diff = vals.copy()
        np.subtract(vals[1:], vals[:-1], out=diff[1:])  # wraps in the integer type
    else:
        raise ValueError(f"unknown codec {codec!r}; codecs are {', '.join(CODECS)}")
    size = diff.dtype.itemsize
    planes = diff.view(np.uint8).reshape(rows, cols, size)
    return np.ascontiguousarray(planes.transpose(2, 1, 0))


def decode(planes: np.ndarray, codec: str, dtype: np.dtype, shape: tuple[int, ...]) -> np.ndarray:
    """The array :func:`encode` made ``planes`` from (``dtype``, ``shape`` as recorded)."""
    dtype = np.dtype(dtype).newbyteorder("<")
    rows = shape[0]
    cols = math.prod(shape[1:])
    want = (dtype.itemsize, cols, rows)
    if planes.dtype != np.uint8 or planes.shape != want:
        raise ValueError(f"byte planes of shape {want} expected, got {planes.dtype} {planes.shape}")
    diff = np.ascontiguousarray(planes.transpose(2, 1, 0)).view(
        dtype if codec == "delta" else "<u8"
    )
    diff = diff.reshape(rows, cols)
    if codec == "xor":
        if dtype != np.dtype("<f8"):
            raise ValueError(f"codec xor holds float64, not {dtype}")
        out = np.bitwise_xor.accumulate(diff, axis=0).view("<f8")
    elif codec == "delta":
        if dtype.kind not in "iu":
            raise ValueError(f"codec delta holds integers, not {dtype}")
        out = np.add.accumulate(diff, axis=0, dtype=dtype)
    else:
        raise ValueError(f"unknown codec {codec!r}")
    return out.reshape(shape).astype(dtype.newbyteorder("="), copy=False)
