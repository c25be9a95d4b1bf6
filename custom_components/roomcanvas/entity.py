"""The base of RoomCanvas's entities: pushed by the home's runtime, on devices we own."""

from __future__ import annotations

import inspect
from abc import abstractmethod
from collections.abc import Callable
from typing import Any, Final

from homeassistant.core import HomeAssistant
from homeassistant.helpers import device_registry as dr
from homeassistant.helpers import entity_registry as er
from homeassistant.helpers.device_registry import DeviceInfo
from homeassistant.helpers.entity import Entity

from . import ids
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
    for room in entry.runtime_data.bundle.rooms:
        for platform, key in keys:
            entity_id = our_entity_id(hass, platform, ids.room_unique_id(home, room["id"], key))
            if entity_id is not None:
                found.setdefault(room["id"], {})[key] = entity_id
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


def room_device(entry: RoomCanvasConfigEntry, room: dict[str, object]) -> DeviceInfo:
    """Return the device of one room (RoomCanvas's own, in the room's area)."""
    return _device_info(
        identifiers={(DOMAIN, ids.room_device_id(home_key(entry), str(room["id"])))},
        name=str(room["name"]),
        manufacturer="RoomCanvas",
        model="Room",
        suggested_area=str(room.get("ha_area") or room["name"]),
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


class SimulatedEntity(Entity):
    """A simulated reading of the example home, pushed by the thermal model once a minute."""

    _attr_has_entity_name = True
    _attr_should_poll = False

    def __init__(
        self,
        entry: RoomCanvasConfigEntry,
        simulation: SimulatedHome,
        sensor: dict[str, Any],
        quantity: str,
    ) -> None:
        """One quantity of one bundle sensor."""
        self.simulation = simulation
        self.sensor = sensor
        self.quantity = quantity
        self._attr_unique_id = ids.simulated_unique_id(home_key(entry), sensor["sensor"], quantity)
        self._attr_translation_key = f"simulated_{quantity}"
        self._attr_translation_placeholders = {"sensor": str(sensor["name"])}
        self._attr_device_info = simulation_device(entry)

    async def async_added_to_hass(self) -> None:
        """Follow the model's steps."""
        await super().async_added_to_hass()
        self.async_on_remove(self.simulation.async_add_listener(self.async_write_ha_state))


class RoomCanvasEntity(Entity):
    """An entity whose value the runtime pushes; never polled."""

    _attr_has_entity_name = True
    _attr_should_poll = False

    def __init__(self, runtime: HomeRuntime, unique_id: str) -> None:
        """An entity of the home that ``runtime`` computes, with its unique id (``ids``)."""
        self.runtime = runtime
        self._attr_unique_id = unique_id

    async def async_added_to_hass(self) -> None:
        """Follow the runtime's recomputations."""
        await super().async_added_to_hass()
        self.async_on_remove(self.runtime.async_add_listener(self._handle_update))
        self._update_from_runtime()

    def _handle_update(self) -> None:
        self._update_from_runtime()
        self.async_write_ha_state()

    @abstractmethod
    def _update_from_runtime(self) -> None:
        """Copy the runtime's values into the entity's attributes."""
