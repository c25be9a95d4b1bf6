"""Writing glTF 2.0: model.glb (presentation) and structure.gltf (logical model, embedded buffer).

Input geometry is plan metres with z up; everything written is glTF axes: X = plan x,
Y = height above the ground, Z = -plan y (metres, right-handed, see docs/coordinates.md).
"""

from __future__ import annotations

import base64
import json
import struct
from dataclasses import dataclass
from typing import Any

import numpy as np
import pygltflib
from numpy.typing import NDArray

from .surfaces import FloatArray

GENERATOR = "roomcanvas-preprocess"

# Base colours (linear RGBA) per surface kind; the card replaces most of them with data colours.
KIND_MATERIALS: dict[str, dict[str, Any]] = {
    "wall": {"color": [0.86, 0.85, 0.82, 1.0], "roughness": 0.9},
    "wall_top": {"color": [0.30, 0.30, 0.32, 1.0], "roughness": 0.9},
    "floor": {"color": [0.62, 0.50, 0.38, 1.0], "roughness": 0.7},
    "ceiling": {"color": [0.92, 0.92, 0.91, 1.0], "roughness": 0.95},
    "frame": {"color": [0.93, 0.93, 0.92, 1.0], "roughness": 0.5},
    "window": {"color": [0.70, 0.82, 0.90, 0.25], "roughness": 0.05, "blend": True},
    "door": {"color": [0.55, 0.42, 0.30, 1.0], "roughness": 0.6},
    "railing": {"color": [0.35, 0.37, 0.40, 1.0], "roughness": 0.5, "metallic": 0.4},
    "facade": {"color": [0.80, 0.76, 0.68, 1.0], "roughness": 0.95},
    "context": {"color": [0.72, 0.71, 0.69, 1.0], "roughness": 0.95},
    "ground": {"color": [0.42, 0.48, 0.38, 1.0], "roughness": 1.0},
}

_ARRAY_BUFFER = 34962
_ELEMENT_ARRAY_BUFFER = 34963
_FLOAT = 5126
_UNSIGNED_SHORT = 5123
_UNSIGNED_INT = 5125


def to_gltf_axes(points: FloatArray) -> NDArray[np.float32]:
    """Plan metres z-up (n, 3) to glTF axes (n, 3): (x, z, -y), float32."""
    return np.column_stack([points[:, 0], points[:, 2], -points[:, 1]]).astype(np.float32)


def rounded(value: float, digits: int = 6) -> float:
    """A float rounded for stable, short JSON (``-0.0`` becomes ``0.0``)."""
    result = round(float(value), digits)
    return 0.0 if result == 0 else result


@dataclass(frozen=True)
class MeshPart:
    """Indexed triangles of one surface: glTF-axes positions and normals, AO per vertex."""

    name: str
    kind: str
    extras: dict[str, Any]
    positions: NDArray[np.float32]
    normals: NDArray[np.float32] | None
    colors: NDArray[np.float32] | None
    indices: NDArray[np.uint32]

    @property
    def triangle_count(self) -> int:
        """Number of triangles."""
        return len(self.indices) // 3


class _Writer:
    """Accumulates binary data and accessors for one glTF document."""

    def __init__(self) -> None:
        self.gltf = pygltflib.GLTF2(
            asset=pygltflib.Asset(generator=GENERATOR, version="2.0"),
            scene=0,
        )
        self.blob = bytearray()

    def _view(self, data: bytes, target: int) -> int:
        while len(self.blob) % 4:
            self.blob.append(0)
        offset = len(self.blob)
        self.blob.extend(data)
        self.gltf.bufferViews.append(
            pygltflib.BufferView(buffer=0, byteOffset=offset, byteLength=len(data), target=target)
        )
        return len(self.gltf.bufferViews) - 1

    def vec3(self, values: NDArray[np.float32], *, bounds: bool) -> int:
        """Store float32 (n, 3) glTF-axes values; return the accessor index."""
        view = self._view(np.ascontiguousarray(values, dtype="<f4").tobytes(), _ARRAY_BUFFER)
        accessor = pygltflib.Accessor(
            bufferView=view, componentType=_FLOAT, count=len(values), type="VEC3"
        )
        if bounds:
            accessor.min = [float(v) for v in values.min(axis=0)]
            accessor.max = [float(v) for v in values.max(axis=0)]
        self.gltf.accessors.append(accessor)
        return len(self.gltf.accessors) - 1

    def indices(self, values: NDArray[np.uint32], vertex_count: int) -> int:
        if vertex_count < 65535:
            data = np.ascontiguousarray(values, dtype="<u2").tobytes()
            component = _UNSIGNED_SHORT
        else:
            data = np.ascontiguousarray(values, dtype="<u4").tobytes()
            component = _UNSIGNED_INT
        view = self._view(data, _ELEMENT_ARRAY_BUFFER)
        self.gltf.accessors.append(
            pygltflib.Accessor(
                bufferView=view, componentType=component, count=len(values), type="SCALAR"
            )
        )
        return len(self.gltf.accessors) - 1

    def mesh_node(self, part: MeshPart, material: int | None) -> int:
        attributes = pygltflib.Attributes(POSITION=self.vec3(part.positions, bounds=True))
        if part.normals is not None:
            attributes.NORMAL = self.vec3(part.normals, bounds=False)
        if part.colors is not None:
            attributes.COLOR_0 = self.vec3(part.colors, bounds=False)
        primitive = pygltflib.Primitive(
            attributes=attributes,
            indices=self.indices(part.indices, len(part.positions)),
            material=material,
            mode=pygltflib.TRIANGLES,
            extras=dict(part.extras),
        )
        self.gltf.meshes.append(
            pygltflib.Mesh(name=part.name, primitives=[primitive], extras=dict(part.extras))
        )
        return self.node(part.name, dict(part.extras), mesh=len(self.gltf.meshes) - 1)

    def node(
        self,
        name: str,
        extras: dict[str, Any],
        *,
        mesh: int | None = None,
        children: list[int] | None = None,
        translation: list[float] | None = None,
        rotation: list[float] | None = None,
    ) -> int:
        self.gltf.nodes.append(
            pygltflib.Node(
                name=name,
                mesh=mesh,
                children=children or [],
                extras=extras,
                translation=translation,
                rotation=rotation,
            )
        )
        return len(self.gltf.nodes) - 1

    def material(self, kind: str) -> int:
        spec = KIND_MATERIALS[kind]
        self.gltf.materials.append(
            pygltflib.Material(
                name=kind,
                pbrMetallicRoughness=pygltflib.PbrMetallicRoughness(
                    baseColorFactor=list(spec["color"]),
                    metallicFactor=float(spec.get("metallic", 0.0)),
                    roughnessFactor=float(spec["roughness"]),
                ),
                alphaMode="BLEND" if spec.get("blend") else "OPAQUE",
                doubleSided=False,
                extras={"kind": kind},
            )
        )
        return len(self.gltf.materials) - 1

    def json_text(self, buffer_uri: str | None) -> str:
        self.gltf.buffers = [pygltflib.Buffer(byteLength=len(self.blob), uri=buffer_uri)]
        text: str = self.gltf.to_json(separators=(",", ":"), sort_keys=True)
        # Round-trip through json so the text is canonical (stable key order and spacing).
        return json.dumps(json.loads(text), separators=(",", ":"), sort_keys=True)


def write_glb(parts: list[MeshPart], root_extras: dict[str, Any]) -> bytes:
    """Serialise the presentation model as GLB bytes (one node and mesh per part)."""
    writer = _Writer()
    materials: dict[str, int] = {}
    children = []
    for part in parts:
        if part.kind not in materials:
            materials[part.kind] = writer.material(part.kind)
        children.append(writer.mesh_node(part, materials[part.kind]))
    root = writer.node("home", root_extras, children=children)
    writer.gltf.scenes = [pygltflib.Scene(name="home", nodes=[root])]
    json_bytes = writer.json_text(None).encode("utf-8")
    json_bytes += b" " * (-len(json_bytes) % 4)
    binary = bytes(writer.blob) + b"\0" * (-len(writer.blob) % 4)
    total = 12 + 8 + len(json_bytes) + 8 + len(binary)
    return b"".join(
        [
            struct.pack("<4sII", b"glTF", 2, total),
            struct.pack("<I4s", len(json_bytes), b"JSON"),
            json_bytes,
            struct.pack("<I4s", len(binary), b"BIN\0"),
            binary,
        ]
    )


@dataclass(frozen=True)
class StructureNode:
    """A node of structure.gltf without geometry: glTF-axes translation and rotation."""

    name: str
    extras: dict[str, Any]
    translation: tuple[float, float, float] | None = None
    rotation: tuple[float, float, float, float] | None = None


def write_structure(
    rooms: list[MeshPart],
    groups: list[StructureNode],
    labels: list[StructureNode],
    sensors: list[StructureNode],
    root_extras: dict[str, Any],
) -> bytes:
    """Serialise the logical model as a .gltf with its buffer embedded as a data URI."""
    writer = _Writer()
    material = writer.material("wall") if rooms else None
    writer.gltf.materials[-1].name = "room-volume" if rooms else None
    room_nodes = [writer.mesh_node(part, material) for part in rooms]

    def plain(nodes: list[StructureNode]) -> list[int]:
        return [
            writer.node(
                node.name,
                node.extras,
                translation=[rounded(v) for v in node.translation] if node.translation else None,
                rotation=[rounded(v, 7) for v in node.rotation] if node.rotation else None,
            )
            for node in nodes
        ]

    sections = [
        writer.node("rooms", {"kind": "rooms"}, children=room_nodes),
        writer.node("groups", {"kind": "groups"}, children=plain(groups)),
        writer.node("labels", {"kind": "labels"}, children=plain(labels)),
        writer.node("sensors", {"kind": "sensors"}, children=plain(sensors)),
    ]
    root = writer.node("structure", root_extras, children=sections)
    writer.gltf.scenes = [pygltflib.Scene(name="structure", nodes=[root])]
    uri = "data:application/octet-stream;base64," + base64.b64encode(bytes(writer.blob)).decode()
    return (writer.json_text(uri) + "\n").encode("utf-8")


def index_triangles(
    triangles: FloatArray,
) -> tuple[FloatArray, FloatArray, NDArray[np.uint32]]:
    """Weld flat-shaded triangles (n, 3, 3) into (vertices, normals, indices), plan metres.

    Vertices are shared only where position and face normal agree, so shading stays flat.
    """
    e1 = triangles[:, 1] - triangles[:, 0]
    e2 = triangles[:, 2] - triangles[:, 0]
    normal = np.cross(e1, e2)
    normal /= np.linalg.norm(normal, axis=1, keepdims=True)
    points = triangles.reshape(-1, 3)
    normals = np.repeat(normal, 3, axis=0)
    key = np.hstack([np.round(points * 1e5), np.round(normals * 1e3)]).astype(np.int64)
    unique, first, inverse = np.unique(key, axis=0, return_index=True, return_inverse=True)
    del unique
    return points[first], normals[first], inverse.reshape(-1).astype(np.uint32)
