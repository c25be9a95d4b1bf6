"""Sensor placement: the room each sensor is in, derived from its plan position (metres)."""

from __future__ import annotations

from dataclasses import dataclass

import shapely

from .errors import PlanError, Problem
from .openings import PlacedOpening
from .plan import Plan, Sensor
from .walls import WallSegment

MIN_WALL_CLEARANCE = 0.02


@dataclass(frozen=True)
class PlacedSensor:
    """A sensor with its derived room (``None`` for outdoor sensors outside every room)."""

    sensor: Sensor
    room: str | None


def place_sensors(
    plan: Plan, segments: list[WallSegment], openings: list[PlacedOpening]
) -> list[PlacedSensor]:
    """Derive each sensor's room; raise :class:`PlanError` for sensors in walls or nowhere."""
    problems: list[Problem] = []
    placed: list[PlacedSensor] = []
    for sensor in plan.sensors:
        path = ("sensors", sensor.index, "position")
        prefix = f"sensor '{sensor.id}'"
        level = plan.level(sensor.level)
        x, y, z = sensor.position
        point = shapely.Point(x, y)
        if not sensor.outdoor and not 0.0 < z < level.height:
            problems.append(
                plan.source.problem(
                    path,
                    f"{prefix}: height {z:g} m is not between the floor (0) and the ceiling "
                    f"({level.height:g} m) of level '{level.id}'; z is metres above the floor",
                )
            )
            continue
        wall = _wall_at(point, z, sensor.level, segments, openings)
        if wall is not None:
            sides = " and ".join(f"'{r}'" for r in wall.rooms() if r is not None) or "outside"
            problems.append(
                plan.source.problem(
                    path,
                    f"{prefix}: ({x:g}, {y:g}) is inside the wall of {sides} "
                    f"({wall.thickness:g} m thick around its centre line); move it into the room",
                )
            )
            continue
        room = next(
            (r for r in plan.rooms_on(sensor.level) if r.shape.covers(point)),
            None,
        )
        if room is None and not sensor.outdoor:
            problems.append(
                plan.source.problem(
                    path,
                    f"{prefix}: ({x:g}, {y:g}) is outside every room; move it into a room or "
                    "mark it 'outdoor: true'",
                )
            )
            continue
        if room is not None and sensor.outdoor and not room.outdoor:
            problems.append(
                plan.source.problem(
                    path,
                    f"{prefix}: it is marked outdoor but stands in indoor room '{room.id}'; "
                    "remove 'outdoor' or move it",
                )
            )
            continue
        if room is not None and not sensor.outdoor and room.outdoor:
            problems.append(
                plan.source.problem(
                    path,
                    f"{prefix}: it stands on '{room.id}', which is outdoors; add 'outdoor: true'",
                )
            )
            continue
        placed.append(PlacedSensor(sensor, room.id if room is not None else None))
    if problems:
        raise PlanError(problems)
    return placed


def _wall_at(
    point: shapely.Point,
    z: float,
    level: str,
    segments: list[WallSegment],
    openings: list[PlacedOpening],
) -> WallSegment | None:
    """The wall segment whose solid part contains the point (plan metres, z above floor)."""
    for segment in segments:
        if segment.level != level or not segment.bottom <= z <= segment.top:
            continue
        shape = segment.footprint(caps=segment.kind != "extra")
        if shape.buffer(MIN_WALL_CLEARANCE).covers(point):
            inside_opening = any(
                o.segment is segment and o.sill <= z <= o.lintel and o.cut().covers(point)
                for o in openings
            )
            if not inside_opening:
                return segment
    return None
