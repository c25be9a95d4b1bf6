"""Checking a plan for a build: the plan's own rules, then walls, openings and sensor rooms."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from ..errors import PlanError, Problem
from ..openings import PlacedOpening, place_openings
from ..plan import Plan, load_plan
from ..sensors import PlacedSensor, place_sensors
from ..walls import WallSegment, derive_walls

#: Id of the distance field from the openings to outside (the integration looks for it).
OUTSIDE_FIELD = "outside"


@dataclass
class Checked:
    """A plan with everything derived that validation needs (no meshes yet)."""

    plan: Plan
    segments: list[WallSegment]
    openings: list[PlacedOpening]
    sensors: list[PlacedSensor]


def check_plan(path: Path | str) -> Checked:
    """Load a plan and derive walls, openings and sensor rooms; raise :class:`PlanError`."""
    plan = load_plan(path)
    segments = derive_walls(plan)
    problems: list[Problem] = []
    try:
        openings = place_openings(plan, segments)
    except PlanError as exc:
        problems.extend(exc.problems)
        openings = []
    try:
        sensors = place_sensors(plan, segments, openings)
    except PlanError as exc:
        problems.extend(exc.problems)
        sensors = []
    for sensor in plan.sensors:
        # An outdoor sensor may be called "outside": its value is the outdoor value, which the
        # outside field carries; an indoor one would lose its field, so it must be renamed.
        if sensor.id == OUTSIDE_FIELD and not sensor.outdoor:
            problems.append(
                plan.source.problem(
                    ("sensors", sensor.index, "id"),
                    f"sensor id '{OUTSIDE_FIELD}' names the distance field from the openings to "
                    "outside; give this indoor sensor another id (or mark it 'outdoor: true')",
                )
            )
    if problems:
        raise PlanError(problems)
    return Checked(plan, segments, openings, sensors)
