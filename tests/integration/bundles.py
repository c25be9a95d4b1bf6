"""Helpers of the bundle tests: edit a copy of the example bundle, keeping bundle.json in step."""

from __future__ import annotations

import hashlib
import json
import struct
import zlib
from collections.abc import Callable
from pathlib import Path
from typing import Any


def edit_manifest(bundle: Path, change: Callable[[dict[str, Any]], object]) -> None:
    """Change a bundle's bundle.json in place."""
    path = bundle / "bundle.json"
    document = json.loads(path.read_text(encoding="utf-8"))
    change(document)
    path.write_text(json.dumps(document), encoding="utf-8")


def replace_file(bundle: Path, name: str, data: bytes) -> None:
    """Write a bundle file and list it with its new size and SHA-256, so that the checks behind
    the size and hash see it."""
    (bundle / name).write_bytes(data)
    listed = {"size": len(data), "sha256": hashlib.sha256(data).hexdigest()}
    edit_manifest(bundle, lambda document: document["files"].update({name: listed}))


def png_header(
    png: bytes,
    *,
    width: int | None = None,
    height: int | None = None,
    depth: int | None = None,
    colour: int | None = None,
    compression: int | None = None,
) -> bytes:
    """A PNG with some of its IHDR fields changed (and its checksum made to match them)."""
    old = struct.unpack(">IIBBBBB", png[16:29])
    fields = (
        old[0] if width is None else width,
        old[1] if height is None else height,
        old[2] if depth is None else depth,
        old[3] if colour is None else colour,
        old[4] if compression is None else compression,
        *old[5:],
    )
    chunk = b"IHDR" + struct.pack(">IIBBBBB", *fields)
    return png[:12] + chunk + struct.pack(">I", zlib.crc32(chunk)) + png[33:]
