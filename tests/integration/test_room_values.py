"""Room values: interpolated over each room's air, or the plain mean of its sensors."""

from __future__ import annotations

import math

import numpy as np
import pytest

from custom_components.roomcanvas.boundary import OTHER_ROOM_GAIN
from custom_components.roomcanvas.bundle import load_bundle, load_checked
from custom_components.roomcanvas.distance_fields import DistanceField, DistanceFields, GridGeometry
from custom_components.roomcanvas.room_values import RoomAggregator, points_in_polygon, room_mask

from .conftest import EXAMPLE_BUNDLE

# Two rooms side by side in plan: west (x 0-2) and east (x 2-4), y 0-2, one level 0-2 m high.
DOCUMENT = {
    "levels": [{"id": "l", "elevation": 0.0, "height": 2.0}],
    "rooms": [
        {"id": "west", "level": "l", "outdoor": False, "polygon": [[0, 0], [2, 0], [2, 2], [0, 2]]},
        {"id": "east", "level": "l", "outdoor": False, "polygon": [[2, 0], [4, 0], [4, 2], [2, 2]]},
        {"id": "yard", "level": "l", "outdoor": True, "polygon": [[4, 0], [6, 0], [6, 2], [4, 2]]},
    ],
    "sensors": [
        {"sensor": "w", "room": "west", "position": [1.0, 1.0, -1.0]},
        {"sensor": "e", "room": "east", "position": [3.0, 1.0, -1.0]},
    ],
}
GEOMETRY = GridGeometry(origin=(0.0, 0.0, -2.0), voxel_size=0.25, dims=(16, 8, 8))


def straight_field(position: tuple[float, float, float]) -> np.ndarray:
    """Straight-line distances in millimetres to a point (no walls), [z, y, x]."""
    index = np.arange(int(np.prod(GEOMETRY.shape)))
    centres = GEOMETRY.centres(index)
    metres = np.linalg.norm(centres - np.asarray(position), axis=1)
    return np.round(metres * 1000).astype(np.uint16).reshape(GEOMETRY.shape)


def fields() -> DistanceFields:
    outside = np.full(GEOMETRY.shape, 3000, dtype=np.uint16)  # 3 m to the nearest window
    return DistanceFields(
        GEOMETRY,
        0.001,
        {
            "w": DistanceField("w", straight_field((1.0, 1.0, -1.0)), (1.0, 1.0, -1.0)),
            "e": DistanceField("e", straight_field((3.0, 1.0, -1.0)), (3.0, 1.0, -1.0)),
            "outside": DistanceField("outside", outside, None),
        },
    )


def test_points_in_polygon_handles_concave_outlines() -> None:
    l_shape = [[0, 0], [3, 0], [3, 1], [1, 1], [1, 3], [0, 3]]
    x = np.array([0.5, 2.0, 2.0, 0.5, 5.0])
    y = np.array([0.5, 0.5, 2.0, 2.5, 0.5])
    assert points_in_polygon(x, y, l_shape).tolist() == [True, True, False, True, False]


def test_room_masks_tile_the_grid_by_room() -> None:
    west = room_mask(GEOMETRY, DOCUMENT["rooms"][0], DOCUMENT["levels"][0])
    east = room_mask(GEOMETRY, DOCUMENT["rooms"][1], DOCUMENT["levels"][0])
    assert west.shape == GEOMETRY.shape
    assert not (west & east).any()
    # 2 m × 2 m × 2 m at 0.25 m voxels: 8 × 8 × 8 voxels each.
    assert west.sum() == east.sum() == 512


def test_interpolated_room_means_match_the_field_mean() -> None:
    aggregator = RoomAggregator(DOCUMENT, fields(), power=2.0)
    sensors = {"w": 18.0, "e": 24.0}
    result = aggregator.compute(sensors, outdoor=2.0)
    for room_id, gains in (("west", [1.0, 0.5, 0.0]), ("east", [0.5, 1.0, 0.0])):
        weights = aggregator.weights[room_id]
        # Indoor rooms leave the outdoor value out; the other room's sensor weighs half.
        vector = np.array([18.0, 24.0, math.nan])
        expected = float(np.nanmean(weights.values(vector, np.array(gains))))
        assert result[room_id].value == pytest.approx(expected, rel=1e-9)
        assert result[room_id].interpolated
    assert result["west"].value < result["east"].value
    assert result["west"].sensor_mean == 18.0
    # The yard (outdoor, outside the grid here) takes the outdoor value.
    assert result["yard"].value == 2.0
    # A sensor without a value drops out; the cached coefficients follow the new set.
    fewer = aggregator.compute({"w": None, "e": 24.0}, outdoor=2.0)
    vector = np.array([math.nan, 24.0, math.nan])
    expected = float(np.nanmean(aggregator.weights["west"].values(vector)))
    assert fewer["west"].value == pytest.approx(expected, rel=1e-9)
    assert fewer["west"].sensor_mean is None


def test_a_sensor_of_another_room_weighs_half() -> None:
    aggregator = RoomAggregator(DOCUMENT, fields())
    sensors = {"w": 18.0, "e": 24.0}
    west, east = DOCUMENT["rooms"][0], DOCUMENT["rooms"][1]
    assert aggregator.gain(west, "w") == aggregator.gain(east, "e") == 1.0
    assert aggregator.gain(west, "e") == aggregator.gain(east, "w") == OTHER_ROOM_GAIN == 0.5
    # Off every room (walls, slabs) both weigh in full.
    assert aggregator.gain(None, "w") == aggregator.gain(None, "e") == 1.0
    # Each room leans further towards its own sensor than with every sensor at full weight.
    halved = aggregator.compute(sensors, outdoor=2.0)
    vector = np.array([18.0, 24.0, math.nan])
    equal = {
        room_id: float(np.nanmean(aggregator.weights[room_id].values(vector)))
        for room_id in ("west", "east")
    }
    west_value, east_value = halved["west"].value, halved["east"].value
    assert west_value is not None and east_value is not None
    assert west_value < equal["west"] - 0.1
    assert east_value > equal["east"] + 0.1
    # The field the card draws follows the same rule, voxel by voxel.
    west_voxels = aggregator.weights["west"].index
    field = aggregator.field_values(west_voxels, sensors, 2.0, halved)
    expected = aggregator.weights["west"].values(
        np.array([18.0, 24.0, math.nan]), np.array([1.0, 0.5, 0.0])
    )
    assert np.allclose(field, expected, rtol=1e-9)
    # By the paper's rule every sensor weighs in full everywhere.
    paper = RoomAggregator(DOCUMENT, fields(), rule="outdoor")
    assert paper.gain(west, "e") == paper.gain(east, "w") == 1.0


def test_indoor_rooms_leave_outdoor_sensors_out() -> None:
    document = {
        **DOCUMENT,
        "sensors": [
            *DOCUMENT["sensors"],
            {"sensor": "y", "room": "yard", "outdoor": True, "position": [3.5, 1.0, -1.0]},
        ],
    }
    with_yard = fields()
    with_yard.fields["y"] = DistanceField("y", straight_field((3.5, 1.0, -1.0)), (3.5, 1.0, -1.0))
    aggregator = RoomAggregator(document, with_yard)
    cold_yard = aggregator.compute({"w": 18.0, "e": 24.0, "y": -5.0}, outdoor=-5.0)
    without = RoomAggregator(DOCUMENT, fields()).compute({"w": 18.0, "e": 24.0}, outdoor=-5.0)
    for room_id in ("west", "east"):
        assert cold_yard[room_id].value == pytest.approx(without[room_id].value, rel=1e-9)


def test_share_above_a_threshold() -> None:
    aggregator = RoomAggregator(DOCUMENT, fields())
    share = aggregator.share_above("west", 20.0, {"w": 18.0, "e": 24.0}, 2.0)
    values = aggregator.weights["west"].values(
        np.array([18.0, 24.0, math.nan]), np.array([1.0, OTHER_ROOM_GAIN, 0.0])
    )
    assert share == pytest.approx(float((values > 20.0).mean()))
    assert RoomAggregator(DOCUMENT).share_above("west", 20.0, {}, None) is None


def test_without_fields_rooms_take_their_sensors_mean() -> None:
    document = load_bundle(EXAMPLE_BUNDLE).document
    aggregator = RoomAggregator(document)
    sensors = {s["sensor"]: 20.0 + i for i, s in enumerate(document["sensors"])}
    result = aggregator.compute(sensors, outdoor=3.0)
    living = [sensors[s["sensor"]] for s in document["sensors"] if s.get("room") == "living"]
    assert result["living"].value == pytest.approx(sum(living) / len(living))
    assert not result["living"].interpolated
    # Nothing known: unavailable, not 0.
    empty = aggregator.compute({}, outdoor=None)
    assert all(value.value is None for value in empty.values())
    # An outdoor room without a sensor value takes the outdoor value.
    yard = RoomAggregator(DOCUMENT).compute({}, outdoor=4.5)
    assert yard["yard"].value == 4.5
    assert yard["west"].value is None


@pytest.fixture(scope="module")
def example_aggregators() -> dict[str, RoomAggregator]:
    from custom_components.roomcanvas import build_aggregators

    bundle, fields = load_checked(EXAMPLE_BUNDLE)
    return {
        rule: build_aggregators(bundle, fields, 2.0, rule)["temperature"]
        for rule in ("boundary", "outdoor")
    }


EXAMPLE_SENSORS = {
    "hall": 20.5,
    "living": 21.0,
    "dining": 22.0,
    "kitchen": 20.0,
    "bathroom": 23.0,
    "wc": 19.5,
    "bedroom": 19.0,
    "guest-room": 18.5,
    "balcony": 4.0,
}


@pytest.mark.parametrize("rule", ["boundary", "outdoor"])
@pytest.mark.parametrize("quantity", ["temperature", "humidity"])
@pytest.mark.parametrize("kitchen_open", [False, True])
def test_room_values_are_the_mean_of_the_field_the_card_draws(
    example_aggregators: dict[str, RoomAggregator], rule: str, quantity: str, kitchen_open: bool
) -> None:
    aggregator = example_aggregators[rule]
    open_states = {"kitchen-window": kitchen_open}
    rooms = aggregator.compute(EXAMPLE_SENSORS, 4.0, quantity=quantity, open_states=open_states)
    for room in aggregator.rooms:
        weights = aggregator.weights[room["id"]]
        field = aggregator.field_values(weights.index, EXAMPLE_SENSORS, 4.0, rooms)
        assert rooms[room["id"]].value == pytest.approx(float(np.nanmean(field)), abs=1e-6)


def test_closed_glass_shapes_the_air_along_it_and_open_windows_let_the_outside_in(
    example_aggregators: dict[str, RoomAggregator],
) -> None:
    aggregator = example_aggregators["boundary"]
    indoor_only = RoomAggregator(
        {**load_bundle(EXAMPLE_BUNDLE).document, "openings": []},
        aggregator.interpolator.fields if aggregator.interpolator else None,
    ).compute(EXAMPLE_SENSORS, 4.0)
    closed = aggregator.compute(EXAMPLE_SENSORS, 4.0)
    kitchen = closed["kitchen"]
    # The glass: the room's air less U · R_si of the difference to outside (U 1.1, R_si 0.13).
    assert kitchen.boundary == pytest.approx(kitchen.value - 0.143 * (kitchen.value - 4.0))
    assert kitchen.boundary_gain == 0.02
    assert not kitchen.open
    for room in ("living", "kitchen", "bedroom", "guest-room", "bathroom", "wc"):
        # Colder than the sensors alone say, but by little: a closed window is a surface.
        assert indoor_only[room].value - 0.6 < closed[room].value <= indoor_only[room].value
    opened = aggregator.compute(EXAMPLE_SENSORS, 4.0, open_states={"kitchen-window": True})
    assert opened["kitchen"].open
    assert opened["kitchen"].boundary == 4.0
    assert opened["kitchen"].value < closed["kitchen"].value - 1.0
    # The other rooms' glass stays closed.
    assert opened["bedroom"].value == pytest.approx(closed["bedroom"].value)
    # The balcony's sensor stays out of the indoor rooms; the balcony itself is outdoor air.
    assert closed["balcony"].value == pytest.approx(4.0)
    paper = example_aggregators["outdoor"].compute(EXAMPLE_SENSORS, 4.0)
    assert paper["kitchen"].value < closed["kitchen"].value - 1.0
