"""Problems found in a plan, each pointing at a file, line and column."""

from __future__ import annotations

from dataclasses import dataclass, field

type JsonPath = tuple[str | int, ...]


@dataclass(frozen=True)
class Problem:
    """One thing wrong with the input, with where it is and what to change."""

    file: str
    line: int
    column: int
    message: str

    def __str__(self) -> str:
        return f"{self.file}:{self.line}:{self.column}: {self.message}"

    def as_json(self) -> dict[str, str | int]:
        """Return the problem as a JSON-ready mapping."""
        return {
            "file": self.file,
            "line": self.line,
            "column": self.column,
            "message": self.message,
        }


class PlanError(Exception):
    """Bad input: one or more problems the user has to fix (exit code 2)."""

    def __init__(self, problems: list[Problem]) -> None:
        self.problems = sorted(problems, key=lambda p: (p.file, p.line, p.column, p.message))
        super().__init__("\n".join(str(p) for p in self.problems))


@dataclass
class SourceMap:
    """Line and column (1-based) of every value and mapping key of a YAML document."""

    file: str
    values: dict[JsonPath, tuple[int, int]] = field(default_factory=dict)
    keys: dict[JsonPath, tuple[int, int]] = field(default_factory=dict)

    def mark(self, path: JsonPath, *, key: bool = False) -> tuple[int, int]:
        """Return the position of ``path``, or of its nearest enclosing value that exists."""
        if key and path in self.keys:
            return self.keys[path]
        probe = path
        while probe:
            if probe in self.values:
                return self.values[probe]
            if probe in self.keys:
                return self.keys[probe]
            probe = probe[:-1]
        return self.values.get((), (1, 1))

    def problem(self, path: JsonPath, message: str, *, key: bool = False) -> Problem:
        """Return a problem located at ``path``."""
        line, column = self.mark(path, key=key)
        return Problem(self.file, line, column, message)
