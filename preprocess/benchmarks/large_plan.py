"""A large plan for the scale benchmark: a 300 m² single-level floor of 30 rooms.

The floor is a 30 m x 10 m slab (plan x along the facades, plan y across): a corridor along
the middle (two halls, 1.5 m wide, joined by an open passage) with a row of rooms on each side
(14 each, of unequal widths, 4.25 m deep). Every side room has a door to the corridor, a window
in its facade and a sensor in its middle; the halls have a sensor each, the west hall the
front door and the east hall a window at the end: 30 rooms, 31 openings to outside or between
rooms (30 doors and passages), 30 windows and 30 sensors.

Run: .venv/bin/python preprocess/benchmarks/large_plan.py [-o plan.yaml] [--rooms-per-side N]
(the default writes the YAML to standard output). ``build_large.py`` builds it.
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path
from typing import Any

import yaml

LENGTH_M = 30.0  # along the facades (plan x)
DEPTH_M = 10.0  # across (plan y)
CORRIDOR_M = 1.5
HEIGHT_M = 2.6


def _widths(count: int, total: float) -> list[float]:
    """``count`` room widths (metres, multiples of 5 cm) of unequal sizes summing to ``total``."""
    raw = [1.0 + 0.3 * math.sin(1.7 * i + 0.4) for i in range(count)]
    scale = total / sum(raw)
    widths = [round(w * scale * 20) / 20 for w in raw]
    widths[-1] = round((total - sum(widths[:-1])) * 20) / 20
    return widths


def _round(value: float) -> float:
    return round(value, 3)


def large_plan(rooms_per_side: int = 14) -> dict[str, Any]:
    """The plan as data (version 1 plan format): ``2 * rooms_per_side + 2`` rooms."""
    south = (DEPTH_M - CORRIDOR_M) / 2  # the south rooms' depth; the corridor starts there
    north = south + CORRIDOR_M
    middle = LENGTH_M / 2
    rooms: list[dict[str, Any]] = [
        {
            "id": "hall-west",
            "name": "West hall",
            "group": "circulation",
            "polygon": [[0.0, south], [middle, south], [middle, north], [0.0, north]],
        },
        {
            "id": "hall-east",
            "name": "East hall",
            "group": "circulation",
            "polygon": [[middle, south], [LENGTH_M, south], [LENGTH_M, north], [middle, north]],
        },
    ]
    openings: list[dict[str, Any]] = [
        {
            "id": "front-door",
            "type": "door",
            "wall": {"room": "hall-west", "edge": 3},
            "offset": 0.25,
            "width": 1.0,
            "height": 2.1,
        },
        {
            "id": "hall-passage",
            "type": "passage",
            "wall": {"room": "hall-west", "edge": 1},
            "offset": 0.2,
            "width": 1.1,
            "height": 2.1,
        },
        {
            "id": "hall-east-window",
            "type": "window",
            "wall": {"room": "hall-east", "edge": 1},
            "offset": 0.3,
            "width": 0.9,
            "sill": 0.9,
            "height": 1.4,
        },
    ]
    sensors: list[dict[str, Any]] = [
        {
            "id": hall,
            "name": name,
            "position": [_round(x), _round((south + north) / 2), 1.6],
            "quantities": ["temperature"],
        }
        for hall, name, x in (
            ("hall-west", "West hall", middle / 2),
            ("hall-east", "East hall", middle * 1.5),
        )
    ]
    for side, y0, y1 in (("south", 0.0, south), ("north", north, DEPTH_M)):
        x = 0.0
        for number, width in enumerate(_widths(rooms_per_side, LENGTH_M), start=1):
            room = f"{side}-{number:02d}"
            x0, x1 = _round(x), _round(x + width)
            x += width
            # counter-clockwise from the south-west corner: edge 0 runs along y0, edge 2 along y1
            rooms.append(
                {
                    "id": room,
                    "name": f"{side.capitalize()} room {number}",
                    "group": "living" if number % 3 else "sleeping",
                    "polygon": [[x0, y0], [x1, y0], [x1, y1], [x0, y1]],
                }
            )
            door_edge, facade_edge = (2, 0) if side == "south" else (0, 2)
            door = min(0.9, width - 0.5)
            window = min(1.4, width - 0.6)
            openings.append(
                {
                    "id": f"{room}-door",
                    "type": "door",
                    "wall": {"room": room, "edge": door_edge},
                    "offset": _round(0.25 if number % 2 else width - door - 0.25),
                    "width": _round(door),
                }
            )
            openings.append(
                {
                    "id": f"{room}-window",
                    "type": "window",
                    "wall": {"room": room, "edge": facade_edge},
                    "offset": _round((width - window) / 2),
                    "width": _round(window),
                    "sill": 0.85,
                    "height": 1.5,
                }
            )
            sensors.append(
                {
                    "id": room,
                    "name": f"{side.capitalize()} room {number}",
                    "position": [_round((x0 + x1) / 2), _round((y0 + y1) / 2), 1.5],
                    "quantities": ["temperature", "humidity"],
                }
            )
    return {
        "version": 1,
        "name": f"Large floor: {len(rooms)} rooms on {LENGTH_M * DEPTH_M:g} m²",
        "location": {"latitude": 52.52, "longitude": 13.405},
        "context": {"storeys_below": 1},
        "walls": {"interior_thickness": 0.12, "exterior_thickness": 0.36},
        "levels": [{"id": "ground", "elevation": 3.0, "height": HEIGHT_M, "slab_thickness": 0.25}],
        "rooms": rooms,
        "openings": openings,
        "sensors": sensors,
    }


def write_large_plan(path: Path, rooms_per_side: int = 14) -> Path:
    """Write the plan as YAML to ``path`` and return it."""
    path.write_text(yaml.safe_dump(large_plan(rooms_per_side), sort_keys=False), encoding="utf-8")
    return path


def main() -> None:
    """Write the plan (to a file or standard output)."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-o", "--output", type=Path, help="plan file (default: standard output)")
    parser.add_argument("--rooms-per-side", type=int, default=14, help="default 14 (30 rooms)")
    args = parser.parse_args()
    if args.output is None:
        yaml.safe_dump(large_plan(args.rooms_per_side), sys.stdout, sort_keys=False)
    else:
        write_large_plan(args.output, args.rooms_per_side)


if __name__ == "__main__":
    main()
