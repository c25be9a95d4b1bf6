"""Reading and checking a bundle (see docs/bundle-format.md) before anything trusts it.

Plain logic without Home Assistant (voluptuous ships with it). A bundle is accepted when its
``bundle.json`` has a known format and version and the fields the integration reads, and every
file it lists exists inside the bundle folder with the listed size and SHA-256.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass
from pathlib import Path, PurePosixPath
from typing import Any, Final

import voluptuous as vol
from voluptuous.humanize import humanize_error

from .const import BUNDLE_MANIFEST

BUNDLE_FORMAT: Final = "roomcanvas-bundle"
SUPPORTED_VERSIONS: Final = (1,)

_NUMBER = vol.All(vol.Coerce(float), vol.Range(min=-1e6, max=1e6))
_POINT3 = vol.All([_NUMBER], vol.Length(min=3, max=3))
_ID = vol.All(str, vol.Length(min=1, max=100))

_ROOM = vol.Schema(
    {
        vol.Required("id"): _ID,
        vol.Required("name"): str,
        vol.Required("level"): _ID,
        vol.Required("outdoor"): bool,
        vol.Optional("group"): vol.Any(None, str),
        vol.Optional("ha_area"): vol.Any(None, str),
        vol.Required("area_m2"): _NUMBER,
        vol.Required("volume_m3"): _NUMBER,
        vol.Required("polygon"): vol.All(
            [vol.All([_NUMBER], vol.Length(min=2, max=2))], vol.Length(min=3)
        ),
    },
    extra=vol.ALLOW_EXTRA,
)
_SENSOR = vol.Schema(
    {
        vol.Required("sensor"): _ID,
        vol.Required("name"): str,
        vol.Required("quantities"): vol.All(
            [vol.In(["temperature", "humidity", "pressure", "contact"])], vol.Length(min=1)
        ),
        vol.Required("outdoor"): bool,
        vol.Required("position"): _POINT3,
        vol.Optional("room"): vol.Any(None, _ID),
        vol.Optional("opening"): vol.Any(None, _ID),
        vol.Optional("level"): vol.Any(None, _ID),
    },
    extra=vol.ALLOW_EXTRA,
)
_OPENING = vol.Schema(
    {
        vol.Required("id"): _ID,
        vol.Required("type"): vol.In(["door", "window", "passage"]),
        vol.Required("rooms"): vol.All([vol.Any(None, _ID)], vol.Length(min=2, max=2)),
        vol.Optional("u_value"): vol.All(_NUMBER, vol.Range(min=0.1, max=10)),
    },
    extra=vol.ALLOW_EXTRA,
)
_LEVEL = vol.Schema(
    {
        vol.Required("id"): _ID,
        vol.Required("elevation"): _NUMBER,
        vol.Required("height"): _NUMBER,
    },
    extra=vol.ALLOW_EXTRA,
)
_FILE = vol.Schema(
    {
        vol.Required("size"): vol.All(int, vol.Range(min=0)),
        vol.Required("sha256"): vol.Match(r"^[0-9a-f]{64}$"),
    },
    extra=vol.ALLOW_EXTRA,
)
BUNDLE_SCHEMA: Final = vol.Schema(
    {
        vol.Required("format"): BUNDLE_FORMAT,
        vol.Required("version"): vol.In(SUPPORTED_VERSIONS),
        vol.Required("name"): str,
        vol.Required("source_plan_sha256"): str,
        vol.Required("location"): vol.Schema(
            {
                vol.Required("latitude"): vol.All(_NUMBER, vol.Range(min=-90, max=90)),
                vol.Required("longitude"): vol.All(_NUMBER, vol.Range(min=-180, max=180)),
            },
            extra=vol.ALLOW_EXTRA,
        ),
        vol.Required("levels"): vol.All([_LEVEL], vol.Length(min=1)),
        vol.Required("rooms"): vol.All([_ROOM], vol.Length(min=1)),
        vol.Required("openings"): [_OPENING],
        vol.Required("sensors"): [_SENSOR],
        vol.Required("files"): {str: _FILE},
        vol.Optional("distance_volumes"): vol.Any(None, dict),
    },
    extra=vol.ALLOW_EXTRA,
)


class BundleError(ValueError):
    """A bundle that cannot be used; the message names the file and what is wrong."""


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
        raise BundleError(f"{manifest} lists a file outside the bundle: {name!r}")


def load_bundle(directory: Path, verify_hashes: bool = True) -> Bundle:
    """Read and check the bundle in ``directory`` (blocking: reads files); raise BundleError."""
    manifest = directory / BUNDLE_MANIFEST
    try:
        document = json.loads(manifest.read_text(encoding="utf-8"))
    except FileNotFoundError as err:
        raise BundleError(f"{manifest} is missing; is {directory} a RoomCanvas bundle?") from err
    except (OSError, UnicodeDecodeError) as err:
        raise BundleError(f"{manifest} cannot be read: {err}") from err
    except json.JSONDecodeError as err:
        raise BundleError(f"{manifest} is not valid JSON: {err}") from err
    if not isinstance(document, dict):
        raise BundleError(f"{manifest} must hold a JSON object")
    version = document.get("version")
    if document.get("format") == BUNDLE_FORMAT and version not in SUPPORTED_VERSIONS:
        raise BundleError(
            f"{manifest} has bundle version {version!r}; this RoomCanvas reads version "
            f"{', '.join(map(str, SUPPORTED_VERSIONS))}. Rebuild it with a matching "
            "roomcanvas-preprocess, or update RoomCanvas"
        )
    try:
        BUNDLE_SCHEMA(document)
    except vol.Invalid as err:
        raise BundleError(f"{manifest}: {humanize_error(document, err)}") from err
    _check_references(manifest, document)
    for name, listed in document["files"].items():
        _check_file_name(manifest, name)
        path = directory / name
        if not path.is_file():
            raise BundleError(f"{path} is listed in {BUNDLE_MANIFEST} but missing")
        size = path.stat().st_size
        if size != listed["size"]:
            raise BundleError(
                f"{path} has {size} bytes, {BUNDLE_MANIFEST} says {listed['size']}: the bundle "
                "is incomplete or was changed; copy it again"
            )
        if verify_hashes and hashlib.sha256(path.read_bytes()).hexdigest() != listed["sha256"]:
            raise BundleError(
                f"{path} does not match its SHA-256 in {BUNDLE_MANIFEST}: the bundle was "
                "changed or damaged; copy it again"
            )
    return Bundle(directory=directory, document=document)


def _check_references(manifest: Path, document: dict[str, Any]) -> None:
    room_ids = [room["id"] for room in document["rooms"]]
    if len(set(room_ids)) != len(room_ids):
        raise BundleError(f"{manifest}: room ids are not unique")
    sensor_ids = [sensor["sensor"] for sensor in document["sensors"]]
    if len(set(sensor_ids)) != len(sensor_ids):
        raise BundleError(f"{manifest}: sensor ids are not unique")
    level_ids = {level["id"] for level in document["levels"]}
    for room in document["rooms"]:
        if room["level"] not in level_ids:
            raise BundleError(
                f"{manifest}: room {room['id']!r} is on unknown level {room['level']!r}"
            )
    known_rooms = set(room_ids)
    for sensor in document["sensors"]:
        if sensor.get("room") is not None and sensor["room"] not in known_rooms:
            raise BundleError(
                f"{manifest}: sensor {sensor['sensor']!r} is in unknown room {sensor['room']!r}"
            )
