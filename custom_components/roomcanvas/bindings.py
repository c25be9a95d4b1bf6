"""Which Home Assistant entity measures what for which sensor of the bundle.

Plain logic without Home Assistant: the config flow gathers candidate entities from the
registries (see ``binding_candidates.py``) and asks this module for suggestions; entries store
the result.

A binding maps a bundle sensor id to one entity per quantity it measures::

    {"living_1": {"temperature": "sensor.living_t", "humidity": "sensor.living_h"}}
"""

from __future__ import annotations

import re
import unicodedata
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass

type Bindings = dict[str, dict[str, str]]


@dataclass(frozen=True, slots=True)
class Candidate:
    """An entity that could be bound: what it measures and where it is."""

    entity_id: str
    quantity: str
    area: str | None = None
    device_name: str | None = None
    platform: str | None = None
    #: IEEE address of a ZigBee (ZHA) device, to find it again after a rename.
    ieee: str | None = None

    @property
    def is_zigbee(self) -> bool:
        """Whether the entity belongs to a ZHA device."""
        return self.platform == "zha"

    @property
    def label(self) -> str:
        """How the binding step shows the entity: device name and area."""
        where = f" ({self.area})" if self.area else ""
        return f"{self.device_name or self.entity_id}{where}"


@dataclass(frozen=True, slots=True)
class SensorSlot:
    """A bundle sensor as the binding step sees it."""

    sensor_id: str
    quantities: tuple[str, ...]
    room_name: str | None = None
    area_hint: str | None = None
    outdoor: bool = False
    #: The sensor's name in the plan (its id when it has none).
    name: str | None = None

    @property
    def title(self) -> str:
        """How the binding step names the sensor: its name and its room's ("Dining bay ·
        Living room"), the name alone where the two are the same."""
        name = self.name or self.sensor_id
        where = self.room_name or ("outside" if self.outdoor else None)
        if where is None or normalize_area(where) == normalize_area(name):
            return name
        return f"{name} · {where}"


def normalize_area(name: str | None) -> str:
    """Return an area or room name reduced for matching ("Living-Room " -> "living room")."""
    if not name:
        return ""
    text = unicodedata.normalize("NFKD", name).encode("ascii", "ignore").decode()
    return re.sub(r"[^a-z0-9]+", " ", text.lower()).strip()


def order_candidates(candidates: Iterable[Candidate]) -> list[Candidate]:
    """Order candidates for a selector: ZigBee devices first, then by area and name."""
    return sorted(
        candidates,
        key=lambda c: (not c.is_zigbee, normalize_area(c.area), c.label.lower(), c.entity_id),
    )


def suggest_bindings(slots: Sequence[SensorSlot], candidates: Iterable[Candidate]) -> Bindings:
    """Suggest an entity per sensor and quantity where an entity's area matches the room.

    A room matches an area when the room's HA area hint, or else its name, equals the area's
    name after :func:`normalize_area`. Each entity is suggested at most once; several sensors in
    one room take that room's entities in order, ZigBee devices first. Entities of one device stay
    together: a sensor that got a device's temperature also gets that device's humidity.
    """
    pool = order_candidates(candidates)
    used: set[str] = set()
    suggestions: Bindings = {}
    for slot in slots:
        wanted = {normalize_area(slot.area_hint), normalize_area(slot.room_name)} - {""}
        if not wanted:
            continue
        chosen: dict[str, str] = {}
        device: str | None = None
        for quantity in slot.quantities:
            matches = [
                c
                for c in pool
                if c.quantity == quantity
                and c.entity_id not in used
                and normalize_area(c.area) in wanted
            ]
            if device is not None:
                # Prefer the device already chosen for this sensor's other quantities.
                matches.sort(key=lambda c: c.device_name != device)
            if matches:
                pick = matches[0]
                chosen[quantity] = pick.entity_id
                used.add(pick.entity_id)
                device = device or pick.device_name
        if chosen:
            suggestions[slot.sensor_id] = chosen
    return suggestions


def bound_entities(bindings: Mapping[str, Mapping[str, str]]) -> set[str]:
    """Return every entity id a set of bindings uses."""
    return {entity_id for per_quantity in bindings.values() for entity_id in per_quantity.values()}


def keep_known_sensors(
    bindings: Mapping[str, Mapping[str, str]], sensor_ids: Iterable[str]
) -> Bindings:
    """Return the bindings of sensors that still exist (for a rebuilt bundle)."""
    known = set(sensor_ids)
    return {sid: dict(per) for sid, per in bindings.items() if sid in known}


def rename_entity(
    bindings: Mapping[str, Mapping[str, str]], old_entity_id: str, new_entity_id: str
) -> Bindings:
    """Return bindings with an entity id replaced everywhere (after a rename in HA)."""
    return {
        sid: {q: new_entity_id if e == old_entity_id else e for q, e in per.items()}
        for sid, per in bindings.items()
    }
