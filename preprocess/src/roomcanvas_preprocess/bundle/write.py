"""Writing a bundle's files into a folder atomically."""

from __future__ import annotations

import os
import shutil
import tempfile
from pathlib import Path

from ..errors import PlanError, Problem
from .manifest import BUNDLE_FILE


def write_bundle(files: dict[str, bytes], out_dir: Path) -> None:
    """Write the files into ``out_dir`` atomically: a sibling temp dir, then renamed into place."""
    out_dir = Path(out_dir)
    parent = out_dir.resolve().parent
    if out_dir.exists():
        if not out_dir.is_dir():
            raise PlanError(
                [Problem(str(out_dir), 1, 1, "the output path exists and is not a directory")]
            )
        if any(out_dir.iterdir()) and not (out_dir / BUNDLE_FILE).is_file():
            raise PlanError(
                [
                    Problem(
                        str(out_dir),
                        1,
                        1,
                        "the output directory is not empty and holds no bundle; choose a new "
                        "or empty directory",
                    )
                ]
            )
    parent.mkdir(parents=True, exist_ok=True)
    staging = Path(tempfile.mkdtemp(prefix=f".{out_dir.name}.", suffix=".tmp", dir=parent))
    try:
        for name, data in sorted(files.items()):
            (staging / name).write_bytes(data)
        os.chmod(staging, 0o755)
        if out_dir.exists():
            retired = Path(tempfile.mkdtemp(prefix=f".{out_dir.name}.", suffix=".old", dir=parent))
            retired.rmdir()
            out_dir.rename(retired)
            try:
                staging.rename(out_dir)
            except OSError:
                retired.rename(out_dir)
                raise
            shutil.rmtree(retired, ignore_errors=True)
        else:
            staging.rename(out_dir)
    finally:
        if staging.exists():
            shutil.rmtree(staging, ignore_errors=True)
