"""Config flow for RoomCanvas: choose the home to show."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import voluptuous as vol
from homeassistant.config_entries import ConfigFlow, ConfigFlowResult
from homeassistant.helpers.selector import (
    SelectSelector,
    SelectSelectorConfig,
    SelectSelectorMode,
    TextSelector,
)

from .bundle import Bundle, BundleError, load_bundle
from .bundle_location import BundleLocationError, resolve_bundle_dir
from .const import CONF_BUNDLE_PATH, CONF_HOME, DOMAIN, HOME_CUSTOM, HOME_EXAMPLE

USER_SCHEMA = vol.Schema(
    {
        vol.Required(CONF_HOME, default=HOME_EXAMPLE): SelectSelector(
            SelectSelectorConfig(
                options=[HOME_EXAMPLE, HOME_CUSTOM],
                mode=SelectSelectorMode.LIST,
                translation_key=CONF_HOME,
            )
        )
    }
)
CUSTOM_SCHEMA = vol.Schema({vol.Required(CONF_BUNDLE_PATH): TextSelector()})


def _checked_bundle(config_dir: Path, home: str, bundle_path: str | None) -> Bundle:
    """Find and check a bundle (blocking); raise BundleLocationError with a form error key."""
    directory = resolve_bundle_dir(config_dir, home, bundle_path)
    try:
        return load_bundle(directory)
    except BundleError as err:
        raise BundleLocationError("bundle_invalid", str(err)) from err


def unique_id_for(home: str, bundle_path: str | None) -> str:
    """Return the unique id of an entry: one entry per bundle."""
    if home == HOME_EXAMPLE:
        return HOME_EXAMPLE
    return f"{HOME_CUSTOM}:{Path((bundle_path or '').strip()).as_posix().strip('/')}"


class RoomCanvasConfigFlow(ConfigFlow, domain=DOMAIN):
    """Set up a RoomCanvas home from the UI."""

    VERSION = 1

    async def async_step_user(self, user_input: dict[str, Any] | None = None) -> ConfigFlowResult:
        """Ask which home to show: the built-in example home or a bundle of the user's own."""
        errors: dict[str, str] = {}
        placeholders: dict[str, str] = {}
        if user_input is not None:
            if user_input[CONF_HOME] == HOME_CUSTOM:
                return await self.async_step_custom()
            try:
                return await self._async_create(HOME_EXAMPLE, None)
            except BundleLocationError as err:
                errors["base"] = err.key
                placeholders["detail"] = err.detail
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
                return await self._async_create(HOME_CUSTOM, user_input[CONF_BUNDLE_PATH])
            except BundleLocationError as err:
                errors["base"] = err.key
                placeholders["detail"] = err.detail
        return self.async_show_form(
            step_id="custom",
            data_schema=self.add_suggested_values_to_schema(CUSTOM_SCHEMA, user_input),
            errors=errors,
            description_placeholders=placeholders,
        )

    async def _async_create(self, home: str, bundle_path: str | None) -> ConfigFlowResult:
        """Create the entry once the bundle folder checks out; raises BundleLocationError."""
        config_dir = Path(self.hass.config.config_dir)
        bundle = await self.hass.async_add_executor_job(
            _checked_bundle, config_dir, home, bundle_path
        )
        await self.async_set_unique_id(unique_id_for(home, bundle_path))
        self._abort_if_unique_id_configured()
        title = "Example home" if home == HOME_EXAMPLE else bundle.name
        data: dict[str, Any] = {CONF_HOME: home}
        if bundle_path is not None:
            data[CONF_BUNDLE_PATH] = bundle_path.strip()
        return self.async_create_entry(title=title, data=data)
