"""The JSON Schema check of a plan, with messages people can act on (docs/plan-format.md)."""

from __future__ import annotations

import difflib
import json
import re
from importlib import resources
from typing import Any

import jsonschema

from ..errors import JsonPath, PlanError, Problem, SourceMap
from .model import PLAN_VERSION


def plan_schema() -> dict[str, Any]:
    """Return the JSON Schema of the plan format."""
    text = (
        resources.files("roomcanvas_preprocess")
        .joinpath("schemas/plan.schema.json")
        .read_text("utf-8")
    )
    schema: dict[str, Any] = json.loads(text)
    return schema


def _describe(data: Any, path: JsonPath) -> str:
    """Return a short human name for the thing at ``path`` (e.g. "room 'kitchen'")."""
    names = {
        "rooms": "room",
        "levels": "level",
        "openings": "opening",
        "sensors": "sensor",
        "labels": "label",
        "extra": "wall",
    }
    label = ""
    node = data
    for index, part in enumerate(path):
        if isinstance(node, dict) and isinstance(part, str):
            node = node.get(part)
        elif isinstance(node, list) and isinstance(part, int) and part < len(node):
            item = node[part]
            parent = path[index - 1] if index > 0 else ""
            kind = names.get(str(parent), str(parent))
            ident = item.get("id") if isinstance(item, dict) else None
            label = f"{kind} '{ident}'" if isinstance(ident, str) else f"{kind} #{part + 1}"
            node = item
        else:
            break
    return label


def _field(path: JsonPath) -> str:
    parts = [str(p) for p in path if isinstance(p, str)]
    return parts[-1] if parts else "plan"


_UNIT_RE = re.compile(r"^\s*(-?\d+(?:[.,]\d+)?)\s*(mm|cm|m|°|deg)?\s*$")

#: Fields that are not lengths or angles: their unit, for messages.
_FIELD_UNITS = {"u_value": "W/m²K"}
_U_VALUE_RE = re.compile(r"^\s*(-?\d+(?:[.,]\d+)?)\s*(?:W\s*/\s*\(?m[²2]\s*\.?\s*K\)?)?\s*$", re.I)


def _schema_message(error: jsonschema.ValidationError, data: Any) -> tuple[JsonPath, str, bool]:
    """Turn a jsonschema error into (path, message, point-at-key)."""
    path: JsonPath = tuple(error.absolute_path)
    what = _describe(data, path)
    prefix = f"{what}: " if what else ""
    field = _field(path)
    value = error.instance
    validator = str(error.validator)
    schema: Any = error.schema
    expected: Any = error.validator_value
    if validator == "additionalProperties" and isinstance(value, dict):
        allowed = sorted(schema.get("properties", {}))
        patterns = [re.compile(p) for p in schema.get("patternProperties", {})]
        extra = sorted(
            k for k in value if k not in allowed and not any(p.search(k) for p in patterns)
        )
        key = extra[0] if extra else "?"
        close = difflib.get_close_matches(key, allowed, n=1)
        hint = f"did you mean '{close[0]}'?" if close else f"known keys: {', '.join(allowed)}"
        return (*path, key), f"{prefix}unknown key '{key}'; {hint}", True
    if validator == "required" and isinstance(value, dict):
        missing = [k for k in expected if k not in value]
        key = missing[0] if missing else "?"
        return path, f"{prefix}missing field '{key}'; add it", False
    if validator == "type":
        return path, prefix + _type_message(field, value, expected), False
    if validator in _RELATIONS:
        return path, prefix + _range_message(field, value, validator, expected), False
    if validator == "const" and path == ("version",):
        return path, f"unsupported plan version {value!r}; this preprocessor reads version 1", False
    simple = {
        "enum": lambda: (
            f"'{field}' is {value!r}; use one of: " + ", ".join(str(v) for v in expected)
        ),
        "pattern": lambda: (
            f"'{field}' is {value!r}; ids are 1-64 lowercase letters, digits, "
            "'-' or '_' starting with a letter or digit"
        ),
        "minItems": lambda: f"'{field}' needs at least {expected} entries",
        "maxItems": lambda: f"'{field}' takes at most {expected} entries",
        "uniqueItems": lambda: f"'{field}' lists an entry twice",
        "minLength": lambda: f"'{field}' must not be empty",
    }
    if validator in simple:
        return path, prefix + simple[validator](), False
    return path, f"{prefix}'{field}': {error.message}", False


_RELATIONS = {
    "minimum": "at least",
    "maximum": "at most",
    "exclusiveMinimum": "more than",
    "exclusiveMaximum": "less than",
}


def _type_message(field: str, value: Any, expected: Any) -> str:
    unit = _FIELD_UNITS.get(field)
    if unit is not None and expected == "number":
        match = _U_VALUE_RE.match(value) if isinstance(value, str) else None
        if match:
            number = float(match.group(1).replace(",", "."))
            return (
                f"'{field}' must be a plain number in {unit}, not text '{value}'; write {number:g}"
            )
        shown = json.dumps(value, default=str, ensure_ascii=False)
        if len(shown) > 40:
            shown = shown[:37] + "..."
        return f"'{field}' must be a number in {unit}, got {shown}"
    if isinstance(value, str) and expected in ("number", "integer"):
        match = _UNIT_RE.match(value)
        if match:
            number = float(match.group(1).replace(",", "."))
            factor = {"mm": 0.001, "cm": 0.01}.get(match.group(2) or "", 1.0)
            return (
                f"'{field}' must be a plain number in metres (degrees for angles), not text "
                f"'{value}'; write {number * factor:g}"
            )
    shown = json.dumps(value, default=str)
    if len(shown) > 40:
        shown = shown[:37] + "..."
    return f"'{field}' must be {_type_name(expected)}, got {shown}"


def _range_message(field: str, value: Any, validator: str, bound: Any) -> str:
    unit = _FIELD_UNITS.get(field)
    if unit is not None:
        return f"'{field}' is {value!r}, it must be {_RELATIONS[validator]} {bound:g} {unit}"
    hint = ""
    metres = isinstance(value, int | float) and validator.endswith("aximum") and value > 0
    if metres and value / 100 <= bound:
        hint = f"; lengths are metres, so {value:g} cm is {value / 100:g}"
    return f"'{field}' is {value!r}, it must be {_RELATIONS[validator]} {bound:g}{hint}"


def _type_name(expected: Any) -> str:
    return {
        "number": "a number",
        "integer": "a whole number",
        "string": "text",
        "boolean": "true or false",
        "array": "a list",
        "object": "a mapping of keys",
    }.get(str(expected), str(expected))


def check_schema(data: Any, source: SourceMap) -> None:
    """Check ``data`` against the plan schema; raise :class:`PlanError` naming each problem."""
    if isinstance(data, dict) and "version" in data and data["version"] != PLAN_VERSION:
        raise PlanError(
            [
                source.problem(
                    ("version",),
                    f"unsupported plan version {data['version']!r}; this preprocessor reads "
                    "version 1",
                )
            ]
        )
    validator = jsonschema.Draft202012Validator(plan_schema())
    problems: list[Problem] = []
    seen: set[tuple[JsonPath, str]] = set()
    for error in validator.iter_errors(data):
        path, message, key = _schema_message(error, data)
        if (path, message) in seen:
            continue
        seen.add((path, message))
        problems.append(source.problem(path, message, key=key))
    if problems:
        raise PlanError(problems)
