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
