"""Command line interface: ``roomcanvas-preprocess validate | build | info``.

Exit codes: 0 success, 2 bad input (messages name file:line:column), 1 internal error.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import sys
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any, TextIO

from . import __version__
from .bundle import BUNDLE_FILE, build, check_plan, write_bundle
from .errors import PlanError, Problem
from .fieldcache import FieldCache
from .schema import bundle_problems
from .voxelize import VOXEL_SIZE_M

EXIT_OK = 0
EXIT_INTERNAL = 1
EXIT_BAD_INPUT = 2
MIN_VOXEL_SIZE_M = 0.02
MAX_VOXEL_SIZE_M = 1.0


def build_parser() -> argparse.ArgumentParser:
    """Return the argument parser for ``roomcanvas-preprocess``."""
    parser = argparse.ArgumentParser(
        prog="roomcanvas-preprocess",
        description="Turn a RoomCanvas floor plan (YAML) into a bundle (glTF + bundle.json).",
    )
    parser.add_argument("--version", action="version", version=f"%(prog)s {__version__}")
    commands = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    validate = commands.add_parser("validate", help="check a plan without building it")
    validate.add_argument("plan", type=Path, metavar="PLAN")
    validate.add_argument("--json", action="store_true", help="machine-readable output")

    build_cmd = commands.add_parser("build", help="build a bundle from a plan")
    build_cmd.add_argument("plan", type=Path, metavar="PLAN")
    build_cmd.add_argument("-o", "--output", type=Path, required=True, metavar="DIR")
    build_cmd.add_argument("--json", action="store_true", help="machine-readable output")
    build_cmd.add_argument("-q", "--quiet", action="store_true", help="no progress messages")
    build_cmd.add_argument(
        "--voxel-size",
        type=_voxel_size,
        default=VOXEL_SIZE_M,
        metavar="METRES",
        help=f"edge of the distance volumes' voxels (default {VOXEL_SIZE_M:g} m)",
    )
    build_cmd.add_argument(
        "--no-distances",
        action="store_true",
        help="geometry only: no distance volumes (quick builds while drawing a plan)",
    )
    build_cmd.add_argument(
        "--cache",
        type=Path,
        metavar="DIR",
        help="keep distance fields in DIR, so a rebuild computes only the fields that changed",
    )

    info = commands.add_parser("info", help="describe a built bundle and check its files")
    info.add_argument("bundle", type=Path, metavar="DIR")
    info.add_argument("--json", action="store_true", help="machine-readable output")
    return parser


def _voxel_size(text: str) -> float:
    """A voxel size argument: metres, from 0.02 to 1."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number of metres: {text!r}") from None
    if not MIN_VOXEL_SIZE_M <= value <= MAX_VOXEL_SIZE_M:
        raise argparse.ArgumentTypeError(
            f"{value:g} m is outside {MIN_VOXEL_SIZE_M:g} to {MAX_VOXEL_SIZE_M:g} m"
        )
    return value


def _report(problems: list[Problem], as_json: bool, out: TextIO, err: TextIO) -> int:
    if as_json:
        json.dump({"ok": False, "errors": [p.as_json() for p in problems]}, out, indent=2)
        out.write("\n")
    else:
        for problem in problems:
            err.write(f"{problem}\n")
        err.write(f"{len(problems)} problem{'s' if len(problems) != 1 else ''} found\n")
    return EXIT_BAD_INPUT


def _validate(args: argparse.Namespace, out: TextIO, err: TextIO) -> int:
    checked = check_plan(args.plan)
    plan = checked.plan
    summary = {
        "ok": True,
        "plan": str(args.plan),
        "name": plan.name,
        "levels": len(plan.levels),
        "rooms": len(plan.rooms),
        "walls": len(checked.segments),
        "openings": len(checked.openings),
        "sensors": len(checked.sensors),
        "area_m2": round(sum(r.shape.area for r in plan.rooms if not r.outdoor), 2),
    }
    if args.json:
        json.dump(summary, out, indent=2, sort_keys=True)
        out.write("\n")
    else:
        out.write(
            f"{args.plan}: ok: {summary['rooms']} rooms ({summary['area_m2']} m² indoors), "
            f"{summary['walls']} wall segments, {summary['openings']} openings, "
            f"{summary['sensors']} sensors\n"
        )
    return EXIT_OK


def _build(args: argparse.Namespace, out: TextIO, err: TextIO) -> int:
    show = not args.quiet and not args.json and err.isatty()
    started = time.perf_counter()

    def progress(message: str) -> None:
        if show:
            err.write(f"[{time.perf_counter() - started:6.2f} s] {message}…\n")
            err.flush()

    cache = None if args.cache is None else FieldCache(args.cache)
    result = build(
        args.plan,
        progress,
        voxel_size=args.voxel_size,
        distances=not args.no_distances,
        cache=cache,
    )
    progress(f"writing {args.output}")
    write_bundle(result.files, args.output)
    elapsed = time.perf_counter() - started
    stats = result.statistics
    if args.json:
        summary: dict[str, Any] = {
            "ok": True,
            "output": str(args.output),
            "seconds": round(elapsed, 3),
            "timings": {k: round(v, 3) for k, v in result.timings.items()},
            "statistics": stats,
            "files": {name: len(data) for name, data in sorted(result.files.items())},
            "distance_fields_computed": result.fields_computed,
        }
        json.dump(summary, out, indent=2, sort_keys=True)
        out.write("\n")
    elif not args.quiet:
        distances = "no distance volumes"
        if result.grid is not None:
            nx, ny, nz = result.grid.dims
            per_field = stats["distance_payload_bytes"] / (
                stats["distance_voxels"] * stats["distance_fields"]
            )
            distances = (
                f"{stats['distance_fields']} distance fields on {nx} x {ny} x {nz} voxels "
                f"({result.fields_computed} computed), {stats['distance_payload_bytes']} bytes, "
                f"{per_field:.3f} bytes per voxel per field"
            )
        out.write(
            f"built {args.output} in {elapsed:.2f} s: {stats['model_triangles']} triangles in "
            f"model.glb ({stats['model_primitives']} primitives), "
            f"{stats['structure_triangles']} in structure.gltf, "
            f"{stats['label_places']} label places; {distances}\n"
        )
    return EXIT_OK


def _info(args: argparse.Namespace, out: TextIO, err: TextIO) -> int:
    directory: Path = args.bundle
    path = directory / BUNDLE_FILE
    try:
        document = json.loads(path.read_text("utf-8"))
    except (OSError, ValueError) as exc:
        raise PlanError([Problem(str(path), 1, 1, f"not a readable bundle: {exc}")]) from None
    problems = bundle_problems(document, str(path))
    for name, entry in sorted(document.get("files", {}).items()):
        try:
            data = (directory / name).read_bytes()
        except OSError:
            problems.append(
                Problem(str(directory / name), 1, 1, "listed in bundle.json but missing")
            )
            continue
        if len(data) != entry.get("size") or hashlib.sha256(data).hexdigest() != entry.get(
            "sha256"
        ):
            problems.append(
                Problem(str(directory / name), 1, 1, "size or hash differs from bundle.json")
            )
    volumes = document.get("distance_volumes")
    if isinstance(volumes, dict):
        for image in volumes.get("images", []):
            if image.get("file") not in document.get("files", {}):
                problems.append(
                    Problem(str(path), 1, 1, f"distance image {image.get('file')!r} is not listed")
                )
    if problems:
        raise PlanError(problems)
    rooms = document["rooms"]
    if args.json:
        json.dump({"ok": True, "bundle": document}, out, indent=2, sort_keys=True)
        out.write("\n")
        return EXIT_OK
    stats = document.get("statistics", {})
    out.write(f"{document['name']} (bundle version {document['version']})\n")
    loc = document["location"]
    out.write(f"  location: {loc['latitude']}, {loc['longitude']}\n")
    out.write(f"  rooms: {len(rooms)}\n")
    for room in rooms:
        kind = "outdoor" if room["outdoor"] else "indoor"
        out.write(
            f"    {room['id']:<14} {room['name']:<20} {room['area_m2']:7.2f} m² "
            f"{room['volume_m3']:7.2f} m³  {kind}\n"
        )
    out.write(f"  sensors: {len(document['sensors'])}, openings: {len(document['openings'])}\n")
    out.write(f"  model triangles: {stats.get('model_triangles')}\n")
    out.write(_distance_summary(document))
    for name, entry in sorted(document["files"].items()):
        out.write(f"  {name}: {entry['size']} bytes, sha256 {entry['sha256'][:12]}…\n")
    return EXIT_OK


def _distance_summary(document: dict[str, Any]) -> str:
    """Lines describing a bundle's distance volumes: grid, fields and payload."""
    volumes = document.get("distance_volumes")
    if not isinstance(volumes, dict):
        return "  distance volumes: none (a geometry-only build)\n"
    grid = volumes["grid"]
    nx, ny, nz = grid["dims"]
    x, y, z = grid["origin"]
    fields = volumes["fields"]
    payload = sum(document["files"][image["file"]]["size"] for image in volumes["images"])
    per_field = payload / (nx * ny * nz * len(fields))
    return (
        f"  distance grid: {nx} x {ny} x {nz} voxels (X, Y, Z) of {grid['voxel_size']:g} m, "
        f"origin ({x:g}, {y:g}, {z:g})\n"
        f"  distance fields: {len(fields)} ({', '.join(fields)}), {len(volumes['images'])} PNG "
        f"files, {payload} bytes: {per_field:.3f} bytes per voxel per field\n"
    )


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line interface and return its exit code."""
    parser = build_parser()
    args = parser.parse_args(argv)
    out, err = sys.stdout, sys.stderr
    handlers = {"validate": _validate, "build": _build, "info": _info}
    try:
        return handlers[args.command](args, out, err)
    except PlanError as exc:
        return _report(exc.problems, bool(getattr(args, "json", False)), out, err)
    except KeyboardInterrupt:
        err.write("interrupted; nothing was written\n")
        return EXIT_INTERNAL


if __name__ == "__main__":
    sys.exit(main())
