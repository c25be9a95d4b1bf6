"""Config flow for RoomCanvas: choose a home, bind its sensors, pick the outdoor sources.

Steps: ``user`` (the example home or a bundle folder; ``custom`` asks for the folder), then for
the example home ``example`` (simulated sensors or your own), then one ``sensor`` step per bundle
sensor and ``outdoor`` (``flow_steps.py``); ``reconfigure`` points the entry at a rebuilt bundle
and keeps the bindings (and offsets) of sensors that still exist. The forms are in
``flow_schemas.py``, the options flow in ``options_flow.py``.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from homeassistant.config_entries import ConfigEntry, ConfigFlow, ConfigFlowResult
from homeassistant.core import callback

from .bundle_location import BundleLocationError
from .const import (
    CONF_BINDINGS,
    CONF_BUNDLE_PATH,
    CONF_HOME,
    CONF_IDW_POWER,
    CONF_OUTDOOR,
    CONF_SIMULATED,
    CONF_STALE_MINUTES,
    CONF_ZIGBEE,
    DEFAULT_IDW_POWER,
    DEFAULT_STALE_MINUTES,
    DOMAIN,
    HOME_CUSTOM,
    HOME_EXAMPLE,
)
from .flow_schemas import (
    EXAMPLE_SCHEMA,
    USER_SCHEMA,
    checked_bundle,
    custom_schema,
    found_bundles,
    options_for_bundle,
)
from .flow_steps import BindingSteps
from .ids import entry_unique_id
from .options_flow import RoomCanvasOptionsFlow


class RoomCanvasConfigFlow(BindingSteps, ConfigFlow, domain=DOMAIN):
    """Set up a RoomCanvas home from the UI."""

    VERSION = 1

    def __init__(self) -> None:
        """Start with nothing chosen."""
        self.home = HOME_EXAMPLE
        self.bundle_path: str | None = None
        self.settings = {}

    @staticmethod
    @callback
    def async_get_options_flow(config_entry: ConfigEntry) -> RoomCanvasOptionsFlow:
        """Change the bindings and settings of an entry."""
        return RoomCanvasOptionsFlow()

    async def async_step_user(self, user_input: dict[str, Any] | None = None) -> ConfigFlowResult:
        """Ask which home to show: the built-in example home or a bundle of the user's own."""
        errors: dict[str, str] = {}
        placeholders: dict[str, str] = {}
        if user_input is not None:
            if user_input[CONF_HOME] == HOME_CUSTOM:
                return await self.async_step_custom()
            try:
                await self._async_choose(HOME_EXAMPLE, None)
            except BundleLocationError as err:
                errors["base"] = err.key
                placeholders["detail"] = err.detail
            else:
                return await self.async_step_example()
        return self.async_show_form(
            step_id="user",
            data_schema=USER_SCHEMA,
            errors=errors,
            description_placeholders=placeholders,
        )

    async def async_step_custom(self, user_input: dict[str, Any] | None = None) -> ConfigFlowResult:
        """Ask for the folder of the user's bundle, under ``<config>/roomcanvas/``."""
        errors: dict[str, str] = {}
        placeholders = {"folder": self.hass.config.path("roomcanvas")}
        if user_input is not None:
            try:
                await self._async_choose(HOME_CUSTOM, user_input[CONF_BUNDLE_PATH])
            except BundleLocationError as err:
                errors["base"] = err.key
                placeholders["detail"] = err.detail
            else:
                self._start_binding(self.bundle, {})
                return await self.async_step_sensor()
        found = await self.hass.async_add_executor_job(
            found_bundles, Path(self.hass.config.config_dir)
        )
        if found and user_input is None:
            # One bundle found: offer it.
            user_input = {CONF_BUNDLE_PATH: found[0].path} if len(found) == 1 else None
        return self.async_show_form(
            step_id="custom",
            data_schema=self.add_suggested_values_to_schema(custom_schema(found), user_input),
            errors=errors,
            description_placeholders=placeholders,
        )

    async def async_step_example(
        self, user_input: dict[str, Any] | None = None
    ) -> ConfigFlowResult:
        """For the example home: simulated sensors, or bind sensors of your own."""
        if user_input is not None:
            if user_input[CONF_SIMULATED]:
                return self._create({CONF_SIMULATED: True, CONF_BINDINGS: {}, CONF_OUTDOOR: []})
            self._start_binding(self.bundle, {})
            return await self.async_step_sensor()
        return self.async_show_form(step_id="example", data_schema=EXAMPLE_SCHEMA)

    async def _async_choose(self, home: str, bundle_path: str | None) -> None:
        """Check the chosen bundle and that it is not set up yet; raise BundleLocationError."""
        config_dir = Path(self.hass.config.config_dir)
        self.bundle = await self.hass.async_add_executor_job(
            checked_bundle, config_dir, home, bundle_path
        )
        # An attempt left open (a closed tab) must not block this one: the first to finish
        # wins, and Home Assistant then ends the other.
        await self.async_set_unique_id(entry_unique_id(home, bundle_path), raise_on_progress=False)
        self._abort_if_unique_id_configured()
        self.home = home
        self.bundle_path = None if bundle_path is None else bundle_path.strip()

    async def _async_finish_binding(self, outdoor: list[str]) -> ConfigFlowResult:
        return self._create(
            {
                CONF_SIMULATED: False,
                CONF_BINDINGS: self.bindings,
                CONF_ZIGBEE: self.zigbee,
                CONF_OUTDOOR: outdoor,
            }
        )

    def _create(self, options: dict[str, Any]) -> ConfigFlowResult:
        title = "Example home" if self.home == HOME_EXAMPLE else self.bundle.name
        data: dict[str, Any] = {CONF_HOME: self.home}
        if self.bundle_path is not None:
            data[CONF_BUNDLE_PATH] = self.bundle_path
        options.setdefault(CONF_IDW_POWER, DEFAULT_IDW_POWER)
        options.setdefault(CONF_STALE_MINUTES, DEFAULT_STALE_MINUTES)
        return self.async_create_entry(title=title, data=data, options=options)

    async def async_step_reconfigure(
        self, user_input: dict[str, Any] | None = None
    ) -> ConfigFlowResult:
        """Point the entry at a rebuilt bundle; keep the bindings of sensors that still exist."""
        entry = self._get_reconfigure_entry()
        errors: dict[str, str] = {}
        placeholders = {"folder": self.hass.config.path("roomcanvas")}
        if user_input is not None:
            choice = await self._async_chosen_location(user_input, errors, placeholders)
            if choice is not None:
                if choice.unique_id != entry.unique_id:
                    await self.async_set_unique_id(choice.unique_id)
                    self._abort_if_unique_id_configured()
                # Saved and reloaded with the new bundle (the entry has no update listener).
                return self.async_update_reload_and_abort(
                    entry,
                    unique_id=choice.unique_id,
                    data=choice.data,
                    options=options_for_bundle(entry.options, choice.home),
                    reason="reconfigure_successful",
                )
        return await self._async_location_form(
            step_id="reconfigure",
            suggested=user_input or entry.data,
            errors=errors,
            placeholders=placeholders,
        )
