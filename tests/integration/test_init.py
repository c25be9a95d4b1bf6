"""Setting up and unloading a config entry."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from homeassistant.config_entries import ConfigEntryState
from homeassistant.core import HomeAssistant
from homeassistant.helpers import issue_registry as ir
from pytest_homeassistant_custom_component.common import MockConfigEntry

from custom_components.roomcanvas.const import CONF_BUNDLE_PATH, CONF_HOME, DOMAIN, HOME_CUSTOM


def custom_entry(bundle_path: str) -> MockConfigEntry:
    return MockConfigEntry(
        domain=DOMAIN,
        unique_id=f"custom:{bundle_path}",
        data={CONF_HOME: HOME_CUSTOM, CONF_BUNDLE_PATH: bundle_path},
    )


async def test_setup_and_unload(hass: HomeAssistant, make_bundle: Callable[..., Path]) -> None:
    bundle = make_bundle("flat")
    entry = custom_entry("flat")
    entry.add_to_hass(hass)

    assert await hass.config_entries.async_setup(entry.entry_id)
    await hass.async_block_till_done()
    assert entry.state is ConfigEntryState.LOADED
    assert entry.runtime_data.bundle_dir == bundle.resolve()

    assert await hass.config_entries.async_unload(entry.entry_id)
    await hass.async_block_till_done()
    assert entry.state is ConfigEntryState.NOT_LOADED


async def test_missing_bundle_retries_setup(hass: HomeAssistant, config_dir: Path) -> None:
    entry = custom_entry("gone")
    entry.add_to_hass(hass)
    assert not await hass.config_entries.async_setup(entry.entry_id)
    await hass.async_block_till_done()
    assert entry.state is ConfigEntryState.SETUP_RETRY
    assert "cannot be read" in (entry.reason or "")
    # Told once, as the entry's reason: no repair issue besides.
    assert ir.async_get(hass).issues == {}
