"""The meshes of a build: the model's surfaces with baked ambient occlusion, and the rooms'
boundary volumes of the structure file."""

from __future__ import annotations

from typing import Any

import numpy as np
import shapely

from ..ao import ambient_occlusion, build_grid
from ..extrude import Model
from ..gltf import MeshPart, index_triangles, to_gltf_axes
from ..plan import Plan
from ..surfaces import FloatArray, horizontal, ring_edges, side_quads
from .structure import room_extras


def presentation_parts(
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


def room_volumes(plan: Plan) -> list[MeshPart]:
    """Every room's boundary volume, welded (shared vertices), in glTF axes (metres)."""
    parts = []
    for room in plan.rooms:
        triangles = room_volume_triangles(plan, room.id)
        points = triangles.reshape(-1, 3)
        key = np.round(points * 1e6).astype(np.int64)
        _, first, inverse = np.unique(key, axis=0, return_index=True, return_inverse=True)
        extras = room_extras(plan, room.id)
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
