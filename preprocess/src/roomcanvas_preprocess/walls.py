"""Walls derived from room outlines: shared edges become interior walls, the rest exterior walls.

Plan metres, 2D (x, y); wall heights in metres above the level's floor.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass
from typing import Literal

import numpy as np
import shapely
from numpy.typing import NDArray
from shapely.geometry import LineString, MultiLineString, Polygon
from shapely.geometry.base import BaseGeometry

from .plan import Plan, Point2, Room

WallKind = Literal["interior", "exterior", "railing", "extra"]

# Probe distance (plan metres) used to find the rooms on either side of an edge.
_PROBE = 1e-4
_COLLINEAR = 1e-6


@dataclass(frozen=True)
class WallSegment:
    """A straight wall on one level, plan metres; ``left``/``right`` seen from start to end."""

    level: str
    start: Point2
    end: Point2
    thickness: float
    kind: WallKind
    left: str | None
    right: str | None
    bottom: float
    top: float
    extra_id: str | None = None

    @property
    def length(self) -> float:
        """Length along the centre line (metres)."""
        return math.dist(self.start, self.end)

    @property
    def direction(self) -> tuple[float, float]:
        """Unit vector from start to end (plan)."""
        length = self.length
        return (self.end[0] - self.start[0]) / length, (self.end[1] - self.start[1]) / length

    @property
    def left_normal(self) -> tuple[float, float]:
        """Unit normal pointing to the ``left`` side (plan)."""
        dx, dy = self.direction
        return -dy, dx

    def footprint(self, *, caps: bool = True, extend: float = 0.0) -> Polygon:
        """The wall's rectangle in plan metres; ``caps`` extends both ends by half the thickness."""
        dx, dy = self.direction
        nx, ny = -dy, dx
        half = self.thickness / 2 + extend
        along = self.thickness / 2 if caps else 0.0
        sx, sy = self.start[0] - dx * along, self.start[1] - dy * along
        ex, ey = self.end[0] + dx * along, self.end[1] + dy * along
        return Polygon(
            [
                (sx + nx * half, sy + ny * half),
                (sx - nx * half, sy - ny * half),
                (ex - nx * half, ey - ny * half),
                (ex + nx * half, ey + ny * half),
            ]
        )

    def rooms(self) -> tuple[str | None, str | None]:
        """The rooms on the left and right (``None`` = outside)."""
        return self.left, self.right


def _room_at(
    points: NDArray[np.float64], rooms: list[Room], shapes: list[Polygon]
) -> list[str | None]:
    """Return the id of the room containing each plan point (metres), or ``None`` (the last
    room in the list, should two contain it). An STRtree of the rooms pairs each point with
    the rooms around it instead of testing every point against every room."""
    found: list[str | None] = [None] * len(points)
    tree = shapely.STRtree(shapes)
    # rows: point index, room index; "within": inside, not on the outline (as contains_xy)
    hits = tree.query(shapely.points(points), predicate="within")
    for index in np.lexsort((hits[0], hits[1])):
        found[int(hits[0][index])] = rooms[int(hits[1][index])].id
    return found


def _classify(left: str | None, right: str | None, outdoor: dict[str, bool]) -> WallKind | None:
    sides = [side for side in (left, right) if side is not None]
    indoor = [side for side in sides if not outdoor[side]]
    if len(indoor) == 2:
        return "interior"
    if len(indoor) == 1:
        return "exterior"
    if len(sides) == 1:
        return "railing"
    return None


def _split_straight(coords: list[tuple[float, float]]) -> list[tuple[Point2, Point2]]:
    """Split a polyline (plan metres) into straight pieces at every bend."""
    pieces: list[tuple[Point2, Point2]] = []
    start = coords[0]
    for k in range(1, len(coords) - 1):
        a, b, c = coords[k - 1], coords[k], coords[k + 1]
        cross = (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0])
        dot = (b[0] - a[0]) * (c[0] - b[0]) + (b[1] - a[1]) * (c[1] - b[1])
        if abs(cross) > _COLLINEAR * max(1.0, math.dist(a, b) * math.dist(b, c)) or dot <= 0:
            pieces.append((start, b))
            start = b
    pieces.append((start, coords[-1]))
    return [(a, b) for a, b in pieces if math.dist(a, b) > 1e-9]


def derive_walls(plan: Plan) -> list[WallSegment]:
    """Derive every wall segment of the plan (plan metres) from room outlines and extra walls."""
    segments: list[WallSegment] = []
    outdoor = {room.id: room.outdoor for room in plan.rooms}
    settings = plan.walls
    thickness = {
        "interior": settings.interior_thickness,
        "exterior": settings.exterior_thickness,
        "railing": settings.railing_thickness,
    }
    for level in plan.levels:
        rooms = plan.rooms_on(level.id)
        if not rooms:
            continue
        shapes = [room.shape for room in rooms]
        rings: list[BaseGeometry] = [shape.exterior for shape in shapes]
        noded = shapely.union_all(rings)
        lines = list(getattr(noded, "geoms", [noded]))
        pieces: list[tuple[Point2, Point2]] = []
        for line in lines:
            coords = list(line.coords)
            pieces.extend(
                ((float(a[0]), float(a[1])), (float(b[0]), float(b[1])))
                for a, b in itertools.pairwise(coords)
            )
        if not pieces:
            continue
        sides = _sides(pieces, rooms, shapes)
        groups: dict[tuple[str | None, str | None], list[LineString]] = {}
        for (a, b), (left, right) in zip(pieces, sides, strict=True):
            # Orient every piece so the pair (left, right) is canonical for merging.
            key_l, key_r = (left, right) if (left or "") <= (right or "") else (right, left)
            piece = (a, b) if (key_l, key_r) == (left, right) else (b, a)
            groups.setdefault((key_l, key_r), []).append(LineString(piece))
        for (left, right), group in sorted(
            groups.items(), key=lambda kv: (kv[0][0] or "", kv[0][1] or "")
        ):
            kind = _classify(left, right, outdoor)
            if kind is None:
                continue
            merged = shapely.line_merge(MultiLineString(group))
            for line in sorted(
                getattr(merged, "geoms", [merged]), key=lambda g: tuple(g.coords[0])
            ):
                for a, b in _split_straight([(float(x), float(y)) for x, y in line.coords]):
                    probe_sides = _sides([(a, b)], rooms, shapes)[0]
                    top = settings.railing_height if kind == "railing" else level.height
                    segments.append(
                        WallSegment(
                            level=level.id,
                            start=a,
                            end=b,
                            thickness=thickness[kind],
                            kind=kind,
                            left=probe_sides[0],
                            right=probe_sides[1],
                            bottom=0.0,
                            top=top,
                        )
                    )
    for wall in plan.extra_walls:
        level = plan.level(wall.level)
        rooms = plan.rooms_on(level.id)
        shapes = [room.shape for room in rooms]
        left, right = _sides([(wall.start, wall.end)], rooms, shapes)[0]
        segments.append(
            WallSegment(
                level=level.id,
                start=wall.start,
                end=wall.end,
                thickness=wall.thickness,
                kind="extra",
                left=left,
                right=right,
                bottom=0.0,
                top=wall.height if wall.height is not None else level.height,
                extra_id=wall.id,
            )
        )
    return segments


def _sides(
    pieces: list[tuple[Point2, Point2]], rooms: list[Room], shapes: list[Polygon]
) -> list[tuple[str | None, str | None]]:
    """Rooms left and right of the middle of each piece (plan metres)."""
    a = np.array([p[0] for p in pieces], dtype=float)
    b = np.array([p[1] for p in pieces], dtype=float)
    mid = (a + b) / 2
    d = b - a
    length = np.linalg.norm(d, axis=1, keepdims=True)
    normal = np.column_stack([-d[:, 1], d[:, 0]]) / np.maximum(length, 1e-12)
    left = _room_at(mid + normal * _PROBE, rooms, shapes) if rooms else [None] * len(pieces)
    right = _room_at(mid - normal * _PROBE, rooms, shapes) if rooms else [None] * len(pieces)
    return list(zip(left, right, strict=True))
