"""The forms of RoomCanvas's config and options flows, and the plain helpers behind them.

Schemas of every step, the bundle sensors as binding slots, the calibration step's fields and
the options a rebuilt bundle keeps.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import voluptuous as vol
from homeassistant.helpers.selector import (
    BooleanSelector,
    EntitySelector,
    EntitySelectorConfig,
    NumberSelector,
    NumberSelectorConfig,
    NumberSelectorMode,
    SelectOptionDict,
    SelectSelector,
    SelectSelectorConfig,
    SelectSelectorMode,
    TextSelector,
)

from .bindings import SensorSlot, keep_known_sensors
from .boundary import RULE_BOUNDARY, RULES
from .bundle import MAX_MANIFEST_BYTES, Bundle, BundleError, load_checked
from .bundle_location import BundleLocationError, FoundBundle, find_bundles, resolve_bundle_dir
from .bundle_model import Home
from .calibration import parse_offsets
from .const import (
    CALIBRATION_LIMITS,
    CALIBRATION_UNITS,
    CONF_BINDINGS,
    CONF_BUNDLE_PATH,
    CONF_CALIBRATION,
    CONF_COALESCE_SECONDS,
    CONF_HOME,
    CONF_IDW_POWER,
    CONF_SIMULATED,
    CONF_STALE_MINUTES,
    CONF_WINDOW_RULE,
    DEFAULT_COALESCE_SECONDS,
    DEFAULT_IDW_POWER,
    DEFAULT_STALE_MINUTES,
    HOME_CUSTOM,
    HOME_EXAMPLE,
)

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


def bundle_path_selector(found: Sequence[FoundBundle]) -> SelectSelector | TextSelector:
    """The bundle folder field: a choice of the folders found under ``<config>/roomcanvas/``
    that also takes another path, or free text when none was found."""
    if not found:
        return TextSelector()
    return SelectSelector(
        SelectSelectorConfig(
            options=[SelectOptionDict(value=f.path, label=f.label) for f in found],
            mode=SelectSelectorMode.DROPDOWN,
            custom_value=True,
        )
    )


def custom_schema(found: Sequence[FoundBundle] = ()) -> vol.Schema:
    """The ``custom`` step: the bundle folder of the user's own home."""
    return vol.Schema({vol.Required(CONF_BUNDLE_PATH): bundle_path_selector(found)})


CUSTOM_SCHEMA = custom_schema()
EXAMPLE_SCHEMA = vol.Schema({vol.Required(CONF_SIMULATED, default=True): BooleanSelector()})
OUTDOOR_PRIORITY_KEY = vol.Required(CONF_OUTDOOR_PRIORITY, default=PRIORITY_SENSORS)
OUTDOOR_PRIORITY_SELECTOR = SelectSelector(
    SelectSelectorConfig(
        options=[PRIORITY_SENSORS, PRIORITY_WEATHER],
        mode=SelectSelectorMode.LIST,
        translation_key=CONF_OUTDOOR_PRIORITY,
    )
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
        vol.Required(CONF_COALESCE_SECONDS, default=DEFAULT_COALESCE_SECONDS): NumberSelector(
            NumberSelectorConfig(
                min=0, max=10, step=0.1, mode=NumberSelectorMode.BOX, unit_of_measurement="s"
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


def location_schema(found: Sequence[FoundBundle] = ()) -> vol.Schema:
    """Where a home's bundle is: the reconfigure step, and the options flow's ``bundle`` step."""
    return vol.Schema(
        {
            vol.Required(CONF_HOME): USER_SCHEMA.schema[CONF_HOME],
            vol.Optional(CONF_BUNDLE_PATH): bundle_path_selector(found),
        }
    )


LOCATION_SCHEMA = location_schema()


def found_bundles(config_dir: Path) -> list[FoundBundle]:
    """The bundle folders under ``<config>/roomcanvas/`` the forms offer (blocking)."""
    return find_bundles(config_dir, MAX_MANIFEST_BYTES)


def outdoor_schema(exclude: Sequence[str] = ()) -> vol.Schema:
    """The ``outdoor`` step; ``exclude``: entities not to offer (RoomCanvas's own)."""
    return vol.Schema(
        {
            vol.Optional(CONF_WEATHER): EntitySelector(EntitySelectorConfig(domain="weather")),
            vol.Optional(CONF_OUTDOOR_SENSORS): EntitySelector(
                EntitySelectorConfig(
                    domain="sensor",
                    device_class=["temperature", "humidity"],
                    multiple=True,
                    exclude_entities=list(exclude),
                )
            ),
            OUTDOOR_PRIORITY_KEY: OUTDOOR_PRIORITY_SELECTOR,
        }
    )


def checked_bundle(config_dir: Path, home: str, bundle_path: str | None) -> Bundle:
    """Find and check a bundle (blocking); raise BundleLocationError with a form error key.

    Every check set-up makes, the decoding of the distance atlases included (a tenth of a second
    for the example), so a bundle the form accepts also sets up.
    """
    directory = resolve_bundle_dir(config_dir, home, bundle_path)
    try:
        bundle, _ = load_checked(directory)
    except BundleError as err:
        raise BundleLocationError("bundle_invalid", str(err)) from err
    return bundle


def location_data(home: str, bundle_path: str | None) -> dict[str, Any]:
    """Return an entry's data for a bundle location (the folder only for a custom home)."""
    data: dict[str, Any] = {CONF_HOME: home}
    if home == HOME_CUSTOM and bundle_path:
        data[CONF_BUNDLE_PATH] = bundle_path.strip()
    return data


def options_for_bundle(options: Mapping[str, Any], home: Home) -> dict[str, Any]:
    """Return an entry's options for a rebuilt bundle's home: bindings and offsets of the sensors
    that still exist."""
    sensor_ids = home.sensor_ids
    kept = dict(options)
    kept[CONF_BINDINGS] = keep_known_sensors(kept.get(CONF_BINDINGS, {}), sensor_ids)
    if CONF_CALIBRATION in kept:
        kept[CONF_CALIBRATION] = {
            sid: per
            for sid, per in parse_offsets(kept[CONF_CALIBRATION]).items()
            if sid in sensor_ids
        }
    return kept


def sensor_slots(home: Home) -> list[SensorSlot]:
    """Return the home's sensors as the binding steps see them (contacts included)."""
    rooms = {room.id: room for room in home.rooms}
    slots = []
    for sensor in home.sensors:
        room = rooms.get(sensor.room or "")
        slots.append(
            SensorSlot(
                sensor_id=sensor.id,
                quantities=sensor.quantities,
                room_name=None if room is None else room.name,
                area_hint=None if room is None else room.ha_area,
                outdoor=sensor.outdoor,
                name=sensor.name,
            )
        )
    return slots


#: How the calibration step names each quantity in its field labels.
QUANTITY_LABELS = {"temperature": "temperature", "humidity": "humidity", "pressure": "air pressure"}


def calibration_fields(
    home: Home, bindings: Mapping[str, Mapping[str, str]] | None
) -> dict[str, tuple[str, str]]:
    """Return the calibration step's fields: label -> (bundle sensor id, quantity).

    Every bound measuring quantity of every bundle sensor has a field; ``bindings`` None means
    every sensor is bound (the example home's simulated sensors). A label names the sensor by
    its name in the bundle and the quantity (its sensor id follows when two share a name).
    """
    names = [sensor.name for sensor in home.sensors]
    fields: dict[str, tuple[str, str]] = {}
    for sensor in home.sensors:
        sid = sensor.id
        name = sensor.name
        if names.count(name) > 1:
            name = f"{name} ({sid})"
        bound = None if bindings is None else bindings.get(sid, {})
        for quantity in sensor.quantities:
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
