"""Building a bundle: plan -> walls -> openings -> meshes -> AO -> glTF files, occupancy grid ->
distance fields -> PNG atlases, and bundle.json.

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
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from functools import partial
from pathlib import Path
from typing import Any

import numpy as np
import shapely
from numpy.typing import NDArray
from scipy.spatial.transform import Rotation

from . import __version__, distance
from .ao import ambient_occlusion, build_grid
from .atlas import Atlases, encode_atlases, encode_distances
from .errors import PlanError, Problem
from .extrude import Model, build_model
from .fieldcache import FieldCache, field_key, grid_digest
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
from .plan import MAX_VOXELS, Plan, load_plan
from .sensors import PlacedSensor, place_sensors
from .surfaces import FloatArray, horizontal, ring_edges, side_quads
from .voxelize import (
    VOXEL_SIZE_M,
    VoxelGrid,
    grid_frame,
    is_exterior,
    outside_sources,
    voxelize,
)
from .walls import WallSegment, derive_walls

BUNDLE_FORMAT = "roomcanvas-bundle"
BUNDLE_VERSION = 1
MODEL_FILE = "model.glb"
STRUCTURE_FILE = "structure.gltf"
BUNDLE_FILE = "bundle.json"
#: Id of the distance field from the openings to outside (the integration looks for it).
OUTSIDE_FIELD = "outside"

#: Distance fields computed at the same time (the kernel runs without the GIL).
FIELD_THREADS = 2

type ProgressFn = Callable[[str], None]
type Point = tuple[float, float, float]


@dataclass
class Checked:
    """A plan with everything derived that validation needs (no meshes yet)."""

    plan: Plan
    segments: list[WallSegment]
    openings: list[PlacedOpening]
    sensors: list[PlacedSensor]


@dataclass
class BuildResult:
    """What a build produced: file contents, statistics and timings (seconds).

    With distances: the occupancy grid, every field as float32 metres ``[z, y, x]`` (``inf`` =
    blocked or unreachable) by field id, and how many fields were computed rather than taken
    from the cache.
    """

    files: dict[str, bytes]
    statistics: dict[str, Any]
    timings: dict[str, float] = field(default_factory=dict)
    grid: VoxelGrid | None = None
    distance_fields: dict[str, NDArray[np.float32]] = field(default_factory=dict)
    fields_computed: int = 0


@dataclass
class DistanceVolumes:
    """The distance step's output: grid, fields (float32 metres), PNG files and description."""

    grid: VoxelGrid
    fields: dict[str, NDArray[np.float32]]
    images: dict[str, bytes]
    description: dict[str, Any]
    computed: int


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


def _point(x: float, y: float, z: float) -> list[float]:
    """Plan (x, y) metres and z above the ground to a rounded glTF-axes position."""
    return [rounded(x), rounded(z), rounded(-y)]


def _vector(v: tuple[float, float, float]) -> list[float]:
    """A plan vector (x, y, z up) to a rounded glTF-axes vector (x, z, -y)."""
    return [rounded(v[0]), rounded(v[2]), rounded(-v[1])]


def build(
    plan_path: Path | str,
    progress: ProgressFn | None = None,
    *,
    voxel_size: float = VOXEL_SIZE_M,
    distances: bool = True,
    cache: FieldCache | None = None,
) -> BuildResult:
    """Build all bundle files in memory (deterministic bytes); raise :class:`PlanError`.

    ``voxel_size`` (metres) is the edge of the distance volumes' voxels; ``distances=False``
    builds the geometry only (``distance_volumes`` is then null). ``cache`` keeps distance fields
    between builds, so a build recomputes only the fields whose grid or source changed.
    """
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
    statistics: dict[str, Any] = {
        "model_triangles": sum(p.triangle_count for p in parts),
        "model_vertices": sum(len(p.positions) for p in parts),
        "model_triangles_by_kind": dict(sorted(by_kind.items())),
        "model_primitives": len(parts),
        "structure_triangles": sum(p.triangle_count for p in room_parts),
        "label_places": len(labels),
    }
    files = {MODEL_FILE: glb, STRUCTURE_FILE: structure}
    volumes: DistanceVolumes | None = None
    if distances:
        volumes = distance_volumes(
            checked, model, voxel_size=voxel_size, cache=cache, progress=say, lap=lap
        )
        files.update(volumes.images)
        statistics.update(_distance_statistics(volumes))
    description = None if volumes is None else volumes.description
    document = bundle_document(
        plan, checked, labels, files, statistics, distance_description=description
    )
    files[BUNDLE_FILE] = (json.dumps(document, indent=2, sort_keys=True) + "\n").encode("utf-8")
    lap("bundle")
    if volumes is None:
        return BuildResult(files, statistics, timings)
    return BuildResult(
        files, statistics, timings, volumes.grid, volumes.fields, fields_computed=volumes.computed
    )


def distance_volumes(
    checked: Checked,
    model: Model,
    *,
    voxel_size: float = VOXEL_SIZE_M,
    cache: FieldCache | None = None,
    progress: ProgressFn | None = None,
    lap: Callable[[str], None] | None = None,
) -> DistanceVolumes:
    """Voxelize the home (``voxel_size`` metres), compute a field per sensor and the outside
    field (float32 metres on ``blocked[z, y, x]``, glTF axes), and encode them as PNG atlases.

    Fields are ordered as the sensors, then ``outside`` (an outdoor sensor with that id has no
    field of its own: the outside field carries the outdoor value). A sensor whose voxel is
    blocked (on a wall, under a window board) measures from the nearest free voxel centre; its
    field's ``position`` in the description is that centre, so sampling stays exact there.
    """
    say = progress or (lambda _message: None)
    mark = lap or (lambda _name: None)
    plan = checked.plan
    say(f"voxelizing at {voxel_size:g} m")
    points = _sensor_points(checked)
    _, shape = grid_frame(plan, checked.segments, voxel_size, points=points)
    if math.prod(shape) > MAX_VOXELS:
        raise PlanError(
            [
                plan.source.problem(
                    ("levels",),
                    f"the distance volumes need {math.prod(shape):,} voxels at {voxel_size:g} m, "
                    f"more than the limit of {MAX_VOXELS:,}; choose a larger voxel size",
                )
            ]
        )
    grid = voxelize(plan, checked.segments, checked.openings, model, voxel_size, points=points)
    digest = grid_digest(grid.blocked, voxel_size, grid.origin)
    openings = outside_sources(grid, plan, checked.openings)
    mark("voxelize")
    jobs: list[tuple[str, str, Callable[[], NDArray[np.float32]]]] = []
    positions: dict[str, Point] = {}
    for placed in checked.sensors:
        if placed.sensor.id == OUTSIDE_FIELD:
            continue  # an outdoor sensor named after the outside field has no field of its own
        x, y, z = _sensor_position(plan, placed)
        source = (x, y, z)
        positions[placed.sensor.id] = _field_source(grid, placed, source, plan)
        jobs.append(
            (
                placed.sensor.id,
                field_key(digest, source),
                partial(
                    distance.geodesic_distance_field, grid.blocked, voxel_size, source, grid.origin
                ),
            )
        )
    jobs.append(
        (
            OUTSIDE_FIELD,
            field_key(digest, openings),
            partial(distance.outside_distance_field, grid.blocked, voxel_size, openings),
        )
    )
    fields: dict[str, NDArray[np.float32]] = {}
    missing = []
    for field_id, key, compute in jobs:
        cached = None if cache is None else cache.get(key)
        if cached is not None and cached.shape == grid.shape:
            fields[field_id] = cached
        else:
            missing.append((field_id, key, compute))
    nx, ny, nz = grid.dims
    say(
        f"computing {len(missing)} of {len(jobs)} distance fields on {nx} x {ny} x {nz} voxels"
        + (f" ({len(jobs) - len(missing)} from the cache)" if len(missing) < len(jobs) else "")
    )
    # The kernel releases the GIL: two fields at a time use both cores of a small machine.
    with ThreadPoolExecutor(max_workers=FIELD_THREADS) as pool:
        results = list(pool.map(lambda job: job[2](), missing))
    for (field_id, key, _), result in zip(missing, results, strict=True):
        fields[field_id] = result
        if cache is not None:
            cache.put(key, result)
    ordered = {field_id: fields[field_id] for field_id, _, _ in jobs}
    mark("distances")
    say(f"encoding {len(ordered)} distance fields as PNG atlases")
    images, description = _encode_fields(grid, ordered, positions)
    mark("atlases")
    return DistanceVolumes(grid, ordered, images, description, len(missing))


def _encode_fields(
    grid: VoxelGrid, fields: dict[str, NDArray[np.float32]], positions: dict[str, Point]
) -> tuple[dict[str, bytes], dict[str, Any]]:
    """PNG atlases of float32 metre fields on ``grid`` and the one description of them all.

    Each field is packed on its own (images ``distances-<field id>-0.png`` for the high byte and
    ``-1.png`` for the low byte), two at a time as deflate runs without the GIL; the
    descriptions share grid and tiles, so their image lists and fields are simply joined.
    """

    def encode(field_id: str) -> Atlases:
        position = positions.get(field_id)
        return encode_atlases(
            {field_id: encode_distances(fields[field_id])},
            voxel_size=grid.voxel_size,
            origin=grid.origin,
            positions=None if position is None else {field_id: position},
            prefix=f"distances-{field_id}",
        )

    with ThreadPoolExecutor(max_workers=FIELD_THREADS) as pool:
        parts = list(pool.map(encode, fields))
    description = dict(parts[0].layout)
    description["images"] = [entry for part in parts for entry in part.layout["images"]]
    description["fields"] = {k: v for part in parts for k, v in part.layout["fields"].items()}
    for part in parts:
        if any(part.layout[key] != description[key] for key in ("grid", "tiles", "unit_m")):
            raise AssertionError("distance atlases of one grid disagree on their layout")
    images = {name: data for part in parts for name, data in part.images.items()}
    return images, description


def _sensor_points(checked: Checked) -> list[tuple[float, float, float]]:
    """Every sensor as (plan x, plan y, height above the ground), metres: the grid covers them."""
    plan = checked.plan
    points = []
    for placed in checked.sensors:
        x, y, z = placed.sensor.position
        points.append((x, y, plan.level(placed.sensor.level).elevation + z))
    return points


def _field_source(grid: VoxelGrid, placed: PlacedSensor, source: Point, plan: Plan) -> Point:
    """Where a sensor's field starts (glTF metres): its position, or the free voxel centre it
    moves to when its own voxel is blocked; PlanError when there is no free voxel near it."""
    s = grid.voxel_size
    try:
        moved = distance.source_voxel_coordinates(grid.blocked, s, source, grid.origin)
    except ValueError:
        sensor = placed.sensor
        raise PlanError(
            [
                plan.source.problem(
                    ("sensors", sensor.index, "position"),
                    f"sensor '{sensor.id}': no free air within "
                    f"{distance.SOURCE_SNAP_RADIUS_VOXELS * s:g} m of it in the {s:g} m voxel "
                    "grid (it is inside solid parts); move it into the room",
                )
            ]
        ) from None
    own = [(source[axis] - grid.origin[axis]) / s - 0.5 for axis in range(3)]
    if max(abs(moved[axis] - own[axis]) for axis in range(3)) < 1e-9:
        return source
    x, y, z = (rounded(grid.origin[axis] + (moved[axis] + 0.5) * s) for axis in range(3))
    return (x, y, z)


def _distance_statistics(volumes: DistanceVolumes) -> dict[str, Any]:
    """Grid and payload figures for bundle.json's statistics."""
    voxels = int(volumes.grid.blocked.size)
    payload = sum(len(data) for data in volumes.images.values())
    count = len(volumes.fields)
    return {
        "distance_voxels": voxels,
        "distance_free_voxels": int(voxels - np.count_nonzero(volumes.grid.blocked)),
        "distance_fields": count,
        "distance_payload_bytes": payload,
        "distance_bytes_per_voxel_per_field": rounded(payload / (voxels * count), 4),
    }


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
    *,
    distance_description: dict[str, Any] | None = None,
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
    outdoor = {room.id: room.outdoor for room in plan.rooms}
    openings = []
    for opening in checked.openings:
        cx, cy = opening.centre
        floor = checked.plan.level(opening.segment.level).elevation
        left, right = opening.rooms()
        described: dict[str, Any] = {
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
        # Windows and doors to outside are part of their room's thermal boundary.
        u_value = opening.opening.thermal_transmittance
        if u_value is not None and is_exterior(opening, outdoor):
            described["u_value"] = rounded(u_value, 4)
        openings.append(described)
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
        "distance_volumes": distance_description,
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
