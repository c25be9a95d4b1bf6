"""Room entities follow their sources: means, units, unusable sources, windows, restarts."""

from __future__ import annotations

from collections.abc import Callable
from datetime import UTC, datetime, timedelta
from pathlib import Path
from typing import Any

import pytest
from freezegun.api import FrozenDateTimeFactory
from homeassistant.const import STATE_UNAVAILABLE
from homeassistant.core import HomeAssistant, State
from homeassistant.helpers import area_registry as ar
from homeassistant.helpers import device_registry as dr
from homeassistant.helpers import entity_registry as er
from homeassistant.util import dt as dt_util
from pytest_homeassistant_custom_component.common import (
    MockConfigEntry,
    async_fire_time_changed,
    mock_restore_cache_with_extra_data,
)

from custom_components.roomcanvas.const import (
    CONF_BINDINGS,
    CONF_BUNDLE_PATH,
    CONF_HOME,
    CONF_OUTDOOR,
    CONF_STALE_MINUTES,
    DEFAULT_COALESCE_SECONDS,
    DOMAIN,
    HOME_CUSTOM,
)

from .devices import device_by_identifier, owners

BINDINGS = {
    "living": {"temperature": "sensor.living_t", "humidity": "sensor.living_h"},
    "dining": {"temperature": "sensor.dining_t"},
    "kitchen": {"temperature": "sensor.kitchen_t", "contact": "binary_sensor.kitchen_window"},
    "balcony": {"temperature": "sensor.balcony_t"},
}


def entity_id(hass: HomeAssistant, key: str, platform: str = "sensor") -> str:
    found = er.async_get(hass).async_get_entity_id(platform, DOMAIN, f"custom:flat:{key}")
    assert found is not None, key
    return found


async def settle(hass: HomeAssistant) -> None:
    """Let the changes made so far reach the entities: past the runtime's coalescing window."""
    await hass.async_block_till_done()
    async_fire_time_changed(hass, dt_util.utcnow() + timedelta(seconds=DEFAULT_COALESCE_SECONDS))
    await hass.async_block_till_done()


def celsius(value: float) -> tuple[str, dict[str, Any]]:
    return str(value), {"unit_of_measurement": "°C", "device_class": "temperature"}


async def setup_home(
    hass: HomeAssistant,
    make_bundle: Callable[..., Path],
    options: dict[str, Any] | None = None,
    copy_bundle: bool = True,
) -> MockConfigEntry:
    if copy_bundle:
        # Without distance volumes: rooms take the plain mean of their sensors.
        make_bundle("flat", distances=False)
    entry = MockConfigEntry(
        domain=DOMAIN,
        title="Flat",
        unique_id="custom:flat",
        data={CONF_HOME: HOME_CUSTOM, CONF_BUNDLE_PATH: "flat"},
        options=options if options is not None else {CONF_BINDINGS: BINDINGS},
    )
    entry.add_to_hass(hass)
    assert await hass.config_entries.async_setup(entry.entry_id)
    await hass.async_block_till_done()
    return entry


async def test_room_means_follow_their_sources(
    hass: HomeAssistant, make_bundle: Callable[..., Path]
) -> None:
    hass.states.async_set("sensor.living_t", *celsius(20.0))
    hass.states.async_set("sensor.dining_t", *celsius(22.0))
    hass.states.async_set("sensor.living_h", "45", {"unit_of_measurement": "%"})
    await setup_home(hass, make_bundle)
    living = entity_id(hass, "living:temperature")
    state = hass.states.get(living)
    assert state is not None
    assert float(state.state) == pytest.approx(21.0)
    assert state.attributes["unit_of_measurement"] == "°C"
    assert state.attributes["device_class"] == "temperature"
    assert state.attributes["state_class"] == "measurement"
    assert state.attributes["sensor_mean"] == 21.0
    assert sorted(state.attributes["sources"]) == ["sensor.dining_t", "sensor.living_t"]
    assert float(hass.states.get(entity_id(hass, "living:humidity")).state) == 45.0
    # A humidity report changes the humidity and leaves the temperature as it was.
    hass.states.async_set("sensor.living_h", "52", {"unit_of_measurement": "%"})
    await settle(hass)
    assert float(hass.states.get(entity_id(hass, "living:humidity")).state) == 52.0
    assert float(hass.states.get(living).state) == pytest.approx(21.0)

    # A °F sensor next to °C sensors is converted.
    hass.states.async_set("sensor.dining_t", "75.2", {"unit_of_measurement": "°F"})
    await settle(hass)
    assert float(hass.states.get(living).state) == pytest.approx((20.0 + 24.0) / 2)

    # Unusable sources are left out and listed.
    hass.states.async_set("sensor.dining_t", "unavailable")
    await settle(hass)
    state = hass.states.get(living)
    assert float(state.state) == 20.0
    assert state.attributes["left_out"] == {"sensor.dining_t": "unavailable"}
    hass.states.async_set("sensor.living_t", "not a number", {"unit_of_measurement": "°C"})
    await settle(hass)
    # No usable source left: unavailable (Home Assistant drops the attributes then).
    assert hass.states.get(living).state == STATE_UNAVAILABLE

    # A room nobody measures is unavailable, not 0.
    assert hass.states.get(entity_id(hass, "hall:temperature")).state == STATE_UNAVAILABLE


async def test_stale_sources_drop_out_without_an_event(
    hass: HomeAssistant, make_bundle: Callable[..., Path], freezer: FrozenDateTimeFactory
) -> None:
    hass.states.async_set("sensor.living_t", *celsius(19.0))
    hass.states.async_set("sensor.dining_t", *celsius(23.0))
    hass.states.async_set("sensor.kitchen_t", *celsius(21.0))
    await setup_home(hass, make_bundle, {CONF_BINDINGS: BINDINGS, CONF_STALE_MINUTES: 30})
    living = entity_id(hass, "living:temperature")
    kitchen = entity_id(hass, "kitchen:temperature")
    assert float(hass.states.get(living).state) == 21.0
    freezer.tick(timedelta(minutes=20))
    hass.states.async_set("sensor.dining_t", *celsius(23.0), force_update=True)
    await hass.async_block_till_done()
    freezer.tick(timedelta(minutes=11))
    async_fire_time_changed(hass)
    await hass.async_block_till_done()
    # The living room sensor has not reported for 31 minutes: left out, the dining one stays.
    state = hass.states.get(living)
    assert float(state.state) == 23.0
    assert state.attributes["left_out"] == {"sensor.living_t": "stale"}
    assert hass.states.get(kitchen).state == STATE_UNAVAILABLE
    # A fresh report brings it back.
    hass.states.async_set("sensor.kitchen_t", *celsius(19.5))
    await hass.async_block_till_done()
    assert float(hass.states.get(kitchen).state) == 19.5


async def test_window_sensor_follows_the_contacts(
    hass: HomeAssistant, make_bundle: Callable[..., Path]
) -> None:
    hass.states.async_set("binary_sensor.kitchen_window", "off")
    await setup_home(hass, make_bundle)
    window = entity_id(hass, "kitchen:window", "binary_sensor")
    state = hass.states.get(window)
    assert state.state == "off"
    assert state.attributes["device_class"] == "window"
    hass.states.async_set("binary_sensor.kitchen_window", "on")
    await settle(hass)
    assert hass.states.get(window).state == "on"
    hass.states.async_set("binary_sensor.kitchen_window", "unavailable")
    await settle(hass)
    assert hass.states.get(window).state == STATE_UNAVAILABLE


async def test_outside_values_take_the_first_source_with_a_value(
    hass: HomeAssistant, make_bundle: Callable[..., Path]
) -> None:
    hass.states.async_set(
        "weather.home", "cloudy", {"temperature": 41.0, "temperature_unit": "°F", "humidity": 80}
    )
    await setup_home(hass, make_bundle, {CONF_BINDINGS: BINDINGS, CONF_OUTDOOR: ["weather.home"]})
    outside = entity_id(hass, "outside:temperature")
    # The balcony sensor (bound in the bundle as outdoor) has no value yet: the weather wins.
    assert float(hass.states.get(outside).state) == pytest.approx(5.0)
    assert hass.states.get(outside).attributes["source"] == "weather.home"
    assert float(hass.states.get(entity_id(hass, "outside:humidity")).state) == 80.0
    hass.states.async_set("sensor.balcony_t", *celsius(3.5))
    await hass.async_block_till_done()
    assert float(hass.states.get(outside).state) == 3.5
    # The balcony room (outdoor) shows its own sensor.
    assert float(hass.states.get(entity_id(hass, "balcony:temperature")).state) == 3.5


async def test_values_are_restored_over_a_restart(
    hass: HomeAssistant, make_bundle: Callable[..., Path]
) -> None:
    registry = er.async_get(hass)
    living = registry.async_get_or_create(
        "sensor", DOMAIN, "custom:flat:living:temperature", suggested_object_id="living_temperature"
    )
    mock_restore_cache_with_extra_data(
        hass,
        [
            (
                State(living.entity_id, "21.3"),
                {"native_value": 21.3, "native_unit_of_measurement": "°C"},
            )
        ],
    )
    await setup_home(hass, make_bundle)
    assert float(hass.states.get(living.entity_id).state) == 21.3
    # The first live value replaces it.
    hass.states.async_set("sensor.living_t", *celsius(19.0))
    await hass.async_block_till_done()
    assert float(hass.states.get(living.entity_id).state) == 19.0


async def test_restored_values_expire_at_the_staleness_limit(
    hass: HomeAssistant, make_bundle: Callable[..., Path], freezer: FrozenDateTimeFactory
) -> None:
    now = datetime(2026, 1, 15, 10, 0, tzinfo=UTC)
    freezer.move_to(now)
    registry = er.async_get(hass)
    living = registry.async_get_or_create(
        "sensor", DOMAIN, "custom:flat:living:temperature", suggested_object_id="living_temperature"
    )
    kitchen = registry.async_get_or_create(
        "sensor",
        DOMAIN,
        "custom:flat:kitchen:temperature",
        suggested_object_id="kitchen_temperature",
    )
    mock_restore_cache_with_extra_data(
        hass,
        [
            # Reported 20 minutes before the restart: shown for 40 more minutes.
            (
                State(
                    living.entity_id,
                    "21.3",
                    last_updated=now - timedelta(minutes=20),
                    last_reported=now - timedelta(minutes=20),
                ),
                {"native_value": 21.3, "native_unit_of_measurement": "°C"},
            ),
            # Reported 3 hours before: already older than the limit, not shown at all.
            (
                State(
                    kitchen.entity_id,
                    "19.0",
                    last_updated=now - timedelta(hours=3),
                    last_reported=now - timedelta(hours=3),
                ),
                {"native_value": 19.0, "native_unit_of_measurement": "°C"},
            ),
        ],
    )
    await setup_home(hass, make_bundle, {CONF_BINDINGS: BINDINGS, CONF_STALE_MINUTES: 60})
    assert float(hass.states.get(living.entity_id).state) == 21.3
    assert hass.states.get(kitchen.entity_id).state == STATE_UNAVAILABLE
    freezer.tick(timedelta(minutes=39))
    async_fire_time_changed(hass)
    await hass.async_block_till_done()
    assert float(hass.states.get(living.entity_id).state) == 21.3
    freezer.tick(timedelta(minutes=2))
    async_fire_time_changed(hass)
    await hass.async_block_till_done()
    # An hour after its last report, as for a live value of that age: unavailable.
    assert hass.states.get(living.entity_id).state == STATE_UNAVAILABLE


async def test_calibration_offsets_move_the_values_the_entities_and_the_card_get(
    hass: HomeAssistant, make_bundle: Callable[..., Path], hass_ws_client: Any
) -> None:
    hass.states.async_set("sensor.living_t", *celsius(20.0))
    hass.states.async_set("sensor.dining_t", *celsius(24.0))
    await setup_home(
        hass,
        make_bundle,
        {
            CONF_BINDINGS: BINDINGS,
            "calibration": {"living": {"temperature": 0.4}, "dining": {"temperature": -0.6}},
        },
    )
    state = hass.states.get(entity_id(hass, "living:temperature"))
    # The plain mean of the calibrated readings: (20.4 + 23.4) / 2.
    assert float(state.state) == pytest.approx(21.9)
    client = await hass_ws_client(hass)
    await client.send_json_auto_id({"type": "roomcanvas/subscribe"})
    assert (await client.receive_json())["success"]
    values = (await client.receive_json())["event"]["values"]
    assert values["sensors"]["living"]["temperature"]["value"] == pytest.approx(20.4)
    assert values["sensors"]["living"]["temperature"]["offset"] == 0.4
    assert values["sensors"]["dining"]["temperature"]["value"] == pytest.approx(23.4)


async def test_with_distance_volumes_rooms_are_interpolated(
    hass: HomeAssistant, make_bundle: Callable[..., Path]
) -> None:
    make_bundle("flat")
    hass.states.async_set("sensor.living_t", *celsius(18.0))
    hass.states.async_set("sensor.dining_t", *celsius(24.0))
    hass.states.async_set("sensor.kitchen_t", *celsius(21.0))
    await setup_home(hass, make_bundle, copy_bundle=False)
    state = hass.states.get(entity_id(hass, "living:temperature"))
    assert state.attributes["interpolated"] is True
    assert state.attributes["sensor_mean"] == 21.0
    # The field over the room's air lies between the sensors that reach it.
    assert 18.0 < float(state.state) < 24.0
    # The hall has no sensor of its own: its air is reached from the rooms through the doors.
    hall = hass.states.get(entity_id(hass, "hall:temperature"))
    assert 18.0 < float(hall.state) < 24.0
    assert hall.attributes["interpolated"] is True


async def test_devices_per_room_and_stale_ones_removed(
    hass: HomeAssistant, make_bundle: Callable[..., Path], caplog: pytest.LogCaptureFixture
) -> None:
    make_bundle("flat")
    entry = MockConfigEntry(
        domain=DOMAIN,
        title="Flat",
        unique_id="custom:flat",
        data={CONF_HOME: HOME_CUSTOM, CONF_BUNDLE_PATH: "flat"},
    )
    entry.add_to_hass(hass)
    zha = MockConfigEntry(domain="zha")
    zha.add_to_hass(hass)
    devices = dr.async_get(hass)
    gone = devices.async_get_or_create(
        config_entry_id=entry.entry_id, identifiers={(DOMAIN, "custom:flat:attic")}, name="Attic"
    )
    aqara = devices.async_get_or_create(
        config_entry_id=zha.entry_id, connections={("zigbee", "00:15:8d:00:00:00:00:01")}
    )
    if not hasattr(aqara, "config_entry_id"):
        # Before Home Assistant 2026.8 a device could also carry other entries than its own.
        devices.async_update_device(aqara.id, add_config_entry_id=entry.entry_id)
        assert owners(devices.async_get(aqara.id)) == {zha.entry_id, entry.entry_id}
    assert await hass.config_entries.async_setup(entry.entry_id)
    await hass.async_block_till_done()
    assert devices.async_get(gone.id) is None
    # ZHA's device stays, and ZHA's alone.
    assert owners(devices.async_get(aqara.id)) == {zha.entry_id}
    living = device_by_identifier(hass, entry.entry_id, (DOMAIN, "custom:flat:living"))
    assert living is not None
    assert living.name == "Living room"
    # The room's device is in the area the bundle names for it (created when missing).
    area = ar.async_get(hass).async_get_area(living.area_id)
    assert area is not None
    assert area.name == "Living Room"
    home = device_by_identifier(hass, entry.entry_id, (DOMAIN, "custom:flat"))
    assert home is not None
    assert living.via_device_id == home.id
    assert "non existing via_device" not in caplog.text
    # No deprecated device registry use (Home Assistant logs each one).
    assert "Detected that custom integration 'roomcanvas'" not in caplog.text

    assert await hass.config_entries.async_unload(entry.entry_id)
    await hass.async_block_till_done()
    assert hass.states.get(entity_id(hass, "living:temperature")).state == STATE_UNAVAILABLE
