"""Bridges between the Home Assistant test plugin and a newer Home Assistant core.

Load it early, before the plugin's entry point:
``pytest -p homeassistant.const -p tests.ha_compat``. The newest plugin release (0.13.375) is made
for Home Assistant 2026.10; under 2026.12 it trips over two changes, which this module bridges:

- ``_clear_logger_overwrites`` moved from ``homeassistant.components.logger`` to its ``helpers``
  module (the plugin imports it from the package when its ``common`` module is imported);
- restore-state data split ``last_states`` into ``last_states_by_entity_id`` and
  ``last_states_by_entity_registry_id`` (the plugin's ``mock_restore_cache*`` write
  ``last_states``, which 2026.12 no longer reads).

Each bridge applies only where the core lacks what the plugin expects; with a core the plugin was
made for (such as 2025.4) this module changes nothing.
"""

from __future__ import annotations

from typing import Any

import homeassistant.components.logger as logger_component
from homeassistant.components.logger import helpers as logger_helpers
from homeassistant.helpers import entity_registry as er
from homeassistant.helpers import restore_state as rs


def _bridge_logger_overwrites() -> bool:
    name = "_clear_logger_overwrites"
    if hasattr(logger_component, name) or not hasattr(logger_helpers, name):
        return False
    setattr(logger_component, name, getattr(logger_helpers, name))
    return True


def _last_states(data: Any) -> dict[str, rs.StoredState]:
    """Every stored state by entity id, as ``last_states`` held them."""
    return {
        **{
            stored.state.entity_id: stored
            for stored in data.last_states_by_entity_registry_id.values()
        },
        **data.last_states_by_entity_id,
    }


def _set_last_states(data: Any, states: dict[str, rs.StoredState]) -> None:
    """Index stored states as Home Assistant's loader does: by registry entry when there is one.

    States of entities registered later move to the registry index when their entry is created,
    as they do after ``RestoreStateData.async_setup``.
    """
    registry = er.async_get(data.hass)
    data.last_states_by_entity_id = {}
    data.last_states_by_entity_registry_id = {}
    for entity_id, stored in states.items():
        if (entry := registry.async_get(entity_id)) is not None:
            stored.entity_registry_id = entry.id
            data.last_states_by_entity_registry_id[entry.id] = stored
        else:
            data.last_states_by_entity_id[entity_id] = stored
    if not getattr(data, "_ha_compat_listening", False):
        data.hass.bus.async_listen(
            er.EVENT_ENTITY_REGISTRY_UPDATED,
            data._async_entity_registry_entry_created,
            event_filter=rs._entity_registry_entry_created_filter,
        )
        data._ha_compat_listening = True


def _bridge_restore_state() -> bool:
    data_class: Any = rs.RestoreStateData
    # 2026.12 indexes stored states twice; before, one ``last_states`` (an instance attribute).
    if not hasattr(data_class, "_async_entity_registry_entry_created") or hasattr(
        data_class, "last_states"
    ):
        return False
    data_class.last_states = property(_last_states, _set_last_states)
    return True


BRIDGED: dict[str, bool] = {
    "logger._clear_logger_overwrites": _bridge_logger_overwrites(),
    "restore_state.last_states": _bridge_restore_state(),
}
