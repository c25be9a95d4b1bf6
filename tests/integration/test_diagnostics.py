"""Diagnostics explain a home's values without giving its floor plan away."""

from __future__ import annotations

import json
from collections.abc import Callable
from pathlib import Path
from typing import Any

from homeassistant.core import HomeAssistant
from pytest_homeassistant_custom_component.common import MockConfigEntry
from pytest_homeassistant_custom_component.components.diagnostics import (
    get_diagnostics_for_config_entry,
)

from custom_components.roomcanvas.const import (
    CONF_BINDINGS,
    CONF_BUNDLE_PATH,
    CONF_CALIBRATION,
    CONF_HOME,
    DOMAIN,
    HOME_CUSTOM,
)


async def test_diagnostics(
    hass: HomeAssistant, make_bundle: Callable[..., Path], hass_client: Any
) -> None:
    bundle = make_bundle("secret-flat")
    hass.states.async_set("sensor.hall_t", "20.5", {"unit_of_measurement": "°C"})
    entry = MockConfigEntry(
        domain=DOMAIN,
        title="Our flat at Secret Street 5",
        unique_id="custom:secret-flat",
        data={CONF_HOME: HOME_CUSTOM, CONF_BUNDLE_PATH: "secret-flat"},
        options={CONF_BINDINGS: {"hall": {"temperature": "sensor.hall_t"}}},
    )
    entry.add_to_hass(hass)
    assert await hass.config_entries.async_setup(entry.entry_id)
    await hass.async_block_till_done()

    result = await get_diagnostics_for_config_entry(hass, hass_client, entry)
    assert result["sources"]["sensor.hall_t"]["state"] == "20.5"
    assert result["rooms"]["temperature"]["hall"]["value"] == 20.5
    # The hall's front door is its boundary; no outdoor value is known, so it adds nothing.
    assert result["rooms"]["temperature"]["hall"]["boundary"] is None
    assert result["window_rule"] == "boundary"
    assert result["entry"]["options"]["bindings"] == {"hall": {"temperature": "sensor.hall_t"}}
    assert result["bundle"]["location"] == {
        "latitude": "**REDACTED**",
        "longitude": "**REDACTED**",
        "elevation": "**REDACTED**",
    }
    text = json.dumps(result)
    document = json.loads((bundle / "bundle.json").read_text(encoding="utf-8"))
    # Nothing of the plan itself: no outline, no position, no address, no folder.
    assert "Secret Street" not in text
    assert "secret-flat" not in text
    assert str(document["rooms"][0]["polygon"][0][0]) not in text or "polygon" not in text
    assert "polygon" not in text
    assert "position" not in text
    assert str(document["location"]["latitude"]) not in text


async def test_diagnostics_show_offsets_and_a_running_calibration(
    hass: HomeAssistant, make_bundle: Callable[..., Path], hass_client: Any
) -> None:
    make_bundle("flat")
    hass.states.async_set("sensor.hall_t", "20.5", {"unit_of_measurement": "°C"})
    hass.states.async_set("sensor.living_t", "68.9", {"unit_of_measurement": "°F"})
    entry = MockConfigEntry(
        domain=DOMAIN,
        unique_id="custom:flat",
        data={CONF_HOME: HOME_CUSTOM, CONF_BUNDLE_PATH: "flat"},
        options={
            CONF_BINDINGS: {
                "hall": {"temperature": "sensor.hall_t"},
                "living": {"temperature": "sensor.living_t"},
            },
            CONF_CALIBRATION: {"hall": {"temperature": 0.3, "humidity": 0.0}},
        },
    )
    entry.add_to_hass(hass)
    assert await hass.config_entries.async_setup(entry.entry_id)
    await hass.async_block_till_done()

    result = await get_diagnostics_for_config_entry(hass, hass_client, entry)
    assert result["calibration"] == {
        "offsets": {"hall": {"temperature": 0.3}},
        "running": None,
        "last_result": None,
    }

    await hass.services.async_call(
        DOMAIN,
        "calibrate",
        {"config_entry_id": entry.entry_id, "quantities": ["temperature"], "duration": 30},
        blocking=True,
    )
    running = (await get_diagnostics_for_config_entry(hass, hass_client, entry))["calibration"][
        "running"
    ]
    assert running["quantities"]["temperature"] == {
        "hall": {"entity_id": "sensor.hall_t", "reports": 1, "last_value": 20.5},
        "living": {"entity_id": "sensor.living_t", "reports": 1, "last_value": 20.5},
    }
    assert running["ends"] > running["started"]

    await hass.services.async_call(
        DOMAIN, "cancel_calibration", {"config_entry_id": entry.entry_id}, blocking=True
    )
    calibration = (await get_diagnostics_for_config_entry(hass, hass_client, entry))["calibration"]
    assert calibration["running"] is None
    assert calibration["last_result"]["status"] == "cancelled"
