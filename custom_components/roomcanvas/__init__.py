"""RoomCanvas: the climate of a home in 3D, inside Home Assistant."""

from __future__ import annotations

import logging
from pathlib import Path

from homeassistant.core import HomeAssistant
from homeassistant.exceptions import ConfigEntryError, ConfigEntryNotReady
from homeassistant.helpers import config_validation as cv
from homeassistant.helpers import issue_registry as ir
from homeassistant.helpers.typing import ConfigType
from homeassistant.util.hass_dict import HassKey

from .bundle import BundleError, load_bundle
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
from .views import BundleFileView
from .websocket import async_register_websocket_commands

_LOGGER = logging.getLogger(__name__)

CONFIG_SCHEMA = cv.config_entry_only_config_schema(DOMAIN)

_SET_UP: HassKey[bool] = HassKey(f"{DOMAIN}_set_up")


def bundle_issue_id(entry: RoomCanvasConfigEntry) -> str:
    """Return the repair issue id for an entry whose bundle cannot be used."""
    return f"bundle_{entry.entry_id}"


async def async_setup(hass: HomeAssistant, config: ConfigType) -> bool:
    """Serve the card, the bundle files and the websocket commands; homes come from entries."""
    if not hass.data.get(_SET_UP):
        await async_register_card_static_path(hass)
        hass.http.register_view(BundleFileView())
        async_register_websocket_commands(hass)
        hass.data[_SET_UP] = True
    return True


async def async_setup_entry(hass: HomeAssistant, entry: RoomCanvasConfigEntry) -> bool:
    """Set up a RoomCanvas home from a config entry."""
    issue_id = bundle_issue_id(entry)
    try:
        bundle_dir = await hass.async_add_executor_job(
            resolve_bundle_dir,
            Path(hass.config.config_dir),
            entry.data[CONF_HOME],
            entry.data.get(CONF_BUNDLE_PATH),
        )
    except BundleLocationError as err:
        _raise_bundle_issue(hass, entry, issue_id, "bundle_missing", err.detail)
        raise ConfigEntryNotReady(
            translation_domain=DOMAIN,
            translation_key="bundle_unavailable",
            translation_placeholders={"detail": err.detail},
        ) from err
    try:
        bundle = await hass.async_add_executor_job(load_bundle, bundle_dir)
    except BundleError as err:
        _raise_bundle_issue(hass, entry, issue_id, "bundle_invalid", str(err))
        raise ConfigEntryError(
            translation_domain=DOMAIN,
            translation_key="bundle_invalid",
            translation_placeholders={"detail": str(err)},
        ) from err
    ir.async_delete_issue(hass, DOMAIN, issue_id)
    entry.runtime_data = RoomCanvasData(bundle=bundle, options=dict(entry.options))
    await _async_register_card(hass)
    return True


def _raise_bundle_issue(
    hass: HomeAssistant, entry: RoomCanvasConfigEntry, issue_id: str, key: str, detail: str
) -> None:
    ir.async_create_issue(
        hass,
        DOMAIN,
        issue_id,
        is_fixable=False,
        severity=ir.IssueSeverity.ERROR,
        translation_key=key,
        translation_placeholders={"title": entry.title, "detail": detail},
    )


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
    """Remove the entry's repair issues, and the card's resource with the last entry."""
    ir.async_delete_issue(hass, DOMAIN, bundle_issue_id(entry))
    others = [e for e in hass.config_entries.async_entries(DOMAIN) if e.entry_id != entry.entry_id]
    if not others:
        await async_remove_card_resource(hass)
