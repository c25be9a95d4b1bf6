"""A new install of the example home has a simulated week of history."""

from __future__ import annotations

from datetime import timedelta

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


async def hourly(hass: HomeAssistant, entity_id: str) -> list[dict[str, float]]:
    end = dt_util.utcnow()
    result = await get_instance(hass).async_add_executor_job(
        statistics_during_period,
        hass,
        end - timedelta(days=8),
        end,
        {entity_id},
        "hour",
        None,
        {"mean", "min", "max"},
    )
    return list(result.get(entity_id, []))


async def test_a_week_of_history_from_the_first_start(
    hass: HomeAssistant, freezer: FrozenDateTimeFactory
) -> None:
    entry = await setup_simulated_example(hass, freezer, "2026-02-10 09:30:00+00:00")
    await hass.async_block_till_done(wait_background_tasks=True)
    await async_wait_recording_done(hass)

    registry = er.async_get(hass)
    living = registry.async_get_entity_id("sensor", DOMAIN, "example:living:temperature")
    kitchen_h = registry.async_get_entity_id("sensor", DOMAIN, "example:simulated:kitchen:humidity")
    assert living is not None
    assert kitchen_h is not None
    rows = await hourly(hass, living)
    assert len(rows) == 7 * 24
    assert all(row["min"] <= row["mean"] <= row["max"] for row in rows)
    assert all(12.0 < row["mean"] < 30.0 for row in rows)
    # The heating schedule shows: nights are cooler than afternoons.
    by_hour = {
        dt_util.as_local(dt_util.utc_from_timestamp(r["start"])).hour: r["mean"] for r in rows
    }
    assert by_hour[3] < by_hour[15]
    humidity = await hourly(hass, kitchen_h)
    assert len(humidity) == 7 * 24

    # A restart imports nothing twice.
    assert await hass.config_entries.async_reload(entry.entry_id)
    await hass.async_block_till_done(wait_background_tasks=True)
    await async_wait_recording_done(hass)
    assert len(await hourly(hass, living)) == 7 * 24
