"""Hostile plans: alias bombs, deep nesting, numbers that are not finite, huge files, control
characters. Each is refused with exit code 2 and one located message, never a traceback."""

from __future__ import annotations

import copy
import math
import resource
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Any

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from roomcanvas_preprocess.bundle import check_plan
from roomcanvas_preprocess.cli import main
from roomcanvas_preprocess.errors import PlanError
from roomcanvas_preprocess.plan import MAX_PLAN_BYTES
from roomcanvas_preprocess.yamlsource import MAX_DEPTH, MAX_VALUES

from .plans import two_rooms, write_plan

COMMANDS = ["validate", "build"]
#: Address space for a command run in a subprocess: a bomb that got through would fail with
#: MemoryError there instead of taking the machine's memory.
SUBPROCESS_MEMORY = 1 << 30


def plan_text(**extra: Any) -> str:
    """The two-room plan as YAML, with ``extra`` top-level text (``x-…`` keys) before it."""
    head = "".join(f"{key}: {value}\n" for key, value in extra.items())
    return head + yaml.safe_dump(two_rooms(), sort_keys=False)


def argv(command: str, path: Path) -> list[str]:
    if command == "build":
        return ["build", str(path), "-o", str(path.parent / "bundle"), "-q", "--no-distances"]
    return ["validate", str(path)]


def refused(command: str, path: Path, capsys: pytest.CaptureFixture[str]) -> str:
    """Run the command line in this process; return its one message (exit code 2 asserted)."""
    code = main(argv(command, path))
    captured = capsys.readouterr()
    return only_message(code, captured.out, captured.err, path)


def refused_in_subprocess(command: str, path: Path) -> str:
    """Run the command line in a child process with limited memory; return its one message."""

    def limit_memory() -> None:
        resource.setrlimit(resource.RLIMIT_AS, (SUBPROCESS_MEMORY, SUBPROCESS_MEMORY))

    done = subprocess.run(
        [sys.executable, "-m", "roomcanvas_preprocess.cli", *argv(command, path)],
        capture_output=True,
        text=True,
        preexec_fn=limit_memory,
        timeout=300,
        check=False,
    )
    return only_message(done.returncode, done.stdout, done.stderr, path)


def only_message(code: int, out: str, err: str, path: Path) -> str:
    assert "Traceback" not in out + err, err
    assert code == 2, err
    assert out == ""
    lines = err.splitlines()
    assert lines[-1] == "1 problem found", err
    assert len(lines) == 2, err
    assert lines[0].startswith(f"{path}:"), err
    assert not (path.parent / "bundle").exists()
    return lines[0].removeprefix(f"{path}:")


def billion_laughs(levels: int = 9, width: int = 9) -> str:
    """Anchors of anchors: ``width ** levels`` words once the aliases are expanded."""
    lines = ["x-l0: &l0 [" + ", ".join(["lol"] * width) + "]"]
    for level in range(1, levels):
        lines.append(f"x-l{level}: &l{level} [" + ", ".join([f"*l{level - 1}"] * width) + "]")
    return "\n".join(lines) + "\n" + plan_text()


# 1. and 6. Aliases that expand exponentially; more values than a plan can need.


@pytest.mark.parametrize("command", COMMANDS)
def test_an_alias_bomb_is_refused(tmp_path: Path, command: str) -> None:
    path = write_plan(tmp_path, billion_laughs())
    message = refused_in_subprocess(command, path)
    # The first alias with which the values (each list and word, as expanded) pass the limit.
    total = size = 1 + 9
    level = alias = 0
    while total <= MAX_VALUES:
        level, alias = (level + 1, 1) if alias in (0, 9) else (level, alias + 1)
        total += 1 if alias == 1 else 0
        total += size
        if alias == 9:
            size = 1 + 9 * size
    column = len(f"x-l{level}: &l{level} [") + (alias - 1) * len(f"*l{level - 1}, ") + 1
    assert message == (
        f"{level + 1}:{column}: the plan holds more than {MAX_VALUES:,} values once its "
        "aliases ('*') are expanded; check the anchors ('&') and aliases; a home needs far fewer"
    )


@pytest.mark.parametrize("command", COMMANDS)
def test_too_many_values_are_refused(
    tmp_path: Path, command: str, capsys: pytest.CaptureFixture[str]
) -> None:
    numbers = ", ".join(["0"] * (MAX_VALUES + 1))
    path = write_plan(tmp_path, plan_text(**{"x-numbers": f"[{numbers}]"}))
    message = refused(command, path, capsys)
    # The plan's mapping, its first key and the list come first: a zero is one too many.
    assert message == (
        f"1:{len('x-numbers: [') + len('0, ') * (MAX_VALUES - 3) + 1}: the plan holds more than "
        f"{MAX_VALUES:,} values (numbers, words, lists and mappings); a home needs far fewer"
    )


def test_aliases_within_the_limit_are_expanded(tmp_path: Path) -> None:
    # 3 levels of 9: 729 words, and every alias read as what it repeats.
    path = write_plan(tmp_path, billion_laughs(levels=3))
    assert check_plan(path).plan.name == "Two rooms"


@pytest.mark.parametrize("command", COMMANDS)
def test_an_alias_may_not_repeat_what_it_is_in(
    tmp_path: Path, command: str, capsys: pytest.CaptureFixture[str]
) -> None:
    path = write_plan(tmp_path, plan_text(**{"x-loop": "&loop [1, [2, *loop]]"}))
    assert refused(command, path, capsys) == (
        f"1:{len('x-loop: &loop [1, [2, ') + 1}: alias '*loop' repeats the list or mapping it "
        "is part of; an alias may only repeat something complete"
    )


def test_an_alias_needs_its_anchor_first(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = write_plan(tmp_path, plan_text(**{"x-early": "*later", "x-late": "&later 1"}))
    assert refused("validate", path, capsys) == (
        "1:10: alias '*later' has no anchor '&later' before it; define it first"
    )


# 2. Deep nesting, by brackets, indentation or aliases.


@pytest.mark.parametrize("command", COMMANDS)
@pytest.mark.parametrize("brackets", [MAX_DEPTH, 100_000])
def test_deep_brackets_are_refused(tmp_path: Path, command: str, brackets: int) -> None:
    # The plan's top-level mapping is the first level: MAX_DEPTH brackets pass the limit.
    nested = "[" * brackets + "]" * brackets
    path = write_plan(tmp_path, plan_text(**{"x-deep": nested}))
    assert refused_in_subprocess(command, path) == (
        f"1:{len('x-deep: ') + MAX_DEPTH}: lists and mappings are nested more than "
        f"{MAX_DEPTH} levels deep here; a plan needs far fewer: check the brackets and "
        "indentation"
    )


def test_nesting_up_to_the_limit_is_read(tmp_path: Path) -> None:
    nested = "[" * (MAX_DEPTH - 1) + "]" * (MAX_DEPTH - 1)
    path = write_plan(tmp_path, plan_text(**{"x-deep": nested}))
    assert check_plan(path).plan.name == "Two rooms"


def test_deep_indentation_is_refused(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    text = "x-deep:\n" + "".join(f"{'  ' * level}- \n" for level in range(MAX_DEPTH + 5))
    path = write_plan(tmp_path, text + plan_text())
    message = refused("validate", path, capsys)
    # The plan's mapping is the first level, the list under 'x-deep' the second.
    level = MAX_DEPTH - 1
    assert message.startswith(f"{level + 2}:{2 * level + 1}: lists and mappings are nested ")


def test_aliases_count_for_depth(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    half = MAX_DEPTH // 2
    inner = "[" * half + "]" * half
    outer = "[" * half + "*inner" + "]" * half
    path = write_plan(tmp_path, plan_text(**{"x-inner": f"&inner {inner}", "x-outer": outer}))
    assert refused("validate", path, capsys).startswith(
        f"2:{len('x-outer: ') + half + 1}: lists and mappings are nested more than {MAX_DEPTH}"
    )


# 3. Numbers that are not finite.

NOT_FINITE = [
    (".nan", ".nan (not a number)"),
    (".NaN", ".nan (not a number)"),
    (".inf", ".inf (infinite)"),
    ("-.inf", "-.inf (infinite)"),
    ("1.0e+999", ".inf (infinite)"),
    pytest.param("1" + "0" * 400, "a number of about 400 digits", id="400 digits"),
]


@pytest.mark.parametrize("command", COMMANDS)
@pytest.mark.parametrize(("number", "shown"), NOT_FINITE)
def test_a_coordinate_must_be_finite(
    tmp_path: Path, command: str, number: str, shown: str, capsys: pytest.CaptureFixture[str]
) -> None:
    text = plan_text().replace("  - - 4\n    - 0\n", f"  - - {number}\n    - 0\n", 1)
    path = write_plan(tmp_path, text)
    line = text.splitlines().index(f"  - - {number}") + 1
    assert refused(command, path, capsys) == (
        f"{line}:7: room 'a': 'polygon' point 2, x is {shown}; numbers in a plan must be finite"
    )


@pytest.mark.parametrize(
    ("where", "named"),
    [
        (("levels", 0, "height"), "level 'ground': 'height'"),
        (("levels", 0, "elevation"), "level 'ground': 'elevation'"),
        (("location", "latitude"), "'latitude'"),
        (("north_angle",), "'north_angle'"),
        (("context", "storeys_below"), "'storeys_below'"),
        (("sensors", 1, "position", 2), "sensor 's-b': 'position' z"),
        (("openings", 0, "width"), "opening 'door': 'width'"),
    ],
)
def test_every_number_must_be_finite(
    tmp_path: Path, where: tuple[str | int, ...], named: str, capsys: pytest.CaptureFixture[str]
) -> None:
    plan = two_rooms()
    node: Any = plan
    for part in where[:-1]:
        node = node[part]
    node[where[-1]] = math.nan
    path = write_plan(tmp_path, plan)
    message = refused("validate", path, capsys)
    assert message.endswith(f": {named} is .nan (not a number); numbers in a plan must be finite")


def test_numbers_too_long_to_read_are_refused(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = write_plan(tmp_path, plan_text(**{"x-long": "1" + "0" * 5000}))
    assert refused("validate", path, capsys).startswith(
        "1:9: cannot read this value: Exceeds the limit (4300 digits)"
    )


def test_impossible_dates_are_refused(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = write_plan(tmp_path, plan_text(**{"x-when": "2024-13-01"}))
    # Python's own reason follows (3.14 adds the value: "month must be in 1..12, not 13").
    assert refused("validate", path, capsys).startswith(
        "1:9: cannot read this value: month must be in 1..12"
    )


# 4. Plan files larger than a plan can be.


@pytest.mark.parametrize("command", COMMANDS)
def test_a_huge_plan_file_is_refused_before_it_is_read(
    tmp_path: Path, command: str, capsys: pytest.CaptureFixture[str]
) -> None:
    text = plan_text()
    padding = MAX_PLAN_BYTES - len(text.encode("utf-8"))
    path = write_plan(tmp_path, text + "#" * padding + "\n")
    assert refused(command, path, capsys) == (
        f"1:1: the plan file is {MAX_PLAN_BYTES + 1:,} bytes; plans may be at most "
        f"{MAX_PLAN_BYTES:,} bytes (1 MB), a home needs a few kilobytes"
    )


def test_a_plan_file_of_the_largest_size_is_read(tmp_path: Path) -> None:
    text = plan_text()
    padding = MAX_PLAN_BYTES - len(text.encode("utf-8")) - 1
    path = write_plan(tmp_path, text + "#" * padding + "\n")
    assert path.stat().st_size == MAX_PLAN_BYTES
    assert check_plan(path).plan.name == "Two rooms"


# 5. Names, ids and other texts with control characters or bidirectional overrides.


@pytest.mark.parametrize("command", COMMANDS)
@pytest.mark.parametrize(
    ("escaped", "what"),
    [
        ("\\0", "a control character (U+0000)"),
        ("\\e[31m", "a control character (U+001B)"),
        ("\\t", "a control character (U+0009)"),
        ("\\x85", "a control character (U+0085)"),
        ("\\u2028", "a line break (U+2028)"),
        ("\\u202e", "a bidirectional text control (U+202E, right-to-left override)"),
        ("\\u202a", "a bidirectional text control (U+202A, left-to-right embedding)"),
        ("\\u2066", "a bidirectional text control (U+2066, left-to-right isolate)"),
        ("\\u2069", "a bidirectional text control (U+2069, pop directional isolate)"),
    ],
)
def test_names_with_control_characters_are_refused(
    tmp_path: Path, command: str, escaped: str, what: str, capsys: pytest.CaptureFixture[str]
) -> None:
    text = plan_text().replace("name: Room B", f'name: "Room {escaped}B"')
    path = write_plan(tmp_path, text)
    line = text.splitlines().index(f'  name: "Room {escaped}B"') + 1
    assert refused(command, path, capsys) == (
        f"{line}:9: room 'b': 'name' contains {what}; remove it"
    )


@pytest.mark.parametrize(
    ("field", "replace", "expected"),
    [
        # The id pattern alone let a trailing line break through.
        ("id", ("id: b\n", 'id: "b\\n"\n'), "room #2: 'id' contains a control character (U+000A)"),
        (
            "level",
            ("- id: b\n", '- level: "ground\\u202e"\n  id: b\n'),
            "room 'b': 'level' contains a bidirectional text control (U+202E, "
            "right-to-left override)",
        ),
        ("plan name", ("name: Two rooms", 'name: "Two\\0rooms"'), "'name' contains a control"),
        ("area", ("name: Room B", 'name: Room B\n  area: "Hall\\x7f"'), "'area' contains a"),
        (
            "key",
            ("name: Room B", 'name: Room B\n  "col\\u202eour": red'),
            "room 'b': a key contains a bidirectional text control (U+202E, right-to-left "
            "override); keys are plain words",
        ),
    ],
)
def test_ids_areas_and_keys_with_control_characters_are_refused(
    tmp_path: Path,
    field: str,
    replace: tuple[str, str],
    expected: str,
    capsys: pytest.CaptureFixture[str],
) -> None:
    text = plan_text().replace(*replace, 1)
    assert text != plan_text(), field
    message = refused("validate", write_plan(tmp_path, text), capsys)
    assert expected in message, message
    assert "\\" not in message and message.isprintable(), "the message shows no such character"


def test_a_control_character_in_the_file_is_located(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    text = plan_text().replace("name: Room B", "name: Räum\x00B")
    path = write_plan(tmp_path, text)
    line = text.splitlines().index("  name: Räum\x00B") + 1
    assert refused("validate", path, capsys) == (
        f"{line}:13: the plan contains the character U+0000, which YAML does not allow in a "
        "file; remove it"
    )


def test_right_to_left_names_keep_their_marks(tmp_path: Path) -> None:
    # Hebrew "kitchen" with a right-to-left mark before the digit that follows it.
    plan = two_rooms()
    plan["rooms"][1]["name"] = "\u05de\u05d8\u05d1\u05d7\u200f 2"
    assert check_plan(write_plan(tmp_path, plan)).plan.rooms[1].name == plan["rooms"][1]["name"]


# Random hostile plans: a valid plan damaged at random never crashes the checks.

HOSTILE_VALUES: list[Any] = [
    math.nan,
    math.inf,
    -math.inf,
    1e308,
    -1e9,
    10**400,
    -1,
    0,
    True,
    None,
    "",
    "\x00",
    "a\nb",
    "\u202eevil",
    "x" * 500,
    "12 cm",
    [],
    {},
    [[[[[[1]]]]]],
    {"id": "a"},
]


def paths_of(data: Any) -> list[tuple[str | int, ...]]:
    """Every path to a value of ``data`` (mapping keys and list indices), the root excluded."""
    found: list[tuple[str | int, ...]] = []
    pending: list[tuple[tuple[str | int, ...], Any]] = [((), data)]
    seen: set[int] = set()  # a list shared by aliases is walked once
    while pending:
        path, node = pending.pop()
        if not isinstance(node, dict | list) or id(node) in seen:
            continue
        seen.add(id(node))
        for key, value in node.items() if isinstance(node, dict) else enumerate(node):
            found.append((*path, key))
            pending.append(((*path, key), value))
    return sorted(found, key=repr)


def nested(depth: int) -> Any:
    value: Any = 0
    for _ in range(depth):
        value = [value]
    return value


def bomb(levels: int) -> Any:
    """A value whose YAML, with anchors for the shared lists, expands to ``9 ** levels``."""
    value: Any = ["lol"] * 9
    for _ in range(levels):
        value = [value] * 9
    return value


@st.composite
def hostile_plans(draw: st.DrawFn) -> dict[str, Any]:
    """The two-room plan with one to four damages: odd values, lost keys, twins, aliases."""
    plan = two_rooms()
    for _ in range(draw(st.integers(1, 4))):
        paths = paths_of(plan)
        path = draw(st.sampled_from(paths))
        *parents, last = path
        node: Any = plan
        for part in parents:
            node = node[part]
        how = draw(
            st.sampled_from(["value", "value", "delete", "twin", "share", "deep", "bomb", "key"])
        )
        if how == "value":
            node[last] = copy.deepcopy(draw(st.sampled_from(HOSTILE_VALUES)))
        elif how == "delete":
            del node[last]
        elif how == "twin" and isinstance(node, list) and isinstance(last, int):
            node.append(copy.deepcopy(node[last]))
        elif how == "share":
            # The same object twice: the YAML gets an anchor and an alias (never a loop).
            other = draw(st.sampled_from(paths))
            source: Any = plan
            for part in other:
                source = source[part]
            if path[: len(other)] != other:
                node[last] = source
        elif how == "deep":
            node[last] = nested(draw(st.integers(MAX_DEPTH - 8, MAX_DEPTH + 40)))
        elif how == "bomb":
            node[last] = bomb(draw(st.integers(1, 8)))
        elif how == "key" and isinstance(node, dict):
            node[draw(st.sampled_from(["colour", "\x1b[0m", "id\u2066", "x-free"]))] = 1
    return plan


@settings(
    max_examples=150,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow],
)
@given(plan=hostile_plans())
def test_random_hostile_plans_are_checked_or_refused(plan: dict[str, Any]) -> None:
    with tempfile.TemporaryDirectory() as directory:
        path = write_plan(Path(directory), plan)
        try:
            check_plan(path)
        except PlanError as exc:
            problems = exc.problems
        else:
            return
    assert problems
    for problem in problems:
        assert problem.file == str(path)
        assert problem.line >= 1 and problem.column >= 1
        assert problem.message.strip()
        assert problem.message.isprintable(), problem.message


def test_the_plan_format_documents_the_limits() -> None:
    docs = Path(__file__).resolve().parents[2] / "docs" / "plan-format.md"
    limits = docs.read_text("utf-8").split("## Limits and messages", 1)[1]
    assert f"larger than {MAX_PLAN_BYTES:,} bytes" in limits
    assert f"more than {MAX_DEPTH} levels deep" in limits
    assert f"more than {MAX_VALUES:,} values" in limits
