"""Tests of the recorder glue against a real recorder (SQLite in memory).

Statistics are imported with the recorder's own import functions and states are recorded by
setting them at frozen times; expected values are computed here from the same made-up numbers.
Over 500 lines: one recorder set-up serves every case, and the cases read best next to it.
"""

from __future__ import annotations

import contextlib
import math
from datetime import UTC, date, datetime, time, timedelta
from typing import Any
from zoneinfo import ZoneInfo

import pytest
from freezegun.api import FrozenDateTimeFactory
from homeassistant.components.recorder import Recorder
from homeassistant.components.recorder.db_schema import StatisticsShortTerm
from homeassistant.components.recorder.models import (
    StatisticData,
    StatisticMetaData,
)
from homeassistant.components.recorder.statistics import async_import_statistics
from homeassistant.core import HomeAssistant
from homeassistant.helpers import entity_registry as er
from homeassistant.setup import async_setup_component
from pytest_homeassistant_custom_component.components.recorder.common import (
    async_wait_recording_done,
)

from custom_components.roomcanvas.history.query import SeriesRequest, TimeOfDayWindow, TooManyPoints
from custom_components.roomcanvas.history.recorder import (
    MAX_ENTITIES_PER_QUERY,
    MAX_POINTS_PER_ANSWER,
    InvalidEntityListError,
    UnknownEntityError,
    async_query_series,
)
from custom_components.roomcanvas.simulation.backfill import statistic_metadata

BERLIN = ZoneInfo("Europe/Berlin")
LIVING = "sensor.living_temperature"
BEDROOM = "sensor.bedroom_humidity"
KITCHEN = "sensor.kitchen_temperature"
#: Hourly statistics from here ...
STATS_START = datetime(2026, 10, 19, 5, tzinfo=UTC)
#: ... to here (exclusive): over two ISO weeks, October to November, with the change from CEST
#: to CET on 2026-10-25.
STATS_END = datetime(2026, 11, 3, tzinfo=UTC)
#: The clock while the tests run (unless a test moves it): after the statistics, as answers are
#: cut at the current time.
CLOCK = datetime(2026, 11, 20, 12, 0, tzinfo=UTC)


@pytest.fixture(autouse=True)
def auto_enable_custom_integrations(
    recorder_mock: Recorder, enable_custom_integrations: None
) -> None:
    """Start the recorder before Home Assistant (replaces the folder's fixture of this name)."""


@pytest.fixture(autouse=True)
async def berlin(hass: HomeAssistant, freezer: FrozenDateTimeFactory) -> None:
    """Run Home Assistant in a time zone with DST, with the clock at ``CLOCK``."""
    await hass.config.async_set_time_zone("Europe/Berlin")
    freezer.move_to(CLOCK)


def hourly_value(entity_id: str, moment: datetime) -> tuple[float, float, float]:
    """Made-up (mean, min, max) of an hour."""
    hours = moment.timestamp() / 3600
    base = 21.0 if entity_id == LIVING else 48.0
    mean = base + 2.5 * math.sin(hours / 24 * 2 * math.pi) + (hours % 53) / 40
    return mean, mean - 0.3 - (hours % 3) / 10, mean + 0.4 + (hours % 7) / 10


def metadata(entity_id: str, unit: str) -> StatisticMetaData:
    # The fields differ between recorder versions (unit_class is required from 2026).
    return statistic_metadata(entity_id, unit)


def statistic_rows(
    entity_id: str, start: datetime, end: datetime, step: timedelta
) -> list[StatisticData]:
    rows: list[StatisticData] = []
    moment = start
    while moment < end:
        mean, low, high = hourly_value(entity_id, moment)
        rows.append({"start": moment, "mean": mean, "min": low, "max": high})
        moment += step
    return rows


@pytest.fixture
async def imported(hass: HomeAssistant) -> None:
    """Two weeks of hourly statistics for two sensors."""
    for entity_id, unit in ((LIVING, "°C"), (BEDROOM, "%")):
        rows = statistic_rows(entity_id, STATS_START, STATS_END, timedelta(hours=1))
        async_import_statistics(hass, metadata(entity_id, unit), rows)
    await async_wait_recording_done(hass)


def expected_points(
    entity_id: str,
    *,
    start: datetime,
    end: datetime,
    resolution: str,
    aggregate: str,
    window: tuple[time, time] | None = None,
    weekdays: set[int] | None = None,
    months: set[int] | None = None,
    step: timedelta = timedelta(hours=1),
) -> list[tuple[datetime, datetime, float]]:
    """Walk the made-up slots and bucket them by the local calendar."""
    groups: dict[Any, list[tuple[float, float, float]]] = {}
    bounds: dict[Any, tuple[datetime, datetime]] = {}
    moment = STATS_START
    while moment < min(end, STATS_END):
        if moment + step <= start:
            moment += step
            continue
        local = moment.astimezone(BERLIN)
        clock = local.time().replace(tzinfo=None)
        accepted = (
            (window is None or (window[0] <= clock < window[1]))
            and (weekdays is None or local.weekday() in weekdays)
            and (months is None or local.month in months)
        )
        if accepted:
            day = local.date()
            if resolution in ("hour", "5minute"):
                key: Any = moment
                lo, hi = moment, moment + step
            elif resolution == "day":
                key = day
                lo = datetime(day.year, day.month, day.day, tzinfo=BERLIN)
                hi = lo.replace(tzinfo=None) + timedelta(days=1)
                hi = hi.replace(tzinfo=BERLIN)
            elif resolution == "week":
                key = day.isocalendar()[:2]
                monday = date.fromisocalendar(key[0], key[1], 1)
                lo = datetime(monday.year, monday.month, monday.day, tzinfo=BERLIN)
                sunday_next = monday + timedelta(days=7)
                hi = datetime(sunday_next.year, sunday_next.month, sunday_next.day, tzinfo=BERLIN)
            else:
                key = (day.year, day.month)
                lo = datetime(day.year, day.month, 1, tzinfo=BERLIN)
                hi = datetime(day.year + day.month // 12, day.month % 12 + 1, 1, tzinfo=BERLIN)
            groups.setdefault(key, []).append(hourly_value(entity_id, moment))
            bounds[key] = (lo.astimezone(UTC), hi.astimezone(UTC))
        moment += step
    points = []
    for key, values in groups.items():
        if aggregate == "mean":
            value = sum(v[0] for v in values) / len(values)
        elif aggregate == "min":
            value = min(v[1] for v in values)
        else:
            value = max(v[2] for v in values)
        points.append((*bounds[key], value))
    return sorted(points)


EMPTY: dict[str, Any] = {"start": [], "end": [], "value": []}


def points_of(series: Any) -> list[dict[str, float]]:
    """The columns of an entity's answer as one dict per point."""
    assert len(series["start"]) == len(series["end"]) == len(series["value"])
    return [
        {"start": start, "end": end, "value": value}
        for start, end, value in zip(series["start"], series["end"], series["value"], strict=True)
    ]


def as_tuples(points: list[Any]) -> list[tuple[datetime, datetime, float]]:
    return [
        (datetime.fromtimestamp(p["start"], UTC), datetime.fromtimestamp(p["end"], UTC), p["value"])
        for p in points
    ]


def assert_matches(actual: list[Any], expected: list[tuple[datetime, datetime, float]]) -> None:
    got = as_tuples(actual)
    assert [p[:2] for p in got] == [p[:2] for p in expected]
    assert [p[2] for p in got] == pytest.approx([p[2] for p in expected], rel=1e-9)


def make_request(**fields: Any) -> SeriesRequest:
    return SeriesRequest(time_zone="Europe/Berlin", **fields)


@pytest.mark.usefixtures("imported")
async def test_every_resolution_aggregate_and_filter_matches(hass: HomeAssistant) -> None:
    cases: list[dict[str, Any]] = [
        {},
        {"window": (time(11), time(13))},
        {"weekdays": {5, 6}},
        {"months": {10}},
        {"months": {11}, "window": (time(6), time(9))},
    ]
    ranges = {
        "hour": (datetime(2026, 10, 23, 5, 30, tzinfo=UTC), datetime(2026, 10, 28, tzinfo=UTC)),
        "day": (STATS_START, STATS_END),
        "week": (STATS_START - timedelta(days=3), STATS_END),
        "month": (datetime(2026, 9, 1, tzinfo=UTC), datetime(2027, 1, 1, tzinfo=UTC)),
    }
    compared = 0
    for resolution, (start, end) in ranges.items():
        for aggregate in ("mean", "min", "max"):
            for case in cases:
                request = make_request(
                    start=start,
                    end=end,
                    resolution=resolution,
                    aggregate=aggregate,
                    time_of_day=TimeOfDayWindow(*case["window"]) if "window" in case else None,
                    weekdays=frozenset(case["weekdays"]) if "weekdays" in case else None,
                    months=frozenset(case["months"]) if "months" in case else None,
                )
                answer = await async_query_series(hass, [LIVING, BEDROOM], request)
                assert list(answer) == [LIVING, BEDROOM]
                for entity_id in (LIVING, BEDROOM):
                    expected = expected_points(
                        entity_id,
                        start=start,
                        end=end,
                        resolution=resolution,
                        aggregate=aggregate,
                        **case,
                    )
                    compared += len(expected)
                    assert_matches(points_of(answer[entity_id]), expected)
                    sources = ["statistics"] if expected else []
                    assert answer[entity_id]["sources"] == sources
    assert compared > 1000
    units = {k: v["unit_of_measurement"] for k, v in answer.items()}
    assert units == {LIVING: "°C", BEDROOM: "%"}


@pytest.mark.usefixtures("imported")
async def test_years_filter(hass: HomeAssistant) -> None:
    request = make_request(
        start=STATS_START, end=STATS_END, resolution="month", years=frozenset({2025})
    )
    assert points_of((await async_query_series(hass, [LIVING], request))[LIVING]) == []
    request = make_request(
        start=STATS_START, end=STATS_END, resolution="month", years=frozenset({2026})
    )
    points = points_of((await async_query_series(hass, [LIVING], request))[LIVING])
    assert len(points) == 2  # October and November


@pytest.mark.usefixtures("imported")
async def test_the_25_hour_day_of_the_autumn_dst_change(hass: HomeAssistant) -> None:
    midnight = datetime(2026, 10, 25, tzinfo=BERLIN).astimezone(UTC)
    next_midnight = datetime(2026, 10, 26, tzinfo=BERLIN).astimezone(UTC)
    assert next_midnight - midnight == timedelta(hours=25)
    request = make_request(start=midnight, end=next_midnight, resolution="day")
    (point,) = points_of((await async_query_series(hass, [LIVING], request))[LIVING])
    assert (point["start"], point["end"]) == (midnight.timestamp(), next_midnight.timestamp())
    hours = [midnight + timedelta(hours=i) for i in range(25)]
    assert point["value"] == pytest.approx(sum(hourly_value(LIVING, h)[0] for h in hours) / 25)


async def test_five_minute_resolution_reads_short_term_statistics(
    hass: HomeAssistant, recorder_mock: Recorder
) -> None:
    start, end = datetime(2026, 10, 24, 21, tzinfo=UTC), datetime(2026, 10, 25, 3, tzinfo=UTC)
    step = timedelta(minutes=5)
    recorder_mock.async_import_statistics(
        metadata(LIVING, "°C"), statistic_rows(LIVING, start, end, step), StatisticsShortTerm
    )
    await async_wait_recording_done(hass)
    window = (time(23, 30), time(2, 30))
    for aggregate in ("mean", "min", "max"):
        request = make_request(
            start=start,
            end=end,
            resolution="5minute",
            aggregate=aggregate,
            time_of_day=TimeOfDayWindow(*window),
        )
        answer = await async_query_series(hass, [LIVING], request)
        # The reference's window cannot wrap: check both halves of the wrapped window.
        expected = sorted(
            expected_points(
                LIVING,
                start=start,
                end=end,
                resolution="5minute",
                aggregate=aggregate,
                window=part,
                step=step,
            )
            for part in ((time(23, 30), time(23, 59, 59)), (time(0), time(2, 30)))
        )
        flat = sorted(p for part in expected for p in part)
        # 23:30-24:00 CEST, then 00:00-02:30 CEST and the repeated 02:00-02:30 in CET
        assert len(flat) == 6 + 30 + 6
        assert_matches(points_of(answer[LIVING]), flat)


@pytest.mark.usefixtures("imported")
async def test_empty_ranges_give_empty_series(hass: HomeAssistant) -> None:
    before = make_request(
        start=datetime(2026, 1, 1, tzinfo=UTC),
        end=datetime(2026, 2, 1, tzinfo=UTC),
        resolution="day",
    )
    answer = await async_query_series(hass, [LIVING, BEDROOM], before)
    assert answer == {
        LIVING: EMPTY | {"unit_of_measurement": "°C", "sources": []},
        BEDROOM: EMPTY | {"unit_of_measurement": "%", "sources": []},
    }
    future = make_request(
        start=datetime(2100, 1, 1, tzinfo=UTC),
        end=datetime(2100, 1, 2, tzinfo=UTC),
        resolution="hour",
    )
    assert points_of((await async_query_series(hass, [LIVING], future))[LIVING]) == []


@pytest.mark.usefixtures("imported")
async def test_too_many_points_are_refused(hass: HomeAssistant) -> None:
    two_years = make_request(
        start=datetime(2024, 1, 1, tzinfo=UTC),
        end=datetime(2026, 1, 1, tzinfo=UTC),
        resolution="hour",
    )
    with pytest.raises(TooManyPoints) as caught:
        await async_query_series(hass, [LIVING], two_years)
    assert caught.value.key == "too_many_points"
    # A year of hours is fine for a few sensors, but not for many at once.
    year = make_request(
        start=datetime(2025, 1, 1, tzinfo=UTC),
        end=datetime(2026, 1, 1, tzinfo=UTC),
        resolution="hour",
    )
    assert points_of((await async_query_series(hass, [LIVING, BEDROOM], year))[LIVING]) == []
    many = [f"sensor.room_{i}" for i in range(MAX_POINTS_PER_ANSWER // 8760 + 1)]
    with pytest.raises(TooManyPoints) as caught:
        await async_query_series(hass, many, year)
    assert caught.value.limit == MAX_POINTS_PER_ANSWER // len(many)


@pytest.mark.usefixtures("imported")
async def test_unknown_and_bad_entity_lists(hass: HomeAssistant) -> None:
    request = make_request(start=STATS_START, end=STATS_END, resolution="day")
    with pytest.raises(UnknownEntityError) as caught:
        await async_query_series(hass, [LIVING, "sensor.nowhere"], request)
    assert caught.value.key == "unknown_entity"
    assert caught.value.placeholders == {"entity_id": "sensor.nowhere"}
    assert "sensor.nowhere" in str(caught.value)
    with pytest.raises(UnknownEntityError):
        await async_query_series(hass, ["not an entity id"], request)
    for bad in ([], [LIVING, LIVING], [f"sensor.s{i}" for i in range(MAX_ENTITIES_PER_QUERY + 1)]):
        with pytest.raises(InvalidEntityListError) as list_error:
            await async_query_series(hass, bad, request)
        assert list_error.value.key == "invalid_entities"
    with pytest.raises(InvalidEntityListError):
        await async_query_series(hass, LIVING, request)
    # A registered entity without state or statistics is known: it just has no data.
    er.async_get(hass).async_get_or_create("sensor", "demo", "window", suggested_object_id="window")
    answer = await async_query_series(hass, ["sensor.window"], request)
    assert answer["sensor.window"] == EMPTY | {"unit_of_measurement": None, "sources": []}


async def record_states(
    hass: HomeAssistant,
    freezer: FrozenDateTimeFactory,
    entity_id: str,
    changes: list[tuple[datetime, str]],
    attributes: dict[str, Any],
) -> None:
    for moment, state in changes:
        freezer.move_to(moment)
        hass.states.async_set(entity_id, state, attributes)
        await hass.async_block_till_done()
    await async_wait_recording_done(hass)


def time_weighted(
    changes: list[tuple[datetime, str]], start: datetime, end: datetime
) -> tuple[float, float, float] | None:
    """Minute by minute over [start, end): (mean, min, max) of the numeric states."""
    values = []
    moment = start
    while moment < end:
        current = [state for at, state in changes if at <= moment]
        if current:
            with contextlib.suppress(ValueError):
                values.append(float(current[-1]))
        moment += timedelta(minutes=1)
    if not values:
        return None
    return sum(values) / len(values), min(values), max(values)


T0 = datetime(2027, 1, 11, 6, 0, tzinfo=UTC)
OUTDOOR_CHANGES = [
    (T0, "2.0"),
    (T0 + timedelta(minutes=40), "3.5"),
    (T0 + timedelta(hours=2, minutes=10), "unavailable"),
    (T0 + timedelta(hours=3), "1.0"),
    (T0 + timedelta(hours=20, minutes=5), "-1.5"),
    (T0 + timedelta(hours=26, minutes=30), "0.5"),
]
NOW = T0 + timedelta(hours=27, minutes=20)


async def test_sensors_without_statistics_use_state_history(
    hass: HomeAssistant, freezer: FrozenDateTimeFactory
) -> None:
    outdoor = "sensor.outdoor_temperature"
    await record_states(hass, freezer, outdoor, OUTDOOR_CHANGES, {"unit_of_measurement": "°C"})
    freezer.move_to(NOW)
    for resolution in ("hour", "day", "5minute"):
        start = NOW - timedelta(hours=3) if resolution == "5minute" else T0 - timedelta(hours=2)
        for aggregate in ("mean", "min", "max"):
            request = make_request(
                start=start,
                end=NOW + timedelta(hours=5),
                resolution=resolution,
                aggregate=aggregate,
            )
            answer = (await async_query_series(hass, [outdoor], request))[outdoor]
            assert answer["unit_of_measurement"] == "°C"
            assert answer["sources"] == ["states"]
            got = as_tuples(points_of(answer))
            for lo, hi, value in got:
                # a bucket is cut at the range and at the current time
                expected = time_weighted(OUTDOOR_CHANGES, max(lo, start), min(hi, NOW))
                assert expected is not None
                index = ("mean", "min", "max").index(aggregate)
                assert value == pytest.approx(expected[index]), (resolution, aggregate, lo)
            # every bucket with data is there, none after the current time
            step = {"hour": timedelta(hours=1), "5minute": timedelta(minutes=5)}.get(resolution)
            if step is not None:
                slots = []
                moment = start
                while moment < NOW:
                    if time_weighted(OUTDOOR_CHANGES, moment, min(moment + step, NOW)):
                        slots.append(moment)
                    moment += step
                assert [p[0] for p in got] == slots
            else:
                local_days = {
                    (T0 + timedelta(minutes=m)).astimezone(BERLIN).date()
                    for m in range(int((NOW - T0).total_seconds() // 60))
                }
                assert len(got) == len(local_days)


async def test_state_history_fills_the_minutes_after_the_statistics(
    hass: HomeAssistant, freezer: FrozenDateTimeFactory
) -> None:
    # Statistics up to T0 + 3 h, then states: the last minutes come from the state history.
    stats_end = T0 + timedelta(hours=3)
    async_import_statistics(
        hass,
        metadata(KITCHEN, "°C"),
        statistic_rows(LIVING, T0 - timedelta(days=1), stats_end, timedelta(hours=1)),
    )
    changes = [
        (stats_end - timedelta(minutes=30), "19.0"),
        (stats_end + timedelta(minutes=20), "23.0"),
    ]
    await record_states(hass, freezer, KITCHEN, changes, {"unit_of_measurement": "°C"})
    now = stats_end + timedelta(hours=1, minutes=30)
    freezer.move_to(now)
    request = make_request(start=T0 - timedelta(hours=2), end=now, resolution="hour")
    answer = (await async_query_series(hass, [KITCHEN], request))[KITCHEN]
    assert answer["sources"] == ["statistics", "states"]
    got = as_tuples(points_of(answer))
    stats_part = [p for p in got if p[0] < stats_end]
    assert [p[0] for p in stats_part] == [
        T0 - timedelta(hours=2) + timedelta(hours=i) for i in range(5)
    ]
    assert [p[2] for p in stats_part] == pytest.approx(
        [hourly_value(LIVING, p[0])[0] for p in stats_part]
    )
    tail = [p for p in got if p[0] >= stats_end]
    assert [p[0] for p in tail] == [stats_end, stats_end + timedelta(hours=1)]
    assert tail[0][2] == pytest.approx((19.0 * 20 + 23.0 * 40) / 60)
    assert tail[1][2] == pytest.approx(23.0)
    # a daily mean weighs the statistics hours fully and the state minutes by their length
    day = make_request(start=T0 - timedelta(hours=2), end=now, resolution="day")
    (point,) = points_of((await async_query_series(hass, [KITCHEN], day))[KITCHEN])
    stat_hours = [T0 - timedelta(hours=2) + timedelta(hours=i) for i in range(5)]
    weighted = sum(hourly_value(LIVING, h)[0] * 3600 for h in stat_hours)
    weighted += (19.0 * 20 + 23.0 * 40) * 60 + 23.0 * 30 * 60
    assert point["value"] == pytest.approx(weighted / (5 * 3600 + 90 * 60))


async def test_a_new_measurement_sensor_without_compiled_statistics(
    hass: HomeAssistant, freezer: FrozenDateTimeFactory
) -> None:
    await async_setup_component(hass, "sensor", {})
    entity_id = "sensor.hall_temperature"
    attributes = {"unit_of_measurement": "°C", "state_class": "measurement"}
    changes = [(T0, "20.0"), (T0 + timedelta(minutes=15), "21.0")]
    await record_states(hass, freezer, entity_id, changes, attributes)
    freezer.move_to(T0 + timedelta(minutes=45))
    request = make_request(start=T0, end=T0 + timedelta(hours=1), resolution="hour")
    answer = (await async_query_series(hass, [entity_id], request))[entity_id]
    assert answer["sources"] == ["states"]
    assert answer["unit_of_measurement"] == "°C"
    (point,) = points_of(answer)
    assert point["value"] == pytest.approx((20 * 15 + 21 * 30) / 45)


@pytest.mark.usefixtures("imported")
async def test_values_come_in_the_unit_the_statistics_are_shown_in(hass: HomeAssistant) -> None:
    hass.states.async_set(LIVING, "70.0", {"unit_of_measurement": "°F"})
    request = make_request(
        start=STATS_START, end=STATS_START + timedelta(hours=3), resolution="hour"
    )
    answer = (await async_query_series(hass, [LIVING], request))[LIVING]
    assert answer["unit_of_measurement"] == "°F"
    expected = [
        hourly_value(LIVING, STATS_START + timedelta(hours=i))[0] * 9 / 5 + 32 for i in range(3)
    ]
    assert [p["value"] for p in points_of(answer)] == pytest.approx(expected)
