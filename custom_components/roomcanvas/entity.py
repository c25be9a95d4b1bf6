"""The base of RoomCanvas's entities: coordinator entities of the home's runtime (or of the
simulated sensors), on devices we own; devices and lookups of our own entities."""

from __future__ import annotations

import inspect
from abc import abstractmethod
from collections.abc import Callable, Mapping
from datetime import datetime, timedelta
from typing import Any, Final

from homeassistant.core import HomeAssistant, callback
from homeassistant.helpers import device_registry as dr
from homeassistant.helpers import entity_registry as er
from homeassistant.helpers.device_registry import DeviceInfo
from homeassistant.helpers.entity import EntityDescription
from homeassistant.helpers.update_coordinator import CoordinatorEntity
from homeassistant.util import dt as dt_util

from . import ids
from .bundle_model import Room, Sensor
from .const import DOMAIN
from .data import RoomCanvasConfigEntry
from .runtime import HomeRuntime
from .simulation.sensors import SimulatedHome

#: Home Assistant 2026.10+ links a device to its parent by the parent's device id
#: (``via_device_id``; ``via_device``, by identifier, is deprecated); 2025.4 knows only
#: ``via_device``.
VIA_DEVICE_ID: Final = (
    "via_device_id" in inspect.signature(dr.DeviceRegistry.async_get_or_create).parameters
)
#: DeviceInfo is a TypedDict up to 2026.11 and a dataclass from 2026.12; both take keywords.
_device_info: Callable[..., DeviceInfo] = DeviceInfo


def home_key(entry: RoomCanvasConfigEntry) -> str:
    """Return the stable key of an entry's home (its unique id)."""
    return ids.home_key(entry.unique_id, entry.entry_id)


def our_entity_id(hass: HomeAssistant, platform: str, unique_id: str) -> str | None:
    """Return the entity id of one of RoomCanvas's entities by its unique id (None: none)."""
    return er.async_get(hass).async_get_entity_id(platform, DOMAIN, unique_id)


def room_entity_ids(
    hass: HomeAssistant, entry: RoomCanvasConfigEntry, keys: tuple[tuple[str, str], ...]
) -> dict[str, dict[str, str]]:
    """Return, per room id, the entity id of each ``(platform, key)`` that exists."""
    home = home_key(entry)
    found: dict[str, dict[str, str]] = {}
    for room_id in entry.runtime_data.home.room_ids:
        for platform, key in keys:
            entity_id = our_entity_id(hass, platform, ids.room_unique_id(home, room_id, key))
            if entity_id is not None:
                found.setdefault(room_id, {})[key] = entity_id
    return found


def outside_entity_id(
    hass: HomeAssistant, entry: RoomCanvasConfigEntry, quantity: str
) -> str | None:
    """Return the entity id of the home's outside value of ``quantity``."""
    return our_entity_id(hass, "sensor", ids.outside_unique_id(home_key(entry), quantity))


def home_device_fields(entry: RoomCanvasConfigEntry) -> dict[str, Any]:
    """Return the fields of the home's device, as keywords for the device registry."""
    return {
        "identifiers": {(DOMAIN, ids.home_device_id(home_key(entry)))},
        "name": entry.title,
        "manufacturer": "RoomCanvas",
        "model": "Home",
    }


def _via_home(entry: RoomCanvasConfigEntry) -> dict[str, Any]:
    """Return the device info fields that attach a device to the home's device."""
    if VIA_DEVICE_ID:
        return {"via_device_id": entry.runtime_data.home_device_id}
    return {"via_device": (DOMAIN, ids.home_device_id(home_key(entry)))}


def room_device(entry: RoomCanvasConfigEntry, room: Room) -> DeviceInfo:
    """Return the device of one room (RoomCanvas's own, in the room's area)."""
    return _device_info(
        identifiers={(DOMAIN, ids.room_device_id(home_key(entry), room.id))},
        name=room.name,
        manufacturer="RoomCanvas",
        model="Room",
        suggested_area=room.area_name,
        **_via_home(entry),
    )


def home_device(entry: RoomCanvasConfigEntry) -> DeviceInfo:
    """Return the device of the home as a whole."""
    return _device_info(**home_device_fields(entry))


def simulation_device(entry: RoomCanvasConfigEntry) -> DeviceInfo:
    """Return the device holding the example home's simulated sensors."""
    return _device_info(
        identifiers={(DOMAIN, ids.simulation_device_id(home_key(entry)))},
        name="Simulated sensors",
        manufacturer="RoomCanvas",
        model="Thermal model",
        **_via_home(entry),
    )


class SimulatedEntity(CoordinatorEntity[SimulatedHome]):
    """A simulated reading of the example home, pushed by the thermal model once a minute."""

    _attr_has_entity_name = True

    def __init__(
        self,
        entry: RoomCanvasConfigEntry,
        simulation: SimulatedHome,
        sensor: Sensor,
        description: EntityDescription,
    ) -> None:
        """One quantity (``description.key``) of one bundle sensor."""
        super().__init__(simulation)
        self.entity_description = description
        self.sensor = sensor
        self.quantity = description.key
        self._attr_unique_id = ids.simulated_unique_id(home_key(entry), sensor.id, self.quantity)
        self._attr_translation_placeholders = {"sensor": sensor.name}
        self._attr_device_info = simulation_device(entry)

    @property
    def simulation(self) -> SimulatedHome:
        """The thermal model's coordinator."""
        return self.coordinator

    @property
    def reading(self) -> float | bool | None:
        """The model's current reading of the entity's quantity (None: not warmed up yet)."""
        return self.simulation.value(self.sensor, self.quantity)


def simulated_entities[E: SimulatedEntity](
    entry: RoomCanvasConfigEntry,
    descriptions: Mapping[str, EntityDescription],
    entity: Callable[[RoomCanvasConfigEntry, SimulatedHome, Sensor, EntityDescription], E],
) -> list[E]:
    """The simulated entities of an entry that has a simulation: one per sensor and described
    quantity."""
    simulation = entry.runtime_data.simulation
    if simulation is None:
        return []
    return [
        entity(entry, simulation, sensor, descriptions[quantity])
        for sensor in entry.runtime_data.runtime.home.sensors
        for quantity in sensor.quantities
        if quantity in descriptions
    ]


#: An entity whose state and attributes did not change is still written this often while its
#: home recomputes, so that its ``last_reported`` (by which a restored value's age is judged
#: after a restart) stays current.
REWRITE_UNCHANGED: Final = timedelta(minutes=1)


class RoomCanvasEntity(CoordinatorEntity[HomeRuntime]):
    """An entity whose value the runtime pushes; never polled.

    Available when the runtime has a value for it (a push coordinator never fails an update).
    A recomputation writes the entity only when its state or attributes changed (or at most
    once per ``REWRITE_UNCHANGED`` when they did not).
    """

    _attr_has_entity_name = True

    def __init__(
        self, runtime: HomeRuntime, unique_id: str, description: EntityDescription
    ) -> None:
        """An entity of the home that ``runtime`` computes, with its unique id (``ids``)."""
        super().__init__(runtime)
        self.entity_description = description
        self._attr_unique_id = unique_id
        self._written: tuple[Any, ...] | None = None
        self._written_at: datetime | None = None

    @property
    def runtime(self) -> HomeRuntime:
        """The home's runtime (the coordinator)."""
        return self.coordinator

    @property
    def available(self) -> bool:
        """Whether the runtime has a value for the entity."""
        return self._attr_available

    async def async_added_to_hass(self) -> None:
        """Follow the runtime's recomputations."""
        await super().async_added_to_hass()
        self._update_from_runtime()

    @callback
    def _handle_coordinator_update(self) -> None:
        self._update_from_runtime()
        written = (self.available, self.state, self.extra_state_attributes)
        now = dt_util.utcnow()
        if (
            written == self._written
            and self._written_at is not None
            and now - self._written_at < REWRITE_UNCHANGED
        ):
            return
        self._written, self._written_at = written, now
        self.async_write_ha_state()

    @abstractmethod
    def _update_from_runtime(self) -> None:
        """Copy the runtime's values into the entity's attributes."""
