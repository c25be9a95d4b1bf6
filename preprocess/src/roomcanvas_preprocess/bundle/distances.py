"""The distance step of a build: voxel grid, one geodesic field per sensor and the outside
field (computed two at a time, or taken from the cache), packed as PNG atlases."""

from __future__ import annotations

import math
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from functools import partial
from typing import Any

import numpy as np
from numpy.typing import NDArray

from .. import distance
from ..atlas import Atlases, encode_atlases, encode_distances
from ..errors import PlanError
from ..extrude import Model
from ..fieldcache import FieldCache, field_key, grid_digest
from ..gltf import rounded
from ..plan import MAX_VOXELS, Plan
from ..sensors import PlacedSensor
from ..voxelize import VOXEL_SIZE_M, VoxelGrid, grid_frame, outside_sources, voxelize
from .check import OUTSIDE_FIELD, Checked
from .structure import sensor_position

#: Distance fields computed at the same time (the kernel runs without the GIL).
FIELD_THREADS = 2

type ProgressFn = Callable[[str], None]
type Point = tuple[float, float, float]


@dataclass
class DistanceVolumes:
    """The distance step's output: grid, fields (float32 metres), PNG files and description."""

    grid: VoxelGrid
    fields: dict[str, NDArray[np.float32]]
    images: dict[str, bytes]
    description: dict[str, Any]
    computed: int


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
        x, y, z = sensor_position(plan, placed)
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


def distance_statistics(volumes: DistanceVolumes) -> dict[str, Any]:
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
