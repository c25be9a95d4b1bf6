"""16-bit distance atlases: quantisation, tiling, PNG round trips, bit for bit."""

from __future__ import annotations

import io
import zlib

import numpy as np
import pytest
from numpy.typing import NDArray
from PIL import Image

from roomcanvas_preprocess.atlas import (
    MAX_VALUE,
    UNIT_M,
    UNREACHABLE,
    decode_atlas,
    decode_atlases,
    decode_distances,
    delta_x,
    encode_atlases,
    encode_distances,
    tile_layout,
    undelta_x,
)
from roomcanvas_preprocess.distance import geodesic_distance_field


def smooth_volume(shape: tuple[int, int, int], seed: int) -> NDArray[np.uint16]:
    """A distance-like uint16 volume with unreachable voxels and wrap-around differences."""
    rng = np.random.default_rng(seed)
    k, j, i = np.meshgrid(*(np.arange(n) for n in shape), indexing="ij")
    centre = rng.uniform(0, 1, 3) * np.array(shape)
    d = np.sqrt((k - centre[0]) ** 2 + (j - centre[1]) ** 2 + (i - centre[2]) ** 2) * 97.0
    values: NDArray[np.uint16] = np.rint(d + rng.integers(0, 3, shape)).astype(np.uint16)
    values[rng.random(shape) < 0.1] = UNREACHABLE
    values.reshape(-1)[:3] = (0, MAX_VALUE, UNREACHABLE)
    return values


def test_encode_distances_units_sentinel_and_saturation() -> None:
    metres = np.array([0.0, 0.0004, 0.0006, 1.2345, 65.534, 70.0, np.inf, np.nan])
    encoded = encode_distances(metres, unit_m=0.001)
    assert encoded.tolist() == [0, 0, 1, 1234, 65534, MAX_VALUE, UNREACHABLE, UNREACHABLE]
    decoded = decode_distances(encoded, unit_m=0.001)
    assert decoded[3] == pytest.approx(1.234)
    assert np.isinf(decoded[-2:]).all()


def test_the_default_unit_is_8_mm() -> None:
    assert UNIT_M == 0.008
    metres = np.array([0.0, 0.0039, 0.0041, 1.2345, 524.272, 600.0, np.inf])
    encoded = encode_distances(metres)
    assert encoded.tolist() == [0, 0, 1, 154, 65534, MAX_VALUE, UNREACHABLE]
    # Every distance comes back within half a unit.
    decoded = decode_distances(encoded)
    assert np.abs(decoded[:4] - metres[:4]).max() <= UNIT_M / 2


def test_delta_coding_wraps_and_inverts() -> None:
    values = np.array([[5, 65535, 0, 3, 65530]], dtype=np.uint16)
    stored = delta_x(values)
    assert stored.tolist() == [[5, 65530, 1, 3, 65527]]
    np.testing.assert_array_equal(undelta_x(stored), values)


def test_tile_layout_is_near_square_and_holds_every_slice() -> None:
    for shape in ((1, 5, 7), (30, 44, 106), (88, 60, 212), (7, 3, 2)):
        layout = tile_layout(shape)
        assert layout.columns * layout.rows >= shape[0]
        assert (layout.columns - 1) * layout.rows < shape[0] or layout.columns == 1
        assert (layout.tile_width, layout.tile_height) == (shape[2], shape[1])
        assert max(layout.width, layout.height) <= 2.5 * min(layout.width, layout.height) + max(
            shape[1], shape[2]
        )


@pytest.mark.parametrize("channels", [1, 3])
def test_round_trip_is_bit_exact(channels: int) -> None:
    shape = (7, 5, 9)
    fields = {f"sensor_{n}": smooth_volume(shape, n) for n in range(4)}
    fields["outside"] = smooth_volume(shape, 99)
    atlases = encode_atlases(
        fields,
        voxel_size=0.1,
        origin=(1.0, 2.0, 3.0),
        positions={"sensor_0": (1.25, 2.25, 3.35)},
        channels=channels,
    )
    decoded = decode_atlases(atlases.layout, atlases.images)
    assert decoded.keys() == fields.keys()
    for field_id, volume in fields.items():
        np.testing.assert_array_equal(decoded[field_id], volume)
        assert decoded[field_id].dtype == np.uint16
    layout = atlases.layout
    assert layout["grid"] == {
        "origin": [1.0, 2.0, 3.0],
        "voxel_size": 0.1,
        "dims": [9, 5, 7],
        "axis_order": "zyx",
    }
    assert layout["fields"]["sensor_0"]["position"] == [1.25, 2.25, 3.35]
    assert layout["fields"]["outside"]["position"] is None
    assert len(atlases.images) == -(-2 * len(fields) // channels)


@pytest.mark.parametrize("channels", [1, 3])
def test_images_have_no_alpha_and_no_colour_chunks(channels: int) -> None:
    fields = {"a": smooth_volume((4, 3, 5), 1), "b": smooth_volume((4, 3, 5), 2)}
    atlases = encode_atlases(fields, voxel_size=0.1, channels=channels)
    for png in atlases.images.values():
        with Image.open(io.BytesIO(png)) as image:
            assert image.mode == ("L" if channels == 1 else "RGB")
        chunks = _chunk_types(png)
        assert not {b"gAMA", b"iCCP", b"sRGB", b"cHRM", b"tRNS"} & set(chunks)


def _chunk_types(png: bytes) -> list[bytes]:
    """The chunk types of a PNG file, in order (checking every chunk's CRC)."""
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    pos, types = 8, []
    while pos < len(png):
        length = int.from_bytes(png[pos : pos + 4], "big")
        kind = png[pos + 4 : pos + 8]
        crc = int.from_bytes(png[pos + 8 + length : pos + 12 + length], "big")
        assert zlib.crc32(png[pos + 4 : pos + 8 + length]) == crc
        types.append(kind)
        pos += 12 + length
    return types


def test_pixels_follow_the_documented_layout() -> None:
    # read one voxel by hand from the images, as the card will
    shape = (5, 3, 4)
    volume = smooth_volume(shape, 5)
    atlases = encode_atlases({"s": volume}, voxel_size=0.1)
    layout = atlases.layout
    tiles = layout["tiles"]
    hi_img = np.asarray(
        Image.open(io.BytesIO(atlases.images[layout["fields"]["s"]["hi"]["image"]]))
    )
    lo_img = np.asarray(
        Image.open(io.BytesIO(atlases.images[layout["fields"]["s"]["lo"]["image"]]))
    )
    k, j = 3, 2
    row = (k // tiles["columns"]) * tiles["tile_height"] + j
    col = (k % tiles["columns"]) * tiles["tile_width"]
    stored = hi_img[row, col : col + 4].astype(np.int64) * 256 + lo_img[row, col : col + 4]
    assert (np.cumsum(stored) % 65536).tolist() == volume[k, j].tolist()


def test_real_field_round_trip_and_size() -> None:
    blocked = np.zeros((40, 26, 100), dtype=np.bool_)
    blocked[:, :, 48:50] = True
    blocked[16:25, :21, 48:50] = False
    field = geodesic_distance_field(blocked, 0.1, (1.31, 1.52, 0.43))
    encoded = encode_distances(field)
    atlases = encode_atlases({"s": encoded}, voxel_size=0.1)
    np.testing.assert_array_equal(decode_atlas(atlases.layout, atlases.images, "s"), encoded)
    assert (encoded[blocked] == UNREACHABLE).all()
    size = sum(len(p) for p in atlases.images.values())
    assert size < 0.34 * blocked.size  # the paper's bytes per voxel per sensor


def test_rejects_inconsistent_fields() -> None:
    with pytest.raises(ValueError, match="one shape"):
        encode_atlases(
            {"a": np.zeros((2, 2, 2), np.uint16), "b": np.zeros((2, 2, 3), np.uint16)},
            voxel_size=0.1,
        )
    with pytest.raises(TypeError):
        encode_atlases({"a": np.zeros((2, 2, 2), np.float32)}, voxel_size=0.1)
    with pytest.raises(ValueError, match="channels"):
        encode_atlases({"a": np.zeros((2, 2, 2), np.uint16)}, voxel_size=0.1, channels=4)
