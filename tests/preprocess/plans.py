"""Small plans for tests, as YAML text, and functions to run the checks on them."""

from __future__ import annotations

import copy
from pathlib import Path
from typing import Any

import yaml

from roomcanvas_preprocess.bundle import Checked, check_plan
from roomcanvas_preprocess.errors import PlanError, Problem

# Two rooms side by side (4 m x 3 m and 3 m x 3 m), a door between them, a window, a sensor each.
TWO_ROOMS: dict[str, Any] = {
    "version": 1,
    "name": "Two rooms",
    "location": {"latitude": 52.52, "longitude": 13.405},
    "context": {"storeys_below": 1},
    "levels": [{"id": "ground", "elevation": 3.0, "height": 2.5, "slab_thickness": 0.2}],
    "rooms": [
        {"id": "a", "name": "Room A", "polygon": [[0, 0], [4, 0], [4, 3], [0, 3]]},
        {"id": "b", "name": "Room B", "polygon": [[4, 0], [7, 0], [7, 3], [4, 3]]},
    ],
    "openings": [
        {"id": "door", "type": "door", "wall": {"room": "a", "edge": 1}, "offset": 1, "width": 0.9},
        {
            "id": "window",
            "type": "window",
            "wall": {"room": "a", "edge": 0},
            "offset": 1.5,
            "width": 1.2,
        },
    ],
    "sensors": [
        {"id": "s-a", "name": "A", "position": [2, 1.5, 1.2], "quantities": ["temperature"]},
        {"id": "s-b", "name": "B", "position": [5.5, 1.5, 1.2], "quantities": ["humidity"]},
    ],
}


def two_rooms() -> dict[str, Any]:
    """A fresh copy of the two-room plan."""
    return copy.deepcopy(TWO_ROOMS)


def write_plan(directory: Path, plan: dict[str, Any] | str, name: str = "plan.yaml") -> Path:
    """Write a plan (data or YAML text) to ``directory / name`` and return the path."""
    path = directory / name
    text = plan if isinstance(plan, str) else yaml.safe_dump(plan, sort_keys=False)
    path.write_text(text, encoding="utf-8")
    return path


def problems_of(path: Path) -> list[Problem]:
    """The problems the checks report for a plan file (empty when it is valid)."""
    try:
        check_plan(path)
    except PlanError as exc:
        return exc.problems
    return []


def checked(path: Path) -> Checked:
    """Check a plan that must be valid."""
    return check_plan(path)
