"""A bundle is checked before it is trusted: every problem is named, with the file."""

from __future__ import annotations

import json
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest

from custom_components.roomcanvas.bundle import MAX_MANIFEST_BYTES, BundleError, load_bundle

from .bundles import edit_manifest
from .conftest import EXAMPLE_BUNDLE


def test_the_example_bundle_is_valid() -> None:
    bundle = load_bundle(EXAMPLE_BUNDLE)
    assert bundle.name
    assert {"model.glb", "structure.gltf"} <= bundle.files.keys()
    assert len(bundle.rooms) >= 7
    living = bundle.room("living")
    assert living["area_m2"] > 10
    with pytest.raises(KeyError):
        bundle.room("garage")


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (lambda d: d.update(version=7), "bundle version 7"),
        (lambda d: d.update(format="something"), "format"),
        (lambda d: d.pop("rooms"), "rooms"),
        (lambda d: d["rooms"][0].update(area_m2="big"), "area_m2"),
        (lambda d: d["sensors"][0].update(quantities=["noise"]), "quantities"),
        (lambda d: d["rooms"].append(dict(d["rooms"][0])), "room ids are not unique"),
        (lambda d: d["sensors"].append(dict(d["sensors"][0])), "sensor ids are not unique"),
        (lambda d: d["rooms"][0].update(level="attic"), "unknown level 'attic'"),
        (lambda d: d["sensors"][0].update(room="garage"), "unknown room 'garage'"),
        (lambda d: d["files"].update({"../secret": {"size": 1, "sha256": "0" * 64}}), "outside"),
        (lambda d: d["files"].update({"extra.png": {"size": 1, "sha256": "0" * 64}}), "missing"),
        (lambda d: d["files"]["model.glb"].update(size=5), "has 3"),
    ],
)
def test_broken_manifests_are_named(
    bundle_copy: Path, change: Callable[[dict[str, Any]], None], message: str
) -> None:
    edit_manifest(bundle_copy, change)
    with pytest.raises(BundleError, match=message.replace("(", r"\(")) as caught:
        load_bundle(bundle_copy)
    assert str(bundle_copy) in str(caught.value)


def test_a_changed_file_fails_its_hash(bundle_copy: Path) -> None:
    model = bundle_copy / "model.glb"
    data = bytearray(model.read_bytes())
    data[-100] ^= 0xFF  # in the binary chunk: the file's header and JSON stay sound
    model.write_bytes(bytes(data))
    with pytest.raises(BundleError, match="SHA-256"):
        load_bundle(bundle_copy)
    # Size checks alone do not read the files' contents (a quick check).
    assert load_bundle(bundle_copy, verify_hashes=False).name


@pytest.mark.parametrize(
    ("content", "message"),
    [(None, "is missing"), ("{not json", "not valid JSON"), ("[1, 2]", "JSON object")],
)
def test_unreadable_manifests(bundle_copy: Path, content: str | None, message: str) -> None:
    manifest = bundle_copy / "bundle.json"
    if content is None:
        manifest.unlink()
    else:
        manifest.write_text(content, encoding="utf-8")
    with pytest.raises(BundleError, match=message):
        load_bundle(bundle_copy)


def test_a_listed_file_that_is_a_symbolic_link_is_refused(
    bundle_copy: Path, tmp_path: Path
) -> None:
    # A link to a file outside the bundle, with the listed size and hash: still refused.
    outside = tmp_path / "outside" / "structure.gltf"
    outside.parent.mkdir()
    outside.write_bytes((bundle_copy / "structure.gltf").read_bytes())
    (bundle_copy / "structure.gltf").unlink()
    (bundle_copy / "structure.gltf").symlink_to(outside)
    with pytest.raises(BundleError, match="symbolic link") as caught:
        load_bundle(bundle_copy)
    assert "structure.gltf" in str(caught.value)


def test_a_listed_file_inside_a_linked_folder_is_refused(bundle_copy: Path, tmp_path: Path) -> None:
    # The link may be any folder on the way to the file.
    outside = tmp_path / "elsewhere"
    outside.mkdir()
    (outside / "model.glb").write_bytes((bundle_copy / "model.glb").read_bytes())
    (bundle_copy / "linked").symlink_to(outside, target_is_directory=True)
    edit_manifest(
        bundle_copy,
        lambda d: d["files"].update({"linked/model.glb": d["files"]["model.glb"]}),
    )
    with pytest.raises(BundleError, match="symbolic link"):
        load_bundle(bundle_copy)


def test_a_bundle_folder_that_is_itself_a_link_is_read(bundle_copy: Path, tmp_path: Path) -> None:
    # Users may keep the bundle elsewhere and link its folder: only the files inside count.
    link = tmp_path / "linked-bundle"
    link.symlink_to(bundle_copy, target_is_directory=True)
    assert load_bundle(link).name


def test_a_deeply_nested_manifest_is_named_not_a_crash(bundle_copy: Path) -> None:
    (bundle_copy / "bundle.json").write_text("[" * 100_000 + "]" * 100_000)
    with pytest.raises(BundleError, match="nested too deeply"):
        load_bundle(bundle_copy)


def test_an_oversized_manifest_is_refused_before_it_is_read(bundle_copy: Path) -> None:
    manifest = bundle_copy / "bundle.json"
    document = json.loads(manifest.read_text())
    document["padding"] = "x" * (MAX_MANIFEST_BYTES + 1)
    manifest.write_text(json.dumps(document))
    with pytest.raises(BundleError, match="too large") as caught:
        load_bundle(bundle_copy)
    assert "bundle.json" in str(caught.value)
