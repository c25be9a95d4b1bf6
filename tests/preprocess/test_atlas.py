"""16-bit distance atlases: quantisation, tiling, PNG round trips, bit for bit."""

from __future__ import annotations

import io
import zlib

import numpy as np
import pytest
from numpy.typing import NDArray
from PIL import Image

from roomcanvas_preprocess.atlas import (
    ENCODING,
    MASK_FILE,
    MAX_VALUE,
    UNIT_M,
    UNREACHABLE,
    X_DELTA,
    decode_atlas,
    decode_atlases,
    decode_distances,
    delta_x,
    encode_atlases,
    encode_distances,
    tile_layout,
    undelta_x,
    unfiltered_png_bytes,
)
from roomcanvas_preprocess.distance import geodesic_distance_field
from roomcanvas_preprocess.residuals import (
    pack_residuals,
    predict_residuals,
    prediction_weights,
    unpack_residuals,
    unpredict_residuals,
    unzigzag,
    zigzag,
)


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


def test_zigzag_interleaves_signs_and_inverts() -> None:
    residuals = np.array([0, -1, 1, -2, 2, 32767, -32768, 65535, -65535], dtype=np.int32)
    stored = zigzag(residuals)
    assert stored.tolist() == [0, 1, 2, 3, 4, 65534, 65535, 1, 2]
    # modulo 2**16: 65535 is -1 and -65535 is 1
    assert unzigzag(stored).tolist() == [0, -1, 1, -2, 2, 32767, -32768, -1, 1]


def test_the_prediction_is_exact_on_linear_distances() -> None:
    # A planar Lorenzo predictor reproduces any linear function; their mean does too, so a
    # linear field leaves zeros everywhere but at the first voxels (which have no neighbours).
    k, j, i = np.meshgrid(np.arange(6), np.arange(5), np.arange(8), indexing="ij")
    values = (1000 + 7 * i + 5 * j + 3 * k).astype(np.uint16)
    coded = np.ones(values.shape, dtype=np.bool_)
    stored = predict_residuals(values, coded)
    wrong = np.argwhere(stored != 0)
    assert len(wrong) > 0
    assert all(int((w == 0).sum()) >= 2 for w in wrong)  # only on the grid's first edges
    np.testing.assert_array_equal(unpredict_residuals(stored, coded), values)


def test_prediction_weights_use_only_voxels_of_the_mask() -> None:
    coded = np.ones((2, 2, 2), dtype=np.bool_)
    weights, count = prediction_weights(coded)
    # the far corner has all three planes: 2 a + 2 b + 2 c - ab - ac - bc, over 3
    assert weights[1, 1, 1].tolist() == [2, 2, 2, -1, -1, -1]
    assert count[1, 1, 1] == 3
    assert weights[0, 0, 0].tolist() == [0] * 6  # no neighbours: predicted 0
    assert count[0, 0, 0] == 1
    coded[1, 1, 0] = False  # a, the X neighbour of [1, 1, 1]
    weights, count = prediction_weights(coded)
    assert weights[1, 1, 1].tolist() == [0, 1, 1, 0, 0, -1]  # only the Y-Z plane is left
    assert count[1, 1, 1] == 1


def test_residuals_round_trip_on_any_mask_and_values() -> None:
    rng = np.random.default_rng(7)
    for _ in range(40):
        shape = tuple(int(n) for n in rng.integers(1, 7, 3))
        coded = rng.random(shape) < 0.8
        values = rng.integers(0, 65536, shape).astype(np.uint16)
        values[~coded] = UNREACHABLE  # and some coded voxels are unreachable too
        stored = predict_residuals(values, coded)
        assert (stored[~coded] == 0).all()
        np.testing.assert_array_equal(unpredict_residuals(stored, coded), values)
    many = np.stack([smooth_volume((4, 5, 6), n) for n in range(3)])
    coded = np.ones((4, 5, 6), dtype=np.bool_)
    stored = np.stack([predict_residuals(v, coded) for v in many])
    np.testing.assert_array_equal(unpredict_residuals(stored, coded), many)


def test_residual_streams_pack_four_symbols_a_byte_and_escape_the_rest() -> None:
    stored = np.array([0, 1, 2, 3, 2, 1, 0, 400, 65535], dtype=np.uint16)
    stream = pack_residuals(stored)
    # symbols 0 1 2 3 | 2 1 0 3 | 3, from the lowest bits up; then the escapes, high byte first
    assert stream == bytes([0b11_10_01_00, 0b11_00_01_10, 0b00_00_00_11, 0, 3, 1, 144, 255, 255])
    np.testing.assert_array_equal(unpack_residuals(stream, len(stored)), stored)
    # trailing bytes (an image's padding) are ignored; a short stream is named
    np.testing.assert_array_equal(unpack_residuals(stream + bytes(7), len(stored)), stored)
    with pytest.raises(ValueError, match="escapes"):
        unpack_residuals(stream[:-1], len(stored))
    with pytest.raises(ValueError, match="fewer than 9 voxels"):
        unpack_residuals(stream[:2], len(stored))
    assert pack_residuals(np.zeros(0, dtype=np.uint16)) == b""


def test_a_field_image_holds_its_stream_row_by_row() -> None:
    shape = (5, 3, 4)
    volume = smooth_volume(shape, 5)
    coded = volume != UNREACHABLE
    atlases = encode_atlases({"s": volume}, voxel_size=0.1, coded=coded)
    data = atlases.layout["fields"]["s"]["data"]
    assert atlases.layout["stream_width"] == 1024
    with Image.open(io.BytesIO(atlases.images[data["image"]])) as image:
        pixels = np.asarray(image)
    assert pixels.shape == (1, 1024)
    stream = pixels.reshape(-1)[: data["bytes"]].tobytes()
    assert stream == pack_residuals(predict_residuals(volume, coded)[coded])
    assert not pixels.reshape(-1)[data["bytes"] :].any()  # padded with zeros


def test_a_distance_outside_the_mask_is_refused() -> None:
    values = np.zeros((2, 2, 2), dtype=np.uint16)
    coded = np.ones((2, 2, 2), dtype=np.bool_)
    coded[0, 0, 0] = False
    with pytest.raises(ValueError, match="outside the mask"):
        predict_residuals(values, coded)
    with pytest.raises(ValueError, match="shape"):
        predict_residuals(values, coded[:1])


@pytest.mark.parametrize("channels", [1, 3])
def test_unfiltered_png_decodes_to_its_pixels(channels: int) -> None:
    rng = np.random.default_rng(channels)
    shape = (9, 13) if channels == 1 else (9, 13, 3)
    pixels = rng.integers(0, 256, shape).astype(np.uint8)
    png = unfiltered_png_bytes(pixels)
    assert _chunk_types(png) == [b"IHDR", b"IDAT", b"IEND"]
    with Image.open(io.BytesIO(png)) as image:
        np.testing.assert_array_equal(np.asarray(image), pixels)
    idat = png[8 + 25 + 8 : -12 - 4]
    rows = np.frombuffer(zlib.decompress(idat), dtype=np.uint8).reshape(9, -1)
    assert (rows[:, 0] == 0).all()  # filter type None on every row


@pytest.mark.parametrize(("channels", "encoding"), [(1, ENCODING), (1, X_DELTA), (3, X_DELTA)])
def test_round_trip_is_bit_exact(channels: int, encoding: str) -> None:
    shape = (7, 5, 9)
    fields = {f"sensor_{n}": smooth_volume(shape, n) for n in range(4)}
    fields["outside"] = smooth_volume(shape, 99)
    atlases = encode_atlases(
        fields,
        voxel_size=0.1,
        origin=(1.0, 2.0, 3.0),
        positions={"sensor_0": (1.25, 2.25, 3.35)},
        channels=channels,
        encoding=encoding,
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
    assert layout["encoding"] == encoding
    if encoding == ENCODING:  # one image per field and the mask
        assert sorted(atlases.images) == sorted(
            [*(f"distances-{k}.png" for k in fields), MASK_FILE]
        )
        assert "mask" in layout
    else:
        assert len(atlases.images) == -(-2 * len(fields) // channels)
        assert "mask" not in layout


def test_the_mask_is_one_shared_image() -> None:
    shape = (4, 3, 5)
    coded = np.ones(shape, dtype=np.bool_)
    coded[:, :, 2] = False
    fields = {}
    for n in range(2):
        volume = smooth_volume(shape, n)
        volume[~coded] = UNREACHABLE
        fields[f"s{n}"] = volume
    together = encode_atlases(fields, voxel_size=0.1, coded=coded)
    apart = [
        encode_atlases({k: v}, voxel_size=0.1, coded=coded, prefix=k) for k, v in fields.items()
    ]
    assert together.layout["mask"] == {"image": MASK_FILE, "channel": 0}
    assert all(a.images[MASK_FILE] == together.images[MASK_FILE] for a in apart)
    with Image.open(io.BytesIO(together.images[MASK_FILE])) as image:
        mask = np.asarray(image)
    assert set(np.unique(mask).tolist()) == {0, 255}
    assert (mask == 0).sum() == (~coded).sum()
    decoded = decode_atlases(together.layout, together.images)
    for k, v in fields.items():
        np.testing.assert_array_equal(decoded[k], v)


@pytest.mark.parametrize(("channels", "encoding"), [(1, ENCODING), (1, X_DELTA), (3, X_DELTA)])
def test_images_have_no_alpha_and_no_colour_chunks(channels: int, encoding: str) -> None:
    fields = {"a": smooth_volume((4, 3, 5), 1), "b": smooth_volume((4, 3, 5), 2)}
    atlases = encode_atlases(fields, voxel_size=0.1, channels=channels, encoding=encoding)
    for name, png in atlases.images.items():
        with Image.open(io.BytesIO(png)) as image:
            assert image.mode == ("L" if channels == 1 or name == MASK_FILE else "RGB")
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
    atlases = encode_atlases({"s": volume}, voxel_size=0.1, encoding=X_DELTA)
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
    atlases = encode_atlases({"s": encoded}, voxel_size=0.1, coded=~blocked)
    np.testing.assert_array_equal(decode_atlas(atlases.layout, atlases.images, "s"), encoded)
    assert (encoded[blocked] == UNREACHABLE).all()
    size = sum(len(p) for p in atlases.images.values())
    assert size < 0.34 * blocked.size  # the paper's bytes per voxel per sensor
    old = encode_atlases({"s": encoded}, voxel_size=0.1, encoding=X_DELTA)
    old_size = sum(len(p) for p in old.images.values())
    np.testing.assert_array_equal(decode_atlas(old.layout, old.images, "s"), encoded)
    assert size < 0.9 * old_size  # the prediction leaves less than X differences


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
    with pytest.raises(ValueError, match="x-delta-u16 only"):
        encode_atlases({"a": np.zeros((2, 2, 2), np.uint16)}, voxel_size=0.1, channels=3)
    with pytest.raises(ValueError, match="unknown encoding"):
        encode_atlases({"a": np.zeros((2, 2, 2), np.uint16)}, voxel_size=0.1, encoding="png")
