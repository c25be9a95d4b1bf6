"""A new install of the example home has a simulated week of history."""

from __future__ import annotations

from collections import defaultdict
from datetime import UTC, datetime, timedelta

import pytest
from freezegun.api import FrozenDateTimeFactory
from homeassistant.components.recorder import Recorder
from homeassistant.components.recorder.statistics import statistics_during_period
from homeassistant.core import HomeAssistant
from homeassistant.helpers import entity_registry as er
from homeassistant.helpers.recorder import get_instance
from homeassistant.util import dt as dt_util
from pytest_homeassistant_custom_component.components.recorder.common import (
    async_wait_recording_done,
)

from custom_components.roomcanvas.const import DOMAIN

from .conftest import setup_simulated_example


@pytest.fixture(autouse=True)
def auto_enable_custom_integrations(
    recorder_mock: Recorder, enable_custom_integrations: None
) -> None:
    """Start the recorder before Home Assistant."""


#: The clock while the test runs: half past nine, so the week ends at 09:00 (UTC).
NOW = datetime(2026, 2, 10, 9, 30, tzinfo=UTC)
#: The simulated week: the hours from a week before the last full hour up to it.
WEEK_HOURS = [NOW.replace(minute=0) - timedelta(days=7) + timedelta(hours=h) for h in range(7 * 24)]


async def hourly(hass: HomeAssistant, entity_id: str) -> list[dict[str, float]]:
    result = await get_instance(hass).async_add_executor_job(
        statistics_during_period,
        hass,
        NOW - timedelta(days=8),
        NOW,
        {entity_id},
        "hour",
        None,
        {"mean", "min", "max"},
    )
    return list(result.get(entity_id, []))


def starts(rows: list[dict[str, float]]) -> list[datetime]:
    return [dt_util.utc_from_timestamp(row["start"]) for row in rows]


async def test_a_week_of_history_from_the_first_start(
    hass: HomeAssistant, freezer: FrozenDateTimeFactory
) -> None:
    entry = await setup_simulated_example(hass, freezer, NOW.isoformat())
    await hass.async_block_till_done(wait_background_tasks=True)
    await async_wait_recording_done(hass)

    registry = er.async_get(hass)
    living = registry.async_get_entity_id("sensor", DOMAIN, "example:living:temperature")
    kitchen_h = registry.async_get_entity_id("sensor", DOMAIN, "example:simulated:kitchen:humidity")
    assert living is not None
    assert kitchen_h is not None
    rows = await hourly(hass, living)
    assert starts(rows) == WEEK_HOURS
    assert all(row["min"] <= row["mean"] <= row["max"] for row in rows)
    assert all(12.0 < row["mean"] < 30.0 for row in rows)
    # The heating schedule shows: nights are cooler than afternoons, day after day.
    by_hour: dict[int, list[float]] = defaultdict(list)
    for start, row in zip(starts(rows), rows, strict=True):
        by_hour[dt_util.as_local(start).hour].append(row["mean"])
    assert max(by_hour[3]) < min(by_hour[15])
    humidity = await hourly(hass, kitchen_h)
    assert starts(humidity) == WEEK_HOURS

    # A restart imports nothing twice.
    assert await hass.config_entries.async_reload(entry.entry_id)
    await hass.async_block_till_done(wait_background_tasks=True)
    await async_wait_recording_done(hass)
    assert starts(await hourly(hass, living)) == WEEK_HOURS
