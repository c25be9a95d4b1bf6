"""Reading and checking a plan file: YAML, JSON Schema, then the rules of docs/plan-format.md.

``model`` holds the dataclasses and the format's defaults, ``load`` reads a file,
``schema_check`` checks it against the JSON Schema, ``build`` turns it into dataclasses,
``geometry`` checks the outlines. The rest of the preprocessor imports from here.
"""

from .geometry import check_geometry
from .load import load_plan, parse_plan, snap_outlines
from .model import (
    DEFAULT_U_VALUE,
    MAX_PLAN_BYTES,
    MAX_VOXELS,
    Level,
    Opening,
    Plan,
    Point2,
    Room,
    Sensor,
)
from .schema_check import check_schema, plan_schema

__all__ = [
    "DEFAULT_U_VALUE",
    "MAX_PLAN_BYTES",
    "MAX_VOXELS",
    "Level",
    "Opening",
    "Plan",
    "Point2",
    "Room",
    "Sensor",
    "check_geometry",
    "check_schema",
    "load_plan",
    "parse_plan",
    "plan_schema",
    "snap_outlines",
]
