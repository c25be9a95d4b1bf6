"""The distance step of a build: voxel grid, one geodesic field per sensor and the outside
field (computed on every core, or taken from the cache), packed as PNG atlases."""

from __future__ import annotations

import math
import os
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

#: Distance fields computed and encoded at the same time: one per core (the kernel and deflate
#: run without the GIL). Each needs about 13 bytes per voxel while it is computed.
FIELD_THREADS = os.cpu_count() or 1

type ProgressFn = Callable[[str], None]
type Point = tuple[float, float, float]
type _Done = tuple[NDArray[np.float32], Atlases]  # a field and its atlases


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
    threads: int = FIELD_THREADS,
) -> DistanceVolumes:
    """Voxelize the home (``voxel_size`` metres), compute a field per sensor and the outside
    field (float32 metres on ``blocked[z, y, x]``, glTF axes), and encode them as PNG atlases.

    Fields are ordered as the sensors, then ``outside`` (an outdoor sensor with that id has no
    field of its own: the outside field carries the outdoor value). A sensor whose voxel is
    blocked (on a wall, under a window board) measures from the nearest free voxel centre; its
    field's ``position`` in the description is that centre, so sampling stays exact there.
    ``threads`` fields are computed and encoded at a time (each field's images are its own, so
    the files do not depend on it; 1 builds them one after the other).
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
    cached: dict[str, NDArray[np.float32]] = {}
    for field_id, key, _ in jobs:
        hit = None if cache is None else cache.get(key)
        if hit is not None and hit.shape == grid.shape:
            cached[field_id] = hit
    computed = len(jobs) - len(cached)
    nx, ny, nz = grid.dims
    say(
        f"computing {computed} of {len(jobs)} distance fields on {nx} x {ny} x {nz} voxels"
        + (f" ({len(cached)} from the cache)" if cached else "")
    )
    workers = max(1, min(threads, len(jobs)))
    say(
        f"encoding {len(jobs)} distance fields as PNG atlases "
        f"(each as soon as it is ready, {workers} at a time)"
    )

    def run(job: tuple[str, str, Callable[[], NDArray[np.float32]]]) -> _Done:
        field_id, key, compute = job
        field = cached.get(field_id)
        if field is None:
            field = compute()
            if cache is not None:
                cache.put(key, field)
        return field, _encode_field(grid, field_id, field, positions.get(field_id))

    # Results come back in the jobs' order (sensors, then outside) however the threads finish.
    with ThreadPoolExecutor(max_workers=workers) as pool:
        done = list(pool.map(run, jobs))
    ordered = {job[0]: field for job, (field, _) in zip(jobs, done, strict=True)}
    images, description = _join_atlases([part for _, part in done])
    mark("distances")
    return DistanceVolumes(grid, ordered, images, description, computed)


def _encode_field(
    grid: VoxelGrid, field_id: str, field: NDArray[np.float32], position: Point | None
) -> Atlases:
    """One float32 metre field on ``grid`` as its own residual image,
    ``distances-<field id>.png``, and the grid's free voxels as the shared mask (every field
    writes the same one)."""
    return encode_atlases(
        {field_id: encode_distances(field)},
        voxel_size=grid.voxel_size,
        origin=grid.origin,
        positions=None if position is None else {field_id: position},
        coded=~grid.blocked,
    )


def _join_atlases(parts: list[Atlases]) -> tuple[dict[str, bytes], dict[str, Any]]:
    """The fields' atlases (in order) as one set of files and one description: they share grid
    and tiles, so their image lists and fields are simply joined."""
    description = dict(parts[0].layout)
    entries = [entry for part in parts for entry in part.layout["images"]]
    description["images"] = [e for n, e in enumerate(entries) if e not in entries[:n]]
    description["fields"] = {k: v for part in parts for k, v in part.layout["fields"].items()}
    keys = ("grid", "tiles", "unit_m", "encoding", "mask", "stream_width")
    images: dict[str, bytes] = {}
    for part in parts:
        if any(part.layout.get(key) != description.get(key) for key in keys):
            raise AssertionError("distance atlases of one grid disagree on their layout")
        for name, data in part.images.items():
            if images.setdefault(name, data) != data:
                raise AssertionError(f"distance atlases disagree on {name}")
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
