"""Benchmark: build the example home's bundle and print the time per step, triangle counts, the
distance grid and the distance payload.

Run: .venv/bin/python preprocess/benchmarks/build_example.py [--repeat N] [--voxel-size M] [PLAN]
The target is at most 1.5 s for the whole build with every distance field on a 2-core machine
(no field cache; 2.2-3.9 s before the fields ran on every core with the faster kernel, 1.4 s
now when the machine is idle, 3.2 s at a load of 10), and under 1 s for the geometry alone. The
CPU time is printed too: it varies less with the load (3.2 s before, 1.5 s now). "distances"
is the fields and their atlases together (each field is encoded as soon as it is ready). The
paper's published assets use about 0.34 bytes per voxel per sensor.
"""

from __future__ import annotations

import argparse
import statistics
import time
from importlib import resources
from pathlib import Path

from roomcanvas_preprocess.bundle import build
from roomcanvas_preprocess.voxelize import VOXEL_SIZE_M


def main() -> None:
    """Build the plan a few times and print the median figures."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("plan", nargs="?", type=Path, help="plan file (default: the example)")
    parser.add_argument("--repeat", type=int, default=5, help="number of builds (default 5)")
    parser.add_argument(
        "--voxel-size", type=float, default=VOXEL_SIZE_M, help="metres (default 0.10)"
    )
    args = parser.parse_args()
    plan = args.plan or Path(
        str(resources.files("roomcanvas_preprocess").joinpath("examples/potsdam-apartment.yaml"))
    )
    totals: list[float] = []
    cpu: list[float] = []
    steps: dict[str, list[float]] = {}
    result = None
    geometry: list[float] = []
    for _ in range(args.repeat):
        started = time.perf_counter()
        cpu_started = time.process_time()
        result = build(plan, voxel_size=args.voxel_size)
        totals.append(time.perf_counter() - started)
        cpu.append(time.process_time() - cpu_started)
        for name, seconds in result.timings.items():
            steps.setdefault(name, []).append(seconds)
        started = time.perf_counter()
        build(plan, distances=False)
        geometry.append(time.perf_counter() - started)
    assert result is not None
    stats = result.statistics
    print(f"plan: {plan}")
    print(
        f"builds with all distance fields: {args.repeat}, "
        f"median {statistics.median(totals):.3f} s, "
        f"min {min(totals):.3f} s, max {max(totals):.3f} s; "
        f"CPU time (all threads) median {statistics.median(cpu):.3f} s"
    )
    print(f"geometry only (--no-distances): median {statistics.median(geometry):.3f} s")
    for name, values in steps.items():
        print(f"  {name:<18} {statistics.median(values):.3f} s")
    print(
        f"model.glb: {stats['model_triangles']} triangles, {stats['model_vertices']} vertices, "
        f"{stats['model_primitives']} primitives, {len(result.files['model.glb'])} bytes"
    )
    for kind, count in stats["model_triangles_by_kind"].items():
        print(f"  {kind:<10} {count:6d}")
    print(
        f"structure.gltf: {stats['structure_triangles']} triangles, "
        f"{stats['label_places']} label places, {len(result.files['structure.gltf'])} bytes"
    )
    grid = result.grid
    assert grid is not None
    nx, ny, nz = grid.dims
    voxels = stats["distance_voxels"]
    fields = stats["distance_fields"]
    payload = stats["distance_payload_bytes"]
    print(
        f"distance grid: {nx} x {ny} x {nz} = {voxels} voxels of {grid.voxel_size:g} m "
        f"({stats['distance_free_voxels']} free), origin {grid.origin}"
    )
    print(
        f"distance payload: {fields} fields ({fields - 1} sensors + outside), {payload} bytes, "
        f"{payload / (voxels * fields):.3f} bytes per voxel per field (paper: about 0.34)"
    )


if __name__ == "__main__":
    main()
