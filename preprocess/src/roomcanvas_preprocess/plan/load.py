"""Reading a plan file: YAML with the source location of every value, the schema check, the
dataclasses, the geometric rules, then outlines snapped onto their neighbours."""

from __future__ import annotations

import dataclasses
import hashlib
import os
from pathlib import Path

import shapely
from shapely.geometry import Polygon

from ..errors import PlanError, Problem
from ..yamlsource import load_yaml
from .build import build_plan
from .geometry import check_geometry, near_pairs
from .model import MAX_PLAN_BYTES, SNAP_TOLERANCE, Plan
from .schema_check import check_schema


def load_plan(path: Path | str) -> Plan:
    """Read, parse and check a plan file; raise :class:`PlanError` for bad input."""
    path = Path(path)
    name = str(path)
    try:
        with path.open("rb") as stream:
            size = os.fstat(stream.fileno()).st_size
            if size > MAX_PLAN_BYTES:
                raise _too_large(name, f"{size:,} bytes")
            # Read one byte more than allowed: a file that grows, or a pipe, is refused too.
            raw = stream.read(MAX_PLAN_BYTES + 1)
    except OSError as exc:
        raise PlanError([Problem(name, 1, 1, f"cannot read the plan: {exc.strerror}")]) from None
    if len(raw) > MAX_PLAN_BYTES:
        raise _too_large(name, "more than that")
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError:
        raise PlanError([Problem(name, 1, 1, "the plan is not UTF-8 text")]) from None
    return parse_plan(text, name, hashlib.sha256(raw).hexdigest())


def _too_large(name: str, size: str) -> PlanError:
    return PlanError(
        [
            Problem(
                name,
                1,
                1,
                f"the plan file is {size}; plans may be at most {MAX_PLAN_BYTES:,} bytes "
                f"({MAX_PLAN_BYTES / 1e6:g} MB), a home needs a few kilobytes",
            )
        ]
    )


def parse_plan(text: str, file: str, sha256: str | None = None) -> Plan:
    """Parse and check plan text; ``file`` names it in messages."""
    data, source = load_yaml(text, file)
    if sha256 is None:
        sha256 = hashlib.sha256(text.encode("utf-8")).hexdigest()
    check_schema(data, source)
    plan = build_plan(data, source, sha256)
    check_geometry(plan)
    return snap_outlines(plan)


def snap_outlines(plan: Plan) -> Plan:
    """Snap each room outline (plan metres) onto the vertices of the rooms next to it.

    Two rooms drawn along the same line share the edge only if each has the other's vertices on
    it; with coordinates that are not exact in binary (rotated plans, thirds of a metre) a vertex
    can miss the neighbour's edge by a rounding error. Snapping within a millimetre inserts it.
    Edge numbers for openings keep referring to the vertices as written.

    Only the rooms within a few tolerances of a room (found with an STRtree) can move its
    vertices, so each room is snapped onto those alone.
    """
    rooms = list(plan.rooms)
    for level in plan.levels:
        on_level = [i for i, room in enumerate(rooms) if room.level == level.id]
        shapes = [rooms[i].shape for i in on_level]
        near: dict[int, list[int]] = {k: [] for k in range(len(on_level))}
        for a, b in near_pairs(shapes, 4 * SNAP_TOLERANCE):
            near[a].append(b)
            near[b].append(a)
        for k, i in enumerate(on_level):
            if not near[k]:
                continue  # nothing within reach: snapping leaves the outline as it is
            others = shapely.union_all([shapes[m].exterior for m in sorted(near[k])])
            snapped = shapely.snap(shapes[k], others, SNAP_TOLERANCE)
            snapped = shapely.snap(snapped, others, SNAP_TOLERANCE)
            if not isinstance(snapped, Polygon) or not snapped.is_valid:
                continue
            coords = tuple((float(x), float(y)) for x, y in snapped.exterior.coords[:-1])
            if coords != tuple(shapes[k].exterior.coords[:-1]):
                rooms[i] = dataclasses.replace(rooms[i], outline=coords)
    return dataclasses.replace(plan, rooms=tuple(rooms))
