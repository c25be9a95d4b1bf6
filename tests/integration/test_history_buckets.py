"""Tests of the pure series code: filters, calendar buckets, DST, slots from states, alignment.

Expected values come from a plain reference written here: a loop over the hours with zoneinfo
and the calendar of ``datetime``, independent of the module's epoch arithmetic and caches.
Over 500 lines: the reference and the cases checked against it belong together.
"""

from __future__ import annotations

import bisect
import functools
import math
from collections.abc import Iterable
from dataclasses import dataclass
from datetime import UTC, date, datetime, time, timedelta
from typing import Any

import pytest

from custom_components.roomcanvas.history.buckets import (
    Series,
    SeriesAggregator,
    StateSample,
    StatisticRow,
    aggregate_series,
    align_series,
    rows_from_states,
    time_weighted_average,
)
from custom_components.roomcanvas.history.query import (
    SeriesRequest,
    TimeOfDayWindow,
    estimate_points,
)

from .series_requests import BERLIN, ZONE, request, utc

# --- an independent reference --------------------------------------------------------------------


@dataclass(frozen=True)
class Hour:
    """One hour of made-up statistics."""

    start: datetime
    mean: float
    min: float
    max: float


def climate_value(moment: datetime) -> float:
    """A temperature-like signal with a daily cycle and a slow drift."""
    hours = moment.timestamp() / 3600
    return 20 + 3 * math.sin(hours / 24 * 2 * math.pi) + (hours % 97) / 50


def make_hours(start: datetime, end: datetime, step: timedelta = timedelta(hours=1)) -> list[Hour]:
    hours = []
    moment = start
    while moment < end:
        mean = climate_value(moment)
        spread = 0.2 + (moment.hour % 5) / 10
        hours.append(Hour(moment, mean, mean - spread, mean + 2 * spread))
        moment += step
    return hours


def as_rows(hours: Iterable[Hour], weight: float = 3600) -> list[StatisticRow]:
    return [
        {"start": h.start.timestamp(), "mean": h.mean, "min": h.min, "max": h.max, "weight": weight}
        for h in hours
    ]


def reference_series(
    hours: list[Hour],
    *,
    start: datetime,
    end: datetime,
    resolution: str,
    aggregate: str,
    slot: timedelta = timedelta(hours=1),
    window: tuple[time, time] | None = None,
    weekdays: set[int] | None = None,
    months: set[int] | None = None,
    years: set[int] | None = None,
) -> list[tuple[datetime, datetime, float]]:
    """Bucket ``hours`` the slow, obvious way."""

    def in_window(local: datetime) -> bool:
        if window is None:
            return True
        after, before = window
        t = local.time().replace(tzinfo=None)
        return after <= t < before if after < before else (t >= after or t < before)

    groups: dict[Any, list[Hour]] = {}
    bounds: dict[Any, tuple[datetime, datetime]] = {}
    for hour in hours:
        if hour.start + slot <= start or hour.start >= end:
            continue
        local = hour.start.astimezone(ZONE)
        if not in_window(local):
            continue
        if weekdays is not None and local.weekday() not in weekdays:
            continue
        if months is not None and local.month not in months:
            continue
        if years is not None and local.year not in years:
            continue
        day = local.date()
        if resolution in ("hour", "5minute"):
            key: Any = hour.start
            lo, hi = hour.start, hour.start + slot
        elif resolution == "day":
            key = day
            lo = datetime.combine(day, time(0), tzinfo=ZONE)
            hi = datetime.combine(day + timedelta(days=1), time(0), tzinfo=ZONE)
        elif resolution == "week":
            iso_year, iso_week, _ = day.isocalendar()
            key = (iso_year, iso_week)
            monday = date.fromisocalendar(iso_year, iso_week, 1)
            lo = datetime.combine(monday, time(0), tzinfo=ZONE)
            hi = datetime.combine(monday + timedelta(days=7), time(0), tzinfo=ZONE)
        else:
            key = (day.year, day.month)
            lo = datetime(day.year, day.month, 1, tzinfo=ZONE)
            nxt = date(day.year + day.month // 12, day.month % 12 + 1, 1)
            hi = datetime(nxt.year, nxt.month, 1, tzinfo=ZONE)
        groups.setdefault(key, []).append(hour)
        bounds[key] = (lo.astimezone(UTC), hi.astimezone(UTC))
    result = []
    for key, members in groups.items():
        if aggregate == "mean":
            value = sum(h.mean for h in members) / len(members)
        elif aggregate == "min":
            value = min(h.min for h in members)
        else:
            value = max(h.max for h in members)
        result.append((*bounds[key], value))
    return sorted(result)


def point_dicts(series: Series) -> list[dict[str, float]]:
    """The columns of a series as one dict per point."""
    return [
        {"start": start, "end": end, "value": value}
        for start, end, value in zip(series["start"], series["end"], series["value"], strict=True)
    ]


def bucketed(rows: list[StatisticRow], req: SeriesRequest) -> list[dict[str, float]]:
    return point_dicts(aggregate_series(rows, req))


def as_tuples(points: list[dict[str, float]]) -> list[tuple[datetime, datetime, float]]:
    return [
        (
            datetime.fromtimestamp(p["start"], UTC),
            datetime.fromtimestamp(p["end"], UTC),
            p["value"],
        )
        for p in points
    ]


def assert_same_series(
    actual: list[dict[str, float]], expected: list[tuple[datetime, datetime, float]]
) -> None:
    got = as_tuples(actual)
    assert [(s, e) for s, e, _ in got] == [(s, e) for s, e, _ in expected]
    for (_, _, value), (_, _, want) in zip(got, expected, strict=True):
        assert value == pytest.approx(want, rel=1e-12, abs=1e-9)


@functools.cache
def full_hours() -> list[Hour]:
    return make_hours(utc(2025, 12, 1), utc(2027, 12, 1))


def hours_around(start: datetime, end: datetime) -> list[Hour]:
    """The made-up hours from a day before ``start`` to a day after ``end``."""
    hours = full_hours()
    lo = bisect.bisect_left(hours, start - timedelta(days=1), key=lambda h: h.start)
    hi = bisect.bisect_left(hours, end + timedelta(days=1), key=lambda h: h.start)
    return hours[lo:hi]


@pytest.mark.parametrize(
    "filters",
    [
        {},
        {"weekdays": frozenset({0, 6})},
        {"months": frozenset({3, 10}), "years": frozenset({2026})},
        {"time_of_day": TimeOfDayWindow(time(2), time(3))},
        {"time_of_day": TimeOfDayWindow(time(22, 30), time(1, 15))},
        {"time_of_day": TimeOfDayWindow(time(11), time(13)), "months": frozenset({3})},
    ],
)
@pytest.mark.parametrize("resolution", ["hour", "day", "week", "month"])
def test_estimate_is_an_upper_bound_and_exact_without_a_window(
    resolution: str, filters: dict[str, Any]
) -> None:
    starts = [utc(2026, 3, 20, 7, 30), utc(2026, 10, 20), utc(2026, 1, 1)]
    spans = {
        "hour": timedelta(days=12),
        "day": timedelta(days=200),
        "week": timedelta(days=300),
        "month": timedelta(days=360),
    }
    for start in starts:
        req = request(start=start, end=start + spans[resolution], resolution=resolution, **filters)
        hours = hours_around(req.start, req.end)
        actual = len(bucketed(as_rows(hours), req))
        estimate = estimate_points(req)
        assert actual <= estimate
        if "time_of_day" not in filters:
            assert actual == estimate


# --- buckets and filters against the reference ---------------------------------------------------

CASES: list[dict[str, Any]] = [
    {},
    {"window": (time(11), time(13))},
    {"window": (time(22), time(3))},
    {"window": (time(0, 30), time(2, 30))},
    {"weekdays": {5, 6}},
    {"months": {3}, "window": (time(11), time(13))},
    {"months": {10, 11}, "weekdays": {0}},
    {"years": {2026}},
    {"years": {2025}},
]


def to_request_filters(case: dict[str, Any]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    if "window" in case:
        out["time_of_day"] = TimeOfDayWindow(*case["window"])
    for name in ("weekdays", "months", "years"):
        if name in case:
            out[name] = frozenset(case[name])
    return out


@pytest.mark.parametrize("case", CASES)
@pytest.mark.parametrize("aggregate", ["mean", "min", "max"])
@pytest.mark.parametrize(
    ("resolution", "start", "end"),
    [
        ("hour", utc(2026, 3, 25, 5, 30), utc(2026, 4, 2)),
        ("hour", utc(2026, 10, 22), utc(2026, 10, 28, 12)),
        ("day", utc(2026, 2, 20), utc(2026, 11, 10)),
        ("week", utc(2026, 2, 20), utc(2026, 11, 10)),
        ("month", utc(2026, 1, 1), utc(2027, 1, 1)),
    ],
)
def test_buckets_and_filters_match_the_reference(
    resolution: str, start: datetime, end: datetime, aggregate: str, case: dict[str, Any]
) -> None:
    hours = hours_around(start, end)
    req = request(
        start=start, end=end, resolution=resolution, aggregate=aggregate, **to_request_filters(case)
    )
    expected = reference_series(
        hours, start=start, end=end, resolution=resolution, aggregate=aggregate, **case
    )
    assert_same_series(bucketed(as_rows(hours), req), expected)


@pytest.mark.parametrize("aggregate", ["mean", "min", "max"])
def test_five_minute_slots_with_a_window_over_midnight(aggregate: str) -> None:
    step = timedelta(minutes=5)
    slots = make_hours(utc(2026, 10, 23), utc(2026, 10, 27), step)
    start, end = utc(2026, 10, 24, 12, 2), utc(2026, 10, 26, 6)
    case: dict[str, Any] = {"window": (time(23, 50), time(0, 20)), "weekdays": {5, 6}}
    req = request(
        start=start,
        end=end,
        resolution="5minute",
        aggregate=aggregate,
        **to_request_filters(case),
    )
    expected = reference_series(
        slots,
        start=start,
        end=end,
        resolution="5minute",
        aggregate=aggregate,
        slot=step,
        **case,
    )
    # Saturday 23:50-24:00, Sunday 00:00-00:20 and 23:50-24:00 (Monday's 00:00-00:20 is not)
    assert len(expected) == 2 + 4 + 2
    assert_same_series(bucketed(as_rows(slots, weight=300), req), expected)


# --- DST ------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("day", "midnight_utc", "next_midnight_utc", "hours_in_day"),
    [
        # CET (+1) before the spring change, CEST (+2) after it: 23 hours.
        (date(2026, 3, 29), utc(2026, 3, 28, 23), utc(2026, 3, 29, 22), 23),
        # CEST (+2) before the autumn change, CET (+1) after it: 25 hours.
        (date(2026, 10, 25), utc(2026, 10, 24, 22), utc(2026, 10, 25, 23), 25),
        (date(2026, 6, 1), utc(2026, 5, 31, 22), utc(2026, 6, 1, 22), 24),
    ],
)
def test_a_local_day_across_a_dst_change(
    day: date, midnight_utc: datetime, next_midnight_utc: datetime, hours_in_day: int
) -> None:
    hours = full_hours()
    req = request(
        start=midnight_utc - timedelta(days=1),
        end=next_midnight_utc + timedelta(days=1),
        resolution="day",
    )
    points = {datetime.fromtimestamp(p["start"], UTC): p for p in bucketed(as_rows(hours), req)}
    point = points[midnight_utc]
    assert datetime.fromtimestamp(point["end"], UTC) == next_midnight_utc
    inside = [h for h in hours if midnight_utc <= h.start < next_midnight_utc]
    assert len(inside) == hours_in_day
    assert point["value"] == pytest.approx(sum(h.mean for h in inside) / hours_in_day)
    assert len(points) == 3


def test_time_of_day_window_on_dst_days() -> None:
    hours = full_hours()
    window = TimeOfDayWindow(time(2), time(3))
    spring = request(
        start=utc(2026, 3, 28, 23), end=utc(2026, 3, 29, 22), resolution="hour", time_of_day=window
    )
    assert bucketed(as_rows(hours), spring) == []  # 02:00-03:00 does not exist
    autumn = request(
        start=utc(2026, 10, 24, 22),
        end=utc(2026, 10, 25, 23),
        resolution="hour",
        time_of_day=window,
    )
    starts = [p["start"] for p in bucketed(as_rows(hours), autumn)]
    # 02:00-03:00 happens twice: at 00:00 UTC (CEST) and at 01:00 UTC (CET).
    assert starts == [utc(2026, 10, 25, 0).timestamp(), utc(2026, 10, 25, 1).timestamp()]


def test_weeks_are_iso_weeks_starting_on_local_monday() -> None:
    hours = full_hours()
    req = request(start=utc(2026, 3, 25), end=utc(2026, 4, 3), resolution="week")
    points = bucketed(as_rows(hours), req)
    monday_before = datetime(2026, 3, 23, tzinfo=ZONE)
    monday_after = datetime(2026, 3, 30, tzinfo=ZONE)
    assert datetime.fromtimestamp(points[0]["start"], ZONE) == monday_before
    assert datetime.fromtimestamp(points[0]["end"], ZONE) == monday_after
    assert points[0]["end"] - points[0]["start"] == (7 * 24 - 1) * 3600


# --- state history -------------------------------------------------------------------------------


def brute_force_slots(
    samples: list[StateSample], start: float, end: float, slot: int
) -> dict[float, tuple[float, float, float, float]]:
    """Second by second: (mean, min, max, seconds) per slot."""
    values: dict[float, list[float]] = {}
    second = start
    while second < end:
        current = [s.value for s in samples if s.ts <= second]
        if current and current[-1] is not None:
            values.setdefault(slot * (second // slot), []).append(current[-1])
        second += 1
    return {key: (sum(v) / len(v), min(v), max(v), float(len(v))) for key, v in values.items()}


def test_states_become_time_weighted_slots() -> None:
    base = utc(2026, 3, 29, 9).timestamp()
    samples = [
        StateSample(base - 1800, 18.0),  # the state at the start, from before it
        StateSample(base + 600, 20.0),
        StateSample(base + 900, 22.0),
        StateSample(base + 2700, None),  # unavailable
        StateSample(base + 4200, 25.0),
        StateSample(base + 4300, 24.5),
    ]
    start, end = base + 300, base + 5400
    rows = rows_from_states(samples, start, end, 3600)
    expected = brute_force_slots(samples, start, end, 3600)
    assert [row["start"] for row in rows] == sorted(expected)
    for row in rows:
        mean, low, high, seconds = expected[row["start"]]
        assert row.get("mean") == pytest.approx(mean)
        assert (row.get("min"), row.get("max")) == (low, high)
        assert row.get("weight") == pytest.approx(seconds)
    five = rows_from_states(samples, start, end, 300)
    expected_five = brute_force_slots(samples, start, end, 300)
    assert {row["start"]: row.get("mean") for row in five} == pytest.approx(
        {key: value[0] for key, value in expected_five.items()}
    )


def test_a_day_from_states_is_time_weighted() -> None:
    midnight = datetime(2026, 10, 25, tzinfo=ZONE).timestamp()
    samples = [
        StateSample(midnight, 20.0),
        StateSample(midnight + 3 * 3600, 23.0),
        StateSample(midnight + 24 * 3600, 19.0),  # a 25-hour day: this is still in it
    ]
    req = request(
        start=datetime.fromtimestamp(midnight, UTC),
        end=datetime.fromtimestamp(midnight + 25 * 3600, UTC),
        resolution="day",
    )
    rows = rows_from_states(samples, req.start_ts, req.end_ts, 3600)
    (point,) = bucketed(rows, req)
    assert point["end"] - point["start"] == 25 * 3600
    assert point["value"] == pytest.approx((20 * 3 + 23 * 21 + 19 * 1) / 25)


def test_slots_only_partly_known_weigh_less() -> None:
    base = utc(2026, 6, 1, 10).timestamp()
    rows = [
        {"start": base, "mean": 10.0, "min": 9.0, "max": 11.0, "weight": 3600},
        {
            "start": base + 3600,
            "mean": 40.0,
            "min": 40.0,
            "max": 40.0,
            "weight": 1200,
        },  # a partial slot from states
    ]
    req = request(
        start=datetime.fromtimestamp(base, UTC),
        end=datetime.fromtimestamp(base + 7200, UTC),
        resolution="day",
    )
    (point,) = bucketed(rows, req)
    assert point["value"] == pytest.approx((10 * 3600 + 40 * 1200) / 4800)


# --- empty and partial input ---------------------------------------------------------------------


def test_empty_inputs_give_empty_series() -> None:
    req = request(start=utc(2026, 3, 1), end=utc(2026, 3, 2), resolution="hour")
    assert bucketed([], req) == []
    outside = as_rows(make_hours(utc(2026, 2, 1), utc(2026, 2, 2)))
    assert bucketed(outside, req) == []
    rejected = request(
        start=utc(2026, 3, 1), end=utc(2026, 3, 2), resolution="hour", months=frozenset({7})
    )
    assert bucketed(as_rows(make_hours(utc(2026, 3, 1), utc(2026, 3, 2))), rejected) == []
    assert rows_from_states([], 0.0, 3600.0, 3600) == []
    assert rows_from_states([StateSample(0.0, None)], 0.0, 3600.0, 3600) == []


@pytest.mark.parametrize("aggregate", ["mean", "min", "max"])
def test_missing_values_are_skipped(aggregate: str) -> None:
    base = utc(2026, 6, 1, 10).timestamp()
    rows = [
        {"start": base, "mean": None, "min": None, "max": None, "weight": 3600},
        {"start": base + 3600, "mean": 5.0, "min": 4.0, "max": 6.0, "weight": 3600},
        {"start": base + 7200, "mean": 7.0, "min": 2.0, "max": 9.0, "weight": 3600},
        {"start": base + 10800, "mean": None, "min": None, "max": None, "weight": 3600},
    ]
    req = request(
        start=datetime.fromtimestamp(base, UTC),
        end=datetime.fromtimestamp(base + 14400, UTC),
        resolution="day",
        aggregate=aggregate,
    )
    (point,) = bucketed(rows, req)
    assert point["value"] == {"mean": 6.0, "min": 2.0, "max": 9.0}[aggregate]
    hourly = request(
        start=datetime.fromtimestamp(base, UTC),
        end=datetime.fromtimestamp(base + 14400, UTC),
        resolution="hour",
        aggregate=aggregate,
    )
    assert [p["start"] for p in bucketed(rows, hourly)] == [base + 3600, base + 7200]


def test_one_aggregator_serves_several_series() -> None:
    hours = make_hours(utc(2026, 3, 1), utc(2026, 3, 10))
    req = request(start=utc(2026, 3, 1), end=utc(2026, 3, 10), resolution="day")
    aggregator = SeriesAggregator(req)
    first = point_dicts(aggregator.aggregate(as_rows(hours)))
    shifted: list[StatisticRow] = [
        {**row, "mean": (row.get("mean") or 0) + 1} for row in as_rows(hours)
    ]
    second = point_dicts(aggregator.aggregate(shifted))
    assert [p["value"] + 1 for p in first] == pytest.approx([p["value"] for p in second])


# --- combining series ----------------------------------------------------------------------------


def test_align_series_and_average_over_time() -> None:
    a: Series = {"start": [0.0, 3600.0], "end": [3600.0, 7200.0], "value": [1.0, 3.0]}
    b: Series = {"start": [3600.0], "end": [7200.0], "value": [5.0]}
    aligned = align_series({"sensor.a": a, "sensor.b": b})
    assert aligned.start == [0.0, 3600.0]
    assert aligned.end == [3600.0, 7200.0]
    assert aligned.values == {"sensor.a": [1.0, 3.0], "sensor.b": [None, 5.0]}
    assert time_weighted_average([0, 10], [10, 40], [1.0, 2.0]) == pytest.approx(70 / 40)
    assert time_weighted_average([0, 10], [10, 40], [None, 2.0]) == 2.0
    assert time_weighted_average([], [], []) is None


def test_rows_for_the_same_slot_are_merged() -> None:
    base = utc(2026, 6, 1, 10).timestamp()
    rows: list[StatisticRow] = [
        {"start": base, "mean": 10.0, "min": 9.0, "max": 11.0},
        {"start": base + 3600, "mean": 20.0, "min": 19.0, "max": 21.0, "weight": 1800},
        {"start": base + 3600, "mean": 30.0, "min": 29.0, "max": 31.0, "weight": 1800},
    ]
    req = request(
        start=datetime.fromtimestamp(base, UTC),
        end=datetime.fromtimestamp(base + 7200, UTC),
        resolution="hour",
    )
    assert [p["value"] for p in bucketed(rows, req)] == [10.0, 25.0]
    highest = request(
        start=req.start, end=req.end, resolution="hour", aggregate="max", time_zone=BERLIN
    )
    assert [p["value"] for p in bucketed(rows, highest)] == [11.0, 31.0]
