"""Doors, windows and passages placed on walls; their cut volumes, frames, glass and sills.

Plan metres (x, y); heights in metres above the level's floor unless a name says ``absolute``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import shapely
from shapely.geometry import Polygon

from .errors import PlanError, Problem
from .plan import Opening, Plan, Point2
from .surfaces import Prism, box
from .walls import WallSegment

FRAME_WIDTH = 0.05
FRAME_DEPTH = 0.07
GLASS_DEPTH = 0.01
BOARD_PROTRUSION = 0.06
BOARD_THICKNESS = 0.03
BOARD_OVERHANG = 0.05
BOARD_LIFT = 0.01
LEAF_THICKNESS = 0.04
DOOR_FRAME_PROTRUSION = 0.015
# Cut rectangles reach a little beyond the wall faces so no sliver of wall is left.
CUT_MARGIN = 0.02
MIN_OPENING_GAP = 0.05


@dataclass(frozen=True)
class PlacedOpening:
    """An opening located on a wall segment: ``start..end`` metres along it from its start."""

    opening: Opening
    segment: WallSegment
    start: float
    end: float
    # True when the opening's edge runs against the segment's direction.
    reversed: bool = False

    @property
    def id(self) -> str:
        """The opening's id."""
        return self.opening.id

    @property
    def sill(self) -> float:
        """Bottom of the opening, metres above the floor."""
        return self.opening.sill

    @property
    def lintel(self) -> float:
        """Top of the opening, metres above the floor."""
        return self.opening.sill + self.opening.height

    @property
    def width(self) -> float:
        """Clear width along the wall (metres)."""
        return self.end - self.start

    def point(self, along: float, across: float = 0.0) -> Point2:
        """Plan point ``along`` metres from the segment start, ``across`` to its left."""
        dx, dy = self.segment.direction
        nx, ny = -dy, dx
        sx, sy = self.segment.start
        return sx + dx * along + nx * across, sy + dy * along + ny * across

    @property
    def centre(self) -> Point2:
        """Middle of the opening on the wall centre line (plan metres)."""
        return self.point((self.start + self.end) / 2)

    def cut(self) -> shapely.Polygon:
        """The plan rectangle removed from the wall (metres), a little deeper than the wall."""
        half = self.segment.thickness / 2 + CUT_MARGIN
        return box(self.segment.start, self.segment.direction, (self.start, self.end), (half, half))

    def rooms(self) -> tuple[str | None, str | None]:
        """The rooms this opening connects: (left side, right side); ``None`` is outside."""
        return self.segment.left, self.segment.right

    def indoor_side(self, outdoor: dict[str, bool]) -> int:
        """+1 when the left side is the (more) indoor room, -1 for the right side."""
        left, right = self.rooms()
        left_in = left is not None and not outdoor.get(left, False)
        right_in = right is not None and not outdoor.get(right, False)
        if left_in and not right_in:
            return 1
        if right_in and not left_in:
            return -1
        return 1 if left is not None else -1


def place_openings(plan: Plan, segments: list[WallSegment]) -> list[PlacedOpening]:
    """Locate every opening on its wall segment; raise :class:`PlanError` for bad openings."""
    source = plan.source
    problems: list[Problem] = []
    placed: list[PlacedOpening] = []
    for opening in plan.openings:
        path = ("openings", opening.index)
        prefix = f"opening '{opening.id}'"
        located = _locate(plan, opening, segments)
        if isinstance(located, str):
            problems.append(source.problem((*path, "wall"), f"{prefix}: {located}"))
            continue
        host, start, end, reversed_edge = located
        if host.kind == "railing":
            problems.append(
                source.problem(
                    (*path, "wall"),
                    f"{prefix}: this edge is a balcony railing; openings need a wall",
                )
            )
            continue
        if opening.sill + opening.height > host.top + 1e-9:
            problems.append(
                source.problem(
                    path,
                    f"{prefix}: its top ({opening.sill + opening.height:g} m) is above the wall "
                    f"({host.top:g} m high); make it lower",
                )
            )
            continue
        candidate = PlacedOpening(opening, host, start, end, reversed_edge)
        clash = _clash(candidate, segments)
        if clash is None:
            clash = _leaf_problem(plan, candidate, segments)
        if clash is not None:
            problems.append(source.problem(path, f"{prefix}: {clash}"))
            continue
        placed.append(candidate)
    problems.extend(_overlaps(plan, placed))
    if problems:
        raise PlanError(problems)
    return placed


def _locate(
    plan: Plan, opening: Opening, segments: list[WallSegment]
) -> tuple[WallSegment, float, float, bool] | str:
    """Find the host segment and the span along it, or say what is wrong."""
    if opening.wall is not None:
        host = next(s for s in segments if s.extra_id == opening.wall)
        if opening.offset + opening.width > host.length + 1e-9:
            return (
                f"offset {opening.offset:g} m + width {opening.width:g} m runs past the end of "
                f"wall '{opening.wall}' ({host.length:.2f} m long); make it narrower or move it"
            )
        return host, opening.offset, opening.offset + opening.width, False
    assert opening.room is not None
    assert opening.edge is not None
    room = plan.room(opening.room)
    count = len(room.polygon)
    if opening.edge >= count:
        return (
            f"room '{room.id}' has {count} edges (0 to {count - 1}); edge {opening.edge} "
            "does not exist"
        )
    a = room.polygon[opening.edge]
    b = room.polygon[(opening.edge + 1) % count]
    length = math.dist(a, b)
    if opening.offset + opening.width > length + 1e-9:
        wider = "wider than" if opening.width > length else "running past the end of"
        return (
            f"offset {opening.offset:g} m + width {opening.width:g} m is {wider} edge "
            f"{opening.edge} of room '{room.id}' ({length:.2f} m long, from "
            f"({a[0]:g}, {a[1]:g}) to ({b[0]:g}, {b[1]:g})); make it narrower or move it"
        )
    ux, uy = (b[0] - a[0]) / length, (b[1] - a[1]) / length
    p0 = (a[0] + ux * opening.offset, a[1] + uy * opening.offset)
    p1 = (
        a[0] + ux * (opening.offset + opening.width),
        a[1] + uy * (opening.offset + opening.width),
    )
    for segment in segments:
        if segment.level != room.level or segment.kind == "extra":
            continue
        s0 = _along(segment, p0)
        s1 = _along(segment, p1)
        if s0 is None or s1 is None:
            continue
        lo, hi = min(s0, s1), max(s0, s1)
        if lo >= -1e-7 and hi <= segment.length + 1e-7:
            return segment, max(lo, 0.0), min(hi, segment.length), s1 < s0
    return (
        f"it does not lie on one wall: edge {opening.edge} of room '{room.id}' changes "
        "neighbours (or becomes a railing) within the opening; move it so it sits beside "
        "a single neighbouring room"
    )


def _along(segment: WallSegment, point: Point2) -> float | None:
    """Distance of ``point`` along ``segment`` when it lies on its centre line, else None."""
    dx, dy = segment.direction
    px, py = point[0] - segment.start[0], point[1] - segment.start[1]
    across = -dy * px + dx * py
    if abs(across) > 1e-6:
        return None
    return dx * px + dy * py


def _clash(candidate: PlacedOpening, segments: list[WallSegment]) -> str | None:
    """Say whether the opening runs into another wall (e.g. too close to a corner)."""
    host = candidate.segment
    half = host.thickness / 2
    span = box(host.start, host.direction, (candidate.start, candidate.end), (half, half))
    for other in segments:
        if other is host or other.level != host.level or other.kind == "railing":
            continue
        if other.bottom >= candidate.lintel or other.top <= candidate.sill:
            continue
        overlap = span.intersection(other.footprint(caps=other.kind != "extra"))
        if overlap.area > 1e-6:
            point = overlap.centroid
            return (
                f"it runs into the wall at ({point.x:.2f}, {point.y:.2f}); keep at least "
                f"{other.thickness / 2:.2f} m clear of the corner (change 'offset' or 'width')"
            )
    return None


def leaf_side(placed: PlacedOpening) -> int:
    """+1 when the door leaf swings to the segment's left, -1 to its right, 0 for no leaf."""
    opening = placed.opening
    if not opening.leaf:
        return 0
    into = opening.opens_into or placed.segment.left or placed.segment.right
    if into is not None and into == placed.segment.left:
        return 1
    if into is not None and into == placed.segment.right:
        return -1
    return 0


def leaf_footprint(placed: PlacedOpening) -> Polygon:
    """Plan rectangle (metres) of the door leaf, opened by 90 degrees against its hinge jamb."""
    seg = placed.segment
    side = leaf_side(placed)
    fw = min(FRAME_WIDTH, placed.width / 6)
    width = placed.width - 2 * fw
    at_start = (placed.opening.hinge == "start") != placed.reversed
    hinge = placed.start + fw if at_start else placed.end - fw - LEAF_THICKNESS
    near = seg.thickness / 2 + DOOR_FRAME_PROTRUSION
    across = (near + width, -near) if side > 0 else (-near, near + width)
    return box(seg.start, seg.direction, (hinge, hinge + LEAF_THICKNESS), across)


def _leaf_problem(plan: Plan, placed: PlacedOpening, segments: list[WallSegment]) -> str | None:
    """Say whether the door's open leaf has no room to swing into or hits a wall."""
    opening = placed.opening
    if not opening.leaf:
        return None
    if leaf_side(placed) == 0:
        sides = [r for r in placed.rooms() if r is not None]
        return (
            f"its leaf cannot open into '{opening.opens_into}'; the door joins "
            f"{' and '.join(repr(r) for r in sides) or 'nothing'} (set 'opens_into', or "
            "'leaf: none')"
        )
    leaf = leaf_footprint(placed)
    side = leaf_side(placed)
    room = plan.room(str(placed.segment.left if side > 0 else placed.segment.right))
    if not room.shape.buffer(1e-6).contains(leaf):
        return (
            f"its open leaf would reach out of room '{room.id}'; change 'hinge' or "
            "'opens_into', or set 'leaf: none'"
        )
    for other in segments:
        if other is placed.segment or other.level != placed.segment.level:
            continue
        if other.footprint(caps=other.kind != "extra").intersection(leaf).area > 1e-6:
            return (
                f"its open leaf would hit the wall at {other.start}-{other.end}; change 'hinge' "
                "or 'opens_into', or set 'leaf: none'"
            )
    return None


def _overlaps(plan: Plan, placed: list[PlacedOpening]) -> list[Problem]:
    problems: list[Problem] = []
    for i, first in enumerate(placed):
        for second in placed[i + 1 :]:
            if first.segment is not second.segment:
                continue
            gap = max(first.start, second.start) - min(first.end, second.end)
            overlap_z = min(first.lintel, second.lintel) > max(first.sill, second.sill)
            if gap < MIN_OPENING_GAP and overlap_z:
                later = second if second.opening.index > first.opening.index else first
                other = first if later is second else second
                problems.append(
                    plan.source.problem(
                        ("openings", later.opening.index),
                        f"opening '{later.id}' overlaps opening '{other.id}' on the same wall; "
                        f"leave at least {MIN_OPENING_GAP:g} m between them",
                    )
                )
    return problems


def opening_details(placed: PlacedOpening, floor: float, outdoor: dict[str, bool]) -> list[Prism]:
    """Frames, glass and window boards of one opening; ``floor`` is the absolute floor z (m)."""
    seg = placed.segment
    t = seg.thickness
    half = t / 2
    origin, along = seg.start, seg.direction
    s0, s1 = placed.start, placed.end
    z0, z1 = floor + placed.sill, floor + placed.lintel
    side = placed.indoor_side(outdoor)
    indoor_room = seg.left if side > 0 else seg.right
    room = indoor_room if indoor_room is not None else (seg.left or seg.right)
    fw = min(FRAME_WIDTH, placed.width / 6)
    prisms: list[Prism] = []
    kind = placed.opening.type
    if kind == "door":
        depth = half + DOOR_FRAME_PROTRUSION
        for a, b in ((s0, s0 + fw), (s1 - fw, s1)):
            prisms.append(
                Prism(
                    box(origin, along, (a, b), (depth, depth)),
                    z0,
                    z1 - fw,
                    room,
                    "frame",
                    cap_bottom=False,
                )
            )
        head = box(origin, along, (s0, s1), (depth, depth))
        prisms.append(Prism(head, z1 - fw, z1, room, "frame"))
        side_of_leaf = leaf_side(placed)
        if side_of_leaf:
            into = seg.left if side_of_leaf > 0 else seg.right  # a room: checked when placed
            top = z1 - fw - 0.005
            prisms.append(Prism(leaf_footprint(placed), z0 + 0.01, top, into, "door"))
    elif kind == "window":
        fd = min(FRAME_DEPTH, t * 0.8) / 2
        # The frame sits a third into the wall from the outside, like most facades.
        offset = -side * (half / 3)
        left, right = fd + offset, fd - offset
        for a, b in ((s0, s0 + fw), (s1 - fw, s1)):
            prisms.append(Prism(box(origin, along, (a, b), (left, right)), z0, z1, room, "frame"))
        for bottom, top in ((z0, z0 + fw), (z1 - fw, z1)):
            bar = box(origin, along, (s0 + fw, s1 - fw), (left, right))
            prisms.append(Prism(bar, bottom, top, room, "frame"))
        g = GLASS_DEPTH / 2
        prisms.append(
            Prism(
                box(origin, along, (s0 + fw, s1 - fw), (g + offset, g - offset)),
                z0 + fw,
                z1 - fw,
                room,
                "window",
                occludes=False,
                cap_top=False,
                cap_bottom=False,
            )
        )
        if placed.sill > 0.3 and indoor_room is not None and not outdoor.get(indoor_room, False):
            # Interior window board: from the frame to a little proud of the inner wall face.
            inner = half + BOARD_PROTRUSION
            near = fd * side + offset
            span = (s0 - BOARD_OVERHANG, s1 + BOARD_OVERHANG)
            shape = box(origin, along, span, (inner, -near) if side > 0 else (near, inner))
            # A hair above the sill so its top does not fight with the reveal's bottom face.
            top = z0 + BOARD_LIFT
            prisms.append(Prism(shape, top - BOARD_THICKNESS, top, room, "frame"))
    return prisms
