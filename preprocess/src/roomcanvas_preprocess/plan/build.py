"""From schema-checked plan data to the dataclasses, collecting reference problems."""

from __future__ import annotations

import math
from typing import Any

from ..errors import JsonPath, PlanError, Problem, SourceMap
from .model import (
    DEFAULT_EXTERIOR_THICKNESS,
    DEFAULT_GROUND_MARGIN,
    DEFAULT_INTERIOR_THICKNESS,
    DEFAULT_OPENING_HEIGHT,
    DEFAULT_RAILING_HEIGHT,
    DEFAULT_RAILING_THICKNESS,
    DEFAULT_SILL,
    DEFAULT_SLAB_THICKNESS,
    ExtraWall,
    LabelPlace,
    Level,
    Location,
    Opening,
    OpeningType,
    Plan,
    Point2,
    Point3,
    Room,
    Sensor,
    WallSettings,
)


def _point2(values: list[float]) -> Point2:
    return float(values[0]), float(values[1])


def _point3(values: list[float]) -> Point3:
    return float(values[0]), float(values[1]), float(values[2])


def build_plan(data: dict[str, Any], source: SourceMap, sha256: str) -> Plan:
    builder = _Builder(data, source)
    levels = builder.levels()
    rooms = builder.rooms()
    settings, extra_walls = builder.walls()
    openings = builder.openings(rooms, extra_walls)
    sensors = builder.sensors(openings)
    labels = builder.labels(rooms)
    if builder.problems:
        raise PlanError(builder.problems)
    location = data["location"]
    context = data.get("context", {})
    return Plan(
        name=data["name"],
        location=Location(
            latitude=float(location["latitude"]),
            longitude=float(location["longitude"]),
            elevation=float(location["elevation"]) if "elevation" in location else None,
        ),
        north_angle=float(data.get("north_angle", 0.0)),
        storeys_below=int(context.get("storeys_below", 0)),
        ground_margin=float(context.get("ground_margin", DEFAULT_GROUND_MARGIN)),
        walls=settings,
        levels=levels,
        rooms=rooms,
        extra_walls=extra_walls,
        openings=openings,
        sensors=sensors,
        labels=labels,
        source=source,
        sha256=sha256,
    )


class _Builder:
    """Turns schema-checked plan data into dataclasses, collecting reference problems."""

    def __init__(self, data: dict[str, Any], source: SourceMap) -> None:
        self.data = data
        self.source = source
        self.problems: list[Problem] = []
        self.level_ids: list[str] = []

    def problem(self, path: JsonPath, message: str) -> None:
        self.problems.append(self.source.problem(path, message))

    def levels(self) -> tuple[Level, ...]:
        levels = tuple(
            Level(
                id=entry["id"],
                name=entry.get("name", entry["id"]),
                elevation=float(entry["elevation"]),
                height=float(entry["height"]),
                slab_thickness=float(entry.get("slab_thickness", DEFAULT_SLAB_THICKNESS)),
            )
            for entry in self.data["levels"]
        )
        self.level_ids = [level.id for level in levels]
        _unique(self.level_ids, "levels", "level", self.source, self.problems)
        return levels

    def level_of(self, entry: dict[str, Any], path: JsonPath) -> str:
        if "level" in entry:
            if entry["level"] not in self.level_ids:
                self.problem(
                    (*path, "level"),
                    f"unknown level '{entry['level']}'; levels are: {', '.join(self.level_ids)}",
                )
            return str(entry["level"])
        if len(self.level_ids) > 1:
            self.problem(path, "the plan has several levels; say which with 'level: <id>'")
        return self.level_ids[0]

    def rooms(self) -> tuple[Room, ...]:
        rooms: list[Room] = []
        for index, entry in enumerate(self.data["rooms"]):
            points = [_point2(p) for p in entry["polygon"]]
            if len(points) > 3 and points[0] == points[-1]:
                points = points[:-1]
            rooms.append(
                Room(
                    id=entry["id"],
                    name=entry["name"],
                    level=self.level_of(entry, ("rooms", index)),
                    polygon=tuple(points),
                    group=entry.get("group"),
                    ha_area=entry.get("area"),
                    outdoor=bool(entry.get("outdoor", False)),
                    index=index,
                )
            )
        _unique([r.id for r in rooms], "rooms", "room", self.source, self.problems)
        return tuple(rooms)

    def walls(self) -> tuple[WallSettings, tuple[ExtraWall, ...]]:
        walls = self.data.get("walls", {})
        settings = WallSettings(
            interior_thickness=float(walls.get("interior_thickness", DEFAULT_INTERIOR_THICKNESS)),
            exterior_thickness=float(walls.get("exterior_thickness", DEFAULT_EXTERIOR_THICKNESS)),
            railing_thickness=float(walls.get("railing_thickness", DEFAULT_RAILING_THICKNESS)),
            railing_height=float(walls.get("railing_height", DEFAULT_RAILING_HEIGHT)),
        )
        extra = tuple(
            ExtraWall(
                id=entry["id"],
                level=self.level_of(entry, ("walls", "extra", index)),
                start=_point2(entry["from"]),
                end=_point2(entry["to"]),
                thickness=float(entry.get("thickness", settings.interior_thickness)),
                height=float(entry["height"]) if "height" in entry else None,
                index=index,
            )
            for index, entry in enumerate(walls.get("extra", []))
        )
        _unique([w.id for w in extra], ("walls", "extra"), "wall", self.source, self.problems)
        return settings, extra

    def openings(
        self, rooms: tuple[Room, ...], extra_walls: tuple[ExtraWall, ...]
    ) -> tuple[Opening, ...]:
        room_ids = {room.id for room in rooms}
        wall_ids = {wall.id for wall in extra_walls}
        openings: list[Opening] = []
        for index, entry in enumerate(self.data.get("openings", [])):
            path: JsonPath = ("openings", index, "wall")
            ref = entry["wall"]
            kind: OpeningType = entry["type"]
            room_ref, edge_ref, wall_ref = ref.get("room"), ref.get("edge"), ref.get("wall")
            prefix = f"opening '{entry['id']}'"
            if wall_ref is not None and (room_ref is not None or edge_ref is not None):
                self.problem(
                    path,
                    f"{prefix}: give either 'wall: {{room, edge}}' or "
                    "'wall: {wall: <extra wall id>}', not both",
                )
            elif wall_ref is None and (room_ref is None or edge_ref is None):
                self.problem(
                    path,
                    f"{prefix}: say which wall it is on with 'wall: {{room: <room id>, edge: <n>}}'"
                    " (edge n runs from vertex n to n+1)",
                )
            elif room_ref is not None and room_ref not in room_ids:
                self.problem((*path, "room"), f"{prefix}: unknown room '{room_ref}'")
            elif wall_ref is not None and wall_ref not in wall_ids:
                self.problem((*path, "wall"), f"{prefix}: unknown extra wall '{wall_ref}'")
            leaf_keys = [key for key in ("leaf", "hinge", "opens_into") if key in entry]
            if kind != "door" and leaf_keys:
                self.problem(
                    ("openings", index, leaf_keys[0]),
                    f"{prefix}: only doors have a leaf; remove '{leaf_keys[0]}'",
                )
            u_value = self.u_value(entry, index, prefix)
            openings.append(
                Opening(
                    id=entry["id"],
                    type=kind,
                    room=room_ref,
                    edge=edge_ref,
                    wall=wall_ref,
                    offset=float(entry["offset"]),
                    width=float(entry["width"]),
                    height=float(entry.get("height", DEFAULT_OPENING_HEIGHT[kind])),
                    sill=float(entry.get("sill", DEFAULT_SILL[kind])),
                    index=index,
                    leaf=kind == "door" and entry.get("leaf", "open") == "open",
                    hinge=str(entry.get("hinge", "start")),
                    opens_into=entry.get("opens_into", room_ref),
                    u_value=u_value,
                )
            )
        _unique([o.id for o in openings], "openings", "opening", self.source, self.problems)
        return tuple(openings)

    def u_value(self, entry: dict[str, Any], index: int, prefix: str) -> float | None:
        """The opening's ``u_value`` (W/m²K) if it has one it may have (the schema checked it)."""
        if "u_value" not in entry:
            return None
        path: JsonPath = ("openings", index, "u_value")
        value = float(entry["u_value"])
        if entry["type"] == "passage":
            self.problem(
                path,
                f"{prefix}: a passage has no glass or door to close, so no 'u_value'; remove it "
                "(or make the opening a window or door)",
            )
            return None
        return value

    def sensors(self, openings: tuple[Opening, ...]) -> tuple[Sensor, ...]:
        opening_ids = {opening.id for opening in openings}
        sensors: list[Sensor] = []
        for index, entry in enumerate(self.data.get("sensors", [])):
            path: JsonPath = ("sensors", index)
            opening_ref = entry.get("opening")
            prefix = f"sensor '{entry['id']}'"
            if opening_ref is not None and opening_ref not in opening_ids:
                self.problem((*path, "opening"), f"{prefix}: unknown opening '{opening_ref}'")
            if opening_ref is not None and "contact" not in entry["quantities"]:
                self.problem(
                    (*path, "opening"),
                    f"{prefix}: 'opening' is for contact sensors; add 'contact' to its "
                    "quantities or remove 'opening'",
                )
            sensors.append(
                Sensor(
                    id=entry["id"],
                    name=entry["name"],
                    level=self.level_of(entry, path),
                    position=_point3(entry["position"]),
                    quantities=tuple(entry["quantities"]),
                    outdoor=bool(entry.get("outdoor", False)),
                    opening=opening_ref,
                    index=index,
                )
            )
        _unique([s.id for s in sensors], "sensors", "sensor", self.source, self.problems)
        return tuple(sensors)

    def labels(self, rooms: tuple[Room, ...]) -> tuple[LabelPlace, ...]:
        room_ids = {room.id for room in rooms}
        labels: list[LabelPlace] = []
        for index, entry in enumerate(self.data.get("labels", [])):
            path: JsonPath = ("labels", index)
            if entry["room"] not in room_ids:
                self.problem((*path, "room"), f"label: unknown room '{entry['room']}'")
            direction = _point3(entry["direction"])
            up = _point3(entry["up"])
            lengths = math.hypot(*direction) * math.hypot(*up)
            if lengths < 1e-12:
                self.problem(path, "label: 'direction' and 'up' must not be zero")
            elif abs(sum(a * b for a, b in zip(direction, up, strict=True))) > 0.01 * lengths:
                self.problem(path, "label: 'direction' and 'up' must be at right angles")
            labels.append(
                LabelPlace(
                    room=entry["room"],
                    origin=_point3(entry["origin"]),
                    direction=direction,
                    up=up,
                    max_length=float(entry["max_length"]),
                    height=float(entry.get("height", 0.35)),
                    index=index,
                )
            )
        return tuple(labels)


def _unique(
    ids: list[str],
    section: str | JsonPath,
    kind: str,
    source: SourceMap,
    problems: list[Problem],
) -> None:
    base: JsonPath = (section,) if isinstance(section, str) else section
    seen: set[str] = set()
    for index, ident in enumerate(ids):
        if ident in seen:
            problems.append(
                source.problem(
                    (*base, index, "id"), f"{kind} id '{ident}' is used twice; ids must be unique"
                )
            )
        seen.add(ident)
