"""The plan as dataclasses: levels, rooms, walls, openings, sensors, labels, and the format's
defaults and limits.

All lengths are metres. Plan coordinates are 2D (x, y) in the drawing plane; heights (z) are
measured from the floor of the level a thing is on (see docs/coordinates.md).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from shapely.geometry import Polygon
from shapely.geometry.polygon import orient

from ..errors import SourceMap

PLAN_VERSION = 1

#: Largest plan file read (bytes): the example home has 6 kB; a megabyte takes seconds to check.
MAX_PLAN_BYTES = 1_000_000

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
#: Outline vertices this close (metres) to a neighbour's outline are snapped onto it.
SNAP_TOLERANCE = 1e-3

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
