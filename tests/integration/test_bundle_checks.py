"""Every part of a bundle is checked when it is loaded: the references between its entries, its
glTF files and its distance atlases. Each fault is a BundleError naming the file and the
problem, found before set-up (so the flows show it as a form error), never another exception.

Files changed here get their new size and SHA-256 in bundle.json, so the checks behind those
are what is tested.
"""

from __future__ import annotations

import io
import json
import struct
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from PIL import Image

from custom_components.roomcanvas import gltf_check
from custom_components.roomcanvas.bundle import (
    BundleError,
    load_bundle,
    load_checked,
    read_distance_fields,
)
from custom_components.roomcanvas.distance_fields import MAX_GRID_VOXELS, MAX_IMAGE_PIXELS

from .bundles import edit_manifest, png_header, replace_file
from .conftest import EXAMPLE_BUNDLE

HI = "distance-mask.png"  # a tiled image: the mask of the voxels that carry a value
LO = "distances-hall.png"  # the hall field's residual stream
WIDTH, HEIGHT = 670, 782  # the example's atlas


def refused_at_load(bundle: Path, *fragments: str, file: str = "bundle.json") -> BundleError:
    """Assert that loading (no decoding yet) refuses the bundle, naming ``file`` and saying
    each of ``fragments``."""
    with pytest.raises(BundleError) as caught:
        load_bundle(bundle)
    message = str(caught.value)
    assert caught.value.file == bundle / file
    assert str(bundle / file) in message
    for fragment in fragments:
        assert fragment in message, message
    return caught.value


def png(mode: str, size: tuple[int, int] = (WIDTH, HEIGHT)) -> bytes:
    out = io.BytesIO()
    Image.new(mode, size).save(out, format="PNG")
    return out.getvalue()


def glb_parts(data: bytes) -> tuple[dict[str, Any], bytes]:
    """The JSON and the binary chunk of a binary glTF."""
    (json_length,) = struct.unpack("<I", data[12:16])
    document = json.loads(data[20 : 20 + json_length])
    return document, data[20 + json_length + 8 :]


def glb(document: dict[str, Any], binary: bytes) -> bytes:
    """A binary glTF of a JSON document and a binary chunk (both padded to 4 bytes)."""
    text = json.dumps(document).encode()
    text += b" " * (-len(text) % 4)
    binary += b"\0" * (-len(binary) % 4)
    length = 12 + 8 + len(text) + 8 + len(binary)
    return (
        struct.pack("<4sII", b"glTF", 2, length)
        + struct.pack("<II", len(text), 0x4E4F534A)
        + text
        + struct.pack("<II", len(binary), 0x004E4942)
        + binary
    )


# 1. Distance atlases that failed set-up with unnamed errors (DistanceAtlasError, ValueError,
# TypeError, FileNotFoundError) are refused by load_bundle.


def _unlist_image(document: dict[str, Any]) -> None:
    del document["files"][HI]


@pytest.mark.parametrize(
    ("change", "fragments"),
    [
        (
            lambda d: d["distance_volumes"]["tiles"].update(tile_width=100),
            ["distance_volumes: the tile layout does not match the grid"],
        ),
        (
            lambda d: d["distance_volumes"]["grid"].update(dims=[-134, 34, 111]),
            ["value must be at least 1", "dims"],
        ),
        (lambda d: d["distance_volumes"].update(grid="134 x 34 x 111"), ["grid"]),
        (_unlist_image, [f"distance image '{HI}' is not listed in its files"]),
    ],
    ids=["tile layout", "negative dims", "grid as text", "image not in files"],
)
def test_atlas_descriptions_that_failed_set_up_are_refused_at_load(
    bundle_copy: Path, change: Callable[[dict[str, Any]], None], fragments: list[str]
) -> None:
    edit_manifest(bundle_copy, change)
    refused_at_load(bundle_copy, *fragments)


def test_an_image_that_is_no_png_is_refused_at_load(bundle_copy: Path) -> None:
    # Pillow's UnidentifiedImageError at set-up before.
    replace_file(bundle_copy, HI, b"GIF89a" + bytes(100))
    refused_at_load(bundle_copy, "is not a PNG image", file=HI)


def test_an_image_declaring_400_million_pixels_is_refused_before_decoding(
    bundle_copy: Path,
) -> None:
    # Pillow's DecompressionBombError at set-up before: the header alone tells.
    data = (bundle_copy / HI).read_bytes()
    replace_file(bundle_copy, HI, png_header(data, width=20_000, height=20_000))
    refused_at_load(bundle_copy, "is 20000 × 20000 pixels, not the 670 × 782", file=HI)


def test_whole_numbers_written_with_a_decimal_point_decode(bundle_copy: Path) -> None:
    # JSON integers may be written 5.0 (the schema accepts them); slicing with them raised
    # TypeError at set-up before.
    edit_manifest(bundle_copy, lambda d: d["distance_volumes"]["tiles"].update(columns=5.0))
    _, fields = load_checked(bundle_copy)
    _, expected = load_checked(EXAMPLE_BUNDLE)
    assert fields is not None and expected is not None
    np.testing.assert_array_equal(fields.fields["hall"].values, expected.fields["hall"].values)


@pytest.mark.parametrize(
    "damage",
    [
        lambda data: data[: len(data) // 2],
        lambda data: data[:200] + bytes(b ^ 0x5A for b in data[200:400]) + data[400:],
    ],
    ids=["truncated", "bytes flipped"],
)
def test_image_data_damaged_behind_a_sound_header_is_named_when_decoded(
    bundle_copy: Path, damage: Callable[[bytes], bytes]
) -> None:
    replace_file(bundle_copy, LO, damage((bundle_copy / LO).read_bytes()))
    # The header is sound, so loading accepts it; decoding, the last check, does not.
    bundle = load_bundle(bundle_copy)
    with pytest.raises(BundleError, match="cannot be decoded as a PNG image") as caught:
        read_distance_fields(bundle)
    assert caught.value.file == bundle_copy / LO
    assert str(bundle_copy / LO) in str(caught.value)
    with pytest.raises(BundleError, match=LO):
        load_checked(bundle_copy)


def test_pillows_own_pixel_limit_is_named(
    bundle_copy: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    # A limit set lower for the whole process than the bundle check's still holds, named.
    monkeypatch.setattr(Image, "MAX_IMAGE_PIXELS", 1000)
    with pytest.raises(BundleError, match="is too large to decode") as caught:
        load_checked(bundle_copy)
    assert caught.value.file.name.endswith(".png")


# 2. glTF files: header, chunks and JSON, read no further.


def _model(change: Callable[[dict[str, Any]], object]) -> Callable[[bytes], bytes]:
    def rebuild(data: bytes) -> bytes:
        document, binary = glb_parts(data)
        change(document)
        return glb(document, binary)

    return rebuild


def _grow_buffer(document: dict[str, Any]) -> None:
    document["buffers"][0]["byteLength"] += 8


def _header_length(data: bytes, length: int) -> bytes:
    return data[:8] + struct.pack("<I", length) + data[12:]


@pytest.mark.parametrize(
    ("damage", "fragment"),
    [
        (lambda d: d[: len(d) // 2], "says it has 331092 bytes but has 165546"),
        (lambda d: _header_length(d[: len(d) // 2], len(d) // 2), "past its end"),
        (lambda d: d[:5], "too few for a binary glTF header"),
        (lambda d: b"gltf" + d[4:], "is not a binary glTF file"),
        (lambda d: d[:4] + struct.pack("<I", 1) + d[8:], "binary glTF version 1"),
        (lambda d: d[:16] + struct.pack("<I", 0x004E4942) + d[20:], "start with a JSON chunk"),
        (lambda d: d[:20] + b"[" + d[21:], "not valid JSON"),
        (_model(lambda doc: doc["asset"].update(version="1.0")), "is not glTF 2.0"),
        (_model(_grow_buffer), "but a binary chunk of"),
        (lambda d: _header_length(d[:12], 12), "has no chunks"),
        (lambda d: _header_length(d[:16], 16), "ends inside the header of a chunk at byte 12"),
    ],
    ids=[
        "truncated",
        "truncated, header length too",
        "a few bytes",
        "magic",
        "version",
        "first chunk binary",
        "JSON broken",
        "glTF 1",
        "buffer past the binary chunk",
        "no chunks",
        "chunk header cut",
    ],
)
def test_a_broken_model_is_refused_with_its_size_and_hash_updated(
    bundle_copy: Path, damage: Callable[[bytes], bytes], fragment: str
) -> None:
    replace_file(bundle_copy, "model.glb", damage((bundle_copy / "model.glb").read_bytes()))
    refused_at_load(bundle_copy, fragment, file="model.glb")


def _structure(change: Callable[[dict[str, Any]], object]) -> Callable[[bytes], bytes]:
    def rewrite(data: bytes) -> bytes:
        document = json.loads(data)
        change(document)
        return json.dumps(document).encode()

    return rewrite


def _short_data_uri(document: dict[str, Any]) -> None:
    buffer = document["buffers"][0]
    prefix, _, payload = buffer["uri"].partition(",")
    buffer["uri"] = f"{prefix},{payload[: len(payload) // 8 * 4]}"


@pytest.mark.parametrize(
    ("damage", "fragment"),
    [
        (lambda d: d[: len(d) // 2], "has content that is not valid JSON"),
        (lambda d: b"[1, 2]", "not a JSON object"),
        (_structure(lambda doc: doc["asset"].update(version="1.0")), "is not glTF 2.0"),
        (_structure(_short_data_uri), "of 2064 bytes but only 1032 in its data URI"),
        (
            _structure(lambda doc: doc["buffers"][0].update(uri="elsewhere.bin")),
            "'elsewhere.bin', a file that bundle.json does not list",
        ),
        (lambda d: b"[" * 100_000 + b"]" * 100_000, "nested too deeply"),
        (_structure(lambda doc: doc.update(buffers={})), "buffers that are not a list"),
        (
            _structure(lambda doc: doc["buffers"][0].update(byteLength="2064")),
            "buffer 0 without a valid byteLength",
        ),
        (
            _structure(lambda doc: doc["buffers"][0].pop("uri")),
            "buffer 0 without a uri and no binary chunk for it",
        ),
        (_structure(lambda doc: doc["buffers"][0].update(uri=7)), "uri is not text"),
        (
            _structure(lambda doc: doc["buffers"][0].update(uri="data:;base64,@@@@")),
            "data URI is not base64",
        ),
    ],
    ids=[
        "truncated",
        "a list",
        "glTF 1",
        "data URI too short",
        "unlisted buffer file",
        "nested",
        "buffers not a list",
        "byteLength",
        "no uri",
        "uri a number",
        "not base64",
    ],
)
def test_a_broken_structure_is_refused_with_its_size_and_hash_updated(
    bundle_copy: Path, damage: Callable[[bytes], bytes], fragment: str
) -> None:
    data = damage((bundle_copy / "structure.gltf").read_bytes())
    replace_file(bundle_copy, "structure.gltf", data)
    refused_at_load(bundle_copy, fragment, file="structure.gltf")


# 3. References between entries.


def _sensor_with(document: dict[str, Any], key: str) -> dict[str, Any]:
    return next(s for s in document["sensors"] if key in s)


@pytest.mark.parametrize(
    ("change", "fragment"),
    [
        (
            lambda d: d["openings"][0].update(rooms=[None, "garage"]),
            "opening 'front-door' names unknown room 'garage'",
        ),
        (
            lambda d: d["openings"][0].update(level="attic"),
            "opening 'front-door' names unknown level 'attic'",
        ),
        (
            lambda d: _sensor_with(d, "opening").update(opening="skylight"),
            "names unknown opening 'skylight'",
        ),
        (
            lambda d: d["sensors"][0].update(level="attic"),
            "sensor 'hall' names unknown level 'attic'",
        ),
        (
            lambda d: d["sensors"][0].update(room="garage"),
            "sensor 'hall' names unknown room 'garage'",
        ),
        (
            lambda d: d["groups"][0]["rooms"].append("garage"),
            "group 'circulation' names unknown room 'garage'",
        ),
        (
            lambda d: d["openings"].append(dict(d["openings"][0])),
            "opening ids are not unique ('front-door' twice)",
        ),
        (
            lambda d: d["levels"].append(dict(d["levels"][0])),
            "level ids are not unique ('third-floor' twice)",
        ),
    ],
    ids=[
        "opening room",
        "opening level",
        "sensor opening",
        "sensor level",
        "sensor room",
        "group room",
        "opening ids",
        "level ids",
    ],
)
def test_unknown_references_are_refused_naming_the_entry_and_the_id(
    bundle_copy: Path, change: Callable[[dict[str, Any]], None], fragment: str
) -> None:
    edit_manifest(bundle_copy, change)
    refused_at_load(bundle_copy, fragment)


# 4. Atlas checks before decoding: the description, then each image's PNG header.


def _grid(dims: list[int], **tiles: int) -> Callable[[dict[str, Any]], None]:
    def change(document: dict[str, Any]) -> None:
        document["distance_volumes"]["grid"]["dims"] = dims
        document["distance_volumes"]["tiles"].update(tiles)

    return change


def _plane(**where: Any) -> Callable[[dict[str, Any]], None]:
    return lambda d: d["distance_volumes"]["mask"].update(where)


def _image_twice(document: dict[str, Any]) -> None:
    images = document["distance_volumes"]["images"]
    images.append(dict(images[0]))


@pytest.mark.parametrize(
    ("change", "fragment"),
    [
        (_grid([5000, 34, 111]), "value must be at most 4096"),
        (_grid([4096, 4096, 2]), f"more than the {MAX_GRID_VOXELS:,} decoded"),
        (
            _grid([4096, 4096, 1], tile_width=4096, tile_height=4096, columns=8, rows=1),
            "tile layout does not match",  # width and height not those of 8 columns
        ),
        (
            _grid(
                [4096, 4096, 1],
                tile_width=4096,
                tile_height=4096,
                columns=8,
                rows=1,
                width=8 * 4096,
                height=4096,
            ),
            f"134,217,728 pixels each, more than the {MAX_IMAGE_PIXELS:,} decoded",
        ),
        (_grid([134, 34, 111], rows=24), "tile layout does not match"),
        (_grid([134, 34, 111], width=671), "tile layout does not match"),
        (_plane(image="distances-nowhere.png"), "which is not one of its images"),
        (_plane(channel=2), f"channel 2 of '{HI}', which has 1 channel(s)"),
        (_image_twice, "is listed twice"),
    ],
    ids=[
        "axis over 4096",
        "too many voxels",
        "columns without the width",
        "too many pixels",
        "rows",
        "width",
        "plane in no image",
        "channel beyond the image's",
        "image twice",
    ],
)
def test_atlas_descriptions_are_checked_before_decoding(
    bundle_copy: Path, change: Callable[[dict[str, Any]], None], fragment: str
) -> None:
    edit_manifest(bundle_copy, change)
    refused_at_load(bundle_copy, fragment)


def _flip_ihdr(data: bytes) -> bytes:
    return data[:20] + bytes([data[20] ^ 1]) + data[21:]


@pytest.mark.parametrize(
    ("image", "fragment"),
    [
        (lambda d: png("I;16"), "16-bit greyscale pixels"),
        (lambda d: png("RGB"), "8-bit RGB pixels; distance images are 8-bit greyscale or RGB"),
        (lambda d: png("P"), "palette pixels"),
        (lambda d: png("L", (WIDTH + 1, HEIGHT)), "671 × 782 pixels, not the 670 × 782"),
        (lambda d: png_header(d, height=HEIGHT - 1), "670 × 781 pixels"),
        (_flip_ihdr, "damaged PNG header"),
        (lambda d: png_header(d, compression=1), "invalid PNG header"),
        (lambda d: d[:20], "is not a PNG image"),
        (lambda d: d[:8] + b"\0\0\0\rIEND" + d[16:], "does not start with its header"),
    ],
    ids=[
        "16-bit",
        "RGB listed as greyscale",
        "palette",
        "wider",
        "header only lower",
        "header checksum",
        "compression method",
        "cut in its header",
        "no IHDR first",
    ],
)
def test_image_headers_must_match_the_description(
    bundle_copy: Path, image: Callable[[bytes], bytes], fragment: str
) -> None:
    replace_file(bundle_copy, HI, image((bundle_copy / HI).read_bytes()))
    refused_at_load(bundle_copy, fragment, file=HI)


def test_an_rgb_image_listed_with_three_channels_is_read(bundle_copy: Path) -> None:
    # The mask in the blue channel of an RGB image.
    mask = np.asarray(Image.open(bundle_copy / HI))
    out = io.BytesIO()
    Image.fromarray(np.stack([np.zeros_like(mask), 255 - mask, mask], axis=-1), "RGB").save(
        out, "PNG"
    )
    replace_file(bundle_copy, "distance-mask-rgb.png", out.getvalue())

    def use_rgb(document: dict[str, Any]) -> None:
        atlas = document["distance_volumes"]
        atlas["images"].append({"file": "distance-mask-rgb.png", "channels": 3})
        atlas["mask"] = {"image": "distance-mask-rgb.png", "channel": 2}

    edit_manifest(bundle_copy, use_rgb)
    _, fields = load_checked(bundle_copy)
    _, expected = load_checked(EXAMPLE_BUNDLE)
    assert fields is not None and expected is not None
    np.testing.assert_array_equal(fields.fields["hall"].values, expected.fields["hall"].values)


def test_glTF_json_over_the_limit_is_not_read(
    bundle_copy: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    # The example model's JSON chunk has 67 228 bytes: under a limit of 70 000 it passes.
    monkeypatch.setattr(gltf_check, "MAX_GLTF_JSON_BYTES", 70_000)
    padded = (bundle_copy / "structure.gltf").read_bytes().ljust(70_001)
    replace_file(bundle_copy, "structure.gltf", padded)
    refused_at_load(bundle_copy, "has 70,001 bytes, too large", file="structure.gltf")
    monkeypatch.setattr(gltf_check, "MAX_GLTF_JSON_BYTES", 60_000)
    refused_at_load(bundle_copy, "has a JSON chunk of 67,228 bytes, too large", file="model.glb")


@pytest.mark.parametrize(
    ("name", "failing"),
    [("model.glb", 1), ("model.glb", 2), (HI, 1), (HI, 2), (HI, 3)],
    ids=["model hashed", "model checked", "image hashed", "image header", "image decoded"],
)
def test_a_file_that_cannot_be_read_is_named(
    bundle_copy: Path, monkeypatch: pytest.MonkeyPatch, name: str, failing: int
) -> None:
    # Its ``failing``-th read fails: after its size, hash or header was checked (a share going
    # away, a file being replaced).
    opened = Path.open
    count = 0

    def failing_open(path: Path, *args: Any, **kwargs: Any) -> Any:
        nonlocal count
        if path.name == name:
            count += 1
            if count == failing:
                raise PermissionError(13, "Permission denied", str(path))
        return opened(path, *args, **kwargs)

    monkeypatch.setattr(Path, "open", failing_open)
    with pytest.raises(BundleError, match=r"cannot be read: \[Errno 13\]") as caught:
        load_checked(bundle_copy)
    assert caught.value.file == bundle_copy / name
    assert str(bundle_copy / name) in str(caught.value)


# 5. The predicted code's residual streams, and bundles in the earlier X-delta code.


def _stream(**data: Any) -> Callable[[dict[str, Any]], None]:
    return lambda d: d["distance_volumes"]["fields"]["hall"]["data"].update(data)


def _hall_bytes() -> int:
    document = json.loads((EXAMPLE_BUNDLE / "bundle.json").read_text(encoding="utf-8"))
    return int(document["distance_volumes"]["fields"]["hall"]["data"]["bytes"])


@pytest.mark.parametrize(
    ("change", "fragment"),
    [
        (_stream(image="distances-nowhere.png"), "which is not one of its grey images"),
        (_stream(bytes=-1), "value must be at least 0"),
        (
            lambda d: d["distance_volumes"]["fields"]["hall"].pop("data"),
            "a field of lorenzo-mean-2bit needs data",
        ),
        (lambda d: d["distance_volumes"].pop("mask"), "lorenzo-mean-2bit has a mask"),
        (lambda d: d["distance_volumes"].update(stream_width=0), "value must be at least 1"),
        (
            lambda d: d["distance_volumes"].update(encoding="x-delta-u16"),
            "lorenzo-mean-2bit has a mask, x-delta-u16 none",
        ),
        (_stream(image=HI), f"in '{HI}', which holds something else too"),
    ],
    ids=[
        "stream in no image",
        "negative length",
        "no stream",
        "no mask",
        "no stream width",
        "another encoding",
        "stream in the mask",
    ],
)
def test_residual_streams_are_checked_before_decoding(
    bundle_copy: Path, change: Callable[[dict[str, Any]], None], fragment: str
) -> None:
    edit_manifest(bundle_copy, change)
    refused_at_load(bundle_copy, fragment)


def test_a_stream_image_must_have_the_rows_its_length_needs(bundle_copy: Path) -> None:
    rows = -(-_hall_bytes() // 1024)
    edit_manifest(bundle_copy, _stream(bytes=1024 * rows + 1))  # one more row than it has
    refused_at_load(bundle_copy, f"is 1024 × {rows} pixels, not the 1024 × {rows + 1}", file=LO)


def _cut_stream(bundle: Path, length: int) -> None:
    """The hall field's stream cut to ``length`` bytes, in an image of the rows it needs."""
    stream = np.asarray(Image.open(bundle / LO)).reshape(-1)[:length]
    pixels = np.zeros(-(-length // 1024) * 1024, dtype=np.uint8)
    pixels[:length] = stream
    out = io.BytesIO()
    Image.fromarray(pixels.reshape(-1, 1024), "L").save(out, "PNG")
    replace_file(bundle, LO, out.getvalue())
    edit_manifest(bundle, _stream(bytes=length))


def test_a_stream_too_short_for_its_voxels_is_named_when_decoded(bundle_copy: Path) -> None:
    _cut_stream(bundle_copy, 1000)  # the header matches the length: loading accepts it
    bundle = load_bundle(bundle_copy)
    with pytest.raises(BundleError, match="fewer than the mask's 363,062 voxels need") as caught:
        read_distance_fields(bundle)
    assert caught.value.file == bundle_copy / LO


def test_a_stream_cut_before_its_escapes_is_named_when_decoded(bundle_copy: Path) -> None:
    _cut_stream(bundle_copy, -(-363_062 // 4) + 1)
    bundle = load_bundle(bundle_copy)
    with pytest.raises(BundleError, match="escapes need") as caught:
        read_distance_fields(bundle)
    assert caught.value.file == bundle_copy / LO


def test_a_bundle_of_the_earlier_x_delta_code_loads_the_same_fields(bundle_copy: Path) -> None:
    # Bundles built before the predicted code still load, bit for bit.
    from roomcanvas_preprocess.atlas import X_DELTA, encode_atlases

    _, expected = load_checked(EXAMPLE_BUNDLE)
    assert expected is not None
    document = json.loads((bundle_copy / "bundle.json").read_text(encoding="utf-8"))
    atlas = document["distance_volumes"]
    earlier = encode_atlases(
        {k: f.values for k, f in expected.fields.items()},
        voxel_size=atlas["grid"]["voxel_size"],
        origin=tuple(atlas["grid"]["origin"]),
        positions={k: f.position for k, f in expected.fields.items() if f.position is not None},
        unit_m=atlas["unit_m"],
        encoding=X_DELTA,
    )
    for entry in atlas["images"]:
        (bundle_copy / entry["file"]).unlink()
        edit_manifest(bundle_copy, lambda d, name=entry["file"]: d["files"].pop(name))
    for name, data in earlier.images.items():
        replace_file(bundle_copy, name, data)
    edit_manifest(bundle_copy, lambda d: d.update(distance_volumes=earlier.layout))
    _, fields = load_checked(bundle_copy)
    assert fields is not None
    assert fields.fields.keys() == expected.fields.keys()
    for field_id, field in expected.fields.items():
        np.testing.assert_array_equal(fields.fields[field_id].values, field.values)
        assert fields.fields[field_id].position == field.position
