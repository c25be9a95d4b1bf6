"""The occupancy grid and the distance fields built on it: what is solid, what is air, and where
the fields reach (small plans, and the example home)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import shapely
from numpy.typing import NDArray
from scipy.spatial import cKDTree

from custom_components.roomcanvas.distance_fields import DistanceFields
from roomcanvas_preprocess.atlas import encode_distances
from roomcanvas_preprocess.bundle import BuildResult, Checked, build
from roomcanvas_preprocess.distance import outside_distance_field
from roomcanvas_preprocess.extrude import build_model
from roomcanvas_preprocess.fieldcache import FieldCache
from roomcanvas_preprocess.openings import PlacedOpening, leaf_footprint
from roomcanvas_preprocess.voxelize import (
    MARGIN_VOXELS,
    VoxelGrid,
    outside_sources,
    voxelize,
)

from .conftest import example_plan_path
from .plans import checked, problems_of, two_rooms, write_plan

S = 0.1  # voxel size (metres) of these tests


def grid_of(
    tmp_path: Path, plan: dict[str, Any], voxel_size: float = S
) -> tuple[Checked, VoxelGrid]:
    """Check a plan and voxelize it."""
    found = checked(write_plan(tmp_path, plan))
    model = build_model(found.plan, found.segments, found.openings)
    return found, voxelize(found.plan, found.segments, found.openings, model, voxel_size)


def index(grid: VoxelGrid, x: float, y: float, height: float) -> tuple[int, int, int]:
    """[k, j, i] of the voxel whose centre is nearest plan (x, y) at a height above the ground."""
    k = int(np.abs(grid.plan_y() - y).argmin())
    j = int(np.abs(grid.heights() - height).argmin())
    i = int(np.abs(grid.plan_x() - x).argmin())
    return (k, j, i)


def centres_xy(grid: VoxelGrid) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Plan x and y of the voxel centres as (nz, nx) arrays."""
    x, y = np.meshgrid(grid.plan_x(), grid.plan_y())
    return x, y


def opening(found: Checked, ident: str) -> PlacedOpening:
    return next(o for o in found.openings if o.id == ident)


def across(grid: VoxelGrid, placed: PlacedOpening, along: float, height: float) -> list[bool]:
    """Blocked flags of the voxels on a line across an opening's wall (metres from its start)."""
    half = placed.segment.thickness / 2
    steps = np.arange(-half - 2 * S, half + 2 * S + 1e-9, S / 2).tolist()
    cells = {index(grid, *placed.point(along, t), height) for t in steps}
    return [bool(grid.blocked[c]) for c in sorted(cells)]


def test_door_opening_is_free_and_the_wall_beside_it_is_blocked(tmp_path: Path) -> None:
    found, grid = grid_of(tmp_path, two_rooms())
    door = opening(found, "door")
    floor = found.plan.levels[0].elevation
    middle = (door.start + door.end) / 2
    for height in np.arange(floor + S / 2, floor + door.lintel - S, S).tolist():
        assert not any(across(grid, door, middle, height)), f"door blocked at {height:.2f} m"
        assert all(across(grid, door, door.start - 0.3, height)[2:-2]), "the wall beside it"
    above = floor + door.lintel + S
    assert any(across(grid, door, middle, above)), "the wall above the door"
    # the free width through the wall: the clear width less the frames, within a voxel each side
    wall_centre = [
        index(grid, *door.point(t), floor + 1.0) for t in np.arange(0, 3, S / 4).tolist()
    ]
    free = {c for c in wall_centre if not grid.blocked[c]}
    assert door.width - 2 * 0.05 - 3 * S <= len(free) * S <= door.width


def test_passage_is_free_across_its_whole_span(tmp_path: Path) -> None:
    plan = two_rooms()
    plan["openings"][0]["type"] = "passage"
    found, grid = grid_of(tmp_path, plan)
    passage = opening(found, "door")
    floor = found.plan.levels[0].elevation
    cut = passage.cut()
    x, y = centres_xy(grid)
    inside = shapely.contains_xy(cut, x, y)
    heights = grid.heights()
    rows = (heights > floor) & (heights < floor + passage.lintel)
    assert inside.sum() >= 9 and rows.sum() >= 20
    columns = grid.blocked.transpose(0, 2, 1)[inside]  # (voxels in the cut, heights)
    assert not columns[:, rows].any()


def indoor_side(found: Checked, placed: PlacedOpening) -> int:
    """+1 when the indoor room is on the left of the opening's wall segment, else -1."""
    return placed.indoor_side({room.id: room.outdoor for room in found.plan.rooms})


def test_closed_window_blocks_the_way_out_but_its_reveal_is_air(tmp_path: Path) -> None:
    found, grid = grid_of(tmp_path, two_rooms())
    window = opening(found, "window")
    side = indoor_side(found, window)
    floor = found.plan.levels[0].elevation
    middle = (window.start + window.end) / 2
    line = across(grid, window, middle, floor + (window.sill + window.lintel) / 2)
    assert any(line), "the glass"
    assert not all(line), "the reveal in front of the glass"
    assert all(across(grid, window, middle, floor + window.sill - S)[2:-2]), "the wall below"
    # Nothing gets out: the only openings are the window (closed) and a door between the rooms.
    result = build(write_plan(tmp_path, two_rooms()))
    assert result.grid is not None
    assert np.array_equal(result.grid.blocked, grid.blocked)
    field = result.distance_fields["s-a"]
    assert np.isinf(field[index(grid, *window.point(middle, -side * 0.65), floor + 1.25)])
    assert np.isfinite(field[index(grid, *window.point(middle, side * 0.65), floor + 1.25)])


def test_room_air_is_free_and_slabs_are_blocked(tmp_path: Path) -> None:
    found, grid = grid_of(tmp_path, two_rooms())
    level = found.plan.levels[0]
    floor, ceiling = level.elevation, level.elevation + level.height
    walls = shapely.union_all([s.footprint() for s in found.segments])
    leaves = shapely.union_all([leaf_footprint(o) for o in found.openings if o.opening.leaf])
    air = shapely.union_all([r.shape for r in found.plan.rooms]).difference(walls.buffer(S))
    air = air.difference(leaves.buffer(S))
    x, y = centres_xy(grid)
    in_air = shapely.contains_xy(air, x, y)
    heights = grid.heights()
    inside = (heights > floor + S / 2) & (heights < ceiling - S / 2)
    assert in_air.sum() > 1000
    for j in np.flatnonzero(inside):
        assert not grid.blocked[:, j, :][in_air].any(), f"air blocked at {heights[j]:.2f} m"
    outline = shapely.union_all([r.shape for r in found.plan.rooms])
    under = shapely.contains_xy(outline, x, y)
    slab_rows = np.flatnonzero(
        ((heights < floor) & (heights > floor - level.slab_thickness))
        | ((heights > ceiling) & (heights < ceiling + level.slab_thickness))
    )
    assert len(slab_rows) >= 2
    for j in slab_rows:
        assert grid.blocked[:, j, :][under].all(), f"slab open at {heights[j]:.2f} m"


def test_grid_covers_the_home_with_a_margin(tmp_path: Path) -> None:
    found, grid = grid_of(tmp_path, two_rooms())
    level = found.plan.levels[0]
    exterior = max(s.thickness for s in found.segments) / 2
    x0, y0, z0 = grid.origin
    nx, ny, nz = grid.dims
    assert grid.blocked.shape == (nz, ny, nx)
    margin = MARGIN_VOXELS * S
    assert x0 <= -exterior - margin + 1e-9 and x0 + nx * S >= 7 + exterior + margin - 1e-9
    # Z = -plan y: the grid runs from plan y = -z0 down to -z0 - nz * S
    assert -z0 >= 3 + exterior + margin - 1e-9 and -z0 - nz * S <= -exterior - margin + 1e-9
    assert y0 == pytest.approx(level.elevation - margin)
    assert y0 + ny * S >= level.elevation + level.height + margin - 1e-9
    for value in (x0, z0):
        assert value / S == pytest.approx(round(value / S)), "X and Z start on voxel multiples"
    coarse = grid_of(tmp_path, two_rooms(), voxel_size=0.2)[1]
    assert coarse.dims[0] == pytest.approx(nx / 2, abs=MARGIN_VOXELS + 1)


def test_outside_sources_are_the_glass_and_exterior_doors(tmp_path: Path) -> None:
    plan = two_rooms()
    plan["openings"].append(
        {"id": "exit", "type": "door", "wall": {"room": "b", "edge": 1}, "offset": 1, "width": 0.9}
    )
    found, grid = grid_of(tmp_path, plan)
    sources = outside_sources(grid, found.plan, found.openings)
    floor = found.plan.levels[0].elevation
    x, y = centres_xy(grid)
    window, exit_door, between = (opening(found, i) for i in ("window", "exit", "door"))
    near_window = shapely.contains_xy(window.cut(), x, y)
    near_exit = shapely.contains_xy(exit_door.cut().buffer(1e-6), x, y)
    assert not (sources & ~(near_window | near_exit)[:, None, :]).any()
    at_window = sources & near_window[:, None, :]
    at_exit = sources & near_exit[:, None, :]
    assert at_window.any() and (grid.blocked[at_window]).all(), "the glass is blocked"
    assert at_exit.any() and not grid.blocked[at_exit].any(), "the door opening is air"
    assert not sources[index(grid, *between.centre, floor + 1.0)]
    result = build(write_plan(tmp_path, plan))
    outside = result.distance_fields["outside"]
    assert (outside[at_exit] == 0).all()
    inner = window.point((window.start + window.end) / 2, indoor_side(found, window) * 0.35)
    assert outside[index(grid, *inner, floor + 1.55)] == pytest.approx(0.35, abs=S)


def test_a_room_without_doors_is_unreachable_from_the_others(tmp_path: Path) -> None:
    plan = two_rooms()
    plan["openings"] = [o for o in plan["openings"] if o["id"] != "door"]
    result = build(write_plan(tmp_path, plan))
    grid = result.grid
    assert grid is not None
    floor = 3.0
    in_a, in_b = index(grid, 2, 1.5, floor + 1.2), index(grid, 5.5, 1.5, floor + 1.2)
    fields = result.distance_fields
    assert np.isfinite(fields["s-a"][in_a]) and np.isinf(fields["s-a"][in_b])
    assert np.isfinite(fields["s-b"][in_b]) and np.isinf(fields["s-b"][in_a])


def test_a_sensor_in_a_blocked_voxel_starts_from_the_nearest_free_voxel(tmp_path: Path) -> None:
    plan = two_rooms()
    # 2.5 cm from the face of the wall between the rooms (0.12 m thick, centred on x = 4),
    # beside the door
    plan["sensors"][0]["position"] = [3.915, 0.65, 1.25]
    result = build(write_plan(tmp_path, plan))
    grid = result.grid
    assert grid is not None
    position = (3.915, 3.0 + 1.25, -0.65)
    assert grid.blocked[grid.voxel_of(position)], "the sensor's own voxel is in the wall"
    document = json.loads(result.files["bundle.json"])
    source = document["distance_volumes"]["fields"]["s-a"]["position"]
    assert source != pytest.approx(list(position))
    assert np.linalg.norm(np.subtract(source, position)) <= S
    start = grid.voxel_of((source[0], source[1], source[2]))
    assert not grid.blocked[start]
    assert result.distance_fields["s-a"][start] == 0
    fields = DistanceFields.from_description(
        document["distance_volumes"], lambda name: result.files[name]
    )
    assert fields.sample("s-a", [source])[0] == pytest.approx(0.0, abs=1e-6)


def test_moving_one_sensor_recomputes_only_its_field(tmp_path: Path) -> None:
    cache = FieldCache(tmp_path / "cache")
    path = write_plan(tmp_path, two_rooms())
    first = build(path, cache=cache)
    assert first.fields_computed == 3
    again = build(path, cache=cache)
    assert again.fields_computed == 0
    assert again.files == first.files
    plan = two_rooms()
    plan["sensors"][1]["position"] = [6.0, 2.0, 1.2]
    moved = build(write_plan(tmp_path, plan), cache=cache)
    assert moved.fields_computed == 1
    assert len(list((tmp_path / "cache").glob("*.npy"))) == 4
    assert np.array_equal(moved.distance_fields["s-a"], first.distance_fields["s-a"])
    assert not np.array_equal(moved.distance_fields["s-b"], first.distance_fields["s-b"])
    uncached = build(write_plan(tmp_path, plan))
    assert uncached.files == moved.files, "cached and computed fields give the same bundle"


def test_geometry_only_build_has_no_distance_volumes(tmp_path: Path) -> None:
    path = write_plan(tmp_path, two_rooms())
    quick = build(path, distances=False)
    full = build(path)
    assert sorted(quick.files) == ["bundle.json", "model.glb", "structure.gltf"]
    assert json.loads(quick.files["bundle.json"])["distance_volumes"] is None
    assert quick.files["model.glb"] == full.files["model.glb"]
    assert quick.grid is None and quick.distance_fields == {}


# The example home


def example_document(result: BuildResult) -> dict[str, Any]:
    data: dict[str, Any] = json.loads(result.files["bundle.json"])
    return data


def room_air(result: BuildResult, room: dict[str, Any]) -> NDArray[np.bool_]:
    """Free voxels [z, y, x] whose centres lie in a room's outline between floor and ceiling."""
    grid = result.grid
    assert grid is not None
    level = next(lv for lv in example_document(result)["levels"] if lv["id"] == room["level"])
    x, y = centres_xy(grid)
    inside = shapely.contains_xy(shapely.Polygon(room["polygon"]), x, y)
    heights = grid.heights()
    rows = (heights > level["elevation"]) & (heights < level["elevation"] + level["height"])
    mask = inside[:, None, :] & rows[None, :, None]
    return np.asarray(mask & ~grid.blocked)


def test_sensor_fields_reach_their_rooms_and_the_rooms_joined_by_doors(
    example_build: BuildResult,
) -> None:
    data = example_document(example_build)
    rooms = {room["id"]: room for room in data["rooms"]}
    joined: dict[str, set[str]] = {room: {room} for room in rooms}
    for entry in data["openings"]:
        left, right = entry["rooms"]
        if entry["type"] != "window" and left is not None and right is not None:
            joined[left].add(right)
            joined[right].add(left)
    for sensor in data["sensors"]:
        field = example_build.distance_fields[sensor["sensor"]]
        for room in joined[sensor["room"]]:
            air = room_air(example_build, rooms[room])
            assert air.sum() > 500
            assert np.isfinite(field[air]).all(), f"{sensor['sensor']} misses air of {room}"
        assert np.isinf(field[example_build.grid.blocked]).all()  # type: ignore[union-attr]


def centre_of(grid: VoxelGrid, cell: tuple[int, int, int]) -> NDArray[np.float64]:
    """The glTF (x, y, z) metres of a voxel's centre."""
    k, j, i = cell
    return np.array([grid.plan_x()[i], grid.heights()[j], -grid.plan_y()[k]])


def test_hall_field_reaches_the_bedroom_through_its_door(example_build: BuildResult) -> None:
    data = example_document(example_build)
    grid = example_build.grid
    assert grid is not None
    hall = np.asarray(next(s for s in data["sensors"] if s["sensor"] == "hall")["position"])
    door = next(o for o in data["openings"] if o["id"] == "bedroom-door")
    floor = data["levels"][0]["elevation"]
    height = hall[1]
    # Just behind the bedroom's wall to the hall (plan y = 4.4), 0.45 m east of the door, where
    # the straight line from the hall sensor runs through the wall.
    west, east = door["center"][0] - door["width"] / 2, door["center"][0] + door["width"] / 2
    target_index = index(grid, east + 0.45, 4.4 - 0.25, height)
    target = centre_of(grid, target_index)
    geodesic = float(example_build.distance_fields["hall"][target_index])
    straight = float(np.linalg.norm(target - hall))
    # Every path passes through the door opening: the shortest such broken line is a bound.
    along = np.linspace(west, east, 200)
    heights = np.linspace(floor, floor + door["height"], 50)
    ax, ah = np.meshgrid(along, heights)
    through = np.stack([ax.ravel(), ah.ravel(), np.full(ax.size, door["center"][2])], axis=1)
    lower = np.min(
        np.linalg.norm(through - hall, axis=1) + np.linalg.norm(through - target, axis=1)
    )
    # A path that exists (plan x, y at the sensor's height, 0.1 m clear of every corner): out of
    # the foyer past the corner of the WC wall (7.2, 5.6), through the door near its west jamb,
    # around the end of the open door leaf standing in the bedroom, to the target.
    leaf = leaf_footprint(opening(checked(example_plan_path()), "bedroom-door"))
    minx, miny, maxx, _ = leaf.bounds
    corner = 0.06 + 0.1  # half the interior wall plus clearance
    plan_path = [
        (hall[0], -hall[2]),
        (7.2 + corner, 5.6 - corner),
        (west + 0.15, 4.4),
        (minx - 0.15, miny - 0.15),
        (maxx + 0.15, miny - 0.15),
        (target[0], -target[2]),
    ]
    upper = float(np.sum(np.linalg.norm(np.diff(np.asarray(plan_path), axis=0), axis=1)))
    upper += abs(target[1] - height)  # the target's centre is half a voxel off that height
    assert geodesic > straight + 1.0, "clearly longer than the straight line through the wall"
    assert lower - S <= geodesic <= upper


def test_outside_field_is_small_at_windows_and_large_deep_inside(
    example_build: BuildResult,
) -> None:
    data = example_document(example_build)
    grid = example_build.grid
    assert grid is not None
    outside = example_build.distance_fields["outside"]
    rooms = {room["id"]: room for room in data["rooms"]}
    for entry in data["openings"]:
        if entry["type"] != "window":
            continue
        indoor = [r for r in entry["rooms"] if r is not None and not rooms[r]["outdoor"]]
        towards = np.asarray(entry["normal"]) * (1 if entry["rooms"][0] == indoor[0] else -1)
        inner = np.asarray(entry["center"]) + towards * 0.45  # into the room, past the reveal
        k, j, i = grid.voxel_of((float(inner[0]), float(inner[1]), float(inner[2])))
        assert not grid.blocked[k, j, i]
        assert outside[k, j, i] <= 0.6, entry["id"]
    indoor_air = np.zeros(grid.shape, dtype=bool)
    for room in rooms.values():
        if not room["outdoor"]:
            indoor_air |= room_air(example_build, room)
    assert np.isfinite(outside[indoor_air]).all()
    assert outside[indoor_air].max() > 3.5
    floor = data["levels"][0]["elevation"]
    assert outside[index(grid, 5.0, 5.0, floor + 1.5)] > 3.0, "the middle of the hall"
    # The field enters through openings only: no voxel is nearer (in a straight line) to an
    # opening to outside than its field says.
    sources = cKDTree(centres_of(grid, np.argwhere(outside_sources_of(example_build))))
    picks = np.argwhere(indoor_air)
    nearest, _ = sources.query(centres_of(grid, picks))
    assert (outside[tuple(picks.T)] >= nearest - S).all()


def centres_of(grid: VoxelGrid, cells: NDArray[np.intp]) -> NDArray[np.float64]:
    """glTF (x, y, z) metres of the centres of voxels given as rows [k, j, i]."""
    return np.stack(
        [grid.plan_x()[cells[:, 2]], grid.heights()[cells[:, 1]], -grid.plan_y()[cells[:, 0]]],
        axis=1,
    )


def outside_sources_of(result: BuildResult) -> NDArray[np.bool_]:
    """The openings to outside of a built home (rebuilt from its plan)."""
    grid = result.grid
    assert grid is not None
    found = checked(example_plan_path())
    return outside_sources(grid, found.plan, found.openings)


def test_bundle_atlases_decode_bit_exact_with_the_integration(
    example_build: BuildResult, example_dir: Path
) -> None:
    data = example_document(example_build)
    description = data["distance_volumes"]
    fields = DistanceFields.from_description(
        description, lambda name: (example_dir / name).read_bytes()
    )
    sensors = [s["sensor"] for s in data["sensors"]]
    assert set(fields.fields) == {*sensors, "outside"} == set(example_build.distance_fields)
    for field_id, values in example_build.distance_fields.items():
        decoded = fields.fields[field_id].values
        assert decoded.dtype == np.uint16
        assert np.array_equal(decoded, encode_distances(values)), field_id
    nx, ny, nz = example_build.grid.dims  # type: ignore[union-attr]
    assert description["grid"]["dims"] == [nx, ny, nz]
    assert description["grid"]["origin"] == list(example_build.grid.origin)  # type: ignore[union-attr]


def test_example_distance_payload_is_smaller_than_the_papers(example_build: BuildResult) -> None:
    stats = example_build.statistics
    images = [i["file"] for i in example_document(example_build)["distance_volumes"]["images"]]
    payload = sum(len(example_build.files[name]) for name in images)
    assert stats["distance_payload_bytes"] == payload
    per_field = payload / (stats["distance_voxels"] * stats["distance_fields"])
    assert per_field == pytest.approx(stats["distance_bytes_per_voxel_per_field"], abs=1e-4)
    assert per_field < 0.34


def test_balcony_railing_is_a_solid_voxel_layer(example_build: BuildResult) -> None:
    grid = example_build.grid
    assert grid is not None
    floor = example_document(example_build)["levels"][0]["elevation"]
    # The railing (6 cm) runs along plan y = -1.6; it is 1 m high.
    offsets = np.arange(-0.1, 0.11, 0.05).tolist()
    column = [index(grid, 7.0, -1.6 + d, floor + 0.5) for d in offsets]
    assert any(grid.blocked[c] for c in column)
    above = [index(grid, 7.0, -1.6 + d, floor + 1.3) for d in offsets]
    assert not any(grid.blocked[c] for c in above)


def test_the_outside_id_names_the_outside_field(tmp_path: Path) -> None:
    plan = two_rooms()
    plan["sensors"][1]["id"] = "outside"
    assert any("sensor id 'outside'" in p.message for p in problems_of(write_plan(tmp_path, plan)))
    plan["sensors"][1].update(outdoor=True, position=[2.0, -1.0, 1.2])
    result = build(write_plan(tmp_path, plan))
    volumes = json.loads(result.files["bundle.json"])["distance_volumes"]
    assert set(volumes["fields"]) == {"s-a", "outside"}
    assert volumes["fields"]["outside"]["position"] is None
    grid = result.grid
    assert grid is not None
    # the grid covers the outdoor sensor, and the outside field is the one from the openings
    assert grid.plan_y().min() < -1.0
    found = checked(write_plan(tmp_path, plan))
    sources = outside_sources(grid, found.plan, found.openings)
    expected = outside_distance_field(grid.blocked, grid.voxel_size, sources)
    assert np.array_equal(result.distance_fields["outside"], expected)


def turned_two_rooms(degrees: float) -> dict[str, Any]:
    """The two-room plan drawn turned by ``degrees`` (counter-clockwise about the origin)."""
    plan = two_rooms()
    c, s = np.cos(np.radians(degrees)), np.sin(np.radians(degrees))

    def turn(point: list[float]) -> list[float]:
        x, y = point[0], point[1]
        return [round(float(x * c - y * s), 4), round(float(x * s + y * c), 4), *point[2:]]

    for room in plan["rooms"]:
        room["polygon"] = [turn(p) for p in room["polygon"]]
    for sensor in plan["sensors"]:
        sensor["position"] = turn(sensor["position"])
    return plan


@pytest.mark.parametrize("degrees", [30.0, 45.0])
def test_slanted_walls_and_windows_do_not_leak(tmp_path: Path, degrees: float) -> None:
    plan = turned_two_rooms(degrees)
    result = build(write_plan(tmp_path, plan))
    grid = result.grid
    assert grid is not None
    sensor_b = plan["sensors"][1]["position"]
    in_b = index(grid, sensor_b[0], sensor_b[1], 3.0 + 1.2)
    assert np.isfinite(result.distance_fields["s-a"][in_b]), "through the slanted door"
    # nothing leaves the closed home: every reached voxel lies inside the outline's walls
    outline = shapely.union_all([shapely.Polygon(r["polygon"]) for r in plan["rooms"]])
    x, y = centres_xy(grid)
    home = shapely.contains_xy(outline.buffer(0.2), x, y)
    reached = np.isfinite(result.distance_fields["s-a"])
    assert reached.any() and not (reached & ~home[:, None, :]).any()
    plan["openings"] = [o for o in plan["openings"] if o["id"] != "door"]
    closed = build(write_plan(tmp_path, plan), distances=True)
    assert np.isinf(closed.distance_fields["s-a"][in_b]), "no way through the slanted wall"
