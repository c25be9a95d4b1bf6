"""RoomCanvas: the climate of a home in 3D, inside Home Assistant."""

from __future__ import annotations

import logging
from pathlib import Path

from homeassistant.core import HomeAssistant
from homeassistant.exceptions import ConfigEntryNotReady
from homeassistant.helpers import config_validation as cv
from homeassistant.helpers.typing import ConfigType

from .bundle_location import BundleLocationError, resolve_bundle_dir
from .card_resource import (
    async_ensure_card_resource,
    async_register_card_static_path,
    async_remove_card_resource,
    card_url,
    card_version,
)
from .const import CONF_BUNDLE_PATH, CONF_HOME, DOMAIN
from .data import RoomCanvasConfigEntry, RoomCanvasData

_LOGGER = logging.getLogger(__name__)

CONFIG_SCHEMA = cv.config_entry_only_config_schema(DOMAIN)


async def async_setup(hass: HomeAssistant, config: ConfigType) -> bool:
    """Serve the card's JavaScript; homes are set up from config entries."""
    await async_register_card_static_path(hass)
    return True


async def async_setup_entry(hass: HomeAssistant, entry: RoomCanvasConfigEntry) -> bool:
    """Set up a RoomCanvas home from a config entry."""
    try:
        bundle_dir = await hass.async_add_executor_job(
            resolve_bundle_dir,
            Path(hass.config.config_dir),
            entry.data[CONF_HOME],
            entry.data.get(CONF_BUNDLE_PATH),
        )
    except BundleLocationError as err:
        raise ConfigEntryNotReady(
            translation_domain=DOMAIN,
            translation_key="bundle_unavailable",
            translation_placeholders={"detail": err.detail},
        ) from err
    entry.runtime_data = RoomCanvasData(bundle_dir=bundle_dir)
    await _async_register_card(hass)
    return True


async def _async_register_card(hass: HomeAssistant) -> None:
    try:
        version = await hass.async_add_executor_job(card_version)
    except OSError:
        _LOGGER.exception("The card's JavaScript is missing from the integration; reinstall it")
        return
    await async_ensure_card_resource(hass, card_url(version))


async def async_unload_entry(hass: HomeAssistant, entry: RoomCanvasConfigEntry) -> bool:
    """Unload a RoomCanvas config entry."""
    return True


async def async_remove_entry(hass: HomeAssistant, entry: RoomCanvasConfigEntry) -> None:
    """Remove the card's dashboard resource with the last RoomCanvas entry."""
    others = [e for e in hass.config_entries.async_entries(DOMAIN) if e.entry_id != entry.entry_id]
    if not others:
        await async_remove_card_resource(hass)
