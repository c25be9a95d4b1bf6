"""Bindings follow renamed entities, re-paired ZigBee devices, and name what is gone."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from homeassistant.config_entries import ConfigEntryState
from homeassistant.core import HomeAssistant
from homeassistant.helpers import device_registry as dr
from homeassistant.helpers import entity_registry as er
from homeassistant.helpers import issue_registry as ir
from pytest_homeassistant_custom_component.common import MockConfigEntry

from custom_components.roomcanvas.const import (
    CONF_BINDINGS,
    CONF_BUNDLE_PATH,
    CONF_HOME,
    CONF_OUTDOOR,
    CONF_ZIGBEE,
    DOMAIN,
    HOME_CUSTOM,
)
from custom_components.roomcanvas.maintenance import renamed_options

IEEE = "00:15:8d:00:00:00:00:07"


def home_entry(options: dict[str, object]) -> MockConfigEntry:
    return MockConfigEntry(
        domain=DOMAIN,
        title="Flat",
        unique_id="custom:flat",
        data={CONF_HOME: HOME_CUSTOM, CONF_BUNDLE_PATH: "flat"},
        options=options,
    )


def test_renames_reach_bindings_outdoor_sources_and_the_zigbee_map() -> None:
    options = {
        CONF_BINDINGS: {"hall": {"temperature": "sensor.old"}},
        CONF_OUTDOOR: ["sensor.old_out", "weather.home"],
        CONF_ZIGBEE: {"sensor.old": IEEE},
    }
    renamed = renamed_options(options, "sensor.old", "sensor.new")
    assert renamed is not None
    assert renamed[CONF_BINDINGS] == {"hall": {"temperature": "sensor.new"}}
    assert renamed[CONF_ZIGBEE] == {"sensor.new": IEEE}
    outdoor = renamed_options(options, "sensor.old_out", "sensor.new_out")
    assert outdoor is not None
    assert outdoor[CONF_OUTDOOR] == ["sensor.new_out", "weather.home"]
    assert renamed_options(options, "sensor.unrelated", "sensor.x") is None


async def test_a_renamed_entity_stays_bound(
    hass: HomeAssistant, make_bundle: Callable[..., Path]
) -> None:
    make_bundle("flat")
    registry = er.async_get(hass)
    thermometer = registry.async_get_or_create(
        "sensor", "demo", "t1", suggested_object_id="hall_t", original_device_class="temperature"
    )
    hass.states.async_set(thermometer.entity_id, "20.5", {"unit_of_measurement": "°C"})
    entry = home_entry({CONF_BINDINGS: {"hall": {"temperature": thermometer.entity_id}}})
    entry.add_to_hass(hass)
    assert await hass.config_entries.async_setup(entry.entry_id)
    await hass.async_block_till_done()

    registry.async_update_entity(thermometer.entity_id, new_entity_id="sensor.hallway")
    await hass.async_block_till_done()
    assert entry.options[CONF_BINDINGS] == {"hall": {"temperature": "sensor.hallway"}}
    assert entry.state is ConfigEntryState.LOADED
    hass.states.async_set("sensor.hallway", "19.0", {"unit_of_measurement": "°C"})
    await hass.async_block_till_done()
    hall = registry.async_get_entity_id("sensor", DOMAIN, "custom:flat:hall:temperature")
    assert hall is not None
    assert float(hass.states.get(hall).state) == 19.0


async def test_a_repaired_zigbee_device_is_found_by_its_address(
    hass: HomeAssistant, make_bundle: Callable[..., Path]
) -> None:
    make_bundle("flat")
    zha = MockConfigEntry(domain="zha")
    zha.add_to_hass(hass)
    device = dr.async_get(hass).async_get_or_create(
        config_entry_id=zha.entry_id, connections={("zigbee", IEEE)}, name="Hall sensor"
    )
    new = er.async_get(hass).async_get_or_create(
        "sensor", "zha", f"{IEEE}-new", device_id=device.id, original_device_class="temperature"
    )
    entry = home_entry(
        {
            CONF_BINDINGS: {"hall": {"temperature": "sensor.gone_after_repairing"}},
            CONF_ZIGBEE: {"sensor.gone_after_repairing": IEEE},
        }
    )
    entry.add_to_hass(hass)
    assert await hass.config_entries.async_setup(entry.entry_id)
    await hass.async_block_till_done()
    assert entry.options[CONF_BINDINGS] == {"hall": {"temperature": new.entity_id}}
    assert entry.options[CONF_ZIGBEE] == {new.entity_id: IEEE}
    assert entry.runtime_data.runtime.bindings == {"hall": {"temperature": new.entity_id}}


async def test_entities_that_are_gone_raise_a_repair_issue(
    hass: HomeAssistant, make_bundle: Callable[..., Path]
) -> None:
    make_bundle("flat")
    hass.states.async_set("sensor.here", "20", {"unit_of_measurement": "°C"})
    entry = home_entry(
        {
            CONF_BINDINGS: {
                "hall": {"temperature": "sensor.here"},
                "wc": {"temperature": "sensor.gone"},
            },
            CONF_OUTDOOR: ["weather.gone"],
        }
    )
    entry.add_to_hass(hass)
    assert await hass.config_entries.async_setup(entry.entry_id)
    await hass.async_block_till_done()
    issue = ir.async_get(hass).async_get_issue(DOMAIN, f"missing_entities_{entry.entry_id}")
    assert issue is not None
    assert issue.translation_placeholders == {
        "title": "Flat",
        "entities": "sensor.gone, weather.gone",
    }
    assert await hass.config_entries.async_remove(entry.entry_id)
    assert ir.async_get(hass).async_get_issue(DOMAIN, f"missing_entities_{entry.entry_id}") is None
