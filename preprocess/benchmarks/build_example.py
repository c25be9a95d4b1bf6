"""Benchmark: build the example home's bundle and print the time per step and triangle counts.

Run: .venv/bin/python preprocess/benchmarks/build_example.py [--repeat N] [PLAN]
The target is under 2 s for the whole build on a 2-core machine (distance volumes excluded).
"""

from __future__ import annotations

import argparse
import statistics
import time
from importlib import resources
from pathlib import Path

from roomcanvas_preprocess.bundle import build


def main() -> None:
    """Build the plan a few times and print the median figures."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("plan", nargs="?", type=Path, help="plan file (default: the example)")
    parser.add_argument("--repeat", type=int, default=5, help="number of builds (default 5)")
    args = parser.parse_args()
    plan = args.plan or Path(
        str(resources.files("roomcanvas_preprocess").joinpath("examples/potsdam-apartment.yaml"))
    )
    totals: list[float] = []
    steps: dict[str, list[float]] = {}
    result = None
    for _ in range(args.repeat):
        started = time.perf_counter()
        result = build(plan)
        totals.append(time.perf_counter() - started)
        for name, seconds in result.timings.items():
            steps.setdefault(name, []).append(seconds)
    assert result is not None
    stats = result.statistics
    print(f"plan: {plan}")
    print(
        f"builds: {args.repeat}, median {statistics.median(totals):.3f} s, "
        f"min {min(totals):.3f} s, max {max(totals):.3f} s"
    )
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


if __name__ == "__main__":
    main()
