"""The example home's thermal model behaves like a home."""

from __future__ import annotations

from dataclasses import replace
from datetime import UTC, date, datetime, timedelta

import pytest

from custom_components.roomcanvas.simulation.thermal_model import (
    STEP_SECONDS,
    SimHome,
    SimLink,
    SimRoom,
    SimWindow,
    ThermalModel,
    relative_humidity,
    saturation_vapour_density,
)

WINTER = datetime(2026, 12, 3, 0, 0, tzinfo=UTC)
SUMMER = datetime(2026, 7, 3, 0, 0, tzinfo=UTC)


def flat(**changes: object) -> SimHome:
    home = SimHome(
        rooms=(
            SimRoom("living", 52.0, 20.0, "living", 14.0, 1500.0),
            SimRoom("bedroom", 36.0, 14.0, "bedroom", 10.0, 900.0),
            SimRoom("bathroom", 15.0, 6.0, "bathroom", 0.0, 600.0),
            SimRoom("storage", 8.0, 3.0, "other", 6.0, 0.0),
        ),
        windows=(
            SimWindow("living_south", "living", 3.0, 180.0),
            SimWindow("bedroom_east", "bedroom", 1.8, 90.0),
        ),
        links=(
            SimLink("living", "bedroom", 9.0, has_door=True),
            SimLink("living", "bathroom", 6.0, has_door=True),
            SimLink("bedroom", "storage", 5.0),
        ),
        latitude=52.39,
        longitude=13.06,
        time_zone="Europe/Berlin",
    )
    return replace(home, **changes)  # type: ignore[arg-type]


def test_magnus_saturation_and_relative_humidity() -> None:
    # Tabulated saturation vapour density: 17.3 g/m³ at 20 °C, 4.8 g/m³ at 0 °C.
    assert saturation_vapour_density(20.0) == pytest.approx(17.3, abs=0.1)
    assert saturation_vapour_density(0.0) == pytest.approx(4.85, abs=0.05)
    assert relative_humidity(8.65, 20.0) == pytest.approx(50.0, abs=0.5)
    assert relative_humidity(40.0, 20.0) == 100.0


def test_same_inputs_same_values() -> None:
    first = ThermalModel(flat()).run(
        ThermalModel(flat()).initial_state(WINTER), WINTER + timedelta(hours=12)
    )
    second = ThermalModel(flat()).run(
        ThermalModel(flat()).initial_state(WINTER), WINTER + timedelta(hours=12)
    )
    assert first.temperature == second.temperature
    assert first.moisture == second.moisture


def test_heated_rooms_follow_their_thermostats_in_winter() -> None:
    model = ThermalModel(flat())
    # 20:00 local time: the sun has set, the radiators hold the rooms.
    state = model.run(model.initial_state(WINTER), WINTER + timedelta(days=1, hours=19))
    for room in model.home.rooms:
        if room.heating_w > 0:
            assert state.temperature[room.room_id] == pytest.approx(
                model.setpoint(room, state.moment), abs=1.5
            )
    # The unheated storage room sits between the warm bedroom and the cold outside.
    assert state.outside_temperature < state.temperature["storage"] < state.temperature["bedroom"]


def test_unheated_home_cools_towards_outside() -> None:
    home = flat(rooms=tuple(replace(r, heating_w=0.0) for r in flat().rooms))
    model = ThermalModel(home)
    state = model.initial_state(WINTER)
    start_gap = state.temperature["living"] - state.outside_temperature
    state = model.run(state, WINTER + timedelta(days=2))
    assert 0 < state.temperature["living"] - state.outside_temperature < start_gap / 2


def test_heat_flows_from_the_warm_room_to_the_cold_one() -> None:
    model = ThermalModel(flat())
    state = model.initial_state(WINTER)
    state.temperature["bedroom"] = 30.0
    state.temperature["storage"] = 10.0
    after = model.step(state)
    assert after.temperature["bedroom"] < 30.0
    assert after.temperature["storage"] > 10.0


def test_an_open_window_cools_the_room_in_winter() -> None:
    closed = ThermalModel(flat())
    opened = ThermalModel(flat())
    opened.open_windows = lambda moment: frozenset({"living_south"})  # type: ignore[method-assign]
    closed.open_windows = lambda moment: frozenset()  # type: ignore[method-assign]
    start = WINTER + timedelta(hours=20)
    a = closed.run(closed.initial_state(start), start + timedelta(minutes=20))
    b = opened.run(opened.initial_state(start), start + timedelta(minutes=20))
    assert b.temperature["living"] < a.temperature["living"] - 1.0
    assert b.open_windows == frozenset({"living_south"})


def test_the_sun_warms_windows_that_face_it() -> None:
    model = ThermalModel(flat())
    south = SimWindow("s", "living", 2.0, 180.0)
    north = SimWindow("n", "living", 2.0, 0.0)
    assert model.solar_gain(south, 60.0, 180.0) > 4 * model.solar_gain(north, 60.0, 180.0)
    assert model.solar_gain(south, -5.0, 180.0) == 0.0
    # Clouds take away the direct light but leave the diffuse light.
    assert 0 < model.solar_gain(south, 30.0, 180.0, 0.0) < model.solar_gain(south, 30.0, 180.0)
    days = [WINTER + timedelta(days=d) for d in range(14)]
    assert len({round(model.clear_sky(day), 6) for day in days}) > 7
    # A summer afternoon with the sun on the south window is warmer there than the night.
    summer = ThermalModel(flat(rooms=tuple(replace(r, heating_w=0.0) for r in flat().rooms)))
    state = summer.run(summer.initial_state(SUMMER), SUMMER + timedelta(hours=13))
    noon = state.temperature["living"]
    state = summer.run(state, SUMMER + timedelta(hours=24 + 2))
    assert noon > state.temperature["living"]


def test_a_shower_raises_the_bathroom_humidity() -> None:
    model = ThermalModel(flat())
    state = model.run(model.initial_state(WINTER), WINTER + timedelta(hours=5))  # 06:00 local
    before = model.humidity(state, "bathroom")
    peak = before
    for _ in range(int(3 * 3600 / STEP_SECONDS)):
        state = model.step(state)
        peak = max(peak, model.humidity(state, "bathroom"))
    assert peak > before + 15
    assert model.humidity(state, "bathroom") < peak


def test_bedroom_windows_are_aired_on_some_mornings_briefly() -> None:
    model = ThermalModel(flat())
    zone = model._zone
    open_minutes: dict[date, int] = {}
    moment = WINTER
    while moment < WINTER + timedelta(days=7):
        if "bedroom_east" in model.open_windows(moment):
            local = moment.astimezone(zone)
            assert 6 <= local.hour <= 8
            open_minutes[local.date()] = open_minutes.get(local.date(), 0) + 1
        moment += timedelta(minutes=1)
    # Most mornings, one airing of 8 to 22 minutes.
    assert len(open_minutes) >= 4
    assert all(8 <= minutes <= 22 for minutes in open_minutes.values()), open_minutes


def test_run_refuses_naive_datetimes() -> None:
    model = ThermalModel(flat())
    with pytest.raises(ValueError, match="timezone-aware"):
        model.run(model.initial_state(WINTER), datetime(2026, 12, 4))
