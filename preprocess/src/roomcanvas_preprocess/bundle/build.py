"""Building a bundle: plan -> walls -> openings -> meshes -> AO -> glTF files, occupancy grid ->
distance fields -> PNG atlases, and bundle.json, all in memory.

Positions written to the bundle are glTF axes (X = plan x, Y = height above the ground,
Z = -plan y, metres); polygons in bundle.json stay in plan metres (x, y).
"""

from __future__ import annotations

import json
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..extrude import build_model
from ..fieldcache import FieldCache
from ..gltf import write_glb, write_structure
from ..labels import label_places
from ..voxelize import VOXEL_SIZE_M, VoxelGrid
from .check import check_plan
from .distances import (
    FIELD_THREADS,
    DistanceVolumes,
    ProgressFn,
    distance_statistics,
    distance_volumes,
)
from .manifest import BUNDLE_FILE, BUNDLE_VERSION, MODEL_FILE, STRUCTURE_FILE, bundle_document
from .meshes import presentation_parts, room_volumes
from .structure import group_nodes, label_nodes, sensor_nodes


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


def build(
    plan_path: Path | str,
    progress: ProgressFn | None = None,
    *,
    voxel_size: float = VOXEL_SIZE_M,
    distances: bool = True,
    cache: FieldCache | None = None,
    threads: int = FIELD_THREADS,
) -> BuildResult:
    """Build all bundle files in memory (deterministic bytes); raise :class:`PlanError`.

    ``voxel_size`` (metres) is the edge of the distance volumes' voxels; ``distances=False``
    builds the geometry only (``distance_volumes`` is then null). ``cache`` keeps distance fields
    between builds, so a build recomputes only the fields whose grid or source changed.
    ``threads`` distance fields are computed at a time (the files do not depend on it).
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
    parts = presentation_parts(plan, model, surfaces)
    lap("ambient_occlusion")
    say("writing glTF")
    root_extras = {"roomcanvas": "model", "bundle_version": BUNDLE_VERSION}
    glb = write_glb(parts, root_extras)
    labels = label_places(plan, checked.segments, checked.openings)
    room_parts = room_volumes(plan)
    structure = write_structure(
        room_parts,
        group_nodes(plan),
        label_nodes(labels),
        sensor_nodes(plan, checked.sensors),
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
            checked,
            model,
            voxel_size=voxel_size,
            cache=cache,
            progress=say,
            lap=lap,
            threads=threads,
        )
        files.update(volumes.images)
        statistics.update(distance_statistics(volumes))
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
