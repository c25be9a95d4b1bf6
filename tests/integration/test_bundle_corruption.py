"""Whatever one thing of a bundle is broken, loading it succeeds or raises a BundleError naming a
file: never another exception (an unnamed set-up failure, a flow's server error).

Each example starts from the example bundle and changes one thing: a field of bundle.json
(removed, another type, a negative, huge or not-a-number value, an unknown id) or a file
(truncated, bytes flipped, replaced by another format, emptied; its size and SHA-256 then
rewritten in bundle.json, so that the checks behind them are reached). What set-up does with a
bundle runs on it: ``load_bundle``, decoding the distance fields, reading the home and preparing
the room values.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st

from custom_components.roomcanvas.bundle import BundleError, load_bundle, read_distance_fields
from custom_components.roomcanvas.bundle_model import parse_home
from custom_components.roomcanvas.room_values import RoomAggregator

from .conftest import EXAMPLE_BUNDLE

EXAMPLE: dict[str, Any] = json.loads((EXAMPLE_BUNDLE / "bundle.json").read_text(encoding="utf-8"))

type Path_ = tuple[str | int, ...]
#: Remove the field instead of changing it.
DELETE = object()


def _paths(node: Any, path: Path_ = ()) -> Iterator[Path_]:
    """Every field and list item of a JSON document, by its keys and indices."""
    if isinstance(node, dict):
        items: Any = node.items()
    elif isinstance(node, list):
        items = enumerate(node)
    else:
        return
    for key, value in items:
        yield (*path, key)
        yield from _paths(value, (*path, key))


PATHS = sorted(_paths(EXAMPLE), key=repr)
FILES = sorted(EXAMPLE["files"])
OTHER_FORMATS = [
    b"",
    b"GIF89a" + bytes(64),
    b"\x89PNG\r\n\x1a\n",
    b'{"asset": {"version": "2.0"}}',
    (EXAMPLE_BUNDLE / "structure.gltf").read_bytes(),
    (EXAMPLE_BUNDLE / "distances-hall.png").read_bytes(),
    (EXAMPLE_BUNDLE / "distance-mask.png").read_bytes(),
    (EXAMPLE_BUNDLE / "model.glb").read_bytes()[:4096],
]
#: Values a field may be given instead of its own: other types, out-of-range numbers, ids.
VALUES = st.one_of(
    st.sampled_from(
        [
            None,
            True,
            "",
            "garage",
            "distances-nowhere.png",
            [],
            {},
            [1, 2, 3],
            -1,
            0,
            0.5,
            4097,
            10**12,
            1e308,
            -1e308,
            float("nan"),
            float("inf"),
        ]
    ),
    st.integers(min_value=-(10**6), max_value=10**6),
    st.text(max_size=8),
)

MANIFEST_CHANGES = st.tuples(
    st.just("manifest"), st.sampled_from(PATHS), st.one_of(st.just(DELETE), VALUES)
)
FILE_CHANGES = st.tuples(
    st.just("file"),
    st.sampled_from(FILES),
    st.one_of(
        st.tuples(st.just("truncate"), st.floats(min_value=0, max_value=1)),
        st.tuples(
            st.just("flip"),
            st.floats(min_value=0, max_value=1),
            st.integers(min_value=1, max_value=64),
        ),
        st.tuples(st.just("replace"), st.sampled_from(range(len(OTHER_FORMATS)))),
    ),
)


@pytest.fixture(scope="module")
def pristine(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """One copy of the example bundle, which each example hard-links (and never writes to)."""
    target = tmp_path_factory.mktemp("corruption") / "pristine"
    shutil.copytree(EXAMPLE_BUNDLE, target)
    return target


def _write(path: Path, data: bytes) -> None:
    """Replace a hard-linked file with new contents (leaving the pristine copy as it is)."""
    path.unlink()
    path.write_bytes(data)


def _set(document: Any, path: Path_, value: Any) -> None:
    *parents, last = path
    for key in parents:
        document = document[key]
    if value is DELETE:
        del document[last]
    else:
        document[last] = value


def _damage(data: bytes, action: tuple[Any, ...]) -> bytes:
    if action[0] == "truncate":
        return data[: int(action[1] * len(data))]
    if action[0] == "flip":
        start = min(int(action[1] * len(data)), max(len(data) - 1, 0))
        flipped = bytes(b ^ 0xA5 for b in data[start : start + action[2]])
        return data[:start] + flipped + data[start + len(flipped) :]
    return OTHER_FORMATS[action[1]]


def _corrupt(bundle: Path, change: tuple[Any, ...]) -> None:
    document = json.loads(json.dumps(EXAMPLE))
    if change[0] == "manifest":
        _set(document, change[1], change[2])
    else:
        name = change[1]
        data = _damage((bundle / name).read_bytes(), change[2])
        _write(bundle / name, data)
        document["files"][name] = {"size": len(data), "sha256": hashlib.sha256(data).hexdigest()}
    _write(bundle / "bundle.json", json.dumps(document).encode())


def _set_up(bundle: Path) -> BundleError | None:
    """What set-up does with a bundle, up to its room values: the BundleError, if any."""
    try:
        loaded = load_bundle(bundle)
        fields = read_distance_fields(loaded)
    except BundleError as err:
        return err
    parse_home(loaded.document)
    RoomAggregator(loaded.document, fields)
    return None


@settings(
    max_examples=150,
    derandomize=True,
    database=None,
    deadline=None,
    suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow],
)
@given(change=st.one_of(MANIFEST_CHANGES, FILE_CHANGES))
def test_one_broken_thing_is_a_named_bundle_error_or_nothing(
    pristine: Path, change: tuple[Any, ...]
) -> None:
    with tempfile.TemporaryDirectory(dir=pristine.parent) as folder:
        bundle = Path(folder) / "bundle"
        bundle.mkdir()
        for source in pristine.iterdir():
            os.link(source, bundle / source.name)
        _corrupt(bundle, change)
        refused = _set_up(bundle)
    # Which checks the examples reach (pytest --hypothesis-show-statistics).
    event("accepted" if refused is None else f"refused, naming {refused.file.suffix}")
    if refused is not None:
        assert str(refused).strip()
        assert refused.file.parent == bundle
        assert str(refused.file) in str(refused)
