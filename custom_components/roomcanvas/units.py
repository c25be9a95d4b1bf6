"""The units values are shown in: the home's (Home Assistant's unit system), from the units
RoomCanvas computes in (°C, %, hPa)."""

from __future__ import annotations

import math
from collections.abc import Callable

from homeassistant.const import PERCENTAGE, UnitOfPressure, UnitOfTemperature
from homeassistant.util.unit_conversion import TemperatureConverter

from .sources import QUANTITY_HUMIDITY, QUANTITY_PRESSURE, QUANTITY_TEMPERATURE

#: Digits a room value is rounded to: its entity's native value (°C).
ROOM_DIGITS = 2


def home_units(temperature_unit: str) -> dict[str, str]:
    """The unit of each quantity in the card's answers, for Home Assistant's temperature unit."""
    unit = (
        UnitOfTemperature.FAHRENHEIT
        if temperature_unit == UnitOfTemperature.FAHRENHEIT
        else UnitOfTemperature.CELSIUS
    )
    return {
        QUANTITY_TEMPERATURE: unit,
        QUANTITY_HUMIDITY: PERCENTAGE,
        QUANTITY_PRESSURE: UnitOfPressure.HPA,
    }


def converter(quantity: str, units: dict[str, str]) -> Callable[[float | None], float | None]:
    """A function from the compute unit (°C, %, hPa) to the home's unit of ``quantity``."""
    if quantity == QUANTITY_TEMPERATURE and units[quantity] == UnitOfTemperature.FAHRENHEIT:
        to_fahrenheit = TemperatureConverter.converter_factory(
            UnitOfTemperature.CELSIUS, UnitOfTemperature.FAHRENHEIT
        )
        return lambda value: None if value is None else float(to_fahrenheit(value))
    return lambda value: value


def shown_room_value(quantity: str, value: float | None, units: dict[str, str]) -> float | None:
    """A room value as its entity's state shows it: the native value (°C, 2 digits) converted
    and rounded as Home Assistant rounds a converted sensor state (one more digit per power of
    ten the conversion factor spans: 3 digits in °F)."""
    if value is None:
        return None
    native = round(value, ROOM_DIGITS)
    shown = converter(quantity, units)(native)
    if shown is None or shown == native:
        return shown
    return round(shown, ROOM_DIGITS + math.ceil(math.log10(1.8)))
