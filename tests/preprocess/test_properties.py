"""Property-based tests: random valid plans build; random broken plans fail cleanly (exit 2)."""

from __future__ import annotations

import copy
import json
import math
import re
import tempfile
from pathlib import Path
from typing import Any

import pytest
import trimesh
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from roomcanvas_preprocess.bundle import build
from roomcanvas_preprocess.cli import main
from roomcanvas_preprocess.schema import bundle_problems

from .gltf_read import read_gltf
from .plans import write_plan

SETTINGS = settings(
    max_examples=25,
    deadline=None,
    suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow],
)
LOCATED = re.compile(r"^.+:\d+:\d+: .+", re.MULTILINE)


def metres(low: float, high: float) -> st.SearchStrategy[float]:
    """Lengths on a 5 cm grid, as plans are usually drawn."""
    return st.integers(round(low * 20), round(high * 20)).map(lambda n: n / 20)


@st.composite
def valid_plans(draw: st.DrawFn) -> dict[str, Any]:
    """A grid of rectangular rooms with doors between neighbours, windows, sensors, a balcony."""
    widths = draw(st.lists(metres(2.2, 5.0), min_size=1, max_size=3))
    depths = draw(st.lists(metres(2.6, 5.0), min_size=1, max_size=2))
    height = draw(metres(2.4, 3.2))
    xs = [0.0]
    for width in widths:
        xs.append(round(xs[-1] + width, 2))
    ys = [0.0]
    for depth in depths:
        ys.append(round(ys[-1] + depth, 2))
    rooms: list[dict[str, Any]] = []
    openings: list[dict[str, Any]] = []
    sensors: list[dict[str, Any]] = []
    for r in range(len(depths)):
        for c in range(len(widths)):
            x0, x1, y0, y1 = xs[c], xs[c + 1], ys[r], ys[r + 1]
            room_id = f"r{r}c{c}"
            rooms.append(
                {
                    "id": room_id,
                    "name": f"Room {r}/{c}",
                    "polygon": [[x0, y0], [x1, y0], [x1, y1], [x0, y1]],
                    "group": draw(st.sampled_from(["living", "sleeping"])),
                }
            )
            sensors.append(
                {
                    "id": f"s-{room_id}",
                    "name": f"Sensor {room_id}",
                    "position": [(x0 + x1) / 2, (y0 + y1) / 2, draw(metres(0.5, 2.0))],
                    "quantities": ["temperature", "humidity"],
                }
            )
            if c + 1 < len(widths):
                openings.append(door(draw, f"d-{room_id}-e", room_id, 1, y1 - y0))
            if r + 1 < len(depths):
                openings.append(door(draw, f"d-{room_id}-n", room_id, 2, x1 - x0))
            if r == 0 and draw(st.booleans()):
                width = draw(metres(0.6, min(1.6, x1 - x0 - 0.9)))
                offset = draw(metres(0.4, x1 - x0 - 0.4 - width))
                openings.append(
                    {
                        "id": f"w-{room_id}",
                        "type": "window",
                        "wall": {"room": room_id, "edge": 0},
                        "offset": offset,
                        "width": width,
                        "sill": draw(metres(0.5, 1.0)),
                        "height": draw(metres(0.8, 1.3)),
                    }
                )
    if draw(st.booleans()):
        rooms.append(
            {
                "id": "balcony",
                "name": "Balcony",
                "outdoor": True,
                "polygon": [[xs[0], -1.5], [xs[1], -1.5], [xs[1], 0.0], [xs[0], 0.0]],
            }
        )
        sensors.append(
            {
                "id": "outside",
                "name": "Outside",
                "position": [(xs[0] + xs[1]) / 2, -0.8, 1.0],
                "quantities": ["temperature"],
                "outdoor": True,
            }
        )
    # Turn the whole drawing: walls need not follow the axes.
    angle = math.radians(draw(st.sampled_from([0, 0, 0, 30, 45, 73, 90, 121, 180, 257])))
    for each in rooms:
        each["polygon"] = [turned(point, angle) for point in each["polygon"]]
    for sensor in sensors:
        x, y, z = sensor["position"]
        sensor["position"] = [*turned([x, y], angle), z]
    return {
        "version": 1,
        "name": "Random home",
        "location": {
            "latitude": draw(st.floats(-60, 70).map(lambda v: round(v, 4))),
            "longitude": draw(st.floats(-179, 179).map(lambda v: round(v, 4))),
        },
        "north_angle": draw(st.integers(-180, 180)),
        "context": {"storeys_below": draw(st.integers(0, 8))},
        "levels": [
            {"id": "main", "elevation": draw(metres(0.0, 25.0)), "height": height},
        ],
        "rooms": rooms,
        "openings": openings,
        "sensors": sensors,
    }


def turned(point: list[float], angle: float) -> list[float]:
    """A plan point turned counter-clockwise by ``angle`` (radians), rounded to 0.1 mm."""
    x, y = point
    c, s = math.cos(angle), math.sin(angle)
    return [round(x * c - y * s, 4), round(x * s + y * c, 4)]


def door(draw: st.DrawFn, ident: str, room: str, edge: int, length: float) -> dict[str, Any]:
    width = draw(metres(0.7, min(1.0, length - 0.8)))
    offset = draw(metres(0.4, length - 0.4 - width))
    kind = draw(st.sampled_from(["door", "door", "passage"]))
    return {
        "id": ident,
        "type": kind,
        "wall": {"room": room, "edge": edge},
        "offset": offset,
        "width": width,
    }


@SETTINGS
@given(plan=valid_plans())
def test_random_valid_plans_build(plan: dict[str, Any]) -> None:
    with tempfile.TemporaryDirectory() as directory:
        path = write_plan(Path(directory), plan)
        result = build(path)
        document = json.loads(result.files["bundle.json"])
        assert bundle_problems(document, "bundle.json") == []
        assert len(document["rooms"]) == len(plan["rooms"])
        assert len(document["sensors"]) == len(plan["sensors"])
        out = Path(directory) / "bundle"
        (out).mkdir()
        for name, data in result.files.items():
            (out / name).write_bytes(data)
        structure = read_gltf(out / "structure.gltf")
        for node in structure.mesh_nodes():
            mesh = trimesh.Trimesh(node.positions, node.faces, process=False)
            assert mesh.is_watertight
            assert mesh.volume == pytest.approx(node.extras["volume_m3"], rel=0.01)
        model = read_gltf(out / "model.glb")
        assert (
            sum(len(n.faces) for n in model.mesh_nodes())
            == (document["statistics"]["model_triangles"])
        )


def break_plan(plan: dict[str, Any], how: str, pick: int) -> dict[str, Any]:
    """Damage a valid plan in one of several ways a person might."""
    broken = copy.deepcopy(plan)
    room = broken["rooms"][pick % len(broken["rooms"])]
    if how == "unknown key":
        room["colour"] = "red"
    elif how == "missing field":
        del room["polygon"]
    elif how == "units as text":
        broken["levels"][0]["height"] = f"{broken['levels'][0]['height'] * 100:g} cm"
    elif how == "centimetres":
        broken["levels"][0]["height"] *= 100
    elif how == "self-intersecting":
        points = room["polygon"]
        points[1], points[2] = points[2], points[1]
    elif how == "overlap":
        # The first room again, shifted half a metre along its first edge.
        (x0, y0), (x1, y1) = broken["rooms"][0]["polygon"][:2]
        ux, uy = direction(x0, y0, x1, y1)
        shifted = [[x + ux / 2, y + uy / 2] for x, y in broken["rooms"][0]["polygon"]]
        broken["rooms"].append({"id": "extra", "name": "Extra", "polygon": shifted})
    elif how == "opening off its wall":
        broken["openings"].append(
            {
                "id": "far",
                "type": "door",
                "wall": {"room": room["id"], "edge": 0},
                "offset": 40,
                "width": 0.9,
            }
        )
    elif how == "opening wider than its wall":
        broken["openings"].append(
            {
                "id": "wide",
                "type": "window",
                "wall": {"room": room["id"], "edge": 3},
                "offset": 0,
                "width": 11.5,
            }
        )
    elif how == "sensor outside":
        broken["sensors"].append(
            {"id": "lost", "name": "Lost", "position": [-20, -20, 1], "quantities": ["humidity"]}
        )
    elif how == "sensor in a wall":
        # 1 m along the first room's first edge, 1 cm inside it (the outline is counter-clockwise).
        (x0, y0), (x1, y1) = broken["rooms"][0]["polygon"][:2]
        ux, uy = direction(x0, y0, x1, y1)
        broken["sensors"].append(
            {
                "id": "inwall",
                "name": "In wall",
                "position": [x0 + ux - uy * 0.01, y0 + uy + ux * 0.01, 0.2],
                "quantities": ["temperature"],
            }
        )
    elif how == "huge":
        for each in broken["rooms"]:
            each["polygon"] = [[x * 100, y * 100] for x, y in each["polygon"]]
    elif how == "wrong type":
        broken["rooms"] = {"hall": room}
    return broken


def direction(x0: float, y0: float, x1: float, y1: float) -> tuple[float, float]:
    """Unit vector from (x0, y0) to (x1, y1)."""
    length = math.hypot(x1 - x0, y1 - y0)
    return (x1 - x0) / length, (y1 - y0) / length


BREAKAGES = [
    "unknown key",
    "missing field",
    "units as text",
    "centimetres",
    "self-intersecting",
    "overlap",
    "opening off its wall",
    "opening wider than its wall",
    "sensor outside",
    "sensor in a wall",
    "huge",
    "wrong type",
]


@SETTINGS
@given(plan=valid_plans(), how=st.sampled_from(BREAKAGES), pick=st.integers(0, 20))
def test_random_broken_plans_fail_with_a_message(
    plan: dict[str, Any], how: str, pick: int, capsys: pytest.CaptureFixture[str]
) -> None:
    with tempfile.TemporaryDirectory() as directory:
        path = write_plan(Path(directory), break_plan(plan, how, pick))
        out = Path(directory) / "out"
        code = main(["build", str(path), "-o", str(out), "-q"])
        err = capsys.readouterr().err
        assert code == 2, how
        assert LOCATED.search(err), err
        assert str(path) in err
        assert "Traceback" not in err
        assert not out.exists()


yaml_scalars = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(-1000, 1000),
    st.floats(allow_nan=False, allow_infinity=False, width=32),
    st.text(max_size=8),
)
yaml_values = st.recursive(
    yaml_scalars,
    lambda inner: st.one_of(
        st.lists(inner, max_size=4),
        st.dictionaries(
            st.sampled_from(
                ["version", "name", "rooms", "levels", "polygon", "id", "location", "x", "walls"]
            ),
            inner,
            max_size=5,
        ),
    ),
    max_leaves=20,
)


@settings(max_examples=60, deadline=None)
@given(data=yaml_values)
def test_arbitrary_documents_never_crash(data: Any) -> None:
    with tempfile.TemporaryDirectory() as directory:
        path = write_plan(Path(directory), json.dumps(data))
        assert main(["validate", str(path), "--json"]) in (0, 2)
