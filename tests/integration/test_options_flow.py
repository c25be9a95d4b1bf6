"""The options flow: settings, bindings and calibration offsets, also of an entry that failed to
set up; saved options reload the entry."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
from homeassistant import config_entries
from homeassistant.core import HomeAssistant
from homeassistant.data_entry_flow import FlowResultType, InvalidData
from pytest_homeassistant_custom_component.common import MockConfigEntry

from custom_components.roomcanvas.bundle import load_bundle
from custom_components.roomcanvas.bundle_model import parse_home
from custom_components.roomcanvas.const import (
    CONF_BUNDLE_PATH,
    CONF_HOME,
    DOMAIN,
    HOME_CUSTOM,
    HOME_EXAMPLE,
)
from custom_components.roomcanvas.flow_schemas import calibration_fields, kept_offsets

from .conftest import EXAMPLE_BUNDLE
from .flows import walk_sensor_steps


async def test_options_flow_changes_settings_and_bindings(
    hass: HomeAssistant, make_bundle: Callable[..., Path]
) -> None:
    make_bundle("flat")
    hass.states.async_set("sensor.hall_t", "20", {"device_class": "temperature"})
    hass.states.async_set("sensor.hall_2", "20", {"device_class": "temperature"})
    entry = MockConfigEntry(
        domain=DOMAIN,
        unique_id="custom:flat",
        data={CONF_HOME: HOME_CUSTOM, CONF_BUNDLE_PATH: "flat"},
        options={
            "bindings": {"hall": {"temperature": "sensor.hall_t"}},
            "outdoor": [],
            "simulated": False,
            "calibration": {"hall": {"temperature": 0.5}},
        },
    )
    entry.add_to_hass(hass)
    assert await hass.config_entries.async_setup(entry.entry_id)
    await hass.async_block_till_done()

    result = await hass.config_entries.options.async_init(entry.entry_id)
    assert result["type"] is FlowResultType.MENU
    assert result["menu_options"] == ["settings", "calibration"]
    result = await hass.config_entries.options.async_configure(
        result["flow_id"], {"next_step_id": "settings"}
    )
    assert result["step_id"] == "settings"
    # Windows count as boundaries unless the paper's rule is chosen.
    defaults = {str(k): k.default() for k in result["data_schema"].schema}
    assert defaults["window_rule"] == "boundary"
    # Bursts of changes are gathered over half a second unless told otherwise.
    assert defaults["coalesce_seconds"] == 0.5
    result = await hass.config_entries.options.async_configure(
        result["flow_id"],
        {"idw_power": 3.0, "stale_minutes": 15, "window_rule": "outdoor", "coalesce_seconds": 2},
    )
    assert result["step_id"] == "sensor"
    # The current binding is offered again.
    assert result["description_placeholders"]["sensor_id"] == "hall"
    suggested = {str(k): k.description["suggested_value"] for k in result["data_schema"].schema}
    assert suggested["temperature"] == "sensor.hall_t"
    result, _ = await walk_sensor_steps(
        hass, result, {"hall": {"temperature": "sensor.hall_2"}}, options=True
    )
    result = await hass.config_entries.options.async_configure(
        result["flow_id"], {"outdoor_priority": "sensors"}
    )
    assert result["type"] is FlowResultType.CREATE_ENTRY
    await hass.async_block_till_done()
    assert entry.options["idw_power"] == 3.0
    assert entry.options["stale_minutes"] == 15
    assert entry.options["bindings"] == {"hall": {"temperature": "sensor.hall_2"}}
    # The offset belonged to the entity bound before: the one bound now starts without.
    assert entry.options["calibration"] == {}
    # The entry reloaded with the new options.
    assert entry.state is config_entries.ConfigEntryState.LOADED
    assert entry.runtime_data.options.idw_power == 3.0
    assert entry.runtime_data.options.window_rule == "outdoor"
    assert entry.runtime_data.runtime.aggregators["temperature"].rule == "outdoor"
    assert entry.runtime_data.runtime.coalesce == 2.0


def calibration_form(result: Any) -> dict[str, tuple[float, dict[str, Any]]]:
    """The calibration step's fields: label -> (value shown, number selector's settings)."""
    return {
        str(key): (key.description["suggested_value"], selector.config)
        for key, selector in result["data_schema"].schema.items()
    }


async def open_calibration_step(hass: HomeAssistant, entry: MockConfigEntry) -> Any:
    result = await hass.config_entries.options.async_init(entry.entry_id)
    assert result["type"] is FlowResultType.MENU
    return await hass.config_entries.options.async_configure(
        result["flow_id"], {"next_step_id": "calibration"}
    )


async def test_options_calibration_step_shows_and_saves_offsets(
    hass: HomeAssistant, make_bundle: Callable[..., Path]
) -> None:
    make_bundle("flat")
    for entity_id in ("sensor.hall_t", "sensor.hall_h", "sensor.living_t", "binary_sensor.k"):
        hass.states.async_set(entity_id, "20")
    options = {
        "bindings": {
            "hall": {"temperature": "sensor.hall_t", "humidity": "sensor.hall_h"},
            "living": {"temperature": "sensor.living_t"},
            "kitchen": {"contact": "binary_sensor.k"},
        },
        "outdoor": ["weather.home"],
        "simulated": False,
        "idw_power": 3.0,
        "stale_minutes": 30,
        "calibration": {"hall": {"temperature": 0.4}, "gone": {"temperature": 1.0}},
    }
    entry = MockConfigEntry(
        domain=DOMAIN,
        unique_id="custom:flat",
        data={CONF_HOME: HOME_CUSTOM, CONF_BUNDLE_PATH: "flat"},
        options=options,
    )
    entry.add_to_hass(hass)
    assert await hass.config_entries.async_setup(entry.entry_id)
    await hass.async_block_till_done()

    result = await open_calibration_step(hass, entry)
    assert result["type"] is FlowResultType.FORM
    assert result["step_id"] == "calibration"
    form = calibration_form(result)
    # Each bound measuring quantity, named by the sensor's name in the bundle; contacts have none.
    assert list(form) == ["Hall: temperature", "Hall: humidity", "Living room: temperature"]
    assert form["Hall: temperature"][0] == 0.4
    assert form["Hall: humidity"][0] == 0.0
    temperature, humidity = form["Hall: temperature"][1], form["Hall: humidity"][1]
    assert (temperature["min"], temperature["max"], temperature["step"]) == (-5, 5, 0.05)
    assert temperature["unit_of_measurement"] == "K"
    assert (humidity["min"], humidity["max"], humidity["step"]) == (-20, 20, 0.1)
    assert humidity["unit_of_measurement"] == "%"

    result = await hass.config_entries.options.async_configure(
        result["flow_id"],
        {"Hall: temperature": -0.3, "Hall: humidity": 2.5, "Living room: temperature": 0},
    )
    assert result["type"] is FlowResultType.CREATE_ENTRY
    await hass.async_block_till_done()
    # Zero offsets are left out; every other option stays.
    assert entry.options["calibration"] == {"hall": {"temperature": -0.3, "humidity": 2.5}}
    assert {k: v for k, v in entry.options.items() if k != "calibration"} == {
        k: v for k, v in options.items() if k != "calibration"
    }
    assert entry.state is config_entries.ConfigEntryState.LOADED
    assert entry.runtime_data.options.calibration == {
        "hall": {"temperature": -0.3, "humidity": 2.5}
    }

    # A value out of the selector's range is refused by the form.
    result = await open_calibration_step(hass, entry)
    with pytest.raises(InvalidData):
        await hass.config_entries.options.async_configure(
            result["flow_id"], {"Hall: temperature": 7.0}
        )


async def test_options_of_an_entry_that_is_not_loaded(hass: HomeAssistant) -> None:
    """The flow reads the bundle itself when the entry has no runtime data."""
    hass.states.async_set("sensor.hall_t", "20", {"device_class": "temperature"})
    simulated = MockConfigEntry(
        domain=DOMAIN,
        unique_id=HOME_EXAMPLE,
        data={CONF_HOME: HOME_EXAMPLE},
        options={"simulated": True, "calibration": {"balcony": {"pressure": -1.5}}},
    )
    simulated.add_to_hass(hass)
    # The example home's simulated sensors are all bound, without bindings in the options.
    form = calibration_form(await open_calibration_step(hass, simulated))
    assert len(form) == 8 * 2 + 3
    assert form["Balcony: air pressure"][0] == -1.5
    assert form["Dining bay: humidity"][1]["unit_of_measurement"] == "%"
    assert form["Balcony: air pressure"][1]["unit_of_measurement"] == "hPa"
    # Its settings need no bindings.
    result = await hass.config_entries.options.async_init(simulated.entry_id)
    result = await hass.config_entries.options.async_configure(
        result["flow_id"], {"next_step_id": "settings"}
    )
    result = await hass.config_entries.options.async_configure(
        result["flow_id"], {"idw_power": 4.0, "stale_minutes": 60}
    )
    assert result["type"] is FlowResultType.CREATE_ENTRY
    assert simulated.options["idw_power"] == 4.0
    assert simulated.options["calibration"] == {"balcony": {"pressure": -1.5}}

    own = MockConfigEntry(
        domain=DOMAIN,
        unique_id="own",
        data={CONF_HOME: HOME_EXAMPLE},
        options={"simulated": False, "bindings": {"hall": {"temperature": "sensor.hall_t"}}},
    )
    own.add_to_hass(hass)
    result = await hass.config_entries.options.async_init(own.entry_id)
    result = await hass.config_entries.options.async_configure(
        result["flow_id"], {"next_step_id": "settings"}
    )
    result = await hass.config_entries.options.async_configure(
        result["flow_id"], {"idw_power": 2.0, "stale_minutes": 60}
    )
    assert result["step_id"] == "sensor"
    assert result["description_placeholders"]["sensor_id"] == "hall"


async def test_calibration_step_without_bound_sensors_or_bundle(
    hass: HomeAssistant, make_bundle: Callable[..., Path]
) -> None:
    bundle = make_bundle("flat")
    entry = MockConfigEntry(
        domain=DOMAIN,
        unique_id="custom:flat",
        data={CONF_HOME: HOME_CUSTOM, CONF_BUNDLE_PATH: "flat"},
        options={"bindings": {}, "simulated": False},
    )
    entry.add_to_hass(hass)
    result = await open_calibration_step(hass, entry)
    assert result["type"] is FlowResultType.ABORT
    assert result["reason"] == "no_bound_sensors"

    # The entry failed to set up (its bundle is broken): the flow asks for a bundle instead.
    (bundle / "bundle.json").write_text("{}", encoding="utf-8")
    assert not await hass.config_entries.async_setup(entry.entry_id)
    assert entry.state is config_entries.ConfigEntryState.SETUP_ERROR
    result = await open_calibration_step(hass, entry)
    assert result["type"] is FlowResultType.FORM
    assert result["step_id"] == "bundle"
    assert "bundle.json" in result["description_placeholders"]["problem"]
    result = await hass.config_entries.options.async_init(entry.entry_id)
    result = await hass.config_entries.options.async_configure(
        result["flow_id"], {"next_step_id": "settings"}
    )
    result = await hass.config_entries.options.async_configure(
        result["flow_id"], {"idw_power": 2.0, "stale_minutes": 60}
    )
    assert result["step_id"] == "bundle"


def test_calibration_fields_and_kept_offsets() -> None:
    document = load_bundle(EXAMPLE_BUNDLE).document
    document["sensors"][1]["name"] = "Hall"
    home = parse_home(document)
    fields = calibration_fields(home, {"hall": {"temperature": "sensor.a"}, "living": {}})
    assert fields == {"Hall (hall): temperature": ("hall", "temperature")}
    assert list(calibration_fields(home, None))[:3] == [
        "Hall (hall): temperature",
        "Hall (hall): humidity",
        "Hall (living): temperature",
    ]
    # An offset stays with the entity it was found for.
    assert kept_offsets(
        {"hall": {"temperature": 0.4, "humidity": 2.0}, "living": {"temperature": 1.0}},
        {"hall": {"temperature": "sensor.a", "humidity": "sensor.b"}, "living": {}},
        {"hall": {"temperature": "sensor.a", "humidity": "sensor.c"}},
    ) == {"hall": {"temperature": 0.4}}


async def test_options_fix_the_bundle_of_an_entry_that_failed_to_set_up(
    hass: HomeAssistant, make_bundle: Callable[..., Path]
) -> None:
    """Configure works without runtime data, and points the home at a bundle that works."""
    bundle = make_bundle("flat")
    make_bundle("flat-copy")
    make_bundle("taken")
    MockConfigEntry(
        domain=DOMAIN,
        unique_id="custom:taken",
        data={CONF_HOME: HOME_CUSTOM, CONF_BUNDLE_PATH: "taken"},
    ).add_to_hass(hass)
    hass.states.async_set("sensor.hall_t", "20", {"device_class": "temperature"})
    entry = MockConfigEntry(
        domain=DOMAIN,
        unique_id="custom:flat",
        data={CONF_HOME: HOME_CUSTOM, CONF_BUNDLE_PATH: "flat"},
        options={
            "simulated": False,
            "bindings": {"hall": {"temperature": "sensor.hall_t"}},
            "calibration": {"hall": {"temperature": 0.5}},
        },
    )
    entry.add_to_hass(hass)
    (bundle / "model.glb").write_bytes(b"damaged")
    assert not await hass.config_entries.async_setup(entry.entry_id)
    assert entry.state is config_entries.ConfigEntryState.SETUP_ERROR
    assert not hasattr(entry, "runtime_data")

    result = await open_calibration_step(hass, entry)
    assert result["step_id"] == "bundle"
    assert "model.glb" in result["description_placeholders"]["problem"]
    # Still broken, somewhere else entirely, or another entry's bundle: the form stays.
    for path, error in (
        ("flat", "bundle_invalid"),
        ("nowhere", "bundle_not_found"),
        ("taken", "already_configured"),
    ):
        result = await hass.config_entries.options.async_configure(
            result["flow_id"], {CONF_HOME: HOME_CUSTOM, CONF_BUNDLE_PATH: path}
        )
        assert result["step_id"] == "bundle"
        assert result["errors"] == {"base": error}
    result = await hass.config_entries.options.async_configure(
        result["flow_id"], {CONF_HOME: HOME_CUSTOM, CONF_BUNDLE_PATH: "flat-copy"}
    )
    # The flow goes on where it was going: the calibration offsets, of the new bundle.
    assert result["step_id"] == "calibration"
    assert entry.data == {CONF_HOME: HOME_CUSTOM, CONF_BUNDLE_PATH: "flat-copy"}
    assert entry.unique_id == "custom:flat-copy"
    await hass.async_block_till_done()
    assert entry.state is config_entries.ConfigEntryState.LOADED
    assert entry.runtime_data.bundle_dir.name == "flat-copy"
    result = await hass.config_entries.options.async_configure(
        result["flow_id"], {"Hall: temperature": 0.25}
    )
    assert result["type"] is FlowResultType.CREATE_ENTRY
    await hass.async_block_till_done()
    assert entry.options["calibration"] == {"hall": {"temperature": 0.25}}
    assert entry.state is config_entries.ConfigEntryState.LOADED
    assert entry.runtime_data.options.calibration == {"hall": {"temperature": 0.25}}


async def test_saved_options_reload_the_entry_without_an_update_listener(
    hass: HomeAssistant, make_bundle: Callable[..., Path]
) -> None:
    """No update listener (Home Assistant refuses one beside async_update_reload_and_abort from
    2026.12): the options flow, the reconfigure flow and renames reload the entry themselves."""
    make_bundle("flat")
    make_bundle("flat-2026")
    entry = MockConfigEntry(
        domain=DOMAIN,
        unique_id="custom:flat",
        data={CONF_HOME: HOME_CUSTOM, CONF_BUNDLE_PATH: "flat"},
        options={"simulated": False, "bindings": {}},
    )
    entry.add_to_hass(hass)
    assert await hass.config_entries.async_setup(entry.entry_id)
    await hass.async_block_till_done()
    assert entry.update_listeners == []
    first = entry.runtime_data

    result = await hass.config_entries.options.async_init(entry.entry_id)
    result = await hass.config_entries.options.async_configure(
        result["flow_id"], {"next_step_id": "settings"}
    )
    result = await hass.config_entries.options.async_configure(
        result["flow_id"], {"idw_power": 3.0, "stale_minutes": 30, "window_rule": "outdoor"}
    )
    while result["type"] is FlowResultType.FORM:
        result = await hass.config_entries.options.async_configure(result["flow_id"], {})
    assert result["type"] is FlowResultType.CREATE_ENTRY
    await hass.async_block_till_done()
    assert entry.runtime_data is not first
    assert entry.runtime_data.options.idw_power == 3.0
    assert entry.runtime_data.options.window_rule == "outdoor"

    second = entry.runtime_data
    result = await entry.start_reconfigure_flow(hass)
    result = await hass.config_entries.flow.async_configure(
        result["flow_id"], {CONF_HOME: HOME_CUSTOM, CONF_BUNDLE_PATH: "flat-2026"}
    )
    assert result["reason"] == "reconfigure_successful"
    await hass.async_block_till_done()
    assert entry.state is config_entries.ConfigEntryState.LOADED
    assert entry.runtime_data is not second
    assert entry.runtime_data.bundle_dir.name == "flat-2026"
    assert entry.update_listeners == []
