"""Baked ambient occlusion per vertex, by marching rays through an occupancy grid.

Plan metres (x, y) with z up from the ground. The solids (wall layers, slabs, frames, the context
block) are rasterised into a boolean voxel grid; from every vertex a fixed, cosine-weighted
hemisphere of rays is marched through it in one vectorised pass. This is much faster than
ray-triangle tests without a compiled ray engine, and exact enough for soft contact shadows.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import shapely
from numpy.typing import NDArray

from .surfaces import FloatArray, Prism, polygons_of

CELL = 0.05
MAX_CELLS = 12_000_000
RAY_COUNT = 24
MAX_DISTANCE = 0.9
STEPS = 14
STRENGTH = 0.85
CHUNK = 4096


@dataclass(frozen=True)
class Grid:
    """Occupancy voxels: ``filled[i, j, k]`` covers plan x, y and z from ``origin`` (metres)."""

    origin: FloatArray
    cell: float
    filled: NDArray[np.bool_]


def hemisphere(count: int = RAY_COUNT) -> FloatArray:
    """Unit directions (count, 3) around +z, cosine-weighted (a Fibonacci disc lifted up)."""
    k = np.arange(count, dtype=float) + 0.5
    radius = np.sqrt(k / count)
    angle = k * np.pi * (3.0 - np.sqrt(5.0))
    x = radius * np.cos(angle)
    y = radius * np.sin(angle)
    z = np.sqrt(np.maximum(0.0, 1.0 - x * x - y * y))
    return np.column_stack([x, y, z])


def build_grid(prisms: list[Prism], lower: FloatArray, upper: FloatArray) -> Grid:
    """Rasterise ``prisms`` (plan metres, z up) into a grid covering ``lower``..``upper``."""
    extent = np.maximum(upper - lower, CELL)
    cell = max(CELL, float(np.cbrt(np.prod(extent) / MAX_CELLS)))
    shape = np.maximum(np.ceil(extent / cell).astype(int), 1)
    filled = np.zeros(tuple(int(n) for n in shape), dtype=bool)
    for prism in prisms:
        if not prism.occludes:
            continue
        thin = prism.top - prism.bottom < 2 * cell
        k0 = (prism.bottom - lower[2]) / cell
        k1 = (prism.top - lower[2]) / cell
        # Thin solids (frames, boards) are rasterised conservatively so they are not lost.
        kz0 = int(np.floor(k0)) if thin else int(np.ceil(k0 - 0.5))
        kz1 = int(np.ceil(k1)) if thin else int(np.floor(k1 - 0.5)) + 1
        kz0, kz1 = max(kz0, 0), min(kz1, shape[2])
        if kz1 <= kz0:
            continue
        for polygon in polygons_of(prism.shape):
            test = polygon
            minx, miny, maxx, maxy = polygon.bounds
            if min(maxx - minx, maxy - miny) < 2 * cell:
                test = polygon.buffer(cell / 2, join_style="mitre")
                minx, miny, maxx, maxy = test.bounds
            i0 = max(int(np.floor((minx - lower[0]) / cell)), 0)
            i1 = min(int(np.ceil((maxx - lower[0]) / cell)), shape[0])
            j0 = max(int(np.floor((miny - lower[1]) / cell)), 0)
            j1 = min(int(np.ceil((maxy - lower[1]) / cell)), shape[1])
            if i1 <= i0 or j1 <= j0:
                continue
            xs = lower[0] + (np.arange(i0, i1) + 0.5) * cell
            ys = lower[1] + (np.arange(j0, j1) + 0.5) * cell
            gx, gy = np.meshgrid(xs, ys, indexing="ij")
            inside = shapely.contains_xy(test, gx, gy)
            filled[i0:i1, j0:j1, kz0:kz1] |= inside[:, :, None]
    return Grid(lower.astype(float), cell, filled)


def _frames(normals: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Two unit tangents (n, 3) perpendicular to each unit normal."""
    reference = np.where(np.abs(normals[:, 2:3]) < 0.9, [[0.0, 0.0, 1.0]], [[1.0, 0.0, 0.0]])
    tangent: FloatArray = np.cross(reference, normals).astype(np.float64)
    tangent /= np.linalg.norm(tangent, axis=1, keepdims=True)
    bitangent: FloatArray = np.cross(normals, tangent).astype(np.float64)
    return tangent, bitangent


def ambient_occlusion(grid: Grid, points: FloatArray, normals: FloatArray) -> FloatArray:
    """Ambient light reaching each point (n,) in 0..1; plan metres z up, unit normals (n, 3)."""
    result = np.ones(len(points))
    if len(points) == 0:
        return result
    directions = hemisphere()
    # Sample distances grow geometrically: fine near the surface, coarse far away.
    start = grid.cell * 1.2
    distances = start * (MAX_DISTANCE / start) ** (np.arange(STEPS) / (STEPS - 1))
    weights = 1.0 - distances / (MAX_DISTANCE * 1.05)
    # A border of empty cells lets samples outside the grid be clamped onto free space, and one
    # flat gather per sample is cheaper than indexing three axes.
    padded = np.pad(grid.filled, 1)
    flat = padded.ravel()
    high = np.array(padded.shape, dtype=np.int32) - 1
    strides = np.array([padded.shape[1] * padded.shape[2], padded.shape[2], 1], dtype=np.int32)
    steps = (distances / grid.cell).astype(np.float32)
    for begin in range(0, len(points), CHUNK):
        p = points[begin : begin + CHUNK]
        n = normals[begin : begin + CHUNK]
        t, b = _frames(n)
        rays = (
            directions[None, :, 0:1] * t[:, None, :]
            + directions[None, :, 1:2] * b[:, None, :]
            + directions[None, :, 2:3] * n[:, None, :]
        ).astype(np.float32)  # (m, r, 3)
        # Ray origins in padded-grid cell units.
        origin = ((p + n * (grid.cell * 0.6) - grid.origin) / grid.cell + 1.0).astype(np.float32)
        samples = origin[:, None, None, :] + rays[:, :, None, :] * steps[None, None, :, None]
        index = np.clip(np.floor(samples).astype(np.int32), 0, high)
        hit = flat[index @ strides]  # (m, r, steps)
        first = np.where(hit.any(axis=2), hit.argmax(axis=2), -1)  # (m, r)
        occlusion = np.where(first >= 0, weights[np.maximum(first, 0)], 0.0)
        result[begin : begin + CHUNK] = 1.0 - STRENGTH * occlusion.mean(axis=1)
    return result
