"""Reading Home Assistant states as sensor values RoomCanvas can use.

A source state is usable when it is numeric, in a unit of its quantity, plausible and fresh.
Everything else is left out with a reason (``unknown``, ``unavailable``, ``non_numeric``,
``unit``, ``implausible``, ``stale``, ``missing``) that the room entities list in their
attributes and the card shows. Values are converted to the units RoomCanvas computes in: °C, %
and hPa, then the sensor's calibration offset is added; contacts become open (1.0) or closed
(0.0).

Plausible: −60 to 80 °C, 0 to 100 % and 800 to 1100 hPa, checked before the offset. A Zigbee
sensor's "no value" (0x8000) reads −327.68 °C; it is left out rather than skewing every room.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass
from datetime import datetime, timedelta
from typing import Final

from homeassistant.const import (
    ATTR_UNIT_OF_MEASUREMENT,
    PERCENTAGE,
    STATE_OFF,
    STATE_ON,
    STATE_UNAVAILABLE,
    STATE_UNKNOWN,
    UnitOfPressure,
    UnitOfTemperature,
)
from homeassistant.core import State
from homeassistant.exceptions import HomeAssistantError
from homeassistant.util.unit_conversion import PressureConverter, TemperatureConverter

QUANTITY_TEMPERATURE: Final = "temperature"
QUANTITY_HUMIDITY: Final = "humidity"
QUANTITY_PRESSURE: Final = "pressure"
QUANTITY_CONTACT: Final = "contact"
MEASURED_QUANTITIES: Final = (QUANTITY_TEMPERATURE, QUANTITY_HUMIDITY, QUANTITY_PRESSURE)

#: The unit each measured quantity is computed in.
COMPUTE_UNITS: Final = {
    QUANTITY_TEMPERATURE: UnitOfTemperature.CELSIUS,
    QUANTITY_HUMIDITY: PERCENTAGE,
    QUANTITY_PRESSURE: UnitOfPressure.HPA,
}
#: The range (compute units) a measured value must lie in to be used.
PLAUSIBLE: Final = {
    QUANTITY_TEMPERATURE: (-60.0, 80.0),
    QUANTITY_HUMIDITY: (0.0, 100.0),
    QUANTITY_PRESSURE: (800.0, 1100.0),
}
#: Weather entity attributes holding each quantity, and the attribute naming its unit.
WEATHER_ATTRIBUTES: Final = {
    QUANTITY_TEMPERATURE: ("temperature", "temperature_unit"),
    QUANTITY_HUMIDITY: ("humidity", None),
    QUANTITY_PRESSURE: ("pressure", "pressure_unit"),
}


@dataclass(frozen=True, slots=True)
class Reading:
    """A source's value in RoomCanvas's units, or why there is none."""

    entity_id: str
    value: float | None
    problem: str | None = None
    updated: datetime | None = None

    @property
    def usable(self) -> bool:
        """Whether the reading has a value."""
        return self.value is not None


def _convert(quantity: str, value: float, unit: str | None) -> float | None:
    target = COMPUTE_UNITS[quantity]
    if quantity == QUANTITY_HUMIDITY:
        return value if unit in (None, PERCENTAGE) else None
    converter = TemperatureConverter if quantity == QUANTITY_TEMPERATURE else PressureConverter
    if unit is None:
        return None
    if unit == target:
        return value
    try:
        return float(converter.convert(value, unit, target))
    except HomeAssistantError:
        return None


def read_measurement(
    state: State | None,
    entity_id: str,
    quantity: str,
    now: datetime,
    stale_after: timedelta | None,
    *,
    offset: float = 0.0,
) -> Reading:
    """Read a measuring sensor's state (or a weather entity's attribute) as ``quantity``, with
    its calibration ``offset`` (compute units) added."""
    if state is None:
        return Reading(entity_id, None, "missing")
    if state.state in (STATE_UNKNOWN, STATE_UNAVAILABLE):
        return Reading(entity_id, None, state.state, state.last_updated)
    if state.domain == "weather":
        attribute, unit_attribute = WEATHER_ATTRIBUTES[quantity]
        raw: object = state.attributes.get(attribute)
        unit: object = (
            PERCENTAGE if unit_attribute is None else state.attributes.get(unit_attribute)
        )
    else:
        raw = state.state
        unit = state.attributes.get(ATTR_UNIT_OF_MEASUREMENT)
    try:
        number = float(raw)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        return Reading(entity_id, None, "non_numeric", state.last_updated)
    if not math.isfinite(number):
        return Reading(entity_id, None, "non_numeric", state.last_updated)
    value = _convert(quantity, number, unit if isinstance(unit, str) else None)
    if value is None:
        return Reading(entity_id, None, "unit", state.last_updated)
    low, high = PLAUSIBLE[quantity]
    if not low <= value <= high:
        return Reading(entity_id, None, "implausible", state.last_updated)
    # last_reported moves with every report, even of an unchanged value (HA 2024.3+).
    reported = getattr(state, "last_reported", None) or state.last_updated
    if stale_after is not None and now - reported > stale_after:
        return Reading(entity_id, None, "stale", reported)
    if offset:
        value += offset
        if quantity == QUANTITY_HUMIDITY:
            value = min(max(value, 0.0), 100.0)
    return Reading(entity_id, value, None, reported)


def read_contact(state: State | None, entity_id: str) -> Reading:
    """Read a door/window contact: 1.0 when open, 0.0 when closed."""
    if state is None:
        return Reading(entity_id, None, "missing")
    if state.state == STATE_ON:
        return Reading(entity_id, 1.0, None, state.last_updated)
    if state.state == STATE_OFF:
        return Reading(entity_id, 0.0, None, state.last_updated)
    problem = state.state if state.state in (STATE_UNKNOWN, STATE_UNAVAILABLE) else "non_numeric"
    return Reading(entity_id, None, problem, state.last_updated)


def first_usable(readings: Iterable[Reading]) -> Reading | None:
    """Return the first reading with a value (sources in priority order), or None."""
    for reading in readings:
        if reading.usable:
            return reading
    return None
