"""Options flow of RoomCanvas: settings and bindings, or calibration offsets.

A menu: ``settings`` changes the settings and the same bindings as the config flow
(``flow_steps.py``), ``calibration`` the calibration offsets of the bound sensors. The flow reads
what it needs from the entry itself (its data, options and bundle folder), never from its
runtime data: it works when set-up failed, which is when a user opens it to fix the home. When
the entry's bundle cannot be read, the ``bundle`` step points the home at one that can.

The entry has no update listener: saving options reloads it here (as ``OptionsFlowWithReload``
does from Home Assistant 2025.8; 2025.4 lacks it).
"""

from __future__ import annotations

from collections.abc import Awaitable, Callable
from pathlib import Path
from typing import Any

from homeassistant.config_entries import ConfigFlowResult, OptionsFlow

from .bundle import Bundle
from .bundle_location import BundleLocationError
from .bundle_model import parse_home
from .calibration import parse_offsets
from .const import (
    CONF_BINDINGS,
    CONF_BUNDLE_PATH,
    CONF_CALIBRATION,
    CONF_HOME,
    CONF_OUTDOOR,
    CONF_SIMULATED,
    CONF_ZIGBEE,
    DOMAIN,
)
from .data import async_update_options_and_reload
from .flow_schemas import (
    SETTINGS_SCHEMA,
    calibration_fields,
    calibration_schema,
    checked_bundle,
    kept_offsets,
    options_for_bundle,
)
from .flow_steps import BindingSteps

type _AfterBundle = Callable[[Bundle], Awaitable[ConfigFlowResult]]


class RoomCanvasOptionsFlow(BindingSteps, OptionsFlow):
    """Change an entry's settings and bindings, or its sensors' calibration offsets."""

    def __init__(self) -> None:
        """Start with nothing chosen."""
        self.settings = {}
        self._bundle_problem = ""
        self._after_bundle: _AfterBundle | None = None

    async def async_step_init(self, user_input: dict[str, Any] | None = None) -> ConfigFlowResult:
        """Choose what to change."""
        return self.async_show_menu(step_id="init", menu_options=["settings", "calibration"])

    async def async_step_settings(
        self, user_input: dict[str, Any] | None = None
    ) -> ConfigFlowResult:
        """Interpolation and staleness settings, then (unless simulated) the bindings."""
        entry = self.config_entry
        if user_input is not None:
            self.settings = {**entry.options, **user_input}
            if entry.options.get(CONF_SIMULATED):
                return self._async_save(self.settings)
            return await self._async_with_bundle(self._async_start_bindings)
        return self.async_show_form(
            step_id="settings",
            data_schema=self.add_suggested_values_to_schema(SETTINGS_SCHEMA, entry.options),
        )

    async def _async_start_bindings(self, bundle: Bundle) -> ConfigFlowResult:
        self._start_binding(bundle, self.config_entry.options.get(CONF_BINDINGS, {}))
        return await self.async_step_sensor()

    async def async_step_calibration(
        self, user_input: dict[str, Any] | None = None
    ) -> ConfigFlowResult:
        """An offset for each quantity of each bound sensor, added to its readings."""
        if user_input is None:
            return await self._async_with_bundle(self._async_show_calibration)
        return await self._async_with_bundle(
            lambda bundle: self._async_save_calibration(bundle, user_input)
        )

    def _calibration_fields(self, bundle: Bundle) -> dict[str, tuple[str, str]]:
        options = self.config_entry.options
        # The example home's simulated sensors are all bound, without bindings in the options.
        bindings = None if options.get(CONF_SIMULATED) else options.get(CONF_BINDINGS, {})
        return calibration_fields(parse_home(bundle.document), bindings)

    async def _async_show_calibration(self, bundle: Bundle) -> ConfigFlowResult:
        fields = self._calibration_fields(bundle)
        if not fields:
            return self.async_abort(reason="no_bound_sensors")
        current = parse_offsets(self.config_entry.options.get(CONF_CALIBRATION))
        suggested = {
            label: current.get(sid, {}).get(quantity, 0.0)
            for label, (sid, quantity) in fields.items()
        }
        return self.async_show_form(
            step_id="calibration",
            data_schema=self.add_suggested_values_to_schema(calibration_schema(fields), suggested),
        )

    async def _async_save_calibration(
        self, bundle: Bundle, user_input: dict[str, Any]
    ) -> ConfigFlowResult:
        offsets: dict[str, dict[str, float]] = {}
        for label, (sid, quantity) in self._calibration_fields(bundle).items():
            offsets.setdefault(sid, {})[quantity] = round(float(user_input.get(label, 0)), 6)
        return self._async_save(
            {**self.config_entry.options, CONF_CALIBRATION: parse_offsets(offsets)}
        )

    async def _async_with_bundle(self, then: _AfterBundle) -> ConfigFlowResult:
        """Go on with the entry's bundle, read from its folder; ask for another one when it
        cannot be read (then go on with that)."""
        entry = self.config_entry
        try:
            bundle = await self.hass.async_add_executor_job(
                checked_bundle,
                Path(self.hass.config.config_dir),
                entry.data[CONF_HOME],
                entry.data.get(CONF_BUNDLE_PATH),
            )
        except BundleLocationError as err:
            self._bundle_problem = err.detail
            self._after_bundle = then
            return await self.async_step_bundle()
        return await then(bundle)

    async def async_step_bundle(self, user_input: dict[str, Any] | None = None) -> ConfigFlowResult:
        """The home's bundle cannot be read: point the home at a bundle that can."""
        entry = self.config_entry
        errors: dict[str, str] = {}
        placeholders = {
            "folder": self.hass.config.path("roomcanvas"),
            "problem": self._bundle_problem,
            "detail": "",
        }
        if user_input is not None and self._after_bundle is not None:
            choice = await self._async_chosen_location(user_input, errors, placeholders)
            if choice is not None:
                other = self.hass.config_entries.async_entry_for_domain_unique_id(
                    DOMAIN, choice.unique_id
                )
                if other is not None and other.entry_id != entry.entry_id:
                    errors["base"] = "already_configured"
                else:
                    self.hass.config_entries.async_update_entry(
                        entry,
                        data=choice.data,
                        options=options_for_bundle(entry.options, choice.home),
                        unique_id=choice.unique_id,
                    )
                    # Set up again with the bundle now, whatever the rest of the flow does.
                    self.hass.config_entries.async_schedule_reload(entry.entry_id)
                    return await self._after_bundle(choice.bundle)
        return await self._async_location_form(
            step_id="bundle",
            suggested=user_input or entry.data,
            errors=errors,
            placeholders=placeholders,
        )

    async def _async_finish_binding(self, outdoor: list[str]) -> ConfigFlowResult:
        data = {
            **self.settings,
            CONF_BINDINGS: self.bindings,
            CONF_ZIGBEE: self.zigbee,
            CONF_OUTDOOR: outdoor,
        }
        if CONF_CALIBRATION in data:
            # An offset belongs to the device it was found for: a sensor bound anew has none.
            data[CONF_CALIBRATION] = kept_offsets(
                data[CONF_CALIBRATION],
                self.config_entry.options.get(CONF_BINDINGS, {}),
                self.bindings,
            )
        return self._async_save(data)

    def _async_save(self, options: dict[str, Any]) -> ConfigFlowResult:
        """Save the options and reload the entry with them."""
        async_update_options_and_reload(self.hass, self.config_entry, options)
        return self.async_create_entry(data=options)
