"""YAML loading that remembers where every value came from (line and column)."""

from __future__ import annotations

from typing import Any

import yaml
from yaml.constructor import SafeConstructor
from yaml.nodes import MappingNode, Node, ScalarNode, SequenceNode

from .errors import JsonPath, PlanError, Problem, SourceMap


def _mark(node: Node) -> tuple[int, int]:
    return node.start_mark.line + 1, node.start_mark.column + 1


def load_yaml(text: str, file: str) -> tuple[Any, SourceMap]:
    """Parse ``text`` as one YAML document; return the data and a map of source positions."""
    source = SourceMap(file)
    try:
        root = yaml.compose(text, Loader=yaml.SafeLoader)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line, column = (mark.line + 1, mark.column + 1) if mark is not None else (1, 1)
        what = exc.problem or exc.context or "not valid YAML"
        raise PlanError(
            [Problem(file, line, column, f"YAML syntax: {what}; check indentation and quoting")]
        ) from None
    except yaml.YAMLError as exc:
        raise PlanError([Problem(file, 1, 1, f"YAML syntax: {exc}")]) from None
    if root is None:
        raise PlanError([Problem(file, 1, 1, "the plan is empty; start with 'version: 1'")])
    problems: list[Problem] = []
    constructor = SafeConstructor()
    data = _convert(root, (), source, constructor, problems)
    if problems:
        raise PlanError(problems)
    return data, source


_MERGE_TAG = "tag:yaml.org,2002:merge"


def _merged(
    node: MappingNode, source: SourceMap, problems: list[Problem]
) -> list[tuple[Node, Node]]:
    """The entries of a mapping with YAML merge keys (``<<: *defaults``) resolved.

    Explicit keys win over merged ones, and earlier merge sources over later ones, as in YAML.
    """
    explicit = [(k, v) for k, v in node.value if k.tag != _MERGE_TAG]
    merged: list[tuple[Node, Node]] = []
    for key_node, value_node in node.value:
        if key_node.tag != _MERGE_TAG:
            continue
        sources = value_node.value if isinstance(value_node, SequenceNode) else [value_node]
        for item in sources:
            if not isinstance(item, MappingNode):
                line, column = _mark(item)
                problems.append(
                    Problem(source.file, line, column, "'<<' must merge a mapping (an &anchor)")
                )
                continue
            merged.extend(_merged(item, source, problems))
    taken = {k.value for k, _ in explicit if isinstance(k, ScalarNode)}
    result: list[tuple[Node, Node]] = []
    for key_node, value_node in merged:
        if isinstance(key_node, ScalarNode) and key_node.value not in taken:
            taken.add(key_node.value)
            result.append((key_node, value_node))
    return result + explicit


def _convert(
    node: Node,
    path: JsonPath,
    source: SourceMap,
    constructor: SafeConstructor,
    problems: list[Problem],
) -> Any:
    source.values[path] = _mark(node)
    if isinstance(node, MappingNode):
        result: dict[str, Any] = {}
        for key_node, value_node in _merged(node, source, problems):
            if not isinstance(key_node, ScalarNode):
                line, column = _mark(key_node)
                problems.append(Problem(source.file, line, column, "keys must be plain words"))
                continue
            key = constructor.construct_object(key_node)
            if not isinstance(key, str):
                key = str(key)
            if key in result:
                line, column = _mark(key_node)
                problems.append(
                    Problem(source.file, line, column, f"key '{key}' appears twice; keep one")
                )
                continue
            source.keys[(*path, key)] = _mark(key_node)
            result[key] = _convert(value_node, (*path, key), source, constructor, problems)
        return result
    if isinstance(node, SequenceNode):
        return [
            _convert(item, (*path, index), source, constructor, problems)
            for index, item in enumerate(node.value)
        ]
    try:
        return constructor.construct_object(node)
    except yaml.YAMLError as exc:
        line, column = _mark(node)
        problems.append(Problem(source.file, line, column, f"cannot read this value: {exc}"))
        return None
