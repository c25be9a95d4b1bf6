"""Reading and checking a plan file: YAML, JSON Schema, then the rules of docs/plan-format.md.

All lengths are metres. Plan coordinates are 2D (x, y) in the drawing plane; heights (z) are
measured from the floor of the level a thing is on (see docs/coordinates.md).
"""

from __future__ import annotations

import dataclasses
import difflib
import hashlib
import itertools
import json
import math
import re
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any, Literal

import jsonschema
import shapely
from shapely.geometry import Polygon
from shapely.geometry.polygon import orient

from .errors import JsonPath, PlanError, Problem, SourceMap
from .yamlsource import load_yaml

PLAN_VERSION = 1

# Size guard: the distance volumes of the next step are voxel grids at 0.10 m.
MAX_HORIZONTAL_EXTENT_M = 60.0
MAX_VOXELS = 40_000_000
VOXEL_SIZE_M = 0.10

DEFAULT_INTERIOR_THICKNESS = 0.12
DEFAULT_EXTERIOR_THICKNESS = 0.36
DEFAULT_RAILING_THICKNESS = 0.06
DEFAULT_RAILING_HEIGHT = 1.0
DEFAULT_SLAB_THICKNESS = 0.25
DEFAULT_GROUND_MARGIN = 12.0
DEFAULT_OPENING_HEIGHT = {"door": 2.01, "window": 1.35, "passage": 2.1}
DEFAULT_SILL = {"door": 0.0, "window": 0.9, "passage": 0.0}
#: Thermal transmittance (W/m²K) of an opening to outside without ``u_value``: double glazing,
#: an exterior door. Passages have none (they have no glass or door to close).
DEFAULT_U_VALUE = {"window": 1.1, "door": 1.8}
MIN_ROOM_GAP_M = 0.05

OpeningType = Literal["door", "window", "passage"]
Point2 = tuple[float, float]
Point3 = tuple[float, float, float]


@dataclass(frozen=True)
class Location:
    """Where the home is on Earth (WGS 84 degrees, metres above sea level)."""

    latitude: float
    longitude: float
    elevation: float | None


@dataclass(frozen=True)
class Level:
    """A storey: floor elevation above the ground, floor-to-ceiling height, slab (metres)."""

    id: str
    name: str
    elevation: float
    height: float
    slab_thickness: float


@dataclass(frozen=True)
class Room:
    """A room: its outline along the wall centre lines (plan metres), vertices as written."""

    id: str
    name: str
    level: str
    polygon: tuple[Point2, ...]
    group: str | None
    ha_area: str | None
    outdoor: bool
    index: int
    # The outline snapped onto its neighbours' vertices (see snap_outlines); None until then.
    outline: tuple[Point2, ...] | None = None

    @property
    def shape(self) -> Polygon:
        """The outline as a shapely polygon (plan metres), counter-clockwise."""
        shape = Polygon(self.outline if self.outline is not None else self.polygon)
        return orient(shape, sign=1.0) if shape.is_valid and shape.area > 0 else shape


@dataclass(frozen=True)
class ExtraWall:
    """A wall drawn explicitly, from ``start`` to ``end`` (plan metres), on one level."""

    id: str
    level: str
    start: Point2
    end: Point2
    thickness: float
    height: float | None
    index: int


@dataclass(frozen=True)
class Opening:
    """A door, window or open passage on a wall; lengths in metres along/up the wall."""

    id: str
    type: OpeningType
    room: str | None
    edge: int | None
    wall: str | None
    offset: float
    width: float
    height: float
    sill: float
    index: int
    # Door leaves (doors only): drawn opened by 90 degrees, hinged at the ``hinge`` jamb
    # ("start" is the jamb nearer the edge's start), swung into room ``opens_into``.
    leaf: bool = False
    hinge: str = "start"
    opens_into: str | None = None
    # Thermal transmittance (W/m²K) as the plan gives it (windows and doors only); None = the
    # default of its type (see ``thermal_transmittance``).
    u_value: float | None = None

    @property
    def thermal_transmittance(self) -> float | None:
        """U (W/m²K): the plan's ``u_value`` or the type's default; None for a passage."""
        if self.type == "passage":
            return None
        return self.u_value if self.u_value is not None else DEFAULT_U_VALUE[self.type]


@dataclass(frozen=True)
class Sensor:
    """A sensor at plan (x, y) and z metres above its level's floor."""

    id: str
    name: str
    level: str
    position: Point3
    quantities: tuple[str, ...]
    outdoor: bool
    opening: str | None
    index: int


@dataclass(frozen=True)
class LabelPlace:
    """A label rectangle given in the plan: plan (x, y, z above floor) and plan vectors."""

    room: str
    origin: Point3
    direction: Point3
    up: Point3
    max_length: float
    height: float
    index: int


@dataclass(frozen=True)
class WallSettings:
    """Wall thicknesses (metres) used when walls are derived from room outlines."""

    interior_thickness: float
    exterior_thickness: float
    railing_thickness: float
    railing_height: float


@dataclass(frozen=True)
class Plan:
    """A checked plan, ready for the geometry steps."""

    name: str
    location: Location
    north_angle: float
    storeys_below: int
    ground_margin: float
    walls: WallSettings
    levels: tuple[Level, ...]
    rooms: tuple[Room, ...]
    extra_walls: tuple[ExtraWall, ...]
    openings: tuple[Opening, ...]
    sensors: tuple[Sensor, ...]
    labels: tuple[LabelPlace, ...]
    source: SourceMap
    sha256: str

    def level(self, level_id: str) -> Level:
        """Return the level with id ``level_id``."""
        return next(level for level in self.levels if level.id == level_id)

    def room(self, room_id: str) -> Room:
        """Return the room with id ``room_id``."""
        return next(room for room in self.rooms if room.id == room_id)

    def rooms_on(self, level_id: str) -> list[Room]:
        """Return the rooms of one level, in plan order."""
        return [room for room in self.rooms if room.level == level_id]


def plan_schema() -> dict[str, Any]:
    """Return the JSON Schema of the plan format."""
    text = resources.files(__package__).joinpath("schemas/plan.schema.json").read_text("utf-8")
    schema: dict[str, Any] = json.loads(text)
    return schema


def load_plan(path: Path | str) -> Plan:
    """Read, parse and check a plan file; raise :class:`PlanError` for bad input."""
    path = Path(path)
    name = str(path)
    try:
        raw = path.read_bytes()
    except OSError as exc:
        raise PlanError([Problem(name, 1, 1, f"cannot read the plan: {exc.strerror}")]) from None
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError:
        raise PlanError([Problem(name, 1, 1, "the plan is not UTF-8 text")]) from None
    return parse_plan(text, name, hashlib.sha256(raw).hexdigest())


def parse_plan(text: str, file: str, sha256: str | None = None) -> Plan:
    """Parse and check plan text; ``file`` names it in messages."""
    data, source = load_yaml(text, file)
    if sha256 is None:
        sha256 = hashlib.sha256(text.encode("utf-8")).hexdigest()
    check_schema(data, source)
    plan = _build(data, source, sha256)
    check_geometry(plan)
    return snap_outlines(plan)


SNAP_TOLERANCE = 1e-3


def snap_outlines(plan: Plan) -> Plan:
    """Snap each room outline (plan metres) onto the vertices of the rooms next to it.

    Two rooms drawn along the same line share the edge only if each has the other's vertices on
    it; with coordinates that are not exact in binary (rotated plans, thirds of a metre) a vertex
    can miss the neighbour's edge by a rounding error. Snapping within a millimetre inserts it.
    Edge numbers for openings keep referring to the vertices as written.
    """
    rooms = list(plan.rooms)
    for level in plan.levels:
        on_level = [i for i, room in enumerate(rooms) if room.level == level.id]
        for i in on_level:
            others = [rooms[j].shape.exterior for j in on_level if j != i]
            if not others:
                continue
            snapped = shapely.snap(rooms[i].shape, shapely.union_all(others), SNAP_TOLERANCE)
            snapped = shapely.snap(snapped, shapely.union_all(others), SNAP_TOLERANCE)
            if not isinstance(snapped, Polygon) or not snapped.is_valid:
                continue
            coords = tuple((float(x), float(y)) for x, y in snapped.exterior.coords[:-1])
            if coords != tuple(rooms[i].shape.exterior.coords[:-1]):
                rooms[i] = dataclasses.replace(rooms[i], outline=coords)
    return dataclasses.replace(plan, rooms=tuple(rooms))


# ---------------------------------------------------------------------------------------------
# Schema check with messages people can act on


def _describe(data: Any, path: JsonPath) -> str:
    """Return a short human name for the thing at ``path`` (e.g. "room 'kitchen'")."""
    names = {
        "rooms": "room",
        "levels": "level",
        "openings": "opening",
        "sensors": "sensor",
        "labels": "label",
        "extra": "wall",
    }
    label = ""
    node = data
    for index, part in enumerate(path):
        if isinstance(node, dict) and isinstance(part, str):
            node = node.get(part)
        elif isinstance(node, list) and isinstance(part, int) and part < len(node):
            item = node[part]
            parent = path[index - 1] if index > 0 else ""
            kind = names.get(str(parent), str(parent))
            ident = item.get("id") if isinstance(item, dict) else None
            label = f"{kind} '{ident}'" if isinstance(ident, str) else f"{kind} #{part + 1}"
            node = item
        else:
            break
    return label


def _field(path: JsonPath) -> str:
    parts = [str(p) for p in path if isinstance(p, str)]
    return parts[-1] if parts else "plan"


_UNIT_RE = re.compile(r"^\s*(-?\d+(?:[.,]\d+)?)\s*(mm|cm|m|°|deg)?\s*$")

#: Fields that are not lengths or angles: their unit, for messages.
_FIELD_UNITS = {"u_value": "W/m²K"}
_U_VALUE_RE = re.compile(r"^\s*(-?\d+(?:[.,]\d+)?)\s*(?:W\s*/\s*\(?m[²2]\s*\.?\s*K\)?)?\s*$", re.I)


def _schema_message(error: jsonschema.ValidationError, data: Any) -> tuple[JsonPath, str, bool]:
    """Turn a jsonschema error into (path, message, point-at-key)."""
    path: JsonPath = tuple(error.absolute_path)
    what = _describe(data, path)
    prefix = f"{what}: " if what else ""
    field = _field(path)
    value = error.instance
    validator = str(error.validator)
    schema: Any = error.schema
    expected: Any = error.validator_value
    if validator == "additionalProperties" and isinstance(value, dict):
        allowed = sorted(schema.get("properties", {}))
        patterns = [re.compile(p) for p in schema.get("patternProperties", {})]
        extra = sorted(
            k for k in value if k not in allowed and not any(p.search(k) for p in patterns)
        )
        key = extra[0] if extra else "?"
        close = difflib.get_close_matches(key, allowed, n=1)
        hint = f"did you mean '{close[0]}'?" if close else f"known keys: {', '.join(allowed)}"
        return (*path, key), f"{prefix}unknown key '{key}'; {hint}", True
    if validator == "required" and isinstance(value, dict):
        missing = [k for k in expected if k not in value]
        key = missing[0] if missing else "?"
        return path, f"{prefix}missing field '{key}'; add it", False
    if validator == "type":
        return path, prefix + _type_message(field, value, expected), False
    if validator in _RELATIONS:
        return path, prefix + _range_message(field, value, validator, expected), False
    if validator == "const" and path == ("version",):
        return path, f"unsupported plan version {value!r}; this preprocessor reads version 1", False
    simple = {
        "enum": lambda: (
            f"'{field}' is {value!r}; use one of: " + ", ".join(str(v) for v in expected)
        ),
        "pattern": lambda: (
            f"'{field}' is {value!r}; ids are 1-64 lowercase letters, digits, "
            "'-' or '_' starting with a letter or digit"
        ),
        "minItems": lambda: f"'{field}' needs at least {expected} entries",
        "maxItems": lambda: f"'{field}' takes at most {expected} entries",
        "uniqueItems": lambda: f"'{field}' lists an entry twice",
        "minLength": lambda: f"'{field}' must not be empty",
    }
    if validator in simple:
        return path, prefix + simple[validator](), False
    return path, f"{prefix}'{field}': {error.message}", False


_RELATIONS = {
    "minimum": "at least",
    "maximum": "at most",
    "exclusiveMinimum": "more than",
    "exclusiveMaximum": "less than",
}


def _type_message(field: str, value: Any, expected: Any) -> str:
    unit = _FIELD_UNITS.get(field)
    if unit is not None and expected == "number":
        match = _U_VALUE_RE.match(value) if isinstance(value, str) else None
        if match:
            number = float(match.group(1).replace(",", "."))
            return (
                f"'{field}' must be a plain number in {unit}, not text '{value}'; write {number:g}"
            )
        shown = json.dumps(value, default=str, ensure_ascii=False)
        if len(shown) > 40:
            shown = shown[:37] + "..."
        return f"'{field}' must be a number in {unit}, got {shown}"
    if isinstance(value, str) and expected in ("number", "integer"):
        match = _UNIT_RE.match(value)
        if match:
            number = float(match.group(1).replace(",", "."))
            factor = {"mm": 0.001, "cm": 0.01}.get(match.group(2) or "", 1.0)
            return (
                f"'{field}' must be a plain number in metres (degrees for angles), not text "
                f"'{value}'; write {number * factor:g}"
            )
    shown = json.dumps(value, default=str)
    if len(shown) > 40:
        shown = shown[:37] + "..."
    return f"'{field}' must be {_type_name(expected)}, got {shown}"


def _range_message(field: str, value: Any, validator: str, bound: Any) -> str:
    unit = _FIELD_UNITS.get(field)
    if unit is not None:
        return f"'{field}' is {value!r}, it must be {_RELATIONS[validator]} {bound:g} {unit}"
    hint = ""
    metres = isinstance(value, int | float) and validator.endswith("aximum") and value > 0
    if metres and value / 100 <= bound:
        hint = f"; lengths are metres, so {value:g} cm is {value / 100:g}"
    return f"'{field}' is {value!r}, it must be {_RELATIONS[validator]} {bound:g}{hint}"


def _type_name(expected: Any) -> str:
    return {
        "number": "a number",
        "integer": "a whole number",
        "string": "text",
        "boolean": "true or false",
        "array": "a list",
        "object": "a mapping of keys",
    }.get(str(expected), str(expected))


def check_schema(data: Any, source: SourceMap) -> None:
    """Check ``data`` against the plan schema; raise :class:`PlanError` naming each problem."""
    if isinstance(data, dict) and "version" in data and data["version"] != PLAN_VERSION:
        raise PlanError(
            [
                source.problem(
                    ("version",),
                    f"unsupported plan version {data['version']!r}; this preprocessor reads "
                    "version 1",
                )
            ]
        )
    validator = jsonschema.Draft202012Validator(plan_schema())
    problems: list[Problem] = []
    seen: set[tuple[JsonPath, str]] = set()
    for error in validator.iter_errors(data):
        path, message, key = _schema_message(error, data)
        if (path, message) in seen:
            continue
        seen.add((path, message))
        problems.append(source.problem(path, message, key=key))
    if problems:
        raise PlanError(problems)


# ---------------------------------------------------------------------------------------------
# From checked data to dataclasses


def _point2(values: list[float]) -> Point2:
    return float(values[0]), float(values[1])


def _point3(values: list[float]) -> Point3:
    return float(values[0]), float(values[1]), float(values[2])


def _build(data: dict[str, Any], source: SourceMap, sha256: str) -> Plan:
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
        if not math.isfinite(value):
            self.problem(path, f"{prefix}: 'u_value' must be a number in W/m²K, got {value}")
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


# ---------------------------------------------------------------------------------------------
# Geometric rules that need no walls yet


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


def _overlap_problems(plan: Plan, rooms: list[Room]) -> list[Problem]:
    """Rooms of a level that overlap, or nearly touch without sharing an edge."""
    problems: list[Problem] = []
    for level in plan.levels:
        on_level = [room for room in rooms if room.level == level.id]
        shapes = [room.shape for room in on_level]
        for i, j in itertools.combinations(range(len(on_level)), 2):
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
