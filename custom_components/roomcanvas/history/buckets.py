"""Historic series from slots: state history to slots, slots to a request's buckets, alignment.

Plain module (no Home Assistant imports); the conventions (UTC epoch seconds, slots, local-time
buckets and filters) are those of ``query.py``, which defines the requests.
"""

from __future__ import annotations

import itertools
import math
import operator
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from datetime import date, datetime
from typing import Final, Literal, NamedTuple, Required, TypedDict, cast

from .query import SeriesRequest, bucket_end, bucket_key, local_midnight


class StatisticRow(TypedDict, total=False):
    """One slot of values: a statistics row, or the same computed from state history.

    The recorder's statistics rows (``statistics_during_period``) have this shape already.
    ``start`` (required) is epoch seconds (UTC); ``weight`` is the number of seconds the values
    stand for, the slot length when left out (as in recorder statistics).
    """

    start: Required[float]
    mean: float | None
    min: float | None
    max: float | None
    weight: float


class StateSample(NamedTuple):
    """A sensor's value from ``ts`` (epoch seconds) until the next sample; ``None``: no value."""

    ts: float
    value: float | None


class Series(TypedDict):
    """The points of one series as three parallel lists, in time order.

    Point ``i`` is the bucket ``[start[i], end[i])`` (epoch seconds, UTC) with ``value[i]``.
    Columns rather than one object per point: a year of hours for ten sensors is 87,600 points.
    """

    start: list[float]
    end: list[float]
    value: list[float]


def empty_series() -> Series:
    """A series without points."""
    return {"start": [], "end": [], "value": []}


# --- state history to slots ----------------------------------------------------------------------


def rows_from_states(
    samples: Sequence[StateSample], start: float, end: float, slot_seconds: int
) -> list[StatisticRow]:
    """Turn state samples into slots of ``slot_seconds`` aligned to the epoch, clipped to a range.

    Each sample holds its value from its ``ts`` until the next sample's ``ts`` (the last one until
    ``end``); ``None`` values (unavailable, unknown, not a number) are gaps. Parts before
    ``start`` or after ``end`` are cut off. A slot's mean is time-weighted over the seconds it has
    a value for (its ``weight``), its min and max are those of the values it holds; slots without
    any value are left out. ``samples`` must be sorted by ``ts``.
    """
    sums: dict[float, list[float]] = {}
    for index, sample in enumerate(samples):
        if sample.value is None:
            continue
        seg_start = max(sample.ts, start)
        seg_end = min(samples[index + 1].ts if index + 1 < len(samples) else end, end)
        value = sample.value
        while seg_start < seg_end:
            slot = math.floor(seg_start / slot_seconds) * slot_seconds
            piece_end = min(seg_end, slot + slot_seconds)
            seconds = piece_end - seg_start
            acc = sums.get(slot)
            if acc is None:
                sums[slot] = [value * seconds, seconds, value, value]
            else:
                acc[0] += value * seconds
                acc[1] += seconds
                acc[2] = min(acc[2], value)
                acc[3] = max(acc[3], value)
            seg_start = piece_end
    return [
        {"start": slot, "mean": acc[0] / acc[1], "min": acc[2], "max": acc[3], "weight": acc[1]}
        for slot, acc in sorted(sums.items())
    ]


# --- slots to buckets ----------------------------------------------------------------------------


#: Bucket bounds of a slot the filters reject.
_REJECTED: Final = (math.nan, math.nan)


class SeriesAggregator:
    """Filters slots and folds them into the request's buckets.

    One instance serves all series of a request: the local-time work for a slot start (filters
    and bucket bounds) is done once and shared by every series that has a slot there.
    """

    def __init__(self, request: SeriesRequest) -> None:
        """Prepare for ``request``."""
        self._request = request
        self._zone = request.zone
        self._slot_seconds = request.slot_seconds
        self._first_slot = request.first_slot_ts
        self._end = request.end_ts
        # slot start -> (bucket start, bucket end), or _REJECTED when the filters reject the slot
        self._slot_buckets: dict[float, tuple[float, float]] = {}
        self._day_buckets: dict[date, tuple[float, float]] = {}

    def aggregate(self, rows: Iterable[StatisticRow]) -> Series:
        """Return the request's points for slot rows of one series, in time order.

        Rows outside the range, rejected by the filters or without a value for the request's
        aggregate are skipped; buckets without any value are left out.
        """
        request = self._request
        if request.resolution in ("5minute", "hour") and not request.has_filters:
            # Every slot is its own bucket: no calendar and no filter work.
            rows = list(rows)
            series = self._one_point_per_slot(rows)
            if series is not None:
                return series
        if request.aggregate == "mean":
            return self._fold_mean(rows)
        return self._fold_extreme(rows, take_min=request.aggregate == "min")

    def _one_point_per_slot(self, rows: list[StatisticRow]) -> Series | None:
        """Points straight from the rows, when each row is a bucket of its own.

        That holds when all rows have a value, lie in the range and are strictly in time order
        (the recorder's rows are); otherwise ``None``, and the rows are folded like any others.
        """
        first, end, slot = self._first_slot, self._end, self._slot_seconds
        key = self._request.aggregate
        values = [row.get(key) for row in rows]
        starts = [row["start"] for row in rows]
        if (
            None in values
            or (starts and (starts[0] < first or starts[-1] >= end))
            or not all(map(operator.lt, starts, itertools.islice(starts, 1, None)))
            or any(row.get("weight", slot) <= 0 for row in rows if "weight" in row)
        ):
            return None
        return {
            "start": starts,
            "end": [start + slot for start in starts],
            "value": cast(list[float], values),
        }

    def _fold_mean(self, rows: Iterable[StatisticRow]) -> Series:
        first, end, slot = self._first_slot, self._end, self._slot_seconds
        lookup, bucket_of = self._slot_buckets.get, self._bucket_of
        # per bucket start: its end, the weighted sum and the weight (floats only, no objects)
        ends: dict[float, float] = {}
        sums: dict[float, float] = {}
        weights: dict[float, float] = {}
        for row in rows:
            mean = row.get("mean")
            start = row["start"]
            if mean is None or start < first or start >= end:
                continue
            weight = row.get("weight", slot)
            bounds = lookup(start) or bucket_of(start)
            if bounds is _REJECTED or weight <= 0:
                continue
            bucket = bounds[0]
            if bucket in sums:
                sums[bucket] += mean * weight
                weights[bucket] += weight
            else:
                ends[bucket] = bounds[1]
                sums[bucket] = mean * weight
                weights[bucket] = weight
        order = sorted(sums)
        return {
            "start": order,
            "end": [ends[bucket] for bucket in order],
            "value": [sums[bucket] / weights[bucket] for bucket in order],
        }

    def _fold_extreme(self, rows: Iterable[StatisticRow], *, take_min: bool) -> Series:
        first, end = self._first_slot, self._end
        lookup, bucket_of = self._slot_buckets.get, self._bucket_of
        key: Literal["min", "max"] = "min" if take_min else "max"
        ends: dict[float, float] = {}
        extremes: dict[float, float] = {}
        for row in rows:
            value = row.get(key)
            start = row["start"]
            if value is None or start < first or start >= end:
                continue
            bounds = lookup(start) or bucket_of(start)
            if bounds is _REJECTED:
                continue
            bucket = bounds[0]
            current = extremes.get(bucket)
            if current is None:
                ends[bucket] = bounds[1]
                extremes[bucket] = value
            elif (value < current) if take_min else (value > current):
                extremes[bucket] = value
        order = sorted(extremes)
        return {
            "start": order,
            "end": [ends[bucket] for bucket in order],
            "value": [extremes[bucket] for bucket in order],
        }

    def _bucket_of(self, slot: float) -> tuple[float, float]:
        request = self._request
        local = datetime.fromtimestamp(slot, self._zone)
        bounds: tuple[float, float] | None
        if (
            (request.years is not None and local.year not in request.years)
            or (request.months is not None and local.month not in request.months)
            or (request.weekdays is not None and local.weekday() not in request.weekdays)
            or (
                request.time_of_day is not None
                and not request.time_of_day.contains(
                    local.hour * 3600 + local.minute * 60 + local.second
                )
            )
        ):
            bounds = _REJECTED
        elif request.resolution in ("5minute", "hour"):
            bounds = (slot, slot + self._slot_seconds)
        else:
            key = bucket_key(request.resolution, local.date())
            bounds = self._day_buckets.get(key)
            if bounds is None:
                end = bucket_end(request.resolution, key)
                bounds = (local_midnight(key, self._zone), local_midnight(end, self._zone))
                self._day_buckets[key] = bounds
        self._slot_buckets[slot] = bounds
        return bounds


def aggregate_series(rows: Iterable[StatisticRow], request: SeriesRequest) -> Series:
    """Return the points of one series for ``request`` (see ``SeriesAggregator.aggregate``)."""
    return SeriesAggregator(request).aggregate(rows)


# --- combining series ----------------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class AlignedSeries:
    """Several series on one time axis: the union of their buckets, ``None`` where one has none."""

    start: list[float]
    end: list[float]
    values: dict[str, list[float | None]]


def align_series(series: Mapping[str, Series]) -> AlignedSeries:
    """Put the series of one answer (same request) on a common axis of bucket starts.

    This is the hand-over to per-time-step computations over several sensors, such as the share
    of a room above a threshold from interpolated sensor values.
    """
    bounds: dict[float, float] = {}
    for one in series.values():
        for start, end in zip(one["start"], one["end"], strict=True):
            bounds.setdefault(start, end)
    starts = sorted(bounds)
    index = {start: i for i, start in enumerate(starts)}
    values: dict[str, list[float | None]] = {}
    for name, one in series.items():
        column: list[float | None] = [None] * len(starts)
        for start, value in zip(one["start"], one["value"], strict=True):
            column[index[start]] = value
        values[name] = column
    return AlignedSeries(start=starts, end=[bounds[s] for s in starts], values=values)


def time_weighted_average(
    starts: Sequence[float], ends: Sequence[float], values: Sequence[float | None]
) -> float | None:
    """Average per-bucket values weighted by bucket length; ``None`` buckets are left out.

    E.g. the per-hour share of a room above a threshold, averaged over the last N hours.
    """
    total = weight = 0.0
    for start, end, value in zip(starts, ends, values, strict=True):
        if value is None:
            continue
        total += value * (end - start)
        weight += end - start
    return total / weight if weight > 0 else None
