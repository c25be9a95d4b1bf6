"""The thermal model's picture of the example home, derived from its bundle."""

from __future__ import annotations

import math
from datetime import UTC, datetime, timedelta

import pytest

from custom_components.roomcanvas.bundle import load_bundle
from custom_components.roomcanvas.simulation.home_model import (
    facing_azimuth,
    room_use,
    shared_wall_length,
    simulated_home,
)
from custom_components.roomcanvas.simulation.thermal_model import ThermalModel

from .conftest import EXAMPLE_BUNDLE

SQUARE = [[0.0, 0.0], [4.0, 0.0], [4.0, 3.0], [0.0, 3.0]]


def test_shared_walls_are_measured_along_common_edges() -> None:
    right = [[4.0, 1.0], [6.0, 1.0], [6.0, 5.0], [4.0, 5.0]]  # shares x = 4 from y 1 to 3
    assert shared_wall_length(SQUARE, right) == pytest.approx(2.0)
    apart = [[5.0, 0.0], [7.0, 0.0], [7.0, 3.0], [5.0, 3.0]]
    assert shared_wall_length(SQUARE, apart) == 0.0
    corner = [[4.0, 3.0], [6.0, 3.0], [6.0, 5.0], [4.0, 5.0]]  # touches at one point
    assert shared_wall_length(SQUARE, corner) == pytest.approx(0.0)


@pytest.mark.parametrize(
    ("direction", "north_angle", "expected"),
    [
        ([0.0, 0.0, -1.0], 0.0, 0.0),  # plan +y is north
        ([1.0, 0.0, 0.0], 0.0, 90.0),
        ([0.0, 0.0, 1.0], 0.0, 180.0),
        ([-1.0, 0.0, 0.0], 0.0, 270.0),
        ([0.0, 0.0, 1.0], 14.0, 166.0),  # north turned 14° clockwise: plan -y faces 166°
        ([1.0, 0.0, 0.0], 90.0, 0.0),
    ],
)
def test_window_directions_follow_north(
    direction: list[float], north_angle: float, expected: float
) -> None:
    angle = math.radians(north_angle)
    north = [math.sin(angle), 0.0, -math.cos(angle)]
    difference = (facing_azimuth(direction, north) - expected + 180.0) % 360.0 - 180.0
    assert difference == pytest.approx(0.0, abs=1e-6)


@pytest.mark.parametrize(
    ("room", "use"),
    [
        ({"id": "kitchen", "name": "Kitchen", "group": "living"}, "kitchen"),
        ({"id": "bathroom", "name": "Bathroom", "group": "wet"}, "bathroom"),
        ({"id": "guest-room", "name": "Guest room", "group": "sleeping"}, "bedroom"),
        ({"id": "living", "name": "Living room", "group": None}, "living"),
        ({"id": "hall", "name": "Hall", "group": "circulation"}, "hall"),
        ({"id": "wc", "name": "WC", "group": "wet"}, "other"),
    ],
)
def test_room_uses(room: dict[str, str | None], use: str) -> None:
    assert room_use(room) == use


def test_example_home_as_the_model_sees_it() -> None:
    document = load_bundle(EXAMPLE_BUNDLE).document
    home = simulated_home(document, "Europe/Berlin")
    indoor = {r["id"] for r in document["rooms"] if not r["outdoor"]}
    assert {room.room_id for room in home.rooms} == indoor
    windows = [
        o
        for o in document["openings"]
        if o["type"] == "window" and sum(r in indoor for r in o["rooms"]) == 1
    ]
    assert {w.window_id for w in home.windows} == {o["id"] for o in windows}
    for window in home.windows:
        opening = next(o for o in windows if o["id"] == window.window_id)
        assert window.area_m2 == pytest.approx(opening["width"] * opening["height"])
    # Doors between indoor rooms make links with a door; every link joins two indoor rooms.
    doors = {
        frozenset(o["rooms"])
        for o in document["openings"]
        if o["type"] in ("door", "passage") and all(r in indoor for r in o["rooms"])
    }
    assert doors <= {frozenset((k.room_a, k.room_b)) for k in home.links if k.has_door}
    assert all(link.wall_area_m2 > 0 for link in home.links)
    assert (home.latitude, home.longitude) == (
        document["location"]["latitude"],
        document["location"]["longitude"],
    )


def test_the_example_home_has_a_plausible_winter_day() -> None:
    home = simulated_home(load_bundle(EXAMPLE_BUNDLE).document, "Europe/Berlin")
    model = ThermalModel(home)
    start = datetime(2026, 1, 14, 0, 0, tzinfo=UTC)
    state = model.run(model.initial_state(start), start + timedelta(hours=6))
    temperatures: list[float] = []
    humidities: list[float] = []
    for _ in range(24):
        state = model.run(state, state.moment + timedelta(hours=1))
        temperatures.extend(state.temperature.values())
        humidities.extend(model.humidity(state, r) for r in state.temperature)
    assert 14.0 < min(temperatures) < max(temperatures) < 27.0
    assert min(humidities) > 20.0 and max(humidities) <= 100.0
    # Rooms differ: the picture is worth colouring.
    assert max(temperatures) - min(temperatures) > 2.0
