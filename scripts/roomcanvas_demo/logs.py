"""Home Assistant's console log read record by record, and the records that concern RoomCanvas."""

from __future__ import annotations

import os
import re
import sys
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Final

from .common import DOMAIN, REPO_ROOT

#: Folders of that other environment (separated by ``os.pathsep``) that say nothing about a log
#: record's subject, like this environment's own (see ``local_paths``).
HASS_PATHS_ENV: Final = "ROOMCANVAS_HASS_PATHS"

#: The first line of a record: a timestamp (Home Assistant 2026 adds the UTC offset, "+00:00"),
#: the level, the thread and the logger.
_RECORD_START = re.compile(
    r"^\d{4}-\d\d-\d\d[ T]\d\d:\d\d:\d\d(?:[.,]\d+)?(?: ?(?:Z|[+-]\d\d:?\d\d))? "
    r"(?P<level>DEBUG|INFO|WARNING|ERROR|CRITICAL) "
    r"\((?P<thread>[^)]*)\) \[(?P<logger>[^\]]+)\] "
)
_LEVELS: Final = {"DEBUG": 10, "INFO": 20, "WARNING": 30, "ERROR": 40, "CRITICAL": 50}


def local_paths(*more: Path) -> tuple[str, ...]:
    """Folders of this machine whose names say nothing about a log record's subject (a clone of
    the repository may well be called "roomcanvas"): the Python environment, the server's (see
    HASS_PATHS_ENV), the repository and ``more``, longest first so that nested folders are
    replaced whole."""
    folders = {sys.prefix, str(Path(sys.prefix).resolve()), str(REPO_ROOT)}
    folders.update(path for path in os.environ.get(HASS_PATHS_ENV, "").split(os.pathsep) if path)
    folders.update(str(folder) for folder in more)
    folders.update(str(folder.resolve()) for folder in more)
    return tuple(sorted(folders, key=len, reverse=True))


@dataclass(frozen=True)
class LogRecord:
    """One record of Home Assistant's log: its first line and any traceback lines after it."""

    level: str
    logger: str
    text: str
    #: Folders replaced before looking for RoomCanvas in the text (see ``local_paths``).
    ignored_paths: tuple[str, ...] = ()

    @property
    def concerns_roomcanvas(self) -> bool:
        """Whether the record names RoomCanvas: its logger, its message or its traceback (a file
        under ``custom_components/roomcanvas``), not merely a folder of this machine."""
        text = self.text
        for folder in self.ignored_paths:
            text = text.replace(folder, "<local>")
        return DOMAIN in text.lower()

    def at_least(self, level: str) -> bool:
        """Whether the record's level is ``level`` or more severe."""
        return _LEVELS[self.level] >= _LEVELS[level]


def is_untested_custom_integration_notice(record: LogRecord) -> bool:
    """Whether the record is the warning Home Assistant logs for every custom integration."""
    return "custom integration" in record.text and "not been tested" in record.text


def is_refused_request_notice(record: LogRecord) -> bool:
    """Whether the record is Home Assistant noting a request without valid login (a bundle file
    asked for without a token is refused with 401, as it must be; the notice is about the
    caller, not about RoomCanvas)."""
    return record.logger == "homeassistant.components.http.ban" and (
        "invalid authentication" in record.text
    )


def roomcanvas_problems(records: Sequence[LogRecord]) -> list[LogRecord]:
    """The warnings and errors that concern RoomCanvas (blocking calls in the event loop and
    deprecations are warnings), without the notice every custom integration gets and the notes
    on refused logins."""
    return [
        record
        for record in records
        if record.concerns_roomcanvas
        and record.at_least("WARNING")
        and not is_untested_custom_integration_notice(record)
        and not is_refused_request_notice(record)
    ]


class LogReader:
    """Reads Home Assistant's console log record by record, from where it stopped last time.

    ``ignored_paths`` (default: ``local_paths`` with the log's folder, the configuration folder)
    are replaced in the records' text before they are checked for RoomCanvas.
    """

    def __init__(self, path: Path, ignored_paths: tuple[str, ...] | None = None) -> None:
        self.path = path
        self.ignored_paths = local_paths(path.parent) if ignored_paths is None else ignored_paths
        self._offset = 0
        self._pending: list[str] = []

    @property
    def offset(self) -> int:
        """How many bytes of the file have been read."""
        return self._offset

    def read_new(self) -> list[LogRecord]:
        """Return the records completed since the last call (a record ends where the next starts).

        The last record of the file is held back until a further record starts or ``flush()``.
        """
        try:
            with self.path.open("rb") as log:
                log.seek(self._offset)
                chunk = log.read()
        except FileNotFoundError:
            return []
        # Only whole lines: a line still being written is read next time.
        whole = chunk[: chunk.rfind(b"\n") + 1]
        self._offset += len(whole)
        records: list[LogRecord] = []
        for line in whole.decode("utf-8", "replace").splitlines():
            if _RECORD_START.match(line) and self._pending:
                records.append(self._finish())
            if self._pending or _RECORD_START.match(line):
                self._pending.append(line)
        return records

    def flush(self) -> list[LogRecord]:
        """Return every record not returned yet, including the last one."""
        records = self.read_new()
        if self._pending:
            records.append(self._finish())
        return records

    def _finish(self) -> LogRecord:
        lines, self._pending = self._pending, []
        match = _RECORD_START.match(lines[0])
        assert match is not None
        return LogRecord(match["level"], match["logger"], "\n".join(lines), self.ignored_paths)


def log_tail(path: Path, lines: int = 40) -> str:
    """Return the last lines of a log file (or a note that it does not exist)."""
    try:
        text = path.read_text("utf-8", "replace")
    except FileNotFoundError:
        return f"({path} does not exist)"
    return "\n".join(text.splitlines()[-lines:])
