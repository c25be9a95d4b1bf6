"""The voluptuous form of the bundle JSON Schema, the contract's source
(preprocess/src/roomcanvas_preprocess/schemas/bundle.schema.json): it accepts and refuses exactly
what that schema does (tests/integration/test_bundle_contract.py), with JSON's types: a number
is an int or a float but not a bool, an integer may be written 2.0. JSON has no NaN or
infinity; they are refused.
"""

from __future__ import annotations

import math
from typing import Any, Final

import voluptuous as vol

from .distance_fields import MAX_AXIS_VOXELS

BUNDLE_FORMAT: Final = "roomcanvas-bundle"
SUPPORTED_VERSIONS: Final = (1,)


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
