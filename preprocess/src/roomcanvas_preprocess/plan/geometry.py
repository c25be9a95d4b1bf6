"""Geometric rules of a plan that need no walls yet: outlines, overlaps, heights, size."""

from __future__ import annotations

import math
import re
from collections.abc import Sequence

import numpy as np
import shapely
from shapely.geometry import Polygon

from ..errors import JsonPath, PlanError, Problem
from .model import (
    MAX_HORIZONTAL_EXTENT_M,
    MAX_VOXELS,
    MIN_ROOM_GAP_M,
    SNAP_TOLERANCE,
    VOXEL_SIZE_M,
    Level,
    Opening,
    Plan,
    Room,
)

_POINT_RE = re.compile(r"\[\s*(-?[\d.e+-]+)\s+(-?[\d.e+-]+)")


def check_geometry(plan: Plan) -> None:
    """Check outlines, overlaps, heights and the size guard; raise :class:`PlanError`."""
    problems: list[Problem] = []
    good: list[Room] = []
    for room in plan.rooms:
        problem = _outline_problem(plan, room)
        if problem is None:
            good.append(room)
        else:
            problems.append(problem)
    problems.extend(_overlap_problems(plan, good))
    problems.extend(_height_problems(plan))
    problems.extend(_size_problems(plan, good))
    if problems:
        raise PlanError(problems)


def _outline_problem(plan: Plan, room: Room) -> Problem | None:
    """What is wrong with one room outline (plan metres), if anything."""
    path: JsonPath = ("rooms", room.index, "polygon")
    prefix = f"room '{room.id}'"
    distinct = {(round(x, 6), round(y, 6)) for x, y in room.polygon}
    if len(distinct) < 3:
        return plan.source.problem(path, f"{prefix}: the polygon needs 3 different points")
    shape = room.shape
    reason = shapely.is_valid_reason(shape)
    if reason != "Valid Geometry":
        match = _POINT_RE.search(reason)
        where = f" at ({float(match.group(1)):.2f}, {float(match.group(2)):.2f})" if match else ""
        if "Self-intersection" in reason:
            message = f"polygon edges cross{where}; fix the vertex order"
        elif "Too few points" in reason:
            message = "the polygon needs 3 different points"
        else:
            message = f"the polygon is not a simple outline ({reason}); fix its vertices"
        return plan.source.problem(path, f"{prefix}: {message}")
    if shape.area < 0.25:
        return plan.source.problem(
            path,
            f"{prefix}: the polygon encloses only {shape.area:.3f} m²; rooms need at least "
            "0.25 m² (are the coordinates in metres?)",
        )
    count = len(room.polygon)
    for k in range(count):
        length = math.dist(room.polygon[k], room.polygon[(k + 1) % count])
        if length < 0.05:
            return plan.source.problem(
                (*path, k),
                f"{prefix}: edge {k} is only {length:.3f} m long; merge the two vertices",
            )
    return None


def near_pairs(shapes: Sequence[Polygon], distance: float) -> list[tuple[int, int]]:
    """Pairs (i, j), i < j, in order, of shapes whose bounding boxes come within ``distance``
    (metres) of each other: every pair of shapes closer than ``distance`` is among them. An
    STRtree finds them without testing all n * (n - 1) / 2 pairs."""
    if len(shapes) < 2:
        return []
    tree = shapely.STRtree(shapes)
    bounds = shapely.bounds(np.asarray(shapes, dtype=object))
    boxes = shapely.box(
        bounds[:, 0] - distance,
        bounds[:, 1] - distance,
        bounds[:, 2] + distance,
        bounds[:, 3] + distance,
    )
    found = tree.query(boxes)  # rows: box index, tree index
    pairs = {(int(i), int(j)) for i, j in zip(found[0], found[1], strict=True) if i < j}
    return sorted(pairs)


def _overlap_problems(plan: Plan, rooms: list[Room]) -> list[Problem]:
    """Rooms of a level that overlap, or nearly touch without sharing an edge."""
    problems: list[Problem] = []
    for level in plan.levels:
        on_level = [room for room in rooms if room.level == level.id]
        shapes = [room.shape for room in on_level]
        # only rooms closer than the gap can overlap or nearly touch
        for i, j in near_pairs(shapes, 2 * MIN_ROOM_GAP_M):
            room_a, room_b = on_level[i], on_level[j]
            path: JsonPath = ("rooms", room_b.index, "polygon")
            overlap = shapes[i].intersection(shapes[j])
            # Slivers thinner than the snapping tolerance are rounding, not overlaps.
            if overlap.area > 1e-4 and not overlap.buffer(-SNAP_TOLERANCE).is_empty:
                point = overlap.representative_point()
                problems.append(
                    plan.source.problem(
                        path,
                        f"room '{room_b.id}' overlaps room '{room_a.id}' by {overlap.area:.2f} m²"
                        f" around ({point.x:.2f}, {point.y:.2f}); rooms on a level must not "
                        "overlap, let them share an edge",
                    )
                )
                continue
            gap = shapes[i].distance(shapes[j])
            if SNAP_TOLERANCE < gap < MIN_ROOM_GAP_M:
                problems.append(
                    plan.source.problem(
                        path,
                        f"room '{room_b.id}' is {gap:.3f} m from room '{room_a.id}'; let them "
                        f"share the edge, or leave at least {MIN_ROOM_GAP_M:g} m",
                    )
                )
    return problems


def _height_problems(plan: Plan) -> list[Problem]:
    """Openings above the ceiling; extra walls that are too short or too tall."""
    problems: list[Problem] = []
    for opening in plan.openings:
        level = _opening_level(plan, opening)
        if level is not None and opening.sill + opening.height > level.height + 1e-9:
            problems.append(
                plan.source.problem(
                    ("openings", opening.index),
                    f"opening '{opening.id}': sill {opening.sill:g} m + height "
                    f"{opening.height:g} m is above the ceiling of level '{level.id}' "
                    f"({level.height:g} m); make it lower",
                )
            )
    for wall in plan.extra_walls:
        level = plan.level(wall.level)
        if math.dist(wall.start, wall.end) < 0.1:
            problems.append(
                plan.source.problem(
                    ("walls", "extra", wall.index),
                    f"wall '{wall.id}' is shorter than 0.1 m; remove it or move its ends",
                )
            )
        if wall.height is not None and wall.height > level.height + 1e-9:
            problems.append(
                plan.source.problem(
                    ("walls", "extra", wall.index, "height"),
                    f"wall '{wall.id}' is {wall.height:g} m high, above the ceiling of level "
                    f"'{level.id}' ({level.height:g} m)",
                )
            )
    return problems


def _opening_level(plan: Plan, opening: Opening) -> Level | None:
    if opening.room is not None:
        return plan.level(plan.room(opening.room).level)
    if opening.wall is not None:
        wall = next(w for w in plan.extra_walls if w.id == opening.wall)
        return plan.level(wall.level)
    return None


def _size_problems(plan: Plan, rooms: list[Room]) -> list[Problem]:
    if not rooms:
        return []
    points = [p for room in rooms for p in room.polygon]
    points += [p for wall in plan.extra_walls for p in (wall.start, wall.end)]
    xs = [p[0] for p in points]
    ys = [p[1] for p in points]
    width = max(xs) - min(xs)
    depth = max(ys) - min(ys)
    top = max(level.elevation + level.height + level.slab_thickness for level in plan.levels)
    bottom = min(level.elevation - level.slab_thickness for level in plan.levels)
    voxels = (
        math.ceil((width + 2) / VOXEL_SIZE_M)
        * math.ceil((depth + 2) / VOXEL_SIZE_M)
        * math.ceil((top - bottom + 1) / VOXEL_SIZE_M)
    )
    if width > MAX_HORIZONTAL_EXTENT_M or depth > MAX_HORIZONTAL_EXTENT_M:
        return [
            plan.source.problem(
                ("rooms",),
                f"the home spans {width:.1f} m x {depth:.1f} m; the limit is "
                f"{MAX_HORIZONTAL_EXTENT_M:g} m in each direction (are the coordinates in "
                "metres? split a larger building into several plans)",
            )
        ]
    if voxels > MAX_VOXELS:
        return [
            plan.source.problem(
                ("levels",),
                f"the home's bounding box needs {voxels:,} voxels at {VOXEL_SIZE_M:g} m, more "
                f"than the limit of {MAX_VOXELS:,}; lower the level elevations or split the plan",
            )
        ]
    return []
