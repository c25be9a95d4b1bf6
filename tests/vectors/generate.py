"""Writes the shared test vectors for distance atlases, IDW and the sun: tests/vectors/*.json.

Run from the repository root: ``.venv/bin/python tests/vectors/generate.py``. The Python tests
check that the files are current (regenerating gives the same content, numbers to within the
last digits of rounding, which may differ between CPUs); the card's TypeScript tests read the
same files and must reproduce every decoded value exactly and every interpolated value within
0.01 K.

Over 500 lines: one writer per vector file, side by side, so that the files stay one set made by
one run.

``distance_atlas.json`` holds a tiny bundle excerpt (a 7 x 4 x 5 grid: two rooms, a wall with a
door, a sealed closet): the ``distances`` layout and its PNG images (base64) in the preprocessor's
encoding, the same fields in the earlier ``x-delta-u16`` one (``x_delta``), the decoded uint16
volumes (flat, [z][y][x] order), and cases of sensor values, query points, sampled distances
(metres, null = unreachable) and IDW results (null = no source reaches the point), plus room
statistics for a room mask.

``sun.json`` holds the sun's elevation and azimuth from ``custom_components/roomcanvas/sun.py``
for places from the tropics to both polar circles, at moments around the solstices, the
equinoxes and the DST changes of Europe and the United States, and at the ends of the range the
equations are good for; the card's ``sun.ts`` must match them within 0.01 degrees.
"""

from __future__ import annotations

import base64
import json
import sys
from datetime import UTC, datetime, timedelta
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from custom_components.roomcanvas.distance_fields import DistanceFields  # noqa: E402
from custom_components.roomcanvas.interpolation import (  # noqa: E402
    Interpolator,
    SourceValues,
)
from custom_components.roomcanvas.sun import sun_position  # noqa: E402
from roomcanvas_preprocess.atlas import X_DELTA, encode_atlases, encode_distances  # noqa: E402
from roomcanvas_preprocess.distance import (  # noqa: E402
    geodesic_distance_field,
    outside_distance_field,
)

HERE = Path(__file__).resolve().parent
VOXEL = 0.25
ORIGIN = (-0.5, 0.0, 1.0)
SENSORS = {
    "sensor.living_room": (-0.1, 0.4, 1.4),
    "sensor.bedroom": (1.05, 0.62, 1.9),
    "sensor.closet": (0.85, 0.3, 1.15),
}


def _grid() -> tuple[np.ndarray[Any, np.dtype[np.bool_]], np.ndarray[Any, np.dtype[np.bool_]]]:
    """blocked[z, y, x] (5 x 4 x 7) and the openings to outside of the tiny home."""
    blocked = np.zeros((5, 4, 7), dtype=np.bool_)
    blocked[:, :, 3] = True  # a wall at x index 3
    blocked[2, :3, 3] = False  # its door
    blocked[0, :, 4:] = True  # a sealed closet: walled off at z index 0 ...
    blocked[1, :, 4:] = True
    blocked[0, 1:3, 5] = False  # ... with air inside that nothing reaches from the rooms
    openings = np.zeros_like(blocked)
    openings[3:5, 1:3, 0] = True  # a window on the living room's outer face (free voxels)
    return blocked, openings


def _point(p: np.ndarray[Any, np.dtype[np.float64]]) -> list[float]:
    return [float(c) for c in p]


def _number(x: float | None) -> float | None:
    return None if x is None or not np.isfinite(x) else float(x)


def build() -> dict[str, Any]:
    """The content of distance_atlas.json."""
    blocked, openings = _grid()
    fields = {}
    positions = {}
    for sensor, p in SENSORS.items():
        try:
            fields[sensor] = geodesic_distance_field(blocked, VOXEL, p, ORIGIN)
        except ValueError:
            continue
        positions[sensor] = p
    fields["outside"] = outside_distance_field(blocked, VOXEL, openings)
    encoded = {k: encode_distances(v) for k, v in fields.items()}
    # the sealed closet's air is in the mask: a coded voxel no path reaches
    atlases = encode_atlases(
        encoded, voxel_size=VOXEL, origin=ORIGIN, positions=positions, coded=~blocked
    )
    images = {name: base64.b64encode(png).decode("ascii") for name, png in atlases.images.items()}
    earlier = encode_atlases(
        encoded, voxel_size=VOXEL, origin=ORIGIN, positions=positions, encoding=X_DELTA
    )

    decoded_fields = DistanceFields.from_description(atlases.layout, atlases.images.__getitem__)
    interpolator = Interpolator(decoded_fields)
    rng = np.random.default_rng(2021)
    lo = np.array(ORIGIN)
    hi = lo + VOXEL * np.array([7, 4, 5])
    points = [*rng.uniform(lo, hi, (12, 3)), *(np.array(p) for p in SENSORS.values())]
    points.append(lo + VOXEL * np.array([5.5, 1.5, 0.5]))  # inside the sealed closet
    points.append(lo - 1.0)  # outside the grid
    point_list = [_point(p) for p in points]

    cases = []
    for name, sensors, outdoor, power in (
        ("all sensors", {"sensor.living_room": 21.5, "sensor.bedroom": 18.25}, 4.0, 2.0),
        (
            "a sensor without a value, the closet's sensor",
            {"sensor.living_room": None, "sensor.bedroom": 19.0, "sensor.closet": 25.0},
            4.0,
            2.0,
        ),
        (
            "no outdoor value, power 3",
            {"sensor.living_room": 22.0, "sensor.bedroom": 17.0},
            None,
            3.0,
        ),
        ("nothing has a value", {}, None, 2.0),
    ):
        values = SourceValues(sensors, outdoor)
        interp = Interpolator(decoded_fields, power=power)
        result = interp.values_at(np.array(point_list), values)
        cases.append(
            {
                "name": name,
                "power": power,
                "sensors": sensors,
                "outdoor": outdoor,
                "expected": [_number(v) for v in result],
            }
        )

    distances = {
        field_id: [_number(d) for d in decoded_fields.sample(field_id, np.array(point_list))]
        for field_id in decoded_fields.fields
    }
    room = np.zeros_like(blocked)
    room[:, :, :3] = True  # the living room (x index < 3)
    room_weights = interpolator.room(room)
    room_values = SourceValues({"sensor.living_room": 21.5, "sensor.bedroom": 18.25}, 4.0)
    stats = room_weights.statistics(room_values, above=20.0, below=19.0)
    return {
        "description": "RoomCanvas shared test vectors: distance atlas decoding and IDW",
        "generator": "tests/vectors/generate.py",
        "distances": atlases.layout,
        "images": images,
        "x_delta": {
            "distances": earlier.layout,
            "images": {
                name: base64.b64encode(png).decode("ascii") for name, png in earlier.images.items()
            },
        },
        "decoded": {k: v.reshape(-1).tolist() for k, v in encoded.items()},
        "points": point_list,
        "sampled_distances": distances,
        "source_order": interpolator.source_ids,
        "cases": cases,
        "room": {
            "mask": room.reshape(-1).astype(int).tolist(),
            "sensors": dict(room_values.sensors),
            "outdoor": room_values.outdoor,
            "power": interpolator.power,
            "above": 20.0,
            "below": 19.0,
            "sampled_voxels": room_weights.index.tolist(),
            "expected": {
                "mean": stats.mean,
                "minimum": stats.minimum,
                "maximum": stats.maximum,
                "fraction_above": stats.fraction_above,
                "fraction_below": stats.fraction_below,
                "covered_fraction": stats.covered_fraction,
            },
        },
    }


#: (name, latitude, longitude): both hemispheres, the tropics, and both polar circles.
SUN_PLACES = [
    ("Potsdam", 52.3906, 13.0645),
    ("Sydney", -33.87, 151.21),
    ("Reykjavik", 64.15, -21.94),
    ("Singapore", 1.29, 103.85),
    ("New York", 40.71, -74.0),
    ("Tromso (midnight sun, polar night)", 69.65, 18.96),
    ("McMurdo Station", -77.85, 166.67),
]
#: Days (UTC) around which the sun is sampled every 3 hours 7 minutes, from 00:13 on.
SUN_DAYS = [
    "2026-03-20",  # March equinox
    "2026-06-21",  # June solstice
    "2026-09-23",  # September equinox
    "2026-12-21",  # December solstice
    "2026-03-29",  # Europe's clocks go forward (01:00 UTC)
    "2026-10-25",  # Europe's clocks go back (01:00 UTC)
    "2026-03-08",  # the United States' clocks go forward (07:00 UTC for New York)
    "2026-11-01",  # ... and back (06:00 UTC)
    "1970-01-01",
    "2049-07-04",
]


def build_sun() -> dict[str, Any]:
    """The content of sun.json."""
    cases = []
    for day in SUN_DAYS:
        midnight = datetime.fromisoformat(day).replace(tzinfo=UTC).timestamp()
        moments = [midnight + 13 * 60 + i * (3 * 3600 + 7 * 60) for i in range(8)]
        for name, latitude, longitude in SUN_PLACES:
            elevation, azimuth = sun_position(moments, latitude, longitude)
            cases.append(
                {
                    "place": name,
                    "latitude": latitude,
                    "longitude": longitude,
                    "timestamps": moments,
                    "elevation": [round(float(e), 6) for e in elevation],
                    "azimuth": [round(float(a), 6) for a in azimuth],
                }
            )
    return {
        "description": "RoomCanvas shared test vectors: the sun's position (NOAA, sun.py)",
        "generator": "tests/vectors/generate.py",
        "units": "timestamps: POSIX seconds (UTC); elevation, azimuth: degrees",
        "cases": cases,
    }


#: The boundaries home: west and east rooms side by side (x 0-2, 2-4 m), a balcony (x 4-6 m),
#: one level 1 m high, plan y 0-2 m; 0.25 m voxels. Distances are straight lines (mm).
B_VOXEL = 0.25
B_ORIGIN = (0.0, 0.0, -2.0)
B_DIMS = (24, 4, 8)
B_DOCUMENT: dict[str, Any] = {
    "levels": [{"id": "l", "elevation": 0.0, "height": 1.0}],
    "rooms": [
        {"id": "west", "level": "l", "outdoor": False, "polygon": [[0, 0], [2, 0], [2, 2], [0, 2]]},
        {"id": "east", "level": "l", "outdoor": False, "polygon": [[2, 0], [4, 0], [4, 2], [2, 2]]},
        {
            "id": "balcony",
            "level": "l",
            "outdoor": True,
            "polygon": [[4, 0], [6, 0], [6, 2], [4, 2]],
        },
    ],
    "sensors": [
        {"sensor": "w", "room": "west", "outdoor": False, "position": [0.8, 0.5, -1.1]},
        {"sensor": "e", "room": "east", "outdoor": False, "position": [3.1, 0.5, -0.9]},
        {"sensor": "b", "room": "balcony", "outdoor": True, "position": [5.2, 0.5, -1.0]},
    ],
    "openings": [
        {
            "id": "west-window",
            "type": "window",
            "rooms": [None, "west"],
            "u_value": 1.1,
            "width": 1.2,
            "height": 1.0,
            "center": [0.0, 0.5, -1.0],
        },
        {
            "id": "balcony-door",
            "type": "door",
            "rooms": ["balcony", "east"],
            "u_value": 1.8,
            "width": 0.9,
            "height": 1.0,
            "center": [4.0, 0.5, -1.5],
        },
        {
            "id": "inner-door",
            "type": "door",
            "rooms": ["west", "east"],
            "width": 0.9,
            "height": 1.0,
            "center": [2.0, 0.5, -1.0],
        },
    ],
}
B_NOW = datetime(2026, 1, 15, 9, 0, tzinfo=UTC)
#: (name, quantity, rule, home temperature unit, sensor states, offsets, west window open).
#: A state is (value, unit, minutes since its last report).
B_CASES: list[
    tuple[str, str, str, str, dict[str, tuple[str, str, float]], dict[str, float], bool]
] = [
    (
        "windows closed",
        "temperature",
        "boundary",
        "°C",
        {"w": ("21.0", "°C", 1), "e": ("22.5", "°C", 3), "b": ("4.0", "°C", 2)},
        {},
        False,
    ),
    (
        "a °F source, offsets, a stale balcony (the weather's value outside)",
        "temperature",
        "boundary",
        "°C",
        {"w": ("20.6", "°C", 1), "e": ("71.6", "°F", 3), "b": ("3.0", "°C", 120)},
        {"w": 0.3, "e": -0.2},
        False,
    ),
    (
        "a Zigbee glitch is left out",
        "temperature",
        "boundary",
        "°C",
        {"w": ("-327.68", "°C", 1), "e": ("22.5", "°C", 3), "b": ("4.0", "°C", 2)},
        {},
        False,
    ),
    (
        "the west window open",
        "temperature",
        "boundary",
        "°C",
        {"w": ("21.0", "°C", 1), "e": ("22.5", "°C", 3), "b": ("4.0", "°C", 2)},
        {},
        True,
    ),
    (
        "the paper's rule",
        "temperature",
        "outdoor",
        "°C",
        {"w": ("21.0", "°C", 1), "e": ("22.5", "°C", 3), "b": ("4.0", "°C", 2)},
        {},
        False,
    ),
    (
        "a °F home",
        "temperature",
        "boundary",
        "°F",
        {"w": ("69.8", "°F", 1), "e": ("22.5", "°C", 3), "b": ("39.2", "°F", 2)},
        {"e": 0.4},
        False,
    ),
    (
        "humidity behind closed glass",
        "humidity",
        "boundary",
        "°C",
        {"w": ("48", "%", 1), "e": ("40", "%", 3), "b": ("85", "%", 2)},
        {"w": 2.0},
        False,
    ),
    (
        "humidity through the open window",
        "humidity",
        "boundary",
        "°C",
        {"w": ("48", "%", 1), "e": ("40", "%", 3), "b": ("85", "%", 2)},
        {},
        True,
    ),
]
#: The weather entity's values (the outdoor value when the balcony has none).
B_WEATHER = {"temperature": 5.0, "humidity": 80.0}


def _straight_field(position: list[float]) -> np.ndarray[Any, np.dtype[np.uint16]]:
    from custom_components.roomcanvas.distance_fields import GridGeometry

    geometry = GridGeometry(origin=B_ORIGIN, voxel_size=B_VOXEL, dims=B_DIMS)
    index = np.arange(int(np.prod(geometry.shape)))
    metres = np.linalg.norm(geometry.centres(index) - np.asarray(position), axis=1)
    return np.round(metres * 1000).astype(np.uint16).reshape(geometry.shape)


def build_boundaries() -> dict[str, Any]:
    """The content of boundaries.json."""
    from homeassistant.core import State

    from custom_components.roomcanvas.distance_fields import (
        DistanceField,
        GridGeometry,
    )
    from custom_components.roomcanvas.live import (
        converter,
        describe_boundaries,
        home_units,
    )
    from custom_components.roomcanvas.room_values import RoomAggregator
    from custom_components.roomcanvas.sources import (
        first_usable,
        read_measurement,
    )

    geometry = GridGeometry(origin=B_ORIGIN, voxel_size=B_VOXEL, dims=B_DIMS)
    raw = {s["sensor"]: _straight_field(s["position"]) for s in B_DOCUMENT["sensors"]}
    windows = [o["center"] for o in B_DOCUMENT["openings"] if o["id"] != "inner-door"]
    raw["outside"] = np.minimum(*[_straight_field(c) for c in windows])
    fields = DistanceFields(
        geometry,
        0.001,
        {
            sid: DistanceField(sid, values, None if sid == "outside" else tuple(s["position"]))
            for sid, values in raw.items()
            for s in [next((x for x in B_DOCUMENT["sensors"] if x["sensor"] == sid), {})]
        },
    )
    points = np.arange(0, int(np.prod(geometry.shape)), 5)
    cases = []
    for name, quantity, rule, unit, states, offsets, west_open in B_CASES:
        aggregator = RoomAggregator(B_DOCUMENT, fields, 2.0, rule)
        units = home_units(unit)
        readings = {}
        for sensor_id, (value, state_unit, age) in states.items():
            reported = B_NOW - timedelta(minutes=age)
            state = State(
                f"sensor.{sensor_id}",
                value,
                {"unit_of_measurement": state_unit},
                last_updated=reported,
                last_reported=reported,
            )
            readings[sensor_id] = read_measurement(
                state,
                state.entity_id,
                quantity,
                B_NOW,
                timedelta(minutes=60),
                offset=offsets.get(sensor_id, 0.0),
            )
        weather = State(
            "weather.home",
            "cloudy",
            {
                "temperature": B_WEATHER["temperature"],
                "temperature_unit": "°C",
                "humidity": B_WEATHER["humidity"],
            },
            last_updated=B_NOW,
            last_reported=B_NOW,
        )
        outdoor_reading = first_usable(
            [readings["b"], read_measurement(weather, "weather.home", quantity, B_NOW, None)]
        )
        outdoor = None if outdoor_reading is None else outdoor_reading.value
        values = {sid: r.value for sid, r in readings.items()}
        open_states = {"west-window": west_open, "balcony-door": False}
        rooms = aggregator.compute(values, outdoor, quantity=quantity, open_states=open_states)
        field = aggregator.field_values(points, values, outdoor, rooms)
        convert = converter(quantity, units)
        cases.append(
            {
                "name": name,
                "quantity": quantity,
                "rule": rule,
                "unit": units[quantity],
                "states": {
                    sid: {"state": v, "unit": u, "minutes_since_report": a}
                    for sid, (v, u, a) in states.items()
                },
                "offsets": offsets,
                "open": open_states,
                # The roomcanvas/home answer's boundaries: history replays by this rule.
                "boundaries": describe_boundaries(aggregator.openings, rule),
                # What the integration pushes to the card (roomcanvas/subscribe), in the unit.
                "live": {
                    "sensors": {
                        sid: {"value": _number(convert(r.value)), "problem": r.problem}
                        for sid, r in readings.items()
                    },
                    "rooms": {
                        rid: {
                            "value": _number(convert(v.value)),
                            "boundary": _number(convert(v.boundary)),
                            "boundary_gain": v.boundary_gain,
                        }
                        for rid, v in rooms.items()
                    },
                    "outdoor": _number(convert(outdoor)),
                },
                "voxels": points.tolist(),
                "expected": [_number(convert(float(v)) if np.isfinite(v) else None) for v in field],
            }
        )
    return {
        "description": "RoomCanvas shared test vectors: sources, window boundaries and the field",
        "generator": "tests/vectors/generate.py",
        "units": "distances: millimetres (65535 unreachable); values: each case's unit",
        "document": B_DOCUMENT,
        "grid": {"dims": list(B_DIMS), "origin": list(B_ORIGIN), "voxel_size": B_VOXEL},
        "fields": {sid: values.reshape(-1).tolist() for sid, values in raw.items()},
        "regions": aggregator.regions().tolist(),
        "power": 2.0,
        "now": B_NOW.isoformat(),
        "stale_minutes": 60,
        "weather": B_WEATHER,
        "cases": cases,
    }


def render(content: dict[str, Any]) -> str:
    """The file text: stable key order, two-space indentation, trailing newline."""
    return json.dumps(content, indent=2, sort_keys=True) + "\n"


def main() -> None:
    """Write the vector files."""
    (HERE / "distance_atlas.json").write_text(render(build()))
    (HERE / "sun.json").write_text(render(build_sun()))
    (HERE / "boundaries.json").write_text(render(build_boundaries()))


if __name__ == "__main__":
    main()
