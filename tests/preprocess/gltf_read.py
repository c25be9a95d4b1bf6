"""A small glTF reader for tests: nodes with their extras and world-space triangles."""

from __future__ import annotations

import base64
import json
import struct
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

_COMPONENTS = {5121: np.uint8, 5123: np.uint16, 5125: np.uint32, 5126: np.float32}
_WIDTH = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4}


@dataclass
class MeshNode:
    """One mesh node: glTF-axes vertices (n, 3), indices (m, 3) and merged extras."""

    name: str
    extras: dict[str, Any]
    primitive_extras: dict[str, Any]
    positions: NDArray[np.float64]
    faces: NDArray[np.int64]
    normals: NDArray[np.float64] | None
    colors: NDArray[np.float64] | None
    material: dict[str, Any] | None

    @property
    def triangles(self) -> NDArray[np.float64]:
        """Triangles (m, 3, 3) in glTF axes."""
        return self.positions[self.faces]


@dataclass
class Document:
    """A parsed glTF document and its binary buffer."""

    json: dict[str, Any]
    blob: bytes

    def accessor(self, index: int) -> NDArray[Any]:
        accessor = self.json["accessors"][index]
        view = self.json["bufferViews"][accessor["bufferView"]]
        dtype = _COMPONENTS[accessor["componentType"]]
        width = _WIDTH[accessor["type"]]
        start = view.get("byteOffset", 0) + accessor.get("byteOffset", 0)
        count = accessor["count"] * width
        data = np.frombuffer(self.blob, dtype=dtype, count=count, offset=start)
        return data.reshape(accessor["count"], width) if width > 1 else data

    def mesh_nodes(self) -> list[MeshNode]:
        nodes = []
        for node in self.json["nodes"]:
            if "mesh" not in node:
                continue
            mesh = self.json["meshes"][node["mesh"]]
            (primitive,) = mesh["primitives"]
            attributes = primitive["attributes"]
            material = (
                self.json["materials"][primitive["material"]] if "material" in primitive else None
            )
            nodes.append(
                MeshNode(
                    name=node.get("name", ""),
                    extras=node.get("extras", {}) | mesh.get("extras", {}),
                    primitive_extras=primitive.get("extras", {}),
                    positions=self.accessor(attributes["POSITION"]).astype(float),
                    faces=self.accessor(primitive["indices"]).astype(np.int64).reshape(-1, 3),
                    normals=self.accessor(attributes["NORMAL"]).astype(float)
                    if "NORMAL" in attributes
                    else None,
                    colors=self.accessor(attributes["COLOR_0"]).astype(float)
                    if "COLOR_0" in attributes
                    else None,
                    material=material,
                )
            )
        return nodes

    def nodes_named(self, prefix: str) -> list[dict[str, Any]]:
        return [n for n in self.json["nodes"] if n.get("name", "").startswith(prefix)]


def read_gltf(path: Path) -> Document:
    """Read a .glb or a .gltf with an embedded (data URI) buffer."""
    data = path.read_bytes()
    if data[:4] == b"glTF":
        _magic, version, length = struct.unpack_from("<4sII", data, 0)
        assert version == 2 and length == len(data)
        json_length, json_type = struct.unpack_from("<I4s", data, 12)
        assert json_type == b"JSON"
        document = json.loads(data[20 : 20 + json_length])
        offset = 20 + json_length
        bin_length, bin_type = struct.unpack_from("<I4s", data, offset)
        assert bin_type == b"BIN\0"
        return Document(document, data[offset + 8 : offset + 8 + bin_length])
    document = json.loads(data)
    uri = document["buffers"][0]["uri"]
    assert uri.startswith("data:application/octet-stream;base64,")
    return Document(document, base64.b64decode(uri.split(",", 1)[1]))


def ray_hits(
    triangles: NDArray[np.float64], origin: NDArray[np.float64], direction: NDArray[np.float64]
) -> NDArray[np.float64]:
    """Distances along a ray (origin, unit direction) at which it hits triangles (m, 3, 3)."""
    v0, v1, v2 = triangles[:, 0], triangles[:, 1], triangles[:, 2]
    e1 = v1 - v0
    e2 = v2 - v0
    p = np.cross(direction, e2)
    det = np.einsum("ij,ij->i", e1, p)
    ok = np.abs(det) > 1e-12
    inv = np.where(ok, 1.0 / np.where(ok, det, 1.0), 0.0)
    s = origin - v0
    u = np.einsum("ij,ij->i", s, p) * inv
    q = np.cross(s, e1)
    v = (q @ direction) * inv
    t = np.einsum("ij,ij->i", e2, q) * inv
    hit = ok & (u >= 0) & (v >= 0) & (u + v <= 1) & (t > 0)
    return np.sort(t[hit])
