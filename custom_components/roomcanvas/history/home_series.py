"""History of one home: which entities its series cover, and the share of a room above a value.

Glue between an entry (its bindings and room entities) and the history engine
(``history.async_query_series``), used by the ``roomcanvas/series`` websocket command and the
``roomcanvas.query`` action.
"""

from __future__ import annotations

from typing import Any

from homeassistant.core import HomeAssistant
from homeassistant.exceptions import HomeAssistantError
from homeassistant.util.unit_conversion import PressureConverter, TemperatureConverter

from .. import ids
from ..data import RoomCanvasConfigEntry
from ..entity import outside_entity_id, room_entity_ids
from ..sources import COMPUTE_UNITS, MEASURED_QUANTITIES, PLAUSIBLE, QUANTITY_HUMIDITY
from .buckets import align_series, time_weighted_average
from .query import SeriesRequest
from .recorder import EntitySeries, async_query_series


def series_entities(
    hass: HomeAssistant, entry: RoomCanvasConfigEntry, quantities: tuple[str, ...]
) -> dict[str, Any]:
    """Return the entities of an entry's home by role, for the given quantities.

    ``{"sensors": {sensor_id: {quantity: entity_id}}, "rooms": {room_id: {quantity: entity_id}},
    "outdoor": {quantity: entity_id}}`` — bound sources, room means (and, as ``window``, the
    room's window sensor) and the outside sensors.
    """
    runtime = entry.runtime_data.runtime
    sensors = {
        sid: {q: e for q, e in per.items() if q in quantities}
        for sid, per in runtime.bindings.items()
    }
    # A room's "window open" sensor too: history replays its windows' state (each bucket
    # holds the share of the time a window was open).
    keys = (*(("sensor", q) for q in quantities), ("binary_sensor", ids.WINDOW))
    rooms = room_entity_ids(hass, entry, keys) if quantities else {}
    outdoor: dict[str, str] = {}
    for quantity in quantities:
        if (outside := outside_entity_id(hass, entry, quantity)) is not None:
            outdoor[quantity] = outside
    return {
        "sensors": {sid: per for sid, per in sensors.items() if per},
        "rooms": rooms,
        "outdoor": outdoor,
    }


#: A bucket in which a window was open for at least this share of the time counts as open.
OPEN_SHARE = 0.5


def _to_unit(quantity: str, value: float, unit: str | None, target: str) -> float | None:
    """A value of ``quantity`` from ``unit`` (None: already the compute unit) to ``target``."""
    if quantity == QUANTITY_HUMIDITY or unit is None or unit == target:
        return value
    converter = TemperatureConverter if quantity == "temperature" else PressureConverter
    try:
        return float(converter.convert(value, unit, target))
    except HomeAssistantError:
        return None


def to_compute_unit(quantity: str, value: float, unit: str) -> float:
    """A value (a threshold) given in ``unit`` in the unit RoomCanvas computes ``quantity`` in."""
    converted = _to_unit(quantity, value, unit, COMPUTE_UNITS[quantity])
    return value if converted is None else converted


def canonical_series(
    series: dict[str, EntitySeries],
    roles: dict[str, Any],
    calibration: dict[str, dict[str, float]],
    units: dict[str, str],
) -> dict[str, EntitySeries]:
    """The series as the integration's live values are: in ``units`` (by quantity).

    A bound source's buckets go through the same rules as its live readings: converted to the
    compute unit, left out when implausible, its calibration offset added. Room means and the
    outside values (RoomCanvas's own entities) are only converted.
    """
    quantities: dict[str, tuple[str, str | None]] = {}
    for sensor_id, per in roles["sensors"].items():
        for quantity, entity_id in per.items():
            quantities[entity_id] = (quantity, sensor_id)
    for per in roles["rooms"].values():
        for quantity, entity_id in per.items():
            quantities.setdefault(entity_id, (quantity, None))
    for quantity, entity_id in roles["outdoor"].items():
        quantities.setdefault(entity_id, (quantity, None))
    result: dict[str, EntitySeries] = {}
    for entity_id, points in series.items():
        known = quantities.get(entity_id)
        if known is None or known[0] not in MEASURED_QUANTITIES:
            result[entity_id] = points
            continue
        quantity, sensor_id = known
        offset = None if sensor_id is None else calibration.get(sensor_id, {}).get(quantity, 0.0)
        result[entity_id] = _canonical_points(points, quantity, offset, units[quantity])
    return result


def _canonical_points(
    points: EntitySeries, quantity: str, offset: float | None, unit: str
) -> EntitySeries:
    """One series in ``unit``; a source's (``offset`` not None) checked and calibrated."""
    compute_unit = COMPUTE_UNITS[quantity]
    low, high = PLAUSIBLE[quantity]
    start: list[float] = []
    end: list[float] = []
    values: list[float] = []
    for t0, t1, raw in zip(points["start"], points["end"], points["value"], strict=True):
        value = _to_unit(quantity, raw, points["unit_of_measurement"], compute_unit)
        if value is not None and offset is not None:
            value = value + offset if low <= value <= high else None
            if value is not None and quantity == QUANTITY_HUMIDITY:
                value = min(max(value, 0.0), 100.0)
        shown = None if value is None else _to_unit(quantity, value, compute_unit, unit)
        if shown is None:
            continue
        start.append(t0)
        end.append(t1)
        values.append(round(shown, 4))
    return {**points, "start": start, "end": end, "value": values, "unit_of_measurement": unit}


def all_entity_ids(roles: dict[str, Any]) -> list[str]:
    """Return the entity ids of ``series_entities``' answer, each once, in a stable order."""
    ids: list[str] = []
    for per in [*roles["sensors"].values(), *roles["rooms"].values()]:
        ids.extend(per.values())
    ids.extend(roles["outdoor"].values())
    return list(dict.fromkeys(ids))


async def async_share_above(
    hass: HomeAssistant,
    entry: RoomCanvasConfigEntry,
    *,
    room_id: str,
    quantity: str,
    threshold: float,
    request: SeriesRequest,
) -> dict[str, Any]:
    """Return how much of a room was above ``threshold``, on average over the request's range.

    Per bucket, the room's air is interpolated from the sensors' bucket values (the outdoor value
    through the windows) and the share above the threshold taken; the shares are averaged
    weighted by bucket length. A bundle without distance volumes has no field inside the room:
    then a bucket counts wholly above or below by the room's mean.
    """
    shares = await async_shares_above(
        hass, entry, quantity=quantity, threshold=threshold, request=request, room_ids=[room_id]
    )
    return shares[room_id]


async def async_shares_above(
    hass: HomeAssistant,
    entry: RoomCanvasConfigEntry,
    *,
    quantity: str,
    threshold: float,
    request: SeriesRequest,
    room_ids: list[str] | None = None,
) -> dict[str, dict[str, Any]]:
    """Return ``async_share_above``'s answer for several rooms (default: all), from one query.

    Keyed by room id, in bundle order.
    """
    if quantity not in MEASURED_QUANTITIES:
        raise ValueError(f"quantity must be one of {', '.join(MEASURED_QUANTITIES)}")
    runtime = entry.runtime_data.runtime
    aggregator = runtime.aggregators[quantity]
    rooms = entry.runtime_data.home.room_ids
    wanted_rooms = rooms if room_ids is None else [r for r in room_ids if r in rooms]
    wanted_rooms += [r for r in room_ids or [] if r not in rooms]
    roles = series_entities(hass, entry, (quantity,))
    sources = {sid: per[quantity] for sid, per in roles["sensors"].items()}
    outdoor_entity = roles["outdoor"].get(quantity)
    room_entities = {
        room_id: entity
        for room_id in wanted_rooms
        if (entity := roles["rooms"].get(room_id, {}).get(quantity)) is not None
    }
    window_entities = {
        room_id: per["window"] for room_id, per in roles["rooms"].items() if "window" in per
    }
    wanted = [*sources.values(), *([outdoor_entity] if outdoor_entity else [])]
    wanted += list(room_entities.values()) + list(window_entities.values())
    if not wanted:
        return {
            room_id: {"room": room_id, "threshold": threshold, "share_above": None, "buckets": 0}
            for room_id in wanted_rooms
        }
    series = canonical_series(
        await async_query_series(hass, list(dict.fromkeys(wanted)), request),
        roles,
        entry.runtime_data.runtime.calibration,
        dict(COMPUTE_UNITS),
    )
    aligned = align_series(series)
    shares: dict[str, list[float | None]] = {room_id: [] for room_id in wanted_rooms}
    for index in range(len(aligned.start)):
        values = {sid: aligned.values[e][index] for sid, e in sources.items()}
        outdoor = aligned.values[outdoor_entity][index] if outdoor_entity else None
        # A room's windows count as open in a bucket they were open for at least half of.
        open_rooms = {
            room_id
            for room_id, entity in window_entities.items()
            if (share := aligned.values[entity][index]) is not None and share >= OPEN_SHARE
        }
        open_states = {
            opening.id: opening.room in open_rooms
            for openings in aggregator.openings.values()
            for opening in openings
        }
        means = aggregator.compute(values, outdoor, quantity=quantity, open_states=open_states)
        for room_id in wanted_rooms:
            share = aggregator.share_above(
                room_id,
                threshold,
                values,
                outdoor,
                quantity=quantity,
                open_states=open_states,
                rooms=means,
            )
            if share is None:
                # No field inside the room: the room counts wholly above or below by its mean.
                room_value = means.get(room_id)
                mean = None if room_value is None else room_value.value
                room_entity = room_entities.get(room_id)
                if mean is None and room_entity is not None:
                    mean = aligned.values[room_entity][index]
                share = None if mean is None else float(mean > threshold)
            shares[room_id].append(share)
    answer: dict[str, dict[str, Any]] = {}
    for room_id in wanted_rooms:
        average = time_weighted_average(aligned.start, aligned.end, shares[room_id])
        answer[room_id] = {
            "room": room_id,
            "threshold": threshold,
            "share_above": None if average is None else round(average, 4),
            "buckets": sum(share is not None for share in shares[room_id]),
            "interpolated": aggregator.interpolator is not None,
        }
    return answer
