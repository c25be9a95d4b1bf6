"""The shared test vectors: current, and reproduced by the integration's interpolation core."""

from __future__ import annotations

import base64
import io
import json
import math
from typing import Any

import numpy as np
import pytest
from PIL import Image

from custom_components.roomcanvas.distance_fields import DistanceFields
from custom_components.roomcanvas.interpolation import Interpolator, SourceValues

from .vector_files import VECTORS, assert_current, first_difference, load_generator


def vectors() -> dict[str, Any]:
    content: dict[str, Any] = json.loads((VECTORS / "distance_atlas.json").read_text())
    return content


def pixels_of(images: dict[str, str]) -> dict[str, list[int]]:
    """Decoded pixels of base64 PNGs (so that a different zlib build cannot fail the test)."""
    out = {}
    for name, data in images.items():
        with Image.open(io.BytesIO(base64.b64decode(data))) as image:
            out[name] = [image.mode, *image.size, *np.asarray(image).reshape(-1).tolist()]
    return out


def test_vectors_are_current() -> None:
    generator = load_generator()
    fresh = json.loads(generator.render(generator.build()))
    stored = vectors()
    assert pixels_of(fresh.pop("images")) == pixels_of(stored.pop("images"))
    fresh_earlier, stored_earlier = fresh.pop("x_delta"), stored.pop("x_delta")
    assert pixels_of(fresh_earlier.pop("images")) == pixels_of(stored_earlier.pop("images"))
    assert_current(fresh_earlier, stored_earlier)
    assert_current(fresh, stored)


def test_currency_check_ignores_rounding_only() -> None:
    stored = vectors()
    fresh = json.loads(json.dumps(stored))
    value = fresh["cases"][1]["expected"][10]
    fresh["cases"][1]["expected"][10] = math.nextafter(value, math.inf)
    assert first_difference(fresh, stored) is None
    fresh["cases"][1]["expected"][10] = value + 1e-6
    assert first_difference(fresh, stored) == (
        f"/cases/1/expected/10: {value + 1e-6!r} != {value!r}"
    )
    fresh["cases"][1]["expected"][10] = None
    assert first_difference(fresh, stored) == f"/cases/1/expected/10: None != {value!r}"
    fresh["cases"][1]["expected"][10] = value
    fresh["cases"][1]["power"] = True
    assert first_difference(fresh, stored) is not None
    del fresh["cases"][1]["power"]
    assert first_difference(fresh, stored) is not None


def fields_from_vectors(content: dict[str, Any]) -> DistanceFields:
    images = {name: base64.b64decode(data) for name, data in content["images"].items()}
    return DistanceFields.from_description(content["distances"], images.__getitem__)


@pytest.mark.parametrize("encoding", ["lorenzo-mean-2bit", "x-delta-u16"])
def test_decoding_reproduces_every_voxel(encoding: str) -> None:
    content = vectors()
    atlas = content if encoding == "lorenzo-mean-2bit" else content["x_delta"]
    assert atlas["distances"]["encoding"] == encoding
    fields = fields_from_vectors(atlas)
    assert set(fields.fields) == set(content["decoded"])
    for field_id, flat in content["decoded"].items():
        assert fields.fields[field_id].values.reshape(-1).tolist() == flat
    # the vectors hold a voxel of the mask that no path reaches (the sealed closet's air)
    if encoding == "lorenzo-mean-2bit":
        mask = fields_mask(atlas)
        unreachable = np.array(content["decoded"]["outside"]) == 65535
        assert (mask & unreachable).any()
        assert (~mask & unreachable).any()


def fields_mask(atlas: dict[str, Any]) -> np.ndarray[Any, np.dtype[np.bool_]]:
    """The mask of a vectors' atlas as a flat [z, y, x] array."""
    description = atlas["distances"]
    nx, ny, nz = description["grid"]["dims"]
    tiles = description["tiles"]
    data = base64.b64decode(atlas["images"][description["mask"]["image"]])
    with Image.open(io.BytesIO(data)) as image:
        pixels = np.asarray(image)
    rows, columns = tiles["rows"], tiles["columns"]
    volume = pixels.reshape(rows, ny, columns, nx).transpose(0, 2, 1, 3).reshape(-1, ny, nx)
    flat: np.ndarray[Any, np.dtype[np.bool_]] = volume[:nz].reshape(-1) != 0
    return flat


def test_sampling_and_idw_reproduce_the_vectors() -> None:
    content = vectors()
    fields = fields_from_vectors(content)
    points = np.array(content["points"])
    for field_id, expected in content["sampled_distances"].items():
        got = fields.sample(field_id, points)
        for g, e in zip(got, expected, strict=True):
            assert (e is None and math.isinf(g)) or g == pytest.approx(e, abs=1e-9)
    for case in content["cases"]:
        interpolator = Interpolator(fields, power=case["power"])
        assert interpolator.source_ids == content["source_order"]
        got = interpolator.values_at(points, SourceValues(case["sensors"], case["outdoor"]))
        for g, e in zip(got, case["expected"], strict=True):
            assert (e is None and math.isnan(g)) or g == pytest.approx(e, abs=1e-9), case["name"]
    # the vectors cover the edge cases they are meant to pin
    first = content["cases"][0]["expected"]
    assert None in first
    assert first[12] == 21.5  # at the living room's sensor
    assert all(v is None for v in content["cases"][-1]["expected"])


def test_room_statistics_reproduce_the_vectors() -> None:
    content = vectors()
    room = content["room"]
    fields = fields_from_vectors(content)
    mask = np.array(room["mask"], dtype=np.bool_).reshape(fields.geometry.shape)
    weights = Interpolator(fields, power=room["power"]).room(mask)
    assert weights.index.tolist() == room["sampled_voxels"]
    stats = weights.statistics(
        SourceValues(room["sensors"], room["outdoor"]), above=room["above"], below=room["below"]
    )
    for key, expected in room["expected"].items():
        assert getattr(stats, key) == pytest.approx(expected, abs=1e-12), key
