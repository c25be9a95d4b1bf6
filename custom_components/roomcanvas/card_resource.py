"""Serve the card's JavaScript and register it as a Lovelace resource.

The card's files are not private (they hold no user data), so they are served as a static path;
the entry module's URL carries a version derived from its content, so browsers fetch a new card
after an update and cache it otherwise. Lazy chunks have content hashes in their names.

In storage resource mode (the default) the resource is added, or updated in place when the version
changed, and removed with the last config entry. In YAML resource mode Home Assistant cannot add
resources, so a repair issue tells the user the exact lines to add.
"""

from __future__ import annotations

import hashlib
import logging
from typing import Any
from urllib.parse import urlsplit

from homeassistant.components.http import StaticPathConfig
from homeassistant.components.lovelace.const import LOVELACE_DATA
from homeassistant.core import HomeAssistant
from homeassistant.helpers import issue_registry as ir
from homeassistant.util.hass_dict import HassKey

from .const import DOMAIN, INTEGRATION_DIR

_LOGGER = logging.getLogger(__name__)

CARD_DIR = INTEGRATION_DIR / "frontend"
CARD_FILE = "roomcanvas-card.js"
#: Where the card's folder is served.
CARD_BASE_URL = "/roomcanvas_static"
CARD_PATH = f"{CARD_BASE_URL}/{CARD_FILE}"
ISSUE_YAML_RESOURCE = "card_resource_yaml"

_STATIC_REGISTERED: HassKey[bool] = HassKey(f"{DOMAIN}_static_registered")


def card_version() -> str:
    """Return a short content hash of the card's entry module (blocking: reads the file)."""
    digest = hashlib.sha256((CARD_DIR / CARD_FILE).read_bytes()).hexdigest()
    return digest[:12]


def card_url(version: str) -> str:
    """Return the card's versioned URL."""
    return f"{CARD_PATH}?v={version}"


async def async_register_card_static_path(hass: HomeAssistant) -> None:
    """Serve the card's folder once per Home Assistant run."""
    if hass.data.get(_STATIC_REGISTERED):
        return
    await hass.http.async_register_static_paths(
        [StaticPathConfig(CARD_BASE_URL, str(CARD_DIR), cache_headers=True)]
    )
    hass.data[_STATIC_REGISTERED] = True


def _is_ours(item: dict[str, Any]) -> bool:
    return urlsplit(str(item.get("url", ""))).path == CARD_PATH


def _resources(hass: HomeAssistant) -> Any:
    data = hass.data.get(LOVELACE_DATA)
    return None if data is None else data.resources


async def async_ensure_card_resource(hass: HomeAssistant, url: str) -> None:
    """Make the card a Lovelace resource at ``url``, or raise a repair issue in YAML mode."""
    resources = _resources(hass)
    if resources is None:
        _LOGGER.debug("Lovelace is not loaded; the card resource is not registered")
        return
    if not hasattr(resources, "async_create_item"):
        # YAML resource mode: the user's configuration lists the resources.
        if any(item.get("url") == url for item in resources.async_items() or []):
            ir.async_delete_issue(hass, DOMAIN, ISSUE_YAML_RESOURCE)
            return
        ir.async_create_issue(
            hass,
            DOMAIN,
            ISSUE_YAML_RESOURCE,
            is_fixable=False,
            severity=ir.IssueSeverity.WARNING,
            translation_key=ISSUE_YAML_RESOURCE,
            translation_placeholders={"url": url},
        )
        return
    if not resources.loaded:
        # Load before writing, or the users' own resources would be overwritten.
        await resources.async_load()
        resources.loaded = True
    ours = [item for item in resources.async_items() if _is_ours(item)]
    if not ours:
        await resources.async_create_item({"res_type": "module", "url": url})
        return
    first, *duplicates = ours
    if first.get("url") != url or first.get("type") != "module":
        await resources.async_update_item(first["id"], {"res_type": "module", "url": url})
    for item in duplicates:
        await resources.async_delete_item(item["id"])


async def async_remove_card_resource(hass: HomeAssistant) -> None:
    """Remove the card's Lovelace resource (storage mode) and the YAML-mode repair issue."""
    ir.async_delete_issue(hass, DOMAIN, ISSUE_YAML_RESOURCE)
    resources = _resources(hass)
    if resources is None or not hasattr(resources, "async_delete_item"):
        return
    if not resources.loaded:
        await resources.async_load()
        resources.loaded = True
    for item in [item for item in resources.async_items() if _is_ours(item)]:
        await resources.async_delete_item(item["id"])
