"""The base of RoomCanvas's entities: pushed by the home's runtime, on devices we own."""

from __future__ import annotations

from abc import abstractmethod
from typing import Any

from homeassistant.helpers.device_registry import DeviceInfo
from homeassistant.helpers.entity import Entity

from .const import DOMAIN
from .data import RoomCanvasConfigEntry
from .runtime import HomeRuntime
from .simulated import SimulatedHome


def home_key(entry: RoomCanvasConfigEntry) -> str:
    """Return the stable key of an entry's home (its unique id)."""
    return entry.unique_id or entry.entry_id


def room_device(entry: RoomCanvasConfigEntry, room: dict[str, object]) -> DeviceInfo:
    """Return the device of one room (RoomCanvas's own, in the room's area)."""
    return DeviceInfo(
        identifiers={(DOMAIN, f"{home_key(entry)}:{room['id']}")},
        name=str(room["name"]),
        manufacturer="RoomCanvas",
        model="Room",
        suggested_area=str(room.get("ha_area") or room["name"]),
        via_device=(DOMAIN, home_key(entry)),
    )


def home_device(entry: RoomCanvasConfigEntry) -> DeviceInfo:
    """Return the device of the home as a whole."""
    return DeviceInfo(
        identifiers={(DOMAIN, home_key(entry))},
        name=entry.title,
        manufacturer="RoomCanvas",
        model="Home",
    )


def simulation_device(entry: RoomCanvasConfigEntry) -> DeviceInfo:
    """Return the device holding the example home's simulated sensors."""
    return DeviceInfo(
        identifiers={(DOMAIN, f"{home_key(entry)}:simulated")},
        name="Simulated sensors",
        manufacturer="RoomCanvas",
        model="Thermal model",
        via_device=(DOMAIN, home_key(entry)),
    )


def simulated_unique_id(entry: RoomCanvasConfigEntry, sensor_id: str, quantity: str) -> str:
    """Return the unique id of one simulated reading."""
    return f"{home_key(entry)}:simulated:{sensor_id}:{quantity}"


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
        self._attr_unique_id = simulated_unique_id(entry, sensor["sensor"], quantity)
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

    def __init__(self, entry: RoomCanvasConfigEntry, runtime: HomeRuntime, key: str) -> None:
        """``key`` makes the unique id (with the home and, for room entities, the room)."""
        self.runtime = runtime
        self._attr_unique_id = f"{home_key(entry)}:{key}"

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
