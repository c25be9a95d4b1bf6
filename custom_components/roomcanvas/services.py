"""Actions of RoomCanvas: ``roomcanvas.configure_reporting``."""

from __future__ import annotations

from datetime import datetime, time, timedelta
from typing import Any, cast

import voluptuous as vol
from homeassistant.config_entries import ConfigEntryState
from homeassistant.core import HomeAssistant, ServiceCall, ServiceResponse, SupportsResponse
from homeassistant.exceptions import ServiceValidationError
from homeassistant.helpers import config_validation as cv
from homeassistant.helpers import device_registry as dr
from homeassistant.helpers import entity_registry as er
from homeassistant.util import dt as dt_util

from .const import CONF_ZIGBEE, DOMAIN
from .data import RoomCanvasConfigEntry
from .discovery import device_ieee
from .entry_series import all_entity_ids, async_share_above, series_entities
from .history import async_query_series
from .series_query import RESOLUTIONS, SeriesQueryError, parse_series_request
from .sources import MEASURED_QUANTITIES
from .zha_reporting import ReportingSettings, ReportingTarget, async_configure_reporting

SERVICE_CONFIGURE_REPORTING = "configure_reporting"
SERVICE_QUERY = "query"
ATTR_CONFIG_ENTRY_ID = "config_entry_id"

CONFIGURE_REPORTING_SCHEMA = vol.Schema(
    {
        vol.Optional(ATTR_CONFIG_ENTRY_ID): cv.string,
        vol.Optional("min_interval", default=10): vol.All(vol.Coerce(int), vol.Range(0, 65534)),
        vol.Optional("max_interval", default=900): vol.All(vol.Coerce(int), vol.Range(1, 65534)),
        vol.Optional("temperature_change", default=0.1): vol.All(
            vol.Coerce(float), vol.Range(min=0.01, max=10)
        ),
        vol.Optional("humidity_change", default=1.0): vol.All(
            vol.Coerce(float), vol.Range(min=0.01, max=50)
        ),
        vol.Optional("pressure_change", default=1.0): vol.All(
            vol.Coerce(float), vol.Range(min=1, max=100)
        ),
    }
)


QUERY_SCHEMA = vol.Schema(
    {
        vol.Optional(ATTR_CONFIG_ENTRY_ID): cv.string,
        vol.Optional("quantity", default="temperature"): vol.In(MEASURED_QUANTITIES),
        vol.Exclusive("start", "range"): cv.datetime,
        vol.Exclusive("hours", "range"): vol.All(
            vol.Coerce(float), vol.Range(min=0.1, max=24 * 3660)
        ),
        vol.Optional("end"): cv.datetime,
        vol.Optional("resolution", default="hour"): vol.In(RESOLUTIONS),
        vol.Optional("aggregate", default="mean"): vol.In(["mean", "min", "max"]),
        vol.Optional("time_of_day_after"): cv.time,
        vol.Optional("time_of_day_before"): cv.time,
        vol.Optional("weekdays"): [vol.All(vol.Coerce(int), vol.Range(0, 6))],
        vol.Optional("months"): [vol.All(vol.Coerce(int), vol.Range(1, 12))],
        vol.Optional("years"): [vol.All(vol.Coerce(int), vol.Range(1970, 2200))],
        vol.Optional("room"): cv.string,
        vol.Optional("above"): vol.Coerce(float),
        vol.Optional("include_sources", default=False): cv.boolean,
    }
)


def _aware(moment: datetime) -> datetime:
    """Date-time fields come without an offset: they are in Home Assistant's time zone."""
    if moment.tzinfo is None:
        return moment.replace(tzinfo=dt_util.get_default_time_zone())
    return moment


def _loaded_entry(hass: HomeAssistant, entry_id: str | None) -> RoomCanvasConfigEntry:
    entries = [
        entry
        for entry in hass.config_entries.async_entries(DOMAIN)
        if entry.state is ConfigEntryState.LOADED and entry_id in (None, entry.entry_id)
    ]
    if len(entries) != 1:
        raise ServiceValidationError(
            translation_domain=DOMAIN,
            translation_key="no_entry" if not entries else "ambiguous_entry",
        )
    return entries[0]


async def async_handle_query(call: ServiceCall) -> ServiceResponse:
    """Answer history questions for automations: series, and the share of a room above a value."""
    hass = call.hass
    entry = _loaded_entry(hass, call.data.get(ATTR_CONFIG_ENTRY_ID))
    if "recorder" not in hass.config.components:
        raise ServiceValidationError(
            translation_domain=DOMAIN, translation_key="recorder_not_loaded"
        )
    now = dt_util.utcnow()
    end = _aware(call.data["end"]) if "end" in call.data else now
    if "start" in call.data:
        start = _aware(call.data["start"])
    else:
        start = end - timedelta(hours=float(call.data.get("hours", 24)))
    request_data: dict[str, Any] = {
        "start": start.isoformat(),
        "end": end.isoformat(),
        "resolution": call.data["resolution"],
        "aggregate": call.data["aggregate"],
    }
    if "time_of_day_after" in call.data or "time_of_day_before" in call.data:
        request_data["time_of_day"] = {
            "after": call.data.get("time_of_day_after", time(0)).isoformat(),
            "before": call.data.get("time_of_day_before", time(0)).isoformat(),
        }
    for key in ("weekdays", "months", "years"):
        if key in call.data:
            request_data[key] = call.data[key]
    quantity = call.data["quantity"]
    room = call.data.get("room")
    rooms = {r["id"] for r in entry.runtime_data.bundle.rooms}
    if room is not None and room not in rooms:
        raise ServiceValidationError(
            translation_domain=DOMAIN,
            translation_key="unknown_room",
            translation_placeholders={"room": room, "rooms": ", ".join(sorted(rooms))},
        )
    try:
        request = parse_series_request(request_data, time_zone=hass.config.time_zone, now=now)
        roles = series_entities(hass, entry, (quantity,))
        if not call.data["include_sources"]:
            roles["sensors"] = {}
        if room is not None:
            roles["rooms"] = {k: v for k, v in roles["rooms"].items() if k == room}
        ids = all_entity_ids(roles)
        answer: dict[str, Any] = {
            "series": await async_query_series(hass, ids, request) if ids else {},
            "entities": roles,
        }
        if room is not None and "above" in call.data:
            answer["share_above"] = await async_share_above(
                hass,
                entry,
                room_id=room,
                quantity=quantity,
                threshold=call.data["above"],
                request=request,
            )
    except SeriesQueryError as err:
        raise ServiceValidationError(
            translation_domain=DOMAIN,
            translation_key=err.key,
            translation_placeholders={k: str(v) for k, v in err.placeholders.items()},
        ) from err
    return cast(ServiceResponse, answer)


def zigbee_application(hass: HomeAssistant) -> Any:
    """Return ZHA's zigpy ControllerApplication; raise ServiceValidationError without ZHA."""
    if "zha" not in hass.config.components:
        raise ServiceValidationError(translation_domain=DOMAIN, translation_key="zha_not_loaded")
    try:
        from homeassistant.components.zha.helpers import get_zha_gateway  # noqa: PLC0415

        return get_zha_gateway(hass).application_controller
    except (ImportError, ValueError, AttributeError) as err:
        raise ServiceValidationError(
            translation_domain=DOMAIN, translation_key="zha_not_loaded"
        ) from err


def reporting_targets(
    hass: HomeAssistant, entries: list[RoomCanvasConfigEntry]
) -> list[ReportingTarget]:
    """Return the ZHA devices bound to the entries, with the quantities RoomCanvas reads."""
    entities = er.async_get(hass)
    devices = dr.async_get(hass)
    found: dict[str, tuple[str, set[str]]] = {}
    for entry in entries:
        remembered: dict[str, str] = dict(entry.options.get(CONF_ZIGBEE, {}))
        for per_quantity in entry.runtime_data.runtime.bindings.values():
            for quantity, entity_id in per_quantity.items():
                registered = entities.async_get(entity_id)
                device = (
                    devices.async_get(registered.device_id)
                    if registered is not None and registered.device_id
                    else None
                )
                ieee = device_ieee(device) if registered and registered.platform == "zha" else None
                ieee = ieee or remembered.get(entity_id)
                if ieee is None:
                    continue
                name = (device.name_by_user or device.name) if device else entity_id
                found.setdefault(ieee, (name or ieee, set()))[1].add(quantity)
    return [
        ReportingTarget(ieee, name, frozenset(quantities))
        for ieee, (name, quantities) in sorted(found.items())
    ]


async def async_handle_configure_reporting(call: ServiceCall) -> ServiceResponse:
    """Set ZCL reporting on every bound ZHA sensor; answer per device what succeeded."""
    hass = call.hass
    entries: list[RoomCanvasConfigEntry] = [
        entry
        for entry in hass.config_entries.async_entries(DOMAIN)
        if entry.state is ConfigEntryState.LOADED
        and call.data.get(ATTR_CONFIG_ENTRY_ID) in (None, entry.entry_id)
    ]
    if not entries:
        raise ServiceValidationError(translation_domain=DOMAIN, translation_key="no_entry")
    application = zigbee_application(hass)
    try:
        settings = ReportingSettings(
            min_interval=call.data["min_interval"],
            max_interval=call.data["max_interval"],
            temperature_change=call.data["temperature_change"],
            humidity_change=call.data["humidity_change"],
            pressure_change=call.data["pressure_change"],
        )
    except ValueError as err:
        raise ServiceValidationError(
            translation_domain=DOMAIN,
            translation_key="invalid_reporting",
            translation_placeholders={"detail": str(err)},
        ) from err
    targets = reporting_targets(hass, entries)
    results = await async_configure_reporting(application, targets, settings)
    return cast(ServiceResponse, {"devices": results})


def async_register_services(hass: HomeAssistant) -> None:
    """Register the actions (once per Home Assistant run)."""
    hass.services.async_register(
        DOMAIN,
        SERVICE_QUERY,
        async_handle_query,
        schema=QUERY_SCHEMA,
        supports_response=SupportsResponse.ONLY,
    )
    hass.services.async_register(
        DOMAIN,
        SERVICE_CONFIGURE_REPORTING,
        async_handle_configure_reporting,
        schema=CONFIGURE_REPORTING_SCHEMA,
        supports_response=SupportsResponse.ONLY,
    )
