"""Building a bundle: plan -> walls -> openings -> meshes -> AO -> glTF files + bundle.json.

Positions written to the bundle are glTF axes (X = plan x, Y = height above the ground,
Z = -plan y, metres); polygons in bundle.json stay in plan metres (x, y).
"""

from __future__ import annotations

import hashlib
import json
import math
import os
import shutil
import tempfile
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import shapely
from scipy.spatial.transform import Rotation

from . import __version__
from .ao import ambient_occlusion, build_grid
from .errors import PlanError, Problem
from .extrude import Model, build_model
from .gltf import (
    MeshPart,
    StructureNode,
    index_triangles,
    rounded,
    to_gltf_axes,
    write_glb,
    write_structure,
)
from .labels import LabelRect, label_places
from .openings import PlacedOpening, place_openings
from .plan import Plan, load_plan
from .sensors import PlacedSensor, place_sensors
from .surfaces import FloatArray, horizontal, ring_edges, side_quads
from .walls import WallSegment, derive_walls

BUNDLE_FORMAT = "roomcanvas-bundle"
BUNDLE_VERSION = 1
MODEL_FILE = "model.glb"
STRUCTURE_FILE = "structure.gltf"
BUNDLE_FILE = "bundle.json"

type ProgressFn = Callable[[str], None]


@dataclass
class Checked:
    """A plan with everything derived that validation needs (no meshes yet)."""

    plan: Plan
    segments: list[WallSegment]
    openings: list[PlacedOpening]
    sensors: list[PlacedSensor]


@dataclass
class BuildResult:
    """What a build produced: file contents, statistics and timings (seconds)."""

    files: dict[str, bytes]
    statistics: dict[str, Any]
    timings: dict[str, float] = field(default_factory=dict)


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
    if problems:
        raise PlanError(problems)
    return Checked(plan, segments, openings, sensors)


def _point(x: float, y: float, z: float) -> list[float]:
    """Plan (x, y) metres and z above the ground to a rounded glTF-axes position."""
    return [rounded(x), rounded(z), rounded(-y)]


def _vector(v: tuple[float, float, float]) -> list[float]:
    """A plan vector (x, y, z up) to a rounded glTF-axes vector (x, z, -y)."""
    return [rounded(v[0]), rounded(v[2]), rounded(-v[1])]


def build(
    plan_path: Path | str,
    progress: ProgressFn | None = None,
) -> BuildResult:
    """Build all bundle files in memory (deterministic bytes); raise :class:`PlanError`."""
    say = progress or (lambda _message: None)
    timings: dict[str, float] = {}
    clock = time.perf_counter()

    def lap(name: str) -> None:
        nonlocal clock
        now = time.perf_counter()
        timings[name] = now - clock
        clock = now

    say("checking the plan")
    checked = check_plan(plan_path)
    plan = checked.plan
    lap("check")
    say("extruding walls, cutting openings, adding floors, ceilings and context")
    model = build_model(plan, checked.segments, checked.openings)
    surfaces = model.surfaces.merged()
    lap("extrude")
    say("baking ambient occlusion")
    parts = _presentation_parts(plan, model, surfaces)
    lap("ambient_occlusion")
    say("writing glTF")
    root_extras = {"roomcanvas": "model", "bundle_version": BUNDLE_VERSION}
    glb = write_glb(parts, root_extras)
    labels = label_places(plan, checked.segments, checked.openings)
    room_parts = _room_volumes(plan)
    structure = write_structure(
        room_parts,
        _group_nodes(plan),
        _label_nodes(labels),
        _sensor_nodes(plan, checked.sensors),
        {"roomcanvas": "structure", "bundle_version": BUNDLE_VERSION},
    )
    lap("gltf")
    by_kind: dict[str, int] = {}
    for part in parts:
        by_kind[part.kind] = by_kind.get(part.kind, 0) + part.triangle_count
    statistics = {
        "model_triangles": sum(p.triangle_count for p in parts),
        "model_vertices": sum(len(p.positions) for p in parts),
        "model_triangles_by_kind": dict(sorted(by_kind.items())),
        "model_primitives": len(parts),
        "structure_triangles": sum(p.triangle_count for p in room_parts),
        "label_places": len(labels),
    }
    files = {MODEL_FILE: glb, STRUCTURE_FILE: structure}
    document = bundle_document(plan, checked, labels, files, statistics)
    files[BUNDLE_FILE] = (json.dumps(document, indent=2, sort_keys=True) + "\n").encode("utf-8")
    lap("bundle")
    return BuildResult(files, statistics, timings)


def _presentation_parts(
    plan: Plan, model: Model, surfaces: dict[tuple[str | None, str], FloatArray]
) -> list[MeshPart]:
    """Index every (room, kind) surface and bake AO for all vertices in one pass."""
    indexed = [(key, *index_triangles(triangles)) for key, triangles in surfaces.items()]
    points = np.concatenate([item[1] for item in indexed])
    normals = np.concatenate([item[2] for item in indexed])
    lower = np.array([np.inf, np.inf, 0.0])
    upper = np.array([-np.inf, -np.inf, 0.0])
    for outline in model.outline.values():
        if not outline.is_empty:
            minx, miny, maxx, maxy = outline.bounds
            lower[:2] = np.minimum(lower[:2], [minx, miny])
            upper[:2] = np.maximum(upper[:2], [maxx, maxy])
    for each in plan.rooms:
        minx, miny, maxx, maxy = each.shape.bounds
        lower[:2] = np.minimum(lower[:2], [minx, miny])
        upper[:2] = np.maximum(upper[:2], [maxx, maxy])
    lower[:2] -= 1.5
    upper[:2] += 1.5
    lower[2] = max(0.0, min(lv.elevation - lv.slab_thickness for lv in plan.levels) - 1.5)
    upper[2] = max(lv.elevation + lv.height + lv.slab_thickness for lv in plan.levels) + 0.5
    grid = build_grid(model.occluders, lower, upper)
    ao = ambient_occlusion(grid, points, normals)
    # Where the context block stands on the ground, darken a contact band below the grid.
    ground_contact = (points[:, 2] < 1e-6) & (points[:, 2] < lower[2])
    if ground_contact.any():
        footprint = model.context
        if not footprint.is_empty:
            distance = shapely.distance(footprint, shapely.points(points[ground_contact, :2]))
            ao[ground_contact] = np.minimum(
                ao[ground_contact], 0.55 + 0.45 * np.minimum(distance, 1.0)
            )
    parts: list[MeshPart] = []
    offset = 0
    room_levels = {r.id: r.level for r in plan.rooms}
    for (room, kind), vertices, vertex_normals, indices in indexed:
        count = len(vertices)
        shade = ao[offset : offset + count]
        offset += count
        extras: dict[str, Any] = {"kind": kind}
        if room is not None:
            extras["room"] = room
            extras["level"] = room_levels[room]
        colors = np.repeat(shade[:, None], 3, axis=1).astype(np.float32)
        gl_normals = to_gltf_axes(vertex_normals)
        gl_normals /= np.linalg.norm(gl_normals, axis=1, keepdims=True)
        parts.append(
            MeshPart(
                name=f"{room or 'home'}.{kind}",
                kind=kind,
                extras=extras,
                positions=to_gltf_axes(vertices),
                normals=gl_normals.astype(np.float32),
                colors=colors,
                indices=indices,
            )
        )
    return parts


def room_volume_triangles(plan: Plan, room_id: str) -> FloatArray:
    """Closed, outward-facing prism (n, 3, 3) of a room: plan metres, z up from the ground."""
    room = plan.room(room_id)
    level = plan.level(room.level)
    shape = room.shape
    bottom, top = level.elevation, level.elevation + level.height
    return np.concatenate(
        [
            side_quads(ring_edges(shape), bottom, top),
            horizontal(shape, top, up=True),
            horizontal(shape, bottom, up=False),
        ]
    )


def _room_volumes(plan: Plan) -> list[MeshPart]:
    """Every room's boundary volume, welded (shared vertices), in glTF axes (metres)."""
    parts = []
    for room in plan.rooms:
        triangles = room_volume_triangles(plan, room.id)
        points = triangles.reshape(-1, 3)
        key = np.round(points * 1e6).astype(np.int64)
        _, first, inverse = np.unique(key, axis=0, return_index=True, return_inverse=True)
        extras = _room_extras(plan, room.id)
        extras["kind"] = "room"
        parts.append(
            MeshPart(
                name=f"room.{room.id}",
                kind="room",
                extras=extras,
                positions=to_gltf_axes(points[first]),
                normals=None,
                colors=None,
                indices=inverse.reshape(-1).astype(np.uint32),
            )
        )
    return parts


def _room_extras(plan: Plan, room_id: str) -> dict[str, Any]:
    room = plan.room(room_id)
    level = plan.level(room.level)
    area = room.shape.area
    extras: dict[str, Any] = {
        "room": room.id,
        "name": room.name,
        "level": room.level,
        "outdoor": room.outdoor,
        "area_m2": rounded(area, 3),
        "volume_m3": rounded(area * level.height, 3),
    }
    if room.group is not None:
        extras["group"] = room.group
    if room.ha_area is not None:
        extras["ha_area"] = room.ha_area
    return extras


def _groups(plan: Plan) -> dict[str, list[str]]:
    groups: dict[str, list[str]] = {}
    for room in plan.rooms:
        if room.group is not None:
            groups.setdefault(room.group, []).append(room.id)
    return dict(sorted(groups.items()))


def _group_nodes(plan: Plan) -> list[StructureNode]:
    return [
        StructureNode(f"group.{group}", {"kind": "group", "group": group, "rooms": rooms})
        for group, rooms in _groups(plan).items()
    ]


def _label_nodes(labels: list[LabelRect]) -> list[StructureNode]:
    nodes = []
    counts: dict[str, int] = {}
    for label in labels:
        counts[label.room] = counts.get(label.room, 0) + 1
        direction = _vector(label.direction)
        up = _vector(label.up)
        forward = _vector(label.forward)
        matrix = np.array([direction, up, forward], dtype=float).T
        quat = Rotation.from_matrix(matrix).as_quat()
        if quat[3] < 0:
            quat = -quat
        origin = _point(*label.origin)
        nodes.append(
            StructureNode(
                f"label.{label.room}.{counts[label.room]}",
                {
                    "kind": "label",
                    "room": label.room,
                    "placement": label.placement,
                    "origin": origin,
                    "direction": direction,
                    "up": up,
                    "forward": forward,
                    "max_length": rounded(label.max_length, 4),
                    "height": rounded(label.height, 4),
                },
                translation=(origin[0], origin[1], origin[2]),
                rotation=(float(quat[0]), float(quat[1]), float(quat[2]), float(quat[3])),
            )
        )
    return nodes


def _sensor_position(plan: Plan, placed: PlacedSensor) -> list[float]:
    sensor = placed.sensor
    floor = plan.level(sensor.level).elevation
    x, y, z = sensor.position
    return _point(x, y, floor + z)


def _sensor_nodes(plan: Plan, sensors: list[PlacedSensor]) -> list[StructureNode]:
    nodes = []
    for placed in sensors:
        position = _sensor_position(plan, placed)
        nodes.append(
            StructureNode(
                f"sensor.{placed.sensor.id}",
                _sensor_entry(plan, placed) | {"kind": "sensor"},
                translation=(position[0], position[1], position[2]),
            )
        )
    return nodes


def _sensor_entry(plan: Plan, placed: PlacedSensor) -> dict[str, Any]:
    sensor = placed.sensor
    entry: dict[str, Any] = {
        "sensor": sensor.id,
        "name": sensor.name,
        "level": sensor.level,
        "quantities": list(sensor.quantities),
        "outdoor": sensor.outdoor,
        "position": _sensor_position(plan, placed),
    }
    if placed.room is not None:
        entry["room"] = placed.room
    if sensor.opening is not None:
        entry["opening"] = sensor.opening
    return entry


def bundle_document(
    plan: Plan,
    checked: Checked,
    labels: list[LabelRect],
    files: dict[str, bytes],
    statistics: dict[str, Any],
) -> dict[str, Any]:
    """The bundle.json document (see docs/bundle-format.md)."""
    north = math.radians(plan.north_angle)
    # North is plan +y turned clockwise by north_angle; in glTF axes plan +y is -Z.
    north_plan = (math.sin(north), math.cos(north))
    rooms = []
    for room in plan.rooms:
        extras = _room_extras(plan, room.id)
        entry = {
            "id": room.id,
            "name": room.name,
            "level": room.level,
            "outdoor": room.outdoor,
            "group": room.group,
            "ha_area": room.ha_area,
            "area_m2": extras["area_m2"],
            "volume_m3": extras["volume_m3"],
            "polygon": [[rounded(x), rounded(y)] for x, y in room.polygon],
        }
        rooms.append(entry)
    openings = []
    for opening in checked.openings:
        cx, cy = opening.centre
        floor = checked.plan.level(opening.segment.level).elevation
        left, right = opening.rooms()
        openings.append(
            {
                "id": opening.id,
                "type": opening.opening.type,
                "rooms": [left, right],
                "level": opening.segment.level,
                "center": _point(cx, cy, floor + (opening.sill + opening.lintel) / 2),
                "width": rounded(opening.width, 4),
                "height": rounded(opening.opening.height, 4),
                "sill": rounded(opening.sill, 4),
                "normal": _vector((*opening.segment.left_normal, 0.0)),
            }
        )
    location: dict[str, Any] = {
        "latitude": plan.location.latitude,
        "longitude": plan.location.longitude,
    }
    if plan.location.elevation is not None:
        location["elevation"] = plan.location.elevation
    return {
        "format": BUNDLE_FORMAT,
        "version": BUNDLE_VERSION,
        "generator": {"name": "roomcanvas-preprocess", "version": __version__},
        "name": plan.name,
        "source_plan_sha256": plan.sha256,
        "coordinates": {
            "units": "m",
            "up": "+Y",
            "plan_x": "+X",
            "plan_y": "-Z",
            "ground": 0.0,
            "north_angle_deg": plan.north_angle,
            "north": [rounded(north_plan[0]), 0.0, rounded(-north_plan[1])],
        },
        "location": location,
        "context": {"storeys_below": plan.storeys_below},
        "levels": [
            {
                "id": level.id,
                "name": level.name,
                "elevation": level.elevation,
                "height": level.height,
                "slab_thickness": level.slab_thickness,
            }
            for level in plan.levels
        ],
        "rooms": rooms,
        "groups": [{"id": g, "rooms": r} for g, r in _groups(plan).items()],
        "openings": openings,
        "sensors": [_sensor_entry(plan, placed) for placed in checked.sensors],
        "files": {
            name: {"size": len(data), "sha256": hashlib.sha256(data).hexdigest()}
            for name, data in sorted(files.items())
        },
        "statistics": statistics,
        "distance_volumes": None,
    }


def write_bundle(files: dict[str, bytes], out_dir: Path) -> None:
    """Write the files into ``out_dir`` atomically: a sibling temp dir, then renamed into place."""
    out_dir = Path(out_dir)
    parent = out_dir.resolve().parent
    if out_dir.exists():
        if not out_dir.is_dir():
            raise PlanError(
                [Problem(str(out_dir), 1, 1, "the output path exists and is not a directory")]
            )
        if any(out_dir.iterdir()) and not (out_dir / BUNDLE_FILE).is_file():
            raise PlanError(
                [
                    Problem(
                        str(out_dir),
                        1,
                        1,
                        "the output directory is not empty and holds no bundle; choose a new "
                        "or empty directory",
                    )
                ]
            )
    parent.mkdir(parents=True, exist_ok=True)
    staging = Path(tempfile.mkdtemp(prefix=f".{out_dir.name}.", suffix=".tmp", dir=parent))
    try:
        for name, data in sorted(files.items()):
            (staging / name).write_bytes(data)
        os.chmod(staging, 0o755)
        if out_dir.exists():
            retired = Path(tempfile.mkdtemp(prefix=f".{out_dir.name}.", suffix=".old", dir=parent))
            retired.rmdir()
            out_dir.rename(retired)
            try:
                staging.rename(out_dir)
            except OSError:
                retired.rename(out_dir)
                raise
            shutil.rmtree(retired, ignore_errors=True)
        else:
            staging.rename(out_dir)
    finally:
        if staging.exists():
            shutil.rmtree(staging, ignore_errors=True)
