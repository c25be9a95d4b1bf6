"""Bursts of source changes are coalesced: one recomputation per window, unchanged entities
are not written, and the values at the end are those of the last reports."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from datetime import timedelta
from pathlib import Path
from typing import Any

import pytest
from freezegun.api import FrozenDateTimeFactory
from homeassistant.const import EVENT_STATE_CHANGED, EVENT_STATE_REPORTED
from homeassistant.core import Event, HomeAssistant, callback
from homeassistant.util import dt as dt_util
from pytest_homeassistant_custom_component.common import async_fire_time_changed

from custom_components.roomcanvas.const import (
    CONF_BINDINGS,
    CONF_COALESCE_SECONDS,
    DEFAULT_COALESCE_SECONDS,
)
from custom_components.roomcanvas.entity import REWRITE_UNCHANGED

from .test_entities import BINDINGS, celsius, entity_id, settle, setup_home


def count_events(hass: HomeAssistant, event_type: str, entity: str) -> list[Event]:
    """Collect the ``event_type`` events of ``entity`` from now on."""
    seen: list[Event] = []

    @callback
    def about_entity(data: Mapping[str, Any]) -> bool:
        return bool(data["entity_id"] == entity)

    @callback
    def on_event(event: Event) -> None:
        seen.append(event)

    hass.bus.async_listen(event_type, on_event, event_filter=about_entity)
    return seen


async def test_a_burst_recomputes_once_per_window_and_ends_at_the_last_values(
    hass: HomeAssistant, make_bundle: Callable[..., Path]
) -> None:
    hass.states.async_set("sensor.living_t", *celsius(20.0))
    hass.states.async_set("sensor.dining_t", *celsius(22.0))
    entry = await setup_home(hass, make_bundle)
    runtime = entry.runtime_data.runtime
    assert runtime.coalesce == DEFAULT_COALESCE_SECONDS
    living = entity_id(hass, "living:temperature")
    written = count_events(hass, EVENT_STATE_CHANGED, living)
    before = runtime.recomputations

    # 400 reports in 20 rounds, as a Zigbee network rejoining sends them.
    for step in range(200):
        hass.states.async_set("sensor.living_t", *celsius(10.0 + step / 10))
        hass.states.async_set("sensor.dining_t", *celsius(30.0 - step / 20))
        if step % 10 == 9:
            await hass.async_block_till_done()
    # The first change is computed at once (from the states of that moment), the rest wait
    # for the end of the window.
    assert runtime.changes_received >= 400
    assert runtime.recomputations - before == 1
    last_living, last_dining = 10.0 + 199 / 10, 30.0 - 199 / 20
    final = round((last_living + last_dining) / 2, 2)
    assert float(hass.states.get(living).state) != pytest.approx(final)

    await settle(hass)
    assert runtime.recomputations - before == 2
    assert float(hass.states.get(living).state) == pytest.approx(final)
    assert hass.states.get(living).attributes["sensor_mean"] == pytest.approx(final)
    # Two recomputations, so at most two writes of the room, whatever the burst's length.
    assert len(written) == 2

    # Once the window has passed with nothing new, the next change is computed at once again.
    await settle(hass)
    hass.states.async_set("sensor.living_t", *celsius(25.0))
    await hass.async_block_till_done()
    assert float(hass.states.get(living).state) == pytest.approx(
        (25.0 + last_dining) / 2, abs=0.005
    )


async def test_without_coalescing_every_change_recomputes(
    hass: HomeAssistant, make_bundle: Callable[..., Path]
) -> None:
    hass.states.async_set("sensor.living_t", *celsius(20.0))
    entry = await setup_home(hass, make_bundle, {CONF_BINDINGS: BINDINGS, CONF_COALESCE_SECONDS: 0})
    runtime = entry.runtime_data.runtime
    living = entity_id(hass, "living:temperature")
    before = runtime.recomputations
    for step in range(1, 6):
        hass.states.async_set("sensor.living_t", *celsius(20.0 + step))
        await hass.async_block_till_done()
        assert float(hass.states.get(living).state) == 20.0 + step
    assert runtime.recomputations - before == 5


async def test_only_entities_whose_state_changed_are_written(
    hass: HomeAssistant, make_bundle: Callable[..., Path], freezer: FrozenDateTimeFactory
) -> None:
    hass.states.async_set("sensor.living_t", *celsius(20.0))
    hass.states.async_set("sensor.kitchen_t", *celsius(19.0))
    await setup_home(hass, make_bundle)
    living = entity_id(hass, "living:temperature")
    kitchen = entity_id(hass, "kitchen:temperature")
    kitchen_writes = count_events(hass, EVENT_STATE_REPORTED, kitchen)
    kitchen_changes = count_events(hass, EVENT_STATE_CHANGED, kitchen)
    reported = hass.states.get(kitchen).last_reported

    # A living-room report recomputes the temperatures of every room; the kitchen's stays.
    freezer.tick(timedelta(seconds=2))
    hass.states.async_set("sensor.living_t", *celsius(21.0))
    await settle(hass)
    assert float(hass.states.get(living).state) == pytest.approx(21.0)
    assert kitchen_writes == [] and kitchen_changes == []
    assert hass.states.get(kitchen).last_reported == reported

    # An unchanged entity is written again once REWRITE_UNCHANGED has passed, so its
    # last_reported says the value is still current.
    freezer.tick(REWRITE_UNCHANGED + timedelta(seconds=1))
    hass.states.async_set("sensor.living_t", *celsius(21.5))
    await settle(hass)
    assert len(kitchen_writes) == 1 and kitchen_changes == []
    assert hass.states.get(kitchen).last_reported > reported
    assert float(hass.states.get(kitchen).state) == 19.0


async def test_changes_pending_at_unload_are_dropped(
    hass: HomeAssistant, make_bundle: Callable[..., Path]
) -> None:
    hass.states.async_set("sensor.living_t", *celsius(20.0))
    entry = await setup_home(hass, make_bundle)
    runtime = entry.runtime_data.runtime
    hass.states.async_set("sensor.living_t", *celsius(21.0))
    hass.states.async_set("sensor.living_t", *celsius(22.0))
    await hass.async_block_till_done()
    done = runtime.recomputations
    assert await hass.config_entries.async_unload(entry.entry_id)
    await hass.async_block_till_done()
    async_fire_time_changed(hass, dt_util.utcnow() + timedelta(seconds=5))
    await hass.async_block_till_done()
    assert runtime.recomputations == done
