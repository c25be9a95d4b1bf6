"""RoomCanvas: the climate of a home in 3D, inside Home Assistant."""

from __future__ import annotations

from pathlib import Path

from homeassistant.core import HomeAssistant
from homeassistant.exceptions import ConfigEntryNotReady

from .bundle_location import BundleLocationError, resolve_bundle_dir
from .const import CONF_BUNDLE_PATH, CONF_HOME, DOMAIN
from .data import RoomCanvasConfigEntry, RoomCanvasData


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
    return True


async def async_unload_entry(hass: HomeAssistant, entry: RoomCanvasConfigEntry) -> bool:
    """Unload a RoomCanvas config entry."""
    return True
