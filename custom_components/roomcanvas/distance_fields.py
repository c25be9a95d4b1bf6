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
import math
import struct
import zlib
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any, Final

import numpy as np
from numpy.typing import ArrayLike, NDArray
from PIL import Image

from .atlas_prediction import UNREACHABLE, unpack, unpredict

FORMAT = "roomcanvas-distance-atlas"
VERSION = 1
#: The preprocessor's encoding (residuals of a prediction from the neighbours, with one shared
#: mask) and the first one (differences along X), which earlier bundles have.
PREDICTED = "lorenzo-mean-2bit"
X_DELTA = "x-delta-u16"
ENCODINGS: Final = (PREDICTED, X_DELTA)

type Point = tuple[float, float, float]


#: The largest grid decoded: voxels along each axis and in all (the example has 134 × 34 × 111,
#: half a million; a large home at 5 cm a few million). Each field takes 2 bytes per voxel.
MAX_AXIS_VOXELS: Final = 4096
MAX_GRID_VOXELS: Final = 1 << 24
#: The largest atlas image decoded, in pixels (checked from its header, before decoding).
MAX_IMAGE_PIXELS: Final = 1 << 26

PNG_SIGNATURE: Final = b"\x89PNG\r\n\x1a\n"
#: Signature, then the IHDR chunk: length, type, 13 bytes of data and its CRC.
PNG_HEADER_BYTES: Final = 33
#: PNG colour types: greyscale and RGB (truecolour), the two an atlas image may have.
_COLOUR_TYPES: Final = {1: 0, 3: 2}
_COLOUR_NAMES: Final = {0: "greyscale", 2: "RGB", 3: "palette", 4: "greyscale+alpha", 6: "RGBA"}


class DistanceAtlasError(ValueError):
    """The bundle's distance description or images are not a valid version 1 atlas.

    ``file`` is the image at fault (``problem`` then reads after its name), or None when the
    description itself is.
    """

    def __init__(self, problem: str, file: str | None = None) -> None:
        """``problem``: what is wrong, e.g. ``is not a PNG image`` for a ``file``."""
        super().__init__(problem if file is None else f"{file} {problem}")
        self.problem = problem
        self.file = file


@dataclass(frozen=True, slots=True)
class AtlasLayout:
    """A checked description's sizes, as integers, and its images' channel counts."""

    dims: tuple[int, int, int]  # (nx, ny, nz)
    columns: int
    rows: int
    width: int
    height: int
    channels: dict[str, int]  # image file -> 1 or 3
    #: image file -> (width, height): the atlas' size, or a residual image's (predicted code)
    sizes: dict[str, tuple[int, int]]


@dataclass(frozen=True, slots=True)
class PngHeader:
    """What a PNG's IHDR chunk says."""

    width: int
    height: int
    bit_depth: int
    colour_type: int


def _whole(value: Any, what: str) -> int:
    if isinstance(value, bool) or not isinstance(value, int | float) or value != int(value):
        raise DistanceAtlasError(f"{what} must be a whole number, not {value!r}")
    return int(value)


def check_description(description: Mapping[str, Any]) -> AtlasLayout:
    """Check that a ``distance_volumes`` description can be decoded, before any image is read.

    The grid is within MAX_AXIS_VOXELS and MAX_GRID_VOXELS, the tiles are the layout of
    docs/distance-atlases.md (one ``nx`` × ``ny`` tile per Z slice, ``rows = ceil(nz /
    columns)``, the atlas exactly ``columns`` × ``rows`` tiles, at most MAX_IMAGE_PIXELS), and
    every field's planes name a listed image and one of its channels.
    """
    if description.get("format") != FORMAT or description.get("version") != VERSION:
        raise DistanceAtlasError("not a version 1 RoomCanvas distance atlas description")
    grid, tiles = description["grid"], description["tiles"]
    encoding = description.get("encoding")
    if encoding not in ENCODINGS or grid["axis_order"] != "zyx":
        raise DistanceAtlasError(
            f"unsupported distance atlas encoding {encoding!r} or axis order "
            f"{grid['axis_order']!r} (this release reads {', '.join(ENCODINGS)}; zyx)"
        )
    for key in ("mask", "stream_width"):
        if (encoding == PREDICTED) != (key in description):
            raise DistanceAtlasError(
                f"the {encoding} encoding {'needs' if encoding == PREDICTED else 'has no'} {key}"
            )
    nx, ny, nz = (_whole(n, "grid.dims") for n in grid["dims"])
    if not all(1 <= n <= MAX_AXIS_VOXELS for n in (nx, ny, nz)):
        raise DistanceAtlasError(
            f"grid.dims {[nx, ny, nz]} must each be 1 to {MAX_AXIS_VOXELS} voxels"
        )
    if nx * ny * nz > MAX_GRID_VOXELS:
        raise DistanceAtlasError(
            f"the grid has {nx * ny * nz:,} voxels, more than the {MAX_GRID_VOXELS:,} decoded"
        )
    sizes = {
        key: _whole(tiles[key], f"tiles.{key}")
        for key in ("tile_width", "tile_height", "columns", "rows", "width", "height")
    }
    columns, rows = sizes["columns"], sizes["rows"]
    if (
        (sizes["tile_width"], sizes["tile_height"]) != (nx, ny)
        or columns < 1
        or rows != math.ceil(nz / columns)
        or (sizes["width"], sizes["height"]) != (columns * nx, rows * ny)
    ):
        raise DistanceAtlasError(
            f"the tile layout does not match the grid: {nx} × {ny} × {nz} voxels need tiles of "
            f"{nx} × {ny} pixels, rows = ceil({nz} / columns) and an atlas of columns × {nx} by "
            f"rows × {ny} pixels; tiles are {tiles!r}"
        )
    if sizes["width"] * sizes["height"] > MAX_IMAGE_PIXELS:
        raise DistanceAtlasError(
            f"the atlas images would have {sizes['width'] * sizes['height']:,} pixels each, "
            f"more than the {MAX_IMAGE_PIXELS:,} decoded"
        )
    channels: dict[str, int] = {}
    for image in description["images"]:
        if image["file"] in channels:
            raise DistanceAtlasError(f"image {image['file']!r} is listed twice")
        channels[image["file"]] = _whole(image["channels"], "images[].channels")
    image_sizes = _check_planes(description, channels, (sizes["width"], sizes["height"]))
    return AtlasLayout(
        (nx, ny, nz), columns, rows, sizes["width"], sizes["height"], channels, image_sizes
    )


#: The widest residual image read, and the longest stream (bytes).
MAX_STREAM_WIDTH: Final = 1 << 14
MAX_STREAM_BYTES: Final = 1 << 26


type _References = list[tuple[str, Mapping[str, Any]]]


def _references(description: Mapping[str, Any]) -> tuple[_References, _References]:
    """What names an image: the tiled planes (fields' hi and lo, the mask) and the residual
    streams, each with the words that say which it is."""
    planes: _References = []
    streams: _References = []
    predicted = description["encoding"] == PREDICTED
    for field_id, entry in description["fields"].items():
        parts = ("data",) if predicted else ("hi", "lo")
        missing = [part for part in parts if part not in entry]
        if missing:
            raise DistanceAtlasError(
                f"field {field_id!r} has no {' and no '.join(missing)} in {description['encoding']}"
            )
        if predicted:
            streams.append((f"field {field_id!r} has its residuals", entry["data"]))
        else:
            planes.extend((f"field {field_id!r} has its {b} plane", entry[b]) for b in parts)
    if "mask" in description:
        planes.append(("the mask is", description["mask"]))
    return planes, streams


def _check_planes(
    description: Mapping[str, Any], channels: Mapping[str, int], atlas: tuple[int, int]
) -> dict[str, tuple[int, int]]:
    """Every field's planes (or residual stream) and the mask name a listed image and one of its
    channels; the size each image must have."""
    planes, streams = _references(description)
    sizes: dict[str, tuple[int, int]] = {}
    for what, plane in planes:
        name, channel = plane["image"], _whole(plane["channel"], "channel")
        if name not in channels:
            raise DistanceAtlasError(f"{what} in {name!r}, which is not one of its images")
        if not 0 <= channel < channels[name]:
            raise DistanceAtlasError(
                f"{what} in channel {channel} of {name!r}, which has {channels[name]} channel(s)"
            )
        sizes[name] = atlas
    if streams:
        width = _whole(description.get("stream_width"), "stream_width")
        if not 1 <= width <= MAX_STREAM_WIDTH:
            raise DistanceAtlasError(f"stream_width {width} must be 1 to {MAX_STREAM_WIDTH}")
    for what, stream in streams:
        name, length = stream["image"], _whole(stream["bytes"], "bytes")
        if name not in channels or channels[name] != 1:
            raise DistanceAtlasError(f"{what} in {name!r}, which is not one of its grey images")
        if not 0 <= length <= MAX_STREAM_BYTES:
            raise DistanceAtlasError(f"{what} in {length} bytes, not 0 to {MAX_STREAM_BYTES}")
        size = (width, max(1, -(-length // width)))
        if sizes.setdefault(name, size) != size:
            raise DistanceAtlasError(f"{what} in {name!r}, which holds something else too")
    return sizes


def read_png_header(head: bytes, file: str) -> PngHeader:
    """Read a PNG's size and pixel format from its first PNG_HEADER_BYTES (nothing decoded)."""
    if len(head) < PNG_HEADER_BYTES or not head.startswith(PNG_SIGNATURE):
        raise DistanceAtlasError("is not a PNG image", file)
    length, kind = struct.unpack(">I4s", head[8:16])
    if (length, kind) != (13, b"IHDR"):
        raise DistanceAtlasError("is not a PNG image: it does not start with its header", file)
    (crc,) = struct.unpack(">I", head[29:33])
    if zlib.crc32(head[12:29]) != crc:
        raise DistanceAtlasError("has a damaged PNG header (its checksum does not match)", file)
    width, height, depth, colour, compression, filtering, interlace = struct.unpack(
        ">IIBBBBB", head[16:29]
    )
    if compression != 0 or filtering != 0 or interlace not in (0, 1):
        raise DistanceAtlasError("has an invalid PNG header", file)
    return PngHeader(width, height, depth, colour)


def check_png_header(header: PngHeader, layout: AtlasLayout, file: str) -> None:
    """Check that an image's header matches the description: 8-bit greyscale (1 channel) or RGB
    (3 channels) as listed, exactly the atlas' size."""
    channels = layout.channels[file]
    if header.bit_depth != 8 or header.colour_type != _COLOUR_TYPES[channels]:
        colour = _COLOUR_NAMES.get(header.colour_type, f"colour type {header.colour_type}")
        raise DistanceAtlasError(
            f"is a PNG of {header.bit_depth}-bit {colour} pixels; distance images are 8-bit "
            f"greyscale or RGB, and bundle.json lists it with {channels} channel(s)",
            file,
        )
    width, height = layout.sizes.get(file, (layout.width, layout.height))
    if (header.width, header.height) != (width, height):
        what = "tile layout" if (width, height) == (layout.width, layout.height) else "stream"
        raise DistanceAtlasError(
            f"is {header.width} × {header.height} pixels, not the {width} × {height} of the {what}",
            file,
        )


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


def _planes(png: bytes, layout: AtlasLayout, file: str) -> NDArray[np.uint8]:
    """A PNG's pixels as (h, w, channels) bytes, exactly as stored; its header is checked
    first, and Pillow's own complaints (a damaged or truncated image) name the file."""
    check_png_header(read_png_header(png[:PNG_HEADER_BYTES], file), layout, file)
    try:
        with Image.open(io.BytesIO(png), formats=["PNG"]) as image:
            mode = image.mode
            pixels = np.asarray(image, dtype=np.uint8) if mode in ("L", "RGB") else None
    except (OSError, SyntaxError, ValueError, EOFError, zlib.error, struct.error) as err:
        # OSError covers Pillow's UnidentifiedImageError and a truncated or damaged stream.
        raise DistanceAtlasError(f"cannot be decoded as a PNG image: {err}", file) from err
    except Image.DecompressionBombError as err:
        # The header check allows fewer pixels than Pillow's default limit; a lower limit set
        # for all of Home Assistant still holds.
        raise DistanceAtlasError(f"is too large to decode: {err}", file) from err
    if pixels is None:
        raise DistanceAtlasError(f"distance images are greyscale or RGB, got {mode}", file)
    pixels = pixels[..., None] if pixels.ndim == 2 else pixels
    width, height = layout.sizes.get(file, (layout.width, layout.height))
    if pixels.shape != (height, width, layout.channels[file]):
        raise DistanceAtlasError(
            f"decodes to {pixels.shape[1]} × {pixels.shape[0]} pixels of {pixels.shape[2]} "
            f"channel(s), not what its header says",
            file,
        )
    return pixels


def _plane(
    layout: AtlasLayout, images: Mapping[str, NDArray[np.uint8]], where: Mapping[str, Any]
) -> NDArray[np.uint16]:
    """One byte plane as a [z, y, x] volume."""
    nx, ny, nz = layout.dims
    columns, rows = layout.columns, layout.rows
    pixels = images[where["image"]]
    if pixels.shape[0] < rows * ny or pixels.shape[1] < columns * nx:
        raise DistanceAtlasError("is smaller than the tile layout", where["image"])
    plane = pixels[: rows * ny, : columns * nx, int(where["channel"])]
    volume = plane.reshape(rows, ny, columns, nx).transpose(0, 2, 1, 3).reshape(-1, ny, nx)
    return volume[:nz].astype(np.uint16)


def decode_fields(
    description: Mapping[str, Any], images: Mapping[str, NDArray[np.uint8]]
) -> dict[str, NDArray[np.uint16]]:
    """The uint16 [z, y, x] volume of every field, by id; images: file name -> (h, w, channels)
    bytes."""
    layout = check_description(description)
    ids = list(description["fields"])
    if description["encoding"] == X_DELTA:
        # undo the X deltas, modulo 2**16
        return {
            field_id: np.cumsum(
                (_plane(layout, images, entry["hi"]) << 8) | _plane(layout, images, entry["lo"]),
                axis=-1,
                dtype=np.uint16,
            )
            for field_id, entry in description["fields"].items()
        }
    coded = _plane(layout, images, description["mask"]) != 0
    count = int(coded.sum())
    stored = np.zeros((len(ids), *coded.shape), dtype=np.uint16)
    for n, entry in enumerate(description["fields"].values()):
        data = entry["data"]
        pixels = images[data["image"]][..., 0].reshape(-1)
        try:
            stored[n][coded] = unpack(pixels[: int(data["bytes"])], count)
        except ValueError as err:
            raise DistanceAtlasError(str(err), data["image"]) from err
    decoded = unpredict(stored, coded)
    return {field_id: decoded[n] for n, field_id in enumerate(ids)}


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
        """Decode bundle.json's ``distance_volumes``; ``read_image`` returns a PNG's bytes.

        The description is checked first (``check_description``), then each image's header;
        any fault raises DistanceAtlasError, naming the image when it is one.
        """
        layout = check_description(description)
        grid = description["grid"]
        geometry = GridGeometry(
            origin=(float(grid["origin"][0]), float(grid["origin"][1]), float(grid["origin"][2])),
            voxel_size=float(grid["voxel_size"]),
            dims=layout.dims,
        )
        images = {name: _planes(read_image(name), layout, name) for name in layout.channels}
        values = decode_fields(description, images)
        fields: dict[str, DistanceField] = {}
        for field_id, entry in description["fields"].items():
            position = entry.get("position")
            fields[field_id] = DistanceField(
                field_id,
                values[field_id],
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
