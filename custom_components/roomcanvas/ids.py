"""Every unique id and device identifier of RoomCanvas, built and parsed in one place.

Plain logic without Home Assistant, so tests and the end-to-end suite read ids the same way.

A home's key is its entry's unique id (``example`` or ``custom:<bundle folder>``; the entry id
when an entry has none). The ids built on it:

- room entities ``<home>:<room id>:<quantity>`` and ``<home>:<room id>:window``;
- the outside values ``<home>:outside:<quantity>``;
- the example home's simulated readings ``<home>:simulated:<sensor id>:<quantity>``;
- devices: the home ``<home>``, a room ``<home>:<room id>``, the simulated sensors
  ``<home>:simulated``.

A home key may itself hold ``:``, so ids are parsed from the right.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Final, Literal

SEPARATOR: Final = ":"
#: The entry unique id (and home key) of the built-in example home.
EXAMPLE_HOME: Final = "example"
#: The prefix of the entry unique id of a home from a bundle folder.
CUSTOM_HOME: Final = "custom"
#: The "room" part of the outside values' unique ids.
OUTSIDE: Final = "outside"
#: The part that marks the simulated sensors' unique ids and their device.
SIMULATED: Final = "simulated"
#: The key of a room's "window open" entity.
WINDOW: Final = "window"

type EntityKind = Literal["room", "outside", "simulated"]


def entry_unique_id(home: str, bundle_path: str | None) -> str:
    """Return the unique id of a config entry: one entry per bundle."""
    if home == EXAMPLE_HOME:
        return EXAMPLE_HOME
    folder = Path((bundle_path or "").strip()).as_posix().strip("/")
    return f"{CUSTOM_HOME}{SEPARATOR}{folder}"


def home_key(entry_unique_id: str | None, entry_id: str) -> str:
    """Return the stable key of an entry's home: its unique id, else its entry id."""
    return entry_unique_id or entry_id


def _join(*parts: str) -> str:
    return SEPARATOR.join(parts)


def room_unique_id(home: str, room_id: str, key: str) -> str:
    """Return the unique id of a room entity; ``key`` is a quantity or ``window``."""
    return _join(home, room_id, key)


def outside_unique_id(home: str, quantity: str) -> str:
    """Return the unique id of the home's outside value of ``quantity``."""
    return _join(home, OUTSIDE, quantity)


def simulated_unique_id(home: str, sensor_id: str, quantity: str) -> str:
    """Return the unique id of one simulated reading of the example home."""
    return _join(home, SIMULATED, sensor_id, quantity)


def home_device_id(home: str) -> str:
    """Return the identifier of the home's device."""
    return home


def room_device_id(home: str, room_id: str) -> str:
    """Return the identifier of a room's device."""
    return _join(home, room_id)


def simulation_device_id(home: str) -> str:
    """Return the identifier of the device holding the simulated sensors."""
    return _join(home, SIMULATED)


@dataclass(frozen=True, slots=True)
class EntityId:
    """A parsed entity unique id: what kind of entity, of what, showing which key."""

    kind: EntityKind
    #: The room id (``room``), the sensor id (``simulated``) or ``outside``.
    subject: str
    #: The quantity, or ``window`` for a room's window entity.
    key: str


def parse_unique_id(unique_id: str) -> EntityId | None:
    """Read a RoomCanvas entity unique id (as built above); None when it is none of ours."""
    parts = unique_id.split(SEPARATOR)
    if len(parts) >= 4 and parts[-3] == SIMULATED:
        return EntityId("simulated", parts[-2], parts[-1])
    if len(parts) >= 3 and parts[-2] == OUTSIDE:
        return EntityId("outside", OUTSIDE, parts[-1])
    if len(parts) >= 3 and all(parts[-2:]):
        return EntityId("room", parts[-2], parts[-1])
    return None
