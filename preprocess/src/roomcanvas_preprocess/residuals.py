"""The predicted code of distance atlases (``lorenzo-mean-2bit``, docs/distance-atlases.md):
every voxel predicted from its causal neighbours, the zigzag residual packed into a byte stream.

``predict_residuals`` works out every prediction at once from the known values;
``unpredict_residuals`` rebuilds the values by wavefronts (the integration's decoder,
``custom_components/roomcanvas/atlas_prediction.py``, and the card's do the same; the shared
test vectors pin all three).
"""

from __future__ import annotations

import itertools

import numpy as np
from numpy.typing import NDArray

#: Blocked and unreachable voxels, and the largest distance, in units.
UNREACHABLE = 65535
MAX_VALUE = 65534
#: Residual symbols of 2 bits, four to a byte; the largest one says "look in the escapes".
SYMBOL_BITS = 2
ESCAPE = (1 << SYMBOL_BITS) - 1


#: The causal neighbours of voxel [k, j, i] as (dz, dy, dx) steps back: a along X, b along Y,
#: c along Z, and the diagonal ones ab, ac, bc.
_NEIGHBOURS = ((0, 0, 1), (0, 1, 0), (1, 0, 0), (0, 1, 1), (1, 0, 1), (1, 1, 0))
#: The planar Lorenzo predictors p + q - pq as indices into _NEIGHBOURS.
_PLANES = ((0, 1, 3), (0, 2, 4), (1, 2, 5))


def prediction_weights(coded: NDArray[np.bool_]) -> tuple[NDArray[np.int32], NDArray[np.int32]]:
    """Per voxel of a mask [z, y, x]: the integer weights (…, 6) of its causal neighbours and
    the divisor of its ``lorenzo-mean-2bit`` prediction ``round_half_up(sum(w * v) / n)``.

    A neighbour counts when it is inside the grid and in the mask. The prediction is the mean of
    the planar Lorenzo predictors ``p + q - pq`` (X-Y, X-Z, Y-Z) whose three voxels count;
    without one, the mean of the counting a, b, c; without those, 0 (weights 0, divisor 1).
    """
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


def _predict(
    neighbours: NDArray[np.int32], weights: NDArray[np.int32], count: NDArray[np.int32]
) -> NDArray[np.int32]:
    """Predictions from the neighbours' values (…, 6), rounded half up, clamped to 0 ..
    MAX_VALUE."""
    total = neighbours[..., 0] * weights[..., 0]
    for n in range(1, 6):
        total += neighbours[..., n] * weights[..., n]
    out: NDArray[np.int32] = np.clip(np.floor_divide(2 * total + count, 2 * count), 0, MAX_VALUE)
    return out


def zigzag(residual: NDArray[np.int32]) -> NDArray[np.uint16]:
    """Residuals modulo 2**16, as signed 16-bit numbers 0, -1, 1, -2, ... -> 0, 1, 2, 3, ..."""
    signed = (residual % 65536).astype(np.uint16).view(np.int16).astype(np.int32)
    return (((signed << 1) ^ (signed >> 15)) & 0xFFFF).astype(np.uint16)


def unzigzag(stored: NDArray[np.uint16]) -> NDArray[np.int32]:
    """Inverse of ``zigzag``: signed residuals."""
    z = stored.astype(np.int32)
    return (z >> 1) ^ -(z & 1)


def pack_residuals(stored: NDArray[np.uint16]) -> bytes:
    """The zigzag residuals of a field's coded voxels, in order, as its byte stream: a 2-bit
    symbol per voxel (``min(stored, ESCAPE)``), four to a byte from the lowest bits up, the last
    byte padded with zeros; then, for every ESCAPE symbol in order, the stored value as two
    bytes, high byte first."""
    symbols = np.minimum(stored, ESCAPE).astype(np.uint8)
    symbols = np.concatenate([symbols, np.zeros(-len(symbols) % 4, dtype=np.uint8)])
    quads = symbols.reshape(-1, 4)
    packed = quads[:, 0] | (quads[:, 1] << 2) | (quads[:, 2] << 4) | (quads[:, 3] << 6)
    escapes = stored[stored >= ESCAPE].astype(">u2")
    return packed.astype(np.uint8).tobytes() + escapes.tobytes()


def unpack_residuals(stream: bytes | NDArray[np.uint8], count: int) -> NDArray[np.uint16]:
    """Inverse of ``pack_residuals`` for ``count`` coded voxels; ValueError when the stream is
    too short for them and their escapes."""
    data = np.frombuffer(stream, dtype=np.uint8) if isinstance(stream, bytes) else stream
    packed_bytes = -(-count // 4)
    if len(data) < packed_bytes:
        raise ValueError(f"the stream has {len(data)} bytes, fewer than {count} voxels need")
    packed = data[:packed_bytes]
    symbols = np.stack([(packed >> shift) & 3 for shift in (0, 2, 4, 6)], axis=-1).reshape(-1)
    out: NDArray[np.uint16] = symbols[:count].astype(np.uint16)
    escaped = np.flatnonzero(out == ESCAPE)
    end = packed_bytes + 2 * len(escaped)
    if len(data) < end:
        raise ValueError(f"the stream has {len(data)} bytes, fewer than its escapes need")
    pairs = data[packed_bytes:end].astype(np.uint16).reshape(-1, 2)
    out[escaped] = (pairs[:, 0] << 8) | pairs[:, 1]
    return out


def predict_residuals(values: NDArray[np.uint16], coded: NDArray[np.bool_]) -> NDArray[np.uint16]:
    """A [z, y, x] volume -> its ``lorenzo-mean-2bit`` stored values (zigzag residuals; 0
    outside ``coded``). Every voxel outside ``coded`` must be UNREACHABLE."""
    if values.shape != coded.shape:
        raise ValueError(f"the mask's shape {coded.shape} is not the field's {values.shape}")
    if np.any(values[~coded] != UNREACHABLE):
        raise ValueError("a voxel outside the mask has a distance")
    nz, ny, nx = values.shape
    padded = np.zeros((nz + 1, ny + 1, nx + 1), dtype=np.int32)
    padded[1:, 1:, 1:] = values
    neighbours = np.stack(
        [
            padded[1 - dz : nz + 1 - dz, 1 - dy : ny + 1 - dy, 1 - dx : nx + 1 - dx]
            for dz, dy, dx in _NEIGHBOURS
        ],
        axis=-1,
    )
    weights, count = prediction_weights(coded)
    residual = values.astype(np.int32) - _predict(neighbours, weights, count)
    return np.where(coded, zigzag(residual), 0).astype(np.uint16)


def unpredict_residuals(stored: NDArray[np.uint16], coded: NDArray[np.bool_]) -> NDArray[np.uint16]:
    """Inverse of ``predict_residuals`` for one or more fields of one mask: ``stored`` is
    [z, y, x] or [field, z, y, x]. Voxels are decoded by wavefronts, all voxels of one
    ``i + j + k`` at a time (their neighbours are all on earlier wavefronts), every field at once.
    """
    single = stored.ndim == 3
    many = stored[None] if single else stored
    count_fields = many.shape[0]
    nz, ny, nx = coded.shape
    sy, sz = nx + 1, (ny + 1) * (nx + 1)
    value = np.zeros((count_fields, (nz + 1) * sz), dtype=np.int32)
    stored_flat = many.reshape(count_fields, -1)
    weights, count = prediction_weights(coded)
    k, j, i = np.nonzero(coded)
    flat = np.flatnonzero(coded)
    order = np.argsort(k + j + i, kind="stable")
    bounds = np.searchsorted((k + j + i)[order], np.arange(nx + ny + nz - 1))
    bounds[-1] = len(order)
    padded = (k + 1) * sz + (j + 1) * sy + (i + 1)
    steps = np.array([dz * sz + dy * sy + dx for dz, dy, dx in _NEIGHBOURS])
    for start, stop in itertools.pairwise(bounds):
        if start == stop:
            continue
        at = order[start:stop]
        where = padded[at]
        voxel = flat[at]
        neighbours = value[:, where[:, None] - steps]
        prediction = _predict(neighbours, weights.reshape(-1, 6)[voxel], count.reshape(-1)[voxel])
        value[:, where] = (prediction + unzigzag(stored_flat[:, voxel])) % 65536
    volume = value.reshape(count_fields, nz + 1, ny + 1, nx + 1)[:, 1:, 1:, 1:]
    out = np.where(coded, volume, UNREACHABLE).astype(np.uint16)
    return out[0] if single else out
