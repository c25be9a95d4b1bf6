"""The JSON Schema check of a plan, with messages people can act on (docs/plan-format.md)."""

from __future__ import annotations

import difflib
import json
import math
import re
import unicodedata
from collections.abc import Iterator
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
            if isinstance(item, dict):  # a room, an opening... (not a point or a number)
                kind = names.get(str(parent), str(parent))
                ident = item.get("id")
                shown = isinstance(ident, str) and _unprintable(ident) is None
                label = f"{kind} '{ident}'" if shown else f"{kind} #{part + 1}"
            node = item
        else:
            break
    return label


def _field(path: JsonPath) -> str:
    parts = [str(p) for p in path if isinstance(p, str)]
    return parts[-1] if parts else "plan"


#: Keys whose value is one point or vector: their entries are its x, y (and z).
_POINT_KEYS = frozenset({"from", "to", "position", "origin", "direction", "up"})


def _named(path: JsonPath) -> str:
    """The field at ``path`` as messages name it: ``'height'``, ``'polygon' point 2, y``."""
    field = _field(path)
    last = max((i for i, p in enumerate(path) if isinstance(p, str)), default=-1)
    rest = [p for p in path[last + 1 :] if isinstance(p, int)]
    if field == "polygon" and rest:
        axis = f", {'xy'[rest[1]]}" if len(rest) > 1 and rest[1] < 2 else ""
        return f"'{field}' point {rest[0] + 1}{axis}"
    if field in _POINT_KEYS and len(rest) == 1 and rest[0] < 3:
        return f"'{field}' {'xyz'[rest[0]]}"
    if rest:
        return f"'{field}' entry {rest[0] + 1}"
    return f"'{field}'"


# Characters no text of a plan may hold: control characters (C0, DEL, C1), line and paragraph
# separators, and the bidirectional embeddings, overrides and isolates, which can make a name or
# id display as something else than it is. (The left-to-right and right-to-left marks U+200E and
# U+200F may stay: right-to-left names use them and they reorder nothing but punctuation.)
_UNPRINTABLE = re.compile("[\x00-\x1f\x7f-\x9f\u2028\u2029\u202a-\u202e\u2066-\u2069]")


def _unprintable(text: str) -> str | None:
    """Describe the first character of ``text`` a plan must not hold, or None."""
    match = _UNPRINTABLE.search(text)
    if match is None:
        return None
    char = match.group()
    code = f"U+{ord(char):04X}"
    if unicodedata.category(char) == "Cc":
        return f"a control character ({code})"
    if char in "\u2028\u2029":
        return f"a line break ({code})"
    return f"a bidirectional text control ({code}, {unicodedata.name(char).lower()})"


def _texts(data: Any, path: JsonPath = ()) -> Iterator[tuple[JsonPath, str, bool]]:
    """Every key and text of ``data``: (path, text, is-a-key), depth first, without recursion."""
    pending: list[tuple[JsonPath, Any]] = [(path, data)]
    while pending:
        where, node = pending.pop()
        if isinstance(node, str):
            yield where, node, False
        elif isinstance(node, dict):
            for key, value in node.items():
                yield (*where, key), str(key), True
                pending.append(((*where, key), value))
        elif isinstance(node, list):
            pending.extend(((*where, i), item) for i, item in enumerate(node))


def _text_problems(data: Any, source: SourceMap) -> list[Problem]:
    """Problems for keys, names, ids and other texts holding characters a plan must not hold."""
    problems: list[Problem] = []
    for path, text, key in _texts(data):
        what = _unprintable(text)
        if what is None:
            continue
        where = _describe(data, path[:-1] if key else path)
        prefix = f"{where}: " if where else ""
        if key:
            message = f"{prefix}a key contains {what}; keys are plain words"
        else:
            message = f"{prefix}{_named(path)} contains {what}; remove it"
        problems.append(source.problem(path, message, key=key))
    return problems


def _finite(number: Any) -> bool:
    """Whether a number of the plan is one the preprocessor can compute with (as a float)."""
    try:
        return math.isfinite(number)
    except OverflowError:  # an integer beyond the range of floats
        return False


_BASE = jsonschema.Draft202012Validator
_TYPES = _BASE.TYPE_CHECKER.redefine_many(
    {
        "number": lambda checker, v: _BASE.TYPE_CHECKER.is_type(v, "number") and _finite(v),
        "integer": lambda checker, v: _BASE.TYPE_CHECKER.is_type(v, "integer") and _finite(v),
    }
)
#: The plan schema's validator: every number must be finite (no .nan, .inf or 1.0e+999).
_Validator: type[jsonschema.Draft202012Validator] = jsonschema.validators.extend(  # type: ignore[no-untyped-call]
    _BASE, type_checker=_TYPES
)


def _non_finite(value: Any) -> str | None:
    """How a message shows a number that is not finite (or too large for a float), or None."""
    if isinstance(value, bool) or not isinstance(value, int | float) or _finite(value):
        return None
    if isinstance(value, int):
        return f"a number of about {round(abs(value).bit_length() * math.log10(2))} digits"
    if math.isnan(value):
        return ".nan (not a number)"
    return ".inf (infinite)" if value > 0 else "-.inf (infinite)"


_UNIT_RE = re.compile(r"^\s*(-?\d+(?:[.,]\d+)?)\s*(mm|cm|m|°|deg)?\s*$")

#: Fields that are not lengths or angles: their unit, for messages.
_FIELD_UNITS = {"u_value": "W/m²K"}
_U_VALUE_RE = re.compile(r"^\s*(-?\d+(?:[.,]\d+)?)\s*(?:W\s*/\s*\(?m[²2]\s*\.?\s*K\)?)?\s*$", re.I)


def _schema_message(error: jsonschema.ValidationError, data: Any) -> tuple[JsonPath, str, bool]:
    """Turn a jsonschema error into (path, message, point-at-key)."""
    path: JsonPath = tuple(error.absolute_path)
    what = _describe(data, path)
    prefix = f"{what}: " if what else ""
    named = _named(path)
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
        return path, prefix + _type_message(path, value, expected), False
    if validator in _RELATIONS:
        return path, prefix + _range_message(path, value, validator, expected), False
    if validator == "const" and path == ("version",):
        return path, f"unsupported plan version {value!r}; this preprocessor reads version 1", False
    simple = {
        "enum": lambda: f"{named} is {value!r}; use one of: " + ", ".join(str(v) for v in expected),
        "pattern": lambda: (
            f"{named} is {value!r}; ids are 1-64 lowercase letters, digits, "
            "'-' or '_' starting with a letter or digit"
        ),
        "minItems": lambda: f"{named} needs at least {expected} entries",
        "maxItems": lambda: f"{named} takes at most {expected} entries",
        "uniqueItems": lambda: f"{named} lists an entry twice",
        "minLength": lambda: f"{named} must not be empty",
    }
    if validator in simple:
        return path, prefix + simple[validator](), False
    return path, f"{prefix}{named}: {error.message}", False


_RELATIONS = {
    "minimum": "at least",
    "maximum": "at most",
    "exclusiveMinimum": "more than",
    "exclusiveMaximum": "less than",
}


def _type_message(path: JsonPath, value: Any, expected: Any) -> str:
    field = _field(path)
    unit = _FIELD_UNITS.get(field)
    named = _named(path)
    odd = _non_finite(value)
    if odd is not None:
        message = f"{named} is {odd}; numbers in a plan must be finite"
        return message + (f" (a number in {unit})" if unit is not None else "")
    if unit is not None and expected == "number":
        match = _U_VALUE_RE.match(value) if isinstance(value, str) else None
        if match:
            number = float(match.group(1).replace(",", "."))
            return f"{named} must be a plain number in {unit}, not text '{value}'; write {number:g}"
        shown = json.dumps(value, default=str, ensure_ascii=False)
        if len(shown) > 40:
            shown = shown[:37] + "..."
        return f"{named} must be a number in {unit}, got {shown}"
    if isinstance(value, str) and expected in ("number", "integer"):
        match = _UNIT_RE.match(value)
        if match:
            number = float(match.group(1).replace(",", "."))
            factor = {"mm": 0.001, "cm": 0.01}.get(match.group(2) or "", 1.0)
            return (
                f"{named} must be a plain number in metres (degrees for angles), not text "
                f"'{value}'; write {number * factor:g}"
            )
    shown = json.dumps(value, default=str)
    if len(shown) > 40:
        shown = shown[:37] + "..."
    return f"{named} must be {_type_name(expected)}, got {shown}"


def _range_message(path: JsonPath, value: Any, validator: str, bound: Any) -> str:
    unit = _FIELD_UNITS.get(_field(path))
    named = _named(path)
    if unit is not None:
        return f"{named} is {value!r}, it must be {_RELATIONS[validator]} {bound:g} {unit}"
    hint = ""
    metres = isinstance(value, int | float) and validator.endswith("aximum") and value > 0
    if metres and value / 100 <= bound:
        hint = f"; lengths are metres, so {value:g} cm is {value / 100:g}"
    return f"{named} is {value!r}, it must be {_RELATIONS[validator]} {bound:g}{hint}"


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
    problems = _text_problems(data, source)
    if problems:
        raise PlanError(problems)
    validator = _Validator(plan_schema())
    seen: set[tuple[JsonPath, str]] = set()
    for error in validator.iter_errors(data):
        path, message, key = _schema_message(error, data)
        if (path, message) in seen:
            continue
        seen.add((path, message))
        problems.append(source.problem(path, message, key=key))
    if problems:
        raise PlanError(problems)
