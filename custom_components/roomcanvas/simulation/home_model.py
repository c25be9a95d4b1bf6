"""The thermal model's picture of a bundle's home: rooms, windows and the walls between rooms.

Plain logic without Home Assistant. Everything comes from ``bundle.json``: room polygons and
levels give volumes and wall areas, openings give windows (with the direction they face, from
the bundle's north) and doors, and room names and groups give each room's use.
"""

from __future__ import annotations

import math
from itertools import combinations
from typing import Any

from .thermal_model import RoomUse, SimHome, SimLink, SimRoom, SimWindow

#: Radiator power per m² of floor, W (an older flat with generous radiators).
HEATING_W_PER_M2 = 70.0
#: Edges closer than this (m) count as one wall.
EDGE_TOLERANCE_M = 0.02

type Edge = tuple[tuple[float, float], tuple[float, float]]


def room_use(room: dict[str, Any]) -> RoomUse:
    """Guess a room's use from its id, name and group (e.g. "wet" + "Bathroom" -> bathroom)."""
    words = " ".join(str(room.get(key) or "") for key in ("id", "name", "group")).lower()
    if "kitchen" in words:
        return "kitchen"
    if "bath" in words or "shower" in words:
        return "bathroom"
    if "bed" in words or "sleep" in words or "guest" in words or "child" in words:
        return "bedroom"
    if "living" in words or "dining" in words or "lounge" in words:
        return "living"
    if "hall" in words or "corridor" in words or "circulation" in words:
        return "hall"
    return "other"


def _edges(polygon: list[list[float]]) -> list[Edge]:
    points = [(float(x), float(y)) for x, y in polygon]
    return [(points[i], points[(i + 1) % len(points)]) for i in range(len(points))]


def _overlap(a: Edge, b: Edge) -> float:
    """Return the length two plan edges share when they lie on one line, else 0 (metres)."""
    (ax, ay), (bx, by) = a
    length = math.hypot(bx - ax, by - ay)
    if length < EDGE_TOLERANCE_M:
        return 0.0
    ux, uy = (bx - ax) / length, (by - ay) / length
    # Both ends of b must lie on a's line.
    for px, py in b:
        if abs((px - ax) * uy - (py - ay) * ux) > EDGE_TOLERANCE_M:
            return 0.0
    t0 = (b[0][0] - ax) * ux + (b[0][1] - ay) * uy
    t1 = (b[1][0] - ax) * ux + (b[1][1] - ay) * uy
    low, high = max(0.0, min(t0, t1)), min(length, max(t0, t1))
    return max(0.0, high - low)


def shared_wall_length(first: list[list[float]], second: list[list[float]]) -> float:
    """Return the length of wall two room polygons share, in metres (plan coordinates)."""
    return sum(_overlap(a, b) for a in _edges(first) for b in _edges(second))


def facing_azimuth(direction: list[float], north: list[float]) -> float:
    """Return the compass direction (degrees clockwise from true north) of a bundle-axes vector.

    Bundle axes: X = plan x, Y up, Z = -plan y; ``north`` is true north in bundle axes.
    """
    dx, dy = direction[0], -direction[2]
    nx, ny = north[0], -north[2]
    ex, ey = ny, -nx  # east: north turned a quarter clockwise, seen from above
    return math.degrees(math.atan2(dx * ex + dy * ey, dx * nx + dy * ny)) % 360.0


def simulated_home(document: dict[str, Any], time_zone: str, seed: int = 1) -> SimHome:
    """Return the thermal model's home for a bundle document (indoor rooms only)."""
    levels = {level["id"]: level for level in document["levels"]}
    indoor = [room for room in document["rooms"] if not room["outdoor"]]
    indoor_ids = {room["id"] for room in indoor}
    north = document.get("coordinates", {}).get("north", [0.0, 0.0, -1.0])

    windows: list[SimWindow] = []
    window_area: dict[str, float] = dict.fromkeys(indoor_ids, 0.0)
    door_pairs: set[frozenset[str]] = set()
    for opening in document["openings"]:
        first, second = opening["rooms"]
        inside = [r for r in (first, second) if r in indoor_ids]
        if opening["type"] == "window" and len(inside) == 1:
            room_id = inside[0]
            outward = list(opening.get("normal", [0.0, 0.0, 1.0]))
            if first == room_id:  # the normal points towards rooms[0]: turn it outwards
                outward = [-v for v in outward]
            area = float(opening["width"]) * float(opening["height"])
            windows.append(SimWindow(opening["id"], room_id, area, facing_azimuth(outward, north)))
            window_area[room_id] += area
        elif len(inside) == 2:
            door_pairs.add(frozenset(inside))

    links: list[SimLink] = []
    shared: dict[str, float] = dict.fromkeys(indoor_ids, 0.0)
    for a, b in combinations(indoor, 2):
        if a["level"] != b["level"]:
            continue
        length = shared_wall_length(a["polygon"], b["polygon"])
        if length <= 0:
            continue
        height = float(levels[a["level"]]["height"])
        shared[a["id"]] += length
        shared[b["id"]] += length
        links.append(
            SimLink(a["id"], b["id"], length * height, frozenset((a["id"], b["id"])) in door_pairs)
        )

    rooms: list[SimRoom] = []
    for room in indoor:
        height = float(levels[room["level"]]["height"])
        perimeter = sum(math.dist(*edge) for edge in _edges(room["polygon"]))
        exterior = max(0.0, (perimeter - shared[room["id"]]) * height - window_area[room["id"]])
        use = room_use(room)
        heating = HEATING_W_PER_M2 * float(room["area_m2"]) * (0.5 if use == "hall" else 1.0)
        rooms.append(
            SimRoom(
                room_id=room["id"],
                volume_m3=float(room["volume_m3"]),
                floor_area_m2=float(room["area_m2"]),
                use=use,
                exterior_wall_m2=exterior,
                heating_w=heating,
            )
        )
    return SimHome(
        rooms=tuple(rooms),
        windows=tuple(windows),
        links=tuple(links),
        latitude=float(document["location"]["latitude"]),
        longitude=float(document["location"]["longitude"]),
        time_zone=time_zone,
        seed=seed,
    )
