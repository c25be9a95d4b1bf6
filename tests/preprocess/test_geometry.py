"""Geometry of the example home: areas, closed room volumes, real openings, clean triangles."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import trimesh
from numpy.typing import NDArray

from roomcanvas_preprocess.bundle import check_plan

from .gltf_read import Document, MeshNode, ray_hits

WALL_KINDS = {"wall", "facade", "wall_top", "railing"}
KINDS = {
    "wall",
    "wall_top",
    "floor",
    "ceiling",
    "window",
    "door",
    "frame",
    "railing",
    "facade",
    "context",
    "ground",
}


def bundle_json(example_dir: Path) -> dict[str, Any]:
    data: dict[str, Any] = json.loads((example_dir / "bundle.json").read_text("utf-8"))
    return data


def triangles_of(model: Document, kinds: set[str]) -> NDArray[np.float64]:
    parts = [n.triangles for n in model.mesh_nodes() if n.extras["kind"] in kinds]
    return np.concatenate(parts)


def area(triangles: NDArray[np.float64]) -> float:
    cross = np.cross(triangles[:, 1] - triangles[:, 0], triangles[:, 2] - triangles[:, 0])
    return float(np.linalg.norm(cross, axis=1).sum() / 2)


def test_every_primitive_knows_its_room_and_kind(model: Document, example_dir: Path) -> None:
    rooms = {room["id"]: room for room in bundle_json(example_dir)["rooms"]}
    nodes = model.mesh_nodes()
    assert nodes
    for node in nodes:
        kind = node.extras["kind"]
        assert kind in KINDS
        assert node.primitive_extras == node.extras
        if kind in {"floor", "ceiling"}:
            assert node.extras["room"] in rooms
        if "room" in node.extras:
            assert node.extras["level"] == rooms[node.extras["room"]]["level"]
        else:
            assert kind in {"facade", "context", "ground", "railing", "wall_top"}
    pairs = [(n.extras.get("room"), n.extras["kind"]) for n in nodes]
    assert len(pairs) == len(set(pairs)), "one primitive per (room, kind)"
    indoor = [r for r, room in rooms.items() if not room["outdoor"]]
    for room_id in indoor:
        for kind in ("wall", "floor", "ceiling"):
            assert (room_id, kind) in pairs


def test_glass_is_its_own_blended_material(model: Document) -> None:
    glass = [n for n in model.mesh_nodes() if n.extras["kind"] == "window"]
    assert glass
    for node in glass:
        assert node.material is not None
        assert node.material["name"] == "window"
        assert node.material["alphaMode"] == "BLEND"
    opaque = [n for n in model.mesh_nodes() if n.extras["kind"] == "wall"]
    assert all(n.material is not None and n.material.get("alphaMode") != "BLEND" for n in opaque)


def test_floor_area_equals_polygon_area(model: Document, example_dir: Path) -> None:
    for room in bundle_json(example_dir)["rooms"]:
        polygon = np.asarray(room["polygon"], dtype=float)
        x, y = polygon[:, 0], polygon[:, 1]
        expected = 0.5 * abs(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))
        floors = [n for n in model.mesh_nodes() if n.extras == n.extras | {"room": room["id"]}]
        floor = [n for n in floors if n.extras["kind"] == "floor"]
        assert len(floor) == 1
        assert area(floor[0].triangles) == pytest.approx(expected, rel=0.01)
        assert room["area_m2"] == pytest.approx(expected, rel=0.001)
        normals = floor[0].normals
        assert normals is not None
        assert np.allclose(normals, [0, 1, 0], atol=1e-6)


def room_volumes(structure: Document) -> list[MeshNode]:
    return [n for n in structure.mesh_nodes() if n.extras["kind"] == "room"]


def test_room_volumes_are_closed_outward_and_sized(structure: Document, example_dir: Path) -> None:
    bundle = bundle_json(example_dir)
    levels = {level["id"]: level for level in bundle["levels"]}
    rooms = {room["id"]: room for room in bundle["rooms"]}
    volumes = room_volumes(structure)
    assert sorted(n.extras["room"] for n in volumes) == sorted(rooms)
    for node in volumes:
        room = rooms[node.extras["room"]]
        level = levels[room["level"]]
        mesh = trimesh.Trimesh(node.positions, node.faces, process=False)
        assert mesh.is_watertight
        assert mesh.is_winding_consistent
        assert mesh.volume > 0, "faces point outwards"
        expected = room["area_m2"] * level["height"]
        assert mesh.volume == pytest.approx(expected, rel=0.01)
        assert room["volume_m3"] == pytest.approx(expected, rel=0.001)
        bottom = node.positions[:, 1].min()
        assert bottom == pytest.approx(level["elevation"], abs=1e-5)


def test_rays_through_doors_and_windows_hit_no_wall(model: Document, example_dir: Path) -> None:
    walls = triangles_of(model, WALL_KINDS)
    leaves = triangles_of(model, {"door", "frame"})
    openings = bundle_json(example_dir)["openings"]
    assert len(openings) >= 15
    for opening in openings:
        centre = np.asarray(opening["center"], dtype=float)
        normal = np.asarray(opening["normal"], dtype=float)
        origin = centre - normal * 1.0
        hits = ray_hits(walls, origin, normal)
        assert not (hits < 2.0).any(), f"{opening['id']}: a wall blocks the opening"
        hits = ray_hits(leaves, origin, normal)
        assert not (hits < 2.0).any(), f"{opening['id']}: a door leaf blocks the opening"


def test_rays_through_walls_away_from_openings_hit_them(
    model: Document, example_plan: Path
) -> None:
    checked = check_plan(example_plan)
    walls = triangles_of(model, WALL_KINDS)
    level = checked.plan.levels[0]
    tested = 0
    for segment in checked.segments:
        spans = [(o.start, o.end) for o in checked.openings if o.segment is segment]
        free = [
            s
            for s in np.linspace(0.1, 0.9, 9) * segment.length
            if all(not (a - 0.1 <= s <= b + 0.1) for a, b in spans)
        ]
        if not free:
            continue
        along = free[len(free) // 2]
        dx, dy = segment.direction
        nx, ny = segment.left_normal
        x = segment.start[0] + dx * along
        y = segment.start[1] + dy * along
        z = level.elevation + min(segment.top, level.height) / 2
        reach = segment.thickness / 2 + 0.5
        origin = np.array([x + nx * reach, z, -(y + ny * reach)])
        direction = np.array([-nx, 0.0, ny])
        hits = ray_hits(walls, origin, direction)
        near = hits[hits < 2 * reach]
        assert len(near) >= 2, f"wall {segment.start}->{segment.end} is not solid at {along:.2f}"
        assert near[0] == pytest.approx(0.5, abs=0.02)
        tested += 1
    assert tested >= len(checked.segments) - 1


def test_no_degenerate_or_duplicate_triangles(model: Document) -> None:
    everything = []
    for node in model.mesh_nodes():
        triangles = node.triangles
        cross = np.cross(triangles[:, 1] - triangles[:, 0], triangles[:, 2] - triangles[:, 0])
        assert (np.linalg.norm(cross, axis=1) > 1e-8).all(), node.name
        faces = np.sort(node.faces, axis=1)
        assert len(np.unique(faces, axis=0)) == len(faces), node.name
        everything.append(triangles)
    keys = np.round(np.concatenate(everything) * 1e4).astype(np.int64)
    keys = np.sort(keys.reshape(len(keys), 3, 3).view([("", np.int64)] * 3), axis=1)
    flat = keys.reshape(len(keys), -1)
    assert len(np.unique(flat, axis=0)) == len(flat), "two triangles in the same place"


def test_triangle_counts_are_reported(model: Document, example_dir: Path) -> None:
    stats = bundle_json(example_dir)["statistics"]
    nodes = model.mesh_nodes()
    assert stats["model_triangles"] == sum(len(n.faces) for n in nodes)
    by_kind: dict[str, int] = {}
    for node in nodes:
        by_kind[node.extras["kind"]] = by_kind.get(node.extras["kind"], 0) + len(node.faces)
    assert stats["model_triangles_by_kind"] == by_kind
    assert stats["model_triangles"] < 20000, "the presentation model stays low poly"


def test_model_has_context_block_and_ground(model: Document, example_dir: Path) -> None:
    level = bundle_json(example_dir)["levels"][0]
    context = triangles_of(model, {"context"})
    assert context[..., 1].min() == pytest.approx(0.0, abs=1e-6)
    assert context[..., 1].max() == pytest.approx(level["elevation"], abs=1e-5)
    ground = triangles_of(model, {"ground"})
    assert np.allclose(ground[..., 1], 0.0)
    assert area(ground) > 400


def ao_of(
    model: Document, room: str, kind: str
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Positions, normals and AO of one (room, kind) primitive."""
    wanted = {"room": room, "kind": kind}
    (node,) = [n for n in model.mesh_nodes() if n.extras == n.extras | wanted]
    assert node.colors is not None
    assert node.normals is not None
    return node.positions, node.normals, node.colors[:, 0]


def test_ambient_occlusion_darkens_corners(model: Document) -> None:
    # The bedroom floor spans x 0.19..3.94 and plan y 0.19..4.34 between the wall faces.
    positions, _, ao = ao_of(model, "bedroom", "floor")
    x, z = positions[:, 0], -positions[:, 2]
    inner_corner = (np.abs(x - 3.94) < 0.02) & (np.abs(z - 0.19) < 0.02)
    along_wall = (np.abs(x - 3.94) < 0.02) & (z > 1.0) & (z < 3.5)
    # Away from the walls and from the open door leaf by the hall wall (x 3.3, plan y 4.3).
    open_floor = (x > 0.5) & (x < 3.6) & (z > 0.5) & (z < 3.5)
    assert inner_corner.any()
    assert along_wall.any()
    assert open_floor.sum() >= 8
    assert ao[inner_corner].max() < 0.5
    assert ao[inner_corner].max() < ao[along_wall].min()
    assert ao[along_wall].max() < 0.8
    assert ao[open_floor].min() > 0.85
    assert (ao >= 0).all()
    assert (ao <= 1).all()


def test_ambient_occlusion_darkens_under_window_boards(model: Document) -> None:
    # Bedroom south window: x 1.4..2.6, board at the 0.8 m sill, lintel at 2.4 m; wall face at
    # plan y = 0.19. Just under the board the wall is darker than just over the window.
    positions, normals, ao = ao_of(model, "bedroom", "wall")
    x, y, z = positions[:, 0], positions[:, 1] - 9.45, -positions[:, 2]
    facing_room = (normals[:, 2] < -0.99) & (np.abs(z - 0.19) < 0.01) & (x > 1.5) & (x < 2.5)
    below_board = facing_room & (np.abs(y - 0.8) < 0.01)
    above_window = facing_room & (np.abs(y - 2.4) < 0.01)
    assert below_board.any()
    assert above_window.any()
    assert ao[below_board].max() < ao[above_window].min() - 0.05


def test_doors_are_drawn_open_in_the_room_they_open_into(
    model: Document, example_dir: Path
) -> None:
    leaves = {n.extras["room"]: n for n in model.mesh_nodes() if n.extras["kind"] == "door"}
    doors = [o for o in bundle_json(example_dir)["openings"] if o["type"] == "door"]
    assert len(leaves) >= 6
    assert {"living", "kitchen", "bedroom", "guest-room", "bathroom", "wc"} <= set(leaves)
    assert sum(len(n.faces) for n in leaves.values()) == 12 * len(doors)
