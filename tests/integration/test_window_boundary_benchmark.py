"""The window-boundary benchmark's simulation is physically sane (coarse grid, two layouts)."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path
from types import ModuleType
from typing import Any

import numpy as np
import pytest

from custom_components.roomcanvas.boundary import OTHER_ROOM_GAIN, glass_temperature

SCRIPT = Path(__file__).resolve().parents[2] / "benchmarks" / "window_boundary.py"
CELL = 0.1


def load() -> ModuleType:
    """The benchmark script as a module (benchmarks/ is not a package)."""
    spec = importlib.util.spec_from_file_location("window_boundary_benchmark", SCRIPT)
    assert spec is not None
    assert spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # dataclasses look their module up
    spec.loader.exec_module(module)
    return module


wb = load()


@pytest.fixture(params=[0, 1], ids=["layout0", "layout1"])
def layout(request: pytest.FixtureRequest) -> Any:
    """One of two coarse layouts."""
    return wb.make_layout(wb.layout_rng(7, request.param), CELL)


def test_energy_balance_and_bounds(layout: Any) -> None:
    """What the radiator puts in leaves through walls and window; the field stays in range."""
    closed = wb.simulate(layout, False)
    for window_open, solution in (
        (False, closed),
        (True, wb.simulate(layout, True, closed.heat_input)),
    ):
        losses = solution.wall_loss + solution.window_loss
        assert losses == pytest.approx(solution.heat_input, rel=1e-8)
        t = solution.temperature
        hottest = t[layout.radiator].max()
        assert t.min() > wb.T_OUT
        assert t.max() == pytest.approx(hottest)
        assert t[layout.room_a].mean() > t[layout.room_b].mean()
        if not window_open:
            assert t[layout.room_a].mean() == pytest.approx(wb.T_ROOM_A)


def test_opening_the_window_cools_room_b(layout: Any) -> None:
    """With the radiator's output unchanged, an open window loses more and B gets colder."""
    closed = wb.simulate(layout, False)
    opened = wb.simulate(layout, True, closed.heat_input)
    assert opened.window_loss > 3 * closed.window_loss
    assert opened.temperature[layout.room_b].mean() < closed.temperature[layout.room_b].mean() - 3
    assert opened.temperature[layout.room_a].mean() < wb.T_ROOM_A


def test_glass_surface_follows_the_inner_film(layout: Any) -> None:
    """The simulated glass is colder than the air along it by U·R_si of the air's difference."""
    closed = wb.simulate(layout, False)
    air = closed.temperature.ravel()[layout.window_cells]
    expected = np.mean([glass_temperature(float(a), wb.T_OUT, wb.U_WINDOW) for a in air])
    assert wb.T_OUT < closed.glass < air.mean()
    assert closed.glass == pytest.approx(expected, abs=0.05)


def test_distances(layout: Any) -> None:
    """Paths around walls are never shorter than straight lines; the window face is near."""
    d = wb.distances(layout)
    assert np.isfinite(d.geodesic).all()
    assert (d.geodesic >= d.euclidean - 1e-9).all()
    assert d.window.min() == pytest.approx(CELL / 2)
    air = layout.air.ravel()
    node = np.cumsum(air) - 1
    at_sensors = d.geodesic[node[layout.sensors], np.arange(layout.sensors.size)]
    assert at_sensors == pytest.approx(0.0)
    # a sensor in the other room is farther by path than in a straight line (the wall is between)
    a_sensor, b_sensor = (
        layout.sensors[~layout.sensor_in_b][0],
        layout.sensors[layout.sensor_in_b][0],
    )
    b_column = int(np.flatnonzero(layout.sensors == b_sensor)[0])
    assert d.geodesic[node[a_sensor], b_column] > d.euclidean[node[a_sensor], b_column]


def test_sensors_of_the_other_room_weigh_the_integrations_gain(layout: Any) -> None:
    """Each cell sees the other room's sensors at ``OTHER_ROOM_GAIN``, its own room's in full."""
    d = wb.distances(layout)
    in_b = layout.room_b.ravel()[layout.air.ravel()]
    other = in_b[:, None] != layout.sensor_in_b[None, :]
    assert other.any() and (~other).any()
    assert (d.gains[other] == OTHER_ROOM_GAIN).all()
    assert (d.gains[~other] == 1.0).all()
    # a gain g is the distance over g^(1/2) at power 2; a sweep's gain replaces it
    assert d.weighted()[other] == pytest.approx(d.geodesic[other] / OTHER_ROOM_GAIN**0.5)
    assert d.weighted()[~other] == pytest.approx(d.geodesic[~other])
    assert d.weighted(1.0) == pytest.approx(d.geodesic)
    assert d.weighted(0.25)[other] == pytest.approx(d.geodesic[other] * 2.0)


@pytest.mark.parametrize("gain", [wb.CLOSED_GAIN, 0.5])
def test_closed_form_room_value_is_the_mean_of_the_field(layout: Any, gain: float) -> None:
    """Room B's closed-form value is the mean over B's air of the field it produces."""
    d = wb.distances(layout)
    in_b = layout.room_b.ravel()[layout.air.ravel()]
    closed = wb.simulate(layout, False)
    values = closed.temperature.ravel()[layout.sensors]
    field, room = wb.boundary_field(d, in_b, values, False, gain)
    assert room is not None
    assert float(field[in_b].mean()) == pytest.approx(room, abs=1e-6)
    # the glass pulls room B below what its sensors alone give, and never below outside
    indoor = wb.idw_many(d.weighted(), values)
    assert wb.T_OUT < room < float(indoor[in_b].mean())
    # room A has no window: its cells keep the sensors' field
    assert field[~in_b] == pytest.approx(indoor[~in_b])


def test_rules_stay_within_their_sources(layout: Any) -> None:
    """Every rule's field lies between its sources' extremes and is exact at the sensors."""
    d = wb.distances(layout)
    in_b = layout.room_b.ravel()[layout.air.ravel()]
    node = np.cumsum(layout.air.ravel()) - 1
    for window_open in (False, True):
        values = wb.simulate(layout, window_open).temperature.ravel()[layout.sensors]
        for r, field in enumerate(wb.rule_fields(d, in_b, values, window_open)):
            assert np.isfinite(field).all()
            assert field.max() <= values.max() + 1e-9
            assert field.min() >= min(values.min(), wb.T_OUT) - 1e-9
            assert field[node[layout.sensors]] == pytest.approx(values), wb.RULES[r]


def test_command_line_output_is_deterministic(capsys: pytest.CaptureFixture[str]) -> None:
    """Two runs with the same options print the same tables and checks."""
    outputs = []
    for _ in range(2):
        status = wb.main(["--layouts", "2", "--cell", str(CELL), "--seed", "3"])
        assert status in (0, 1)
        outputs.append(capsys.readouterr().out)
    assert outputs[0] == outputs[1]
    for name in wb.RULES:
        assert name in outputs[0]
    assert outputs[0].count("PASS") + outputs[0].count("FAIL") == 3
    assert "CLOSED_GAIN" in outputs[0]
    assert "<- OTHER_ROOM_GAIN" in outputs[0]
