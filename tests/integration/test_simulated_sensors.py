"""The example home's simulated sensors: created, plausible, moving with time, feeding the rooms."""

from __future__ import annotations

from datetime import UTC, datetime, timedelta

import pytest
from freezegun.api import FrozenDateTimeFactory
from homeassistant.core import HomeAssistant
from homeassistant.helpers import entity_registry as er
from pytest_homeassistant_custom_component.common import async_fire_time_changed

from custom_components.roomcanvas.bundle import load_bundle
from custom_components.roomcanvas.const import DOMAIN
from custom_components.roomcanvas.websocket import home_payload

from .conftest import EXAMPLE_BUNDLE, setup_simulated_example

#: The clock when the home starts: a January morning (08:00 in Potsdam).
MOMENT = datetime(2026, 1, 14, 7, 0, tzinfo=UTC)


def our_entity(hass: HomeAssistant, platform: str, unique_id: str) -> str:
    entity_id = er.async_get(hass).async_get_entity_id(platform, DOMAIN, unique_id)
    assert entity_id is not None, unique_id
    return entity_id


async def test_simulated_home_feeds_every_room(
    hass: HomeAssistant, freezer: FrozenDateTimeFactory
) -> None:
    entry = await setup_simulated_example(hass, freezer, MOMENT.isoformat())
    await hass.async_block_till_done()

    bundle = load_bundle(EXAMPLE_BUNDLE)
    readings: dict[str, float] = {}
    for sensor in bundle.sensors:
        for quantity in sensor["quantities"]:
            platform = "binary_sensor" if quantity == "contact" else "sensor"
            entity_id = our_entity(
                hass, platform, f"example:simulated:{sensor['sensor']}:{quantity}"
            )
            state = hass.states.get(entity_id)
            assert state is not None
            if quantity == "contact":
                assert state.state in ("on", "off")
                assert state.attributes["device_class"] == "window"
                continue
            readings[entity_id] = float(state.state)
            if quantity == "temperature":
                limits = (-25.0, 40.0) if sensor["outdoor"] else (12.0, 30.0)
                assert limits[0] < float(state.state) < limits[1], entity_id
                assert state.attributes["unit_of_measurement"] == "°C"
            elif quantity == "humidity":
                assert 5.0 < float(state.state) <= 100.0
            else:
                assert 950.0 < float(state.state) < 1070.0

    # Every indoor room's mean comes from the simulated sensors.
    for room in bundle.rooms:
        mean = hass.states.get(our_entity(hass, "sensor", f"example:{room['id']}:temperature"))
        assert mean is not None
        assert mean.state not in ("unavailable", "unknown"), room["id"]
        assert mean.attributes["sources"] or room["outdoor"]
    outside = hass.states.get(our_entity(hass, "sensor", "example:outside:temperature"))
    assert outside is not None
    assert float(outside.state) < 15.0  # a January morning in Potsdam
    # ... the model's weather at the pinned moment, give or take the sensor's own offset.
    simulation = entry.runtime_data.simulation
    assert simulation is not None
    assert simulation.state is not None
    assert simulation.state.moment == MOMENT
    assert float(outside.state) == pytest.approx(simulation.state.outside_temperature, abs=0.5)

    # The card learns which simulated entity feeds each bundle sensor.
    payload = home_payload(hass, entry)
    assert set(payload["sensors"]) == {s["sensor"] for s in bundle.sensors}
    assert payload["sensors"]["kitchen"]["contact"].startswith("binary_sensor.")

    # Time passes: the readings move.
    freezer.tick(timedelta(hours=5))
    async_fire_time_changed(hass)
    await hass.async_block_till_done()
    assert simulation.state.moment == MOMENT + timedelta(hours=5)
    later = {entity_id: float(hass.states.get(entity_id).state) for entity_id in readings}
    assert sum(abs(later[e] - readings[e]) > 0.05 for e in readings) >= len(readings) // 2

    assert await hass.config_entries.async_unload(entry.entry_id)
