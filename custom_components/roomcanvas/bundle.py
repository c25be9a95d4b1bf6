"""Reading and checking a bundle (see docs/bundle-format.md) before anything trusts it.

Plain logic without Home Assistant (voluptuous ships with it). A bundle is accepted when its
``bundle.json`` has a known format and version and the fields the integration reads, its ids
are unique and every reference between them resolves, every file it lists exists inside the
bundle folder with the listed size and SHA-256, its glTF files' headers and JSON are sound, and
its distance atlases' description and PNG headers fit together (docs/bundle-format.md, "What
the integration checks"). Decoding the atlases (``read_distance_fields``) is the last check.
"""

from __future__ import annotations

import hashlib
import json
import math
from dataclasses import dataclass
from pathlib import Path, PurePosixPath
from typing import Any, Final

import voluptuous as vol
from voluptuous.humanize import humanize_error

from .const import BUNDLE_MANIFEST
from .distance_fields import (
    MAX_AXIS_VOXELS,
    PNG_HEADER_BYTES,
    DistanceAtlasError,
    DistanceFields,
    check_description,
    check_png_header,
    read_png_header,
)
from .gltf_check import GltfError, check_gltf_file

BUNDLE_FORMAT: Final = "roomcanvas-bundle"
SUPPORTED_VERSIONS: Final = (1,)

# The voluptuous form of the bundle JSON Schema, the contract's source
# (preprocess/src/roomcanvas_preprocess/schemas/bundle.schema.json): it accepts and refuses exactly
# what that schema does (tests/integration/test_bundle_contract.py), with JSON's types: a number
# is an int or a float but not a bool, an integer may be written 2.0. JSON has no NaN or
# infinity; they are refused.


def _number(value: Any) -> Any:
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise vol.Invalid(f"expected a number, got {value!r}")
    if isinstance(value, float) and not math.isfinite(value):
        raise vol.Invalid(f"expected a finite number, got {value!r}")
    return value


def _integer(value: Any) -> Any:
    _number(value)
    if isinstance(value, float) and not value.is_integer():
        raise vol.Invalid(f"expected a whole number, got {value!r}")
    return value


def _enum(*allowed: Any) -> Any:
    """JSON equality: 1 and 1.0 are equal, true and 1 are not."""

    def check(value: Any) -> Any:
        for option in allowed:
            if isinstance(value, bool) == isinstance(option, bool) and value == option:
                return value
        raise vol.Invalid(f"expected one of {', '.join(map(repr, allowed))}, got {value!r}")

    return check


def _no_passage_u_value(opening: dict[str, Any]) -> dict[str, Any]:
    if opening.get("type") == "passage" and "u_value" in opening:
        raise vol.Invalid("a passage has no u_value", path=["u_value"])
    return opening


def _at_least(minimum: float, exclusive: bool = False) -> Any:
    return vol.All(_number, vol.Range(min=minimum, min_included=not exclusive))


_ID_PATTERN = r"^[a-z0-9][a-z0-9_-]{0,63}$"
_ID = vol.All(str, vol.Match(_ID_PATTERN))
_SHA256 = vol.All(str, vol.Match(r"^[0-9a-f]{64}$"))
_PNG = vol.All(str, vol.Match(r"^[A-Za-z0-9._-]+\.png$"))
_POINT3 = vol.All([_number], vol.Length(min=3, max=3))
_POSITIVE = _at_least(0, exclusive=True)
_COUNT = vol.All(_integer, vol.Range(min=0))
_POSITIVE_INTEGER = vol.All(_integer, vol.Range(min=1))
_AXIS_VOXELS = vol.All(_integer, vol.Range(min=1, max=MAX_AXIS_VOXELS))

_ROOM = vol.Schema(
    {
        vol.Required("id"): _ID,
        vol.Required("name"): str,
        vol.Required("level"): _ID,
        vol.Required("outdoor"): bool,
        vol.Required("group"): vol.Any(None, str),
        vol.Required("ha_area"): vol.Any(None, str),
        vol.Required("area_m2"): _POSITIVE,
        vol.Required("volume_m3"): _POSITIVE,
        vol.Required("polygon"): vol.All(
            [vol.All([_number], vol.Length(min=2, max=2))], vol.Length(min=3)
        ),
    }
)
_GROUP = vol.Schema(
    {vol.Required("id"): _ID, vol.Required("rooms"): vol.All([_ID], vol.Length(min=1))}
)
_SENSOR = vol.Schema(
    {
        vol.Required("sensor"): _ID,
        vol.Required("name"): str,
        vol.Required("level"): _ID,
        vol.Optional("room"): _ID,
        vol.Required("quantities"): vol.All(
            [_enum("temperature", "humidity", "pressure", "contact")], vol.Length(min=1)
        ),
        vol.Required("outdoor"): bool,
        vol.Optional("opening"): _ID,
        vol.Required("position"): _POINT3,
    }
)
_OPENING = vol.All(
    vol.Schema(
        {
            vol.Required("id"): _ID,
            vol.Required("type"): _enum("door", "window", "passage"),
            vol.Required("rooms"): vol.All([vol.Any(None, _ID)], vol.Length(min=2, max=2)),
            vol.Required("level"): _ID,
            vol.Required("center"): _POINT3,
            vol.Required("width"): _POSITIVE,
            vol.Required("height"): _POSITIVE,
            vol.Required("sill"): _at_least(0),
            vol.Required("normal"): _POINT3,
            vol.Optional("u_value"): vol.All(_number, vol.Range(min=0.1, max=10)),
        }
    ),
    _no_passage_u_value,
)
_LEVEL = vol.Schema(
    {
        vol.Required("id"): _ID,
        vol.Required("name"): str,
        vol.Required("elevation"): _number,
        vol.Required("height"): _POSITIVE,
        vol.Required("slab_thickness"): _POSITIVE,
    }
)
_FILE = vol.Schema({vol.Required("size"): _COUNT, vol.Required("sha256"): _SHA256})
_PLANE = vol.Schema(
    {vol.Required("image"): _PNG, vol.Required("channel"): vol.All(_integer, vol.Range(0, 2))}
)
_FIELD = vol.Schema(
    {
        vol.Optional("hi"): _PLANE,
        vol.Optional("lo"): _PLANE,
        vol.Optional("data"): {vol.Required("image"): _PNG, vol.Required("bytes"): _COUNT},
        vol.Required("position"): vol.Any(None, _POINT3),
    }
)


def _parts_of_encoding(atlas: dict[str, Any]) -> dict[str, Any]:
    """The predicted encoding has a mask, a stream width and each field's residuals; the
    earlier one has none of these, and each field's two planes."""
    predicted = atlas["encoding"] == "lorenzo-mean-2bit"
    for key in ("mask", "stream_width"):
        if predicted != (key in atlas):
            raise vol.Invalid(
                f"lorenzo-mean-2bit has a {key}, x-delta-u16 none ({atlas['encoding']})", [key]
            )
    needed = ("data",) if predicted else ("hi", "lo")
    for field_id, field in atlas["fields"].items():
        for key in needed:
            if key not in field:
                raise vol.Invalid(
                    f"a field of {atlas['encoding']} needs {key}", ["fields", field_id, key]
                )
    return atlas


_DISTANCE_ATLAS_KEYS = vol.Schema(
    {
        vol.Required("format"): _enum("roomcanvas-distance-atlas"),
        vol.Required("version"): _enum(1),
        vol.Required("unit_m"): _POSITIVE,
        vol.Required("unreachable"): _enum(65535),
        vol.Required("encoding"): _enum("lorenzo-mean-2bit", "x-delta-u16"),
        vol.Optional("mask"): _PLANE,
        vol.Optional("stream_width"): vol.All(_integer, vol.Range(1, 16384)),
        vol.Required("grid"): {
            vol.Required("origin"): _POINT3,
            vol.Required("voxel_size"): _POSITIVE,
            vol.Required("dims"): vol.All([_AXIS_VOXELS], vol.Length(min=3, max=3)),
            vol.Required("axis_order"): _enum("zyx"),
        },
        vol.Required("tiles"): {
            vol.Required("slice_axis"): _enum("z"),
            **{
                vol.Required(key): _AXIS_VOXELS
                for key in ("tile_width", "tile_height", "columns", "rows")
            },
            **{vol.Required(key): _POSITIVE_INTEGER for key in ("width", "height")},
        },
        vol.Required("images"): vol.All(
            [{vol.Required("file"): _PNG, vol.Required("channels"): _enum(1, 3)}],
            vol.Length(min=2),
        ),
        vol.Required("fields"): {vol.Required("outside"): _FIELD, _ID: _FIELD},
    }
)
_DISTANCE_ATLAS = vol.All(_DISTANCE_ATLAS_KEYS, _parts_of_encoding)
BUNDLE_SCHEMA: Final = vol.Schema(
    {
        vol.Required("format"): _enum(BUNDLE_FORMAT),
        vol.Required("version"): _enum(*SUPPORTED_VERSIONS),
        vol.Required("generator"): {vol.Required("name"): str, vol.Required("version"): str},
        vol.Required("name"): str,
        vol.Required("source_plan_sha256"): _SHA256,
        vol.Required("coordinates"): {
            vol.Required("units"): _enum("m"),
            vol.Required("up"): _enum("+Y"),
            vol.Required("plan_x"): _enum("+X"),
            vol.Required("plan_y"): _enum("-Z"),
            vol.Required("ground"): _number,
            vol.Required("north_angle_deg"): _number,
            vol.Required("north"): _POINT3,
        },
        vol.Required("location"): {
            vol.Required("latitude"): vol.All(_number, vol.Range(min=-90, max=90)),
            vol.Required("longitude"): vol.All(_number, vol.Range(min=-180, max=180)),
            vol.Optional("elevation"): _number,
        },
        vol.Required("context"): {vol.Required("storeys_below"): _COUNT},
        vol.Required("levels"): vol.All([_LEVEL], vol.Length(min=1)),
        vol.Required("rooms"): vol.All([_ROOM], vol.Length(min=1)),
        vol.Required("groups"): [_GROUP],
        vol.Required("openings"): [_OPENING],
        vol.Required("sensors"): [_SENSOR],
        vol.Required("files"): {
            vol.Required("model.glb"): _FILE,
            vol.Required("structure.gltf"): _FILE,
            str: _FILE,
        },
        vol.Required("statistics"): vol.Schema(
            {
                vol.Required("model_triangles"): _COUNT,
                vol.Required("model_vertices"): _COUNT,
                vol.Optional("model_primitives"): _COUNT,
                vol.Optional("model_triangles_by_kind"): {str: _COUNT},
                vol.Required("structure_triangles"): _COUNT,
                vol.Optional("label_places"): _COUNT,
            },
            extra=vol.ALLOW_EXTRA,
        ),
        vol.Required("distance_volumes"): vol.Any(None, _DISTANCE_ATLAS),
    }
)


class BundleError(ValueError):
    """A bundle that cannot be used; the message names the file and what is wrong, and ``file``
    is that file (``bundle.json`` for what it says)."""

    def __init__(self, message: str, file: Path) -> None:
        """``message`` names ``file`` (as the user knows it: the folder may be a link)."""
        super().__init__(message)
        self.file = file


@dataclass(frozen=True, slots=True)
class Bundle:
    """A checked bundle: its folder and its ``bundle.json`` document."""

    directory: Path
    document: dict[str, Any]

    @property
    def name(self) -> str:
        """The home's name from the plan."""
        return str(self.document["name"])

    @property
    def rooms(self) -> list[dict[str, Any]]:
        """The rooms, in plan order."""
        return list(self.document["rooms"])

    @property
    def sensors(self) -> list[dict[str, Any]]:
        """The sensors, in plan order."""
        return list(self.document["sensors"])

    @property
    def files(self) -> dict[str, dict[str, Any]]:
        """Every file of the bundle besides bundle.json, with size and SHA-256."""
        return dict(self.document["files"])

    def room(self, room_id: str) -> dict[str, Any]:
        """Return one room's entry."""
        for room in self.document["rooms"]:
            if room["id"] == room_id:
                return dict(room)
        raise KeyError(room_id)


def _check_file_name(manifest: Path, name: str) -> None:
    path = PurePosixPath(name)
    if path.is_absolute() or ".." in path.parts or "\\" in name or not path.parts:
        raise BundleError(f"{manifest} lists a file outside the bundle: {name!r}", manifest)


#: The largest ``bundle.json`` read (the example's is about 20 kB; a large home's a few hundred).
MAX_MANIFEST_BYTES: Final = 4_000_000


def contained_file(directory: Path, name: str) -> Path:
    """The path of the listed file ``name`` inside the bundle folder ``directory`` (blocking).

    Raises BundleError when the file or any folder on the way to it is a symbolic link, or when
    it resolves outside the folder: a bundle's files are plain files inside it, at load and at
    every serve, so a listed name can never reach another file of the system. The folder itself
    may be a link (a bundle kept elsewhere).
    """
    root = directory.resolve()
    current = root
    for part in PurePosixPath(name).parts:
        current = current / part
        if current.is_symlink():
            raise BundleError(
                f"{directory / name} is a symbolic link ({current.relative_to(root)}): a "
                "bundle's files must be plain files inside its folder",
                directory / name,
            )
    if not current.resolve().is_relative_to(root):
        raise BundleError(
            f"{directory / name} lies outside the bundle folder {directory}", directory / name
        )
    return current


def _read_manifest(directory: Path, manifest: Path) -> dict[str, Any]:
    """Read ``bundle.json``: a JSON object of a supported version, within MAX_MANIFEST_BYTES."""
    try:
        size = manifest.stat().st_size
        if size > MAX_MANIFEST_BYTES:
            raise BundleError(
                f"{manifest} is too large ({size:,} bytes; at most {MAX_MANIFEST_BYTES:,}): "
                "it cannot be a bundle the preprocessor wrote",
                manifest,
            )
        document = json.loads(manifest.read_text(encoding="utf-8"))
    except FileNotFoundError as err:
        raise BundleError(
            f"{manifest} is missing; is {directory} a RoomCanvas bundle?", manifest
        ) from err
    except (OSError, UnicodeDecodeError) as err:
        raise BundleError(f"{manifest} cannot be read: {err}", manifest) from err
    except json.JSONDecodeError as err:
        raise BundleError(f"{manifest} is not valid JSON: {err}", manifest) from err
    except RecursionError as err:
        raise BundleError(f"{manifest} is nested too deeply to be a bundle", manifest) from err
    if not isinstance(document, dict):
        raise BundleError(f"{manifest} must hold a JSON object", manifest)
    version = document.get("version")
    if document.get("format") == BUNDLE_FORMAT and version not in SUPPORTED_VERSIONS:
        raise BundleError(
            f"{manifest} has bundle version {version!r}; this RoomCanvas reads version "
            f"{', '.join(map(str, SUPPORTED_VERSIONS))}. Rebuild it with a matching "
            "roomcanvas-preprocess, or update RoomCanvas",
            manifest,
        )
    return document


def load_bundle(directory: Path, verify_hashes: bool = True) -> Bundle:
    """Read and check the bundle in ``directory`` (blocking: reads files); raise BundleError."""
    manifest = directory / BUNDLE_MANIFEST
    document = _read_manifest(directory, manifest)
    try:
        BUNDLE_SCHEMA(document)
    except vol.Invalid as err:
        raise BundleError(f"{manifest}: {humanize_error(document, err)}", manifest) from err
    _check_references(manifest, document)
    for name, listed in document["files"].items():
        _check_file_name(manifest, name)
        contained_file(directory, name)
        # Messages name the file as the user knows it (the folder may be a link).
        path = directory / name
        try:
            _check_listed_file(path, listed, verify_hashes)
        except OSError as err:
            raise BundleError(f"{path} cannot be read: {err}", path) from err
    for name in ("model.glb", "structure.gltf"):
        try:
            check_gltf_file(directory / name, document["files"].keys())
        except GltfError as err:
            raise BundleError(f"{directory / name} {err}", directory / name) from err
        except OSError as err:
            raise BundleError(
                f"{directory / name} cannot be read: {err}", directory / name
            ) from err
    _check_distance_images(directory, manifest, document)
    return Bundle(directory=directory, document=document)


def _check_listed_file(path: Path, listed: dict[str, Any], verify_hashes: bool) -> None:
    if not path.is_file():
        raise BundleError(f"{path} is listed in {BUNDLE_MANIFEST} but missing", path)
    size = path.stat().st_size
    if size != listed["size"]:
        raise BundleError(
            f"{path} has {size} bytes, {BUNDLE_MANIFEST} says {listed['size']}: the bundle "
            "is incomplete or was changed; copy it again",
            path,
        )
    if verify_hashes and hashlib.sha256(path.read_bytes()).hexdigest() != listed["sha256"]:
        raise BundleError(
            f"{path} does not match its SHA-256 in {BUNDLE_MANIFEST}: the bundle was "
            "changed or damaged; copy it again",
            path,
        )


def _atlas_error(directory: Path, manifest: Path, err: DistanceAtlasError) -> BundleError:
    if err.file is None:
        return BundleError(f"{manifest}: distance_volumes: {err.problem}", manifest)
    return BundleError(f"{directory / err.file} {err.problem}", directory / err.file)


def _check_distance_images(directory: Path, manifest: Path, document: dict[str, Any]) -> None:
    """The atlas description fits its grid and every image's PNG header fits it (only the
    first PNG_HEADER_BYTES of each are read)."""
    description = document["distance_volumes"]
    if description is None:
        return
    try:
        layout = check_description(description)
        for name in layout.channels:
            if name not in document["files"]:
                raise BundleError(
                    f"{manifest}: distance image {name!r} is not listed in its files", manifest
                )
            try:
                with contained_file(directory, name).open("rb") as image:
                    head = image.read(PNG_HEADER_BYTES)
            except OSError as err:
                raise BundleError(
                    f"{directory / name} cannot be read: {err}", directory / name
                ) from err
            check_png_header(read_png_header(head, name), layout, name)
    except DistanceAtlasError as err:
        raise _atlas_error(directory, manifest, err) from err


def load_checked(directory: Path) -> tuple[Bundle, DistanceFields | None]:
    """Every check of a bundle (blocking): ``load_bundle``, then ``read_distance_fields``."""
    bundle = load_bundle(directory)
    return bundle, read_distance_fields(bundle)


def read_distance_fields(bundle: Bundle) -> DistanceFields | None:
    """Decode a loaded bundle's distance atlases, None without (blocking); raise BundleError.

    The last of the bundle's checks: an image that load_bundle found sound by its header can
    still be damaged inside (its size and hash rewritten), which only decoding finds.
    """
    description = bundle.document["distance_volumes"]
    if description is None:
        return None
    manifest = bundle.directory / BUNDLE_MANIFEST
    reading = ""

    def read(name: str) -> bytes:
        nonlocal reading
        reading = name
        return contained_file(bundle.directory, name).read_bytes()

    try:
        return DistanceFields.from_description(description, read)
    except DistanceAtlasError as err:
        raise _atlas_error(bundle.directory, manifest, err) from err
    except OSError as err:
        path = bundle.directory / reading
        raise BundleError(f"{path} cannot be read: {err}", path) from err


def _unique_ids(manifest: Path, document: dict[str, Any], key: str, id_key: str) -> set[str]:
    ids = [entry[id_key] for entry in document[key]]
    if len(set(ids)) != len(ids):
        duplicate = next(i for i in ids if ids.count(i) > 1)
        raise BundleError(
            f"{manifest}: {key[:-1]} ids are not unique ({duplicate!r} twice)", manifest
        )
    return set(ids)


def _check_references(manifest: Path, document: dict[str, Any]) -> None:
    """Ids are unique, and every level, room and opening an entry names exists."""
    levels = _unique_ids(manifest, document, "levels", "id")
    rooms = _unique_ids(manifest, document, "rooms", "id")
    openings = _unique_ids(manifest, document, "openings", "id")
    _unique_ids(manifest, document, "groups", "id")
    _unique_ids(manifest, document, "sensors", "sensor")

    def known(what: str, value: Any, ids: set[str], kind: str) -> None:
        if value is not None and value not in ids:
            raise BundleError(f"{manifest}: {what} names unknown {kind} {value!r}", manifest)

    for room in document["rooms"]:
        known(f"room {room['id']!r}", room["level"], levels, "level")
    for group in document["groups"]:
        for room_id in group["rooms"]:
            known(f"group {group['id']!r}", room_id, rooms, "room")
    for opening in document["openings"]:
        what = f"opening {opening['id']!r}"
        known(what, opening["level"], levels, "level")
        for room_id in opening["rooms"]:
            known(what, room_id, rooms, "room")
    for sensor in document["sensors"]:
        what = f"sensor {sensor['sensor']!r}"
        known(what, sensor["level"], levels, "level")
        known(what, sensor.get("room"), rooms, "room")
        known(what, sensor.get("opening"), openings, "opening")
