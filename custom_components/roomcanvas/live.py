"""What the card draws, as the integration computed it: the ``roomcanvas/subscribe`` events.

The integration is the only place that turns Home Assistant states into values. The card gets,
for the home's current snapshot: every bundle sensor's value (converted, calibrated, checked for
plausibility and staleness; with the reason when it is left out), every room's value (what its
entity says) with its boundary (what its openings add to the field, see ``boundary.py``), every
opening to outside with its state and value, and the outdoor value. Temperatures are in the
home's unit (Home Assistant's unit system: °C or °F), humidity in %, pressure in hPa; IDW and
the boundary formula are affine, so the card's field in °F is the °C field converted.
"""

from __future__ import annotations

from typing import Any

from .boundary import CLOSED_GAIN, OTHER_ROOM_GAIN, R_SI, ExteriorOpening
from .runtime import HomeRuntime, Snapshot
from .sources import MEASURED_QUANTITIES
from .units import converter, home_units, shown_room_value

__all__ = ["boundary_description", "describe_boundaries", "home_units", "live_payload"]


def boundary_description(runtime: HomeRuntime) -> dict[str, Any]:
    """How openings to outside enter the field (``describe_boundaries``) for a runtime."""
    aggregator = next(iter(runtime.aggregators.values()), None)
    if aggregator is None:
        return describe_boundaries({}, "boundary")
    return describe_boundaries(aggregator.openings, aggregator.rule)


def describe_boundaries(openings: dict[str, list[ExteriorOpening]], rule: str) -> dict[str, Any]:
    """Per indoor room with openings to outside: ``k`` = area-weighted U · R_si (the glass is
    colder than the air by ``k`` times the difference to outside) and the openings' ids; with
    the closed-glass gain, the gain of a sensor in another room and the rule. The card needs it
    to draw the field and replay history by the same rule."""
    rooms: dict[str, Any] = {}
    for room_id, room_openings in openings.items():
        area = sum(o.area for o in room_openings)
        rooms[room_id] = {
            "k": round(sum(o.area * o.u_value for o in room_openings) / area * R_SI, 6),
            "openings": [o.id for o in room_openings],
            "always_open": any(o.always_open for o in room_openings),
        }
    return {
        "rule": rule,
        "closed_gain": CLOSED_GAIN,
        "other_room_gain": OTHER_ROOM_GAIN,
        "r_si": R_SI,
        "rooms": rooms,
    }


def live_payload(runtime: HomeRuntime, snapshot: Snapshot, units: dict[str, str]) -> dict[str, Any]:
    """The ``roomcanvas/subscribe`` event for a snapshot."""
    sensors: dict[str, dict[str, Any]] = {}
    for quantity, readings in snapshot.readings.items():
        convert = converter(quantity, units) if quantity in MEASURED_QUANTITIES else None
        for sensor_id, reading in readings.items():
            entry: dict[str, Any] = {"entity_id": reading.entity_id, "problem": reading.problem}
            if convert is None:
                entry["value"] = None if reading.value is None else reading.value > 0.5
            else:
                entry["value"] = convert(reading.value)
            if quantity in MEASURED_QUANTITIES:
                offset = runtime.calibration.get(sensor_id, {}).get(quantity, 0.0)
                entry["offset"] = offset
            sensors.setdefault(sensor_id, {})[quantity] = entry
    rooms: dict[str, dict[str, Any]] = {}
    for room_id in runtime.home.room_ids:
        per: dict[str, Any] = {"window": snapshot.windows.get(room_id)}
        for quantity, values in snapshot.rooms.items():
            value = values.get(room_id)
            if value is None:
                continue
            convert = converter(quantity, units)
            per[quantity] = {
                "value": shown_room_value(quantity, value.value, units),
                "sensor_mean": convert(value.sensor_mean),
                "interpolated": value.interpolated,
                "boundary": convert(value.boundary),
                "boundary_gain": value.boundary_gain,
                "open": value.open,
            }
        rooms[room_id] = per
    openings: dict[str, dict[str, Any]] = {}
    aggregator = next(iter(runtime.aggregators.values()), None)
    if aggregator is not None:
        for room_id, room_openings in aggregator.openings.items():
            for opening in room_openings:
                openings[opening.id] = {
                    "room": room_id,
                    "open": snapshot.openings.get(opening.id),
                    "u_value": opening.u_value,
                    **{
                        quantity: converter(quantity, units)(values.get(opening.id))
                        for quantity, values in snapshot.opening_values.items()
                    },
                }
    outdoor: dict[str, Any] = {}
    for quantity, found in snapshot.outdoor.items():
        outdoor[quantity] = {
            "value": None if found is None else converter(quantity, units)(found.value),
            "entity_id": None if found is None else found.entity_id,
        }
    return {
        "units": units,
        "sensors": sensors,
        "rooms": rooms,
        "openings": openings,
        "outdoor": outdoor,
    }
