"""Benchmark: build the large plan (``large_plan.py``: 300 m², 30 rooms, 30 sensors) with every
distance field and print the time, the peak memory, the grid, the fields and the payload.

Run: .venv/bin/python preprocess/benchmarks/build_large.py [--voxel-size M] [--threads N]
The target is at most 15 s and 1 GB peak resident memory for the whole build (no field cache)
on a 2-core machine. The build runs in this process alone, so its peak resident set
(getrusage) is the build's.
"""

from __future__ import annotations

import argparse
import resource
import sys
import tempfile
import time
from pathlib import Path

from large_plan import write_large_plan

from roomcanvas_preprocess.bundle import FIELD_THREADS, build
from roomcanvas_preprocess.voxelize import VOXEL_SIZE_M


def main() -> None:
    """Build the plan once and print labelled figures."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--voxel-size", type=float, default=VOXEL_SIZE_M, help="metres (default 0.10)"
    )
    parser.add_argument("--threads", type=int, default=FIELD_THREADS, help="fields at a time")
    parser.add_argument("--rooms-per-side", type=int, default=14, help="default 14 (30 rooms)")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as directory:
        plan = write_large_plan(Path(directory) / "large.yaml", args.rooms_per_side)
        started = time.perf_counter()
        cpu_started = time.process_time()
        result = build(plan, voxel_size=args.voxel_size, threads=args.threads)
        seconds = time.perf_counter() - started
        cpu = time.process_time() - cpu_started
    peak_kib = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss  # KiB on Linux
    stats = result.statistics
    grid = result.grid
    assert grid is not None
    nx, ny, nz = grid.dims
    print(f"plan: {result.statistics['label_places']} label places; threads {args.threads}")
    print(f"build: {seconds:.2f} s, CPU time (all threads) {cpu:.2f} s")
    for name, value in result.timings.items():
        print(f"  {name:<18} {value:.3f} s")
    print(f"peak resident memory: {peak_kib / 1024:.0f} MiB")
    print(
        f"distance grid: {nx} x {ny} x {nz} = {stats['distance_voxels']} voxels of "
        f"{grid.voxel_size:g} m ({stats['distance_free_voxels']} free)"
    )
    print(
        f"distance fields: {stats['distance_fields']}, payload {stats['distance_payload_bytes']} "
        f"bytes ({stats['distance_bytes_per_voxel_per_field']} bytes per voxel per field)"
    )
    print(f"model.glb: {stats['model_triangles']} triangles, {len(result.files)} files in all")


if __name__ == "__main__":
    sys.exit(main())
