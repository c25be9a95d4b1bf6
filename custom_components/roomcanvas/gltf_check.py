"""A bundle's glTF files are what they claim to be: read no further than their headers and JSON.

Plain logic without Home Assistant. The card draws ``model.glb`` (binary glTF 2.0: a 12-byte
header, then chunks, the first JSON, the second, if any, the binary buffer) and reads
``structure.gltf`` (glTF 2.0 JSON, its buffer embedded as a data URI); a truncated or foreign
file with a matching size and hash in bundle.json (a bundle rebuilt by hand) is refused here,
not by a blank view in the browser. Neither mesh data nor accessors are read.
"""

from __future__ import annotations

import base64
import binascii
import json
import os
import struct
from collections.abc import Collection
from pathlib import Path
from typing import Any, Final

GLB_MAGIC: Final = b"glTF"
GLB_VERSION: Final = 2
CHUNK_JSON: Final = 0x4E4F534A
CHUNK_BIN: Final = 0x004E4942
#: The largest glTF JSON read (the example model's is 67 kB, its structure's 21 kB).
MAX_GLTF_JSON_BYTES: Final = 32_000_000


class GltfError(ValueError):
    """A glTF file that cannot be what the bundle says; the message follows the file's name."""


def _document(data: bytes, where: str) -> dict[str, Any]:
    """Parse glTF JSON and check that it says glTF 2."""
    try:
        document = json.loads(data.decode("utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError) as err:
        raise GltfError(f"has {where} that is not valid JSON: {err}") from err
    except RecursionError as err:
        raise GltfError(f"has {where} nested too deeply to be glTF") from err
    if not isinstance(document, dict):
        raise GltfError(f"has {where} that is not a JSON object")
    asset = document.get("asset")
    version = asset.get("version") if isinstance(asset, dict) else None
    if not isinstance(version, str) or version.split(".")[0] != "2":
        raise GltfError(f"is not glTF 2.0 (its asset.version is {version!r})")
    return document


def _check_buffers(
    document: dict[str, Any], binary_length: int | None, listed: Collection[str]
) -> None:
    """Each buffer fits where it is: the binary chunk, a data URI or a listed file."""
    buffers = document.get("buffers", [])
    if not isinstance(buffers, list):
        raise GltfError("has buffers that are not a list")
    for index, buffer in enumerate(buffers):
        length = buffer.get("byteLength") if isinstance(buffer, dict) else None
        if isinstance(length, bool) or not isinstance(length, int) or length < 0:
            raise GltfError(f"has buffer {index} without a valid byteLength")
        uri = buffer.get("uri")
        if uri is None:
            if index != 0 or binary_length is None:
                raise GltfError(f"has buffer {index} without a uri and no binary chunk for it")
            if length > binary_length:
                raise GltfError(
                    f"has buffer 0 of {length} bytes but a binary chunk of {binary_length}"
                )
        elif not isinstance(uri, str):
            raise GltfError(f"has buffer {index} whose uri is not text")
        elif uri.startswith("data:"):
            _, _, payload = uri.partition(",")
            try:
                data = base64.b64decode(payload, validate=True)
            except (binascii.Error, ValueError) as err:
                raise GltfError(f"has buffer {index} whose data URI is not base64") from err
            if len(data) < length:
                raise GltfError(
                    f"has buffer {index} of {length} bytes but only {len(data)} in its data URI"
                )
        elif uri not in listed:
            raise GltfError(f"has buffer {index} in {uri!r}, a file that bundle.json does not list")


def check_glb(path: Path, listed: Collection[str] = ()) -> None:
    """Check a binary glTF file's header, chunk layout and JSON (blocking); raise GltfError.

    ``listed`` are the bundle's listed files, which buffers may name.
    """
    size = path.stat().st_size
    with path.open("rb") as file:
        header = file.read(12)
        if len(header) < 12:
            raise GltfError(f"has {size} bytes, too few for a binary glTF header")
        magic, version, length = struct.unpack("<4sII", header)
        if magic != GLB_MAGIC:
            raise GltfError("is not a binary glTF file (it does not start with 'glTF')")
        if version != GLB_VERSION:
            raise GltfError(f"is binary glTF version {version}; RoomCanvas reads version 2")
        if length != size:
            raise GltfError(
                f"says it has {length} bytes but has {size}: it is truncated or was changed"
            )
        chunks: list[tuple[int, int]] = []
        json_bytes = b""
        offset = 12
        while offset < length:
            head = file.read(8)
            if len(head) < 8:
                raise GltfError(f"ends inside the header of a chunk at byte {offset}")
            chunk_length, chunk_type = struct.unpack("<II", head)
            end = offset + 8 + chunk_length
            if end > length:
                raise GltfError(
                    f"has a chunk of {chunk_length} bytes at byte {offset}, past its end: it is "
                    "truncated or was changed"
                )
            if not chunks:
                if chunk_type != CHUNK_JSON:
                    raise GltfError("does not start with a JSON chunk")
                if chunk_length > MAX_GLTF_JSON_BYTES:
                    raise GltfError(f"has a JSON chunk of {chunk_length:,} bytes, too large")
                json_bytes = file.read(chunk_length)
            else:
                file.seek(chunk_length, os.SEEK_CUR)
            chunks.append((chunk_type, chunk_length))
            offset = end
    if not chunks:
        raise GltfError("has no chunks")
    document = _document(json_bytes, "a JSON chunk")
    binary = chunks[1][1] if len(chunks) > 1 and chunks[1][0] == CHUNK_BIN else None
    _check_buffers(document, binary, listed)


def check_gltf(path: Path, listed: Collection[str] = ()) -> None:
    """Check a glTF JSON file (blocking): glTF 2.0, buffers where they say; raise GltfError."""
    size = path.stat().st_size
    if size > MAX_GLTF_JSON_BYTES:
        raise GltfError(f"has {size:,} bytes, too large for a bundle's glTF JSON")
    _check_buffers(_document(path.read_bytes(), "content"), None, listed)


def check_gltf_file(path: Path, listed: Collection[str] = ()) -> None:
    """Check a glTF file by its name: ``.glb`` binary, ``.gltf`` JSON."""
    if path.suffix.lower() == ".glb":
        check_glb(path, listed)
    else:
        check_gltf(path, listed)
