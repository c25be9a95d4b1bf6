"""Home Assistant states become values in RoomCanvas's units, or a named reason why not."""

from __future__ import annotations

from datetime import UTC, datetime, timedelta

import pytest
from homeassistant.core import State

from custom_components.roomcanvas.sources import (
    Reading,
    first_usable,
    read_contact,
    read_measurement,
)

NOW = datetime(2026, 12, 12, 12, 0, tzinfo=UTC)
FRESH = NOW - timedelta(minutes=3)


def sensor(value: str, unit: str | None, updated: datetime = FRESH) -> State:
    attributes = {} if unit is None else {"unit_of_measurement": unit}
    return State(
        "sensor.t",
        value,
        attributes,
        last_changed=updated,
        last_updated=updated,
        last_reported=updated,
    )


@pytest.mark.parametrize(
    ("quantity", "value", "unit", "expected"),
    [
        ("temperature", "21.5", "°C", 21.5),
        ("temperature", "70.7", "°F", 21.5),
        ("temperature", "294.65", "K", 21.5),
        ("humidity", "48", "%", 48.0),
        ("pressure", "1013.2", "hPa", 1013.2),
        ("pressure", "101.32", "kPa", 1013.2),
        ("pressure", "29.92", "inHg", 1013.2),
    ],
)
def test_units_are_converted(quantity: str, value: str, unit: str, expected: float) -> None:
    reading = read_measurement(sensor(value, unit), "sensor.t", quantity, NOW, timedelta(hours=1))
    assert reading.usable
    assert reading.value == pytest.approx(expected, abs=0.05)
    assert reading.problem is None


@pytest.mark.parametrize(
    ("state", "quantity", "problem"),
    [
        (None, "temperature", "missing"),
        (sensor("unknown", "°C"), "temperature", "unknown"),
        (sensor("unavailable", "°C"), "temperature", "unavailable"),
        (sensor("warm", "°C"), "temperature", "non_numeric"),
        (sensor("nan", "°C"), "temperature", "non_numeric"),
        (sensor("21", None), "temperature", "unit"),
        (sensor("21", "lx"), "temperature", "unit"),
        (sensor("120", "%"), "humidity", "implausible"),
        (sensor("-0.5", "%"), "humidity", "implausible"),
        (sensor("-327.68", "°C"), "temperature", "implausible"),
        (sensor("81", "°C"), "temperature", "implausible"),
        (sensor("-80", "°F"), "temperature", "implausible"),
        (sensor("790", "hPa"), "pressure", "implausible"),
        (sensor("1101", "hPa"), "pressure", "implausible"),
        (sensor("21", "°C", NOW - timedelta(hours=2)), "temperature", "stale"),
    ],
)
def test_unusable_states_name_their_problem(
    state: State | None, quantity: str, problem: str
) -> None:
    reading = read_measurement(state, "sensor.t", quantity, NOW, timedelta(hours=1))
    assert not reading.usable
    assert reading.problem == problem


@pytest.mark.parametrize(
    ("quantity", "value", "unit"),
    [
        ("temperature", "-60", "°C"),
        ("temperature", "80", "°C"),
        ("humidity", "0", "%"),
        ("humidity", "100", "%"),
        ("pressure", "800", "hPa"),
        ("pressure", "1100", "hPa"),
    ],
)
def test_the_plausible_range_includes_its_ends(quantity: str, value: str, unit: str) -> None:
    reading = read_measurement(sensor(value, unit), "sensor.t", quantity, NOW, timedelta(hours=1))
    assert reading.value == pytest.approx(float(value))


def test_calibration_offsets_apply_after_conversion_and_the_plausibility_check() -> None:
    fahrenheit = read_measurement(
        sensor("70.7", "°F"), "sensor.t", "temperature", NOW, None, offset=-0.3
    )
    assert fahrenheit.value == pytest.approx(21.2, abs=0.01)
    # The range is the sensor's own: an offset does not make a glitch plausible.
    glitch = read_measurement(
        sensor("-327.68", "°C"), "sensor.t", "temperature", NOW, None, offset=400.0
    )
    assert glitch.problem == "implausible"
    # Humidity stays within 0-100 % after its offset.
    wet = read_measurement(sensor("99", "%"), "sensor.t", "humidity", NOW, None, offset=3.0)
    assert wet.value == 100.0


def test_staleness_can_be_turned_off() -> None:
    old = sensor("21", "°C", NOW - timedelta(days=3))
    assert read_measurement(old, "sensor.t", "temperature", NOW, None).value == 21.0


def test_weather_entity_attributes_are_read_in_their_units() -> None:
    weather = State(
        "weather.home",
        "cloudy",
        {
            "temperature": 41.0,
            "temperature_unit": "°F",
            "humidity": 87,
            "pressure": 1002.0,
            "pressure_unit": "hPa",
        },
        last_updated=FRESH,
        last_reported=FRESH,
    )
    assert read_measurement(
        weather, "weather.home", "temperature", NOW, None
    ).value == pytest.approx(5.0)
    assert read_measurement(weather, "weather.home", "humidity", NOW, None).value == 87.0
    assert read_measurement(weather, "weather.home", "pressure", NOW, None).value == 1002.0
    no_humidity = State("weather.home", "sunny", {"temperature": 3.0, "temperature_unit": "°C"})
    assert (
        read_measurement(no_humidity, "weather.home", "humidity", NOW, None).problem
        == "non_numeric"
    )


@pytest.mark.parametrize(
    ("value", "expected", "problem"),
    [
        ("on", 1.0, None),
        ("off", 0.0, None),
        ("unavailable", None, "unavailable"),
        ("jammed", None, "non_numeric"),
    ],
)
def test_contacts(value: str, expected: float | None, problem: str | None) -> None:
    reading = read_contact(State("binary_sensor.window", value), "binary_sensor.window")
    assert reading.value == expected
    assert reading.problem == problem
    assert read_contact(None, "binary_sensor.window").problem == "missing"


def test_first_usable_source_wins() -> None:
    readings = [
        Reading("weather.a", None, "unavailable"),
        Reading("sensor.b", 4.0),
        Reading("sensor.c", 9.0),
    ]
    chosen = first_usable(readings)
    assert chosen is not None
    assert chosen.entity_id == "sensor.b"
    assert first_usable([Reading("weather.a", None, "stale")]) is None
