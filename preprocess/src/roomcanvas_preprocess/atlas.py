"""16-bit distance volumes packed into PNG texture atlases (spec: docs/distance-atlases.md).

A distance volume ``[z, y, x]`` (see ``distance.py`` for the grid convention) is quantised to
uint16 in ``unit_m`` (default 8 mm, so 0 to 524 m; ``UNREACHABLE`` = 65535 marks blocked and
unreachable voxels; docs/distance-atlases.md says why 8 mm). Each Z slice becomes one tile
(``ny`` pixel rows of ``nx`` pixels, pixel row j = Y index j, pixel column i = X index i);
tiles are laid out row-major, ``columns`` per atlas row, slice k at tile row ``k // columns``
and tile column ``k % columns``.

Before splitting into bytes, each tile row is delta-coded along X modulo 2**16
(``stored[i] = value[i] - value[i - 1]``, ``stored[0] = value[0]``): distances are smooth, so
their differences are small and PNG's own row filters then see second differences, which
deflate compresses about twice as well as the raw values. The high and the low byte of the
stored values go to separate channels (by default separate 8-bit greyscale images, which
compress best; RGB images holding three byte planes are possible). No image has an alpha
channel, so browsers cannot premultiply anything, and no colour chunks (gAMA, iCCP, sRGB) are
written, so they have nothing to colour-manage.
"""

from __future__ import annotations

import io
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray
from PIL import Image

FORMAT = "roomcanvas-distance-atlas"
VERSION = 1
UNIT_M = 0.008
UNREACHABLE = 65535
MAX_VALUE = 65534
ENCODING = "x-delta-u16"

type Point = tuple[float, float, float]


def encode_distances(
    field_m: NDArray[np.floating[Any]], unit_m: float = UNIT_M
) -> NDArray[np.uint16]:
    """Metres (any shape; inf/nan = unreachable) -> uint16 in ``unit_m``, capped at MAX_VALUE."""
    reachable = np.isfinite(field_m)
    scaled = np.rint(np.where(reachable, field_m, 0.0) / unit_m)
    out = np.clip(scaled, 0, MAX_VALUE).astype(np.uint16)
    out[~reachable] = UNREACHABLE
    return out


def decode_distances(values: NDArray[np.uint16], unit_m: float = UNIT_M) -> NDArray[np.float32]:
    """uint16 in ``unit_m`` -> float32 metres, ``inf`` where UNREACHABLE."""
    out = values.astype(np.float32) * np.float32(unit_m)
    out[values == UNREACHABLE] = np.inf
    return out


@dataclass(frozen=True)
class TileLayout:
    """Z slices of a [z, y, x] volume as tiles of tile_height (ny) x tile_width (nx) pixels."""

    columns: int
    rows: int
    tile_width: int
    tile_height: int

    @property
    def width(self) -> int:
        """Atlas width in pixels."""
        return self.columns * self.tile_width

    @property
    def height(self) -> int:
        """Atlas height in pixels."""
        return self.rows * self.tile_height


def tile_layout(shape: Sequence[int]) -> TileLayout:
    """Tile layout for a [z, y, x] volume shape: as close to a square atlas as whole tiles allow."""
    nz, ny, nx = (int(s) for s in shape)
    columns = max(1, min(nz, round(math.sqrt(nz * ny / nx))))
    rows = math.ceil(nz / columns)
    return TileLayout(columns, rows, nx, ny)


def tile_volume(volume: NDArray[np.uint8], layout: TileLayout) -> NDArray[np.uint8]:
    """A [z, y, x] byte volume -> (height, width) atlas image; unused tiles are 0."""
    nz, ny, nx = volume.shape
    padded = np.zeros((layout.rows * layout.columns, ny, nx), dtype=np.uint8)
    padded[:nz] = volume
    grid = padded.reshape(layout.rows, layout.columns, ny, nx)
    return np.ascontiguousarray(grid.transpose(0, 2, 1, 3).reshape(layout.height, layout.width))


def untile_volume(image: NDArray[np.uint8], layout: TileLayout, nz: int) -> NDArray[np.uint8]:
    """A (height, width) atlas image -> the [z, y, x] byte volume of its first nz tiles."""
    ny, nx = layout.tile_height, layout.tile_width
    grid = image[: layout.height, : layout.width].reshape(layout.rows, ny, layout.columns, nx)
    return grid.transpose(0, 2, 1, 3).reshape(-1, ny, nx)[:nz]


def delta_x(values: NDArray[np.uint16]) -> NDArray[np.uint16]:
    """Differences along the last axis (X) modulo 2**16; the first element keeps its value."""
    out = values.copy()
    out[..., 1:] -= values[..., :-1]  # uint16 arithmetic wraps modulo 2**16
    return out


def undelta_x(stored: NDArray[np.uint16]) -> NDArray[np.uint16]:
    """Inverse of ``delta_x``: running sums along the last axis modulo 2**16."""
    return np.cumsum(stored, axis=-1, dtype=np.uint16)


#: zlib level of the PNG files. 7 writes the example home's atlases about 2 % larger than 9 in
#: a quarter of the time (9 spends most of it on the noisy low bytes); deflate runs without
#: the GIL, so the fields' images compress in parallel.
PNG_COMPRESS_LEVEL = 7


def png_bytes(image: NDArray[np.uint8]) -> bytes:
    """An (h, w) or (h, w, 3) byte image as PNG (Pillow's adaptive row filters, zlib level
    ``PNG_COMPRESS_LEVEL``); no colour chunks."""
    mode = "L" if image.ndim == 2 else "RGB"
    buffer = io.BytesIO()
    Image.fromarray(image, mode).save(buffer, format="PNG", compress_level=PNG_COMPRESS_LEVEL)
    return buffer.getvalue()


@dataclass(frozen=True)
class Atlases:
    """PNG files by name and the JSON-able layout that says where every field is."""

    images: dict[str, bytes]
    layout: dict[str, Any]


def encode_atlases(
    fields: Mapping[str, NDArray[np.uint16]],
    *,
    voxel_size: float,
    origin: Point = (0.0, 0.0, 0.0),
    positions: Mapping[str, Point] | None = None,
    channels: int = 1,
    unit_m: float = UNIT_M,
    prefix: str = "distances",
) -> Atlases:
    """Pack uint16 [z, y, x] fields (ids -> volumes; voxel_size, origin in metres) into PNGs.

    ``positions`` gives each point source's position (x, y, z metres) for the layout (fields
    without one, like the outside field, have none). ``channels`` is 1 (greyscale images, one
    byte plane each: the smallest) or 3 (RGB images holding three byte planes each). Byte planes
    are ordered hi, lo per field, fields in the mapping's order.
    """
    if channels not in (1, 3):
        raise ValueError("channels must be 1 (greyscale) or 3 (RGB)")
    if not fields:
        raise ValueError("no fields to encode")
    shapes = {v.shape for v in fields.values()}
    if len(shapes) != 1 or len(next(iter(shapes))) != 3:
        raise ValueError(f"all fields must be 3D volumes of one shape, got {shapes}")
    shape = next(iter(shapes))
    nz, ny, nx = shape
    layout = tile_layout(shape)
    planes: list[tuple[str, str, NDArray[np.uint8]]] = []
    for field_id, volume in fields.items():
        if volume.dtype != np.uint16:
            raise TypeError(f"field {field_id!r} must be uint16, got {volume.dtype}")
        stored = delta_x(volume)
        planes.append((field_id, "hi", tile_volume((stored >> 8).astype(np.uint8), layout)))
        planes.append((field_id, "lo", tile_volume((stored & 0xFF).astype(np.uint8), layout)))

    images: dict[str, bytes] = {}
    image_entries: list[dict[str, Any]] = []
    field_entries: dict[str, dict[str, Any]] = {}
    for start in range(0, len(planes), channels):
        group = planes[start : start + channels]
        name = f"{prefix}-{len(images)}.png"
        if channels == 1:
            pixels = group[0][2]
        else:
            pixels = np.zeros((layout.height, layout.width, 3), dtype=np.uint8)
            for channel, (_, _, plane) in enumerate(group):
                pixels[..., channel] = plane
        images[name] = png_bytes(pixels)
        image_entries.append({"file": name, "channels": channels})
        for channel, (field_id, byte, _) in enumerate(group):
            entry = field_entries.setdefault(field_id, {})
            entry[byte] = {"image": name, "channel": channel}
    for field_id, entry in field_entries.items():
        position = None if positions is None else positions.get(field_id)
        entry["position"] = None if position is None else [float(c) for c in position]

    description: dict[str, Any] = {
        "format": FORMAT,
        "version": VERSION,
        "unit_m": unit_m,
        "unreachable": UNREACHABLE,
        "encoding": ENCODING,
        "grid": {
            "origin": [float(c) for c in origin],
            "voxel_size": float(voxel_size),
            "dims": [nx, ny, nz],
            "axis_order": "zyx",
        },
        "tiles": {
            "slice_axis": "z",
            "tile_width": layout.tile_width,
            "tile_height": layout.tile_height,
            "columns": layout.columns,
            "rows": layout.rows,
            "width": layout.width,
            "height": layout.height,
        },
        "images": image_entries,
        "fields": field_entries,
    }
    return Atlases(images, description)


def _image_planes(png: bytes) -> NDArray[np.uint8]:
    """A PNG's pixels as (h, w, channels) bytes, exactly as stored."""
    with Image.open(io.BytesIO(png)) as image:
        if image.mode not in ("L", "RGB"):
            raise ValueError(f"distance atlases are greyscale or RGB PNGs, got mode {image.mode}")
        pixels = np.asarray(image, dtype=np.uint8)
    return pixels[..., None] if pixels.ndim == 2 else pixels


def decode_atlas(
    layout: Mapping[str, Any], images: Mapping[str, bytes], field_id: str
) -> NDArray[np.uint16]:
    """The exact uint16 [z, y, x] volume of one field from the layout and the PNG files."""
    if layout.get("format") != FORMAT or layout.get("version") != VERSION:
        raise ValueError("not a version 1 RoomCanvas distance atlas layout")
    nx, ny, nz = layout["grid"]["dims"]
    tiles = layout["tiles"]
    tl = TileLayout(tiles["columns"], tiles["rows"], tiles["tile_width"], tiles["tile_height"])
    if (tl.tile_width, tl.tile_height) != (nx, ny):
        raise ValueError("tile size does not match the grid")
    entry = layout["fields"][field_id]
    planes: list[NDArray[np.uint16]] = []
    for byte in ("hi", "lo"):
        where = entry[byte]
        pixels = _image_planes(images[where["image"]])[..., where["channel"]]
        planes.append(untile_volume(pixels, tl, nz).astype(np.uint16))
    stored = (planes[0] << np.uint16(8)) | planes[1]
    return undelta_x(stored.astype(np.uint16, copy=False))


def decode_atlases(
    layout: Mapping[str, Any], images: Mapping[str, bytes]
) -> dict[str, NDArray[np.uint16]]:
    """Every field of a layout, by id."""
    return {field_id: decode_atlas(layout, images, field_id) for field_id in layout["fields"]}
