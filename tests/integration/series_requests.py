"""Shared pieces of the series tests: the time zone, a fixed now, UTC instants and requests."""

from __future__ import annotations

from datetime import UTC, datetime
from typing import Any
from zoneinfo import ZoneInfo

from custom_components.roomcanvas.history.query import SeriesRequest

BERLIN = "Europe/Berlin"
ZONE = ZoneInfo(BERLIN)
NOW = datetime(2026, 12, 1, 12, 0, tzinfo=UTC)


def utc(*args: int) -> datetime:
    return datetime(*args, tzinfo=UTC)


def request(**fields: Any) -> SeriesRequest:
    fields.setdefault("time_zone", BERLIN)
    for name in ("weekdays", "months", "years"):
        if isinstance(fields.get(name), set):
            fields[name] = frozenset(fields[name])
    return SeriesRequest(**fields)
