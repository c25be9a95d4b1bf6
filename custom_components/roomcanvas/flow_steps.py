"""Steps shared by RoomCanvas's config and options flows: binding the bundle's sensors.

``sensor`` (one step per bundle sensor: an entity per quantity, suggested by area, ZigBee first)
and ``outdoor`` (the outdoor sources besides the bundle's outdoor sensors).
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import voluptuous as vol
from homeassistant.config_entries import ConfigFlowResult
from homeassistant.core import HomeAssistant
from homeassistant.helpers import entity_registry as er
from homeassistant.helpers.selector import EntitySelector, EntitySelectorConfig

from .binding_candidates import QUANTITY_DEVICE_CLASSES, find_candidates
from .bindings import Candidate, SensorSlot, suggest_bindings
from .bundle import Bundle
from .bundle_location import BundleLocationError
from .bundle_model import Home, parse_home
from .const import CONF_BUNDLE_PATH, CONF_HOME, CONF_OUTDOOR, DOMAIN, HOME_CUSTOM
from .flow_schemas import (
    CONF_OUTDOOR_PRIORITY,
    CONF_OUTDOOR_SENSORS,
    CONF_WEATHER,
    PRIORITY_SENSORS,
    PRIORITY_WEATHER,
    checked_bundle,
    found_bundles,
    location_data,
    location_schema,
    outdoor_schema,
    outdoor_sources,
    sensor_slots,
)
from .ids import entry_unique_id


@dataclass(frozen=True, slots=True)
class BundleChoice:
    """A checked bundle that a location form chose: the entry's data and unique id for it."""

    bundle: Bundle
    home: Home
    data: dict[str, Any]
    unique_id: str


async def async_check_location(hass: HomeAssistant, user_input: dict[str, Any]) -> BundleChoice:
    """Check the bundle a location form's answers name; raise BundleLocationError."""
    home = user_input[CONF_HOME]
    path = user_input.get(CONF_BUNDLE_PATH) if home == HOME_CUSTOM else None
    bundle = await hass.async_add_executor_job(
        checked_bundle, Path(hass.config.config_dir), home, path
    )
    return BundleChoice(
        bundle, parse_home(bundle.document), location_data(home, path), entry_unique_id(home, path)
    )


class BindingSteps(ABC):
    """The ``sensor`` and ``outdoor`` steps, shared by the config and the options flows."""

    hass: HomeAssistant
    bundle: Bundle
    bindings: dict[str, dict[str, str]]
    zigbee: dict[str, str]
    settings: dict[str, Any]
    _slots: list[SensorSlot]
    _slot_index: int
    _candidates: list[Candidate]
    _suggested: dict[str, dict[str, str]]

    def _start_binding(self, bundle: Bundle, current: dict[str, dict[str, str]]) -> None:
        self.bundle = bundle
        self._slots = sensor_slots(parse_home(bundle.document))
        self._slot_index = 0
        self._candidates = find_candidates(self.hass)
        suggested = suggest_bindings(self._slots, self._candidates)
        self._suggested = {
            sid: {**suggested.get(sid, {}), **current.get(sid, {})}
            for sid in {*suggested, *current}
        }
        self.bindings = {}
        self.zigbee = {}

    def _own_entities(self) -> list[str]:
        """RoomCanvas's own entities (room means, outside values, simulated sensors): never a
        source of a home."""
        registry = er.async_get(self.hass)
        return sorted(e.entity_id for e in registry.entities.values() if e.platform == DOMAIN)

    def _sensor_schema(self, slot: SensorSlot) -> vol.Schema:
        fields: dict[Any, Any] = {}
        suggestion = self._suggested.get(slot.sensor_id, {})
        own = self._own_entities()
        for quantity in slot.quantities:
            domain, classes = QUANTITY_DEVICE_CLASSES[quantity]
            key = vol.Optional(quantity, description={"suggested_value": suggestion.get(quantity)})
            fields[key] = EntitySelector(
                EntitySelectorConfig(
                    domain=domain, device_class=sorted(classes), exclude_entities=own
                )
            )
        return vol.Schema(fields)

    async def async_step_sensor(self, user_input: dict[str, Any] | None = None) -> ConfigFlowResult:
        """Bind one bundle sensor: an entity per quantity it measures."""
        if self._slot_index >= len(self._slots):
            # A bundle without (more) sensors: only the outdoor sources are left to choose.
            return await self.async_step_outdoor()
        slot = self._slots[self._slot_index]
        errors: dict[str, str] = {}
        if user_input is not None:
            chosen = {q: e for q, e in user_input.items() if e and q in slot.quantities}
            missing = [e for e in chosen.values() if self.hass.states.get(e) is None]
            if missing:
                errors["base"] = "entity_not_found"
            else:
                if chosen:
                    self.bindings[slot.sensor_id] = chosen
                by_entity = {c.entity_id: c for c in self._candidates}
                for entity_id in chosen.values():
                    candidate = by_entity.get(entity_id)
                    if candidate is not None and candidate.ieee:
                        self.zigbee[entity_id] = candidate.ieee
                self._slot_index += 1
                if self._slot_index < len(self._slots):
                    return await self.async_step_sensor()
                return await self.async_step_outdoor()
        zigbee_here = [
            c.label
            for c in self._candidates
            if c.is_zigbee
            and c.quantity in slot.quantities
            and slot.room_name
            and c.area
            and c.area.lower() in {slot.room_name.lower(), (slot.area_hint or "").lower()}
        ]
        return self.async_show_form(  # type: ignore[attr-defined,no-any-return]
            step_id="sensor",
            data_schema=self._sensor_schema(slot),
            errors=errors,
            description_placeholders={
                "sensor": slot.name or slot.sensor_id,
                "sensor_id": slot.sensor_id,
                "title": slot.title,
                "room": slot.room_name or ("outside" if slot.outdoor else "no room"),
                "quantities": ", ".join(slot.quantities),
                "number": str(self._slot_index + 1),
                "count": str(len(self._slots)),
                "zigbee": ", ".join(zigbee_here) or "none",
            },
            last_step=False,
        )

    async def async_step_outdoor(
        self, user_input: dict[str, Any] | None = None
    ) -> ConfigFlowResult:
        """Choose the outdoor sources besides the bundle's outdoor sensors."""
        if user_input is not None:
            return await self._async_finish_binding(outdoor_sources(user_input))
        current = list(self.settings.get(CONF_OUTDOOR, []))
        weather = next((e for e in current if e.startswith("weather.")), None)
        if weather is None:
            weather = next(iter(sorted(self.hass.states.async_entity_ids("weather"))), None)
        suggested = {
            CONF_WEATHER: weather,
            CONF_OUTDOOR_SENSORS: [e for e in current if not e.startswith("weather.")],
            CONF_OUTDOOR_PRIORITY: PRIORITY_WEATHER
            if current and current[0].startswith("weather.")
            else PRIORITY_SENSORS,
        }
        return self.async_show_form(  # type: ignore[attr-defined,no-any-return]
            step_id="outdoor",
            data_schema=self.add_suggested_values_to_schema(  # type: ignore[attr-defined]
                outdoor_schema(self._own_entities()), suggested
            ),
        )

    async def _async_chosen_location(
        self, user_input: dict[str, Any], errors: dict[str, str], placeholders: dict[str, str]
    ) -> BundleChoice | None:
        """The bundle a location form's answers name, or None with the form's error set."""
        try:
            return await async_check_location(self.hass, user_input)
        except BundleLocationError as err:
            errors["base"] = err.key
            placeholders["detail"] = err.detail
            return None

    async def _async_location_form(
        self,
        step_id: str,
        suggested: Mapping[str, Any],
        errors: dict[str, str],
        placeholders: dict[str, str],
    ) -> ConfigFlowResult:
        """The form that asks where a home's bundle is: the example, or one of the bundle
        folders found under ``<config>/roomcanvas/`` (or another path)."""
        found = await self.hass.async_add_executor_job(
            found_bundles, Path(self.hass.config.config_dir)
        )
        return self.async_show_form(  # type: ignore[attr-defined,no-any-return]
            step_id=step_id,
            data_schema=self.add_suggested_values_to_schema(  # type: ignore[attr-defined]
                location_schema(found), suggested
            ),
            errors=errors,
            description_placeholders=placeholders,
        )

    @abstractmethod
    async def _async_finish_binding(self, outdoor: list[str]) -> ConfigFlowResult:
        """Finish the flow with the bindings and the outdoor sources chosen."""
