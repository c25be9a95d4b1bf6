"""YAML loading that remembers where every value came from (line and column)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, NoReturn, Protocol

import yaml
from yaml.constructor import SafeConstructor
from yaml.events import (
    AliasEvent,
    CollectionEndEvent,
    CollectionStartEvent,
    ScalarEvent,
)
from yaml.nodes import MappingNode, Node, ScalarNode, SequenceNode

from .errors import JsonPath, PlanError, Problem, SourceMap

#: Deepest nesting of lists and mappings a plan may have (a plan needs about 6 levels).
MAX_DEPTH = 32
#: Most values (numbers, words, lists and mappings, each alias counting as all it repeats) a plan
#: may hold: the example home has about 700. Bounds the memory a plan of up to MAX_PLAN_BYTES
#: needs (about 0.5 kB a value while it is read).
MAX_VALUES = 100_000

# libyaml's parser is much faster than PyYAML's own; both build the same nodes. libyaml's node
# builder recurses in C with no limit, so the events are measured first (see _measure).
_LOADER: Any = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def _mark(node: Node) -> tuple[int, int]:
    return node.start_mark.line + 1, node.start_mark.column + 1


class _Mark(Protocol):
    """Where an event starts (PyYAML's and libyaml's marks alike), 0-based."""

    line: int
    column: int


def _at(mark: _Mark | None) -> tuple[int, int]:
    return (mark.line + 1, mark.column + 1) if mark is not None else (1, 1)


@dataclass
class _Open:
    """A list or mapping being read: its anchor, depth, values before it, deepest level within."""

    anchor: str | None
    depth: int
    values_before: int
    deepest: int


def _measure(events: Any, file: str) -> None:
    """Refuse a document nested deeper than MAX_DEPTH or holding more than MAX_VALUES values.

    Reads the parser's events (no recursion, nothing kept but a size per anchor), so a hostile
    document is refused before any node is built: thousands of ``[`` would crash libyaml's node
    builder and exhaust Python's stack, and aliases of aliases ("billion laughs") expand
    exponentially into memory. An alias counts as the values and depth of what it repeats.
    """
    values = 0
    repeated = 0  # of those, values repeated by aliases
    stack: list[_Open] = []
    anchors: dict[str, tuple[int, int]] = {}  # anchor: (values, levels of nesting)
    for event in events:
        mark: _Mark | None = event.start_mark
        if isinstance(event, CollectionStartEvent):
            depth = len(stack) + 1
            if depth > MAX_DEPTH:
                _refuse_depth(file, mark)
            stack.append(_Open(event.anchor, depth, values, depth))
            values += 1
        elif isinstance(event, CollectionEndEvent):
            done = stack.pop()
            if done.anchor is not None:
                anchors[done.anchor] = (values - done.values_before, done.deepest - done.depth + 1)
            if stack:
                stack[-1].deepest = max(stack[-1].deepest, done.deepest)
        elif isinstance(event, ScalarEvent):
            values += 1
            if event.anchor is not None:
                anchors[event.anchor] = (1, 0)
        elif isinstance(event, AliasEvent):
            count = _alias(event, stack, anchors, file)
            values += count
            repeated += count
        if values > MAX_VALUES:
            what = (
                "once its aliases ('*') are expanded; check the anchors ('&') and aliases"
                if repeated
                else "(numbers, words, lists and mappings)"
            )
            raise PlanError(
                [
                    Problem(
                        file,
                        *_at(mark),
                        f"the plan holds more than {MAX_VALUES:,} values {what}; "
                        "a home needs far fewer",
                    )
                ]
            )


def _alias(
    event: AliasEvent, stack: list[_Open], anchors: dict[str, tuple[int, int]], file: str
) -> int:
    """The number of values an alias repeats; refuse one that repeats itself or nests too deep."""
    name = event.anchor
    if name is None or name not in anchors:
        inside = any(each.anchor == name for each in stack)
        raise PlanError(
            [
                Problem(
                    file,
                    *_at(event.start_mark),
                    f"alias '*{name}' repeats the list or mapping it is part of; an alias may "
                    "only repeat something complete"
                    if inside
                    else f"alias '*{name}' has no anchor '&{name}' before it; define it first",
                )
            ]
        )
    count, levels = anchors[name]
    reach = len(stack) + levels
    if reach > MAX_DEPTH:
        _refuse_depth(file, event.start_mark)
    if stack:
        stack[-1].deepest = max(stack[-1].deepest, reach)
    return count


def _refuse_depth(file: str, mark: _Mark | None) -> NoReturn:
    raise PlanError(
        [
            Problem(
                file,
                *_at(mark),
                f"lists and mappings are nested more than {MAX_DEPTH} levels deep here; "
                "a plan needs far fewer: check the brackets and indentation",
            )
        ]
    )


def load_yaml(text: str, file: str) -> tuple[Any, SourceMap]:
    """Parse ``text`` as one YAML document; return the data and a map of source positions.

    Raise :class:`PlanError` for bad YAML, and for a document nested more than
    :data:`MAX_DEPTH` levels deep or holding more than :data:`MAX_VALUES` values.
    """
    source = SourceMap(file)
    try:
        _measure(yaml.parse(text, Loader=_LOADER), file)
        root = yaml.compose(text, Loader=_LOADER)
    except yaml.reader.ReaderError as exc:
        code = exc.character if isinstance(exc.character, int) else ord(exc.character)
        raise PlanError(
            [
                Problem(
                    file,
                    *_position(text, exc.position),
                    f"the plan contains the character U+{code:04X}, which YAML does not allow "
                    "in a file; remove it",
                )
            ]
        ) from None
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
    try:
        data = _convert(root, (), source, constructor, problems)
    except RecursionError:
        # Not expected after _measure; merge keys chained through many anchors recurse too.
        raise PlanError(
            [Problem(file, 1, 1, "the plan nests too deeply to read; use fewer levels")]
        ) from None
    if problems:
        raise PlanError(problems)
    return data, source


def _position(text: str, offset: int) -> tuple[int, int]:
    """Line and column (1-based) of a reader error's offset: characters for PyYAML's reader,
    bytes of the UTF-8 text for libyaml's."""
    if _LOADER is not yaml.SafeLoader:
        offset = len(text.encode("utf-8")[:offset].decode("utf-8", errors="ignore"))
    line = text.count("\n", 0, offset) + 1
    return line, offset - (text.rfind("\n", 0, offset) + 1) + 1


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
    except (yaml.YAMLError, ValueError) as exc:
        # ValueError: a date like 2024-13-01, a whole number of more than 4300 digits.
        line, column = _mark(node)
        what = str(exc).split(";")[0]
        problems.append(Problem(source.file, line, column, f"cannot read this value: {what}"))
        return None
