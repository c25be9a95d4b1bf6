"""The integration's voluptuous bundle schema accepts and refuses exactly what the bundle JSON
Schema does (the JSON Schema is the contract's source, see docs/bundle-format.md).

Two kinds of examples: valid bundles drawn from the JSON Schema (derandomized, a bounded number),
and systematic mutations of the example bundle (each required key removed, each value replaced by
values of other types, numbers at and beyond their bounds, strings outside their patterns and
enums, lists shortened and lengthened, unknown keys). Each mutation is judged by the JSON Schema;
the voluptuous schema must judge it the same, and a failure names every mutation they disagree on.

Differences this found, and how they were settled (the spec decides, docs/bundle-format.md):
the voluptuous side read only the fields the integration uses and let everything else through, so
it gained what the JSON Schema requires (generator, coordinates, context, groups, statistics,
distance_volumes and its atlas, the levels' name and slab thickness, the openings' level, centre,
sizes and normal, the rooms' group and ha_area, the sensors' level), refuses unknown keys where
the JSON Schema does, checks ids and hashes against their patterns instead of a length, bounds
sizes as the JSON Schema does instead of +-1e6, no longer takes numbers written as text ("2.5"),
booleans as numbers or enum values, or null for a sensor's room and opening, and refuses a
passage with a u_value. One difference is deliberate: JSON has no NaN or infinity, which the JSON
Schema cannot say, but Python's JSON reader takes them; the integration refuses them (below).
"""

from __future__ import annotations

import copy
import json
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import jsonschema
import pytest
import voluptuous as vol
from hypothesis import HealthCheck, given, settings
from hypothesis_jsonschema import from_schema

from custom_components.roomcanvas.bundle_schema import BUNDLE_SCHEMA

from .conftest import EXAMPLE_BUNDLE

SCHEMA_FILE = (
    Path(__file__).resolve().parents[2]
    / "preprocess/src/roomcanvas_preprocess/schemas/bundle.schema.json"
)
SCHEMA: dict[str, Any] = json.loads(SCHEMA_FILE.read_text(encoding="utf-8"))
VALIDATOR = jsonschema.Draft202012Validator(SCHEMA)

type JsonPath = tuple[str | int, ...]
#: Stands for "remove the key" in a mutation.
DELETE: Any = object()

#: Values every place is also given: one of each JSON type.
OTHER_TYPES: tuple[Any, ...] = (None, True, False, 0, 1, 2.0, 1.5, "x", [], {}, [1.0, 2.0])
#: Numbers at and beyond every bound of the schema (0, 0.1 to 10, +-90, +-180, channels 0 to 2).
NUMBERS: tuple[Any, ...] = (
    -181,
    -180,
    -90.5,
    -90,
    -1,
    -0.5,
    0,
    -0.0,
    0.05,
    0.1,
    0.5,
    1,
    1.0,
    2,
    3,
    3.0,
    9.5,
    10,
    10.5,
    64,
    90,
    90.5,
    180,
    180.5,
    65535,
    65535.0,
    65536,
    1e7,
    "2.5",
)
#: Strings against the id, hash and file name patterns and the enums.
STRINGS: tuple[Any, ...] = (
    "",
    "a",
    "A",
    "-a",
    "a" * 64,
    "a" * 65,
    "kitchen",
    "Living room",
    "0" * 64,
    "0" * 63,
    "g" * 64,
    "x.png",
    "x.PNG",
    "../x.png",
    "door",
    "window",
    "passage",
    "gate",
    "temperature",
    "noise",
    "m",
    "+Y",
    "zyx",
    "z",
    "roomcanvas-bundle",
    "roomcanvas-distance-atlas",
    "x-delta-u16",
    "lorenzo-mean-2bit",
)


def json_accepts(document: Any) -> bool:
    """The source's verdict."""
    return bool(VALIDATOR.is_valid(document))


# The same verdict, section by section (the top level of the schema is "type", "required",
# "additionalProperties" and "properties" only, so this is exact, and checked below): a mutation
# changes one section, and checking that one is what keeps a few thousand of them fast.
TOP_LEVEL = jsonschema.Draft202012Validator(
    {**SCHEMA, "properties": dict.fromkeys(SCHEMA["properties"], True)}
)
SECTIONS = {
    key: jsonschema.Draft202012Validator({"$defs": SCHEMA["$defs"], **part})
    for key, part in SCHEMA["properties"].items()
}
assert set(SCHEMA) - {"properties", "$defs"} == {
    "$schema",
    "$id",
    "title",
    "description",
    "type",
    "additionalProperties",
    "required",
}


def json_accepts_section(document: Any, section: str | int | None) -> bool:
    """The source's verdict on ``document``, whose sections but ``section`` are valid."""
    if not TOP_LEVEL.is_valid(document):
        return False
    if section is None or not isinstance(section, str) or section not in SECTIONS:
        return json_accepts(document)
    return bool(SECTIONS[section].is_valid(document[section])) if section in document else True


def voluptuous_accepts(document: Any) -> bool:
    """The integration's verdict."""
    try:
        BUNDLE_SCHEMA(document)
    except vol.Invalid:
        return False
    return True


def small_example() -> dict[str, Any]:
    """The example bundle with fewer list entries (each kind kept once), so that mutating every
    place stays fast; what the schemas see at each place is unchanged."""
    document: dict[str, Any] = json.loads(
        (EXAMPLE_BUNDLE / "bundle.json").read_text(encoding="utf-8")
    )
    document["rooms"] = document["rooms"][:2]
    document["groups"] = document["groups"][:1]
    kinds: dict[tuple[str, bool], dict[str, Any]] = {}
    for opening in document["openings"]:
        kinds.setdefault((opening["type"], "u_value" in opening), opening)
    document["openings"] = list(kinds.values())
    with_room = next(s for s in document["sensors"] if "room" in s and "opening" in s)
    outdoor = [s for s in document["sensors"] if "room" not in s][:1]
    document["sensors"] = [with_room, *outdoor]
    atlas = document["distance_volumes"]
    kept = {"outside", with_room["sensor"]}
    atlas["fields"] = {k: v for k, v in atlas["fields"].items() if k in kept}
    images = {field["data"]["image"] for field in atlas["fields"].values()}
    images.add(atlas["mask"]["image"])
    atlas["images"] = [image for image in atlas["images"] if image["file"] in images]
    document["files"] = {
        name: entry
        for name, entry in document["files"].items()
        if name in images or not name.endswith(".png")
    }
    return document


EXAMPLE = small_example()


def places(node: Any, path: JsonPath = ()) -> Iterator[tuple[JsonPath, Any]]:
    """Every place in a document (path, value), the document itself first. Of a list's entries
    only those of a new shape (the first, and objects with other keys than those before: a
    window with a u_value, a passage) are entered: the others meet the same schema."""
    yield path, node
    if isinstance(node, dict):
        for key, value in node.items():
            yield from places(value, (*path, key))
    elif isinstance(node, list):
        shapes: set[object] = set()
        for index, value in enumerate(node):
            shape = tuple(sorted(value)) if isinstance(value, dict) else type(value)
            if shape not in shapes:
                shapes.add(shape)
                yield from places(value, (*path, index))


def name_of(path: JsonPath) -> str:
    return "".join(f"[{p}]" if isinstance(p, int) else f".{p}" for p in path) or "(document)"


@contextmanager
def changed(document: Any, path: JsonPath, value: Any = DELETE) -> Iterator[Any]:
    """``document`` with the place at ``path`` set to ``value`` (or removed), while inside."""
    if not path:
        yield value
        return
    node = document
    for part in path[:-1]:
        node = node[part]
    key = path[-1]
    had = key in node if isinstance(node, dict) else True
    before = node.get(key) if isinstance(node, dict) else node[key]
    if value is DELETE:
        del node[key]
    else:
        node[key] = value
    try:
        yield document
    finally:
        if had:
            node[key] = before
        else:
            del node[key]


def mutations(document: dict[str, Any]) -> Iterator[tuple[str, JsonPath, Any]]:
    """(description, path, new value or DELETE) for every systematic change of ``document``."""
    for path, value in list(places(document)):
        where = name_of(path)
        if isinstance(value, dict):
            for key in list(value):
                yield f"{where}: without {key!r}", (*path, key), DELETE
            yield f"{where}: unknown key", (*path, "unknown_key"), 1
        if isinstance(value, list):
            if value:
                yield f"{where}: last entry removed", path, value[:-1]
                yield f"{where}: first entry twice", path, [*value, copy.deepcopy(value[0])]
            yield f"{where}: empty", path, []
        candidates: tuple[Any, ...] = OTHER_TYPES
        if isinstance(value, int | float) and not isinstance(value, bool):
            candidates += NUMBERS
        if isinstance(value, str):
            candidates += STRINGS
        if isinstance(value, list) and value and isinstance(value[0], int | float):
            candidates += ([*value[:-1], "1"], [*value[:-1], None], [*value[:-1], True])
        seen = {json.dumps(value)}
        for candidate in candidates:
            shown = json.dumps(candidate)
            if path and shown not in seen:
                seen.add(shown)
                yield f"{where} = {candidate!r}", path, candidate


def disagreements(document: dict[str, Any]) -> tuple[list[str], int, int]:
    found, refused, total = [], 0, 0
    for description, path, value in mutations(document):
        with changed(document, path, value) as mutated:
            source = json_accepts_section(mutated, path[0] if len(path) > 1 else None)
            if total % 50 == 0:
                assert source == json_accepts(mutated), description
            total += 1
            refused += not source
            if voluptuous_accepts(mutated) != source:
                verdict = "accepts" if source else "refuses"
                found.append(f"{description}: the JSON Schema {verdict} it, voluptuous does not")
    return found, refused, total


def test_both_accept_the_example_bundle() -> None:
    full = json.loads((EXAMPLE_BUNDLE / "bundle.json").read_text(encoding="utf-8"))
    for document in (full, EXAMPLE):
        assert json_accepts(document), list(VALIDATOR.iter_errors(document))[:3]
        assert voluptuous_accepts(document)


def test_both_accept_a_geometry_only_bundle() -> None:
    document = copy.deepcopy(EXAMPLE)
    document["distance_volumes"] = None
    document["files"] = {k: v for k, v in document["files"].items() if not k.endswith(".png")}
    assert json_accepts(document)
    assert voluptuous_accepts(document)


def test_both_judge_every_mutation_of_the_example_the_same() -> None:
    document = copy.deepcopy(EXAMPLE)
    found, refused, total = disagreements(document)
    assert document == EXAMPLE
    assert not found, f"{len(found)} of {total} mutations judged differently:\n" + "\n".join(
        found[:60]
    )
    # The mutations do probe the schema: most of them are refused, some accepted.
    assert total > 2000
    assert total * 0.5 < refused < total


@settings(
    max_examples=10,
    derandomize=True,
    database=None,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
)
@given(document=from_schema(SCHEMA))
def test_voluptuous_accepts_every_bundle_the_json_schema_describes(document: Any) -> None:
    assert json_accepts(document)
    try:
        BUNDLE_SCHEMA(document)
    except vol.Invalid as err:
        pytest.fail(f"voluptuous refuses a valid bundle: {err} in {json.dumps(document)[:2000]}")


@pytest.mark.parametrize(
    ("change", "reason"),
    [
        (lambda d: d["levels"][0].pop("slab_thickness"), "levels need a slab thickness"),
        (lambda d: d["rooms"][0].pop("group"), "a room's group is written, null when none"),
        (lambda d: d["sensors"][0].update(room=None), "an outdoor sensor has no room key"),
        (lambda d: d["rooms"][0].update(area_m2="33.8"), "numbers are JSON numbers"),
        (lambda d: d["rooms"][0].update(id="Living Room"), "ids follow the id pattern"),
        (lambda d: d.update(source_plan_sha256="abc"), "the plan hash is a SHA-256"),
        (lambda d: d.update(unknown_key=1), "no unknown keys at the top"),
        (lambda d: d["openings"][0].update(type="passage"), "a passage has no u_value"),
        (lambda d: d.pop("distance_volumes"), "distance_volumes is written, null when none"),
        (lambda d: d["distance_volumes"]["fields"].pop("outside"), "the outside field is there"),
        (lambda d: d["distance_volumes"].update(unreachable=True), "true is not 65535"),
    ],
)
def test_both_refuse_what_the_spec_forbids(change: Any, reason: str) -> None:
    document = copy.deepcopy(EXAMPLE)
    document["openings"].sort(key=lambda o: "u_value" not in o)
    change(document)
    assert not json_accepts(document), reason
    assert not voluptuous_accepts(document), reason


@pytest.mark.parametrize("value", [float("nan"), float("inf"), float("-inf")])
def test_the_integration_refuses_what_json_cannot_hold(value: float) -> None:
    document = copy.deepcopy(EXAMPLE)
    document["coordinates"]["ground"] = value
    assert json_accepts(document)  # the JSON Schema cannot refuse it
    assert not voluptuous_accepts(document)
