"""Geodesic distance fields against analytic shortest paths on small grids.

The scenes are extruded floor plans: obstacles are boxes spanning the grid's full height, so
the exact geodesic distance is sqrt(L**2 + dy**2) with L the shortest path in the floor plan
(X, Z) around the obstacles' rectangles, found here from a visibility graph of their corners.
"""

from __future__ import annotations

import heapq
import math
from pathlib import Path

import numpy as np
import pytest
from numpy.typing import NDArray

from roomcanvas_preprocess.distance import (
    ALGORITHM_VERSION,
    geodesic_distance_field,
    outside_distance_field,
    voxel_centres,
)
from roomcanvas_preprocess.fieldcache import FieldCache, field_key, grid_digest, sensor_fields

H = 0.1  # voxel size, metres
type Rect = tuple[float, float, float, float]  # x0, z0, x1, z1 in metres


def plan_grid(
    nx: int, ny: int, nz: int, blocked_cells: list[tuple[int, int, int, int]]
) -> tuple[NDArray[np.bool_], list[Rect]]:
    """Grid [z, y, x] with full-height blocked boxes given as (i0, k0, i1, k1) voxel ranges
    (end exclusive), and the same boxes as metre rectangles (x0, z0, x1, z1)."""
    blocked = np.zeros((nz, ny, nx), dtype=np.bool_)
    size_x, size_z = nx * H, nz * H
    # the grid's outside is solid too: a frame around it, and boxes touching the grid's edge
    # extend into the frame so that no path squeezes between them along the edge
    rects: list[Rect] = [
        (-1.0, -1.0, 0.0, size_z + 1.0),
        (size_x, -1.0, size_x + 1.0, size_z + 1.0),
        (-1.0, -1.0, size_x + 1.0, 0.0),
        (-1.0, size_z, size_x + 1.0, size_z + 1.0),
    ]
    for i0, k0, i1, k1 in blocked_cells:
        blocked[k0:k1, :, i0:i1] = True
        x0, z0 = (-1.0 if i0 == 0 else i0 * H), (-1.0 if k0 == 0 else k0 * H)
        x1, z1 = (size_x + 1 if i1 == nx else i1 * H), (size_z + 1 if k1 == nz else k1 * H)
        rects.append((x0, z0, x1, z1))
    return blocked, rects


def segment_clear(
    p: NDArray[np.float64], q: NDArray[np.float64], rects: list[Rect]
) -> NDArray[np.bool_]:
    """Do segments p[i] -> q (points (n, 2) x, z; q (2,) or (n, 2)) miss every rectangle's
    interior? Liang-Barsky clipping against each rectangle shrunk by 1e-9 m."""
    q = np.broadcast_to(q, p.shape)
    d = q - p
    clear = np.ones(p.shape[0], dtype=np.bool_)
    eps = 1e-9
    for x0, z0, x1, z1 in rects:
        t0: NDArray[np.float64] = np.zeros(p.shape[0])
        t1: NDArray[np.float64] = np.ones(p.shape[0])
        inside = np.ones(p.shape[0], dtype=np.bool_)
        for axis, lo, hi in ((0, x0 + eps, x1 - eps), (1, z0 + eps, z1 - eps)):
            for num, den in ((p[:, axis] - lo, -d[:, axis]), (hi - p[:, axis], d[:, axis])):
                parallel = np.abs(den) < 1e-15
                inside &= ~(parallel & (num < 0))
                with np.errstate(divide="ignore", invalid="ignore"):
                    t = num / den
                entering = ~parallel & (den < 0)
                leaving = ~parallel & (den > 0)
                t0 = np.where(entering, np.maximum(t0, t), t0)
                t1 = np.where(leaving, np.minimum(t1, t), t1)
        clear &= ~(inside & (t0 < t1))
    return clear


def plan_distances(
    source: NDArray[np.float64], targets: NDArray[np.float64], rects: list[Rect]
) -> NDArray[np.float64]:
    """Shortest floor-plan path lengths (x, z) from source (2,) to targets (n, 2) around rects."""
    corners = [
        np.array(c) for x0, z0, x1, z1 in rects for c in ((x0, z0), (x0, z1), (x1, z0), (x1, z1))
    ]
    nodes = [source, *corners]
    # Dijkstra from the source over the corners' visibility graph
    best = [math.inf] * len(nodes)
    best[0] = 0.0
    queue = [(0.0, 0)]
    while queue:
        d, a = heapq.heappop(queue)
        if d > best[a]:
            continue
        for b in range(len(nodes)):
            if b == a:
                continue
            if segment_clear(nodes[a][None, :], nodes[b], rects)[0]:
                nd = d + float(np.linalg.norm(nodes[a] - nodes[b]))
                if nd < best[b] - 1e-12:
                    best[b] = nd
                    heapq.heappush(queue, (nd, b))
    out: NDArray[np.float64] = np.full(targets.shape[0], np.inf)
    for node, base in zip(nodes, best, strict=True):
        if math.isinf(base):
            continue
        visible = segment_clear(targets, node, rects)
        via = base + np.linalg.norm(targets - node, axis=1)
        out = np.where(visible, np.minimum(out, via), out)
    return out


def exact_field(
    blocked: NDArray[np.bool_], rects: list[Rect], source: tuple[float, float, float]
) -> NDArray[np.float64]:
    """Exact geodesic distances (metres) to every voxel centre of an extruded plan grid."""
    centres = voxel_centres(blocked.shape, H, (0.0, 0.0, 0.0)).reshape(-1, 3)
    plan = plan_distances(np.array([source[0], source[2]]), centres[:, [0, 2]], rects)
    out = np.sqrt(plan**2 + (centres[:, 1] - source[1]) ** 2).reshape(blocked.shape)
    out[blocked] = np.inf
    return out


def relative_errors(field: NDArray[np.float32], exact: NDArray[np.float64]) -> NDArray[np.float64]:
    """Relative errors at free voxels more than one voxel from the source."""
    use = np.isfinite(exact) & (exact > 1.5 * H)
    return np.asarray(np.abs(field[use] - exact[use]) / exact[use])


def test_straight_corridor_is_euclidean() -> None:
    blocked, rects = plan_grid(40, 3, 5, [(0, 0, 40, 1), (0, 4, 40, 5)])
    source = (0.23, 0.17, 0.26)
    field = geodesic_distance_field(blocked, H, source)
    exact = exact_field(blocked, rects, source)
    assert np.isinf(field[blocked]).all()
    assert np.abs(field[~blocked] - exact[~blocked]).max() < 1e-5
    # the far end of the corridor, straight down its axis
    assert field[2, 1, 39] == pytest.approx(math.dist(source, (3.95, 0.15, 0.25)), abs=1e-5)


def test_l_shaped_room_bends_at_the_inner_corner() -> None:
    # L: the full grid minus the block x >= 1.2 m, z >= 1.0 m; source in the lower arm
    blocked, rects = plan_grid(24, 4, 22, [(12, 10, 24, 22)])
    source = (2.03, 0.21, 0.37)
    field = geodesic_distance_field(blocked, H, source)
    exact = exact_field(blocked, rects, source)
    corner = np.array([1.2, 1.0])
    # a voxel deep in the upper arm: leg to the corner plus leg from it (with the height unfolded)
    t = (0.55, 0.35, 1.95)
    legs = math.dist((source[0], source[2]), corner) + math.dist(corner, (t[0], t[2]))
    assert field[19, 3, 5] == pytest.approx(math.hypot(legs, t[1] - source[1]), rel=0.01)
    errors = relative_errors(field, exact)
    assert errors.mean() < 3e-3
    assert np.percentile(errors, 95) < 0.01
    assert errors.max() < 0.04
    # in sight of the source (the lower arm) the distance is the straight line
    lower_arm = (~blocked) & (np.arange(22)[:, None, None] < 10)
    centres = voxel_centres(blocked.shape, H, (0.0, 0.0, 0.0))
    straight = np.linalg.norm(centres - np.array(source), axis=-1)
    assert np.abs(field[lower_arm] - straight[lower_arm]).max() < 1e-5


def test_two_rooms_joined_by_a_door() -> None:
    # a 0.2 m wall at x = 1.5 .. 1.7 m with a 0.5 m door at z = 0.8 .. 1.3 m
    blocked, rects = plan_grid(32, 3, 24, [(15, 0, 17, 8), (15, 13, 17, 24)])
    source = (0.41, 0.12, 0.33)
    field = geodesic_distance_field(blocked, H, source)
    exact = exact_field(blocked, rects, source)
    far_room = np.zeros_like(blocked)
    far_room[:, :, 17:] = True
    far_room &= ~blocked
    errors = np.abs(field[far_room] - exact[far_room]) / exact[far_room]
    assert errors.mean() < 5e-3
    assert np.percentile(errors, 95) < 0.015
    own_room = (~blocked) & (np.arange(32) < 15)
    assert np.abs(field[own_room] - exact[own_room]).max() < 1e-5
    # through the door, never through the wall: beyond the wall opposite the source it is far
    # longer than the straight line
    assert field[2, 1, 18] > 1.3 * math.dist(source, (1.85, 0.15, 0.25))


def test_closed_room_is_unreachable() -> None:
    # a sealed box (walls of one voxel) in the middle of a free grid
    blocked = np.zeros((12, 6, 12), dtype=np.bool_)
    blocked[3:9, :, 3:9] = True
    blocked[4:8, 1:5, 4:8] = False  # the sealed room's air
    field = geodesic_distance_field(blocked, H, (0.05, 0.25, 0.05))
    assert np.isinf(field[4:8, 1:5, 4:8]).all()
    assert np.isinf(field[blocked]).all()
    outside = ~blocked
    outside[4:8, 1:5, 4:8] = False
    assert np.isfinite(field[outside]).all()
    # and from inside, nothing outside is reachable
    inner = geodesic_distance_field(blocked, H, (0.55, 0.25, 0.55))
    assert np.isfinite(inner[4:8, 1:5, 4:8]).all()
    assert np.isinf(inner[outside]).all()


def test_sensor_next_to_a_wall() -> None:
    # a room with a wall at x < 0.3 m; the sensor 2 cm in front of it
    blocked = np.zeros((10, 8, 14), dtype=np.bool_)
    blocked[:, :, :3] = True
    source = (0.32, 0.41, 0.47)
    field = geodesic_distance_field(blocked, H, source)
    centres = voxel_centres(blocked.shape, H, (0.0, 0.0, 0.0))
    straight = np.linalg.norm(centres - np.array(source), axis=-1)
    assert np.abs(field[~blocked] - straight[~blocked]).max() < 1e-5
    assert np.isinf(field[blocked]).all()


def test_sensor_inside_a_wall_moves_to_the_nearest_free_voxel() -> None:
    blocked = np.zeros((6, 6, 10), dtype=np.bool_)
    blocked[:, :, :3] = True
    field = geodesic_distance_field(blocked, H, (0.28, 0.25, 0.35))  # in the wall voxel x = 2
    assert field[3, 2, 3] == 0.0
    assert field[3, 2, 8] == pytest.approx(0.5, abs=1e-6)


def test_outside_field_measures_to_the_window_surface() -> None:
    # a room whose whole wall at x >= 1.0 m is a (blocked) window; a second, free opening
    blocked = np.zeros((8, 5, 12), dtype=np.bool_)
    blocked[:, :, 10:] = True
    openings = np.zeros_like(blocked)
    openings[:, :, 10] = True
    field = outside_distance_field(blocked, H, openings)
    centres = voxel_centres(blocked.shape, H, (0.0, 0.0, 0.0))
    expected = 1.0 - centres[..., 0]
    assert np.abs(field[~blocked] - expected[~blocked]).max() < 1e-5
    assert np.isinf(field[blocked]).all()

    free_source = np.zeros_like(blocked)
    free_source[4, 2, 2] = True
    near = outside_distance_field(blocked, H, free_source | openings)
    assert near[4, 2, 2] == 0.0
    assert near[4, 2, 5] == pytest.approx(min(0.3, 1.0 - 0.55), abs=1e-6)


def test_rejects_bad_input() -> None:
    with pytest.raises(ValueError, match="3D"):
        geodesic_distance_field(np.zeros((4, 4), dtype=np.bool_), H, (0.1, 0.1, 0.1))
    with pytest.raises(TypeError):
        geodesic_distance_field(np.zeros((4, 4, 4), dtype=np.uint8), H, (0.1, 0.1, 0.1))
    with pytest.raises(ValueError, match="outside the grid"):
        geodesic_distance_field(np.zeros((4, 4, 4), dtype=np.bool_), H, (0.1, 0.1, 0.9))
    with pytest.raises(ValueError, match="solid"):
        geodesic_distance_field(np.ones((6, 6, 6), dtype=np.bool_), H, (0.3, 0.3, 0.3))


def test_origin_shifts_the_source() -> None:
    blocked = np.zeros((4, 4, 8), dtype=np.bool_)
    origin = (10.0, -1.0, 3.0)
    a = geodesic_distance_field(blocked, H, (10.05, -0.95, 3.05), origin)
    b = geodesic_distance_field(blocked, H, (0.05, 0.05, 0.05))
    np.testing.assert_allclose(a, b, atol=1e-6)


def test_field_cache_key_covers_the_algorithm_version(monkeypatch: pytest.MonkeyPatch) -> None:
    from roomcanvas_preprocess import fieldcache

    grid = grid_digest(np.zeros((2, 2, 2), dtype=np.bool_), H)
    before = field_key(grid, (0.05, 0.05, 0.05))
    monkeypatch.setattr(fieldcache, "ALGORITHM_VERSION", ALGORITHM_VERSION + "-next")
    assert field_key(grid, (0.05, 0.05, 0.05)) != before


def test_field_cache_hits_and_misses(tmp_path: Path) -> None:
    blocked = np.zeros((4, 4, 8), dtype=np.bool_)
    blocked[:, :, 3] = True
    blocked[1, 1, 3] = False
    cache = FieldCache(tmp_path / "fields")
    grid = grid_digest(blocked, H)
    calls: list[tuple[float, float, float]] = []

    def compute(source: tuple[float, float, float]) -> NDArray[np.float32]:
        calls.append(source)
        return geodesic_distance_field(blocked, H, source)

    a, b = (0.05, 0.05, 0.05), (0.75, 0.05, 0.05)
    first = cache.get_or_compute(field_key(grid, a), lambda: compute(a))
    again = cache.get_or_compute(field_key(grid, a), lambda: compute(a))
    assert calls == [a]
    np.testing.assert_array_equal(first, again)
    cache.get_or_compute(field_key(grid, b), lambda: compute(b))
    assert calls == [a, b]  # another sensor: its own field only
    # the key covers the grid, its geometry, the source and the algorithm version
    changed = blocked.copy()
    changed[0, 0, 0] = True
    keys = {
        field_key(grid, a),
        field_key(grid, b),
        field_key(grid_digest(changed, H), a),
        field_key(grid_digest(blocked, 0.2), a),
        field_key(grid_digest(blocked, H, (1.0, 0.0, 0.0)), a),
        field_key(grid, blocked),
    }
    assert len(keys) == 6
    assert cache.get(field_key(grid_digest(changed, H), a)) is None
    # a damaged entry is a miss, not an error
    (tmp_path / "fields" / f"{field_key(grid, b)}.npy").write_bytes(b"not an array")
    assert cache.get(field_key(grid, b)) is None
    with pytest.raises(ValueError, match="hex"):
        cache.get("../escape")


def test_random_clutter_reaches_exactly_the_connected_air_and_never_beats_a_straight_line() -> None:
    import scipy.ndimage as ndi

    rng = np.random.default_rng(4)
    for _ in range(200):
        shape = (int(rng.integers(1, 12)), int(rng.integers(1, 12)), int(rng.integers(1, 12)))
        blocked = rng.random(shape) < rng.uniform(0.0, 0.5)
        free = np.argwhere(~blocked)
        if free.size == 0:
            continue
        k, j, i = free[rng.integers(len(free))]
        x, y, z = (float((c + rng.uniform(0.1, 0.9)) * H) for c in (i, j, k))
        source = (x, y, z)
        field = geodesic_distance_field(blocked, H, source)
        labels, _ = ndi.label(~blocked)  # face-connected air
        np.testing.assert_array_equal(np.isfinite(field), labels == labels[k, j, i])
        straight = np.linalg.norm(voxel_centres(shape, H, (0.0, 0.0, 0.0)) - source, axis=-1)
        reached = np.isfinite(field)
        assert (field[reached] >= straight[reached] - 1e-5).all()
        openings = rng.random(shape) < 0.05
        outside = outside_distance_field(blocked, H, openings)
        assert np.isinf(outside[blocked]).all()


def test_sensor_fields_in_parallel_use_the_cache(tmp_path: Path) -> None:
    blocked = np.zeros((6, 5, 9), dtype=np.bool_)
    blocked[:, :, 4] = True
    blocked[2:4, :3, 4] = False
    sources = {"a": (0.15, 0.15, 0.15), "b": (0.75, 0.35, 0.45), "c": (0.25, 0.45, 0.55)}
    cache = FieldCache(tmp_path)
    fields = sensor_fields(blocked, H, sources, cache=cache, max_workers=2)
    assert fields.keys() == sources.keys()
    for sensor, source in sources.items():
        np.testing.assert_array_equal(fields[sensor], geodesic_distance_field(blocked, H, source))
    assert len(list(tmp_path.glob("*.npy"))) == 3
    # a moved sensor: one new field, the others from the cache
    moved = dict(sources, b=(0.65, 0.35, 0.45))
    again = sensor_fields(blocked, H, moved, cache=cache)
    assert len(list(tmp_path.glob("*.npy"))) == 4
    np.testing.assert_array_equal(again["a"], fields["a"])
    assert not np.array_equal(again["b"], fields["b"])
