"""The roomcanvas/subscribe websocket command: one truth for what the card draws."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
from homeassistant.core import HomeAssistant
from homeassistant.helpers import entity_registry as er
from homeassistant.util.unit_system import US_CUSTOMARY_SYSTEM
from pytest_homeassistant_custom_component.common import MockConfigEntry

from custom_components.roomcanvas.boundary import CLOSED_GAIN, R_SI, glass_temperature
from custom_components.roomcanvas.const import (
    CONF_BINDINGS,
    CONF_BUNDLE_PATH,
    CONF_HOME,
    CONF_OUTDOOR,
    CONF_WINDOW_RULE,
    DOMAIN,
    HOME_CUSTOM,
)
from custom_components.roomcanvas.history.home_series import canonical_series

BINDINGS = {
    "living": {"temperature": "sensor.living_t", "humidity": "sensor.living_h"},
    "dining": {"temperature": "sensor.dining_t"},
    "kitchen": {"temperature": "sensor.kitchen_t", "contact": "binary_sensor.kitchen_window"},
    "bedroom": {"temperature": "sensor.bedroom_t"},
    "hall": {"temperature": "sensor.hall_t"},
    "balcony": {"temperature": "sensor.balcony_t"},
}


def temperature(value: float, unit: str = "°C") -> tuple[str, dict[str, Any]]:
    return str(value), {"unit_of_measurement": unit, "device_class": "temperature"}


def room_entity(hass: HomeAssistant, room: str, key: str = "temperature") -> str:
    platform = "binary_sensor" if key == "window" else "sensor"
    found = er.async_get(hass).async_get_entity_id(platform, DOMAIN, f"custom:flat:{room}:{key}")
    assert found is not None
    return found


async def setup_home(
    hass: HomeAssistant, make_bundle: Callable[..., Path], **options: Any
) -> MockConfigEntry:
    make_bundle("flat")
    hass.states.async_set("sensor.living_t", *temperature(21.0))
    hass.states.async_set("sensor.living_h", "45", {"unit_of_measurement": "%"})
    # A °F sensor beside °C sensors: 71.6 °F is 22 °C.
    hass.states.async_set("sensor.dining_t", *temperature(71.6, "°F"))
    hass.states.async_set("sensor.kitchen_t", *temperature(20.0))
    hass.states.async_set("binary_sensor.kitchen_window", "off")
    # A Zigbee "no value" glitch.
    hass.states.async_set("sensor.bedroom_t", *temperature(-327.68))
    hass.states.async_set("sensor.hall_t", "unavailable", {"unit_of_measurement": "°C"})
    hass.states.async_set("sensor.balcony_t", *temperature(4.0))
    entry = MockConfigEntry(
        domain=DOMAIN,
        title="Flat",
        unique_id="custom:flat",
        data={CONF_HOME: HOME_CUSTOM, CONF_BUNDLE_PATH: "flat"},
        options={CONF_BINDINGS: BINDINGS, CONF_OUTDOOR: [], **options},
    )
    entry.add_to_hass(hass)
    assert await hass.config_entries.async_setup(entry.entry_id)
    await hass.async_block_till_done()
    return entry


async def subscribe(hass: HomeAssistant, hass_ws_client: Any) -> tuple[Any, int]:
    client = await hass_ws_client(hass)
    await client.send_json_auto_id({"type": "roomcanvas/subscribe"})
    reply = await client.receive_json()
    assert reply["success"], reply
    return client, reply["id"]


async def next_values(client: Any, subscription: int) -> dict[str, Any]:
    event = await client.receive_json()
    assert event["id"] == subscription
    assert "values" in event["event"], event
    values: dict[str, Any] = event["event"]["values"]
    return values


async def test_subscription_pushes_the_values_the_entities_hold(
    hass: HomeAssistant, make_bundle: Callable[..., Path], hass_ws_client: Any
) -> None:
    await setup_home(hass, make_bundle)
    client, subscription = await subscribe(hass, hass_ws_client)
    values = await next_values(client, subscription)
    assert values["units"]["temperature"] == "°C"
    sensors = values["sensors"]
    assert sensors["living"]["temperature"]["value"] == 21.0
    # Converted by the integration, not by the card.
    assert sensors["dining"]["temperature"]["value"] == pytest.approx(22.0)
    assert sensors["bedroom"]["temperature"] == {
        "entity_id": "sensor.bedroom_t",
        "value": None,
        "problem": "implausible",
        "offset": 0.0,
    }
    assert sensors["hall"]["temperature"]["problem"] == "unavailable"
    assert sensors["kitchen"]["contact"]["value"] is False
    # Every room's value is its entity's state.
    for room_id, room in values["rooms"].items():
        if "temperature" not in room:
            continue
        state = hass.states.get(room_entity(hass, room_id))
        shown = room["temperature"]["value"]
        assert (None if state.state == "unavailable" else float(state.state)) == shown, room_id
    assert values["outdoor"]["temperature"] == {"value": 4.0, "entity_id": "sensor.balcony_t"}


async def test_closed_windows_are_glass_and_open_ones_outdoor_air(
    hass: HomeAssistant, make_bundle: Callable[..., Path], hass_ws_client: Any
) -> None:
    await setup_home(hass, make_bundle)
    client, subscription = await subscribe(hass, hass_ws_client)
    values = await next_values(client, subscription)
    kitchen = values["rooms"]["kitchen"]["temperature"]
    window = values["openings"]["kitchen-window"]
    assert window["room"] == "kitchen"
    assert window["open"] is False
    assert window["u_value"] == 1.1
    air = kitchen["value"]
    # The glass' inner surface: colder than the room's air by U · R_si of the difference.
    assert window["temperature"] == pytest.approx(glass_temperature(air, 4.0, 1.1), abs=0.02)
    assert window["temperature"] == pytest.approx(air - 1.1 * R_SI * (air - 4.0), abs=0.02)
    assert kitchen["boundary"] == pytest.approx(window["temperature"], abs=0.02)
    assert kitchen["boundary_gain"] == CLOSED_GAIN
    assert kitchen["open"] is False
    # No outdoor humidity through closed glass.
    assert values["rooms"]["living"]["humidity"]["boundary"] is None
    # Behind closed glass the room stays near its sensors: the glass only shapes the air along it.
    assert 19.5 < air <= 21.5
    closed_state = float(hass.states.get(room_entity(hass, "kitchen")).state)

    hass.states.async_set("binary_sensor.kitchen_window", "on")
    await hass.async_block_till_done()
    values = await next_values(client, subscription)
    kitchen = values["rooms"]["kitchen"]["temperature"]
    opened = values["openings"]["kitchen-window"]
    assert opened["open"] is True
    assert opened["temperature"] == 4.0
    # No outdoor humidity is known: none comes in.
    assert opened["humidity"] is None
    assert kitchen["open"] is True
    assert kitchen["boundary"] == 4.0
    assert kitchen["boundary_gain"] == 1.0
    # Open air pulls the room towards outside; the entity says the same as the card.
    opened_state = float(hass.states.get(room_entity(hass, "kitchen")).state)
    assert opened_state < closed_state
    assert kitchen["value"] == opened_state
    assert hass.states.get(room_entity(hass, "kitchen", "window")).state == "on"


async def test_the_papers_rule_lets_the_outside_in_everywhere(
    hass: HomeAssistant, make_bundle: Callable[..., Path], hass_ws_client: Any
) -> None:
    await setup_home(hass, make_bundle, **{CONF_WINDOW_RULE: "outdoor"})
    client, subscription = await subscribe(hass, hass_ws_client)
    values = await next_values(client, subscription)
    kitchen = values["rooms"]["kitchen"]["temperature"]
    assert kitchen["boundary"] == 4.0
    assert kitchen["boundary_gain"] == 1.0
    assert float(hass.states.get(room_entity(hass, "kitchen")).state) == kitchen["value"]
    # Colder than behind glass: the outside enters at a sensor's weight.
    assert kitchen["value"] < 19.5


async def test_values_follow_changes_until_unsubscribed(
    hass: HomeAssistant, make_bundle: Callable[..., Path], hass_ws_client: Any
) -> None:
    await setup_home(hass, make_bundle)
    client, subscription = await subscribe(hass, hass_ws_client)
    await next_values(client, subscription)
    hass.states.async_set("sensor.living_t", *temperature(23.5))
    await hass.async_block_till_done()
    values = await next_values(client, subscription)
    assert values["sensors"]["living"]["temperature"]["value"] == 23.5
    assert values["rooms"]["living"]["temperature"]["value"] == float(
        hass.states.get(room_entity(hass, "living")).state
    )
    await client.send_json_auto_id({"type": "unsubscribe_events", "subscription": subscription})
    reply = await client.receive_json()
    assert reply["success"], reply
    hass.states.async_set("sensor.living_t", *temperature(24.5))
    await hass.async_block_till_done()
    await client.send_json_auto_id({"type": "ping"})
    # The next message is the pong: no values came after unsubscribing.
    assert (await client.receive_json())["type"] == "pong"


async def test_a_reload_ends_the_subscription(
    hass: HomeAssistant, make_bundle: Callable[..., Path], hass_ws_client: Any
) -> None:
    entry = await setup_home(hass, make_bundle)
    client, subscription = await subscribe(hass, hass_ws_client)
    await next_values(client, subscription)
    assert await hass.config_entries.async_reload(entry.entry_id)
    await hass.async_block_till_done()
    event = await client.receive_json()
    assert event["id"] == subscription
    assert event["event"] == {"ended": "reloaded"}
    # Subscribing again gets the reloaded home's values.
    await client.send_json_auto_id({"type": "roomcanvas/subscribe"})
    reply = await client.receive_json()
    assert reply["success"]
    values = await next_values(client, reply["id"])
    assert values["sensors"]["living"]["temperature"]["value"] == 21.0


async def test_a_fahrenheit_home_gets_fahrenheit_values(
    hass: HomeAssistant, make_bundle: Callable[..., Path], hass_ws_client: Any
) -> None:
    hass.config.units = US_CUSTOMARY_SYSTEM
    await setup_home(hass, make_bundle)
    client, subscription = await subscribe(hass, hass_ws_client)
    values = await next_values(client, subscription)
    assert values["units"]["temperature"] == "°F"
    assert values["sensors"]["living"]["temperature"]["value"] == pytest.approx(69.8)
    assert values["sensors"]["dining"]["temperature"]["value"] == pytest.approx(71.6)
    assert values["outdoor"]["temperature"]["value"] == pytest.approx(39.2)
    for room_id in ("living", "kitchen", "hall"):
        state = hass.states.get(room_entity(hass, room_id))
        assert state.attributes["unit_of_measurement"] == "°F"
        # Exactly the entity's state, as Home Assistant converted and rounded it.
        assert values["rooms"][room_id]["temperature"]["value"] == float(state.state), room_id
        # Its attributes are in its own unit too.
        assert state.attributes["sensor_mean"] is None or state.attributes["sensor_mean"] > 50
    # Whatever the value, the pushed one is the state (Home Assistant's rounding of °F).
    for step in range(25):
        hass.states.async_set("sensor.living_t", *temperature(17.0 + step * 0.173))
        await hass.async_block_till_done()
        pushed = await next_values(client, subscription)
        for room_id in ("living", "kitchen"):
            state = hass.states.get(room_entity(hass, room_id)).state
            assert pushed["rooms"][room_id]["temperature"]["value"] == float(state), state
    window = values["openings"]["kitchen-window"]["temperature"]
    air = values["rooms"]["kitchen"]["temperature"]["value"]
    # The same affine rule in °F: the outside is 39.2 °F.
    assert window == pytest.approx(glass_temperature(air, 39.2, 1.1), abs=0.05)


async def test_subscribing_names_a_missing_home(
    hass: HomeAssistant, make_bundle: Callable[..., Path], hass_ws_client: Any
) -> None:
    await setup_home(hass, make_bundle)
    client = await hass_ws_client(hass)
    await client.send_json_auto_id({"type": "roomcanvas/subscribe", "entry_id": "nope"})
    reply = await client.receive_json()
    assert not reply["success"]
    assert reply["error"]["code"] == "not_found"


def test_history_comes_in_the_live_values_form() -> None:
    roles = {
        "sensors": {"dining": {"temperature": "sensor.dining_t"}, "bath": {"humidity": "sensor.h"}},
        "rooms": {"living": {"temperature": "sensor.living_mean"}},
        "outdoor": {"temperature": "sensor.outside"},
    }

    def points(values: list[float], unit: str) -> dict[str, Any]:
        return {
            "start": [3600.0 * i for i in range(len(values))],
            "end": [3600.0 * (i + 1) for i in range(len(values))],
            "value": values,
            "unit_of_measurement": unit,
            "sources": ["statistics"],
        }

    series = {
        # A °F source with a Zigbee glitch in its second hour.
        "sensor.dining_t": points([71.6, -553.8, 68.0], "°F"),
        "sensor.h": points([98.0, 50.0], "%"),
        "sensor.living_mean": points([21.0], "°C"),
        "sensor.outside": points([4.0], "°C"),
    }
    calibration = {"dining": {"temperature": -0.5}, "bath": {"humidity": 3.0}}
    celsius = canonical_series(
        series, roles, calibration, {"temperature": "°C", "humidity": "%", "pressure": "hPa"}
    )
    dining = celsius["sensor.dining_t"]
    assert dining["value"] == pytest.approx([21.5, 19.5])
    assert dining["start"] == [0.0, 7200.0]
    assert dining["unit_of_measurement"] == "°C"
    assert celsius["sensor.h"]["value"] == [100.0, 53.0]
    # RoomCanvas's own entities are only converted: their values are computed already.
    assert celsius["sensor.living_mean"]["value"] == [21.0]
    fahrenheit = canonical_series(
        series, roles, calibration, {"temperature": "°F", "humidity": "%", "pressure": "hPa"}
    )
    assert fahrenheit["sensor.dining_t"]["value"] == pytest.approx([70.7, 67.1])
    assert fahrenheit["sensor.living_mean"]["value"] == pytest.approx([69.8])
    assert fahrenheit["sensor.outside"]["unit_of_measurement"] == "°F"
