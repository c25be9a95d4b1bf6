"""Plans unlike the example: turned drawings, diagonal walls, extra walls, several levels."""

from __future__ import annotations

import json
import math
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import trimesh

from roomcanvas_preprocess.bundle import build, write_bundle

from .gltf_read import ray_hits, read_gltf
from .plans import two_rooms, write_plan


def turned(plan: dict[str, Any]) -> None:
    angle = math.radians(30)
    c, s = math.cos(angle), math.sin(angle)

    def turn(point: list[float]) -> list[float]:
        x, y = point[0], point[1]
        return [round(x * c - y * s, 4), round(x * s + y * c, 4), *point[2:]]

    plan["rooms"].append(
        {
            "id": "yard",
            "name": "Yard",
            "outdoor": True,
            "polygon": [[0, -3], [7, -3], [7, 0], [0, 0]],
        }
    )
    plan["openings"][1].update(type="door", sill=0, height=2.0)
    for room in plan["rooms"]:
        room["polygon"] = [turn(p) for p in room["polygon"]]
    for sensor in plan["sensors"]:
        sensor["position"] = turn(sensor["position"])


def diagonal(plan: dict[str, Any]) -> None:
    plan["rooms"][1]["polygon"] = [[4, 0], [7, 0], [7, 3], [5.5, 4.5], [4, 3]]


def extra_walls(plan: dict[str, Any]) -> None:
    plan["walls"] = {
        "extra": [
            {"id": "partition", "from": [1, 0], "to": [1, 3]},
            {"id": "parapet", "from": [5.5, 0], "to": [5.5, 1.5], "height": 1.1},
        ]
    }
    plan["openings"].append(
        {"id": "inner", "type": "door", "wall": {"wall": "partition"}, "offset": 1, "width": 0.8}
    )
    plan["sensors"][0]["position"] = [0.5, 1.5, 1.2]
    plan["sensors"][1]["position"] = [6.2, 2.2, 1.2]


def two_levels(plan: dict[str, Any]) -> None:
    plan["levels"].append({"id": "upper", "elevation": 5.7, "height": 2.5, "slab_thickness": 0.2})
    for entry in plan["rooms"] + plan["sensors"]:
        entry["level"] = "ground"
    plan["rooms"].append(
        {
            "id": "attic",
            "name": "Attic",
            "level": "upper",
            "polygon": [[0, 0], [7, 0], [7, 3], [0, 3]],
        }
    )
    plan["openings"].append(
        {
            "id": "roof-window",
            "type": "window",
            "wall": {"room": "attic", "edge": 2},
            "offset": 3,
            "width": 1,
        }
    )


def ground_floor(plan: dict[str, Any]) -> None:
    plan["levels"][0]["elevation"] = 0.0
    plan["context"]["storeys_below"] = 0


VARIANTS: dict[str, Callable[[dict[str, Any]], None]] = {
    "turned": turned,
    "diagonal": diagonal,
    "extra walls": extra_walls,
    "two levels": two_levels,
    "ground floor": ground_floor,
}


@pytest.mark.parametrize("name", sorted(VARIANTS))
def test_variant_builds_sound_geometry(tmp_path: Path, name: str) -> None:
    plan = two_rooms()
    VARIANTS[name](plan)
    out = tmp_path / "bundle"
    write_bundle(build(write_plan(tmp_path, plan)).files, out)
    bundle = json.loads((out / "bundle.json").read_text("utf-8"))
    levels = {level["id"]: level for level in bundle["levels"]}
    structure = read_gltf(out / "structure.gltf")
    for node in structure.mesh_nodes():
        mesh = trimesh.Trimesh(node.positions, node.faces, process=False)
        assert mesh.is_watertight
        height = levels[node.extras["level"]]["height"]
        assert mesh.volume == pytest.approx(node.extras["area_m2"] * height, rel=0.01)
    model = read_gltf(out / "model.glb")
    nodes = model.mesh_nodes()
    for room in bundle["rooms"]:
        (floor,) = [
            n for n in nodes if n.extras == n.extras | {"room": room["id"], "kind": "floor"}
        ]
        cross = np.cross(
            floor.triangles[:, 1] - floor.triangles[:, 0],
            floor.triangles[:, 2] - floor.triangles[:, 0],
        )
        assert np.linalg.norm(cross, axis=1).sum() / 2 == pytest.approx(room["area_m2"], rel=0.01)
    walls = np.concatenate(
        [n.triangles for n in nodes if n.extras["kind"] in {"wall", "facade", "railing"}]
    )
    for opening in bundle["openings"]:
        normal = np.asarray(opening["normal"])
        hits = ray_hits(walls, np.asarray(opening["center"]) - normal, normal)
        # The ray starts 1 m before the wall's centre line; nothing may be within 0.5 m of it.
        assert not (np.abs(hits - 1.0) < 0.5).any(), opening["id"]
