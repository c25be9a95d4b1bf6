"""A checked bundle's home as typed, frozen values: levels, rooms, openings, sensors, location.

Plain logic without Home Assistant. ``parse_home`` reads a ``bundle.json`` document that
``bundle.load_bundle`` has validated (every required field is there, with its type), once per
set-up or flow; everything downstream of it works on these values instead of the JSON's dicts.
Fields are those of docs/bundle-format.md; lengths in metres, positions ``(x, y, z)`` in the
plan's frame.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any


@dataclass(frozen=True, slots=True)
class Level:
    """A storey: its floor's elevation and its height, in metres."""

    id: str
    elevation: float
    height: float


@dataclass(frozen=True, slots=True)
class Room:
    """A room of the plan (``outdoor``: a space outside, such as a balcony)."""

    id: str
    name: str
    level: str
    outdoor: bool
    area_m2: float
    volume_m3: float
    #: The outline on its level, ``(x, y)`` corners in metres.
    polygon: tuple[tuple[float, float], ...]
    group: str | None = None
    #: The Home Assistant area the room's device goes into (its name when not given).
    ha_area: str | None = None

    @property
    def area_name(self) -> str:
        """The area suggested for the room's device."""
        return self.ha_area or self.name


@dataclass(frozen=True, slots=True)
class Opening:
    """A door, window or passage between two rooms (``None``: outside)."""

    id: str
    type: str
    rooms: tuple[str | None, str | None]
    #: Thermal transmittance in W/(m²·K), for windows and doors that give one.
    u_value: float | None = None


@dataclass(frozen=True, slots=True)
class Sensor:
    """A sensor of the plan: what it measures and where it is."""

    id: str
    name: str
    quantities: tuple[str, ...]
    outdoor: bool
    position: tuple[float, float, float]
    room: str | None = None
    #: The opening a contact sensor watches.
    opening: str | None = None
    level: str | None = None


@dataclass(frozen=True, slots=True)
class Location:
    """Where the home is, in degrees."""

    latitude: float
    longitude: float


@dataclass(frozen=True, slots=True)
class Home:
    """A bundle's home, in plan order."""

    name: str
    location: Location
    levels: tuple[Level, ...]
    rooms: tuple[Room, ...]
    openings: tuple[Opening, ...]
    sensors: tuple[Sensor, ...]

    def room(self, room_id: str) -> Room:
        """Return one room; raise KeyError for an unknown id."""
        for room in self.rooms:
            if room.id == room_id:
                return room
        raise KeyError(room_id)

    def sensor(self, sensor_id: str) -> Sensor:
        """Return one sensor; raise KeyError for an unknown id."""
        for sensor in self.sensors:
            if sensor.id == sensor_id:
                return sensor
        raise KeyError(sensor_id)

    @property
    def room_ids(self) -> list[str]:
        """The rooms' ids, in plan order."""
        return [room.id for room in self.rooms]

    @property
    def sensor_ids(self) -> list[str]:
        """The sensors' ids, in plan order."""
        return [sensor.id for sensor in self.sensors]


def _optional_str(value: Any) -> str | None:
    return None if value is None else str(value)


def _floats(values: Sequence[Any]) -> tuple[float, ...]:
    return tuple(float(v) for v in values)


def parse_room(room: Mapping[str, Any]) -> Room:
    """Read one validated room entry."""
    return Room(
        id=str(room["id"]),
        name=str(room["name"]),
        level=str(room["level"]),
        outdoor=bool(room["outdoor"]),
        area_m2=float(room["area_m2"]),
        volume_m3=float(room["volume_m3"]),
        polygon=tuple((float(x), float(y)) for x, y in room["polygon"]),
        group=_optional_str(room.get("group")),
        ha_area=_optional_str(room.get("ha_area")),
    )


def parse_sensor(sensor: Mapping[str, Any]) -> Sensor:
    """Read one validated sensor entry."""
    x, y, z = _floats(sensor["position"])
    return Sensor(
        id=str(sensor["sensor"]),
        name=str(sensor["name"]),
        quantities=tuple(str(q) for q in sensor["quantities"]),
        outdoor=bool(sensor["outdoor"]),
        position=(x, y, z),
        room=_optional_str(sensor.get("room")),
        opening=_optional_str(sensor.get("opening")),
        level=_optional_str(sensor.get("level")),
    )


def parse_opening(opening: Mapping[str, Any]) -> Opening:
    """Read one validated opening entry."""
    first, second = (_optional_str(r) for r in opening["rooms"])
    u_value = opening.get("u_value")
    return Opening(
        id=str(opening["id"]),
        type=str(opening["type"]),
        rooms=(first, second),
        u_value=None if u_value is None else float(u_value),
    )


def parse_home(document: Mapping[str, Any]) -> Home:
    """Read a validated ``bundle.json`` document (``bundle.load_bundle`` checked it)."""
    location = document["location"]
    return Home(
        name=str(document["name"]),
        location=Location(float(location["latitude"]), float(location["longitude"])),
        levels=tuple(
            Level(str(level["id"]), float(level["elevation"]), float(level["height"]))
            for level in document["levels"]
        ),
        rooms=tuple(parse_room(room) for room in document["rooms"]),
        openings=tuple(parse_opening(opening) for opening in document["openings"]),
        sensors=tuple(parse_sensor(sensor) for sensor in document["sensors"]),
    )
