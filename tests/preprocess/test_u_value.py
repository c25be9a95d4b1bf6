"""Thermal transmittance of windows and doors: `u_value` in the plan, carried into bundle.json."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest

from roomcanvas_preprocess.bundle import BuildResult, build
from roomcanvas_preprocess.cli import main
from roomcanvas_preprocess.plan import DEFAULT_U_VALUE, load_plan
from roomcanvas_preprocess.schema import bundle_problems

from .plans import problems_of, write_plan

# Rooms a and b side by side, a balcony (outdoor) in front of b. Openings: a window of a to
# outside with its own u_value, a second one without, a door from b to the balcony, an interior
# door a-b (with a u_value, which is not carried: it is no boundary to outside) and a passage
# from a to outside.
PLAN = """\
version: 1
name: U values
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
  - id: balcony
    name: Balcony
    outdoor: true
    polygon: [[4, -1.5], [7, -1.5], [7, 0], [4, 0]]
openings:
  - id: triple-glazed
    type: window
    wall: {room: a, edge: 0}
    offset: 1.5
    width: 1.2
    u_value: 0.7
  - {id: plain-window, type: window, wall: {room: a, edge: 3}, offset: 1.0, width: 1.0}
  - {id: balcony-door, type: door, wall: {room: b, edge: 0}, offset: 1.0, width: 0.9}
  - {id: inner-door, type: door, wall: {room: a, edge: 1}, offset: 1.0, width: 0.9, u_value: 1.5}
  - {id: arch, type: passage, wall: {room: a, edge: 2}, offset: 1.5, width: 0.8}
"""


#: What the message says of .nan, .inf and numbers too large for a float.
NOT_FINITE = "numbers in a plan must be finite (a number in W/m²K)"


def where(text: str, fragment: str, skip: int = 0) -> str:
    """``line:column`` (1-based) of the first ``fragment`` in ``text``, ``skip`` characters on."""
    index = text.index(fragment) + skip
    line = text.count("\n", 0, index) + 1
    column = index - (text.rfind("\n", 0, index) + 1) + 1
    return f"{line}:{column}"


def only_problem(path: Path) -> str:
    problems = problems_of(path)
    assert len(problems) == 1, [str(p) for p in problems]
    return str(problems[0])


def openings_of(result: BuildResult) -> dict[str, dict[str, Any]]:
    document = json.loads(result.files["bundle.json"])
    assert bundle_problems(document, "bundle.json") == []
    return {opening["id"]: opening for opening in document["openings"]}


def test_the_plan_reads_u_values_and_knows_the_defaults(tmp_path: Path) -> None:
    plan = load_plan(write_plan(tmp_path, PLAN))
    openings = {opening.id: opening for opening in plan.openings}
    assert openings["triple-glazed"].u_value == 0.7
    assert openings["triple-glazed"].thermal_transmittance == 0.7
    assert openings["plain-window"].u_value is None
    assert openings["plain-window"].thermal_transmittance == 1.1
    assert openings["balcony-door"].thermal_transmittance == 1.8
    assert openings["arch"].thermal_transmittance is None
    assert DEFAULT_U_VALUE == {"window": 1.1, "door": 1.8}


def test_openings_to_outside_carry_u_value_and_others_none(tmp_path: Path) -> None:
    openings = openings_of(build(write_plan(tmp_path, PLAN), distances=False))
    assert openings["triple-glazed"]["rooms"].count(None) == 1
    assert openings["triple-glazed"]["u_value"] == 0.7
    assert openings["plain-window"]["u_value"] == 1.1
    assert sorted(openings["balcony-door"]["rooms"]) == ["b", "balcony"]
    assert openings["balcony-door"]["u_value"] == 1.8
    assert "u_value" not in openings["inner-door"], "between two indoor rooms: no boundary"
    assert openings["arch"]["rooms"].count(None) == 1
    assert "u_value" not in openings["arch"], "a passage has nothing to close"


def test_the_example_bundle_has_the_defaults(example_build: BuildResult) -> None:
    document = json.loads(example_build.files["bundle.json"])
    outdoor = {room["id"] for room in document["rooms"] if room["outdoor"]}
    carried = 0
    for opening in document["openings"]:
        indoor = [r for r in opening["rooms"] if r is not None and r not in outdoor]
        if len(indoor) == 1 and opening["type"] != "passage":
            assert opening["u_value"] == {"window": 1.1, "door": 1.8}[opening["type"]]
            carried += 1
        else:
            assert "u_value" not in opening, opening["id"]
    assert carried >= 10


@pytest.mark.parametrize(
    ("value", "message"),
    [
        ("0.05", "'u_value' is 0.05, it must be at least 0.1 W/m²K"),
        ("0", "'u_value' is 0, it must be at least 0.1 W/m²K"),
        ("-1.1", "'u_value' is -1.1, it must be at least 0.1 W/m²K"),
        ("12", "'u_value' is 12, it must be at most 10 W/m²K"),
        (".inf", "'u_value' is .inf (infinite); " + NOT_FINITE),
        ("-.inf", "'u_value' is -.inf (infinite); " + NOT_FINITE),
        ("1,1", "'u_value' must be a plain number in W/m²K, not text '1,1'; write 1.1"),
        (
            "1.3 W/m²K",
            "'u_value' must be a plain number in W/m²K, not text '1.3 W/m²K'; write 1.3",
        ),
        ('"1.3"', "'u_value' must be a plain number in W/m²K, not text '1.3'; write 1.3"),
        ("true", "'u_value' must be a number in W/m²K, got true"),
        ("double", "'u_value' must be a number in W/m²K, got \"double\""),
        ("[1.1]", "'u_value' must be a number in W/m²K, got [1.1]"),
        ("null", "'u_value' must be a number in W/m²K, got null"),
        (".nan", "'u_value' is .nan (not a number); " + NOT_FINITE),
        ("1.0e+999", "'u_value' is .inf (infinite); " + NOT_FINITE),
    ],
)
def test_bad_u_values_are_located(tmp_path: Path, value: str, message: str) -> None:
    text = PLAN.replace("u_value: 0.7", f"u_value: {value}")
    path = write_plan(tmp_path, text)
    assert only_problem(path) == (
        f"{path}:{where(text, f'u_value: {value}', 9)}: opening 'triple-glazed': {message}"
    )


def test_the_bounds_are_allowed(tmp_path: Path) -> None:
    for value in ("0.1", "10", "3"):
        path = write_plan(tmp_path, PLAN.replace("u_value: 0.7", f"u_value: {value}"))
        assert problems_of(path) == []


def test_a_passage_has_no_u_value(tmp_path: Path) -> None:
    text = PLAN.replace("offset: 1.5, width: 0.8}", "offset: 1.5, width: 0.8, u_value: 2.0}")
    path = write_plan(tmp_path, text)
    assert only_problem(path) == (
        f"{path}:{where(text, '2.0}')}: opening 'arch': a passage has no glass or door to close, "
        "so no 'u_value'; remove it (or make the opening a window or door)"
    )


def test_the_command_line_exits_2(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    text = PLAN.replace("u_value: 0.7", "u_value: 70")
    path = write_plan(tmp_path, text)
    assert main(["validate", str(path)]) == 2
    captured = capsys.readouterr()
    assert captured.out == ""
    assert captured.err.splitlines()[0] == (
        f"{path}:{where(text, 'u_value: 70', 9)}: opening 'triple-glazed': 'u_value' is 70, "
        "it must be at most 10 W/m²K"
    )
    passage = PLAN.replace("offset: 1.5, width: 0.8}", "offset: 1.5, width: 0.8, u_value: 2}")
    out = tmp_path / "bundle"
    assert main(["build", str(write_plan(tmp_path, passage)), "-o", str(out), "--json"]) == 2
    (error,) = json.loads(capsys.readouterr().out)["errors"]
    assert "a passage has no glass or door to close" in error["message"]
    assert not out.exists()


def test_the_bundle_schema_checks_u_value(tmp_path: Path) -> None:
    document = json.loads(build(write_plan(tmp_path, PLAN), distances=False).files["bundle.json"])
    by_id = {opening["id"]: opening for opening in document["openings"]}
    by_id["triple-glazed"]["u_value"] = 20
    by_id["arch"]["u_value"] = 1.1
    problems = [p.message for p in bundle_problems(document, "bundle.json")]
    assert len(problems) == 2, problems
    assert any("20 is greater than the maximum of 10" in p for p in problems)
