"""Historic series of sensor values: request validation, filters and calendar buckets.

Plain module (no Home Assistant imports): the recorder glue in ``recorder.py`` reads statistic
rows and state samples from the database; ``buckets.py`` folds them into the request's buckets.

Conventions:
- Every timestamp is UTC. Inputs and outputs use epoch seconds (``float``); datetimes are aware.
- A series is answered as parallel lists (``Series``: ``start``, ``end``, ``value``), one entry
  per bucket ``[start, end)`` that has data, in time order.
- Filters (time of day, weekdays, months, years) and the calendar buckets ``day``, ``week`` (ISO
  week, Monday first) and ``month`` use the wall clock of the request's time zone (the Home
  Assistant time zone), so a local day may last 23 or 25 hours across a DST change.
- The building block is a *slot*: one row of the recorder's statistics (an hour, or five minutes
  for the ``5minute`` resolution) or the same span computed from state history. A slot belongs to
  a request when it overlaps ``[start, end)``; filters look at the local time of its start.
- A bucket's mean is the time-weighted mean of its slots' means (each full slot weighs its
  length; a slot computed from state history weighs the seconds it has a value for), its min is
  the min of the slots' mins and its max the max of their maxes.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from datetime import UTC, date, datetime, time, timedelta
from typing import Any, Final, Literal, cast
from zoneinfo import ZoneInfo, ZoneInfoNotFoundError

type Resolution = Literal["5minute", "hour", "day", "week", "month"]
type Aggregate = Literal["mean", "min", "max"]

RESOLUTIONS: Final[tuple[Resolution, ...]] = ("5minute", "hour", "day", "week", "month")
AGGREGATES: Final[tuple[Aggregate, ...]] = ("mean", "min", "max")

#: Most points one series of an answer may hold; a request whose estimate is larger is refused.
#: A year of hours fits (8,784 in a leap year, plus a slot cut by the range's start).
MAX_POINTS_PER_SERIES: Final = 10_000
#: Longest time range a request may cover.
MAX_RANGE: Final = timedelta(days=366 * 50)

#: Length of the recorder's short-term and long-term statistics rows, in seconds.
FIVE_MINUTES: Final = 300
HOUR: Final = 3600

#: Fields a request dict may contain (``parse_series_request``).
REQUEST_FIELDS: Final = frozenset(
    {"start", "end", "resolution", "aggregate", "time_of_day", "weekdays", "months", "years"}
)
#: The years a request may filter on (the ``roomcanvas.query`` schema takes the same).
YEARS: Final = range(1970, 2201)


class SeriesQueryError(ValueError):
    """A series request that cannot be answered.

    ``key`` is a stable, translation-ready identifier (an answer's error code); ``placeholders``
    fill the translated message; ``str(err)`` is the English message.
    """

    def __init__(self, key: str, message: str, placeholders: Mapping[str, str]) -> None:
        """Keep the key and placeholders next to the English message."""
        super().__init__(message)
        self.key = key
        self.placeholders = dict(placeholders)


class InvalidSeriesRequest(SeriesQueryError):
    """A request field is missing or malformed; ``field`` names it."""

    def __init__(self, field_name: str, detail: str) -> None:
        """Name the bad field and say what is wrong with it."""
        super().__init__(
            "invalid_request",
            f"{field_name}: {detail}",
            {"field": field_name, "detail": detail},
        )
        self.field = field_name


class TooManyPoints(SeriesQueryError):
    """A request would answer more points per series than allowed.

    The limit is ``MAX_POINTS_PER_SERIES``, or less when an answer for many series would be too
    large as a whole (``history.MAX_POINTS_PER_ANSWER``).
    """

    def __init__(self, estimate: int, limit: int) -> None:
        """Say how many points the request would give and how many are allowed."""
        super().__init__(
            "too_many_points",
            f"the request would give up to {estimate} points per series, more than the limit "
            f"of {limit}; choose a coarser resolution, a shorter range, more filters or fewer "
            "entities",
            {"estimate": str(estimate), "limit": str(limit)},
        )
        self.estimate = estimate
        self.limit = limit


@dataclass(frozen=True, slots=True)
class TimeOfDayWindow:
    """Local wall-clock times ``after <= t < before``; ``before <= after`` wraps midnight."""

    after: time
    before: time

    def __post_init__(self) -> None:
        """Refuse an empty window."""
        if self.after == self.before:
            raise InvalidSeriesRequest("time_of_day", "'after' and 'before' must differ")

    @property
    def after_seconds(self) -> int:
        """Start of the window in seconds after local midnight."""
        return _seconds_of_day(self.after)

    @property
    def before_seconds(self) -> int:
        """End of the window in seconds after local midnight."""
        return _seconds_of_day(self.before)

    @property
    def length_seconds(self) -> int:
        """Wall-clock length of the window."""
        return (self.before_seconds - self.after_seconds) % 86400

    def contains(self, seconds_of_day: int) -> bool:
        """Tell whether a local time of day (seconds after midnight) lies in the window."""
        after, before = self.after_seconds, self.before_seconds
        if after < before:
            return after <= seconds_of_day < before
        return seconds_of_day >= after or seconds_of_day < before


@dataclass(frozen=True, slots=True)
class SeriesRequest:
    """What to answer: a range, a resolution, an aggregate and optional local-time filters.

    ``start`` and ``end`` are aware datetimes, stored in UTC; ``time_zone`` is the IANA name of
    the zone the filters and calendar buckets use (Home Assistant's). ``None`` filters accept all.
    """

    start: datetime
    end: datetime
    resolution: Resolution
    aggregate: Aggregate = "mean"
    time_of_day: TimeOfDayWindow | None = None
    weekdays: frozenset[int] | None = None
    months: frozenset[int] | None = None
    years: frozenset[int] | None = None
    time_zone: str = "UTC"
    zone: ZoneInfo = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        """Check the invariants every request keeps; normalise the range to UTC."""
        for name in ("start", "end"):
            value = getattr(self, name)
            if value.tzinfo is None or value.utcoffset() is None:
                raise InvalidSeriesRequest(name, "needs a time zone (an aware datetime)")
            object.__setattr__(self, name, value.astimezone(UTC))
        if self.end <= self.start:
            raise InvalidSeriesRequest("end", "must be later than start")
        if self.end - self.start > MAX_RANGE:
            raise InvalidSeriesRequest("end", f"the range may span at most {MAX_RANGE.days} days")
        if self.resolution not in RESOLUTIONS:
            raise InvalidSeriesRequest("resolution", f"must be one of {', '.join(RESOLUTIONS)}")
        if self.aggregate not in AGGREGATES:
            raise InvalidSeriesRequest("aggregate", f"must be one of {', '.join(AGGREGATES)}")
        _check_members("weekdays", self.weekdays, range(7))
        _check_members("months", self.months, range(1, 13))
        _check_members("years", self.years, YEARS)
        try:
            zone = ZoneInfo(self.time_zone)
        except (ZoneInfoNotFoundError, ValueError) as err:
            raise InvalidSeriesRequest(
                "time_zone", f"unknown time zone {self.time_zone!r}"
            ) from err
        object.__setattr__(self, "zone", zone)

    @property
    def slot_seconds(self) -> int:
        """Length of the slots the request is built from: 5 minutes or an hour."""
        return FIVE_MINUTES if self.resolution == "5minute" else HOUR

    @property
    def start_ts(self) -> float:
        """Start of the range, epoch seconds."""
        return self.start.timestamp()

    @property
    def end_ts(self) -> float:
        """End of the range (exclusive), epoch seconds."""
        return self.end.timestamp()

    @property
    def first_slot_ts(self) -> float:
        """Start of the first slot that overlaps the range."""
        return math.floor(self.start_ts / self.slot_seconds) * self.slot_seconds

    @property
    def has_filters(self) -> bool:
        """Tell whether any filter is set."""
        return any(
            f is not None for f in (self.time_of_day, self.weekdays, self.months, self.years)
        )


def _check_members(name: str, values: frozenset[int] | None, allowed: range) -> None:
    if values is None:
        return
    if not values:
        raise InvalidSeriesRequest(name, "must not be empty (leave it out to accept all)")
    if not values <= set(allowed):
        raise InvalidSeriesRequest(
            name, f"values must be whole numbers from {allowed.start} to {allowed.stop - 1}"
        )


def _seconds_of_day(value: time) -> int:
    return value.hour * 3600 + value.minute * 60 + value.second


# --- parsing -------------------------------------------------------------------------------------


def parse_series_request(
    data: Mapping[str, Any], *, time_zone: str, now: datetime
) -> SeriesRequest:
    """Validate a request as a websocket command or an action receives it.

    ``data`` keys: ``start`` (required) and ``end`` (default: ``now``) as ISO 8601 strings with a
    UTC offset or ``Z``, or epoch seconds; ``resolution`` (required: ``5minute``, ``hour``,
    ``day``, ``week``, ``month``); ``aggregate`` (``mean`` (default), ``min``, ``max``);
    ``time_of_day`` ``{"after": "HH:MM[:SS]", "before": "HH:MM[:SS]"}`` (local time, ``after``
    included, ``before`` excluded, wraps midnight when ``before <= after``); ``weekdays`` (0 =
    Monday .. 6), ``months`` (1..12), ``years`` (lists of whole numbers). ``time_zone`` is Home
    Assistant's. Raises ``InvalidSeriesRequest`` naming the first bad field, or ``TooManyPoints``
    when the answer would be too large.
    """
    if not isinstance(data, Mapping):
        raise InvalidSeriesRequest("request", "must be an object")
    if unknown := sorted(str(key) for key in data if key not in REQUEST_FIELDS):
        raise InvalidSeriesRequest(unknown[0], "unknown field")
    if "start" not in data:
        raise InvalidSeriesRequest("start", "is required")
    if "resolution" not in data:
        raise InvalidSeriesRequest("resolution", "is required")
    start = _parse_instant("start", data["start"])
    end = _parse_instant("end", data["end"]) if data.get("end") is not None else now
    resolution = data["resolution"]
    if resolution not in RESOLUTIONS:
        raise InvalidSeriesRequest("resolution", f"must be one of {', '.join(RESOLUTIONS)}")
    aggregate = data.get("aggregate", "mean")
    if aggregate not in AGGREGATES:
        raise InvalidSeriesRequest("aggregate", f"must be one of {', '.join(AGGREGATES)}")
    request = SeriesRequest(
        start=start,
        end=end,
        resolution=cast(Resolution, resolution),
        aggregate=cast(Aggregate, aggregate),
        time_of_day=_parse_window(data.get("time_of_day")),
        weekdays=_parse_int_set("weekdays", data.get("weekdays"), range(7)),
        months=_parse_int_set("months", data.get("months"), range(1, 13)),
        years=_parse_int_set("years", data.get("years"), YEARS),
        time_zone=time_zone,
    )
    ensure_within_point_limit(request)
    return request


def _parse_instant(name: str, value: Any) -> datetime:
    if isinstance(value, datetime):
        parsed = value
    elif isinstance(value, int | float) and not isinstance(value, bool):
        if not math.isfinite(value):
            raise InvalidSeriesRequest(name, "must be a finite number of epoch seconds")
        try:
            return datetime.fromtimestamp(value, UTC)
        except (OverflowError, OSError, ValueError) as err:
            raise InvalidSeriesRequest(name, "epoch seconds out of range") from err
    elif isinstance(value, str):
        try:
            parsed = datetime.fromisoformat(value)
        except ValueError as err:
            raise InvalidSeriesRequest(name, f"not an ISO 8601 date and time: {value!r}") from err
    else:
        raise InvalidSeriesRequest(name, "must be an ISO 8601 string or epoch seconds")
    if parsed.tzinfo is None or parsed.utcoffset() is None:
        raise InvalidSeriesRequest(
            name, "needs a UTC offset, e.g. 2026-03-01T00:00:00+01:00 or 2026-03-01T00:00:00Z"
        )
    try:
        return parsed.astimezone(UTC)
    except OverflowError as err:
        raise InvalidSeriesRequest(name, "lies outside the calendar's range") from err


def _parse_window(value: Any) -> TimeOfDayWindow | None:
    if value is None:
        return None
    if not isinstance(value, Mapping):
        raise InvalidSeriesRequest("time_of_day", "must be an object with 'after' and 'before'")
    if extra := sorted(str(key) for key in value if key not in {"after", "before"}):
        raise InvalidSeriesRequest(f"time_of_day.{extra[0]}", "unknown field")
    times: dict[str, time] = {}
    for key in ("after", "before"):
        raw = value.get(key)
        if raw is None:
            raise InvalidSeriesRequest(f"time_of_day.{key}", "is required")
        times[key] = _parse_time(f"time_of_day.{key}", raw)
    return TimeOfDayWindow(after=times["after"], before=times["before"])


def _parse_time(name: str, value: Any) -> time:
    if isinstance(value, time):
        parsed = value
    elif isinstance(value, str) and value.count(":") in (1, 2):
        try:
            parsed = time.fromisoformat(value)
        except ValueError as err:
            raise InvalidSeriesRequest(name, f"not a time of day (HH:MM[:SS]): {value!r}") from err
    else:
        raise InvalidSeriesRequest(name, f"not a time of day (HH:MM[:SS]): {value!r}")
    if parsed.tzinfo is not None or parsed.microsecond:
        raise InvalidSeriesRequest(name, "must be a local time in whole seconds, without offset")
    return parsed


def _parse_int_set(name: str, value: Any, allowed: range) -> frozenset[int] | None:
    if value is None:
        return None
    if isinstance(value, int) and not isinstance(value, bool):
        value = [value]
    if not isinstance(value, list | tuple | set | frozenset):
        raise InvalidSeriesRequest(name, "must be a list of whole numbers")
    result: set[int] = set()
    for item in value:
        if isinstance(item, bool) or not isinstance(item, int) or item not in allowed:
            raise InvalidSeriesRequest(
                name,
                f"values must be whole numbers from {allowed.start} to {allowed.stop - 1} "
                f"(got {item!r})",
            )
        result.add(item)
    if not result:
        raise InvalidSeriesRequest(name, "must not be empty (leave it out to accept all)")
    return frozenset(result)


# --- the point limit -----------------------------------------------------------------------------


def estimate_points(request: SeriesRequest, stop_above: int | None = None) -> int:
    """Return an upper bound of the points one series of the answer can hold.

    Exact without a time-of-day window; with one, at most two slots per local day too many.
    Costs one step per local day that passes the month and year filters, never one per slot;
    with ``stop_above`` it returns as soon as the count exceeds that number.
    """
    step = request.slot_seconds
    start_ts, end_ts = request.first_slot_ts, request.end_ts
    fine = request.resolution in ("5minute", "hour")
    if fine and not request.has_filters:
        return math.ceil((end_ts - start_ts) / step)
    total = 0
    buckets: set[date] = set()
    window = request.time_of_day
    for day, day_start, day_end in _local_days(request):
        if not _day_passes(request, day):
            continue
        lo, hi = max(day_start, start_ts), min(day_end, end_ts)
        if hi <= lo:
            continue
        if fine:
            # slots are grid points of the epoch-aligned grid; a slot counts on its start's day
            slots = math.ceil(hi / step) - math.ceil(lo / step)
            if window is not None:
                extra = max(0.0, (day_end - day_start) - 86400)
                slots = min(slots, math.ceil((window.length_seconds + extra) / step) + 2)
            total += slots
        else:
            buckets.add(bucket_key(request.resolution, day))
        if stop_above is not None and total + len(buckets) > stop_above:
            break
    return total + len(buckets)


def ensure_within_point_limit(request: SeriesRequest, limit: int = MAX_POINTS_PER_SERIES) -> None:
    """Raise ``TooManyPoints`` when the request could give more than ``limit`` points a series."""
    estimate = estimate_points(request, stop_above=limit)
    if estimate > limit:
        raise TooManyPoints(estimate, limit)


def _local_days(request: SeriesRequest) -> Iterable[tuple[date, float, float]]:
    """Yield the local calendar days overlapping the range with their UTC bounds.

    Skips whole months that the month and year filters reject.
    """
    zone = request.zone
    first = datetime.fromtimestamp(request.first_slot_ts, zone).date()
    last = datetime.fromtimestamp(request.end_ts, zone).date()
    day = first
    while day <= last:
        if (request.years is not None and day.year not in request.years) or (
            request.months is not None and day.month not in request.months
        ):
            day = _next_month(day)
            continue
        day_start = local_midnight(day, zone)
        next_day = day + timedelta(days=1)
        yield day, day_start, local_midnight(next_day, zone)
        day = next_day


def _day_passes(request: SeriesRequest, day: date) -> bool:
    return (
        (request.years is None or day.year in request.years)
        and (request.months is None or day.month in request.months)
        and (request.weekdays is None or day.weekday() in request.weekdays)
    )


def _next_month(day: date) -> date:
    return date(day.year + 1, 1, 1) if day.month == 12 else date(day.year, day.month + 1, 1)


def local_midnight(day: date, zone: ZoneInfo) -> float:
    return datetime(day.year, day.month, day.day, tzinfo=zone).timestamp()


def bucket_key(resolution: Resolution, day: date) -> date:
    if resolution == "week":
        return day - timedelta(days=day.weekday())
    if resolution == "month":
        return day.replace(day=1)
    return day


def bucket_end(resolution: Resolution, key: date) -> date:
    if resolution == "week":
        return key + timedelta(days=7)
    if resolution == "month":
        return _next_month(key)
    return key + timedelta(days=1)


def read_windows(request: SeriesRequest, until: float | None = None) -> list[tuple[float, float]]:
    """Return the UTC intervals ``[lo, hi)`` (epoch seconds) of slot starts worth reading.

    That is the range (from its first slot, cut at ``until`` when given, e.g. the current time)
    without the local months that the month and year filters reject, so that "noon in every
    March" reads the Marches only. Contiguous months are merged; the list is in time order.
    """
    lo = request.first_slot_ts
    hi = request.end_ts if until is None else min(request.end_ts, until)
    if hi <= lo:
        return []
    if request.months is None and request.years is None:
        return [(lo, hi)]
    zone = request.zone
    windows: list[tuple[float, float]] = []
    month = datetime.fromtimestamp(lo, zone).date().replace(day=1)
    month_start = local_midnight(month, zone)
    while month_start < hi:
        next_month = _next_month(month)
        next_start = local_midnight(next_month, zone)
        if (request.years is None or month.year in request.years) and (
            request.months is None or month.month in request.months
        ):
            piece = (max(lo, month_start), min(hi, next_start))
            if windows and windows[-1][1] == piece[0]:
                windows[-1] = (windows[-1][0], piece[1])
            else:
                windows.append(piece)
        month, month_start = next_month, next_start
    return windows
