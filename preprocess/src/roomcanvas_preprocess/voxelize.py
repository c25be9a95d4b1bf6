"""The occupancy grid of a home: which voxels its solid parts fill, for the distance fields.

Grid (the convention of ``distance.py``): glTF axes in metres (X = plan x, Y = height above the
ground, Z = -plan y), a boolean array ``blocked[z, y, x]``; ``origin`` is the (x, y, z) of the
grid's minimum corner and voxel ``[k, j, i]`` has its centre at
``origin + (i + 0.5, j + 0.5, k + 0.5) * voxel_size``. The grid covers every room (outdoor ones
too), every wall and any extra points (sensors), ``margin`` voxels beyond them on all sides;
from ``margin`` voxels below the lowest floor to ``margin`` voxels above the highest ceiling. X
and Z start on multiples of the voxel size, Y on the lowest floor minus whole voxels, so floors
fall on voxel faces.

Rules (every solid is a vertical prism: a plan polygon between two heights):

- A voxel is blocked when its centre lies in a solid, boundary included.
- A solid thinner than one voxel (a frame, a pane of glass, a window board, a door leaf, a thin
  wall), across in plan or in height, is first widened to one voxel about its middle, so it can
  not fall between voxel centres; a one-voxel barrier closes any face-connected path, which is
  all the distance kernel follows.
- Solids: the walls and railings, each segment's footprint from its bottom to its top, minus
  the openings' cuts (door openings and passages stay free up to their lintel; a cut frees only
  centres strictly inside it, so the edges of an opening stay solid); frames, door leaves, window
  boards; the glass of every window (windows are closed); the floor slab and the ceiling slab of
  every level over its outline (indoor rooms and walls), the slabs of outdoor rooms (balconies);
  the context block standing for the storeys below.
- Everything else is air: the rooms, the door openings and passages, the reveals of windows up
  to the glass, the air above outdoor rooms and around the home within the margin.

The openings to outside (``outside_sources``) are the glass of every window, and the free voxels
inside every door or passage, that joins an indoor room to outside or to an outdoor room; the
outside field starts there (0 in a door opening, half a voxel from the face of the glass).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import shapely
from numpy.typing import NDArray
from shapely.geometry.base import BaseGeometry

from .extrude import Model
from .openings import CUT_MARGIN, PlacedOpening, opening_details
from .plan import Plan
from .surfaces import box, polygons_of
from .walls import WallSegment

#: Default edge of a voxel (metres).
VOXEL_SIZE_M = 0.10
#: Free (or slab) voxels around the home on every side.
MARGIN_VOXELS = 3
#: Tolerance (metres) of the inclusive tests, so rounding never opens a gap.
_EPS = 1e-9

type Point = tuple[float, float, float]


@dataclass(frozen=True)
class VoxelGrid:
    """An occupancy grid: ``blocked[z, y, x]``, origin (x, y, z) and voxel size in metres."""

    blocked: NDArray[np.bool_]
    origin: Point
    voxel_size: float

    @property
    def shape(self) -> tuple[int, int, int]:
        """Array shape (nz, ny, nx)."""
        nz, ny, nx = self.blocked.shape
        return (nz, ny, nx)

    @property
    def dims(self) -> tuple[int, int, int]:
        """Voxels along X, Y, Z: (nx, ny, nz)."""
        nz, ny, nx = self.blocked.shape
        return (nx, ny, nz)

    def plan_x(self) -> NDArray[np.float64]:
        """Plan x (metres) of the voxel centres along array axis 2 (X)."""
        return self.origin[0] + (np.arange(self.shape[2]) + 0.5) * self.voxel_size

    def heights(self) -> NDArray[np.float64]:
        """Height above the ground (metres) of the voxel centres along array axis 1 (Y)."""
        return self.origin[1] + (np.arange(self.shape[1]) + 0.5) * self.voxel_size

    def plan_y(self) -> NDArray[np.float64]:
        """Plan y (metres) of the voxel centres along array axis 0 (Z = -plan y)."""
        return -(self.origin[2] + (np.arange(self.shape[0]) + 0.5) * self.voxel_size)

    def voxel_of(self, point: Point) -> tuple[int, int, int]:
        """Array index [k, j, i] of the voxel containing a glTF point (x, y, z metres); it may lie
        outside the grid."""
        i, j, k = (
            math.floor((point[axis] - self.origin[axis]) / self.voxel_size) for axis in range(3)
        )
        return (k, j, i)


def grid_frame(
    plan: Plan,
    segments: list[WallSegment],
    voxel_size: float,
    margin: int = MARGIN_VOXELS,
    points: Sequence[tuple[float, float, float]] = (),
) -> tuple[Point, tuple[int, int, int]]:
    """Origin (x, y, z metres, glTF axes) and shape (nz, ny, nx) of the grid covering the home.

    ``points`` (plan x, plan y, height above the ground; metres), such as sensors outside every
    room, are covered too.
    """
    if voxel_size <= 0:
        raise ValueError("voxel_size must be positive")
    shapes: list[BaseGeometry] = [room.shape for room in plan.rooms]
    shapes += [s.footprint(caps=s.kind != "extra") for s in segments]
    shapes += [shapely.Point(p[0], p[1]) for p in points]
    minx, miny, maxx, maxy = shapely.union_all(shapes).bounds
    s = voxel_size
    x0 = (math.floor(minx / s + 1e-6) - margin) * s
    x1 = (math.ceil(maxx / s - 1e-6) + margin) * s
    # glTF Z = -plan y: the grid's minimum Z is at the plan's largest y
    z0 = (math.floor(-maxy / s + 1e-6) - margin) * s
    z1 = (math.ceil(-miny / s - 1e-6) + margin) * s
    floor = min(level.elevation for level in plan.levels)
    top = max(level.elevation + level.height for level in plan.levels)
    tops = [plan.level(seg.level).elevation + seg.top for seg in segments]
    top = max([top, *tops, *(p[2] for p in points)])
    # whole voxels below the lowest floor for points under it, so floors stay on voxel faces
    below = max([0, *(math.ceil((floor - p[2]) / s - 1e-6) for p in points)])
    y0 = floor - (margin + below) * s
    nx = round((x1 - x0) / s)
    nz = round((z1 - z0) / s)
    ny = math.ceil((top - floor) / s - 1e-6) + 2 * margin + below
    origin = (_clean(x0), _clean(y0), _clean(z0))
    return origin, (nz, ny, nx)


def _clean(value: float) -> float:
    """A coordinate rounded to micrometres, so the origin is written and read back exactly."""
    result = round(value, 6)
    return 0.0 if result == 0 else result


def voxelize(
    plan: Plan,
    segments: list[WallSegment],
    openings: list[PlacedOpening],
    model: Model,
    voxel_size: float = VOXEL_SIZE_M,
    *,
    margin: int = MARGIN_VOXELS,
    points: Sequence[tuple[float, float, float]] = (),
) -> VoxelGrid:
    """The occupancy grid of a home (metres, glTF axes, ``blocked[z, y, x]``; see the module).

    ``points`` (plan x, plan y, height above the ground; metres) are covered by the grid too.
    """
    origin, shape = grid_frame(plan, segments, voxel_size, margin, points)
    grid = VoxelGrid(np.zeros(shape, dtype=np.bool_), origin, voxel_size)
    outdoor = {room.id: room.outdoor for room in plan.rooms}
    for level in plan.levels:
        floor = level.elevation
        for segment in segments:
            if segment.level == level.id:
                footprint = segment.footprint(caps=segment.kind != "extra")
                fill_prism(grid, footprint, floor + segment.bottom, floor + segment.top)
        for opening in openings:
            if opening.segment.level == level.id:
                clear_prism(grid, opening_cut(opening, voxel_size), *_opening_span(opening, floor))
        for opening in openings:
            if opening.segment.level == level.id:
                for prism in opening_details(opening, floor, outdoor):
                    fill_prism(grid, prism.shape, prism.bottom, prism.top)
        outline = model.outline.get(level.id)
        if outline is not None and not outline.is_empty:
            fill_prism(grid, outline, floor - level.slab_thickness, floor)
            ceiling = floor + level.height
            fill_prism(grid, outline, ceiling, ceiling + level.slab_thickness)
        for room in plan.rooms_on(level.id):
            if room.outdoor:
                rest = room.shape if outline is None else room.shape.difference(outline)
                fill_prism(grid, rest, floor - level.slab_thickness, floor)
    if not model.context.is_empty:
        lowest = min(level.elevation for level in plan.levels)
        fill_prism(grid, model.context, 0.0, lowest)
    return grid


def opening_cut(opening: PlacedOpening, voxel_size: float) -> BaseGeometry:
    """The plan rectangle (metres) an opening clears: its span, through the (widened) wall."""
    segment = opening.segment
    half = max(segment.thickness, voxel_size) / 2 + CUT_MARGIN
    return box(segment.start, segment.direction, (opening.start, opening.end), (half, half))


def _opening_span(opening: PlacedOpening, floor: float) -> tuple[float, float]:
    """Bottom and top (metres above the ground) of an opening on a floor at ``floor``."""
    return floor + opening.sill, floor + opening.lintel


def is_exterior(opening: PlacedOpening, outdoor: dict[str, bool]) -> bool:
    """Whether an opening joins an indoor room to outside (no room) or to an outdoor room."""
    sides = opening.rooms()
    indoor = [r for r in sides if r is not None and not outdoor.get(r, False)]
    return len(indoor) == 1


def outside_sources(
    grid: VoxelGrid, plan: Plan, openings: list[PlacedOpening]
) -> NDArray[np.bool_]:
    """Voxels [z, y, x] where the outside field starts: the openings to outside (see module).

    Windows: the voxels their glass fills (blocked; the field starts on their faces). Exterior
    doors and passages: the free voxels of their cut through the wall.
    """
    outdoor = {room.id: room.outdoor for room in plan.rooms}
    sources = np.zeros(grid.shape, dtype=np.bool_)
    for opening in openings:
        if not is_exterior(opening, outdoor):
            continue
        floor = plan.level(opening.segment.level).elevation
        if opening.opening.type == "window":
            for prism in opening_details(opening, floor, outdoor):
                if prism.kind == "window":
                    _apply(grid, sources, prism.shape, prism.bottom, prism.top, value=True)
        else:
            cut = np.zeros(grid.shape, dtype=np.bool_)
            bottom, top = _opening_span(opening, floor)
            _apply(grid, cut, opening_cut(opening, grid.voxel_size), bottom, top, value=True)
            sources |= cut & ~grid.blocked
    return sources


def fill_prism(grid: VoxelGrid, shape: BaseGeometry, bottom: float, top: float) -> None:
    """Block the voxels of a prism: plan polygon(s) (metres) from ``bottom`` to ``top`` (m)."""
    _apply(grid, grid.blocked, shape, bottom, top, value=True)


def clear_prism(grid: VoxelGrid, shape: BaseGeometry, bottom: float, top: float) -> None:
    """Free the voxels whose centres lie strictly inside a prism (plan metres, heights in m)."""
    _apply(grid, grid.blocked, shape, bottom, top, value=False)


def _widened(shape: BaseGeometry, size: float) -> BaseGeometry:
    """A plan polygon (metres) widened to ``size`` across where it is thinner than that."""
    rectangle = shape.minimum_rotated_rectangle
    coords = np.asarray(rectangle.exterior.coords) if rectangle.geom_type == "Polygon" else None
    if coords is None:
        return shape.buffer(size / 2, join_style="mitre")
    sides = np.linalg.norm(np.diff(coords[:3], axis=0), axis=1)
    thinnest = float(sides.min())
    if thinnest >= size:
        return shape
    return shape.buffer((size - thinnest) / 2, join_style="mitre")


def _apply(
    grid: VoxelGrid,
    target: NDArray[np.bool_],
    shape: BaseGeometry,
    bottom: float,
    top: float,
    *,
    value: bool,
) -> None:
    """Set ``target`` to ``value`` on the voxels of a prism (plan polygon(s), heights in m).

    Filling is inclusive and widens thin parts to one voxel; clearing (``value`` False) takes
    only centres strictly inside, so the edges of an opening stay solid.
    """
    s = grid.voxel_size
    ox, oy, oz = grid.origin
    nz, ny, nx = grid.shape
    if value and top - bottom < s:
        middle = (top + bottom) / 2
        bottom, top = middle - s / 2, middle + s / 2
    # Y index range: centres oy + (j + 0.5) s within [bottom, top]
    lo, hi = (bottom - oy) / s - 0.5, (top - oy) / s - 0.5
    if value:
        j0, j1 = math.ceil(lo - _EPS), math.floor(hi + _EPS) + 1
    else:
        j0, j1 = math.floor(lo + _EPS) + 1, math.ceil(hi - _EPS)
    j0, j1 = max(j0, 0), min(j1, ny)
    if j1 <= j0:
        return
    for polygon in polygons_of(shape):
        test = _widened(polygon, s) if value else polygon
        minx, miny, maxx, maxy = test.bounds
        i0 = max(math.floor((minx - ox) / s - 0.5), 0)
        i1 = min(math.ceil((maxx - ox) / s - 0.5) + 1, nx)
        k0 = max(math.floor((-maxy - oz) / s - 0.5), 0)
        k1 = min(math.ceil((-miny - oz) / s - 0.5) + 1, nz)
        if i1 <= i0 or k1 <= k0:
            continue
        xs = ox + (np.arange(i0, i1) + 0.5) * s
        ys = -(oz + (np.arange(k0, k1) + 0.5) * s)
        gx, gy = np.meshgrid(xs, ys)  # (k, i)
        if value:
            inside = shapely.intersects_xy(test.buffer(_EPS, join_style="mitre"), gx, gy)
        else:
            inside = shapely.contains_xy(test, gx, gy)
        if not inside.any():
            continue
        window = target[k0:k1, j0:j1, i0:i1]
        if value:
            window |= inside[:, None, :]
        else:
            window &= ~inside[:, None, :]
