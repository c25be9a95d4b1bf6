"""16-bit distance volumes packed into PNG texture atlases (spec: docs/distance-atlases.md).

A distance volume ``[z, y, x]`` (see ``distance.py`` for the grid convention) is quantised to
uint16 in ``unit_m`` (default 8 mm, so 0 to 524 m; ``UNREACHABLE`` = 65535 marks blocked and
unreachable voxels; docs/distance-atlases.md says why 8 mm). Each Z slice becomes one tile
(``ny`` pixel rows of ``nx`` pixels, pixel row j = Y index j, pixel column i = X index i);
tiles are laid out row-major, ``columns`` per atlas row, slice k at tile row ``k // columns``
and tile column ``k % columns``.

The values are predicted from their neighbours, and only what
the prediction misses is stored (``lorenzo-mean-2bit``, the preprocessor's encoding): the
prediction is the mean of the three planar Lorenzo predictors ``a + b - ab`` over the voxel's
causal neighbours along X, Y and Z, and the residual, zigzag-coded, is mostly 0, 1 or 2: each
is a 2-bit symbol, four to a byte, and larger ones follow as 16-bit escapes, all in one byte
stream per field (an image of STREAM_WIDTH pixels per row). Voxels outside one shared mask (the
blocked ones, a tiled image) carry no value. The prediction and the stream are in ``residuals.py``.

The older ``x-delta-u16`` stores each tile row's differences along X; it is still read, and
written on request. The high and the low byte of its stored values go to separate channels (by
default separate 8-bit greyscale tiled images, which compress best; RGB images holding three
byte planes are possible). No image has an alpha channel, so browsers cannot premultiply anything,
and no colour chunks (gAMA, iCCP, sRGB) are written, so they have nothing to colour-manage.
"""

from __future__ import annotations

import io
import math
import struct
import zlib
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray
from PIL import Image

from .residuals import (
    MAX_VALUE,
    UNREACHABLE,
    pack_residuals,
    predict_residuals,
    unpack_residuals,
    unpredict_residuals,
)

FORMAT = "roomcanvas-distance-atlas"
VERSION = 1
UNIT_M = 0.008
#: The encoding the preprocessor writes: residuals of the mean planar Lorenzo prediction.
ENCODING = "lorenzo-mean-2bit"
#: The first encoding: differences along X (bundles of earlier releases; still read).
X_DELTA = "x-delta-u16"
ENCODINGS = (ENCODING, X_DELTA)
#: The shared mask's image: 255 where a voxel carries a value, 0 where it is blocked (not
#: named ``distances-…``, so that no field's image can have its name).
MASK_FILE = "distance-mask.png"
#: Pixels per row of a field's residual image (its last row is padded with zeros).
STREAM_WIDTH = 1024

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


#: zlib level of x-delta PNG files. 7 writes them about 2 % larger than 9 in a quarter of the
#: time (9 spends most of it on the noisy low bytes); deflate runs without the GIL, so the
#: fields' images compress in parallel.
PNG_COMPRESS_LEVEL = 7
#: zlib level of residual images, with zlib's strategy for filtered data (fewer, longer
#: matches): on the example home 0.115 bytes per voxel per field, and level 9 only 0.2 % less.
RESIDUAL_COMPRESS_LEVEL = 6


def png_bytes(image: NDArray[np.uint8]) -> bytes:
    """An (h, w) or (h, w, 3) byte image as PNG (Pillow's adaptive row filters, zlib level
    ``PNG_COMPRESS_LEVEL``); no colour chunks."""
    mode = "L" if image.ndim == 2 else "RGB"
    buffer = io.BytesIO()
    Image.fromarray(image, mode).save(buffer, format="PNG", compress_level=PNG_COMPRESS_LEVEL)
    return buffer.getvalue()


def _chunk(kind: bytes, data: bytes) -> bytes:
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))


def _deflate(data: bytes, level: int) -> bytes:
    compressor = zlib.compressobj(level, zlib.DEFLATED, 15, 8, zlib.Z_FILTERED)
    return compressor.compress(data) + compressor.flush()


def unfiltered_png_bytes(image: NDArray[np.uint8], level: int = RESIDUAL_COMPRESS_LEVEL) -> bytes:
    """An (h, w) or (h, w, 3) byte image as PNG with every row unfiltered (filter type 0).

    For residuals, which are what is left after a prediction: PNG's row filters would predict
    them again and only add noise, and Pillow chooses its filters itself, so the few bytes of
    PNG structure (signature, IHDR, one IDAT, IEND) are written here; no colour chunks.
    """
    height, width = image.shape[:2]
    channels = 1 if image.ndim == 2 else image.shape[2]
    if image.dtype != np.uint8 or channels not in (1, 3):
        raise ValueError("an atlas image is 8-bit greyscale or RGB")
    rows = np.zeros((height, 1 + width * channels), dtype=np.uint8)
    rows[:, 1:] = image.reshape(height, width * channels)
    header = struct.pack(">IIBBBBB", width, height, 8, 0 if channels == 1 else 2, 0, 0, 0)
    return (
        b"\x89PNG\r\n\x1a\n"
        + _chunk(b"IHDR", header)
        + _chunk(b"IDAT", _deflate(rows.tobytes(), level))
        + _chunk(b"IEND", b"")
    )


def _check_fields(
    fields: Mapping[str, NDArray[np.uint16]], channels: int, encoding: str
) -> tuple[int, int, int]:
    """The one [z, y, x] shape of the fields to encode; ValueError for what cannot be."""
    if channels not in (1, 3):
        raise ValueError("channels must be 1 (greyscale) or 3 (RGB)")
    if encoding not in ENCODINGS:
        raise ValueError(f"unknown encoding {encoding!r}; known: {', '.join(ENCODINGS)}")
    if encoding == ENCODING and channels != 1:
        raise ValueError(f"channels other than 1 are for {X_DELTA} only")
    if not fields:
        raise ValueError("no fields to encode")
    shapes = {v.shape for v in fields.values()}
    if len(shapes) != 1 or len(next(iter(shapes))) != 3:
        raise ValueError(f"all fields must be 3D volumes of one shape, got {shapes}")
    nz, ny, nx = next(iter(shapes))
    return (nz, ny, nx)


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
    encoding: str = ENCODING,
    coded: NDArray[np.bool_] | None = None,
) -> Atlases:
    """Pack uint16 [z, y, x] fields (ids -> volumes; voxel_size, origin in metres) into PNGs.

    ``positions`` gives each point source's position (x, y, z metres) for the layout (fields
    without one, like the outside field, have none). Fields keep the mapping's order.

    ``encoding`` is ENCODING or X_DELTA. ENCODING writes one residual image per field,
    ``<prefix>-<field id>.png``, and the mask ``coded`` (the voxels that carry a value; by
    default those some field reaches) as MASK_FILE: fields encoded apart with the same mask name
    the same file with the same bytes. X_DELTA writes byte planes, hi and lo per field, as
    ``<prefix>-<n>.png``: ``channels`` 1 (greyscale images, one plane each: the smallest) or 3
    (RGB images holding three planes each).
    """
    shape = _check_fields(fields, channels, encoding)
    for field_id, volume in fields.items():
        if volume.dtype != np.uint16:
            raise TypeError(f"field {field_id!r} must be uint16, got {volume.dtype}")
    nz, ny, nx = shape
    layout = tile_layout(shape)
    images: dict[str, bytes] = {}
    image_entries: list[dict[str, Any]] = []
    field_entries: dict[str, dict[str, Any]] = {}
    description: dict[str, Any] = {
        "format": FORMAT,
        "version": VERSION,
        "unit_m": unit_m,
        "unreachable": UNREACHABLE,
        "encoding": encoding,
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
    if encoding == X_DELTA:
        planes, entries, planes_of = _x_delta_planes(fields, layout, channels, prefix)
        images.update(planes)
        image_entries.extend(entries)
        field_entries.update(planes_of)
    else:
        if coded is None:
            coded = np.logical_or.reduce([v != UNREACHABLE for v in fields.values()])
        if coded.shape != shape:
            raise ValueError(f"the mask's shape {coded.shape} is not the fields' {shape}")
        description["stream_width"] = STREAM_WIDTH
        for field_id, volume in fields.items():
            stream = pack_residuals(predict_residuals(volume, coded)[coded])
            name = f"{prefix}-{field_id}.png"
            images[name] = unfiltered_png_bytes(_stream_image(stream))
            image_entries.append({"file": name, "channels": 1})
            field_entries[field_id] = {"data": {"image": name, "bytes": len(stream)}}
        images[MASK_FILE] = unfiltered_png_bytes(
            tile_volume(np.where(coded, 255, 0).astype(np.uint8), layout)
        )
        image_entries.append({"file": MASK_FILE, "channels": 1})
        description["mask"] = {"image": MASK_FILE, "channel": 0}
    for field_id, entry in field_entries.items():
        position = None if positions is None else positions.get(field_id)
        entry["position"] = None if position is None else [float(c) for c in position]
    return Atlases(images, description)


def _stream_image(stream: bytes) -> NDArray[np.uint8]:
    """A byte stream as a greyscale image of STREAM_WIDTH pixels per row, the last row padded
    with zeros (at least one row)."""
    rows = max(1, -(-len(stream) // STREAM_WIDTH))
    pixels = np.zeros(rows * STREAM_WIDTH, dtype=np.uint8)
    pixels[: len(stream)] = np.frombuffer(stream, dtype=np.uint8)
    return pixels.reshape(rows, STREAM_WIDTH)


def _x_delta_planes(
    fields: Mapping[str, NDArray[np.uint16]], layout: TileLayout, channels: int, prefix: str
) -> tuple[dict[str, bytes], list[dict[str, Any]], dict[str, dict[str, Any]]]:
    """The X_DELTA byte planes of the fields as tiled images (hi, lo per field, in order): the
    images, their entries and each field's planes."""
    images: dict[str, bytes] = {}
    image_entries: list[dict[str, Any]] = []
    field_entries: dict[str, dict[str, Any]] = {}
    planes: list[tuple[str, str, NDArray[np.uint8]]] = []
    for field_id, volume in fields.items():
        stored = delta_x(volume)
        planes.append((field_id, "hi", tile_volume((stored >> 8).astype(np.uint8), layout)))
        planes.append((field_id, "lo", tile_volume((stored & 0xFF).astype(np.uint8), layout)))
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
    return images, image_entries, field_entries


def _image_planes(png: bytes) -> NDArray[np.uint8]:
    """A PNG's pixels as (h, w, channels) bytes, exactly as stored."""
    with Image.open(io.BytesIO(png)) as image:
        if image.mode not in ("L", "RGB"):
            raise ValueError(f"distance atlases are greyscale or RGB PNGs, got mode {image.mode}")
        pixels = np.asarray(image, dtype=np.uint8)
    return pixels[..., None] if pixels.ndim == 2 else pixels


def _layout_planes(
    layout: Mapping[str, Any], images: Mapping[str, bytes], where: Mapping[str, Any]
) -> NDArray[np.uint16]:
    nx, ny, nz = layout["grid"]["dims"]
    tiles = layout["tiles"]
    tl = TileLayout(tiles["columns"], tiles["rows"], tiles["tile_width"], tiles["tile_height"])
    if (tl.tile_width, tl.tile_height) != (nx, ny):
        raise ValueError("tile size does not match the grid")
    pixels = _image_planes(images[where["image"]])[..., where["channel"]]
    return untile_volume(pixels, tl, nz).astype(np.uint16)


def _stored(
    layout: Mapping[str, Any], images: Mapping[str, bytes], field_id: str
) -> NDArray[np.uint16]:
    entry = layout["fields"][field_id]
    hi, lo = (_layout_planes(layout, images, entry[byte]) for byte in ("hi", "lo"))
    return ((hi << np.uint16(8)) | lo).astype(np.uint16, copy=False)


def decode_atlases(
    layout: Mapping[str, Any], images: Mapping[str, bytes]
) -> dict[str, NDArray[np.uint16]]:
    """The exact uint16 [z, y, x] volume of every field of a layout, by id."""
    if layout.get("format") != FORMAT or layout.get("version") != VERSION:
        raise ValueError("not a version 1 RoomCanvas distance atlas layout")
    encoding = layout.get("encoding")
    if encoding not in ENCODINGS:
        raise ValueError(f"unknown distance atlas encoding {encoding!r}")
    ids = list(layout["fields"])
    if encoding == X_DELTA:
        return {field_id: undelta_x(_stored(layout, images, field_id)) for field_id in ids}
    coded = _layout_planes(layout, images, layout["mask"]) != 0
    stored = np.zeros((len(ids), *coded.shape), dtype=np.uint16)
    for n, field_id in enumerate(ids):
        data = layout["fields"][field_id]["data"]
        pixels = _image_planes(images[data["image"]])[..., 0].reshape(-1)
        stored[n][coded] = unpack_residuals(pixels[: data["bytes"]], int(coded.sum()))
    decoded = unpredict_residuals(stored, coded)
    return {field_id: decoded[n] for n, field_id in enumerate(ids)}


def decode_atlas(
    layout: Mapping[str, Any], images: Mapping[str, bytes], field_id: str
) -> NDArray[np.uint16]:
    """The exact uint16 [z, y, x] volume of one field from the layout and the PNG files."""
    return decode_atlases({**layout, "fields": {field_id: layout["fields"][field_id]}}, images)[
        field_id
    ]
