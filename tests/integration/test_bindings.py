"""Suggesting bindings by area, and finding ZigBee sensors in Home Assistant's registries."""

from __future__ import annotations

from homeassistant.core import HomeAssistant
from homeassistant.helpers import area_registry as ar
from homeassistant.helpers import device_registry as dr
from homeassistant.helpers import entity_registry as er
from pytest_homeassistant_custom_component.common import MockConfigEntry

from custom_components.roomcanvas.binding_candidates import find_candidates, find_zigbee_entity
from custom_components.roomcanvas.bindings import (
    Candidate,
    SensorSlot,
    bound_entities,
    keep_known_sensors,
    normalize_area,
    order_candidates,
    rename_entity,
    suggest_bindings,
)

IEEE = "00:15:8d:00:01:02:03:04"


def test_area_names_are_matched_loosely() -> None:
    assert normalize_area("Living-Room ") == normalize_area("living room")
    assert normalize_area("Küche") == "kuche"
    assert normalize_area(None) == ""


def test_suggestions_follow_areas_and_keep_devices_together() -> None:
    candidates = [
        Candidate("sensor.wifi_t", "temperature", "Living Room", "Wi-Fi thermometer", "shelly"),
        Candidate("sensor.zb_t", "temperature", "Living Room", "Aqara", "zha", IEEE),
        Candidate("sensor.zb_h", "humidity", "Living Room", "Aqara", "zha", IEEE),
        Candidate("sensor.wifi_h", "humidity", "Living Room", "Wi-Fi thermometer", "shelly"),
        Candidate("sensor.kitchen_t", "temperature", "Kitchen", "Kitchen sensor", "zha"),
        Candidate("binary_sensor.bed_window", "contact", "Bedroom", "Window", "zha"),
    ]
    slots = [
        SensorSlot("living_1", ("temperature", "humidity"), "Living room", "Living Room"),
        SensorSlot("living_2", ("temperature", "humidity"), "Living room", "Living Room"),
        SensorSlot("kitchen", ("temperature", "humidity"), "Kitchen"),
        SensorSlot("bedroom", ("temperature", "contact"), "Sleeping", "Bedroom"),
        SensorSlot("hall", ("temperature",), "Hall"),
    ]
    assert suggest_bindings(slots, candidates) == {
        # ZigBee first; the second sensor gets the other device, both quantities of it.
        "living_1": {"temperature": "sensor.zb_t", "humidity": "sensor.zb_h"},
        "living_2": {"temperature": "sensor.wifi_t", "humidity": "sensor.wifi_h"},
        "kitchen": {"temperature": "sensor.kitchen_t"},
        "bedroom": {"contact": "binary_sensor.bed_window"},
    }


def test_candidates_are_ordered_zigbee_first() -> None:
    ordered = order_candidates(
        [
            Candidate("sensor.b", "temperature", "Hall", "B", "mqtt"),
            Candidate("sensor.a", "temperature", "Kitchen", "A", "zha"),
        ]
    )
    assert [c.entity_id for c in ordered] == ["sensor.a", "sensor.b"]
    assert ordered[0].label == "A (Kitchen)"


def test_binding_helpers() -> None:
    bindings = {
        "s1": {"temperature": "sensor.a", "humidity": "sensor.b"},
        "s2": {"temperature": "sensor.c"},
    }
    assert bound_entities(bindings) == {"sensor.a", "sensor.b", "sensor.c"}
    assert keep_known_sensors(bindings, ["s2", "s9"]) == {"s2": {"temperature": "sensor.c"}}
    assert rename_entity(bindings, "sensor.a", "sensor.new")["s1"] == {
        "temperature": "sensor.new",
        "humidity": "sensor.b",
    }


async def test_registries_give_candidates_with_area_device_and_ieee(hass: HomeAssistant) -> None:
    zha_entry = MockConfigEntry(domain="zha")
    zha_entry.add_to_hass(hass)
    bedroom = ar.async_get(hass).async_create("Bedroom")
    device = dr.async_get(hass).async_get_or_create(
        config_entry_id=zha_entry.entry_id,
        connections={("zigbee", IEEE)},
        name="LUMI weather sensor",
    )
    dr.async_get(hass).async_update_device(device.id, area_id=bedroom.id)
    registry = er.async_get(hass)
    temperature = registry.async_get_or_create(
        "sensor", "zha", f"{IEEE}-1-1026", device_id=device.id, original_device_class="temperature"
    )
    humidity = registry.async_get_or_create(
        "sensor", "zha", f"{IEEE}-1-1029", device_id=device.id, original_device_class="humidity"
    )
    hass.states.async_set(temperature.entity_id, "20.5", {"unit_of_measurement": "°C"})
    hass.states.async_set(humidity.entity_id, "51", {"unit_of_measurement": "%"})
    # A template sensor without a registry entry, known only by its state's device class.
    hass.states.async_set("sensor.hall_t", "19", {"device_class": "temperature"})
    hass.states.async_set("binary_sensor.front_door", "off", {"device_class": "door"})
    hass.states.async_set("sensor.power", "12", {"device_class": "power"})
    # RoomCanvas's own room entities are never offered.
    ours = registry.async_get_or_create(
        "sensor", "roomcanvas", "r1", original_device_class="temperature"
    )
    hass.states.async_set(ours.entity_id, "20")

    found = {c.entity_id: c for c in find_candidates(hass)}
    assert set(found) == {
        temperature.entity_id,
        humidity.entity_id,
        "sensor.hall_t",
        "binary_sensor.front_door",
    }
    # ZigBee devices come first.
    assert {c.entity_id for c in find_candidates(hass)[:2]} == {
        temperature.entity_id,
        humidity.entity_id,
    }
    zigbee = found[temperature.entity_id]
    assert (zigbee.quantity, zigbee.area, zigbee.device_name, zigbee.ieee) == (
        "temperature",
        "Bedroom",
        "LUMI weather sensor",
        IEEE,
    )
    assert found["binary_sensor.front_door"].quantity == "contact"
    assert found["sensor.hall_t"].platform is None

    # After a rename the device is found again by its IEEE address.
    registry.async_update_entity(temperature.entity_id, new_entity_id="sensor.bedroom_climate_t")
    assert find_zigbee_entity(hass, IEEE, "temperature") == "sensor.bedroom_climate_t"
    assert find_zigbee_entity(hass, IEEE, "pressure") is None
    assert find_zigbee_entity(hass, "00:00:00:00:00:00:00:00", "temperature") is None
