"""The integration's interpolation core: distance sampling, IDW, room statistics."""

from __future__ import annotations

import math

import numpy as np
import pytest
from numpy.typing import NDArray

from custom_components.roomcanvas.distance_fields import (
    UNREACHABLE,
    DistanceAtlasError,
    DistanceField,
    DistanceFields,
    GridGeometry,
)
from custom_components.roomcanvas.interpolation import (
    Interpolator,
    SourceValues,
    idw,
    idw_many,
    sensor_mean,
    statistics,
)

H = 0.1
ORIGIN = (1.0, 0.0, -2.0)
SHAPE = (6, 5, 8)  # (nz, ny, nx)


def centres() -> NDArray[np.float64]:
    """Voxel centres (nz, ny, nx, 3) x, y, z in metres."""
    k, j, i = np.meshgrid(*(np.arange(n) for n in SHAPE), indexing="ij")
    out: NDArray[np.float64] = np.stack([i, j, k], axis=-1) * H + np.array(ORIGIN) + H / 2
    return out


def straight_field(position: tuple[float, float, float]) -> NDArray[np.uint16]:
    """Millimetre straight-line distances from a point, as the atlases store them."""
    d = np.linalg.norm(centres() - np.array(position), axis=-1)
    out: NDArray[np.uint16] = np.rint(d * 1000).astype(np.uint16)
    return out


def make_fields(
    sensors: dict[str, tuple[float, float, float]], outside: NDArray[np.uint16] | None = None
) -> DistanceFields:
    geometry = GridGeometry(ORIGIN, H, (SHAPE[2], SHAPE[1], SHAPE[0]))
    fields = {s: DistanceField(s, straight_field(p), p) for s, p in sensors.items()}
    if outside is not None:
        fields["outside"] = DistanceField("outside", outside, None)
    return DistanceFields(geometry, 0.001, fields)


SENSORS = {"a": (1.23, 0.21, -1.87), "b": (1.61, 0.38, -1.62)}


def brute_idw(distances: list[float], values: list[float | None], power: float) -> float | None:
    """IDW written out plainly, for comparison."""
    num = den = 0.0
    for d, v in zip(distances, values, strict=True):
        if v is None or math.isnan(v) or math.isinf(d):
            continue
        if d == 0.0:
            return v
        num += v / d**power
        den += 1 / d**power
    return num / den if den else None


def test_idw_matches_the_formula_and_skips_missing_and_unreachable() -> None:
    distances = [0.5, 1.5, math.inf, 2.0]
    values = [20.0, 24.0, 30.0, None]
    for power in (1.0, 2.0, 3.5):
        assert idw(distances, values, power) == pytest.approx(brute_idw(distances, values, power))
    assert idw([0.5, 1.0], [None, None]) is None
    assert idw([math.inf, math.inf], [1.0, 2.0]) is None
    assert idw([0.0, 1.0], [21.5, 30.0]) == 21.5
    assert idw([0.0, 0.0, 1.0], [21.0, 22.0, 30.0]) == 21.5
    many = idw_many(np.array([[1.0, 2.0], [math.inf, math.inf]]), np.array([10.0, 20.0]))
    assert many[0] == pytest.approx((10 + 20 / 4) / (1 + 1 / 4))
    assert math.isnan(many[1])
    with pytest.raises(ValueError, match="power"):
        idw([1.0], [1.0], power=0)


def test_sampling_is_exact_at_voxel_centres_and_at_the_sensor() -> None:
    fields = make_fields(SENSORS)
    points = centres().reshape(-1, 3)
    sampled = fields.sample("a", points)
    np.testing.assert_allclose(sampled, straight_field(SENSORS["a"]).reshape(-1) / 1000, atol=1e-9)
    # between voxel centres a straight-line field is sampled as the straight line
    rng = np.random.default_rng(3)
    inside = rng.uniform(
        np.array(ORIGIN) + H / 2, np.array(ORIGIN) + H * (np.array(SHAPE[::-1]) - 0.5), (50, 3)
    )
    np.testing.assert_allclose(
        fields.sample("b", inside), np.linalg.norm(inside - SENSORS["b"], axis=1), atol=1e-3
    )
    assert fields.sample("a", [SENSORS["a"]])[0] == 0.0
    # outside the grid: unreachable
    assert np.isinf(fields.sample("a", [(0.0, 0.0, 0.0)])).all()


def test_sampling_leaves_out_unreachable_and_far_side_corners() -> None:
    # a field without a point source (like the outside field): plain trilinear interpolation
    values = np.full(SHAPE, 1000, dtype=np.uint16)
    values[:, :, 4:] = 2000
    values[:, :, 3] = UNREACHABLE  # a wall at x index 3
    geometry = GridGeometry(ORIGIN, H, (SHAPE[2], SHAPE[1], SHAPE[0]))
    fields = DistanceFields(geometry, 0.001, {"o": DistanceField("o", values, None)})
    x2 = ORIGIN[0] + 2.5 * H  # centre of x index 2
    y, z = ORIGIN[1] + 2.5 * H, ORIGIN[2] + 2.5 * H
    # between x index 2 and the wall: only the reachable side counts
    assert fields.sample("o", [(x2 + 0.04, y, z)])[0] == pytest.approx(1.0)
    # a one-voxel wall: the corner across it differs by more than the gap, so it is left out
    values2 = values.copy()
    values2[:, :, 3] = 5000
    fields2 = DistanceFields(geometry, 0.001, {"o": DistanceField("o", values2, None)})
    assert fields2.sample("o", [(x2 + 0.03, y, z)])[0] == pytest.approx(1.0)
    # consistent neighbours are interpolated
    values3 = np.tile(np.arange(SHAPE[2], dtype=np.uint16) * 100 + 500, (SHAPE[0], SHAPE[1], 1))
    fields3 = DistanceFields(geometry, 0.001, {"o": DistanceField("o", values3, None)})
    assert fields3.sample("o", [(x2 + 0.025, y, z)])[0] == pytest.approx(0.725)
    # all eight corners unreachable: unreachable
    values4 = np.full(SHAPE, UNREACHABLE, dtype=np.uint16)
    fields4 = DistanceFields(geometry, 0.001, {"o": DistanceField("o", values4, None)})
    assert np.isinf(fields4.sample("o", [(x2, y, z)])[0])


# distances are stored in millimetres: interpolated values match the formula to 0.01 K


def test_interpolator_is_exact_at_a_sensor_and_skips_missing_values() -> None:
    interpolator = Interpolator(make_fields(SENSORS))
    values = SourceValues({"a": 21.0, "b": 25.0})
    assert interpolator.value_at(SENSORS["a"], values) == 21.0
    assert interpolator.value_at(SENSORS["b"], values) == 25.0
    p = (1.4, 0.3, -1.7)
    da, db = math.dist(p, SENSORS["a"]), math.dist(p, SENSORS["b"])
    expected = brute_idw([da, db], [21.0, 25.0], 2.0)
    assert interpolator.value_at(p, values) == pytest.approx(expected, abs=0.01)
    # a sensor without a value is ignored
    assert interpolator.value_at(p, SourceValues({"a": None, "b": 25.0})) == pytest.approx(25.0)
    assert interpolator.value_at(p, SourceValues({"b": 25.0})) == pytest.approx(25.0)
    # nothing to interpolate from: None
    assert interpolator.value_at(p, SourceValues({})) is None
    # power is configurable
    cubic = Interpolator(make_fields(SENSORS), power=3.0)
    assert cubic.value_at(p, values) == pytest.approx(
        brute_idw([da, db], [21.0, 25.0], 3.0), abs=0.01
    )


def test_outdoor_value_enters_through_the_outside_field() -> None:
    # the outside field: distance to the grid's x = max face (a window wall)
    x_max = ORIGIN[0] + SHAPE[2] * H
    outside = np.rint((x_max - centres()[..., 0]) * 1000).astype(np.uint16)
    interpolator = Interpolator(make_fields(SENSORS, outside))
    assert interpolator.source_ids == ["a", "b", "outside"]
    p = (1.55, 0.25, -1.75)
    d_out = x_max - p[0]
    only_outdoor = SourceValues({"a": None, "b": None}, outdoor=5.0)
    assert interpolator.value_at(p, only_outdoor) == pytest.approx(5.0)
    both = SourceValues({"a": 21.0, "b": 25.0}, outdoor=5.0)
    # p is a voxel centre: the fields hold its distances rounded to millimetres
    da, db = (round(math.dist(p, SENSORS[s]) * 1000) / 1000 for s in ("a", "b"))
    expected = brute_idw([da, db, d_out], [21.0, 25.0, 5.0], 2.0)
    assert interpolator.value_at(p, both) == pytest.approx(expected, abs=1e-9)
    # without an outdoor value the outside field is ignored
    indoor = brute_idw([da, db], [21.0, 25.0], 2.0)
    assert interpolator.value_at(p, SourceValues({"a": 21.0, "b": 25.0})) == pytest.approx(
        indoor, abs=1e-9
    )


def test_no_source_reaches_a_closed_room() -> None:
    fields = make_fields(SENSORS)
    closed = np.zeros(SHAPE, dtype=np.bool_)
    closed[1:3, 1:3, 5:7] = True
    for field in fields.fields.values():
        field.values[closed] = UNREACHABLE
    interpolator = Interpolator(fields)
    values = SourceValues({"a": 21.0, "b": 25.0})
    point = centres()[1, 1, 5]
    assert interpolator.value_at(tuple(point), values) is None
    room = interpolator.room(closed)
    stats = room.statistics(values)
    assert stats.mean is None
    assert stats.covered_fraction == 0.0


def test_room_statistics_against_brute_force() -> None:
    interpolator = Interpolator(make_fields(SENSORS))
    mask = np.zeros(SHAPE, dtype=np.bool_)
    mask[:, :, :5] = True
    values = SourceValues({"a": 20.0, "b": 26.0})
    room = interpolator.room(mask)
    stats = room.statistics(values, above=23.0, below=21.0)
    brute = []
    for point in centres()[mask]:
        d = [math.dist(point, SENSORS["a"]), math.dist(point, SENSORS["b"])]
        # the fields hold millimetres: compare with the same quantisation
        d = [round(x * 1000) / 1000 for x in d]
        brute.append(brute_idw(d, [20.0, 26.0], 2.0))
    samples = np.array(brute, dtype=np.float64)
    assert stats.mean == pytest.approx(samples.mean(), abs=1e-9)
    assert stats.minimum == pytest.approx(samples.min(), abs=1e-9)
    assert stats.maximum == pytest.approx(samples.max(), abs=1e-9)
    assert stats.fraction_above == pytest.approx(np.mean(samples > 23.0))
    assert stats.fraction_below == pytest.approx(np.mean(samples < 21.0))
    assert stats.covered_fraction == 1.0
    # after one sensor changes, the precomputed weights give the new statistics
    changed = room.statistics(SourceValues({"a": 22.0, "b": 26.0}))
    assert changed.mean is not None
    assert stats.mean is not None
    assert changed.mean > stats.mean
    # subsampled rooms keep evenly spread voxels and nearly the same mean
    small = interpolator.room(mask, max_samples=40)
    assert small.index.size == 40
    sub = small.statistics(values)
    assert sub.mean == pytest.approx(stats.mean, abs=0.2)


def test_statistics_and_sensor_mean() -> None:
    s = statistics(np.array([1.0, 2.0, math.nan, 4.0]), above=1.5)
    assert s.mean == pytest.approx(7 / 3)
    assert (s.minimum, s.maximum) == (1.0, 4.0)
    assert s.fraction_above == pytest.approx(2 / 3)
    assert s.fraction_below is None
    assert s.covered_fraction == 0.75
    assert sensor_mean([21.0, None, 23.0, math.nan]) == 22.0
    assert sensor_mean([None]) is None


def test_bundle_atlases_decode_like_the_preprocessor_wrote_them() -> None:
    from roomcanvas_preprocess.atlas import ENCODING, X_DELTA, encode_atlases

    volumes = {s: straight_field(p) for s, p in SENSORS.items()}
    volumes["a"][0, 0, :3] = UNREACHABLE
    for channels, encoding in ((1, ENCODING), (1, X_DELTA), (3, X_DELTA)):
        atlases = encode_atlases(
            volumes,
            voxel_size=H,
            origin=ORIGIN,
            positions=SENSORS,
            channels=channels,
            encoding=encoding,
        )
        fields = DistanceFields.from_description(atlases.layout, atlases.images.__getitem__)
        assert fields.geometry.shape == SHAPE
        for s, volume in volumes.items():
            np.testing.assert_array_equal(fields.fields[s].values, volume)
            assert fields.fields[s].position == SENSORS[s]
    broken = dict(atlases.layout, version=2)
    with pytest.raises(DistanceAtlasError):
        DistanceFields.from_description(broken, atlases.images.__getitem__)


def test_interpolator_rejects_unknown_sensors() -> None:
    with pytest.raises(KeyError):
        Interpolator(make_fields(SENSORS), sensor_ids=["a", "nope"])


def test_bundle_descriptions_that_do_not_fit_are_rejected() -> None:
    import io

    from PIL import Image

    from roomcanvas_preprocess.atlas import encode_atlases

    atlases = encode_atlases({"a": straight_field(SENSORS["a"])}, voxel_size=H, origin=ORIGIN)
    read = atlases.images.__getitem__
    layout = atlases.layout
    with pytest.raises(DistanceAtlasError, match="encoding"):
        DistanceFields.from_description(dict(layout, encoding="raw"), read)
    bad_tiles = dict(layout, tiles=dict(layout["tiles"], tile_width=3))
    with pytest.raises(DistanceAtlasError, match="tile layout"):
        DistanceFields.from_description(bad_tiles, read)
    for columns in ("2", 2.5, True):
        text_tiles = dict(layout, tiles=dict(layout["tiles"], columns=columns))
        with pytest.raises(DistanceAtlasError, match=r"tiles\.columns must be a whole number"):
            DistanceFields.from_description(text_tiles, read)
    small = io.BytesIO()
    Image.new("L", (2, 2)).save(small, format="PNG")
    with pytest.raises(DistanceAtlasError, match=r"2 × 2 pixels, not the 1024 × 1 of the stream"):
        DistanceFields.from_description(layout, lambda name: small.getvalue())
    with pytest.raises(DistanceAtlasError, match=r"2 × 2 pixels, not the .* of the tile layout"):
        DistanceFields.from_description(
            layout, lambda name: small.getvalue() if name == layout["mask"]["image"] else read(name)
        )
    rgba = io.BytesIO()
    Image.new("RGBA", (64, 64)).save(rgba, format="PNG")
    with pytest.raises(DistanceAtlasError, match="greyscale or RGB"):
        DistanceFields.from_description(layout, lambda name: rgba.getvalue())


def test_grid_geometry_centres_and_voxel_coordinates() -> None:
    geometry = GridGeometry(ORIGIN, H, (SHAPE[2], SHAPE[1], SHAPE[0]))
    index = np.array([0, 1, SHAPE[2], SHAPE[2] * SHAPE[1]])
    expected = centres().reshape(-1, 3)[index]
    np.testing.assert_allclose(geometry.centres(index), expected)
    np.testing.assert_allclose(
        geometry.voxel_coordinates(expected),
        [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]],
        atol=1e-12,
    )
