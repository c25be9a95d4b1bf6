"""Keeping an entry's bindings right as the user's Home Assistant changes.

- A bound entity renamed in Home Assistant: the binding follows the new entity id.
- A bound ZHA entity gone (a re-paired device gets new entities): it is found again by its
  device's IEEE address, remembered when it was bound.
- A bound entity that no longer exists at all: a repair issue names it.
"""

from __future__ import annotations

from typing import Any

from homeassistant.core import CALLBACK_TYPE, Event, HomeAssistant, callback
from homeassistant.helpers import entity_registry as er
from homeassistant.helpers import issue_registry as ir
from homeassistant.helpers.start import async_at_started

from .binding_candidates import find_zigbee_entity
from .bindings import rename_entity
from .const import CONF_BINDINGS, CONF_OUTDOOR, CONF_ZIGBEE, DOMAIN
from .data import RoomCanvasConfigEntry, async_update_options_and_reload


def missing_issue_id(entry: RoomCanvasConfigEntry) -> str:
    """Return the repair issue id for an entry's bound entities that no longer exist."""
    return f"missing_entities_{entry.entry_id}"


def refind_zigbee_bindings(hass: HomeAssistant, options: dict[str, Any]) -> dict[str, Any] | None:
    """Return options with gone ZHA entities replaced by their device's current ones, or None."""
    registry = er.async_get(hass)
    zigbee: dict[str, str] = dict(options.get(CONF_ZIGBEE, {}))
    bindings: dict[str, dict[str, str]] = {
        sid: dict(per) for sid, per in options.get(CONF_BINDINGS, {}).items()
    }
    changed = False
    for per_quantity in bindings.values():
        for quantity, entity_id in list(per_quantity.items()):
            ieee = zigbee.get(entity_id)
            if ieee is None or registry.async_get(entity_id) is not None:
                continue
            found = find_zigbee_entity(hass, ieee, quantity)
            if found is not None and found != entity_id:
                per_quantity[quantity] = found
                zigbee[found] = zigbee.pop(entity_id, ieee)
                changed = True
    if not changed:
        return None
    return {**options, CONF_BINDINGS: bindings, CONF_ZIGBEE: zigbee}


def renamed_options(options: dict[str, Any], old: str, new: str) -> dict[str, Any] | None:
    """Return options with an entity id renamed in bindings, outdoor sources and ZHA map."""
    bindings = options.get(CONF_BINDINGS, {})
    outdoor = list(options.get(CONF_OUTDOOR, []))
    zigbee = dict(options.get(CONF_ZIGBEE, {}))
    used = any(old in per.values() for per in bindings.values()) or old in outdoor
    if not used:
        return None
    if old in zigbee:
        zigbee[new] = zigbee.pop(old)
    return {
        **options,
        CONF_BINDINGS: rename_entity(bindings, old, new),
        CONF_OUTDOOR: [new if e == old else e for e in outdoor],
        CONF_ZIGBEE: zigbee,
    }


@callback
def async_follow_renames(hass: HomeAssistant, entry: RoomCanvasConfigEntry) -> CALLBACK_TYPE:
    """Update the entry's bindings when a bound entity is renamed, and reload it."""

    @callback
    def on_registry_update(event: Event[er.EventEntityRegistryUpdatedData]) -> None:
        data = event.data
        if data["action"] != "update" or "old_entity_id" not in data:
            return
        new_options = renamed_options(dict(entry.options), data["old_entity_id"], data["entity_id"])
        if new_options is not None:
            async_update_options_and_reload(hass, entry, new_options)

    return hass.bus.async_listen(er.EVENT_ENTITY_REGISTRY_UPDATED, on_registry_update)


@callback
def async_watch_missing(hass: HomeAssistant, entry: RoomCanvasConfigEntry) -> CALLBACK_TYPE:
    """Once Home Assistant has started, raise a repair issue for bound entities that are gone."""

    @callback
    def check(_hass: HomeAssistant) -> None:
        registry = er.async_get(hass)
        bound = {e for per in entry.runtime_data.runtime.bindings.values() for e in per.values()}
        bound |= set(entry.runtime_data.options.outdoor)
        missing = sorted(
            e for e in bound if hass.states.get(e) is None and registry.async_get(e) is None
        )
        if missing:
            ir.async_create_issue(
                hass,
                DOMAIN,
                missing_issue_id(entry),
                is_fixable=False,
                severity=ir.IssueSeverity.WARNING,
                translation_key="missing_entities",
                translation_placeholders={"title": entry.title, "entities": ", ".join(missing)},
            )
        else:
            ir.async_delete_issue(hass, DOMAIN, missing_issue_id(entry))

    return async_at_started(hass, check)
