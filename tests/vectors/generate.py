"""Writes the shared test vectors for distance atlases, IDW and the sun: tests/vectors/*.json.

Run from the repository root: ``.venv/bin/python tests/vectors/generate.py``. The Python tests
check that the files are current (regenerating gives the same content, numbers to within the
last digits of rounding, which may differ between CPUs); the card's TypeScript tests read the
same files and must reproduce every decoded value exactly and every interpolated value within
0.01 K.

``distance_atlas.json`` holds a tiny bundle excerpt (a 7 x 4 x 5 grid: two rooms, a wall with a
door, a sealed closet): the ``distances`` layout and its PNG images (base64), the decoded uint16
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
from datetime import UTC, datetime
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
from roomcanvas_preprocess.atlas import encode_atlases, encode_distances  # noqa: E402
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


def _number(x: float) -> float | None:
    return None if not np.isfinite(x) else float(x)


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
    atlases = encode_atlases(encoded, voxel_size=VOXEL, origin=ORIGIN, positions=positions)
    images = {name: base64.b64encode(png).decode("ascii") for name, png in atlases.images.items()}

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


def render(content: dict[str, Any]) -> str:
    """The file text: stable key order, two-space indentation, trailing newline."""
    return json.dumps(content, indent=2, sort_keys=True) + "\n"


def main() -> None:
    """Write the vector files."""
    (HERE / "distance_atlas.json").write_text(render(build()))
    (HERE / "sun.json").write_text(render(build_sun()))


if __name__ == "__main__":
    main()
