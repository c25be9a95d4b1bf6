"""Calibration offsets and the co-location calibration (``roomcanvas.calibrate``)."""

from __future__ import annotations

import math
from collections.abc import Callable
from datetime import UTC, datetime, timedelta
from pathlib import Path
from typing import Any

import pytest
from freezegun.api import FrozenDateTimeFactory
from homeassistant.components import persistent_notification
from homeassistant.config_entries import ConfigEntryState
from homeassistant.core import HomeAssistant, callback
from homeassistant.exceptions import ServiceValidationError
from pytest_homeassistant_custom_component.common import (
    MockConfigEntry,
    async_capture_events,
    async_fire_time_changed,
)

from custom_components.roomcanvas.calibration import (
    NO_OVERLAP,
    OUT_OF_RANGE,
    TOO_FEW_REPORTS,
    TOO_FEW_SENSORS,
    TOO_LITTLE_COVERAGE,
    CalibrationOutcome,
    calibrate_quantity,
    grid_times,
    held_values,
    outcome_markdown,
    parse_offsets,
    round_offset,
    with_offsets,
)
from custom_components.roomcanvas.const import (
    CONF_BINDINGS,
    CONF_BUNDLE_PATH,
    CONF_CALIBRATION,
    CONF_HOME,
    DOMAIN,
    EVENT_CALIBRATION_FINISHED,
    HOME_CUSTOM,
)
from custom_components.roomcanvas.data import HomeOptions
from custom_components.roomcanvas.services.calibrate import running_calibration

#: The clock of every test here: pinned, so nothing depends on today's date or time of day.
START = datetime(2026, 1, 15, 10, 0, tzinfo=UTC)

# --- the arithmetic ----------------------------------------------------------------------------


def test_offsets_are_parsed_from_the_options() -> None:
    options = HomeOptions.from_options(
        {
            CONF_CALIBRATION: {
                "hall": {"temperature": 0.4, "humidity": 0, "contact": 1, "pressure": "-1.5"},
                "living": {"temperature": 0.0},
                "kitchen": {"temperature": "warm", "humidity": math.nan, "pressure": True},
                "broken": 3,
            }
        }
    )
    # Zero offsets, quantities without offsets and what is not a number are left out.
    assert options.calibration == {"hall": {"temperature": 0.4, "pressure": -1.5}}
    assert HomeOptions.from_options({}).calibration == {}
    assert parse_offsets(None) == {}
    assert parse_offsets([1, 2]) == {}


def test_offsets_round_to_their_step_and_merge() -> None:
    assert round_offset("temperature", -0.3968) == -0.4
    assert round_offset("temperature", 0.024) == 0.0
    assert math.copysign(1.0, round_offset("temperature", -0.01)) == 1.0
    assert round_offset("humidity", 2.46) == 2.5
    assert with_offsets(
        {"hall": {"temperature": 0.4}, "living": {"humidity": 1.0}},
        {"hall": {"temperature": 0.0, "humidity": -2.0}, "dining": {"temperature": 0.1}},
    ) == {"hall": {"humidity": -2.0}, "living": {"humidity": 1.0}, "dining": {"temperature": 0.1}}


def minutes(*values: float | None, start: datetime = START) -> list[tuple[datetime, float | None]]:
    """One report a minute from ``start`` on (None: no usable value)."""
    return [(start + timedelta(minutes=i), value) for i, value in enumerate(values)]


def test_readings_are_held_on_the_grid_until_the_next_report() -> None:
    grid = grid_times(START, START + timedelta(minutes=3), timedelta(minutes=1))
    assert grid == [START + timedelta(minutes=i) for i in range(4)]
    reports = [
        (START + timedelta(seconds=30), 20.0),
        (START + timedelta(minutes=2), None),
        (START + timedelta(minutes=2, seconds=5), 21.0),
    ]
    assert held_values(reports, grid) == [None, 20.0, None, 21.0]
    assert grid_times(START, START, timedelta(minutes=1)) == [START]


def test_offsets_to_the_group_median() -> None:
    end = START + timedelta(minutes=10)
    truth = [20.0 + 0.1 * i for i in range(11)]
    outcome = calibrate_quantity(
        "temperature",
        {
            "warm": minutes(*(t + 0.4 for t in truth)),
            "cold": minutes(*(t - 0.3 for t in truth)),
            "true": minutes(*truth),
        },
        START,
        end,
        {"warm": 0.1},
    )
    assert outcome.refused is None
    assert outcome.status == "done"
    assert outcome.new_offsets == pytest.approx({"warm": -0.4, "cold": 0.3, "true": 0.0})
    assert outcome.sensors["warm"].old_offset == 0.1
    assert outcome.sensors["warm"].reports == 11
    assert outcome.spread == pytest.approx(0.0, abs=1e-9)
    assert outcome.offset_range == pytest.approx(0.7)


def test_sensors_that_cannot_be_judged_keep_their_offsets() -> None:
    end = START + timedelta(minutes=10)
    steady = [21.0] * 11
    outcome = calibrate_quantity(
        "temperature",
        {
            "a": minutes(*steady),
            "b": minutes(*(v + 0.2 for v in steady)),
            "c": minutes(*(v - 0.2 for v in steady)),
            # Two reports only.
            "few": [(START, 20.0), (START + timedelta(minutes=5), 20.0)],
            # Reports enough, but a value at the last three grid times only.
            "late": [(end - timedelta(minutes=2, seconds=i), 21.0) for i in range(3)],
            # Far off: the offset would be beyond the limit.
            "broken": minutes(*(v + 9.0 for v in steady)),
        },
        START,
        end,
        {"few": 0.3, "broken": -0.5},
    )
    assert outcome.status == "done"
    refused = {sid: s.refused for sid, s in outcome.sensors.items() if s.refused}
    assert refused == {"few": TOO_FEW_REPORTS, "late": TOO_LITTLE_COVERAGE, "broken": OUT_OF_RANGE}
    assert outcome.sensors["few"].new_offset == 0.3
    assert outcome.sensors["broken"].new_offset == -0.5
    assert outcome.sensors["late"].coverage == pytest.approx(3 / 11)
    # Without the broken one, the median is the middle sensor's reading.
    assert outcome.new_offsets == pytest.approx({"a": 0.0, "b": -0.2, "c": 0.2})


def test_fewer_than_two_usable_sensors_refuse_the_quantity() -> None:
    end = START + timedelta(minutes=10)
    outcome = calibrate_quantity(
        "humidity",
        {"a": minutes(*[50.0] * 11), "few": [(START, 55.0)]},
        START,
        end,
        {"a": 1.0},
    )
    assert outcome.refused == TOO_FEW_SENSORS
    assert outcome.status == "refused"
    assert outcome.new_offsets == {}
    assert outcome.sensors["a"].refused == TOO_FEW_SENSORS
    assert outcome.sensors["a"].new_offset == 1.0
    assert outcome.sensors["few"].refused == TOO_FEW_REPORTS
    assert outcome.spread is None
    # Two sensors that never had a value at the same time cannot be compared.
    half = START + timedelta(minutes=5)
    apart = calibrate_quantity(
        "humidity",
        {
            "early": [*minutes(50.0, 50.0, 50.0, 50.0, 50.0), (half, None)],
            "later": minutes(51.0, 51.0, 51.0, 51.0, 51.0, 51.0, start=half),
        },
        START,
        end,
        {},
        min_coverage=0.4,
    )
    assert {s.refused for s in apart.sensors.values()} == {NO_OVERLAP}
    assert apart.refused == TOO_FEW_SENSORS


def test_the_account_of_a_run_is_a_table() -> None:
    end = START + timedelta(minutes=10)
    outcome = CalibrationOutcome(START, end)
    outcome.quantities["temperature"] = calibrate_quantity(
        "temperature",
        {"a": minutes(*[21.0] * 11), "b": minutes(*[21.5] * 11), "few": [(START, 20.0)]},
        START,
        end,
        {"few": 0.25},
    )
    outcome.quantities["humidity"] = calibrate_quantity(
        "humidity", {"a": minutes(*[50.0] * 11)}, START, end, {}
    )
    assert outcome.status == "done"
    text = outcome_markdown(outcome, {"a": "Hall", "b": "Living room", "few": "Dining bay"})
    assert "| Sensor | Old offset | New offset | Reports |" in text
    assert "| Hall | 0.00 | +0.25 | 11 |" in text
    assert "| Living room | 0.00 | −0.25 | 11 |" in text
    assert "| Dining bay | +0.25 | +0.25 (kept: fewer than 3 reports) | 1 |" in text
    assert "**Humidity** (%): not calibrated, fewer than two sensors could be used." in text
    assert "offsets range over 0.50 K" in text
    assert outcome.new_calibration({"few": {"temperature": 0.25}}) == {
        "a": {"temperature": 0.25},
        "b": {"temperature": -0.25},
        "few": {"temperature": 0.25},
    }
    cancelled = CalibrationOutcome(START, end, cancelled="unloaded")
    assert cancelled.status == "cancelled"
    assert "no offset changed" in outcome_markdown(cancelled, {})
    assert CalibrationOutcome(START, end).status == "refused"


# --- the action, on a real Home Assistant ------------------------------------------------------

TEMPERATURE = {"unit_of_measurement": "°C", "device_class": "temperature"}
FAHRENHEIT = {"unit_of_measurement": "°F", "device_class": "temperature"}
HUMIDITY = {"unit_of_measurement": "%", "device_class": "humidity"}


def truth(minute: int) -> float:
    """The air's temperature at the sensors, in °C: steps of 0.5 K every ten minutes."""
    return 21.0 + 0.5 * (minute // 10)


def report_minute(hass: HomeAssistant, minute: int) -> None:
    """What the co-located sensors report in a minute of the run.

    The hall sensor reads 0.4 K warm (±0.1 K of noise), the living room's 0.3 K cold, the
    kitchen's is right and reports in °F.
    """
    t = truth(minute)
    noise = 0.1 if minute % 2 else -0.1
    hass.states.async_set("sensor.hall_t", f"{t + 0.4 + noise:.1f}", TEMPERATURE)
    hass.states.async_set("sensor.living_t", f"{t - 0.3:.1f}", TEMPERATURE)
    hass.states.async_set("sensor.kitchen_t", f"{t * 1.8 + 32:.1f}", FAHRENHEIT)
    hass.states.async_set("sensor.hall_h", f"{48.0 + 2.0:.1f}", HUMIDITY)
    hass.states.async_set("sensor.living_h", "48.0", HUMIDITY)


@pytest.fixture
async def home(
    hass: HomeAssistant, make_bundle: Callable[..., Path], freezer: FrozenDateTimeFactory
) -> MockConfigEntry:
    """The example flat with four temperature and two humidity sensors side by side."""
    await hass.config.async_set_time_zone("Europe/Berlin")
    freezer.move_to(START - timedelta(minutes=5))
    make_bundle("flat")
    report_minute(hass, 0)
    hass.states.async_set("sensor.dining_t", "unavailable", TEMPERATURE)
    entry = MockConfigEntry(
        domain=DOMAIN,
        title="Our flat",
        unique_id="custom:flat",
        data={CONF_HOME: HOME_CUSTOM, CONF_BUNDLE_PATH: "flat"},
        options={
            CONF_BINDINGS: {
                "hall": {"temperature": "sensor.hall_t", "humidity": "sensor.hall_h"},
                "living": {"temperature": "sensor.living_t", "humidity": "sensor.living_h"},
                "dining": {"temperature": "sensor.dining_t"},
                "kitchen": {"temperature": "sensor.kitchen_t"},
            },
            CONF_CALIBRATION: {"dining": {"temperature": 0.25}, "hall": {"humidity": 1.0}},
            "idw_power": 2.5,
        },
    )
    entry.add_to_hass(hass)
    assert await hass.config_entries.async_setup(entry.entry_id)
    await hass.async_block_till_done()
    freezer.move_to(START)
    return entry


async def at(hass: HomeAssistant, freezer: FrozenDateTimeFactory, moment: datetime) -> None:
    freezer.move_to(moment)
    async_fire_time_changed(hass, moment)
    await hass.async_block_till_done()


async def calibrate(hass: HomeAssistant, entry: MockConfigEntry, **fields: Any) -> Any:
    return await hass.services.async_call(
        DOMAIN,
        "calibrate",
        {"config_entry_id": entry.entry_id, **fields},
        blocking=True,
        return_response=True,
    )


@pytest.fixture
def notifications(hass: HomeAssistant) -> dict[str, Any]:
    """The persistent notifications created, by id (the latest of each)."""
    seen: dict[str, Any] = {}

    @callback
    def updated(kind: Any, changed: dict[str, Any]) -> None:
        seen.update(changed)

    persistent_notification.async_register_callback(hass, updated)
    return seen


async def test_a_calibration_run_sets_the_offsets(
    hass: HomeAssistant,
    home: MockConfigEntry,
    freezer: FrozenDateTimeFactory,
    notifications: dict[str, Any],
) -> None:
    events = async_capture_events(hass, EVENT_CALIBRATION_FINISHED)
    response = await calibrate(hass, home, duration=30, quantities=["temperature", "humidity"])
    end = START + timedelta(minutes=30)
    assert response == {
        "started": START.isoformat(),
        "ends": end.isoformat(),
        "sensors": {
            "temperature": ["hall", "living", "dining", "kitchen"],
            "humidity": ["hall", "living"],
        },
    }
    assert running_calibration(hass, home.entry_id) is not None
    note = notifications[f"roomcanvas_calibration_{home.entry_id}"]
    assert "until 2026-01-15 11:30" in note["message"]

    for minute in range(30):
        await at(hass, freezer, START + timedelta(minutes=minute, seconds=10))
        report_minute(hass, minute)
        if minute in (20, 25):
            hass.states.async_set("sensor.dining_t", "21.0", TEMPERATURE)
        await hass.async_block_till_done()
    assert not events
    await at(hass, freezer, end)

    assert running_calibration(hass, home.entry_id) is None
    # Against the group's median (the kitchen's reading); the dining bay sensor reported twice
    # only and keeps its offset, as do offsets of quantities not calibrated.
    offsets = home.options[CONF_CALIBRATION]
    assert offsets["hall"]["temperature"] == pytest.approx(-0.4, abs=0.01)
    assert offsets["living"]["temperature"] == pytest.approx(0.3, abs=0.01)
    assert "kitchen" not in offsets
    assert offsets["dining"] == {"temperature": 0.25}
    assert offsets["hall"]["humidity"] == pytest.approx(-1.0, abs=0.01)
    assert offsets["living"]["humidity"] == pytest.approx(1.0, abs=0.01)
    assert home.options["idw_power"] == 2.5
    # The entry reloaded with them.
    assert home.state is ConfigEntryState.LOADED
    assert home.runtime_data.options.calibration == offsets

    assert len(events) == 1
    data = events[0].data
    assert data["config_entry_id"] == home.entry_id
    assert data["status"] == "done"
    temperature = data["quantities"]["temperature"]
    assert temperature["status"] == "done"
    assert temperature["unit"] == "K"
    # After calibration only the hall sensor's noise is left: ±0.1 K on one sensor of three.
    assert temperature["spread"] == pytest.approx(0.1 * math.sqrt(1 / 3), abs=0.002)
    assert temperature["offset_range"] == pytest.approx(0.7, abs=0.01)
    sensors = temperature["sensors"]
    assert sensors["hall"]["spread"] == pytest.approx(0.1, abs=0.002)
    assert sensors["kitchen"]["spread"] == pytest.approx(0.0, abs=0.001)
    assert sensors["kitchen"]["entity_id"] == "sensor.kitchen_t"
    assert sensors["kitchen"]["name"] == "Kitchen"
    assert sensors["dining"] == {
        "old_offset": 0.25,
        "new_offset": 0.25,
        "reports": 2,
        "coverage": pytest.approx(10 / 31, abs=0.001),
        "spread": None,
        "refused": "too_few_reports",
        "name": "Dining bay",
        "entity_id": "sensor.dining_t",
    }
    # Every report counts, the unchanged ones too: the state at the start and one a minute.
    assert sensors["living"]["reports"] == 31
    assert sensors["hall"]["old_offset"] == 0.0

    message = notifications[f"roomcanvas_calibration_{home.entry_id}"]["message"]
    assert "| Sensor | Old offset | New offset | Reports |" in message
    assert "| Hall | 0.00 | −0.40 | 31 |" in message
    assert "| Dining bay | +0.25 | +0.25 (kept: fewer than 3 reports) | 2 |" in message
    assert "from 2026-01-15 11:00 to 2026-01-15 11:30" in message


async def test_a_run_without_two_usable_sensors_changes_nothing(
    hass: HomeAssistant, home: MockConfigEntry, freezer: FrozenDateTimeFactory
) -> None:
    events = async_capture_events(hass, EVENT_CALIBRATION_FINISHED)
    await calibrate(hass, home, duration=5, quantities=["temperature"], sensors=["hall", "dining"])
    before = dict(home.options)
    await at(hass, freezer, START + timedelta(minutes=6))
    assert home.options == before
    assert events[0].data["status"] == "refused"
    assert events[0].data["quantities"]["temperature"]["refused"] == "too_few_sensors"


async def test_refused_starts(
    hass: HomeAssistant, home: MockConfigEntry, freezer: FrozenDateTimeFactory
) -> None:
    with pytest.raises(ServiceValidationError) as caught:
        await calibrate(hass, home, quantities=["temperature"], sensors=["hall"])
    assert caught.value.translation_key == "calibration_too_few_sensors"
    # Humidity asked for explicitly, with one sensor of it among those chosen.
    with pytest.raises(ServiceValidationError) as caught:
        await calibrate(hass, home, quantities=["humidity"], sensors=["hall", "kitchen"])
    assert caught.value.translation_key == "calibration_too_few_sensors"
    assert caught.value.translation_placeholders == {"detail": "humidity: 1"}
    with pytest.raises(ServiceValidationError) as caught:
        await calibrate(hass, home, sensors=["hall", "attic"])
    assert caught.value.translation_key == "calibration_unknown_sensor"
    with pytest.raises(ServiceValidationError) as caught:
        await hass.services.async_call(
            DOMAIN, "calibrate", {"config_entry_id": "nope"}, blocking=True, return_response=True
        )
    assert caught.value.translation_key == "no_entry"

    # Without quantities, those with fewer than two sensors are left out.
    response = await calibrate(hass, home, sensors=["hall", "kitchen"])
    assert response["sensors"] == {"temperature": ["hall", "kitchen"]}
    with pytest.raises(ServiceValidationError) as caught:
        await calibrate(hass, home)
    assert caught.value.translation_key == "calibration_running"
    assert "12:00" in caught.value.translation_placeholders["ends"]


async def test_cancel_and_unload_stop_a_run(
    hass: HomeAssistant,
    home: MockConfigEntry,
    freezer: FrozenDateTimeFactory,
    notifications: dict[str, Any],
) -> None:
    events = async_capture_events(hass, EVENT_CALIBRATION_FINISHED)
    with pytest.raises(ServiceValidationError) as caught:
        await hass.services.async_call(
            DOMAIN, "cancel_calibration", {"config_entry_id": home.entry_id}, blocking=True
        )
    assert caught.value.translation_key == "calibration_not_running"

    await calibrate(hass, home, duration=10)
    await hass.services.async_call(
        DOMAIN, "cancel_calibration", {"config_entry_id": home.entry_id}, blocking=True
    )
    assert running_calibration(hass, home.entry_id) is None
    assert events[-1].data["status"] == "cancelled"
    assert events[-1].data["cancelled"] == "cancelled"

    before = dict(home.options)
    await calibrate(hass, home, duration=10)
    await hass.config_entries.async_unload(home.entry_id)
    await hass.async_block_till_done()
    assert running_calibration(hass, home.entry_id) is None
    assert events[-1].data["cancelled"] == "unloaded"
    message = notifications[f"roomcanvas_calibration_{home.entry_id}"]["message"]
    assert "stopped before its end (the home was reloaded or unloaded)" in message
    # Its end comes and goes: nothing happens any more.
    for minute in range(12):
        report_minute(hass, minute)
        await at(hass, freezer, START + timedelta(minutes=minute + 1))
    assert len(events) == 2
    assert home.options == before
