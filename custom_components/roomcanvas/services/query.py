"""``roomcanvas.query``: the climate history of a home for automations, in the live values' form."""

from __future__ import annotations

import math
from collections.abc import Mapping
from datetime import datetime, time, timedelta
from typing import Any, cast

import voluptuous as vol
from homeassistant.core import ServiceCall, ServiceResponse
from homeassistant.exceptions import ServiceValidationError
from homeassistant.helpers import config_validation as cv
from homeassistant.util import dt as dt_util

from ..const import DOMAIN
from ..history.home_series import (
    all_entity_ids,
    async_share_above,
    canonical_series,
    series_entities,
    to_compute_unit,
)
from ..history.query import RESOLUTIONS, YEARS, SeriesQueryError, parse_series_request
from ..history.recorder import async_query_series
from ..live import home_units
from ..sources import MEASURED_QUANTITIES
from .entry_lookup import ATTR_CONFIG_ENTRY_ID, service_entry

SERVICE_QUERY = "query"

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
        vol.Optional("years"): [vol.All(vol.Coerce(int), vol.Range(YEARS.start, YEARS.stop - 1))],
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


def _time_range(data: Mapping[str, Any], now: datetime) -> tuple[datetime, datetime]:
    """The call's range: ``start`` to ``end`` (default now), or the ``hours`` before ``end``."""
    end = _aware(data["end"]) if "end" in data else now
    if "start" in data:
        return _aware(data["start"]), end
    try:
        return end - timedelta(hours=float(data.get("hours", 24))), end
    except OverflowError as err:
        # The range would begin before the first day of the calendar.
        raise ServiceValidationError(
            translation_domain=DOMAIN,
            translation_key="date_out_of_range",
            translation_placeholders={"field": "end"},
        ) from err


async def async_handle_query(call: ServiceCall) -> ServiceResponse:
    """Answer history questions for automations: series, and the share of a room above a value."""
    hass = call.hass
    entry = service_entry(hass, call.data.get(ATTR_CONFIG_ENTRY_ID))
    if "recorder" not in hass.config.components:
        raise ServiceValidationError(
            translation_domain=DOMAIN, translation_key="recorder_not_loaded"
        )
    if "above" in call.data and not math.isfinite(call.data["above"]):
        raise ServiceValidationError(
            translation_domain=DOMAIN,
            translation_key="not_finite",
            translation_placeholders={"field": "above"},
        )
    now = dt_util.utcnow()
    start, end = _time_range(call.data, now)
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
    rooms = set(entry.runtime_data.home.room_ids)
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
        units = home_units(hass.config.units.temperature_unit)
        series = await async_query_series(hass, ids, request) if ids else {}
        answer: dict[str, Any] = {
            # As the card gets them: converted, checked and calibrated, in the home's unit.
            "series": canonical_series(
                series, roles, entry.runtime_data.runtime.calibration, units
            ),
            "entities": roles,
        }
        if room is not None and "above" in call.data:
            answer["share_above"] = await async_share_above(
                hass,
                entry,
                room_id=room,
                quantity=quantity,
                # Given in the home's unit, like the values.
                threshold=to_compute_unit(quantity, call.data["above"], units[quantity]),
                request=request,
            )
    except SeriesQueryError as err:
        raise ServiceValidationError(
            translation_domain=DOMAIN,
            translation_key=err.key,
            translation_placeholders={k: str(v) for k, v in err.placeholders.items()},
        ) from err
    return cast(ServiceResponse, answer)
