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
from dataclasses import dataclass
from pathlib import Path, PurePosixPath
from typing import Any, Final

import voluptuous as vol
from voluptuous.humanize import humanize_error

from .bundle_schema import BUNDLE_FORMAT, BUNDLE_SCHEMA, SUPPORTED_VERSIONS
from .const import BUNDLE_MANIFEST
from .distance_fields import (
    PNG_HEADER_BYTES,
    DistanceAtlasError,
    DistanceFields,
    check_description,
    check_png_header,
    read_png_header,
)
from .gltf_check import GltfError, check_gltf_file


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
