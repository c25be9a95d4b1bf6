"""Benchmark of the geodesic distance fields: speed, accuracy against exact paths, memory, size.

Scene: two rooms of 5.0 x 4.0 x 2.6 m (x, z, y) side by side along X, 20 cm walls, floor and
ceiling slabs, joined by one door (0.9 m wide, 2.1 m high) in the shared wall. The grid has
about 10^6 voxels at the default 0.05 m (the same scene at 0.10 m has 1.4 * 10^5 voxels).

Exact reference: a voxel in the sensor's room is at the straight-line distance (the room is a
convex box). A voxel reached through the door is at min over p1 on the door's entry rectangle
and p2 on its exit rectangle of |s - p1| + |p1 - p2| + |p2 - t|: every such path is free (both
rooms and the door tunnel are convex) and the shortest path is one of them. The minimum is
found by exact block minimisation (for one rectangle: the straight crossing when it lies inside,
else the best of its four edges in closed form by unfolding), iterated to 1e-10 m.

Printed: time per sensor for ours and for the reference implementations, the ratios, the errors
through the door (mean / 95th percentile) and in the sensor's own room (mean, beyond 3 voxels
from the sensor), the peak memory of one field in bytes per voxel (tracemalloc, and the process
peak resident set measured in a fresh child process), and the atlas size in bytes per voxel per
sensor. Times are the best wall-clock time of ``--repeat`` runs, and the CPU time of that run
(figures on a loaded machine vary; the CPU times vary less).

Second scene ("apartment"): five rooms on 8.4 x 5.6 m behind 20 cm outer and 10 cm inner walls,
joined by five doors (0.9 x 2.1 m), about 1.1 * 10^6 voxels at 0.05 m, with three sensors in
three rooms: time per sensor against dijkstra3d, and the error in the sensor's own room (the
rooms are boxes, so there the exact distance is the straight line).

Reference implementations, installed only for benchmarking (not in any requirements file, and
best in a virtual environment of their own, so that the project's stays as it is):

    python3.13 -m venv .venv-bench && .venv-bench/bin/pip install dijkstra3d numpy pillow setuptools
    (cd preprocess && ../.venv-bench/bin/python setup.py build_ext --inplace)   # the kernel, for it
    apt-get install -y patchelf && .venv-bench/bin/pip install scikit-fmm   # builds from source

Run from the repository root (the benchmark needs numpy, Pillow and the kernel only):

    PYTHONPATH=preprocess/src .venv-bench/bin/python preprocess/benchmarks/distance_fields.py \
        [--voxel-size 0.05] [--repeat 3]

or with .venv/bin/python when the references are not needed.
"""

from __future__ import annotations

import argparse
import importlib.util
import multiprocessing
import time
import tracemalloc
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from roomcanvas_preprocess.atlas import encode_atlases, encode_distances
from roomcanvas_preprocess.distance import geodesic_distance_field, outside_distance_field

WALL = 0.2
ROOM_X, ROOM_Z, ROOM_Y = 5.0, 4.0, 2.6
DOOR_Z = (1.6, 2.5)  # the door's width along Z
DOOR_Y = (WALL, WALL + 2.1)  # from the floor up
SENSORS: tuple[tuple[float, float, float], ...] = (
    (1.37, 1.13, 3.21),
    (3.94, 1.71, 0.83),
    (4.61, 0.62, 2.77),
)

type Vec = NDArray[np.float64]


@dataclass(frozen=True)
class Scene:
    """The benchmark scene: blocked[z, y, x], metres, origin (0, 0, 0)."""

    blocked: NDArray[np.bool_]
    voxel_size: float
    wall_x: tuple[float, float]  # the shared wall's faces along X
    room_a: tuple[Vec, Vec]  # min and max corners (x, y, z) of the free box
    room_b: tuple[Vec, Vec]


def build_scene(voxel_size: float) -> Scene:
    """Voxelise the two-room scene at ``voxel_size`` metres (voxel centres inside solids)."""
    size_x = 3 * WALL + 2 * ROOM_X
    size_y = 2 * WALL + ROOM_Y
    size_z = 2 * WALL + ROOM_Z
    nx, ny, nz = (round(s / voxel_size) for s in (size_x, size_y, size_z))
    cx = (np.arange(nx) + 0.5) * voxel_size
    cy = (np.arange(ny) + 0.5) * voxel_size
    cz = (np.arange(nz) + 0.5) * voxel_size
    z, y, x = np.meshgrid(cz, cy, cx, indexing="ij", sparse=True)
    a0, a1 = WALL, WALL + ROOM_X
    b0, b1 = a1 + WALL, a1 + WALL + ROOM_X
    inside_y = (y > WALL) & (y < WALL + ROOM_Y)
    inside_z = (z > WALL) & (z < WALL + ROOM_Z)
    free = inside_y & inside_z & (((x > a0) & (x < a1)) | ((x > b0) & (x < b1)))
    door = (x > a1) & (x < b0) & (z > DOOR_Z[0]) & (z < DOOR_Z[1])
    door = door & (y > DOOR_Y[0]) & (y < DOOR_Y[1])
    blocked = ~(free | door)
    lo_y, hi_y = WALL, WALL + ROOM_Y
    room_a = (np.array([a0, lo_y, WALL]), np.array([a1, hi_y, WALL + ROOM_Z]))
    room_b = (np.array([b0, lo_y, WALL]), np.array([b1, hi_y, WALL + ROOM_Z]))
    return Scene(np.ascontiguousarray(blocked), voxel_size, (a1, b0), room_a, room_b)


def _best_on_rectangle(a: Vec, b: Vec, plane_x: float) -> Vec:
    """argmin over p on the door rectangle at x = plane_x of |a - p| + |p - b|; rows (x, y, z)."""
    (y0, y1), (z0, z1) = DOOR_Y, DOOR_Z
    t = (plane_x - a[:, 0]) / (b[:, 0] - a[:, 0])
    cross = a + (b - a) * t[:, None]
    inside = (cross[:, 1] >= y0) & (cross[:, 1] <= y1) & (cross[:, 2] >= z0) & (cross[:, 2] <= z1)
    best = cross.copy()
    best_value = np.full(a.shape[0], np.inf)
    edges = (
        (np.array([plane_x, y0, z0]), np.array([0.0, 0.0, 1.0]), z1 - z0),
        (np.array([plane_x, y1, z0]), np.array([0.0, 0.0, 1.0]), z1 - z0),
        (np.array([plane_x, y0, z0]), np.array([0.0, 1.0, 0.0]), y1 - y0),
        (np.array([plane_x, y0, z1]), np.array([0.0, 1.0, 0.0]), y1 - y0),
    )
    for q0, e, length in edges:
        alpha = (a - q0) @ e
        beta = (b - q0) @ e
        r_a = np.linalg.norm(a - q0 - alpha[:, None] * e, axis=1)
        r_b = np.linalg.norm(b - q0 - beta[:, None] * e, axis=1)
        lam = alpha + (beta - alpha) * r_a / np.maximum(r_a + r_b, 1e-300)
        lam = np.clip(lam, 0.0, length)
        p = q0 + lam[:, None] * e
        value = np.linalg.norm(a - p, axis=1) + np.linalg.norm(p - b, axis=1)
        better = ~inside & (value < best_value)
        best[better] = p[better]
        best_value[better] = value[better]
    return best


def exact_through_door(source: Vec, targets: Vec, wall_x: tuple[float, float]) -> Vec:
    """Exact shortest path lengths (metres) from source in room A to targets (n, 3) in room B."""
    s = np.broadcast_to(source, targets.shape).copy()
    p1 = _best_on_rectangle(s, targets, wall_x[0])
    p2 = _best_on_rectangle(p1, targets, wall_x[1])

    def length(p1: Vec, p2: Vec) -> Vec:
        return np.asarray(
            np.linalg.norm(s - p1, axis=1)
            + np.linalg.norm(p1 - p2, axis=1)
            + np.linalg.norm(p2 - targets, axis=1)
        )

    value = length(p1, p2)
    for _ in range(5000):
        p1 = _best_on_rectangle(s, p2, wall_x[0])
        p2 = _best_on_rectangle(p1, targets, wall_x[1])
        new = length(p1, p2)
        change = float(np.max(value - new))
        value = new
        if change < 1e-10:
            break
    return value


def centres_of(index: NDArray[np.intp], scene: Scene) -> Vec:
    """Centres (x, y, z) in metres of flat voxel indices of the scene grid."""
    k, j, i = np.unravel_index(index, scene.blocked.shape)
    return np.stack([i, j, k], axis=1).astype(np.float64) * scene.voxel_size + scene.voxel_size / 2


@dataclass
class Accuracy:
    """Relative errors of one field against the exact distances."""

    door_mean: float
    door_p95: float
    own_mean: float


class Reference:
    """Exact distances for a sample of voxels in each room, per sensor."""

    def __init__(self, scene: Scene, source: Vec, samples: int, rng: np.random.Generator) -> None:
        centres_x = (np.arange(scene.blocked.shape[2]) + 0.5) * scene.voxel_size
        free = np.flatnonzero(~scene.blocked.reshape(-1))
        i = np.unravel_index(free, scene.blocked.shape)[2]
        x = centres_x[i]
        in_b = free[x > scene.wall_x[1]]
        in_a = free[x < scene.wall_x[0]]
        ca = centres_of(in_a, scene)
        far = np.linalg.norm(ca - source, axis=1) > 3 * scene.voxel_size
        in_a = in_a[far]
        self.door_index = rng.choice(in_b, size=min(samples, in_b.size), replace=False)
        self.own_index = rng.choice(in_a, size=min(samples, in_a.size), replace=False)
        self.door_exact = exact_through_door(
            source, centres_of(self.door_index, scene), scene.wall_x
        )
        self.own_exact = np.linalg.norm(centres_of(self.own_index, scene) - source, axis=1)

    def accuracy(self, field: NDArray[np.floating[Any]]) -> Accuracy:
        """Mean / p95 relative error through the door, mean in the sensor's own room."""
        flat = field.reshape(-1).astype(np.float64)
        door = np.abs(flat[self.door_index] - self.door_exact) / self.door_exact
        own = np.abs(flat[self.own_index] - self.own_exact) / self.own_exact
        return Accuracy(float(np.mean(door)), float(np.percentile(door, 95)), float(np.mean(own)))


def ours(scene: Scene, source: Vec) -> NDArray[np.float32]:
    """Our field for one sensor."""
    return geodesic_distance_field(
        scene.blocked, scene.voxel_size, (source[0], source[1], source[2])
    )


def dijkstra3d_field(scene: Scene, source: Vec) -> NDArray[np.float32]:
    """dijkstra3d.euclidean_distance_field (26 neighbours) on the same grid, in metres."""
    import dijkstra3d  # type: ignore[import-not-found,unused-ignore]  # noqa: PLC0415

    passable = np.ascontiguousarray((~scene.blocked).transpose(2, 1, 0))  # (x, y, z)
    voxel = tuple(int(v) for v in np.floor(source / scene.voxel_size))
    h = scene.voxel_size
    out = dijkstra3d.euclidean_distance_field(passable, source=voxel, anisotropy=(h, h, h))
    field = np.asarray(out, dtype=np.float32).transpose(2, 1, 0)
    # dijkstra3d measures from the source voxel's centre: add the offset to the true source
    centre = (np.array(voxel) + 0.5) * h
    return field + np.float32(np.linalg.norm(centre - source))


def skfmm_field(scene: Scene, source: Vec) -> NDArray[np.float64]:
    """scikit-fmm second-order fast marching on the same grid, in metres."""
    import skfmm  # type: ignore[import-not-found,import-untyped,unused-ignore]  # noqa: PLC0415

    nz, ny, nx = scene.blocked.shape
    h = scene.voxel_size
    radius = 1.5 * h
    z, y, x = np.meshgrid(
        (np.arange(nz) + 0.5) * h,
        (np.arange(ny) + 0.5) * h,
        (np.arange(nx) + 0.5) * h,
        indexing="ij",
        sparse=True,
    )
    phi = np.sqrt((x - source[0]) ** 2 + (y - source[1]) ** 2 + (z - source[2]) ** 2) - radius
    phi = np.ma.MaskedArray(phi, mask=scene.blocked)  # type: ignore[no-untyped-call]
    d = skfmm.distance(phi, dx=h, order=2)
    filled = np.ma.filled(d, np.inf)  # type: ignore[no-untyped-call]
    return np.asarray(filled, dtype=np.float64) + radius


def timed(
    fn: Callable[[Scene, Vec], NDArray[Any]], scene: Scene, source: Vec, repeat: int
) -> tuple[float, float, NDArray[Any]]:
    """Best wall-clock time of ``repeat`` runs, that run's CPU time, and the field."""
    best, best_cpu = np.inf, np.inf
    field: NDArray[Any] = np.empty(0)
    for _ in range(repeat):
        start, cpu_start = time.perf_counter(), time.process_time()
        field = fn(scene, source)
        seconds = time.perf_counter() - start
        if seconds < best:
            best, best_cpu = seconds, time.process_time() - cpu_start
    return best, best_cpu, field


APARTMENT_X, APARTMENT_Z = 8.4, 5.6  # outer size (x, z), metres
APARTMENT_ROOMS: dict[str, tuple[float, float, float, float]] = {
    # free boxes (x0, z0, x1, z1): two rooms in the south half, three in the north half
    "A": (0.2, 0.2, 3.6, 3.2),
    "B": (3.7, 0.2, 8.2, 3.2),
    "C": (0.2, 3.3, 2.8, 5.4),
    "D": (2.9, 3.3, 5.6, 5.4),
    "E": (5.7, 3.3, 8.2, 5.4),
}
APARTMENT_DOORS: tuple[tuple[float, float, float, float], ...] = (
    # door tunnels through the inner walls (x0, z0, x1, z1), 2.1 m high
    (3.6, 1.0, 3.7, 1.9),  # A - B
    (1.0, 3.2, 1.9, 3.3),  # A - C
    (4.5, 3.2, 5.4, 3.3),  # B - D
    (2.8, 4.2, 2.9, 5.1),  # C - D
    (5.6, 4.0, 5.7, 4.9),  # D - E
)
APARTMENT_SENSORS: tuple[tuple[str, tuple[float, float, float]], ...] = (
    ("A", (1.33, 1.42, 1.61)),
    ("D", (4.17, 1.53, 4.46)),
    ("E", (7.31, 1.21, 4.63)),
)


def build_apartment(voxel_size: float) -> Scene:
    """Voxelise the five-room apartment (floor and ceiling slabs 0.2 m, rooms 2.6 m high)."""
    h = voxel_size
    nx, ny, nz = (round(s / h) for s in (APARTMENT_X, 2 * WALL + ROOM_Y, APARTMENT_Z))
    z, y, x = np.meshgrid(
        (np.arange(nz) + 0.5) * h,
        (np.arange(ny) + 0.5) * h,
        (np.arange(nx) + 0.5) * h,
        indexing="ij",
        sparse=True,
    )
    in_rooms = (y > WALL) & (y < WALL + ROOM_Y)
    in_doors = (y > WALL) & (y < WALL + 2.1)
    free = np.zeros((nz, ny, nx), dtype=np.bool_)
    for x0, z0, x1, z1 in APARTMENT_ROOMS.values():
        free |= in_rooms & (x > x0) & (x < x1) & (z > z0) & (z < z1)
    for x0, z0, x1, z1 in APARTMENT_DOORS:
        free |= in_doors & (x > x0) & (x < x1) & (z > z0) & (z < z1)
    lo, hi = np.zeros(3), np.zeros(3)  # no two-room geometry: wall_x and rooms unused
    return Scene(np.ascontiguousarray(~free), h, (0.0, 0.0), (lo, hi), (lo, hi))


def own_room_error(scene: Scene, room: str, source: Vec, field: NDArray[Any]) -> float:
    """Mean relative error (against the straight line) in the sensor's own (box) room, beyond
    three voxels from the sensor."""
    x0, z0, x1, z1 = APARTMENT_ROOMS[room]
    free = np.flatnonzero(~scene.blocked.reshape(-1))
    centres = centres_of(free, scene)
    inside = (centres[:, 0] > x0) & (centres[:, 0] < x1) & (centres[:, 2] > z0)
    inside &= (centres[:, 2] < z1) & (centres[:, 1] > WALL) & (centres[:, 1] < WALL + ROOM_Y)
    exact = np.linalg.norm(centres[inside] - source, axis=1)
    far = exact > 3 * scene.voxel_size
    got = field.reshape(-1)[free[inside]].astype(np.float64)
    return float(np.mean(np.abs(got[far] - exact[far]) / exact[far]))


def apartment_benchmark(
    voxel_size: float,
    repeat: int,
    references: list[tuple[str, Callable[[Scene, Vec], NDArray[Any]]]],
) -> None:
    """Time ours and the installed references on the five-room apartment."""
    scene = build_apartment(voxel_size)
    n = scene.blocked.size
    print(
        f"apartment: {scene.blocked.shape[2]} x {scene.blocked.shape[1]} x "
        f"{scene.blocked.shape[0]} voxels = {n} voxels, {int((~scene.blocked).sum())} free, "
        f"5 rooms, {len(APARTMENT_DOORS)} doors"
    )
    times: dict[str, float] = {}
    cpu_times: dict[str, float] = {}
    for label, fn in [("ours", ours), *references]:
        results = []
        errors = []
        for room, position in APARTMENT_SENSORS:
            source = np.array(position)
            results.append(timed(fn, scene, source, repeat))
            errors.append(own_room_error(scene, room, source, results[-1][2]))
        times[label] = float(np.mean([r[0] for r in results]))
        cpu_times[label] = float(np.mean([r[1] for r in results]))
        print(
            f"apartment {label}: time per sensor {times[label]:.3f} s "
            f"(CPU {cpu_times[label]:.3f} s); own room error mean {np.mean(errors) * 100:.4f} %"
        )
    for label, seconds in times.items():
        if label != "ours":
            print(
                f"apartment ratio time ours / {label}: {times['ours'] / seconds:.2f} "
                f"(CPU {cpu_times['ours'] / cpu_times[label]:.2f})"
            )


def _peak_rss_child(voxel_size: float, queue: Any) -> None:
    """In a fresh process: peak resident set growth while computing one field, bytes."""
    scene = build_scene(voxel_size)
    np.zeros(1)
    with open("/proc/self/clear_refs", "w") as f:
        f.write("5")  # resets the peak resident set (VmHWM) to the current one
    before = _status_kib("VmRSS")
    ours(scene, np.array(SENSORS[0]))
    queue.put((_status_kib("VmHWM") - before) * 1024)


def _status_kib(key: str) -> int:
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith(key + ":"):
                return int(line.split()[1])
    raise KeyError(key)


def main() -> None:
    """Run the benchmark and print labelled figures."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--voxel-size", type=float, default=0.05, help="metres (default 0.05)")
    parser.add_argument("--repeat", type=int, default=3, help="runs per timing, best counts")
    parser.add_argument("--samples", type=int, default=20000, help="reference voxels per room")
    args = parser.parse_args()

    scene = build_scene(args.voxel_size)
    n = scene.blocked.size
    free = int((~scene.blocked).sum())
    print(
        f"scene: {scene.blocked.shape[2]} x {scene.blocked.shape[1]} x {scene.blocked.shape[0]} "
        f"voxels (x, y, z) = {n} voxels, {free} free, voxel {args.voxel_size:.3f} m"
    )
    rng = np.random.default_rng(7)
    sources = [np.array(s) for s in SENSORS]
    references = [Reference(scene, s, args.samples, rng) for s in sources]

    methods: list[tuple[str, Callable[[Scene, Vec], NDArray[Any]]]] = [("ours", ours)]
    references_fns: tuple[tuple[str, str, Callable[[Scene, Vec], NDArray[Any]]], ...] = (
        ("dijkstra3d", "dijkstra3d", dijkstra3d_field),
        ("scikit-fmm (2nd order)", "skfmm", skfmm_field),
    )
    for label, module, fn in references_fns:
        if importlib.util.find_spec(module) is None:
            print(f"{label}: not installed (see the docstring), skipped")
        else:
            methods.append((label, fn))

    times: dict[str, float] = {}
    cpu_times: dict[str, float] = {}
    for label, fn in methods:
        per_sensor = []
        cpu_per_sensor = []
        accuracies = []
        for source, reference in zip(sources, references, strict=True):
            t, cpu, field = timed(fn, scene, source, args.repeat)
            per_sensor.append(t)
            cpu_per_sensor.append(cpu)
            accuracies.append(reference.accuracy(field))
        times[label] = float(np.mean(per_sensor))
        cpu_times[label] = float(np.mean(cpu_per_sensor))
        door_mean = np.mean([a.door_mean for a in accuracies])
        door_p95 = np.mean([a.door_p95 for a in accuracies])
        own_mean = np.mean([a.own_mean for a in accuracies])
        print(
            f"{label}: time per sensor {times[label]:.3f} s "
            f"({times[label] / n * 1e6:.3f} s per 10^6 voxels; CPU {cpu_times[label]:.3f} s)"
        )
        print(
            f"{label}: error through the door mean {door_mean * 100:.3f} % "
            f"p95 {door_p95 * 100:.3f} %; own room mean {own_mean * 100:.4f} %"
        )
    for label, seconds in times.items():
        if label != "ours":
            print(
                f"ratio time ours / {label}: {times['ours'] / seconds:.2f} "
                f"(CPU {cpu_times['ours'] / cpu_times[label]:.2f})"
            )
    apartment_benchmark(args.voxel_size, args.repeat, [fn for fn in methods if fn[0] != "ours"])

    print_memory(scene, sources[0], args.voxel_size)
    outside_time, size = atlas_size(scene)
    print(f"ours: outside field {outside_time:.3f} s")
    print(f"atlas ({args.voxel_size:.2f} m): {size:.4f} bytes per voxel per sensor")
    if abs(args.voxel_size - 0.10) > 1e-9:
        _, size = atlas_size(build_scene(0.10))
        print(f"atlas (0.10 m): {size:.4f} bytes per voxel per sensor")


def print_memory(scene: Scene, source: Vec, voxel_size: float) -> None:
    """Print the peak memory of one field: traced allocations, and a fresh process's RSS."""
    n = scene.blocked.size
    tracemalloc.start()
    ours(scene, source)
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    print(f"ours: peak traced memory for one field {peak / n:.2f} bytes per voxel")
    context = multiprocessing.get_context("spawn")
    queue = context.Queue()
    child = context.Process(target=_peak_rss_child, args=(voxel_size, queue))
    child.start()
    rss = queue.get()
    child.join()
    print(f"ours: peak resident set growth for one field {rss / n:.2f} bytes per voxel")


def atlas_size(scene: Scene) -> tuple[float, float]:
    """Outside-field time (s) and atlas bytes per voxel per field for the sensors + outside."""
    h = scene.voxel_size
    fields = {f"sensor_{i}": ours(scene, np.array(s)) for i, s in enumerate(SENSORS)}
    openings = np.zeros_like(scene.blocked)
    # a window in room B's outer wall (x = max): 0.7 to 1.9 m above the floor, 1 to 3 m along Z
    j0, j1 = round((WALL + 0.7) / h), round((WALL + 1.9) / h)
    k0, k1 = round((WALL + 1.0) / h), round((WALL + 3.0) / h)
    openings[k0:k1, j0:j1, -round(WALL / h) :] = True
    outside_time = np.inf
    for _ in range(3):  # best of three, like the other timings
        start = time.perf_counter()
        fields["outside"] = outside_distance_field(scene.blocked, h, openings)
        outside_time = min(outside_time, time.perf_counter() - start)
    encoded = {key: encode_distances(f) for key, f in fields.items()}
    atlases = encode_atlases(encoded, voxel_size=h, coded=~scene.blocked)
    total = sum(len(png) for png in atlases.images.values())
    return outside_time, total / scene.blocked.size / len(fields)


if __name__ == "__main__":
    main()
