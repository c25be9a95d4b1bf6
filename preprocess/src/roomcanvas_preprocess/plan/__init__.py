"""Reading and checking a plan file: YAML, JSON Schema, then the rules of docs/plan-format.md.

``model`` holds the dataclasses, ``load`` reads a file, ``schema_check`` checks it against the
JSON Schema, ``build`` turns it into dataclasses, ``geometry`` checks the outlines.
"""

from .build import build_plan
from .geometry import check_geometry
from .load import load_plan, parse_plan, snap_outlines
from .model import (
    DEFAULT_EXTERIOR_THICKNESS,
    DEFAULT_GROUND_MARGIN,
    DEFAULT_INTERIOR_THICKNESS,
    DEFAULT_OPENING_HEIGHT,
    DEFAULT_RAILING_HEIGHT,
    DEFAULT_RAILING_THICKNESS,
    DEFAULT_SILL,
    DEFAULT_SLAB_THICKNESS,
    DEFAULT_U_VALUE,
    MAX_HORIZONTAL_EXTENT_M,
    MAX_VOXELS,
    MIN_ROOM_GAP_M,
    PLAN_VERSION,
    SNAP_TOLERANCE,
    VOXEL_SIZE_M,
    ExtraWall,
    LabelPlace,
    Level,
    Location,
    Opening,
    OpeningType,
    Plan,
    Point2,
    Point3,
    Room,
    Sensor,
    WallSettings,
)
from .schema_check import check_schema, plan_schema

__all__ = [
    "DEFAULT_EXTERIOR_THICKNESS",
    "DEFAULT_GROUND_MARGIN",
    "DEFAULT_INTERIOR_THICKNESS",
    "DEFAULT_OPENING_HEIGHT",
    "DEFAULT_RAILING_HEIGHT",
    "DEFAULT_RAILING_THICKNESS",
    "DEFAULT_SILL",
    "DEFAULT_SLAB_THICKNESS",
    "DEFAULT_U_VALUE",
    "MAX_HORIZONTAL_EXTENT_M",
    "MAX_VOXELS",
    "MIN_ROOM_GAP_M",
    "PLAN_VERSION",
    "SNAP_TOLERANCE",
    "VOXEL_SIZE_M",
    "ExtraWall",
    "LabelPlace",
    "Level",
    "Location",
    "Opening",
    "OpeningType",
    "Plan",
    "Point2",
    "Point3",
    "Room",
    "Sensor",
    "WallSettings",
    "build_plan",
    "check_geometry",
    "check_schema",
    "load_plan",
    "parse_plan",
    "plan_schema",
    "snap_outlines",
]
