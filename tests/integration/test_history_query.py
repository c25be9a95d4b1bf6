"""Tests of the pure series requests: validation, limits and the months worth reading."""

from __future__ import annotations

from datetime import UTC, datetime, time, timedelta
from typing import Any

import pytest

from custom_components.roomcanvas.history.query import (
    MAX_POINTS_PER_SERIES,
    InvalidSeriesRequest,
    SeriesRequest,
    TimeOfDayWindow,
    TooManyPoints,
    ensure_within_point_limit,
    estimate_points,
    parse_series_request,
    read_windows,
)

from .series_requests import BERLIN, NOW, ZONE, request, utc

# --- validation ----------------------------------------------------------------------------------

VALID: dict[str, Any] = {
    "start": "2026-03-01T00:00:00Z",
    "end": "2026-03-08T00:00:00+01:00",
    "resolution": "hour",
}


@pytest.mark.parametrize(
    ("changes", "field", "phrase"),
    [
        ({"start": None}, "start", "ISO 8601"),
        ({"start": "yesterday"}, "start", "not an ISO 8601"),
        ({"start": "2026-03-01T00:00:00"}, "start", "UTC offset"),
        ({"start": True}, "start", "ISO 8601"),
        ({"start": float("nan")}, "start", "finite"),
        ({"start": 1e20}, "start", "out of range"),
        ({"end": "2026-02-01T00:00:00Z"}, "end", "later than start"),
        ({"end": [1]}, "end", "ISO 8601"),
        ({"start": "1970-01-01T00:00:00Z", "resolution": "month"}, "end", "at most"),
        ({"resolution": "minute"}, "resolution", "one of 5minute, hour, day, week, month"),
        ({"aggregate": "median"}, "aggregate", "one of mean, min, max"),
        ({"time_of_day": "11:00-13:00"}, "time_of_day", "object"),
        ({"time_of_day": {"after": "11:00"}}, "time_of_day.before", "required"),
        ({"time_of_day": {"after": "25:00", "before": "13:00"}}, "time_of_day.after", "HH:MM"),
        ({"time_of_day": {"after": "11", "before": "13:00"}}, "time_of_day.after", "HH:MM"),
        ({"time_of_day": {"after": 11, "before": "13:00"}}, "time_of_day.after", "HH:MM"),
        (
            {"time_of_day": {"after": "11:00+01:00", "before": "13:00"}},
            "time_of_day.after",
            "without offset",
        ),
        ({"time_of_day": {"after": "11:00", "before": "11:00"}}, "time_of_day", "differ"),
        ({"time_of_day": {"after": "1:00", "before": "2:00", "at": "3"}}, "time_of_day.at", ""),
        ({"weekdays": [0, 7]}, "weekdays", "from 0 to 6"),
        ({"weekdays": []}, "weekdays", "not be empty"),
        ({"weekdays": "monday"}, "weekdays", "list"),
        ({"weekdays": [True]}, "weekdays", "from 0 to 6"),
        ({"months": [0]}, "months", "from 1 to 12"),
        ({"months": [3.0]}, "months", "from 1 to 12"),
        ({"years": [1800]}, "years", "from 1970"),
        ({"colour": "red"}, "colour", "unknown field"),
    ],
)
def test_each_bad_field_is_named(changes: dict[str, Any], field: str, phrase: str) -> None:
    data = {**VALID, **changes}
    with pytest.raises(InvalidSeriesRequest) as caught:
        parse_series_request(data, time_zone=BERLIN, now=NOW)
    assert caught.value.field == field
    assert str(caught.value).startswith(f"{field}: ")
    assert phrase in str(caught.value)
    assert caught.value.key == "invalid_request"
    assert caught.value.placeholders["field"] == field


@pytest.mark.parametrize("missing", ["start", "resolution"])
def test_required_fields_are_named(missing: str) -> None:
    data = {key: value for key, value in VALID.items() if key != missing}
    with pytest.raises(InvalidSeriesRequest, match=rf"^{missing}: is required"):
        parse_series_request(data, time_zone=BERLIN, now=NOW)


def test_request_must_be_an_object() -> None:
    with pytest.raises(InvalidSeriesRequest, match=r"^request: "):
        parse_series_request(["start"], time_zone=BERLIN, now=NOW)  # type: ignore[arg-type]


def test_unknown_time_zone_is_named() -> None:
    with pytest.raises(InvalidSeriesRequest, match=r"^time_zone: unknown"):
        parse_series_request(VALID, time_zone="Mars/Olympus_Mons", now=NOW)


def test_valid_request_is_parsed_into_utc_and_sets() -> None:
    parsed = parse_series_request(
        {
            "start": 1772323200,  # 2026-03-01T00:00:00Z
            "resolution": "day",
            "aggregate": "max",
            "time_of_day": {"after": "22:00", "before": "02:30:15"},
            "weekdays": 5,
            "months": [3, 3, 4],
            "years": (2026,),
        },
        time_zone=BERLIN,
        now=NOW,
    )
    assert parsed.start == utc(2026, 3, 1)
    assert parsed.start.tzinfo is UTC
    assert parsed.end == NOW
    assert parsed.aggregate == "max"
    assert parsed.time_of_day == TimeOfDayWindow(time(22), time(2, 30, 15))
    assert parsed.weekdays == {5}
    assert parsed.months == {3, 4}
    assert parsed.years == {2026}
    objects = parse_series_request(
        {
            "start": datetime(2026, 3, 1, 1, tzinfo=ZONE),
            "end": None,
            "resolution": "hour",
            "time_of_day": {"after": time(6), "before": time(7, 30)},
        },
        time_zone=BERLIN,
        now=NOW - timedelta(days=270),
    )
    assert objects.start == utc(2026, 3, 1)
    assert objects.time_of_day == TimeOfDayWindow(time(6), time(7, 30))
    offset = parse_series_request(VALID, time_zone=BERLIN, now=NOW)
    assert offset.end == utc(2026, 3, 7, 23)
    assert offset.aggregate == "mean"
    assert not offset.has_filters


def test_dataclass_keeps_its_invariants() -> None:
    with pytest.raises(InvalidSeriesRequest, match=r"^start: "):
        SeriesRequest(datetime(2026, 1, 1), utc(2026, 1, 2), "hour")
    with pytest.raises(InvalidSeriesRequest, match=r"^end: "):
        SeriesRequest(utc(2026, 1, 2), utc(2026, 1, 2), "hour")
    with pytest.raises(InvalidSeriesRequest, match=r"^resolution: "):
        SeriesRequest(utc(2026, 1, 1), utc(2026, 1, 2), "minute")  # type: ignore[arg-type]
    with pytest.raises(InvalidSeriesRequest, match=r"^aggregate: "):
        SeriesRequest(utc(2026, 1, 1), utc(2026, 1, 2), "hour", "sum")  # type: ignore[arg-type]
    with pytest.raises(InvalidSeriesRequest, match=r"^weekdays: "):
        SeriesRequest(utc(2026, 1, 1), utc(2026, 1, 2), "hour", weekdays=frozenset())
    with pytest.raises(InvalidSeriesRequest, match=r"^months: "):
        SeriesRequest(utc(2026, 1, 1), utc(2026, 1, 2), "hour", months=frozenset({13}))
    local = datetime(2026, 3, 1, 12, tzinfo=ZONE)
    made = SeriesRequest(local, local + timedelta(hours=1), "hour", time_zone=BERLIN)
    assert made.start == utc(2026, 3, 1, 11)
    assert made.start.tzinfo is UTC


# --- the point limit -----------------------------------------------------------------------------


def test_too_many_points_is_refused_before_any_work() -> None:
    data = {"start": "2024-01-01T00:00:00Z", "end": "2026-01-01T00:00:00Z", "resolution": "hour"}
    with pytest.raises(TooManyPoints) as caught:
        parse_series_request(data, time_zone=BERLIN, now=NOW)
    assert caught.value.key == "too_many_points"
    assert caught.value.estimate == (366 + 365) * 24
    assert caught.value.limit == MAX_POINTS_PER_SERIES
    assert str((366 + 365) * 24) in str(caught.value)
    # A leap year at hourly resolution fits.
    leap_year = {**data, "end": "2025-01-01T00:00:00Z"}
    assert estimate_points(parse_series_request(leap_year, time_zone=BERLIN, now=NOW)) == 8784
    # The two years at hourly resolution pass once filters make them small enough.
    parsed = parse_series_request({**data, "months": [3, 4]}, time_zone=BERLIN, now=NOW)
    assert estimate_points(parsed) == 2 * ((31 + 30) * 24 - 1)  # an hour lost to DST in March
    with pytest.raises(TooManyPoints):
        parse_series_request(
            {
                "start": "2026-01-01T00:00:00Z",
                "end": "2026-02-10T00:00:00Z",
                "resolution": "5minute",
            },
            time_zone=BERLIN,
            now=NOW,
        )
    with pytest.raises(TooManyPoints):
        parse_series_request(
            {"start": "1990-01-01T00:00:00Z", "end": "2020-01-01T00:00:00Z", "resolution": "day"},
            time_zone=BERLIN,
            now=NOW,
        )
    long_months = parse_series_request(
        {"start": "2000-01-01T00:00:00Z", "end": "2020-01-01T00:00:00Z", "resolution": "month"},
        time_zone=BERLIN,
        now=NOW,
    )
    assert estimate_points(long_months) == 20 * 12 + 1  # the last local month starts at 01:00
    ensure_within_point_limit(long_months)
    with pytest.raises(TooManyPoints):
        ensure_within_point_limit(long_months, limit=100)


def test_read_windows_skip_the_months_the_filters_reject() -> None:
    every_march = request(
        start=utc(2021, 12, 12, 13), end=utc(2026, 12, 12, 13), resolution="day", months={3}
    )
    windows = read_windows(every_march)
    expected = [
        (
            datetime(year, 3, 1, tzinfo=ZONE).timestamp(),
            datetime(year, 4, 1, tzinfo=ZONE).timestamp(),
        )
        for year in range(2022, 2027)
    ]
    assert windows == expected
    # Contiguous months are one window; the range and ``until`` cut the ends.
    winter = request(
        start=utc(2025, 12, 15), end=utc(2026, 3, 10), resolution="day", months={12, 1, 2}
    )
    assert read_windows(winter) == [
        (utc(2025, 12, 15).timestamp(), datetime(2026, 3, 1, tzinfo=ZONE).timestamp())
    ]
    assert read_windows(winter, until=utc(2026, 1, 5).timestamp()) == [
        (utc(2025, 12, 15).timestamp(), utc(2026, 1, 5).timestamp())
    ]
    assert read_windows(winter, until=utc(2025, 1, 1).timestamp()) == []
    only_2026 = request(
        start=utc(2025, 12, 15), end=utc(2026, 3, 10), resolution="day", years={2026}
    )
    assert read_windows(only_2026) == [
        (datetime(2026, 1, 1, tzinfo=ZONE).timestamp(), utc(2026, 3, 10).timestamp())
    ]
    unfiltered = request(start=utc(2026, 1, 1, 0, 30), end=utc(2026, 2, 1), resolution="hour")
    assert read_windows(unfiltered) == [(utc(2026, 1, 1).timestamp(), utc(2026, 2, 1).timestamp())]
