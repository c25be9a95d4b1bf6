"""bundle.json, determinism, the committed example bundle and atomic writing."""

from __future__ import annotations

import copy
import hashlib
import json
import math
from collections.abc import Callable
from pathlib import Path
from typing import Any

import jsonschema
import numpy as np
import pytest

from roomcanvas_preprocess import __version__
from roomcanvas_preprocess.bundle import BuildResult, build, write_bundle
from roomcanvas_preprocess.errors import PlanError
from roomcanvas_preprocess.schema import bundle_problems, bundle_schema

from .conftest import COMMITTED_EXAMPLE
from .gltf_read import Document
from .plans import two_rooms, write_plan


def document(result: BuildResult) -> dict[str, Any]:
    data: dict[str, Any] = json.loads(result.files["bundle.json"])
    return data


def test_bundle_json_matches_its_schema(example_build: BuildResult) -> None:
    jsonschema.Draft202012Validator.check_schema(bundle_schema())
    assert bundle_problems(document(example_build), "bundle.json") == []


def test_bundle_json_describes_the_home(example_build: BuildResult, example_plan: Path) -> None:
    data = document(example_build)
    assert data["version"] == 1
    assert data["generator"] == {"name": "roomcanvas-preprocess", "version": __version__}
    assert data["source_plan_sha256"] == hashlib.sha256(example_plan.read_bytes()).hexdigest()
    assert data["distance_volumes"]["format"] == "roomcanvas-distance-atlas"
    rooms = {room["id"]: room for room in data["rooms"]}
    indoor = sum(room["area_m2"] for room in rooms.values() if not room["outdoor"])
    assert 80 <= indoor <= 110
    assert rooms["balcony"]["outdoor"] is True
    assert {"hall", "living", "kitchen", "bathroom", "bedroom", "guest-room"} <= set(rooms)
    assert all(room["ha_area"] for room in rooms.values())
    types = [opening["type"] for opening in data["openings"]]
    assert types.count("door") >= 7
    assert types.count("window") >= 8
    sensors = data["sensors"]
    indoor_sensors = [s for s in sensors if not s["outdoor"]]
    assert len(indoor_sensors) >= 7
    assert all({"temperature", "humidity"} <= set(s["quantities"]) for s in indoor_sensors)
    assert sum("contact" in s["quantities"] for s in indoor_sensors) >= 2
    (outdoor,) = [s for s in sensors if s["outdoor"]]
    assert outdoor["room"] == "balcony"


def test_schema_checks_the_distance_volumes(example_build: BuildResult) -> None:
    data = document(example_build)
    volumes = data["distance_volumes"]
    assert set(volumes["fields"]) == {s["sensor"] for s in data["sensors"]} | {"outside"}
    for name in [image["file"] for image in volumes["images"]]:
        assert data["files"][name]["size"] == len(example_build.files[name])
    damages: list[Callable[[dict[str, Any]], object]] = [
        lambda v: v["fields"].pop("outside"),
        lambda v: v["grid"].update(axis_order="xyz"),
        lambda v: v["mask"].update(channel=3),
        lambda v: v["fields"]["hall"].pop("data"),
        lambda v: v["fields"]["hall"]["data"].update(bytes=-1),
        lambda v: v.pop("mask"),
        lambda v: v.pop("stream_width"),
        lambda v: v.update(encoding="x-delta-u16"),
        lambda v: v.pop("tiles"),
    ]
    for damage in damages:
        broken = copy.deepcopy(data)
        damage(broken["distance_volumes"])
        assert bundle_problems(broken, "bundle.json"), "the schema misses damaged volumes"
    assert bundle_problems({**data, "distance_volumes": None}, "bundle.json") == []


def test_balcony_door_connects_living_room_and_balcony(example_build: BuildResult) -> None:
    openings = {o["id"]: o for o in document(example_build)["openings"]}
    assert sorted(openings["balcony-door"]["rooms"]) == ["balcony", "living"]
    assert None in openings["front-door"]["rooms"]


def test_positions_use_gltf_axes(example_build: BuildResult, example_plan: Path) -> None:
    data = document(example_build)
    level = data["levels"][0]
    hall = next(s for s in data["sensors"] if s["sensor"] == "hall")
    # Plan (7.6, 6.2) at 1.5 m above the floor -> X = x, Y = elevation + z, Z = -y.
    assert hall["position"] == pytest.approx([7.6, level["elevation"] + 1.5, -6.2])
    north = data["coordinates"]["north"]
    angle = math.radians(data["coordinates"]["north_angle_deg"])
    assert north == pytest.approx([math.sin(angle), 0.0, -math.cos(angle)], abs=1e-6)


def test_file_list_has_sizes_and_hashes(example_build: BuildResult) -> None:
    manifest = document(example_build)
    files = manifest["files"]
    images = {image["file"] for image in manifest["distance_volumes"]["images"]}
    assert set(files) == {"model.glb", "structure.gltf"} | images
    assert all(name.endswith(".png") for name in images)
    for name, entry in files.items():
        data = example_build.files[name]
        assert entry == {"size": len(data), "sha256": hashlib.sha256(data).hexdigest()}


def test_build_is_deterministic(example_plan: Path, example_build: BuildResult) -> None:
    again = build(example_plan)
    assert again.files == example_build.files


def test_parallel_build_equals_the_serial_one(
    example_plan: Path, example_build: BuildResult
) -> None:
    # fields computed and encoded on several threads finish in any order: the files (and the
    # fields, in sensor order) are byte for byte those of a build one field after the other
    serial = build(example_plan, threads=1)
    parallel = build(example_plan, threads=4)
    assert parallel.files == serial.files
    assert example_build.files == serial.files
    assert list(parallel.distance_fields) == list(serial.distance_fields)
    for field_id, field in serial.distance_fields.items():
        assert parallel.distance_fields[field_id].tobytes() == field.tobytes()


def test_committed_example_bundle_is_up_to_date(example_build: BuildResult) -> None:
    for name, data in example_build.files.items():
        committed = COMMITTED_EXAMPLE / name
        assert committed.is_file(), f"{committed} is missing; run scripts/build-example"
        assert committed.read_bytes() == data, (
            f"{committed} is out of date with the example plan; run scripts/build-example"
        )
    assert sorted(p.name for p in COMMITTED_EXAMPLE.iterdir()) == sorted(example_build.files)


def test_structure_holds_groups_labels_and_sensors(structure: Document) -> None:
    names = [node.get("name", "") for node in structure.json["nodes"]]
    assert {"rooms", "groups", "labels", "sensors", "structure"} <= set(names)
    groups = structure.nodes_named("group.")
    sleeping = next(g for g in groups if g["extras"]["group"] == "sleeping")
    assert sleeping["extras"]["rooms"] == ["bedroom", "guest-room"]
    sensors = structure.nodes_named("sensor.")
    assert len(sensors) == 9
    for node in sensors:
        assert node["translation"] == node["extras"]["position"]
    labels = structure.nodes_named("label.")
    rooms = {n.extras["room"] for n in structure.mesh_nodes() if n.extras["kind"] == "room"}
    assert {n["extras"]["room"] for n in labels} == rooms, "every room has a label place"


def test_label_places_are_orthonormal_frames(structure: Document) -> None:
    for node in structure.nodes_named("label."):
        extras = node["extras"]
        d = np.asarray(extras["direction"])
        u = np.asarray(extras["up"])
        f = np.asarray(extras["forward"])
        assert np.linalg.norm(d) == pytest.approx(1.0)
        assert np.linalg.norm(u) == pytest.approx(1.0)
        assert np.cross(d, u) == pytest.approx(f, abs=1e-6)
        assert extras["max_length"] > 0.3
        # The node's rotation maps local X, Y, Z to direction, up, forward.
        x, y, z, w = node["rotation"]
        matrix = np.array(
            [
                [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
            ]
        )
        assert matrix[:, 0] == pytest.approx(d, abs=1e-5)
        assert matrix[:, 1] == pytest.approx(u, abs=1e-5)
        assert node["translation"] == extras["origin"]


def test_floor_labels_sit_inside_their_room(
    example_build: BuildResult, structure: Document
) -> None:
    from shapely.geometry import Point, Polygon

    rooms = {r["id"]: Polygon(r["polygon"]) for r in document(example_build)["rooms"]}
    floor_labels = [
        n for n in structure.nodes_named("label.") if n["extras"]["placement"] == "floor"
    ]
    assert len(floor_labels) == len(rooms)
    for node in floor_labels:
        origin = np.asarray(node["extras"]["origin"])
        end = origin + np.asarray(node["extras"]["direction"]) * node["extras"]["max_length"]
        up = np.asarray(node["extras"]["up"]) * node["extras"]["height"]
        for point in (origin, end, origin + up, end + up):
            assert rooms[node["extras"]["room"]].contains(Point(point[0], -point[2]))


def test_plan_labels_replace_derived_ones(tmp_path: Path) -> None:
    plan = two_rooms()
    plan["labels"] = [
        {
            "room": "a",
            "origin": [0.5, 2.8, 2.0],
            "direction": [1, 0, 0],
            "up": [0, 0, 1],
            "max_length": 2.5,
        }
    ]
    result = build(write_plan(tmp_path, plan))
    structure = json.loads(result.files["structure.gltf"])
    labels = [n["extras"] for n in structure["nodes"] if n.get("name", "").startswith("label.a.")]
    assert labels == [
        {
            "kind": "label",
            "room": "a",
            "placement": "plan",
            "origin": [0.5, 5.0, -2.8],
            "direction": [1.0, 0.0, 0.0],
            "up": [0.0, 1.0, 0.0],
            "forward": [0.0, 0.0, 1.0],
            "max_length": 2.5,
            "height": 0.35,
        }
    ]


def test_write_bundle_replaces_an_old_bundle(tmp_path: Path, example_build: BuildResult) -> None:
    out = tmp_path / "bundle"
    out.mkdir()
    (out / "bundle.json").write_text("{}")
    (out / "stale.bin").write_text("old")
    write_bundle(example_build.files, out)
    assert sorted(p.name for p in out.iterdir()) == sorted(example_build.files)
    assert [p.name for p in tmp_path.iterdir()] == ["bundle"], "no temporary directory is left"


def test_write_bundle_refuses_a_foreign_directory(
    tmp_path: Path, example_build: BuildResult
) -> None:
    out = tmp_path / "photos"
    out.mkdir()
    (out / "holiday.jpg").write_text("keep me")
    with pytest.raises(PlanError, match="not empty and holds no bundle"):
        write_bundle(example_build.files, out)
    assert [p.name for p in out.iterdir()] == ["holiday.jpg"]


def test_failed_build_leaves_the_old_bundle(tmp_path: Path, example_build: BuildResult) -> None:
    from roomcanvas_preprocess.cli import main

    out = tmp_path / "bundle"
    write_bundle(example_build.files, out)
    before = {p.name: p.read_bytes() for p in out.iterdir()}
    plan = two_rooms()
    plan["rooms"][0]["polygon"] = [[0, 0], [4, 3], [4, 0], [0, 3]]
    assert main(["build", str(write_plan(tmp_path, plan)), "-o", str(out), "-q"]) == 2
    assert {p.name: p.read_bytes() for p in out.iterdir()} == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bundle", "plan.yaml"]
