"""A bundle's geodesic distance fields: decoded from its PNG atlases, sampled at any point.

Plain module (numpy and Pillow only, no Home Assistant), spec in docs/distance-atlases.md.

Conventions: metres, glTF axes (X right, Y up, Z towards the viewer). Volumes are uint16 arrays
``[z, y, x]`` in the layout's ``unit_m``; ``UNREACHABLE`` marks blocked and unreachable voxels.
The grid's ``origin`` is its minimum corner; voxel ``[k, j, i]`` has its centre at
``origin + (i + 0.5, j + 0.5, k + 0.5) * voxel_size``.

Sampling between voxel centres is trilinear over the eight surrounding centres, with two rules
near obstacles: unreachable corners are left out and the remaining weights renormalised, and a
corner whose distance differs from the reference corner's (the reachable corner nearest the
point) by more than the straight distance between them is left out too, as it lies on the other
side of an obstacle (geodesic distance cannot change faster than that between mutually visible
points). A point is unreachable (``inf``) outside the grid or when no corner is left. For a point
source (a sensor) the trilinear interpolation is applied to the difference between the geodesic
and the straight-line distance, and the straight-line distance to the point is added back: that
difference is zero wherever the sensor is in sight, so sampling is exact there and the distance
falls to exactly 0 at the sensor.
"""

from __future__ import annotations

import io
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray
from PIL import Image

FORMAT = "roomcanvas-distance-atlas"
VERSION = 1
UNREACHABLE = 65535
ENCODING = "x-delta-u16"

type Point = tuple[float, float, float]


class DistanceAtlasError(ValueError):
    """The bundle's distance description or images are not a valid version 1 atlas."""


@dataclass(frozen=True)
class GridGeometry:
    """A voxel grid: origin (x, y, z) of its minimum corner and voxel size in metres."""

    origin: Point
    voxel_size: float
    dims: tuple[int, int, int]  # (nx, ny, nz)

    @property
    def shape(self) -> tuple[int, int, int]:
        """Array shape (nz, ny, nx)."""
        nx, ny, nz = self.dims
        return (nz, ny, nx)

    def voxel_coordinates(self, points: NDArray[np.float64]) -> NDArray[np.float64]:
        """Points (n, 3) x, y, z in metres -> voxel units (n, 3) x, y, z, centres at integers."""
        out: NDArray[np.float64] = (points - np.asarray(self.origin)) / self.voxel_size - 0.5
        return out

    def centres(self, index: NDArray[np.intp]) -> NDArray[np.float64]:
        """Flat [z, y, x] voxel indices -> their centres (n, 3) x, y, z in metres."""
        k, j, i = np.unravel_index(index, self.shape)
        ijk = np.stack([i, j, k], axis=-1).astype(np.float64)
        return np.asarray(self.origin) + (ijk + 0.5) * self.voxel_size


@dataclass(frozen=True)
class DistanceField:
    """One decoded field: uint16 [z, y, x] values and the point source's position (metres)."""

    field_id: str
    values: NDArray[np.uint16]
    position: Point | None


def _planes(png: bytes) -> NDArray[np.uint8]:
    """A PNG's pixels as (h, w, channels) bytes, exactly as stored."""
    with Image.open(io.BytesIO(png)) as image:
        if image.mode not in ("L", "RGB"):
            raise DistanceAtlasError(f"distance images are greyscale or RGB, got {image.mode}")
        pixels = np.asarray(image, dtype=np.uint8)
    return pixels[..., None] if pixels.ndim == 2 else pixels


def decode_field(
    description: Mapping[str, Any], images: Mapping[str, NDArray[np.uint8]], field_id: str
) -> NDArray[np.uint16]:
    """The uint16 [z, y, x] volume of one field; images: file name -> (h, w, channels) bytes."""
    nx, ny, nz = description["grid"]["dims"]
    tiles = description["tiles"]
    columns, rows = tiles["columns"], tiles["rows"]
    if (tiles["tile_width"], tiles["tile_height"]) != (nx, ny) or columns * rows < nz:
        raise DistanceAtlasError("the tile layout does not match the grid")
    entry = description["fields"][field_id]
    planes: list[NDArray[np.uint16]] = []
    for byte in ("hi", "lo"):
        where = entry[byte]
        pixels = images[where["image"]]
        if pixels.shape[0] < rows * ny or pixels.shape[1] < columns * nx:
            raise DistanceAtlasError(f"image {where['image']} is smaller than the tile layout")
        plane = pixels[: rows * ny, : columns * nx, where["channel"]]
        volume = plane.reshape(rows, ny, columns, nx).transpose(0, 2, 1, 3).reshape(-1, ny, nx)
        planes.append(volume[:nz].astype(np.uint16))
    stored = (planes[0] << 8) | planes[1]
    return np.cumsum(stored, axis=-1, dtype=np.uint16)  # undo the X deltas, modulo 2**16


class DistanceFields:
    """All distance fields of a bundle, with sampling in metres."""

    def __init__(
        self, geometry: GridGeometry, unit_m: float, fields: Mapping[str, DistanceField]
    ) -> None:
        """Fields sharing one grid; values in ``unit_m`` metres."""
        self.geometry = geometry
        self.unit_m = unit_m
        self.fields = dict(fields)

    @classmethod
    def from_description(
        cls, description: Mapping[str, Any], read_image: Callable[[str], bytes]
    ) -> DistanceFields:
        """Decode bundle.json's ``distance_volumes``; ``read_image`` returns a PNG's bytes."""
        if description.get("format") != FORMAT or description.get("version") != VERSION:
            raise DistanceAtlasError("not a version 1 RoomCanvas distance atlas description")
        if description.get("encoding") != ENCODING or description["grid"]["axis_order"] != "zyx":
            raise DistanceAtlasError("unsupported distance atlas encoding or axis order")
        grid = description["grid"]
        geometry = GridGeometry(
            origin=(float(grid["origin"][0]), float(grid["origin"][1]), float(grid["origin"][2])),
            voxel_size=float(grid["voxel_size"]),
            dims=(int(grid["dims"][0]), int(grid["dims"][1]), int(grid["dims"][2])),
        )
        images = {
            entry["file"]: _planes(read_image(entry["file"])) for entry in description["images"]
        }
        fields: dict[str, DistanceField] = {}
        for field_id, entry in description["fields"].items():
            position = entry.get("position")
            fields[field_id] = DistanceField(
                field_id,
                decode_field(description, images, field_id),
                None
                if position is None
                else (float(position[0]), float(position[1]), float(position[2])),
            )
        return cls(geometry, float(description["unit_m"]), fields)

    def metres_at_voxels(self, field_id: str, index: NDArray[np.intp]) -> NDArray[np.float64]:
        """Distances (metres, inf = unreachable) at flat [z, y, x] voxel indices."""
        raw = self.fields[field_id].values.reshape(-1)[index]
        out = raw.astype(np.float64) * self.unit_m
        out[raw == UNREACHABLE] = np.inf
        return out

    def sample(self, field_id: str, points: ArrayLike) -> NDArray[np.float64]:
        """Geodesic distances (metres, inf = unreachable) at points (n, 3) x, y, z in metres."""
        field = self.fields[field_id]
        geometry = self.geometry
        p = np.atleast_2d(np.asarray(points, dtype=np.float64))
        u = geometry.voxel_coordinates(p)
        dims = np.asarray(geometry.dims)
        inside = np.all((u >= -0.5) & (u <= dims - 0.5), axis=1)
        u = np.clip(u, 0.0, dims - 1)
        base = np.minimum(np.floor(u), np.maximum(dims - 2, 0)).astype(np.intp)
        frac = u - base

        corner_values = np.empty((p.shape[0], 8))
        corner_weights = np.empty((p.shape[0], 8))
        corner_centres = np.empty((p.shape[0], 8, 3))
        nx, ny, _ = geometry.dims
        flat_values = field.values.reshape(-1)
        for c in range(8):
            offset = np.array([c & 1, (c >> 1) & 1, (c >> 2) & 1])
            ijk = np.minimum(base + offset, dims - 1)
            weight = np.prod(np.where(offset == 1, frac, 1.0 - frac), axis=1)
            raw = flat_values[(ijk[:, 2] * ny + ijk[:, 1]) * nx + ijk[:, 0]]
            values = raw.astype(np.float64) * self.unit_m
            values[raw == UNREACHABLE] = np.inf
            corner_values[:, c] = values
            corner_weights[:, c] = weight
            corner_centres[:, c] = np.asarray(geometry.origin) + (ijk + 0.5) * geometry.voxel_size
        reachable = np.isfinite(corner_values)

        # the reference corner: the reachable corner of largest weight (nearest the point)
        ranked = np.where(reachable, corner_weights, -1.0)
        ref = np.argmax(ranked, axis=1)
        rows = np.arange(p.shape[0])
        ref_value = corner_values[rows, ref]
        ref_centre = corner_centres[rows, ref]
        gap = np.linalg.norm(corner_centres - ref_centre[:, None, :], axis=2)
        with np.errstate(invalid="ignore"):
            same_side = np.abs(corner_values - ref_value[:, None]) <= gap + 2 * self.unit_m
        use = reachable & same_side
        weights = np.where(use, corner_weights, 0.0)
        total = weights.sum(axis=1)
        # points exactly on a left-out corner's side of the cell still need some weight
        fallback = use.any(axis=1) & (total <= 0.0)
        weights[fallback] = use[fallback].astype(np.float64)
        total = weights.sum(axis=1)

        if field.position is not None:
            source = np.asarray(field.position)
            straight = np.linalg.norm(corner_centres - source, axis=2)
            residual = np.where(use, corner_values - straight, 0.0)
            result = (weights * residual).sum(axis=1) / np.where(total > 0, total, 1.0)
            result += np.linalg.norm(p - source, axis=1)
        else:
            result = (weights * np.where(use, corner_values, 0.0)).sum(axis=1)
            result /= np.where(total > 0, total, 1.0)
        result[~inside | (total <= 0.0)] = np.inf
        return np.asarray(np.maximum(result, 0.0))
