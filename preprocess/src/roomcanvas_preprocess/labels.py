"""Label places: rectangles where the card may draw a room's name (paper, Fig. 2 j).

Plan metres (x, y) and z metres above the ground, z up. A place is a rectangle spanned from
``origin`` by ``direction * max_length`` (text running direction) and ``up * height``; its front
(the side the text is read from) faces ``forward`` = direction x up.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import shapely
from shapely.geometry import LineString, Point, Polygon
from shapely.ops import polylabel

from .openings import PlacedOpening
from .plan import Plan, Room
from .surfaces import polygons_of
from .walls import WallSegment

type Vec3 = tuple[float, float, float]

FLOOR_LABEL_HEIGHT = 0.4
WALL_LABEL_HEIGHT = 0.3
WALL_LABEL_BELOW_CEILING = 0.12
CORNER_CLEARANCE = 0.3
MIN_WALL_LABEL = 1.0
MAX_LABEL_LENGTH = 4.0


@dataclass(frozen=True)
class LabelRect:
    """A label rectangle in plan metres, z up from the ground; vectors are unit length."""

    room: str
    placement: str
    origin: Vec3
    direction: Vec3
    up: Vec3
    forward: Vec3
    max_length: float
    height: float


def _unit(v: Vec3) -> Vec3:
    length = math.sqrt(sum(c * c for c in v))
    return v[0] / length, v[1] / length, v[2] / length


def _cross(a: Vec3, b: Vec3) -> Vec3:
    return a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]


def label_places(
    plan: Plan, segments: list[WallSegment], openings: list[PlacedOpening]
) -> list[LabelRect]:
    """Label places of every room: the plan's own, or derived ones for rooms without any."""
    given: dict[str, list[LabelRect]] = {}
    for place in plan.labels:
        room = plan.room(place.room)
        floor = plan.level(room.level).elevation
        direction = _unit(place.direction)
        up = _unit(place.up)
        x, y, z = place.origin
        given.setdefault(room.id, []).append(
            LabelRect(
                room=room.id,
                placement="plan",
                origin=(x, y, floor + z),
                direction=direction,
                up=up,
                forward=_unit(_cross(direction, up)),
                max_length=place.max_length,
                height=place.height,
            )
        )
    result: list[LabelRect] = []
    for room in plan.rooms:
        if room.id in given:
            result.extend(given[room.id])
            continue
        result.extend(_derived(plan, room, segments, openings))
    return result


def _derived(
    plan: Plan, room: Room, segments: list[WallSegment], openings: list[PlacedOpening]
) -> list[LabelRect]:
    """Derived label places of one room (plan metres, z up): its floor and upper walls."""
    level = plan.level(room.level)
    walls = [
        s.footprint(caps=s.kind != "extra")
        for s in segments
        if s.level == room.level and room.id in (s.left, s.right)
    ]
    net = room.shape.difference(shapely.union_all(walls)) if walls else room.shape
    pieces = polygons_of(net)
    if not pieces:
        return []
    largest = max(pieces, key=lambda p: p.area)
    places = [_floor_label(room, largest, level.elevation)]
    if not room.outdoor:
        places.extend(_wall_labels(room, segments, openings, level.elevation, level.height))
    return [p for p in places if p is not None]


def _floor_label(room: Room, net: Polygon, floor: float) -> LabelRect | None:
    """A label flat on the floor at the pole of inaccessibility, along the room's long axis."""
    pole = polylabel(net, tolerance=0.01)
    rectangle = net.minimum_rotated_rectangle
    corners = np.asarray(rectangle.exterior.coords)[:3]
    edges = [corners[1] - corners[0], corners[2] - corners[1]]
    axis = max(edges, key=lambda e: float(np.hypot(*e)))
    dx, dy = float(axis[0]), float(axis[1])
    if dx < -1e-9 or (abs(dx) <= 1e-9 and dy < 0):
        dx, dy = -dx, -dy
    norm = math.hypot(dx, dy)
    dx, dy = dx / norm, dy / norm
    reach = 2 * max(net.bounds[2] - net.bounds[0], net.bounds[3] - net.bounds[1])
    chord = LineString(
        [(pole.x - dx * reach, pole.y - dy * reach), (pole.x + dx * reach, pole.y + dy * reach)]
    ).intersection(net)
    lines = [g for g in getattr(chord, "geoms", [chord]) if isinstance(g, LineString)]
    span = next((g for g in lines if g.distance(pole) < 1e-6), None)
    if span is None:
        return None
    width = 2 * Point(pole).distance(net.exterior) if net.exterior is not None else 1.0
    height = min(FLOOR_LABEL_HEIGHT, width * 0.6)
    if height < 0.1:
        return None
    # Along the chord through the pole: start, end and the pole as distances from its start.
    sx, sy = span.coords[0]
    if (span.coords[-1][0] - sx) * dx + (span.coords[-1][1] - sy) * dy < 0:
        sx, sy = span.coords[-1]
    at = (pole.x - sx) * dx + (pole.y - sy) * dy
    length = min(span.length * 0.8, MAX_LABEL_LENGTH)
    inside = net.buffer(-0.02)
    up: Vec3 = (-dy, dx, 0.0)
    while length >= 0.3:
        margin = min(0.1 * span.length, 0.3)
        centre = min(max(at, margin + length / 2), span.length - margin - length / 2)
        cx, cy = sx + dx * centre, sy + dy * centre
        ox = cx - dx * length / 2 - up[0] * height / 2
        oy = cy - dy * length / 2 - up[1] * height / 2
        rect = Polygon(
            [
                (ox, oy),
                (ox + dx * length, oy + dy * length),
                (ox + dx * length + up[0] * height, oy + dy * length + up[1] * height),
                (ox + up[0] * height, oy + up[1] * height),
            ]
        )
        if inside.contains(rect):
            break
        length *= 0.8
    else:
        return None
    direction: Vec3 = (dx, dy, 0.0)
    forward: Vec3 = (0.0, 0.0, 1.0)
    origin = (ox, oy, floor + 0.005)
    return LabelRect(room.id, "floor", origin, direction, up, forward, length, height)


def _wall_labels(
    room: Room,
    segments: list[WallSegment],
    openings: list[PlacedOpening],
    floor: float,
    height: float,
) -> list[LabelRect]:
    """Up to two labels on the upper part of the room's longest free wall faces."""
    bottom = height - WALL_LABEL_BELOW_CEILING - WALL_LABEL_HEIGHT
    candidates: list[tuple[float, float, WallSegment, int]] = []
    for segment in segments:
        if segment.level != room.level or segment.kind in ("railing",):
            continue
        if segment.top < height - 1e-9 or room.id not in (segment.left, segment.right):
            continue
        free = [(CORNER_CLEARANCE, segment.length - CORNER_CLEARANCE)]
        for opening in openings:
            if opening.segment is segment and opening.lintel > bottom:
                free = _subtract(free, opening.start - 0.1, opening.end + 0.1)
        side = 1 if segment.left == room.id else -1
        for start, end in free:
            if end - start >= MIN_WALL_LABEL:
                candidates.append((end - start, start, segment, side))
    candidates.sort(key=lambda c: (-c[0], c[1], c[2].start, c[2].end))
    places: list[LabelRect] = []
    used: list[WallSegment] = []
    for length, start, segment, side in candidates:
        if any(segment is other for other in used):
            continue
        used.append(segment)
        dx, dy = segment.direction
        nx, ny = -dy * side, dx * side  # into the room
        forward: Vec3 = (nx, ny, 0.0)
        up: Vec3 = (0.0, 0.0, 1.0)
        direction = _cross(up, forward)
        usable = min(length, MAX_LABEL_LENGTH)
        # Centre the label on the free stretch, on the wall face, a few millimetres proud.
        centre = start + length / 2
        face = segment.thickness / 2 + 0.005
        cx = segment.start[0] + dx * centre + nx * face
        cy = segment.start[1] + dy * centre + ny * face
        origin = (
            cx - direction[0] * usable / 2,
            cy - direction[1] * usable / 2,
            floor + bottom,
        )
        places.append(
            LabelRect(room.id, "wall", origin, direction, up, forward, usable, WALL_LABEL_HEIGHT)
        )
        if len(places) == 2:
            break
    return places


def _subtract(
    intervals: list[tuple[float, float]], start: float, end: float
) -> list[tuple[float, float]]:
    result: list[tuple[float, float]] = []
    for a, b in intervals:
        if end <= a or start >= b:
            result.append((a, b))
            continue
        if start > a:
            result.append((a, start))
        if end < b:
            result.append((end, b))
    return result
