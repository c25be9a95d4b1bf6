"""Websocket commands of the card.

``roomcanvas/homes``: the loaded homes, each its entry id and title, for the card's editor (which
offers them as a choice) and for a card without ``entry`` when there are several. Any logged-in
user may ask, like for ``roomcanvas/home``.

``roomcanvas/home``: what the card needs to show an entry's home — the bundle's manifest, the URLs
of its files (served to logged-in users by ``views.BundleFileView``), which entity feeds each
bundle sensor, the room entities, the outdoor sources, and the interpolation settings.
"""

from __future__ import annotations

from typing import Any

import voluptuous as vol
from homeassistant.components import websocket_api
from homeassistant.components.websocket_api.connection import ActiveConnection
from homeassistant.components.websocket_api.decorators import async_response, websocket_command
from homeassistant.components.websocket_api.messages import event_message
from homeassistant.core import HomeAssistant, callback
from homeassistant.util import dt as dt_util

from .data import EntryLookupError, RoomCanvasConfigEntry, loaded_entries, loaded_entry
from .entity import outside_entity_id, room_entity_ids
from .history.home_series import (
    all_entity_ids,
    async_shares_above,
    canonical_series,
    series_entities,
    to_compute_unit,
)
from .history.query import SeriesQueryError, SeriesRequest, parse_series_request
from .history.recorder import async_query_series
from .live import boundary_description, home_units, live_payload
from .sources import MEASURED_QUANTITIES
from .views import file_url

ROOM_ENTITY_KEYS = (("sensor", "temperature"), ("sensor", "humidity"), ("binary_sensor", "window"))


@callback
def async_register_websocket_commands(hass: HomeAssistant) -> None:
    """Register the card's websocket commands (once per Home Assistant run)."""
    websocket_api.async_register_command(hass, websocket_homes)
    websocket_api.async_register_command(hass, websocket_home)
    websocket_api.async_register_command(hass, websocket_series)
    websocket_api.async_register_command(hass, websocket_subscribe)


@callback
def _find_entry(
    hass: HomeAssistant, connection: ActiveConnection, msg: dict[str, Any]
) -> RoomCanvasConfigEntry | None:
    """Return the entry a message asks for, or send an error and return None."""
    try:
        return loaded_entry(hass, msg.get("entry_id"))
    except EntryLookupError as err:
        if err.key == "not_found":
            message = f"No loaded RoomCanvas home with entry id {msg['entry_id']!r}"
        elif err.key == "no_entry":
            message = "No RoomCanvas home is set up"
        else:
            message = (
                "Several RoomCanvas homes are set up; set the card's entry option to one of "
                + ", ".join(f"{e.entry_id} ({e.title})" for e in err.entries)
            )
        connection.send_error(msg["id"], err.key, message)
    return None


def home_payload(hass: HomeAssistant, entry: RoomCanvasConfigEntry) -> dict[str, Any]:
    """Return the ``roomcanvas/home`` answer for an entry."""
    data = entry.runtime_data
    bundle = data.bundle
    found = room_entity_ids(hass, entry, ROOM_ENTITY_KEYS)
    rooms = {room_id: found.get(room_id, {}) for room_id in data.home.room_ids}
    options = data.options
    stale = options.stale_after
    return {
        "entry_id": entry.entry_id,
        "title": entry.title,
        "bundle": bundle.document,
        "files": {
            name: file_url(entry.entry_id, name, listed["sha256"])
            for name, listed in bundle.files.items()
        },
        # The runtime's bindings: those of the options, or the simulated sensors.
        "sensors": data.runtime.bindings,
        "rooms": rooms,
        # RoomCanvas's own outside sensors: the first outdoor source with a value.
        "outdoor": {
            quantity: outside_entity_id(hass, entry, quantity)
            for quantity in ("temperature", "humidity")
        },
        "outdoor_sources": options.outdoor,
        "idw_power": options.idw_power,
        "stale_after_s": None if stale is None else stale.total_seconds(),
        # How the openings to outside enter the field (for history playback by the same rule).
        "boundaries": boundary_description(data.runtime),
        "units": home_units(hass.config.units.temperature_unit),
    }


def homes_payload(hass: HomeAssistant) -> dict[str, Any]:
    """Return the ``roomcanvas/homes`` answer: the loaded entries, in Home Assistant's order."""
    return {
        "homes": [
            {"entry_id": entry.entry_id, "title": entry.title} for entry in loaded_entries(hass)
        ]
    }


@websocket_command({vol.Required("type"): "roomcanvas/homes"})
@callback
def websocket_homes(hass: HomeAssistant, connection: ActiveConnection, msg: dict[str, Any]) -> None:
    """Answer with the homes a card can show (entry id and title of each loaded entry)."""
    connection.send_result(msg["id"], homes_payload(hass))


@websocket_command({vol.Required("type"): "roomcanvas/home", vol.Optional("entry_id"): str})
@callback
def websocket_home(hass: HomeAssistant, connection: ActiveConnection, msg: dict[str, Any]) -> None:
    """Answer with everything the card needs to show a home."""
    entry = _find_entry(hass, connection, msg)
    if entry is not None:
        connection.send_result(msg["id"], home_payload(hass, entry))


@websocket_command({vol.Required("type"): "roomcanvas/subscribe", vol.Optional("entry_id"): str})
@callback
def websocket_subscribe(
    hass: HomeAssistant, connection: ActiveConnection, msg: dict[str, Any]
) -> None:
    """Push what the card draws (``live.live_payload``) now and after every change.

    Events: ``{"values": payload}`` when values change; ``{"ended": reason}`` once when the
    entry stops (reloaded, removed, Home Assistant stopping): the card subscribes again.
    Unsubscribing (or closing the connection) stops the events.
    """
    entry = _find_entry(hass, connection, msg)
    if entry is None:
        return
    runtime = entry.runtime_data.runtime
    units = home_units(hass.config.units.temperature_unit)
    last: dict[str, Any] | None = None

    @callback
    def forward() -> None:
        nonlocal last
        payload = live_payload(runtime, runtime.snapshot, units)
        if payload != last:
            last = payload
            connection.send_message(event_message(msg["id"], {"values": payload}))

    remove_listener = runtime.async_add_listener(forward)

    @callback
    def ended() -> None:
        remove_listener()
        connection.subscriptions.pop(msg["id"], None)
        connection.send_message(event_message(msg["id"], {"ended": "reloaded"}))

    remove_stop = runtime.async_add_stop_listener(ended)

    @callback
    def remove() -> None:
        # Home Assistant takes the subscription off the connection itself.
        remove_listener()
        remove_stop()

    connection.subscriptions[msg["id"]] = remove
    connection.send_result(msg["id"])
    forward()


_REQUEST_KEYS = (
    "start",
    "end",
    "resolution",
    "aggregate",
    "time_of_day",
    "weekdays",
    "months",
    "years",
)


@websocket_command(
    {
        vol.Required("type"): "roomcanvas/series",
        vol.Optional("entry_id"): str,
        vol.Optional("quantities", default=list(MEASURED_QUANTITIES)): [
            vol.In(MEASURED_QUANTITIES)
        ],
        **{vol.Optional(key): object for key in _REQUEST_KEYS},
        vol.Optional("threshold"): {
            vol.Required("value"): vol.All(vol.Coerce(float), vol.Range(min=-1e6, max=1e6)),
            vol.Optional("quantity"): vol.In(MEASURED_QUANTITIES),
            vol.Optional("direction", default="above"): vol.In(["above", "below"]),
        },
    }
)
@async_response
async def websocket_series(
    hass: HomeAssistant, connection: ActiveConnection, msg: dict[str, Any]
) -> None:
    """Answer the history of a home: its sources, room means and outside values over a range.

    The answer: ``{"series": {entity_id: {start, end, value, unit_of_measurement, sources}},
    "entities": {"sensors": ..., "rooms": ..., "outdoor": ...}}`` (see ``history/recorder.py``
    and ``home_series.series_entities``). With ``threshold`` (``{value, quantity?, direction?}``)
    also ``"shares": {room_id: share}``: the share (0-1) of each room's volume above (or below)
    the value, averaged over the range (``home_series.async_shares_above``; null: no data).
    """
    entry = _find_entry(hass, connection, msg)
    if entry is None:
        return
    if "recorder" not in hass.config.components:
        connection.send_error(msg["id"], "recorder_not_loaded", "The recorder is not loaded")
        return
    try:
        request = parse_series_request(
            {key: msg[key] for key in _REQUEST_KEYS if key in msg},
            time_zone=hass.config.time_zone,
            now=dt_util.utcnow(),
        )
        roles = series_entities(hass, entry, tuple(msg["quantities"]))
        ids = all_entity_ids(roles)
        units = home_units(hass.config.units.temperature_unit)
        series = await async_query_series(hass, ids, request) if ids else {}
        # In the live values' form: converted, checked and calibrated as they are.
        series = canonical_series(series, roles, entry.runtime_data.runtime.calibration, units)
        result: dict[str, Any] = {"series": series, "entities": roles, "units": units}
        if (threshold := msg.get("threshold")) is not None:
            result["threshold"], result["shares"] = await _shares(
                hass, entry, threshold, msg["quantities"], request, units=units
            )
    except SeriesQueryError as err:
        connection.send_error(msg["id"], err.key, str(err))
        return
    connection.send_result(msg["id"], result)


async def _shares(
    hass: HomeAssistant,
    entry: RoomCanvasConfigEntry,
    threshold: dict[str, Any],
    quantities: list[str],
    request: SeriesRequest,
    *,
    units: dict[str, str],
) -> tuple[dict[str, Any], dict[str, float | None]]:
    """The threshold (in the home's unit) as understood and each room's share above (or
    below) it."""
    quantity = threshold.get("quantity") or (quantities[0] if quantities else "temperature")
    value = float(threshold["value"])
    below = threshold["direction"] == "below"
    compute = to_compute_unit(quantity, value, units[quantity])
    answers = await async_shares_above(
        hass, entry, quantity=quantity, threshold=compute, request=request
    )
    shares: dict[str, float | None] = {}
    for room_id, answer in answers.items():
        above = answer["share_above"]
        shares[room_id] = None if above is None else round(1.0 - above, 4) if below else above
    return {"value": value, "quantity": quantity, "direction": threshold["direction"]}, shares
