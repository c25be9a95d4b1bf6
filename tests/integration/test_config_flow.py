"""The config flow: choosing a home creates one entry per bundle."""

from __future__ import annotations

import json
from collections.abc import Callable
from pathlib import Path
from unittest.mock import patch

import pytest
from homeassistant import config_entries
from homeassistant.core import HomeAssistant
from homeassistant.data_entry_flow import FlowResultType
from homeassistant.helpers import area_registry as ar
from homeassistant.helpers import device_registry as dr
from homeassistant.helpers import entity_registry as er
from pytest_homeassistant_custom_component.common import MockConfigEntry

from custom_components.roomcanvas.bundle import load_bundle
from custom_components.roomcanvas.const import (
    CONF_BUNDLE_PATH,
    CONF_HOME,
    DOMAIN,
    HOME_CUSTOM,
    HOME_EXAMPLE,
)

from .bundles import edit_manifest, replace_file
from .conftest import EXAMPLE_BUNDLE
from .flows import walk_sensor_steps


@pytest.fixture
def example_bundle() -> Path:
    """The built-in example home's bundle, committed with the integration."""
    return EXAMPLE_BUNDLE.resolve()


async def test_user_step_shows_home_choice(hass: HomeAssistant) -> None:
    result = await hass.config_entries.flow.async_init(
        DOMAIN, context={"source": config_entries.SOURCE_USER}
    )
    assert result["type"] is FlowResultType.FORM
    assert result["step_id"] == "user"
    assert result["errors"] == {}


async def test_example_home_with_simulated_sensors(
    hass: HomeAssistant, example_bundle: Path
) -> None:
    result = await hass.config_entries.flow.async_init(
        DOMAIN, context={"source": config_entries.SOURCE_USER}
    )
    result = await hass.config_entries.flow.async_configure(
        result["flow_id"], {CONF_HOME: HOME_EXAMPLE}
    )
    assert result["type"] is FlowResultType.FORM
    assert result["step_id"] == "example"
    result = await hass.config_entries.flow.async_configure(result["flow_id"], {"simulated": True})
    assert result["type"] is FlowResultType.CREATE_ENTRY
    assert result["title"] == "Example home"
    assert result["data"] == {CONF_HOME: HOME_EXAMPLE}
    assert result["options"]["simulated"] is True
    entry = result["result"]
    assert entry.unique_id == HOME_EXAMPLE
    await hass.async_block_till_done()
    assert entry.state is config_entries.ConfigEntryState.LOADED
    assert entry.runtime_data.bundle_dir == example_bundle


async def test_example_home_only_once(hass: HomeAssistant, example_bundle: Path) -> None:
    MockConfigEntry(
        domain=DOMAIN, unique_id=HOME_EXAMPLE, data={CONF_HOME: HOME_EXAMPLE}
    ).add_to_hass(hass)
    result = await hass.config_entries.flow.async_init(
        DOMAIN, context={"source": config_entries.SOURCE_USER}
    )
    result = await hass.config_entries.flow.async_configure(
        result["flow_id"], {CONF_HOME: HOME_EXAMPLE}
    )
    assert result["type"] is FlowResultType.ABORT
    assert result["reason"] == "already_configured"


async def test_missing_example_bundle_is_a_form_error(hass: HomeAssistant, tmp_path: Path) -> None:
    with patch(
        "custom_components.roomcanvas.bundle_location.EXAMPLE_BUNDLE_DIR", tmp_path / "missing"
    ):
        result = await hass.config_entries.flow.async_init(
            DOMAIN, context={"source": config_entries.SOURCE_USER}
        )
        result = await hass.config_entries.flow.async_configure(
            result["flow_id"], {CONF_HOME: HOME_EXAMPLE}
        )
    assert result["type"] is FlowResultType.FORM
    assert result["step_id"] == "user"
    assert result["errors"] == {"base": "bundle_not_found"}
    assert "missing" in result["description_placeholders"]["detail"]


async def test_custom_bundle_binds_sensors_and_outdoor_sources(
    hass: HomeAssistant, make_bundle: Callable[..., Path]
) -> None:
    make_bundle("flat")
    living = ar.async_get(hass).async_create("Living Room")
    zha_entry = MockConfigEntry(domain="zha")
    zha_entry.add_to_hass(hass)
    device = dr.async_get(hass).async_get_or_create(
        config_entry_id=zha_entry.entry_id,
        connections={("zigbee", "00:15:8d:00:00:00:00:01")},
        name="Aqara living",
    )
    dr.async_get(hass).async_update_device(device.id, area_id=living.id)
    registry = er.async_get(hass)
    zha_t = registry.async_get_or_create(
        "sensor", "zha", "t1", device_id=device.id, original_device_class="temperature"
    )
    hass.states.async_set(zha_t.entity_id, "21", {"unit_of_measurement": "°C"})
    hass.states.async_set("sensor.kitchen_t", "20", {"device_class": "temperature"})
    hass.states.async_set("weather.home", "sunny", {"temperature": 3})
    hass.states.async_set("sensor.garden_t", "2", {"device_class": "temperature"})

    result = await hass.config_entries.flow.async_init(
        DOMAIN, context={"source": config_entries.SOURCE_USER}
    )
    result = await hass.config_entries.flow.async_configure(
        result["flow_id"], {CONF_HOME: HOME_CUSTOM}
    )
    assert result["step_id"] == "custom"
    result = await hass.config_entries.flow.async_configure(
        result["flow_id"], {CONF_BUNDLE_PATH: " flat "}
    )
    # A wrong entity keeps the step with an error.
    assert result["step_id"] == "sensor"
    first = result["description_placeholders"]["sensor_id"]
    bad = await hass.config_entries.flow.async_configure(
        result["flow_id"], {"temperature": "sensor.does_not_exist"}
    )
    assert bad["errors"] == {"base": "entity_not_found"}
    assert bad["description_placeholders"]["sensor_id"] == first

    result, seen = await walk_sensor_steps(
        hass,
        bad,
        {
            "kitchen": {"temperature": "sensor.kitchen_t"},
            "living": {"temperature": zha_t.entity_id},
        },
    )
    bundle_sensors = [s["sensor"] for s in load_bundle(EXAMPLE_BUNDLE).sensors]
    assert [step["sensor"] for step in seen] == bundle_sensors
    assert seen[0]["count"] == str(len(bundle_sensors))
    # Each step is titled with the sensor's name and its room's (once where they agree).
    titles = {step["sensor"]: step["title"] for step in seen}
    assert titles["dining"] == "Dining bay · Living room"
    assert titles["hall"] == "Hall"
    living_step = next(step for step in seen if step["sensor"] == "living")
    # The ZigBee sensor in the living room's area is suggested and named.
    assert living_step["suggested"] == {"temperature": zha_t.entity_id}
    assert "Aqara living (Living Room)" in living_step["zigbee"]

    assert result["step_id"] == "outdoor"
    result = await hass.config_entries.flow.async_configure(
        result["flow_id"],
        {
            "weather": "weather.home",
            "outdoor_sensors": ["sensor.garden_t"],
            "outdoor_priority": "weather",
        },
    )
    assert result["type"] is FlowResultType.CREATE_ENTRY
    assert result["title"] == "Altbau flat, Brandenburger Vorstadt, Potsdam"
    assert result["data"] == {CONF_HOME: HOME_CUSTOM, CONF_BUNDLE_PATH: "flat"}
    options = result["options"]
    assert options["bindings"] == {
        "living": {"temperature": zha_t.entity_id},
        "kitchen": {"temperature": "sensor.kitchen_t"},
    }
    assert options["zigbee"] == {zha_t.entity_id: "00:15:8d:00:00:00:00:01"}
    assert options["outdoor"] == ["weather.home", "sensor.garden_t"]
    assert options["simulated"] is False
    assert result["result"].unique_id == "custom:flat"
    await hass.async_block_till_done()


async def test_example_home_with_own_sensors(hass: HomeAssistant) -> None:
    hass.states.async_set("sensor.hall_t", "20", {"device_class": "temperature"})
    result = await hass.config_entries.flow.async_init(
        DOMAIN, context={"source": config_entries.SOURCE_USER}
    )
    result = await hass.config_entries.flow.async_configure(
        result["flow_id"], {CONF_HOME: HOME_EXAMPLE}
    )
    result = await hass.config_entries.flow.async_configure(result["flow_id"], {"simulated": False})
    result, _ = await walk_sensor_steps(hass, result, {"hall": {"temperature": "sensor.hall_t"}})
    result = await hass.config_entries.flow.async_configure(
        result["flow_id"], {"outdoor_priority": "sensors"}
    )
    assert result["type"] is FlowResultType.CREATE_ENTRY
    assert result["options"]["bindings"] == {"hall": {"temperature": "sensor.hall_t"}}
    assert result["options"]["outdoor"] == []
    await hass.async_block_till_done()


async def test_reconfigure_keeps_bindings_of_sensors_that_remain(
    hass: HomeAssistant, make_bundle: Callable[..., Path]
) -> None:
    make_bundle("flat")
    rebuilt = make_bundle("flat-2026")
    entry = MockConfigEntry(
        domain=DOMAIN,
        unique_id="custom:flat",
        data={CONF_HOME: HOME_CUSTOM, CONF_BUNDLE_PATH: "flat"},
        options={
            "bindings": {"hall": {"temperature": "sensor.a"}, "attic": {"temperature": "sensor.b"}},
            "calibration": {"hall": {"temperature": 0.2}, "attic": {"temperature": -1.0}},
        },
    )
    entry.add_to_hass(hass)
    assert await hass.config_entries.async_setup(entry.entry_id)
    await hass.async_block_till_done()

    result = await entry.start_reconfigure_flow(hass)
    assert result["step_id"] == "reconfigure"
    broken = await hass.config_entries.flow.async_configure(
        result["flow_id"], {CONF_HOME: HOME_CUSTOM, CONF_BUNDLE_PATH: "nowhere"}
    )
    assert broken["errors"] == {"base": "bundle_not_found"}
    result = await hass.config_entries.flow.async_configure(
        result["flow_id"], {CONF_HOME: HOME_CUSTOM, CONF_BUNDLE_PATH: "flat-2026"}
    )
    assert result["type"] is FlowResultType.ABORT
    assert result["reason"] == "reconfigure_successful"
    await hass.async_block_till_done()
    assert entry.data[CONF_BUNDLE_PATH] == "flat-2026"
    assert entry.unique_id == "custom:flat-2026"
    assert entry.options["bindings"] == {"hall": {"temperature": "sensor.a"}}
    assert entry.options["calibration"] == {"hall": {"temperature": 0.2}}
    assert entry.runtime_data.bundle_dir == rebuilt.resolve()


@pytest.mark.parametrize(
    ("bundle_path", "error"),
    [
        ("nothing-here", "bundle_not_found"),
        ("../../etc", "bundle_path_outside"),
        ("   ", "bundle_path_required"),
        ("no-manifest", "bundle_not_found"),
    ],
)
async def test_custom_bundle_errors_keep_the_form(
    hass: HomeAssistant, config_dir: Path, bundle_path: str, error: str
) -> None:
    (config_dir / "roomcanvas" / "no-manifest").mkdir(parents=True)
    result = await hass.config_entries.flow.async_init(
        DOMAIN, context={"source": config_entries.SOURCE_USER}
    )
    result = await hass.config_entries.flow.async_configure(
        result["flow_id"], {CONF_HOME: HOME_CUSTOM}
    )
    result = await hass.config_entries.flow.async_configure(
        result["flow_id"], {CONF_BUNDLE_PATH: bundle_path}
    )
    assert result["type"] is FlowResultType.FORM
    assert result["step_id"] == "custom"
    assert result["errors"] == {"base": error}
    # The form keeps what the user typed, so nothing they entered is lost.
    suggested = {
        str(key): key.description["suggested_value"] for key in result["data_schema"].schema
    }
    assert suggested == {CONF_BUNDLE_PATH: bundle_path}


async def test_a_bundle_without_sensors_goes_straight_to_the_outdoor_step(
    hass: HomeAssistant, make_bundle: Callable[..., Path]
) -> None:
    bundle = make_bundle("bare")
    manifest = bundle / "bundle.json"
    document = json.loads(manifest.read_text())
    document["sensors"] = []
    manifest.write_text(json.dumps(document))
    hass.states.async_set("weather.home", "sunny", {"temperature": 3})
    result = await hass.config_entries.flow.async_init(
        DOMAIN, context={"source": config_entries.SOURCE_USER}
    )
    result = await hass.config_entries.flow.async_configure(
        result["flow_id"], {CONF_HOME: HOME_CUSTOM}
    )
    result = await hass.config_entries.flow.async_configure(
        result["flow_id"], {CONF_BUNDLE_PATH: "bare"}
    )
    assert result["type"] is FlowResultType.FORM
    assert result["step_id"] == "outdoor"


async def test_a_flow_left_open_does_not_block_a_new_one(
    hass: HomeAssistant, example_bundle: Path
) -> None:
    # A first attempt, left at its second step (a tab closed) ...
    abandoned = await hass.config_entries.flow.async_init(
        DOMAIN, context={"source": config_entries.SOURCE_USER}
    )
    abandoned = await hass.config_entries.flow.async_configure(
        abandoned["flow_id"], {CONF_HOME: HOME_EXAMPLE}
    )
    assert abandoned["step_id"] == "example"
    # ... and the next one goes through, past the step the first one stopped at.
    result = await hass.config_entries.flow.async_init(
        DOMAIN, context={"source": config_entries.SOURCE_USER}
    )
    result = await hass.config_entries.flow.async_configure(
        result["flow_id"], {CONF_HOME: HOME_EXAMPLE}
    )
    assert result["type"] is FlowResultType.FORM
    assert result["step_id"] == "example"
    result = await hass.config_entries.flow.async_configure(result["flow_id"], {"simulated": True})
    assert result["type"] is FlowResultType.CREATE_ENTRY
    await hass.async_block_till_done()
    # The home exists now: the first attempt is gone rather than making a second one.
    assert not [
        flow
        for flow in hass.config_entries.flow.async_progress()
        if flow["flow_id"] == abandoned["flow_id"]
    ]


def _truncate(bundle: Path, name: str) -> None:
    data = (bundle / name).read_bytes()
    replace_file(bundle, name, data[: len(data) // 2])


@pytest.mark.parametrize(
    ("damage", "file", "problem"),
    [
        (
            lambda b: edit_manifest(b, lambda d: d["openings"][0].update(rooms=[None, "attic"])),
            "bundle.json",
            "opening 'front-door' names unknown room 'attic'",
        ),
        (lambda b: _truncate(b, "model.glb"), "model.glb", "truncated"),
        (
            lambda b: _truncate(b, "distances-hall.png"),
            "distances-hall.png",
            "cannot be decoded as a PNG image",
        ),
    ],
    ids=["reference", "model", "distance image"],
)
async def test_a_damaged_bundle_is_a_form_error_naming_the_file_and_the_problem(
    hass: HomeAssistant,
    make_bundle: Callable[..., Path],
    damage: Callable[[Path], None],
    file: str,
    problem: str,
) -> None:
    damage(make_bundle("flat"))
    result = await hass.config_entries.flow.async_init(
        DOMAIN, context={"source": config_entries.SOURCE_USER}
    )
    result = await hass.config_entries.flow.async_configure(
        result["flow_id"], {CONF_HOME: HOME_CUSTOM}
    )
    result = await hass.config_entries.flow.async_configure(
        result["flow_id"], {CONF_BUNDLE_PATH: "flat"}
    )
    assert result["type"] is FlowResultType.FORM
    assert result["step_id"] == "custom"
    assert result["errors"] == {"base": "bundle_invalid"}
    detail = result["description_placeholders"]["detail"]
    assert f"flat/{file}" in detail
    assert problem in detail
    assert not hass.config_entries.async_entries(DOMAIN)
