"""The predicted code of distance atlases (``lorenzo-mean-2bit``, docs/distance-atlases.md):
a field's residual stream unpacked, and its values rebuilt from the prediction.

Plain numpy. The preprocessor's encoder (``roomcanvas_preprocess.atlas``) writes what this reads;
the shared test vectors pin both, and the card's decoder, to the same voxels.
"""

from __future__ import annotations

import itertools
from typing import Final

import numpy as np
from numpy.typing import NDArray

UNREACHABLE: Final = 65535
MAX_VALUE: Final = 65534


def unpack(stream: NDArray[np.uint8], count: int) -> NDArray[np.uint16]:
    """The zigzag residuals of ``count`` coded voxels from a field's byte stream: 2-bit
    symbols, four to a byte from the lowest bits up, a 3 standing for the next 16-bit escape
    (high byte first) after the symbols; ValueError when the stream is too short."""
    packed_bytes = -(-count // 4)
    if len(stream) < packed_bytes:
        raise ValueError(
            f"holds {len(stream)} bytes of residuals, fewer than the mask's {count:,} voxels need"
        )
    packed = stream[:packed_bytes]
    symbols = np.stack([(packed >> shift) & 3 for shift in (0, 2, 4, 6)], axis=-1).reshape(-1)
    out: NDArray[np.uint16] = symbols[:count].astype(np.uint16)
    escaped = np.flatnonzero(out == 3)
    end = packed_bytes + 2 * len(escaped)
    if len(stream) < end:
        raise ValueError(
            f"holds {len(stream)} bytes of residuals, fewer than its {len(escaped):,} escapes need"
        )
    pairs = stream[packed_bytes:end].astype(np.uint16).reshape(-1, 2)
    out[escaped] = (pairs[:, 0] << 8) | pairs[:, 1]
    return out


#: The causal neighbours of voxel [k, j, i] as (dz, dy, dx) steps back: a along X, b along Y,
#: c along Z, and the diagonal ones ab, ac, bc; the planar Lorenzo predictors p + q - pq.
_NEIGHBOURS: Final = ((0, 0, 1), (0, 1, 0), (1, 0, 0), (0, 1, 1), (1, 0, 1), (1, 1, 0))
_PLANES: Final = ((0, 1, 3), (0, 2, 4), (1, 2, 5))


def prediction_weights(coded: NDArray[np.bool_]) -> tuple[NDArray[np.int32], NDArray[np.int32]]:
    """Per voxel of the mask: the weights (…, 6) of its causal neighbours and the divisor of
    its prediction (docs/distance-atlases.md): the mean of the planar Lorenzo predictors whose
    three voxels are in the grid and the mask; without one, the mean of the a, b, c that are;
    without those, 0."""
    nz, ny, nx = coded.shape
    padded = np.zeros((nz + 1, ny + 1, nx + 1), dtype=np.bool_)
    padded[1:, 1:, 1:] = coded
    near = np.stack(
        [
            padded[1 - dz : nz + 1 - dz, 1 - dy : ny + 1 - dy, 1 - dx : nx + 1 - dx]
            for dz, dy, dx in _NEIGHBOURS
        ],
        axis=-1,
    )
    weights = np.zeros((*coded.shape, 6), dtype=np.int32)
    count = np.zeros(coded.shape, dtype=np.int32)
    for p, q, pq in _PLANES:
        ok = near[..., p] & near[..., q] & near[..., pq]
        weights[..., p] += ok
        weights[..., q] += ok
        weights[..., pq] -= ok
        count += ok
    fallback = count == 0
    weights[fallback, :3] = near[fallback, :3]
    count[fallback] = near[fallback, :3].sum(axis=-1)
    count[count == 0] = 1
    return weights, count


def unpredict(stored: NDArray[np.uint16], coded: NDArray[np.bool_]) -> NDArray[np.uint16]:
    """Fields [field, z, y, x] of one mask from their zigzag residuals: by wavefronts, every
    voxel of one ``i + j + k`` at a time (their neighbours lie on earlier ones), all fields at
    once. Voxels outside the mask are UNREACHABLE."""
    count_fields = stored.shape[0]
    nz, ny, nx = coded.shape
    sy, sz = nx + 1, (ny + 1) * (nx + 1)
    value = np.zeros((count_fields, (nz + 1) * sz), dtype=np.int32)
    stored_flat = stored.reshape(count_fields, -1)
    weights, count = prediction_weights(coded)
    weights_flat, count_flat = weights.reshape(-1, 6), count.reshape(-1)
    k, j, i = np.nonzero(coded)
    flat = np.flatnonzero(coded)
    front = k + j + i
    order = np.argsort(front, kind="stable")
    bounds = np.searchsorted(front[order], np.arange(nx + ny + nz - 1))
    bounds[-1] = len(order)
    padded = (k + 1) * sz + (j + 1) * sy + (i + 1)
    steps = np.array([dz * sz + dy * sy + dx for dz, dy, dx in _NEIGHBOURS])
    for start, stop in itertools.pairwise(bounds):
        if start == stop:
            continue
        at = order[start:stop]
        where, voxel = padded[at], flat[at]
        neighbours = value[:, where[:, None] - steps]
        w = weights_flat[voxel]
        total = neighbours[..., 0] * w[:, 0]
        for n in range(1, 6):
            total += neighbours[..., n] * w[:, n]
        divisor = count_flat[voxel]
        prediction = np.clip(np.floor_divide(2 * total + divisor, 2 * divisor), 0, MAX_VALUE)
        z = stored_flat[:, voxel].astype(np.int32)
        value[:, where] = (prediction + ((z >> 1) ^ -(z & 1))) % 65536
    volume = value.reshape(count_fields, nz + 1, ny + 1, nx + 1)[:, 1:, 1:, 1:]
    return np.where(coded, volume, UNREACHABLE).astype(np.uint16)
