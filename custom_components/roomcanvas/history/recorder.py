"""Historic series of entities from Home Assistant's recorder.

The thin glue between the recorder and ``query``/``buckets``: it validates the entity ids, chooses a
source per entity, reads rows on the recorder's database executor and hands them to the pure
bucketing code.

Sources, per entity:
- Entities with mean statistics (sensors with a ``state_class``): long-term statistics (hourly
  rows, kept forever) for the ``hour``, ``day``, ``week`` and ``month`` resolutions, short-term
  statistics (5-minute rows, purged with the states) for ``5minute``.
- The time after the entity's newest statistics row (the last minutes, not compiled yet) and
  entities without mean statistics: state history, time-weighted into the same slots.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from datetime import UTC, datetime
from typing import Any, Final, Literal, cast

from homeassistant.components.recorder import history, statistics
from homeassistant.const import ATTR_UNIT_OF_MEASUREMENT
from homeassistant.core import HomeAssistant, State, valid_entity_id
from homeassistant.helpers import entity_registry as er
from homeassistant.helpers.recorder import get_instance
from homeassistant.util import dt as dt_util

from .buckets import (
    Series,
    SeriesAggregator,
    StateSample,
    StatisticRow,
    empty_series,
    rows_from_states,
)
from .query import (
    FIVE_MINUTES,
    SeriesQueryError,
    SeriesRequest,
    ensure_within_point_limit,
    read_windows,
)

#: Most entities one request may ask for.
MAX_ENTITIES_PER_QUERY: Final = 50
#: Most points one answer may hold over all its series (10 sensors x a year of hours fit).
MAX_POINTS_PER_ANSWER: Final = 100_000

type SeriesSource = Literal["statistics", "states"]


class UnknownEntityError(SeriesQueryError):
    """An entity id that is malformed or that Home Assistant does not know."""

    def __init__(self, entity_id: str) -> None:
        """Name the entity id."""
        super().__init__(
            "unknown_entity",
            f"unknown entity {entity_id!r}: it has no state, no registry entry and no statistics",
            {"entity_id": entity_id},
        )
        self.entity_id = entity_id


class InvalidEntityListError(SeriesQueryError):
    """The list of entity ids is empty, too long or repeats an id."""

    def __init__(self, detail: str) -> None:
        """Say what is wrong with the list."""
        super().__init__("invalid_entities", f"entity_ids: {detail}", {"detail": detail})


class EntitySeries(Series):
    """The answer for one entity.

    ``start``, ``end``, ``value``: the buckets in time order as parallel lists, bucket ``i``
    being ``[start[i], end[i])`` in epoch seconds (UTC) with ``value[i]``; buckets without data
    are left out. ``unit_of_measurement``: the unit of the values (the unit the recorder shows
    the entity's statistics in; for entities without statistics the state's unit), ``None``
    when unknown. ``sources``: where the values came from, in time order (``statistics``,
    ``states``); empty when there are none.
    """

    unit_of_measurement: str | None
    sources: list[SeriesSource]


async def async_query_series(
    hass: HomeAssistant, entity_ids: Sequence[str], request: SeriesRequest
) -> dict[str, EntitySeries]:
    """Answer ``request`` for each entity: ``{entity_id: EntitySeries}`` in the given order.

    This dict is what the ``roomcanvas/series`` websocket command answers under ``series``
    (and the ``roomcanvas.query`` action in its response data). Nothing is answered for the
    future: the range is cut at the current time. All database work runs on the recorder's
    executor.

    Raises ``InvalidEntityListError``, ``UnknownEntityError`` or ``TooManyPoints`` (all
    ``SeriesQueryError``, with a translation-ready ``key`` and ``placeholders``).
    """
    ids = _checked_entity_ids(entity_ids)
    ensure_within_point_limit(request)
    ensure_within_point_limit(request, MAX_POINTS_PER_ANSWER // len(ids))
    instance = get_instance(hass)
    catalogue: list[dict[str, Any]] = await instance.async_add_executor_job(
        _list_statistic_ids, hass, set(ids)
    )
    with_statistics = {info["statistic_id"]: info for info in catalogue if info.get("mean_type")}
    registry = er.async_get(hass)
    for entity_id in ids:
        if (
            entity_id not in with_statistics
            and hass.states.get(entity_id) is None
            and registry.async_get(entity_id) is None
        ):
            raise UnknownEntityError(entity_id)
    units = {
        entity_id: _unit_of(hass, entity_id, with_statistics.get(entity_id)) for entity_id in ids
    }
    series = await instance.async_add_executor_job(
        _read_series, hass, ids, set(with_statistics), request, dt_util.utcnow()
    )
    return {
        entity_id: {
            "start": series[entity_id][0]["start"],
            "end": series[entity_id][0]["end"],
            "value": series[entity_id][0]["value"],
            "unit_of_measurement": units[entity_id],
            "sources": series[entity_id][1],
        }
        for entity_id in ids
    }


def _checked_entity_ids(entity_ids: Sequence[str]) -> list[str]:
    if isinstance(entity_ids, str) or not entity_ids:
        raise InvalidEntityListError("give a non-empty list of entity ids")
    if len(entity_ids) > MAX_ENTITIES_PER_QUERY:
        raise InvalidEntityListError(f"at most {MAX_ENTITIES_PER_QUERY} entities per request")
    if len(set(entity_ids)) != len(entity_ids):
        raise InvalidEntityListError("an entity id appears more than once")
    for entity_id in entity_ids:
        if not isinstance(entity_id, str) or not valid_entity_id(entity_id):
            raise UnknownEntityError(str(entity_id))
    return list(entity_ids)


def _unit_of(hass: HomeAssistant, entity_id: str, info: dict[str, Any] | None) -> str | None:
    if info is not None:
        unit = info.get("display_unit_of_measurement", info.get("statistics_unit_of_measurement"))
        return unit if isinstance(unit, str) else None
    state = hass.states.get(entity_id)
    unit = state.attributes.get(ATTR_UNIT_OF_MEASUREMENT) if state is not None else None
    return unit if isinstance(unit, str) else None


# --- on the recorder's executor ------------------------------------------------------------------


def _list_statistic_ids(hass: HomeAssistant, statistic_ids: set[str]) -> list[dict[str, Any]]:
    return statistics.list_statistic_ids(hass, statistic_ids=statistic_ids)


def _read_series(
    hass: HomeAssistant,
    entity_ids: list[str],
    with_statistics: set[str],
    request: SeriesRequest,
    now: datetime,
) -> dict[str, tuple[Series, list[SeriesSource]]]:
    """Read every entity's slots and fold them into the request's buckets."""
    slot = request.slot_seconds
    windows = read_windows(request, until=now.timestamp())
    if not windows:
        return {entity_id: (empty_series(), []) for entity_id in entity_ids}
    read_from, read_until = windows[0][0], windows[-1][1]
    rows = _read_statistics(hass, with_statistics, windows, slot, request.aggregate)
    sources: dict[str, list[SeriesSource]] = {
        entity_id: ["statistics"] if rows.get(entity_id) else [] for entity_id in entity_ids
    }

    # Where each entity's state history has to take over: after its newest statistics row,
    # or from the start for entities without statistics.
    tail_start: dict[str, float] = {}
    for entity_id in entity_ids:
        if entity_id not in with_statistics:
            tail_start[entity_id] = max(request.start_ts, read_from)
            continue
        entity_rows = rows[entity_id]
        covered_until = entity_rows[-1]["start"] + slot if entity_rows else read_from
        if covered_until < read_until:
            newest = _newest_statistics_end(hass, entity_id, slot)
            if newest is None or newest < read_until:
                tail_start[entity_id] = max(request.start_ts, covered_until, newest or 0.0)

    for entity_id, state_rows in _read_states(hass, tail_start, read_until, slot).items():
        if state_rows:
            rows.setdefault(entity_id, []).extend(state_rows)
            sources[entity_id].append("states")

    aggregator = SeriesAggregator(request)
    return {
        entity_id: (aggregator.aggregate(rows.get(entity_id, [])), sources[entity_id])
        for entity_id in entity_ids
    }


def _read_statistics(
    hass: HomeAssistant,
    statistic_ids: set[str],
    windows: list[tuple[float, float]],
    slot: int,
    column: Literal["mean", "min", "max"],
) -> dict[str, list[StatisticRow]]:
    """Statistics rows per entity (every id of ``statistic_ids`` gets a list), in time order.

    Only the ``column`` the aggregate needs is read.
    """
    rows: dict[str, list[StatisticRow]] = {statistic_id: [] for statistic_id in statistic_ids}
    if not statistic_ids:
        return rows
    for lo, hi in windows:
        found = statistics.statistics_during_period(
            hass,
            start_time=datetime.fromtimestamp(lo, UTC),
            end_time=datetime.fromtimestamp(hi, UTC),
            statistic_ids=statistic_ids,
            period="5minute" if slot == FIVE_MINUTES else "hour",
            units=None,
            types={column},
        )
        for statistic_id, statistic_rows in found.items():
            if statistic_id in rows:
                # The recorder's rows have the shape of StatisticRow (start, mean, min, max).
                rows[statistic_id].extend(cast(list[StatisticRow], statistic_rows))
    return rows


def _read_states(
    hass: HomeAssistant, starts: dict[str, float], until: float, slot: int
) -> dict[str, list[StatisticRow]]:
    """State history from each entity's start until ``until``, time-weighted into slots."""
    by_start: dict[float, list[str]] = {}
    for entity_id, start in starts.items():
        # one query per distinct start (entities with statistics usually share one)
        by_start.setdefault(start, []).append(entity_id)
    rows: dict[str, list[StatisticRow]] = {}
    for start, group in by_start.items():
        states = history.get_significant_states(
            hass,
            # The recorder compares both bounds strictly: a state written exactly at ``start``
            # would be neither the start state nor a change. Rows are clipped to ``start``.
            start_time=datetime.fromtimestamp(start - 1, UTC),
            end_time=datetime.fromtimestamp(until, UTC),
            entity_ids=group,
            include_start_time_state=True,
            significant_changes_only=False,
            minimal_response=False,
            no_attributes=True,
        )
        for entity_id in group:
            samples = [
                StateSample(ts=state.last_updated_timestamp, value=_numeric(state))
                for state in states.get(entity_id, ())
                if isinstance(state, State)
            ]
            rows[entity_id] = rows_from_states(samples, start, until, slot)
    return rows


def _newest_statistics_end(hass: HomeAssistant, entity_id: str, slot: int) -> float | None:
    """Return the end of the entity's newest statistics row of the slot's table, if any."""
    read = (
        statistics.get_last_short_term_statistics
        if slot == FIVE_MINUTES
        else statistics.get_last_statistics
    )
    newest = read(
        hass, number_of_stats=1, statistic_id=entity_id, convert_units=False, types={"mean"}
    )
    rows = newest.get(entity_id)
    return rows[0]["start"] + slot if rows else None


def _numeric(state: State) -> float | None:
    # A binary sensor (a window) counts 1 while on: its buckets hold the share of time it was.
    if state.entity_id.startswith("binary_sensor."):
        return {"on": 1.0, "off": 0.0}.get(state.state)
    try:
        value = float(state.state)
    except ValueError:
        return None
    return value if math.isfinite(value) else None
