"""How well each interpolation rule reproduces a simulated two-room temperature field.

Over 500 lines: a benchmark that stands alone (its own physical simulation, the rules it
compares and the figures it prints), so that its numbers can be read against one file.

Run: ``.venv/bin/python benchmarks/window_boundary.py [--layouts N] [--seed S] [--cell M]``

The rule under test is ``custom_components/roomcanvas/boundary.py``: a sensor of another room
at ``OTHER_ROOM_GAIN`` times the weight of one of the room itself (``source_gain``), and a room's
windows as its boundary (closed: the glass' inner surface temperature at ``CLOSED_GAIN`` times a
sensor's weight; open: outdoor air at a sensor's weight). It is compared with IDW of the indoor
sensors alone (straight-line and geodesic distances, every sensor in full) and with the paper's
rule (the outdoor value at every window, at a sensor's weight, open or closed, for every room),
against a physical simulation of two rooms.

Simulation: steady-state heat conduction in 2D (a horizontal slice of the plan at sensor and
window height, everything per metre of height), finite volumes on a square grid (``--cell``,
default 5 cm). Two rooms side by side, A (west) and B (east), each 3-5.5 m wide, 3-5 m deep,
separated by a 12 cm interior wall with a door opening (0.8-1.0 m wide, at a random place).

- Room air is a conductor of ``AIR_CONDUCTIVITY`` = 40 W/mK (``--air-conductivity``): the
  effective conductivity of mixed (convective) room air, ρ·c_p times an eddy diffusivity of
  about 0.03 m²/s (air moving at ~0.1 m/s over a mixing length of ~0.3 m). Still air
  (0.026 W/mK) would make a room an insulator. With 40 W/mK the room without a radiator is
  about 2.5 K colder than the one with it (1.8-3.5 K) and a room's air spans 1.3-4.6 K, the
  radiator's warm patch included. The value is a middle one, and the results depend on it:
  a few W/mK (3-10) give rooms 6-10 K apart and a 10-23 K hot spot at the radiator, which a
  slice at sensor height through a convectively mixed room does not have; the door asks for
  more: in this model the door passes about k/2 W/K per metre of height, while the buoyant
  exchange through an open 0.9 × 2 m door (about 0.16 m³/s each way at 3 K, C_d = 0.6) is
  about 190 W/K, 80 W/K per metre of storey height, i.e. k ≈ 150 W/mK, with which the rooms
  are within 1 K of each other and each room's air within about 1 K.
- The interior wall conducts ``WALL_CONDUCTIVITY`` = 0.25 W/mK: a plastered 11.5 cm brick wall
  with both surface films, U ≈ 2.1 W/m²K through its 12 cm, 160 times less than the air (the
  grid's wall cells are scaled so that its resistance does not depend on how many cells it
  spans). The door opening is air.
- Exterior walls are the grid's outer faces: a Robin boundary with ``U_EXTERIOR`` = 0.25 W/m²K
  to the outdoor temperature ``T_OUT`` = 4 °C (in series with the half cell of air).
- A radiator in room A: a strip 0.8-1.6 m long and 10 cm deep along one of A's exterior walls
  (which one and where varies), a uniform heat input. Its power is what keeps room A's air at
  ``T_ROOM_A`` = 21 °C on average with the window closed (a thermostat; the field is linear in it,
  so it is solved once for a unit input and scaled); opening the window leaves it unchanged.
- A window in room B: 0.8-2.0 m of one of B's exterior walls (which one and where varies).
  Closed, it is a Robin boundary with ``U`` = ``DEFAULT_U_VALUES["window"]`` (1.1 W/m²K, double
  glazing): from the air next to it through the inner surface film ``R_SI`` to the glass' inner
  surface, then through the glass and the outer film (``1/U - R_SI``) to outside, so that the
  whole path from air to outdoor air is ``1/U`` (U is an air-to-air transmittance and already
  includes R_si; adding the film on top of U would count it twice) and the glass' inner surface
  is at ``T_air - U·R_si·(T_air - T_out)``, the relation ``glass_temperature`` uses. Open, it
  exchanges with outdoor air at ``H_OPEN`` = 100 W/m²K per m² of opening (about 0.08 m³/s of air
  per m² swapped, a window opened wide), 90 times the closed window's U.

The linear system (one equation per cell, walls included) is solved with
``scipy.sparse.linalg.spsolve``. Each layout has 2-4 sensors per room at random air cells at
least 0.3 m from every wall; their values are the simulated temperature at their cells (and, in
a second table, that plus uniform noise of ±0.3 K).

Distances: geodesic = shortest path through air cells (walls block, the door is air) on the
8-neighbour grid graph (steps of 1 and √2 cells; a diagonal step needs both cells beside it to be
air), ``scipy.sparse.csgraph.dijkstra``, from each sensor's cell centre and from the window (the
distance to the nearest window face: half a cell more than the path to the nearest cell on it).
Euclidean: the straight line between cell centres, walls ignored.

Rules, each evaluated at every air cell (both rooms and the door) with ``idw_many`` (power 2,
exact at distance 0); a source at gain g weighs g·d⁻², i.e. it is a source at distance d/√g:

1. Euclidean IDW of the indoor sensors;
2. geodesic IDW of the indoor sensors, every sensor in full;
3. geodesic IDW of the indoor sensors, each at its gain by ``source_gain``: 1 in the sensor's
   own room, ``OTHER_ROOM_GAIN`` in the other (the door's half cells belong to the rooms they
   open into, as in the card's regions);
4. rule 3 with the window boundary (``boundary.py``), for room B's cells (room A has no window:
   its cells get the sensors only): closed, one more source at the window distance with the value
   ``glass_temperature(T_room, T_OUT, U)`` at ``CLOSED_GAIN``, where ``T_room`` is room B's value,
   the mean of the field over B's air cells; the field is affine in it, so with per-cell
   normalised weights c_s (sensors) and c_o (window) averaged over B's cells and k = U·R_si,
   T_room = (Σ c_s·v_s + c_o·k·T_out) / (1 - c_o·(1 - k)). Open: ``T_OUT`` at gain 1;
5. the paper's rule: ``T_OUT`` at the window distance at gain 1 for every cell, open or closed,
   and every sensor in full.

Printed: the RMSE (K) of each rule against the simulation over all air cells and over the cells
within 1 m of the interior wall, closed and open, as the mean over the layouts and their 90th
percentile; three checks (PASS/FAIL; the exit status is 1 when one fails); a sweep of the
closed window's gain (RMSE over all air and within 1 m of the window, window closed), which shows
how ``CLOSED_GAIN`` was chosen; and a sweep of the other room's gain (rule 3, over all air and
within 1 m of the interior wall, closed and open), which shows how ``OTHER_ROOM_GAIN`` was
chosen: near the interior wall, where the other room's sensors matter most, 0.5 is the lowest
or within 0.005 K of it at an air conductivity of 10, 40 and 150 W/mK; over all air gains of
0.15-0.25 are up to 0.03 K lower, but the lower the gain, the larger the step in the field where
the door's two halves meet (each half takes its own room's gains). The output depends only on
the options (seeded generators).
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import NDArray
from scipy.sparse import coo_matrix, csr_matrix
from scipy.sparse.csgraph import dijkstra
from scipy.sparse.linalg import spsolve

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from custom_components.roomcanvas.boundary import (
    CLOSED_GAIN,
    DEFAULT_U_VALUES,
    OTHER_ROOM_GAIN,
    R_SI,
    RULE_BOUNDARY,
    glass_temperature,
    source_gain,
)
from custom_components.roomcanvas.interpolation import DEFAULT_POWER, EXACT_DISTANCE_M, idw_many

FloatArray = NDArray[np.float64]
BoolArray = NDArray[np.bool_]
IndexArray = NDArray[np.intp]

#: Outdoor temperature, °C.
T_OUT = 4.0
#: Room A's mean air temperature with the window closed (the radiator's thermostat), °C.
T_ROOM_A = 21.0
#: Effective conductivity of mixed room air, W/mK (``--air-conductivity``).
AIR_CONDUCTIVITY = 40.0
#: Conductivity of the interior wall, surface films included, W/mK.
WALL_CONDUCTIVITY = 0.25
#: Thickness of the interior wall, m.
WALL_THICKNESS = 0.12
#: Thermal transmittance of the exterior walls, W/m²K.
U_EXTERIOR = 0.25
#: Thermal transmittance of the closed window, W/m²K.
U_WINDOW = DEFAULT_U_VALUES["window"]
#: Exchange coefficient of the open window with outdoor air, W/m²K.
H_OPEN = 100.0
#: Depth of the radiator strip, m.
RADIATOR_DEPTH = 0.1
#: Sensors keep at least this distance from every wall, m.
SENSOR_CLEARANCE = 0.3
#: Doors, windows and radiators keep at least this distance from corners, m.
MARGIN = 0.2
#: "Near" the interior wall or the window: within this distance, m.
NEAR = 1.0
#: Sensor noise of the second table: uniform in ±NOISE, K.
NOISE = 0.3
#: Closed-window gains of the sweep (0 = the window left out: geodesic indoor-only).
GAINS = (0.0, 0.005, 0.01, 0.02, 0.05, 0.1, 0.3, 1.0, 3.0)
#: Gains of a sensor in the other room, of the second sweep (1 = every sensor in full).
ROOM_GAINS = (1.0, 0.7, 0.5, 0.35, 0.25, 0.15, 0.1)

RULES = (
    "1 Euclidean IDW, indoor sensors",
    "2 geodesic IDW, every sensor in full",
    "3 geodesic IDW, other room at half",
    "4 rule 3 + window boundary",
    "5 paper: outdoor at the window",
)


@dataclass(frozen=True)
class Layout:
    """Two rooms on a grid of (ny, nx) square cells; flat indices are ``iy * nx + ix``."""

    cell: float
    #: Interior wall columns [start, stop).
    wall: tuple[int, int]
    #: Air cells (rooms and door), (ny, nx).
    air: BoolArray
    #: Air cells of room B (the east half of the door included), (ny, nx).
    room_b: BoolArray
    #: Cells of the radiator strip, (ny, nx).
    radiator: BoolArray
    #: Flat indices of the cells with a window face (each has one).
    window_cells: IndexArray
    #: Flat indices of the sensors' cells, room A's first.
    sensors: IndexArray
    #: Per sensor: whether it is in room B.
    sensor_in_b: BoolArray

    @property
    def shape(self) -> tuple[int, int]:
        """(ny, nx)."""
        ny, nx = self.air.shape
        return ny, nx

    @property
    def room_a(self) -> BoolArray:
        """Air cells of room A (the west half of the door included)."""
        result: BoolArray = self.air & ~self.room_b
        return result

    def centres(self) -> tuple[FloatArray, FloatArray]:
        """Cell-centre x, y (metres), each (ny, nx)."""
        return centres(self.shape, self.cell)


def centres(shape: tuple[int, int], cell: float) -> tuple[FloatArray, FloatArray]:
    """Cell-centre x, y (metres) of a grid of ``shape`` (ny, nx), each (ny, nx)."""
    y, x = np.mgrid[0 : shape[0], 0 : shape[1]].astype(np.float64)
    return (x + 0.5) * cell, (y + 0.5) * cell


def _cells(metres: float, cell: float) -> int:
    return max(1, round(metres / cell))


def make_layout(rng: np.random.Generator, cell: float) -> Layout:
    """A random two-room layout (sizes, door, radiator, window and sensors vary)."""
    width_a = _cells(rng.uniform(3.0, 5.5), cell)
    width_b = _cells(rng.uniform(3.0, 5.5), cell)
    ny = _cells(rng.uniform(3.0, 5.0), cell)
    thick = _cells(WALL_THICKNESS, cell)
    nx = width_a + thick + width_b
    x0, x1 = width_a, width_a + thick
    margin = _cells(MARGIN, cell)

    air = np.ones((ny, nx), dtype=np.bool_)
    air[:, x0:x1] = False
    door = _cells(rng.uniform(0.8, 1.0), cell)
    door_y = int(rng.integers(margin, ny - margin - door + 1))
    air[door_y : door_y + door, x0:x1] = True
    east_half = 2 * np.arange(nx) >= 2 * x0 + thick
    room_b = air & east_half[None, :]

    radiator = np.zeros((ny, nx), dtype=np.bool_)
    length = _cells(rng.uniform(0.8, 1.6), cell)
    depth = _cells(RADIATOR_DEPTH, cell)
    side = int(rng.integers(3))
    if side == 0:  # west wall
        start = int(rng.integers(margin, ny - margin - length + 1))
        radiator[start : start + length, :depth] = True
    else:  # south or north wall, within room A
        start = int(rng.integers(margin, x0 - margin - length + 1))
        rows = slice(0, depth) if side == 1 else slice(ny - depth, ny)
        radiator[rows, start : start + length] = True

    index = np.arange(ny * nx).reshape(ny, nx)
    width = _cells(rng.uniform(0.8, 2.0), cell)
    side = int(rng.integers(3))
    if side == 0:  # east wall
        start = int(rng.integers(margin, ny - margin - width + 1))
        window_cells = index[start : start + width, nx - 1]
    else:  # south or north wall, within room B
        start = int(rng.integers(x1 + margin, nx - margin - width + 1))
        window_cells = index[0 if side == 1 else ny - 1, start : start + width]

    x, y = centres((ny, nx), cell)
    w0, w1 = x0 * cell, x1 * cell
    clear = (
        air
        & (x >= SENSOR_CLEARANCE)
        & (x <= nx * cell - SENSOR_CLEARANCE)
        & (y >= SENSOR_CLEARANCE)
        & (y <= ny * cell - SENSOR_CLEARANCE)
        & ((x <= w0 - SENSOR_CLEARANCE) | (x >= w1 + SENSOR_CLEARANCE))
    )
    in_a = np.flatnonzero(clear & ~room_b)
    in_b = np.flatnonzero(clear & room_b)
    picks_a = rng.choice(in_a, size=int(rng.integers(2, 5)), replace=False)
    picks_b = rng.choice(in_b, size=int(rng.integers(2, 5)), replace=False)
    sensors = np.concatenate([picks_a, picks_b]).astype(np.intp)
    sensor_in_b = np.arange(sensors.size) >= picks_a.size
    return Layout(cell, (x0, x1), air, room_b, radiator, window_cells, sensors, sensor_in_b)


@dataclass(frozen=True)
class Solution:
    """A steady state: temperatures of every cell and the heat flows (W per metre of height)."""

    temperature: FloatArray
    heat_input: float
    wall_loss: float
    window_loss: float
    #: Mean temperature of the window's inner surface (closed) or its face (open), °C.
    glass: float


def conductivity(layout: Layout, air: float = AIR_CONDUCTIVITY) -> FloatArray:
    """Per cell, W/mK: air, or the interior wall scaled to its thickness in cells."""
    thick = (layout.wall[1] - layout.wall[0]) * layout.cell
    result: FloatArray = np.where(layout.air, air, WALL_CONDUCTIVITY * thick / WALL_THICKNESS)
    return result


def simulate(
    layout: Layout,
    window_open: bool,
    heat_input: float | None = None,
    air_conductivity: float = AIR_CONDUCTIVITY,
) -> Solution:
    """The steady state; ``heat_input`` None = the thermostat's (room A at ``T_ROOM_A``)."""
    ny, nx = layout.shape
    h = layout.cell
    k = conductivity(layout, air_conductivity)
    index = np.arange(ny * nx).reshape(ny, nx)

    # cell-to-cell conductances: face length h over centre distance h, harmonic mean of k
    pairs = [
        (index[:, :-1], index[:, 1:], k[:, :-1], k[:, 1:]),
        (index[:-1, :], index[1:, :], k[:-1, :], k[1:, :]),
    ]
    rows: list[IndexArray] = []
    cols: list[IndexArray] = []
    conductances: list[FloatArray] = []
    for i, j, ki, kj in pairs:
        rows.append(i.ravel())
        cols.append(j.ravel())
        conductances.append((2.0 * ki * kj / (ki + kj)).ravel())
    row, col, g = np.concatenate(rows), np.concatenate(cols), np.concatenate(conductances)

    # faces to outside: the half cell in series with the wall or the window
    outer = np.zeros((ny, nx))
    outer[:, 0] += 1
    outer[:, -1] += 1
    outer[0, :] += 1
    outer[-1, :] += 1
    window = np.zeros((ny, nx))
    window.ravel()[layout.window_cells] = 1.0
    opaque = outer - window
    half = 1.0 / (2.0 * k)
    g_wall = 1.0 / (half + 1.0 / (U_EXTERIOR * h))
    g_window = 1.0 / (half + 1.0 / ((H_OPEN if window_open else U_WINDOW) * h))
    g_out = (opaque * g_wall + window * g_window).ravel()

    n = ny * nx
    diagonal = g_out.copy()
    np.add.at(diagonal, row, g)
    np.add.at(diagonal, col, g)
    matrix = coo_matrix(
        (
            np.concatenate([-g, -g, diagonal]),
            (np.concatenate([row, col, np.arange(n)]), np.concatenate([col, row, np.arange(n)])),
        ),
        shape=(n, n),
    ).tocsc()
    unit = np.zeros(n)
    radiator = layout.radiator.ravel()
    unit[radiator] = 1.0 / radiator.sum()
    rise = np.asarray(spsolve(matrix, unit), dtype=np.float64).reshape(ny, nx)  # per W, T_OUT = 0
    if heat_input is None:
        heat_input = (T_ROOM_A - T_OUT) / float(rise[layout.room_a].mean())
    temperature = T_OUT + heat_input * rise

    above = temperature - T_OUT
    window_flow = window * g_window * above
    wall_loss = float((opaque * g_wall * above).sum())
    window_loss = float(window_flow.sum())
    # the glass' inner surface lies past the half cell and the inner film R_si
    film = 0.0 if window_open else R_SI / h
    surface = temperature - window_flow * (half + film)
    glass = float(surface.ravel()[layout.window_cells].mean())
    return Solution(temperature, heat_input, wall_loss, window_loss, glass)


@dataclass(frozen=True)
class Distances:
    """Per air cell (in ``layout.air`` flat order), metres."""

    geodesic: FloatArray  # (n_air, n_sensors)
    euclidean: FloatArray  # (n_air, n_sensors)
    window: FloatArray  # (n_air,) geodesic distance to the nearest window face
    #: (n_air, n_sensors) each sensor's weight gain in the cell's room, by the integration's
    #: ``source_gain``: 1 in its own room, ``OTHER_ROOM_GAIN`` in the other.
    gains: FloatArray

    def weighted(self, room_gain: float | None = None) -> FloatArray:
        """Geodesic distances with each sensor at its gain (``room_gain``: that gain instead in
        the other room): a weight gain g is the distance divided by g^(1/power)."""
        gains = self.gains if room_gain is None else np.where(self.gains < 1.0, room_gain, 1.0)
        result: FloatArray = self.geodesic / gains ** (1.0 / DEFAULT_POWER)
        return result


def air_graph(layout: Layout) -> csr_matrix:
    """The 8-neighbour graph of the air cells (edge lengths in cells), nodes in flat order."""
    ny, nx = layout.shape
    air = layout.air
    node = np.full((ny, nx), -1, dtype=np.intp)
    node[air] = np.arange(int(air.sum()))
    rows: list[IndexArray] = []
    cols: list[IndexArray] = []
    lengths: list[FloatArray] = []

    def connect(a: BoolArray, sa: tuple[slice, slice], sb: tuple[slice, slice], d: float) -> None:
        rows.append(node[sa][a])
        cols.append(node[sb][a])
        lengths.append(np.full(int(a.sum()), d))

    east = (slice(None), slice(0, -1)), (slice(None), slice(1, None))
    north = (slice(0, -1), slice(None)), (slice(1, None), slice(None))
    connect(air[east[0]] & air[east[1]], *east, 1.0)
    connect(air[north[0]] & air[north[1]], *north, 1.0)
    # diagonals, without cutting a corner of a wall
    ne = (slice(0, -1), slice(0, -1)), (slice(1, None), slice(1, None))
    nw = (slice(0, -1), slice(1, None)), (slice(1, None), slice(0, -1))
    beside_ne = air[0:-1, 1:] & air[1:, 0:-1]
    beside_nw = air[0:-1, 0:-1] & air[1:, 1:]
    connect(air[ne[0]] & air[ne[1]] & beside_ne, *ne, math.sqrt(2.0))
    connect(air[nw[0]] & air[nw[1]] & beside_nw, *nw, math.sqrt(2.0))
    n = int(air.sum())
    return csr_matrix(
        (np.concatenate(lengths), (np.concatenate(rows), np.concatenate(cols))), shape=(n, n)
    )


def distances(layout: Layout) -> Distances:
    """Geodesic and straight-line distances of every air cell to the sensors and the window."""
    ny, nx = layout.shape
    h = layout.cell
    node = np.full(ny * nx, -1, dtype=np.intp)
    air = layout.air.ravel()
    node[air] = np.arange(int(air.sum()))
    graph = air_graph(layout)
    sensor_nodes = node[layout.sensors]
    geodesic = np.asarray(dijkstra(graph, directed=False, indices=sensor_nodes)).T * h
    to_window = dijkstra(graph, directed=False, indices=node[layout.window_cells], min_only=True)
    window = np.asarray(to_window, dtype=np.float64) * h + h / 2.0
    x, y = layout.centres()
    xa, ya = x.ravel()[air], y.ravel()[air]
    xs, ys = x.ravel()[layout.sensors], y.ravel()[layout.sensors]
    euclidean = np.hypot(xa[:, None] - xs[None, :], ya[:, None] - ys[None, :])
    # Each sensor's weight gain in each cell's room, by the integration's rule.
    cell_room = np.where(layout.room_b.ravel()[air], "B", "A")
    sensor_room = np.where(layout.sensor_in_b, "B", "A")
    gain_of = {
        (room, own): source_gain(RULE_BOUNDARY, room, False, own, False)
        for room in ("A", "B")
        for own in ("A", "B")
    }
    gains = np.array([[gain_of[(room, own)] for own in sensor_room] for room in cell_room])
    return Distances(np.asarray(geodesic, dtype=np.float64), euclidean, window, gains)


def shares(distance: FloatArray, gains: FloatArray) -> FloatArray:
    """Per point and source, its normalised IDW weight, exact at distance 0 (as ``idw_many``)."""
    exact = distance <= EXACT_DISTANCE_M
    with np.errstate(divide="ignore"):
        weights = np.where(
            np.isfinite(distance),
            gains[None, :] * np.maximum(distance, EXACT_DISTANCE_M) ** -DEFAULT_POWER,
            0.0,
        )
    hit = exact.any(axis=1)
    weights[hit] = exact[hit].astype(np.float64)
    result: FloatArray = weights / weights.sum(axis=1, keepdims=True)
    return result


def closed_room_value(
    geodesic: FloatArray, values: FloatArray, window: FloatArray, gain: float
) -> float:
    """Room B's value under the closed-window boundary: the fixed point, in closed form.

    ``geodesic`` (n, n_sensors; each sensor's gain applied) and ``window`` (n,) are the
    distances of room B's air cells.
    """
    c = shares(np.column_stack([geodesic, window]), np.append(np.ones(values.size), gain)).mean(
        axis=0
    )
    c_s, c_o = c[:-1], float(c[-1])
    k = U_WINDOW * R_SI
    return float((c_s @ values + c_o * k * T_OUT) / (1.0 - c_o * (1.0 - k)))


def boundary_field(
    d: Distances, in_b: BoolArray, values: FloatArray, window_open: bool, gain: float = CLOSED_GAIN
) -> tuple[FloatArray, float | None]:
    """Rule 4 at every air cell, and room B's value (closed window; None when open)."""
    sensors = d.weighted()
    if window_open:
        source, room, g = T_OUT, None, 1.0
    elif gain <= 0.0:
        return idw_many(sensors, values), None
    else:
        room = closed_room_value(sensors[in_b], values, d.window[in_b], gain)
        source, g = glass_temperature(room, T_OUT, U_WINDOW), gain
    window = np.where(in_b, d.window / g ** (1.0 / DEFAULT_POWER), math.inf)
    field = idw_many(np.column_stack([sensors, window]), np.append(values, source))
    return field, room


def paper_field(d: Distances, values: FloatArray) -> FloatArray:
    """Rule 5: the outdoor value at the window distance, at a sensor's weight, everywhere (and
    every sensor in full everywhere)."""
    return idw_many(np.column_stack([d.geodesic, d.window]), np.append(values, T_OUT))


def rule_fields(
    d: Distances, in_b: BoolArray, values: FloatArray, window_open: bool
) -> list[FloatArray]:
    """The rules' fields at the air cells, in ``RULES`` order."""
    return [
        idw_many(d.euclidean, values),
        idw_many(d.geodesic, values),
        idw_many(d.weighted(), values),
        boundary_field(d, in_b, values, window_open)[0],
        paper_field(d, values),
    ]


def rmse(error: FloatArray, where: BoolArray) -> float:
    """Root mean square of ``error`` over ``where``."""
    return float(np.sqrt(np.mean(error[where] ** 2)))


@dataclass
class Results:
    """Per-layout figures, appended layout by layout."""

    #: (noisy, open, rule, region) -> RMSE per layout; region 0 = all air, 1 = near the wall.
    rules: dict[tuple[bool, bool, int, int], list[float]]
    #: (noisy, gain index, region) -> RMSE per layout, window closed; 1 = near the window.
    sweep: dict[tuple[bool, int, int], list[float]]
    #: (noisy, open, room gain index, region) -> RMSE per layout of rule 3 at that gain;
    #: region 0 = all air, 1 = near the interior wall.
    room_sweep: dict[tuple[bool, bool, int, int], list[float]]
    #: name -> value per layout (the simulation's own figures).
    physics: dict[str, list[float]]


def evaluate(
    layout: Layout, noise: FloatArray, results: Results, air_conductivity: float = AIR_CONDUCTIVITY
) -> None:
    """Simulate one layout, closed and open, and add every rule's errors to ``results``."""
    d = distances(layout)
    air = layout.air.ravel()
    in_b = layout.room_b.ravel()[air]
    x, _ = layout.centres()
    w0, w1 = layout.wall[0] * layout.cell, layout.wall[1] * layout.cell
    xa = x.ravel()[air]
    near_wall = np.maximum(w0 - xa, xa - w1) <= NEAR
    near_window = in_b & (d.window <= NEAR)
    everywhere = np.ones(in_b.size, dtype=np.bool_)

    closed = simulate(layout, False, air_conductivity=air_conductivity)
    opened = simulate(layout, True, closed.heat_input, air_conductivity)
    for window_open, solution in ((False, closed), (True, opened)):
        truth = solution.temperature.ravel()[air]
        exact = solution.temperature.ravel()[layout.sensors]
        for noisy, values in ((False, exact), (True, exact + noise)):
            for r, field in enumerate(rule_fields(d, in_b, values, window_open)):
                for region, where in enumerate((everywhere, near_wall)):
                    key = (noisy, window_open, r, region)
                    results.rules.setdefault(key, []).append(rmse(field - truth, where))
            for gi, room_gain in enumerate(ROOM_GAINS):
                field = idw_many(d.weighted(room_gain), values)
                for region, where in enumerate((everywhere, near_wall)):
                    key3 = (noisy, window_open, gi, region)
                    results.room_sweep.setdefault(key3, []).append(rmse(field - truth, where))
            if window_open:
                continue
            for gi, gain in enumerate(GAINS):
                field, _ = boundary_field(d, in_b, values, False, gain)
                for region, where in enumerate((everywhere, near_window)):
                    key2 = (noisy, gi, region)
                    results.sweep.setdefault(key2, []).append(rmse(field - truth, where))

    exact = closed.temperature.ravel()[layout.sensors]
    _, room = boundary_field(d, in_b, exact, False)
    assert room is not None
    room_b_closed = float(closed.temperature[layout.room_b].mean())
    figures = {
        "heat": closed.heat_input,
        "window share": closed.window_loss / closed.heat_input,
        "B closed": room_b_closed,
        "A open": float(opened.temperature[layout.room_a].mean()),
        "B open": float(opened.temperature[layout.room_b].mean()),
        "spread A": float(np.ptp(closed.temperature[layout.room_a])),
        "spread B": float(np.ptp(closed.temperature[layout.room_b])),
        "glass": closed.glass,
        "glass rule": glass_temperature(room, T_OUT, U_WINDOW),
        "room rule": room,
        "air at glass": float(closed.temperature.ravel()[layout.window_cells].mean()),
    }
    for name, value in figures.items():
        results.physics.setdefault(name, []).append(value)


def layout_rng(seed: int, index: int) -> np.random.Generator:
    """The generator of one layout (independent of how many layouts run)."""
    return np.random.default_rng([seed, index])


def noise_for(seed: int, index: int, count: int) -> FloatArray:
    """The sensor noise of one layout, uniform in ±NOISE."""
    return np.random.default_rng([seed, index, 1]).uniform(-NOISE, NOISE, count)


def run(
    layouts: int, seed: int, cell: float, air_conductivity: float = AIR_CONDUCTIVITY
) -> Results:
    """Evaluate ``layouts`` layouts."""
    results = Results({}, {}, {}, {})
    for index in range(layouts):
        layout = make_layout(layout_rng(seed, index), cell)
        noise = noise_for(seed, index, layout.sensors.size)
        evaluate(layout, noise, results, air_conductivity)
    return results


def _stat(values: Sequence[float]) -> str:
    return f"{np.mean(values):.2f} [{np.percentile(values, 90):.2f}]"


def _mean(values: Sequence[float]) -> float:
    return float(np.mean(values))


def report(results: Results, args: argparse.Namespace) -> bool:
    """Print the tables and the checks; True when every check passes."""
    p = results.physics
    print(
        f"Window boundary benchmark: {args.layouts} layouts, seed {args.seed}, cell "
        f"{args.cell:g} m; outdoor {T_OUT:g} °C, room A held at {T_ROOM_A:g} °C (window closed)"
    )
    print(
        f"air {args.air_conductivity:g} W/mK, interior wall {WALL_CONDUCTIVITY:g} W/mK × "
        f"{WALL_THICKNESS * 100:g} cm, exterior walls U {U_EXTERIOR:g} W/m²K, window U "
        f"{U_WINDOW:g} W/m²K closed / {H_OPEN:g} W/m²K open, R_si {R_SI:g} m²K/W, "
        f"CLOSED_GAIN {CLOSED_GAIN:g}, OTHER_ROOM_GAIN {OTHER_ROOM_GAIN:g}"
    )
    print()
    print("Simulation, window closed unless said (mean over layouts [min, max]):")
    rows = [
        ("radiator output, W per m of height", "heat"),
        ("share of it lost through the window", "window share"),
        ("room B mean, °C", "B closed"),
        ("room A mean, window open (same radiator output), °C", "A open"),
        ("room B mean, window open, °C", "B open"),
        ("spread (max - min) of room A's air, K", "spread A"),
        ("spread (max - min) of room B's air, K", "spread B"),
        ("air in the cells along the window, °C", "air at glass"),
        ("glass inner surface, simulated, °C", "glass"),
        ("room B value of rule 4, °C", "room rule"),
        ("glass value of rule 4 (from its room value), °C", "glass rule"),
    ]
    for label, name in rows:
        v = p[name]
        print(f"  {label:<53}{np.mean(v):7.2f} [{np.min(v):6.2f}, {np.max(v):6.2f}]")

    for noisy in (False, True):
        print()
        what = f"sensors ±{NOISE:g} K (uniform noise)" if noisy else "exact sensors"
        print(f"RMSE (K) against the simulation, {what}: mean over layouts [p90]")
        print(f"  {'':<38}{'---- window closed ----':^30}{'----- window open -----':^30}")
        print(f"  {'rule':<38}" + f"{'all air':^15}{'<=1 m int. wall':^15}" * 2)
        for r, name in enumerate(RULES):
            cells = [
                _stat(results.rules[(noisy, window_open, r, region)])
                for window_open in (False, True)
                for region in (0, 1)
            ]
            print(f"  {name:<38}" + "".join(f"{c:^15}" for c in cells))

    def mean_rule(window_open: bool, r: int, region: int) -> float:
        return _mean(results.rules[(False, window_open, r, region)])

    geodesic_closed = mean_rule(False, 2, 0)
    boundary_closed = mean_rule(False, 3, 0)
    geodesic_open = mean_rule(True, 2, 0)
    boundary_open = mean_rule(True, 3, 0)
    euclid_wall = mean_rule(False, 0, 1)
    geodesic_wall = mean_rule(False, 2, 1)
    euclid_wall_open = mean_rule(True, 0, 1)
    geodesic_wall_open = mean_rule(True, 2, 1)
    plain_wall = mean_rule(False, 1, 1)
    checks = [
        (
            "(a) closed, all air: window boundary at most 10 % worse than geodesic indoor-only",
            boundary_closed <= 1.10 * geodesic_closed,
            f"{boundary_closed:.3f} vs {geodesic_closed:.3f} K "
            f"({100 * (boundary_closed / geodesic_closed - 1):+.1f} %)",
        ),
        (
            "(b) open, all air: window boundary better than geodesic indoor-only",
            boundary_open < geodesic_open,
            f"{boundary_open:.3f} vs {geodesic_open:.3f} K "
            f"({100 * (boundary_open / geodesic_open - 1):+.1f} %)",
        ),
        (
            "(c) closed, <=1 m of the interior wall: geodesic (rule 3) >= 30 % better than "
            "Euclidean",
            geodesic_wall <= 0.70 * euclid_wall,
            f"{geodesic_wall:.3f} vs {euclid_wall:.3f} K "
            f"({100 * (1 - geodesic_wall / euclid_wall):.1f} % better; window open: "
            f"{100 * (1 - geodesic_wall_open / euclid_wall_open):.1f} %; every sensor in full "
            f"(rule 2), closed: {100 * (1 - plain_wall / euclid_wall):.1f} %)",
        ),
    ]
    print()
    print("Checks (exact sensors, means over layouts):")
    for label, ok, detail in checks:
        print(f"  {'PASS' if ok else 'FAIL'}  {label}")
        print(f"        {detail}")

    print()
    print("Closed-window gain sweep (rule 4, window closed): RMSE (K), mean over layouts")
    print(f"  {'':<14}{'--- exact sensors ---':^28}{f'--- sensors ±{NOISE:g} K ---':^28}")
    print(f"  {'gain':<14}" + f"{'all air':^14}{'<=1 m window':^14}" * 2)
    best = {
        (noisy, region): min(
            range(len(GAINS)), key=lambda gi: _mean(results.sweep[(noisy, gi, region)])
        )
        for noisy in (False, True)
        for region in (0, 1)
    }
    for gi, gain in enumerate(GAINS):
        label = "0 (no window)" if gain == 0.0 else f"{gain:g}"
        cells = [
            f"{_mean(results.sweep[(noisy, gi, region)]):.3f}"
            + ("*" if best[(noisy, region)] == gi else " ")
            for noisy in (False, True)
            for region in (0, 1)
        ]
        mark = "   <- CLOSED_GAIN" if gain == CLOSED_GAIN else ""
        print(f"  {label:<14}" + "".join(f"{c:^14}" for c in cells) + mark)
    print("  * = lowest in its column")

    report_room_sweep(results)
    return all(ok for _, ok, _ in checks)


def report_room_sweep(results: Results) -> None:
    """Print the other-room gain sweep."""
    print()
    print("Other-room gain sweep (rule 3, exact sensors): RMSE (K), mean over layouts")
    print(f"  {'':<14}{'---- window closed ----':^28}{'----- window open -----':^28}")
    print(f"  {'gain':<14}" + f"{'all air':^14}{'<=1 m int. wall':^14}" * 2)
    lowest = {
        (window_open, region): min(
            range(len(ROOM_GAINS)),
            key=lambda gi: _mean(results.room_sweep[(False, window_open, gi, region)]),
        )
        for window_open in (False, True)
        for region in (0, 1)
    }
    for gi, room_gain in enumerate(ROOM_GAINS):
        label = "1 (in full)" if room_gain == 1.0 else f"{room_gain:g}"
        cells = [
            f"{_mean(results.room_sweep[(False, window_open, gi, region)]):.3f}"
            + ("*" if lowest[(window_open, region)] == gi else " ")
            for window_open in (False, True)
            for region in (0, 1)
        ]
        mark = "   <- OTHER_ROOM_GAIN" if room_gain == OTHER_ROOM_GAIN else ""
        print(f"  {label:<14}" + "".join(f"{c:^14}" for c in cells) + mark)
    print("  * = lowest in its column")


def parse_args(argv: Sequence[str] | None) -> argparse.Namespace:
    """The command line."""
    parser = argparse.ArgumentParser(
        description="RMSE of the interpolation rules against a simulated two-room temperature "
        "field, window closed and open (the model is described in the module's docstring). "
        "Exit status 1 when a check fails."
    )
    parser.add_argument("--layouts", type=int, default=40, help="number of layouts (default 40)")
    parser.add_argument("--seed", type=int, default=1, help="seed of the layouts (default 1)")
    parser.add_argument(
        "--cell", type=float, default=0.05, help="grid cell size in metres (default 0.05)"
    )
    parser.add_argument(
        "--air-conductivity",
        type=float,
        default=AIR_CONDUCTIVITY,
        help=f"effective conductivity of the mixed room air, W/mK (default {AIR_CONDUCTIVITY:g})",
    )
    args = parser.parse_args(argv)
    if args.layouts < 1:
        parser.error("--layouts must be at least 1")
    if not 0.01 <= args.cell <= 0.2:
        parser.error("--cell must be between 0.01 and 0.2 m")
    if args.air_conductivity <= WALL_CONDUCTIVITY:
        parser.error(f"--air-conductivity must be above the wall's {WALL_CONDUCTIVITY:g} W/mK")
    return args


def main(argv: Sequence[str] | None = None) -> int:
    """Run the benchmark; exit status 1 when a check fails."""
    args = parse_args(argv)
    started = time.perf_counter()
    results = run(args.layouts, args.seed, args.cell, args.air_conductivity)
    ok = report(results, args)
    print(f"took {time.perf_counter() - started:.1f} s", file=sys.stderr)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
