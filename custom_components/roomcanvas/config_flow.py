"""Config flow for RoomCanvas: choose a home, bind its sensors, pick the outdoor sources.

Steps: ``user`` (the example home or a bundle folder; ``custom`` asks for the folder), then for
the example home ``example`` (simulated sensors or your own), then one ``sensor`` step per bundle
sensor (an entity per quantity, suggested by area, ZigBee first), then ``outdoor``. The options
flow is a menu: ``settings`` changes the settings and the same bindings, ``calibration`` the
calibration offsets of the bound sensors; ``reconfigure`` points the entry at a rebuilt bundle
and keeps the bindings (and offsets) of sensors that still exist.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import voluptuous as vol
from homeassistant.config_entries import (
    ConfigEntry,
    ConfigEntryState,
    ConfigFlow,
    ConfigFlowResult,
    OptionsFlow,
)
from homeassistant.core import HomeAssistant, callback
from homeassistant.helpers.selector import (
    BooleanSelector,
    EntitySelector,
    EntitySelectorConfig,
    NumberSelector,
    NumberSelectorConfig,
    NumberSelectorMode,
    SelectSelector,
    SelectSelectorConfig,
    SelectSelectorMode,
    TextSelector,
)

from .binding_candidates import QUANTITY_DEVICE_CLASSES, find_candidates
from .bindings import Candidate, SensorSlot, keep_known_sensors, suggest_bindings
from .boundary import RULE_BOUNDARY, RULES
from .bundle import Bundle, BundleError, load_bundle
from .bundle_location import BundleLocationError, resolve_bundle_dir
from .calibration import parse_offsets
from .const import (
    CALIBRATION_LIMITS,
    CALIBRATION_UNITS,
    CONF_BINDINGS,
    CONF_BUNDLE_PATH,
    CONF_CALIBRATION,
    CONF_HOME,
    CONF_IDW_POWER,
    CONF_OUTDOOR,
    CONF_SIMULATED,
    CONF_STALE_MINUTES,
    CONF_WINDOW_RULE,
    CONF_ZIGBEE,
    DEFAULT_IDW_POWER,
    DEFAULT_STALE_MINUTES,
    DOMAIN,
    HOME_CUSTOM,
    HOME_EXAMPLE,
)
from .ids import entry_unique_id

CONF_WEATHER = "weather"
CONF_OUTDOOR_SENSORS = "outdoor_sensors"
CONF_OUTDOOR_PRIORITY = "outdoor_priority"
PRIORITY_SENSORS = "sensors"
PRIORITY_WEATHER = "weather"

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
EXAMPLE_SCHEMA = vol.Schema({vol.Required(CONF_SIMULATED, default=True): BooleanSelector()})
OUTDOOR_SCHEMA = vol.Schema(
    {
        vol.Optional(CONF_WEATHER): EntitySelector(EntitySelectorConfig(domain="weather")),
        vol.Optional(CONF_OUTDOOR_SENSORS): EntitySelector(
            EntitySelectorConfig(
                domain="sensor", device_class=["temperature", "humidity"], multiple=True
            )
        ),
        vol.Required(CONF_OUTDOOR_PRIORITY, default=PRIORITY_SENSORS): SelectSelector(
            SelectSelectorConfig(
                options=[PRIORITY_SENSORS, PRIORITY_WEATHER],
                mode=SelectSelectorMode.LIST,
                translation_key=CONF_OUTDOOR_PRIORITY,
            )
        ),
    }
)
SETTINGS_SCHEMA = vol.Schema(
    {
        vol.Required(CONF_IDW_POWER, default=DEFAULT_IDW_POWER): NumberSelector(
            NumberSelectorConfig(min=0.5, max=6.0, step=0.5, mode=NumberSelectorMode.SLIDER)
        ),
        vol.Required(CONF_STALE_MINUTES, default=DEFAULT_STALE_MINUTES): NumberSelector(
            NumberSelectorConfig(
                min=0, max=1440, step=5, mode=NumberSelectorMode.BOX, unit_of_measurement="min"
            )
        ),
        vol.Required(CONF_WINDOW_RULE, default=RULE_BOUNDARY): SelectSelector(
            SelectSelectorConfig(
                options=list(RULES),
                mode=SelectSelectorMode.LIST,
                translation_key=CONF_WINDOW_RULE,
            )
        ),
    }
)


def _checked_bundle(config_dir: Path, home: str, bundle_path: str | None) -> Bundle:
    """Find and check a bundle (blocking); raise BundleLocationError with a form error key."""
    directory = resolve_bundle_dir(config_dir, home, bundle_path)
    try:
        return load_bundle(directory)
    except BundleError as err:
        raise BundleLocationError("bundle_invalid", str(err)) from err


def sensor_slots(bundle: Bundle) -> list[SensorSlot]:
    """Return the bundle's sensors as the binding steps see them (contacts included)."""
    rooms = {room["id"]: room for room in bundle.rooms}
    slots = []
    for sensor in bundle.sensors:
        room = rooms.get(sensor.get("room") or "")
        slots.append(
            SensorSlot(
                sensor_id=sensor["sensor"],
                quantities=tuple(sensor["quantities"]),
                room_name=None if room is None else room["name"],
                area_hint=None if room is None else room.get("ha_area"),
                outdoor=bool(sensor["outdoor"]),
            )
        )
    return slots


#: How the calibration step names each quantity in its field labels.
QUANTITY_LABELS = {"temperature": "temperature", "humidity": "humidity", "pressure": "air pressure"}


def calibration_fields(
    bundle: Bundle, bindings: Mapping[str, Mapping[str, str]] | None
) -> dict[str, tuple[str, str]]:
    """Return the calibration step's fields: label -> (bundle sensor id, quantity).

    Every bound measuring quantity of every bundle sensor has a field; ``bindings`` None means
    every sensor is bound (the example home's simulated sensors). A label names the sensor by
    its name in the bundle and the quantity (its sensor id follows when two share a name).
    """
    names = [str(sensor["name"]) for sensor in bundle.sensors]
    fields: dict[str, tuple[str, str]] = {}
    for sensor in bundle.sensors:
        sid = sensor["sensor"]
        name = str(sensor["name"])
        if names.count(name) > 1:
            name = f"{name} ({sid})"
        bound = None if bindings is None else bindings.get(sid, {})
        for quantity in sensor["quantities"]:
            if quantity in CALIBRATION_LIMITS and (bound is None or bound.get(quantity)):
                fields[f"{name}: {QUANTITY_LABELS[quantity]}"] = (sid, quantity)
    return fields


def calibration_schema(fields: Mapping[str, tuple[str, str]]) -> vol.Schema:
    """A number selector per field, in the quantity's offset unit and limits."""
    schema: dict[Any, Any] = {}
    for label, (_, quantity) in fields.items():
        low, high, step = CALIBRATION_LIMITS[quantity]
        schema[vol.Optional(label, default=0.0)] = NumberSelector(
            NumberSelectorConfig(
                min=low,
                max=high,
                step=step,
                mode=NumberSelectorMode.BOX,
                unit_of_measurement=CALIBRATION_UNITS[quantity],
            )
        )
    return vol.Schema(schema)


def kept_offsets(
    calibration: object,
    old_bindings: Mapping[str, Mapping[str, str]],
    new_bindings: Mapping[str, Mapping[str, str]],
) -> dict[str, dict[str, float]]:
    """Return the offsets whose sensor and quantity stay bound to the same entity."""
    kept: dict[str, dict[str, float]] = {}
    for sid, per in parse_offsets(calibration).items():
        for quantity, offset in per.items():
            entity_id = new_bindings.get(sid, {}).get(quantity)
            if entity_id and entity_id == old_bindings.get(sid, {}).get(quantity):
                kept.setdefault(sid, {})[quantity] = offset
    return kept


def outdoor_sources(user_input: dict[str, Any]) -> list[str]:
    """Return the outdoor sources in priority order from the outdoor step's answers."""
    sensors = list(user_input.get(CONF_OUTDOOR_SENSORS) or [])
    weather = [user_input[CONF_WEATHER]] if user_input.get(CONF_WEATHER) else []
    if user_input.get(CONF_OUTDOOR_PRIORITY) == PRIORITY_WEATHER:
        return weather + sensors
    return sensors + weather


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
        self._slots = sensor_slots(bundle)
        self._slot_index = 0
        self._candidates = find_candidates(self.hass)
        suggested = suggest_bindings(self._slots, self._candidates)
        self._suggested = {
            sid: {**suggested.get(sid, {}), **current.get(sid, {})}
            for sid in {*suggested, *current}
        }
        self.bindings = {}
        self.zigbee = {}

    def _sensor_schema(self, slot: SensorSlot) -> vol.Schema:
        fields: dict[Any, Any] = {}
        suggestion = self._suggested.get(slot.sensor_id, {})
        for quantity in slot.quantities:
            domain, classes = QUANTITY_DEVICE_CLASSES[quantity]
            key = vol.Optional(quantity, description={"suggested_value": suggestion.get(quantity)})
            fields[key] = EntitySelector(
                EntitySelectorConfig(domain=domain, device_class=sorted(classes))
            )
        return vol.Schema(fields)

    async def async_step_sensor(self, user_input: dict[str, Any] | None = None) -> ConfigFlowResult:
        """Bind one bundle sensor: an entity per quantity it measures."""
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
                "sensor": slot.sensor_id,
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
                OUTDOOR_SCHEMA, suggested
            ),
        )

    @abstractmethod
    async def _async_finish_binding(self, outdoor: list[str]) -> ConfigFlowResult:
        """Finish the flow with the bindings and the outdoor sources chosen."""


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
        return self.async_show_form(
            step_id="custom",
            data_schema=self.add_suggested_values_to_schema(CUSTOM_SCHEMA, user_input),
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
            _checked_bundle, config_dir, home, bundle_path
        )
        await self.async_set_unique_id(entry_unique_id(home, bundle_path))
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
            home = user_input[CONF_HOME]
            path = user_input.get(CONF_BUNDLE_PATH) if home == HOME_CUSTOM else None
            try:
                bundle = await self.hass.async_add_executor_job(
                    _checked_bundle, Path(self.hass.config.config_dir), home, path
                )
            except BundleLocationError as err:
                errors["base"] = err.key
                placeholders["detail"] = err.detail
            else:
                unique_id = entry_unique_id(home, path)
                if unique_id != entry.unique_id:
                    await self.async_set_unique_id(unique_id)
                    self._abort_if_unique_id_configured()
                sensor_ids = [s["sensor"] for s in bundle.sensors]
                options = dict(entry.options)
                options[CONF_BINDINGS] = keep_known_sensors(
                    options.get(CONF_BINDINGS, {}), sensor_ids
                )
                if CONF_CALIBRATION in options:
                    options[CONF_CALIBRATION] = {
                        sid: per
                        for sid, per in parse_offsets(options[CONF_CALIBRATION]).items()
                        if sid in sensor_ids
                    }
                data: dict[str, Any] = {CONF_HOME: home}
                if path:
                    data[CONF_BUNDLE_PATH] = path.strip()
                # The entry's update listener reloads it with the new bundle.
                self.hass.config_entries.async_update_entry(
                    entry, data=data, options=options, unique_id=unique_id
                )
                return self.async_abort(reason="reconfigure_successful")
        schema = vol.Schema(
            {
                vol.Required(CONF_HOME): USER_SCHEMA.schema[CONF_HOME],
                vol.Optional(CONF_BUNDLE_PATH): TextSelector(),
            }
        )
        return self.async_show_form(
            step_id="reconfigure",
            data_schema=self.add_suggested_values_to_schema(schema, user_input or entry.data),
            errors=errors,
            description_placeholders=placeholders,
        )


class RoomCanvasOptionsFlow(BindingSteps, OptionsFlow):
    """Change an entry's settings and bindings, or its sensors' calibration offsets."""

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
                return self.async_create_entry(data=self.settings)
            bundle = await self._async_entry_bundle()
            if not isinstance(bundle, Bundle):
                return bundle
            self._start_binding(bundle, entry.options.get(CONF_BINDINGS, {}))
            return await self.async_step_sensor()
        return self.async_show_form(
            step_id="settings",
            data_schema=self.add_suggested_values_to_schema(SETTINGS_SCHEMA, entry.options),
        )

    async def async_step_calibration(
        self, user_input: dict[str, Any] | None = None
    ) -> ConfigFlowResult:
        """An offset for each quantity of each bound sensor, added to its readings."""
        entry = self.config_entry
        bundle = await self._async_entry_bundle()
        if not isinstance(bundle, Bundle):
            return bundle
        # The example home's simulated sensors are all bound, without bindings in the options.
        bindings = (
            None if entry.options.get(CONF_SIMULATED) else entry.options.get(CONF_BINDINGS, {})
        )
        fields = calibration_fields(bundle, bindings)
        if not fields:
            return self.async_abort(reason="no_bound_sensors")
        if user_input is not None:
            offsets: dict[str, dict[str, float]] = {}
            for label, (sid, quantity) in fields.items():
                offsets.setdefault(sid, {})[quantity] = round(float(user_input.get(label, 0)), 6)
            return self.async_create_entry(
                data={**entry.options, CONF_CALIBRATION: parse_offsets(offsets)}
            )
        current = parse_offsets(entry.options.get(CONF_CALIBRATION))
        suggested = {
            label: current.get(sid, {}).get(quantity, 0.0)
            for label, (sid, quantity) in fields.items()
        }
        return self.async_show_form(
            step_id="calibration",
            data_schema=self.add_suggested_values_to_schema(calibration_schema(fields), suggested),
        )

    async def _async_entry_bundle(self) -> Bundle | ConfigFlowResult:
        """The entry's bundle: the loaded one, else read again (the entry may have failed)."""
        entry = self.config_entry
        data = getattr(entry, "runtime_data", None)
        if entry.state is ConfigEntryState.LOADED and data is not None:
            bundle: Bundle = data.bundle
            return bundle
        try:
            return await self.hass.async_add_executor_job(
                _checked_bundle,
                Path(self.hass.config.config_dir),
                entry.data[CONF_HOME],
                entry.data.get(CONF_BUNDLE_PATH),
            )
        except BundleLocationError as err:
            return self.async_abort(
                reason="bundle_unavailable", description_placeholders={"detail": err.detail}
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
        return self.async_create_entry(data=data)
