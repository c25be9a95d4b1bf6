"""Geodesic distance fields on an occupancy grid: shortest paths through free voxels.

Conventions (the project's, glTF-like): metres, X right, Y up, Z towards the viewer. A grid is a
boolean array ``blocked[z, y, x]`` (C order, so X varies fastest, then Y, then Z: the layout of
a WebGL 3D texture with width X, height Y and depth Z). ``origin`` is the (x, y, z) position in
metres of the grid's minimum corner; voxel ``[k, j, i]`` is the cube
``origin + ([i, i + 1], [j, j + 1], [k, k + 1]) * voxel_size`` and its centre is
``origin + (i + 0.5, j + 0.5, k + 0.5) * voxel_size``. Blocked voxels are solid cubes; paths run
through the free space between them. Distances are float32 metres from a voxel's centre;
``inf`` marks blocked voxels and free voxels no path reaches.

Algorithm: an anchor-propagating Dijkstra (any-angle, in the spirit of Theta* and of vector
distance transforms with obstacles). Each voxel stores an anchor, the point its path last bends
around (the source, or a corner of a voxel cube next to an obstacle), and its distance is the
anchor's distance plus the straight line to it. A voxel takes over the anchor of the neighbour
that reached it while the anchor stays visible; visibility is interpolated from the neighbours
the ray towards the anchor passes (grid-based visibility), and where it fails the path bends at
a corner of the voxel's own cube. The result is exact (to float32) wherever the source is in
sight, and bends at the obstacles' true edges elsewhere: on the benchmark scene (two rooms and a
door, see ``benchmarks/distance_fields.py``) its mean error through the door is below 0.1 %,
several times smaller than second-order fast marching's, and it takes about half the time of a
26-neighbour Dijkstra (dijkstra3d). Reached voxels are exactly the face-connected air around
the source: paths never squeeze between blocked voxels that touch only along an edge or at a
corner.

Why a C extension: a priority-queue method in numpy is hopelessly slow (the paper's pure Python
flood fill needs ~30 s per million voxels) and no vectorised sweep reaches the accuracy. The
kernel (``_kernels/_geodesic.c``, ~650 lines) uses only the Python C API and the buffer
protocol: no numpy headers at build time and no runtime dependency; setuptools builds it on
``pip install``. numba would do the same with a ~100 MB dependency (llvmlite) whose releases lag
numpy's; the preprocessor runs on a workstation, where a C compiler is the lighter requirement.

Memory for one field: 4 bytes per voxel for the result, 8 bytes per voxel of work state inside
the kernel (over the free voxels' bounding box), plus the wavefront queue and the table of bend
anchors (both small): about 12-13 bytes per voxel in all.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

from roomcanvas_preprocess._kernels import _geodesic

#: Changes whenever the numbers a field holds change (part of the cache key).
ALGORITHM_VERSION = "anchor-visibility-dijkstra-2"

#: How far (in voxels) a source inside a blocked voxel is moved to the nearest free voxel centre.
SOURCE_SNAP_RADIUS_VOXELS = 2

type Point = tuple[float, float, float]


def _as_blocked(blocked: NDArray[np.bool_]) -> NDArray[np.uint8]:
    """Check a blocked[z, y, x] grid and view it as C-contiguous bytes."""
    if blocked.ndim != 3:
        raise ValueError(f"blocked must be a 3D array [z, y, x], got shape {blocked.shape}")
    if blocked.dtype != np.bool_:
        raise TypeError(f"blocked must be a boolean array, got {blocked.dtype}")
    return np.ascontiguousarray(blocked).view(np.uint8)


def _run(
    blocked: NDArray[np.uint8],
    seeds: NDArray[np.int64],
    seed_anchor: NDArray[np.int32],
    anchors: NDArray[np.float64],
    voxel_size: float,
) -> NDArray[np.float32]:
    """Run the kernel on voxel-unit seeds; returns float32 metres, inf where unreached."""
    nz, ny, nx = blocked.shape
    dist = np.full(blocked.size, np.inf, dtype=np.float32)
    _geodesic.geodesic(
        blocked.reshape(-1),
        nz,
        ny,
        nx,
        np.ascontiguousarray(seeds, dtype=np.int64),
        np.ascontiguousarray(seed_anchor, dtype=np.int32),
        np.ascontiguousarray(anchors, dtype=np.float64),
        dist,
    )
    dist *= np.float32(voxel_size)
    return dist.reshape(blocked.shape)


def source_voxel_coordinates(
    blocked: NDArray[np.bool_], voxel_size: float, source: Point, origin: Point = (0.0, 0.0, 0.0)
) -> tuple[float, float, float]:
    """Source (x, y, z) in metres -> (x, y, z) in voxel units (voxel centres at integers).

    A source inside a blocked voxel (a sensor on a wall) moves to the nearest free voxel centre
    within ``SOURCE_SNAP_RADIUS_VOXELS``; ValueError when there is none or it lies outside the grid.
    """
    nz, ny, nx = blocked.shape
    if voxel_size <= 0:
        raise ValueError("voxel_size must be positive")
    u = [(source[i] - origin[i]) / voxel_size - 0.5 for i in range(3)]
    dims = (nx, ny, nz)
    if not all(-0.5 <= u[i] <= dims[i] - 0.5 for i in range(3)):
        raise ValueError(f"source {source} lies outside the grid")
    cell = [min(max(round(u[i]), 0), dims[i] - 1) for i in range(3)]
    if not blocked[cell[2], cell[1], cell[0]]:
        return (u[0], u[1], u[2])
    r = SOURCE_SNAP_RADIUS_VOXELS
    lo = [max(cell[i] - r, 0) for i in range(3)]
    hi = [min(cell[i] + r, dims[i] - 1) for i in range(3)]
    window = blocked[lo[2] : hi[2] + 1, lo[1] : hi[1] + 1, lo[0] : hi[0] + 1]
    free = np.argwhere(~window)  # rows (k, j, i)
    if free.size == 0:
        raise ValueError(f"source {source} is inside solid geometry with no free voxel nearby")
    centres = free[:, ::-1] + np.array(lo)  # (i, j, k)
    nearest = centres[np.argmin(((centres - np.array(u)) ** 2).sum(axis=1))]
    return (float(nearest[0]), float(nearest[1]), float(nearest[2]))


def geodesic_distance_field(
    blocked: NDArray[np.bool_], voxel_size: float, source: Point, origin: Point = (0.0, 0.0, 0.0)
) -> NDArray[np.float32]:
    """Metres through free voxels from ``source`` (x, y, z metres) on ``blocked[z, y, x]``.

    ``voxel_size`` and ``origin`` (the grid's minimum corner) are in metres. Returns float32
    distances of shape ``blocked.shape`` from each voxel centre to the source; ``inf`` for
    blocked voxels and voxels no path reaches. A source inside a blocked voxel moves to the
    nearest free voxel centre (see ``source_voxel_coordinates``).
    """
    grid = _as_blocked(blocked)
    nz, ny, nx = grid.shape
    p = source_voxel_coordinates(blocked, voxel_size, source, origin)
    # seeds: the free centres of the (up to) 2 x 2 x 2 voxels around the source; the kernel
    # drops those whose straight line to the source crosses a blocked cube
    axes = []
    for i, n in enumerate((nx, ny, nz)):
        lo = math.floor(p[i])
        axes.append([c for c in (lo, lo + 1) if 0 <= c < n])
    ci, cj, ck = np.meshgrid(axes[0], axes[1], axes[2], indexing="ij")
    index = ((ck * ny + cj) * nx + ci).reshape(-1).astype(np.int64)
    seeds = index[grid.reshape(-1)[index] == 0]
    anchors = np.array([[p[0], p[1], p[2], 0.0]], dtype=np.float64)
    return _run(grid, seeds, np.zeros(seeds.size, dtype=np.int32), anchors, voxel_size)


def outside_distance_field(
    blocked: NDArray[np.bool_], voxel_size: float, sources: NDArray[np.bool_]
) -> NDArray[np.float32]:
    """Metres through free voxels from the nearest source voxel, on ``blocked[z, y, x]``.

    ``sources[z, y, x]`` marks the openings to outside (windows, exterior doors). A free source
    voxel is at distance 0. A blocked source voxel (a closed window) is a surface: its free face
    neighbours start at half a voxel, the distance from their centre to the shared face. Returns
    float32 metres, ``inf`` for blocked voxels and voxels no source reaches.
    """
    grid = _as_blocked(blocked)
    if sources.shape != blocked.shape:
        raise ValueError("sources must have the shape of blocked")
    free = grid == 0
    src = np.asarray(sources, dtype=np.bool_)
    nz, ny, nx = grid.shape
    coords_list: list[NDArray[np.float64]] = []
    index_list: list[NDArray[np.int64]] = []
    direct = np.flatnonzero(src & free)
    index_list.append(direct.astype(np.int64))
    coords_list.append(_centres(direct, (nz, ny, nx)))
    claimed = src & free
    blocked_src = src & ~free
    for axis in range(3):
        for shift in (1, -1):
            # free voxels whose neighbour along axis (at -shift) is a blocked source
            neighbour_is_source = _shifted(blocked_src, shift, axis)
            face_seeds = np.flatnonzero(neighbour_is_source & free & ~claimed)
            claimed.reshape(-1)[face_seeds] = True
            centres = _centres(face_seeds, (nz, ny, nx))
            xyz_axis = 2 - axis  # array axis 0 is z (coordinate 2)
            centres[:, xyz_axis] -= 0.5 * shift
            index_list.append(face_seeds.astype(np.int64))
            coords_list.append(centres)
    seeds = np.concatenate(index_list)
    coords = np.concatenate(coords_list)
    anchors = np.zeros((seeds.size, 4), dtype=np.float64)
    anchors[:, :3] = coords
    return _run(grid, seeds, np.arange(seeds.size, dtype=np.int32), anchors, voxel_size)


def _shifted(mask: NDArray[np.bool_], shift: int, axis: int) -> NDArray[np.bool_]:
    """mask moved by ``shift`` voxels along ``axis``, zeros shifted in: out[i] = mask[i - shift]."""
    out = np.zeros_like(mask)
    src = [slice(None)] * 3
    dst = [slice(None)] * 3
    if shift > 0:
        src[axis], dst[axis] = slice(0, -shift), slice(shift, None)
    else:
        src[axis], dst[axis] = slice(-shift, None), slice(0, shift)
    out[tuple(dst)] = mask[tuple(src)]
    return out


def _centres(index: NDArray[np.intp], shape: tuple[int, int, int]) -> NDArray[np.float64]:
    """Flat indices into a [z, y, x] grid -> (n, 3) voxel-unit centres (x, y, z)."""
    k, j, i = np.unravel_index(index, shape)
    return np.stack([i, j, k], axis=1).astype(np.float64)


def voxel_centres(shape: Sequence[int], voxel_size: float, origin: Point) -> NDArray[np.float64]:
    """Centres (x, y, z) in metres of every voxel of a [z, y, x] grid, shape (nz, ny, nx, 3)."""
    nz, ny, nx = shape
    k, j, i = np.meshgrid(np.arange(nz), np.arange(ny), np.arange(nx), indexing="ij")
    out: NDArray[np.float64] = np.stack([i, j, k], axis=-1).astype(np.float64)
    out += 0.5
    out *= voxel_size
    out += np.asarray(origin, dtype=np.float64)
    return out
