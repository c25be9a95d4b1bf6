"""A room's "window open" sensor, from the contact sensors on its windows."""

from __future__ import annotations

from homeassistant.components.binary_sensor import (
    BinarySensorDeviceClass,
    BinarySensorEntity,
    BinarySensorEntityDescription,
)
from homeassistant.core import HomeAssistant
from homeassistant.helpers.entity_platform import AddConfigEntryEntitiesCallback

from . import ids
from .bundle_model import Room
from .data import RoomCanvasConfigEntry
from .entity import RoomCanvasEntity, SimulatedEntity, home_key, room_device, simulated_entities
from .runtime import HomeRuntime

PARALLEL_UPDATES = 0

#: A room's "window open": on while any of its watched windows is open.
ROOM_WINDOW = BinarySensorEntityDescription(
    key=ids.WINDOW, translation_key="window", device_class=BinarySensorDeviceClass.WINDOW
)
#: A simulated window contact of the example home.
SIMULATED_CONTACT = BinarySensorEntityDescription(
    key="contact",
    translation_key="simulated_contact",
    device_class=BinarySensorDeviceClass.WINDOW,
)


async def async_setup_entry(
    hass: HomeAssistant,
    entry: RoomCanvasConfigEntry,
    async_add_entities: AddConfigEntryEntitiesCallback,
) -> None:
    """Add a window sensor for every room with window contacts."""
    runtime = entry.runtime_data.runtime
    entities: list[BinarySensorEntity] = [
        RoomWindowSensor(entry, runtime, room)
        for room in runtime.home.rooms
        if room.id in runtime.window_rooms
    ]
    entities.extend(simulated_entities(entry, {"contact": SIMULATED_CONTACT}, SimulatedContact))
    async_add_entities(entities)


class SimulatedContact(SimulatedEntity, BinarySensorEntity):
    """A simulated window contact of the example home: on while the window is open."""

    @property
    def is_on(self) -> bool | None:
        """Whether the model has the window open."""
        return None if (value := self.reading) is None else bool(value)


class RoomWindowSensor(RoomCanvasEntity, BinarySensorEntity):
    """On while any watched window of the room is open."""

    def __init__(self, entry: RoomCanvasConfigEntry, runtime: HomeRuntime, room: Room) -> None:
        """One room."""
        unique_id = ids.room_unique_id(home_key(entry), room.id, ids.WINDOW)
        super().__init__(runtime, unique_id, ROOM_WINDOW)
        self.room_id = room.id
        self._attr_device_info = room_device(entry, room)

    def _update_from_runtime(self) -> None:
        is_open = self.runtime.snapshot.windows.get(self.room_id)
        self._attr_is_on = is_open
        self._attr_available = is_open is not None
