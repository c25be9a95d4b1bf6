"""Room mean temperature and humidity, and the outside values, as sensors with statistics."""

from __future__ import annotations

from datetime import datetime

from homeassistant.components.sensor import (
    RestoreSensor,
    SensorDeviceClass,
    SensorEntity,
    SensorEntityDescription,
    SensorStateClass,
)
from homeassistant.const import PERCENTAGE, UnitOfPressure, UnitOfTemperature
from homeassistant.core import HomeAssistant, callback
from homeassistant.helpers.entity_platform import AddConfigEntryEntitiesCallback
from homeassistant.helpers.event import async_track_point_in_utc_time
from homeassistant.util import dt as dt_util

from . import ids
from .bundle_model import Room
from .data import RoomCanvasConfigEntry
from .entity import (
    RoomCanvasEntity,
    SimulatedEntity,
    home_device,
    home_key,
    room_device,
    simulated_entities,
)
from .runtime import HomeRuntime
from .sources import QUANTITY_HUMIDITY, QUANTITY_PRESSURE, QUANTITY_TEMPERATURE

PARALLEL_UPDATES = 0

QUANTITY_SETTINGS: dict[str, tuple[SensorDeviceClass, str]] = {
    QUANTITY_TEMPERATURE: (SensorDeviceClass.TEMPERATURE, UnitOfTemperature.CELSIUS),
    QUANTITY_HUMIDITY: (SensorDeviceClass.HUMIDITY, PERCENTAGE),
}
SIMULATED_SETTINGS: dict[str, tuple[SensorDeviceClass, str]] = {
    **QUANTITY_SETTINGS,
    QUANTITY_PRESSURE: (SensorDeviceClass.ATMOSPHERIC_PRESSURE, UnitOfPressure.HPA),
}


def _descriptions(
    prefix: str, settings: dict[str, tuple[SensorDeviceClass, str]], precision: int | None
) -> dict[str, SensorEntityDescription]:
    """One description per quantity: ``key`` is the quantity, the name comes from
    ``<prefix>_<quantity>`` in the translations."""
    return {
        quantity: SensorEntityDescription(
            key=quantity,
            translation_key=f"{prefix}_{quantity}",
            device_class=device_class,
            native_unit_of_measurement=unit,
            state_class=SensorStateClass.MEASUREMENT,
            suggested_display_precision=precision,
        )
        for quantity, (device_class, unit) in settings.items()
    }


#: A room's mean temperature or humidity.
ROOM_MEAN_SENSORS: dict[str, SensorEntityDescription] = _descriptions("mean", QUANTITY_SETTINGS, 1)
#: The outside temperature or humidity.
OUTSIDE_SENSORS: dict[str, SensorEntityDescription] = _descriptions("outside", QUANTITY_SETTINGS, 1)
#: The example home's simulated readings.
SIMULATED_SENSORS: dict[str, SensorEntityDescription] = _descriptions(
    "simulated", SIMULATED_SETTINGS, None
)


def measured_quantities(runtime: HomeRuntime) -> list[str]:
    """Return the quantities of QUANTITY_SETTINGS that some bundle sensor measures."""
    measured = {q for sensor in runtime.home.sensors for q in sensor.quantities}
    return [q for q in QUANTITY_SETTINGS if q in measured]


async def async_setup_entry(
    hass: HomeAssistant,
    entry: RoomCanvasConfigEntry,
    async_add_entities: AddConfigEntryEntitiesCallback,
) -> None:
    """Add the room means and the outside values of an entry's home."""
    runtime = entry.runtime_data.runtime
    entities: list[SensorEntity] = []
    for quantity in measured_quantities(runtime):
        entities.extend(
            RoomMeanSensor(entry, runtime, room, quantity) for room in runtime.home.rooms
        )
        entities.append(OutsideSensor(entry, runtime, quantity))
    entities.extend(simulated_entities(entry, SIMULATED_SENSORS, SimulatedSensor))
    async_add_entities(entities)


class SimulatedSensor(SimulatedEntity, SensorEntity):
    """A simulated temperature, humidity or pressure reading of the example home."""

    @property
    def native_value(self) -> float | None:
        """The model's current reading."""
        return None if (value := self.reading) is None else float(value)


class RoomMeanSensor(RoomCanvasEntity, RestoreSensor):
    """A room's mean temperature or humidity over its air."""

    def __init__(
        self,
        entry: RoomCanvasConfigEntry,
        runtime: HomeRuntime,
        room: Room,
        quantity: str,
    ) -> None:
        """One room, one quantity."""
        super().__init__(
            runtime,
            ids.room_unique_id(home_key(entry), room.id, quantity),
            ROOM_MEAN_SENSORS[quantity],
        )
        self.room_id = room.id
        self.quantity = quantity
        self._attr_device_info = room_device(entry, room)
        self._restored: float | None = None
        self._live = False

    async def async_added_to_hass(self) -> None:
        """Restore the last value, shown until a source reports after a restart, or until it
        is older than the staleness limit (then the room is unavailable, as for a live value
        of that age)."""
        last = await self.async_get_last_sensor_data()
        last_state = await self.async_get_last_state()
        if last is not None and last_state is not None:
            value = last.native_value
            reported = getattr(last_state, "last_reported", None) or last_state.last_updated
            stale = self.runtime.stale_after
            if isinstance(value, int | float) and (
                stale is None or dt_util.utcnow() - reported < stale
            ):
                self._restored = float(value)
                if stale is not None:
                    self.async_on_remove(
                        async_track_point_in_utc_time(self.hass, self._expire, reported + stale)
                    )
        await super().async_added_to_hass()

    @callback
    def _expire(self, _now: datetime) -> None:
        """The restored value is as old as the staleness limit: drop it."""
        self._restored = None
        if not self._live:
            self._handle_coordinator_update()

    def _update_from_runtime(self) -> None:
        value = self.runtime.snapshot.rooms.get(self.quantity, {}).get(self.room_id)
        current = None if value is None else value.value
        if current is not None:
            self._live = True
        if current is None and not self._live:
            current = self._restored
        self._attr_native_value = None if current is None else round(current, 2)
        self._attr_available = current is not None
        self._attr_extra_state_attributes = self.runtime.room_attributes(
            self.quantity, self.room_id
        )


class OutsideSensor(RoomCanvasEntity, SensorEntity):
    """The outside temperature or humidity, from the first outdoor source with a value."""

    def __init__(self, entry: RoomCanvasConfigEntry, runtime: HomeRuntime, quantity: str) -> None:
        """One quantity of the outside."""
        super().__init__(
            runtime, ids.outside_unique_id(home_key(entry), quantity), OUTSIDE_SENSORS[quantity]
        )
        self.quantity = quantity
        self._attr_device_info = home_device(entry)

    def _update_from_runtime(self) -> None:
        reading = self.runtime.snapshot.outdoor.get(self.quantity)
        self._attr_native_value = None if reading is None else round(float(reading.value or 0), 2)
        self._attr_available = reading is not None
        self._attr_extra_state_attributes = {
            "source": None if reading is None else reading.entity_id
        }
