"""The bundle's JSON Schema and a check that turns schema errors into problems."""

from __future__ import annotations

import json
from importlib import resources
from typing import Any

import jsonschema

from .errors import Problem


def bundle_schema() -> dict[str, Any]:
    """Return the JSON Schema of bundle.json."""
    text = resources.files(__package__).joinpath("schemas/bundle.schema.json").read_text("utf-8")
    schema: dict[str, Any] = json.loads(text)
    return schema


def bundle_problems(document: Any, file: str) -> list[Problem]:
    """Problems of a bundle.json document against the bundle schema (empty when valid)."""
    validator = jsonschema.Draft202012Validator(bundle_schema())
    problems = []
    for error in sorted(validator.iter_errors(document), key=lambda e: list(map(str, e.path))):
        where = "/".join(str(p) for p in error.absolute_path) or "(top level)"
        problems.append(Problem(file, 1, 1, f"bundle.json {where}: {error.message}"))
    return problems
