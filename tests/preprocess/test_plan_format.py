"""The plan format: what it accepts, and messages for bad plans that point at line and column."""

from __future__ import annotations

import itertools
import json
import re
from pathlib import Path
from typing import Any

import jsonschema
import pytest
import yaml
from shapely.geometry import Polygon

from roomcanvas_preprocess.plan import load_plan, plan_schema
from roomcanvas_preprocess.plan.model import MIN_ROOM_GAP_M, SNAP_TOLERANCE

from .plans import problems_of, two_rooms, write_plan

BASE = """\
version: 1
name: Test flat
location: {latitude: 52.52, longitude: 13.405}
levels:
  - id: ground
    elevation: 3.0
    height: 2.5
rooms:
  - id: a
    name: Room A
    polygon: [[0, 0], [4, 0], [4, 3], [0, 3]]
  - id: b
    name: Room B
    polygon: [[4, 0], [7, 0], [7, 3], [4, 3]]
"""


def only_problem(path: Path) -> str:
    problems = problems_of(path)
    assert len(problems) == 1, [str(p) for p in problems]
    return str(problems[0])


def test_example_plan_is_valid_against_the_schema(example_plan: Path) -> None:
    data = yaml.safe_load(example_plan.read_text("utf-8"))
    jsonschema.Draft202012Validator(plan_schema()).validate(data)
    plan = load_plan(example_plan)
    assert plan.levels[0].elevation > 0


def test_schema_file_is_a_valid_json_schema() -> None:
    jsonschema.Draft202012Validator.check_schema(plan_schema())


def test_valid_plan_has_no_problems(tmp_path: Path) -> None:
    assert problems_of(write_plan(tmp_path, BASE)) == []


def test_unknown_key_names_line_column_and_suggests_the_right_key(tmp_path: Path) -> None:
    text = BASE.replace("    height: 2.5\n", "    heigth: 2.5\n")
    path = write_plan(tmp_path, text)
    messages = [str(p) for p in problems_of(path)]
    assert f"{path}:7:5: level 'ground': unknown key 'heigth'; did you mean 'height'?" in messages
    assert any("missing field 'height'" in m for m in messages)


def test_missing_field_points_at_the_mapping(tmp_path: Path) -> None:
    text = BASE.replace("    name: Room B\n", "")
    message = only_problem(write_plan(tmp_path, text))
    assert message.endswith("room 'b': missing field 'name'; add it")
    assert ":12:5:" in message


def test_units_written_as_text_get_a_metres_hint(tmp_path: Path) -> None:
    text = BASE.replace("height: 2.5", "height: 250 cm")
    message = only_problem(write_plan(tmp_path, text))
    assert ":7:13:" in message
    assert "plain number in metres" in message
    assert "write 2.5" in message


def test_centimetres_given_as_a_number_get_a_hint(tmp_path: Path) -> None:
    text = BASE.replace("height: 2.5", "height: 250")
    message = only_problem(write_plan(tmp_path, text))
    assert "it must be at most 8" in message
    assert "250 cm is 2.5" in message


def test_self_intersecting_room_names_the_crossing(tmp_path: Path) -> None:
    text = BASE.replace("[[4, 0], [7, 0], [7, 3], [4, 3]]", "[[4, 0], [7, 3], [7, 0], [4, 3]]")
    message = only_problem(write_plan(tmp_path, text))
    assert ":14:14: room 'b': polygon edges cross at (5.50, 1.50); fix the vertex order" in message


def test_overlapping_rooms_are_refused(tmp_path: Path) -> None:
    text = BASE.replace("[[4, 0], [7, 0], [7, 3], [4, 3]]", "[[3, 0], [7, 0], [7, 3], [3, 3]]")
    message = only_problem(write_plan(tmp_path, text))
    assert "room 'b' overlaps room 'a' by 3.00 m²" in message
    assert ":14:14:" in message


def test_rooms_nearly_touching_are_refused(tmp_path: Path) -> None:
    text = BASE.replace(
        "[[4, 0], [7, 0], [7, 3], [4, 3]]", "[[4.02, 0], [7, 0], [7, 3], [4.02, 3]]"
    )
    message = only_problem(write_plan(tmp_path, text))
    assert "is 0.020 m from room 'a'" in message


def test_yaml_syntax_error_has_a_position(tmp_path: Path) -> None:
    message = only_problem(write_plan(tmp_path, BASE + "  - id: [unclosed\n"))
    assert "YAML syntax" in message
    assert ":16:" in message or ":17:" in message


def test_duplicate_keys_and_ids_are_refused(tmp_path: Path) -> None:
    text = BASE.replace("    name: Room B\n", "    name: Room B\n    name: Again\n")
    assert "key 'name' appears twice" in only_problem(write_plan(tmp_path, text))
    plan = two_rooms()
    plan["rooms"][1]["id"] = "a"
    plan["openings"] = []
    messages = [str(p) for p in problems_of(write_plan(tmp_path, plan))]
    assert any("room id 'a' is used twice" in m for m in messages)


def test_wrong_version_is_refused(tmp_path: Path) -> None:
    message = only_problem(write_plan(tmp_path, BASE.replace("version: 1", "version: 2")))
    assert ":1:10: unsupported plan version 2" in message


def test_home_too_large_is_refused(tmp_path: Path) -> None:
    plan = two_rooms()
    plan["rooms"][1]["polygon"] = [[4, 0], [90, 0], [90, 3], [4, 3]]
    message = str(problems_of(write_plan(tmp_path, plan))[0])
    assert "the limit is 60 m" in message


def test_too_many_voxels_is_refused(tmp_path: Path) -> None:
    plan = two_rooms()
    plan["rooms"] = [{"id": "a", "name": "A", "polygon": [[0, 0], [58, 0], [58, 58], [0, 58]]}]
    plan["levels"][0]["height"] = 8.0
    plan["levels"].append({"id": "up", "elevation": 60, "height": 3})
    plan["rooms"][0]["level"] = "ground"
    plan["rooms"].append(
        {"id": "b", "name": "B", "level": "up", "polygon": [[0, 0], [5, 0], [5, 5], [0, 5]]}
    )
    plan["openings"] = []
    plan["sensors"] = []
    message = str(problems_of(write_plan(tmp_path, plan))[0])
    assert "voxels at 0.1 m" in message


def test_opening_on_a_missing_edge(tmp_path: Path) -> None:
    plan = two_rooms()
    plan["openings"][0]["wall"]["edge"] = 7
    message = only_problem(write_plan(tmp_path, plan))
    assert "room 'a' has 4 edges (0 to 3); edge 7 does not exist" in message


def test_opening_wider_than_its_wall(tmp_path: Path) -> None:
    plan = two_rooms()
    plan["openings"][0].update(offset=0.5, width=3.2)
    message = only_problem(write_plan(tmp_path, plan))
    assert "wider than edge 1 of room 'a' (3.00 m long" in message


def test_opening_running_into_a_corner(tmp_path: Path) -> None:
    plan = two_rooms()
    plan["openings"][1].update(offset=3.0, width=1.0)
    message = only_problem(write_plan(tmp_path, plan))
    assert "runs into the wall at" in message
    assert "clear of the corner" in message


def test_opening_across_two_walls(tmp_path: Path) -> None:
    plan = two_rooms()
    plan["rooms"][1]["polygon"] = [[4, 0], [7, 0], [7, 1.5], [4, 1.5]]
    plan["rooms"].append({"id": "c", "name": "C", "polygon": [[4, 1.5], [7, 1.5], [7, 3], [4, 3]]})
    plan["sensors"] = []
    plan["openings"][0].update(offset=1.0, width=1.0)
    message = only_problem(write_plan(tmp_path, plan))
    assert "does not lie on one wall" in message


def test_overlapping_openings(tmp_path: Path) -> None:
    plan = two_rooms()
    plan["openings"].append(
        {"id": "w2", "type": "window", "wall": {"room": "a", "edge": 0}, "offset": 2, "width": 1}
    )
    message = only_problem(write_plan(tmp_path, plan))
    assert "opening 'w2' overlaps opening 'window'" in message


def test_opening_above_the_ceiling(tmp_path: Path) -> None:
    plan = two_rooms()
    plan["openings"][1].update(sill=1.5, height=1.5)
    assert "above the ceiling" in only_problem(write_plan(tmp_path, plan))


def test_sensor_inside_a_wall(tmp_path: Path) -> None:
    plan = two_rooms()
    plan["sensors"][0]["position"] = [3.97, 0.5, 1.2]
    message = only_problem(write_plan(tmp_path, plan))
    assert "sensor 's-a': (3.97, 0.5) is inside the wall of 'a' and 'b'" in message


def test_sensor_in_a_door_opening_is_not_in_the_wall(tmp_path: Path) -> None:
    plan = two_rooms()
    plan["sensors"][0]["position"] = [4.0, 1.45, 1.0]
    assert problems_of(write_plan(tmp_path, plan)) == []


def test_sensor_outside_every_room(tmp_path: Path) -> None:
    plan = two_rooms()
    plan["sensors"][0]["position"] = [2, -2, 1.2]
    message = only_problem(write_plan(tmp_path, plan))
    assert "is outside every room; move it into a room or mark it 'outdoor: true'" in message
    plan["sensors"][0]["outdoor"] = True
    assert problems_of(write_plan(tmp_path, plan)) == []


def test_sensor_height_is_checked(tmp_path: Path) -> None:
    plan = two_rooms()
    plan["sensors"][0]["position"] = [2, 1.5, 120]
    assert "height 120 m is not between the floor" in only_problem(write_plan(tmp_path, plan))


def test_sensor_room_is_derived(tmp_path: Path) -> None:
    checked = __import__("roomcanvas_preprocess.bundle", fromlist=["check_plan"]).check_plan(
        write_plan(tmp_path, two_rooms())
    )
    assert [(s.sensor.id, s.room) for s in checked.sensors] == [("s-a", "a"), ("s-b", "b")]


def test_unknown_references(tmp_path: Path) -> None:
    plan = two_rooms()
    plan["openings"][0]["wall"]["room"] = "kitchen"
    plan["sensors"][0]["opening"] = "nope"
    plan["sensors"][0]["quantities"] = ["contact"]
    messages = [str(p) for p in problems_of(write_plan(tmp_path, plan))]
    assert any("unknown room 'kitchen'" in m for m in messages)
    assert any("unknown opening 'nope'" in m for m in messages)


def test_every_problem_is_reported_at_once(tmp_path: Path) -> None:
    plan = two_rooms()
    plan["rooms"][0]["colour"] = "red"
    plan["levels"][0]["height"] = "tall"
    messages = [str(p) for p in problems_of(write_plan(tmp_path, plan))]
    assert len(messages) == 2
    assert all(m.startswith(f"{tmp_path / 'plan.yaml'}:") for m in messages)


def test_messages_survive_json(tmp_path: Path) -> None:
    problems = problems_of(write_plan(tmp_path, BASE.replace("height: 2.5", "height: x")))
    data = json.loads(json.dumps([p.as_json() for p in problems]))
    assert data[0]["line"] == 7
    assert data[0]["column"] == 13


def test_unreadable_plan(tmp_path: Path) -> None:
    message = only_problem(tmp_path / "missing.yaml")
    assert "cannot read the plan" in message


@pytest.mark.parametrize("text", ["", "[]", "just text", "version: 1\n"])
def test_degenerate_documents(tmp_path: Path, text: str) -> None:
    assert problems_of(write_plan(tmp_path, text))


def test_door_leaf_must_open_into_a_neighbouring_room(tmp_path: Path) -> None:
    plan = two_rooms()
    plan["rooms"].append({"id": "c", "name": "C", "polygon": [[0, 3], [4, 3], [4, 6], [0, 6]]})
    plan["openings"][0]["opens_into"] = "c"
    message = only_problem(write_plan(tmp_path, plan))
    assert "its leaf cannot open into 'c'; the door joins 'a' and 'b'" in message
    plan["openings"][0]["leaf"] = "none"
    assert problems_of(write_plan(tmp_path, plan)) == []


def test_door_leaf_must_fit_its_room(tmp_path: Path) -> None:
    plan = two_rooms()
    plan["rooms"][1]["polygon"] = [[4, 0], [4.6, 0], [4.6, 3], [4, 3]]
    plan["sensors"].pop()
    plan["openings"][0]["opens_into"] = "b"
    message = only_problem(write_plan(tmp_path, plan))
    assert "its open leaf would" in message
    plan["openings"][0]["opens_into"] = "a"
    assert problems_of(write_plan(tmp_path, plan)) == []


def test_only_doors_have_leaves(tmp_path: Path) -> None:
    plan = two_rooms()
    plan["openings"][1]["hinge"] = "end"
    assert "only doors have a leaf; remove 'hinge'" in only_problem(write_plan(tmp_path, plan))


def test_yaml_anchors_and_merge_keys_repeat_values(tmp_path: Path) -> None:
    text = BASE.replace(
        "rooms:\n", "x-window: &window {type: window, sill: 1.1, width: 1.0}\nrooms:\n"
    )
    text += (
        "openings:\n"
        "  - {<<: *window, id: w1, wall: {room: a, edge: 0}, offset: 0.5}\n"
        "  - {<<: *window, id: w2, wall: {room: a, edge: 0}, offset: 2.0, width: 1.4}\n"
    )
    plan = load_plan(write_plan(tmp_path, text))
    assert [(o.id, o.type, o.sill, o.width) for o in plan.openings] == [
        ("w1", "window", 1.1, 1.0),
        ("w2", "window", 1.1, 1.4),
    ]
    broken = text.replace("x-window:", "window:")
    message = only_problem(write_plan(tmp_path, broken))
    assert "unknown key 'window'" in message


def test_examples_in_the_plan_format_docs_are_valid(tmp_path: Path) -> None:
    docs = Path(__file__).resolve().parents[2] / "docs" / "plan-format.md"
    blocks = re.findall(r"```yaml\n(.*?)```", docs.read_text("utf-8"), flags=re.DOTALL)
    assert blocks
    assert problems_of(write_plan(tmp_path, blocks[0])) == []


def _many_rooms_plan() -> tuple[dict[str, Any], list[Polygon]]:
    """80 rooms of 40 vertices in rows of ten, sharing edges; a few pushed into their
    neighbours (overlaps) or pulled 2 cm away from them (near misses)."""
    plan = two_rooms()
    rooms = []
    shapes = []
    for index in range(80):
        x0, y0 = 3.0 * (index % 10), 3.0 * (index // 10)
        dx = {7: 0.4, 23: -0.3, 41: 0.02, 66: -0.02}.get(index, 0.0)
        x0 += dx
        points = [[x0 + 3.0 * t / 10, y0] for t in range(10)]
        points += [[x0 + 3.0, y0 + 3.0 * t / 10] for t in range(10)]
        points += [[x0 + 3.0 - 3.0 * t / 10, y0 + 3.0] for t in range(10)]
        points += [[x0, y0 + 3.0 - 3.0 * t / 10] for t in range(10)]
        points = [[round(x, 6), round(y, 6)] for x, y in points]
        rooms.append({"id": f"r{index}", "name": f"Room {index}", "polygon": points})
        shapes.append(Polygon(points))
    plan["rooms"] = rooms
    plan["openings"] = []
    plan["sensors"] = [
        {"id": "s", "name": "S", "position": [1.5, 1.5, 1.2], "quantities": ["temperature"]}
    ]
    return plan, shapes


def test_many_rooms_report_every_overlap_and_near_miss(tmp_path: Path) -> None:
    # the rooms are checked against their neighbours only: the problems are those of a check of
    # every pair, in the same order
    plan, shapes = _many_rooms_plan()
    expected = []
    for i, j in itertools.combinations(range(len(shapes)), 2):
        overlap = shapes[i].intersection(shapes[j])
        if overlap.area > 1e-4 and not overlap.buffer(-SNAP_TOLERANCE).is_empty:
            expected.append(f"room 'r{j}' overlaps room 'r{i}' by {overlap.area:.2f} m²")
        elif SNAP_TOLERANCE < shapes[i].distance(shapes[j]) < MIN_ROOM_GAP_M:
            expected.append(f"room 'r{j}' is {shapes[i].distance(shapes[j]):.3f} m from 'r{i}'")
    assert len(expected) >= 6  # the four moved rooms meet eight neighbours
    found = []
    for problem in problems_of(write_plan(tmp_path, plan)):
        message = problem.message
        overlap = re.search(r"room '(r\d+)' overlaps room '(r\d+)' by ([\d.]+) m²", message)
        near = re.search(r"room '(r\d+)' is ([\d.]+) m from room '(r\d+)'", message)
        if overlap:
            found.append(f"room '{overlap[1]}' overlaps room '{overlap[2]}' by {overlap[3]} m²")
        elif near:
            found.append(f"room '{near[1]}' is {near[2]} m from '{near[3]}'")
    assert found == expected
