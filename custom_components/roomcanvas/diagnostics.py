"""Diagnostics of a RoomCanvas home: bindings, the bundle in summary, and its sources' states.

Also the sensors' calibration offsets, a running co-location calibration and the last result.

The floor plan stays private: no room outlines, positions, file hashes or location go out; the
home's coordinates and its name are redacted.
"""

from __future__ import annotations

from typing import Any

from homeassistant.components.diagnostics import async_redact_data
from homeassistant.core import HomeAssistant

from .data import RoomCanvasConfigEntry
from .services.calibrate import last_calibration, running_calibration

TO_REDACT = {"latitude", "longitude", "elevation", "bundle_path", "title", "name"}


async def async_get_config_entry_diagnostics(
    hass: HomeAssistant, entry: RoomCanvasConfigEntry
) -> dict[str, Any]:
    """Return what helps to understand a home's values, without its floor plan."""
    data = entry.runtime_data
    document = data.bundle.document
    snapshot = data.runtime.snapshot
    sources: dict[str, Any] = {}
    for entity_id in sorted(data.runtime.tracked_entities):
        state = hass.states.get(entity_id)
        sources[entity_id] = (
            None
            if state is None
            else {
                "state": state.state,
                "unit_of_measurement": state.attributes.get("unit_of_measurement"),
                "last_reported": getattr(state, "last_reported", state.last_updated).isoformat(),
            }
        )
    rooms = {
        quantity: {
            room_id: {
                "value": value.value,
                "sensor_mean": value.sensor_mean,
                "interpolated": value.interpolated,
                # What the room's openings to outside add: glass or outdoor air, and its weight.
                "boundary": value.boundary,
                "boundary_gain": value.boundary_gain,
                "open": value.open,
            }
            for room_id, value in per_room.items()
        }
        for quantity, per_room in snapshot.rooms.items()
    }
    run = running_calibration(hass, entry.entry_id)
    calibration = {
        # Bundle sensor id -> quantity -> offset (K, % or hPa), added to its readings.
        "offsets": data.options.calibration,
        "running": None if run is None else run.as_dict(),
        # Sensor names are the plan's: redacted like the rest of it.
        "last_result": async_redact_data(last_calibration(hass, entry.entry_id), TO_REDACT),
    }
    return {
        "entry": async_redact_data(
            {"data": dict(entry.data), "options": dict(entry.options), "title": entry.title},
            TO_REDACT,
        ),
        "bundle": {
            "version": document["version"],
            "generator": document.get("generator"),
            "rooms": [
                {"id": r["id"], "outdoor": r["outdoor"], "area_m2": r["area_m2"]}
                for r in document["rooms"]
            ],
            "sensors": [
                {"id": s["sensor"], "room": s.get("room"), "quantities": s["quantities"]}
                for s in document["sensors"]
            ],
            "files": sorted(document["files"]),
            "distance_volumes": isinstance(document.get("distance_volumes"), dict),
            "location": async_redact_data(document["location"], TO_REDACT),
        },
        "sources": sources,
        # How openings to outside enter the field (boundaries, or the paper's outdoor rule).
        "window_rule": data.options.window_rule,
        "rooms": rooms,
        "outdoor": {
            quantity: None if reading is None else reading.entity_id
            for quantity, reading in snapshot.outdoor.items()
        },
        "windows": snapshot.windows,
        "simulated": data.simulation is not None,
        "calibration": calibration,
    }
