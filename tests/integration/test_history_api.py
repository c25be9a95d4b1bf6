"""The roomcanvas/series websocket command and the roomcanvas.query action, on a real recorder."""

from __future__ import annotations

from collections.abc import Callable
from datetime import UTC, datetime, timedelta
from pathlib import Path
from typing import Any

import pytest
import voluptuous as vol
from freezegun.api import FrozenDateTimeFactory
from homeassistant.components.recorder import Recorder
from homeassistant.components.recorder.models import (
    StatisticData,
    StatisticMetaData,
)
from homeassistant.components.recorder.statistics import async_import_statistics
from homeassistant.core import HomeAssistant
from homeassistant.exceptions import ServiceValidationError
from pytest_homeassistant_custom_component.common import MockConfigEntry
from pytest_homeassistant_custom_component.components.recorder.common import (
    async_wait_recording_done,
)

from custom_components.roomcanvas.const import (
    CONF_BINDINGS,
    CONF_BUNDLE_PATH,
    CONF_HOME,
    DOMAIN,
    HOME_CUSTOM,
)
from custom_components.roomcanvas.simulation.backfill import statistic_metadata

NOW = datetime(2026, 12, 10, 12, 0, tzinfo=UTC)
START = NOW - timedelta(hours=24)


@pytest.fixture(autouse=True)
def auto_enable_custom_integrations(
    recorder_mock: Recorder, enable_custom_integrations: None
) -> None:
    """Start the recorder before Home Assistant."""


def metadata(entity_id: str) -> StatisticMetaData:
    # The fields differ between recorder versions (unit_class is required from 2026).
    return statistic_metadata(entity_id, "°C")


def rows(value: Callable[[int], float]) -> list[StatisticData]:
    return [
        {"start": START + timedelta(hours=h), "mean": value(h), "min": value(h), "max": value(h)}
        for h in range(24)
    ]


@pytest.fixture
async def home(
    hass: HomeAssistant, make_bundle: Callable[..., Path], freezer: FrozenDateTimeFactory
) -> MockConfigEntry:
    freezer.move_to(NOW)
    # A bundle without distance volumes: rooms count by their sensors' mean.
    make_bundle("flat", distances=False)
    hass.states.async_set(
        "sensor.living_t", "24", {"unit_of_measurement": "°C", "state_class": "measurement"}
    )
    hass.states.async_set(
        "sensor.dining_t", "22", {"unit_of_measurement": "°C", "state_class": "measurement"}
    )
    async_import_statistics(
        hass, metadata("sensor.living_t"), rows(lambda h: 20.0 if h < 12 else 24.0)
    )
    async_import_statistics(hass, metadata("sensor.dining_t"), rows(lambda h: 22.0))
    await async_wait_recording_done(hass)
    entry = MockConfigEntry(
        domain=DOMAIN,
        title="Flat",
        unique_id="custom:flat",
        data={CONF_HOME: HOME_CUSTOM, CONF_BUNDLE_PATH: "flat"},
        options={
            CONF_BINDINGS: {
                "living": {"temperature": "sensor.living_t"},
                "dining": {"temperature": "sensor.dining_t"},
            }
        },
    )
    entry.add_to_hass(hass)
    assert await hass.config_entries.async_setup(entry.entry_id)
    await hass.async_block_till_done()
    return entry


async def test_series_command_answers_the_home_history(
    hass: HomeAssistant, home: MockConfigEntry, hass_ws_client: Any
) -> None:
    client = await hass_ws_client(hass)
    await client.send_json_auto_id(
        {
            "type": "roomcanvas/series",
            "start": START.isoformat(),
            "end": NOW.isoformat(),
            "resolution": "hour",
            "quantities": ["temperature"],
        }
    )
    reply = await client.receive_json()
    assert reply["success"], reply
    result = reply["result"]
    roles = result["entities"]
    assert roles["sensors"] == {
        "living": {"temperature": "sensor.living_t"},
        "dining": {"temperature": "sensor.dining_t"},
    }
    assert set(roles["rooms"]) == {r["id"] for r in home.runtime_data.bundle.rooms}
    living = result["series"]["sensor.living_t"]
    assert living["value"] == [20.0] * 12 + [24.0] * 12
    assert living["start"][0] == START.timestamp()
    assert living["unit_of_measurement"] == "°C"
    assert result["series"][roles["rooms"]["living"]["temperature"]]["unit_of_measurement"] == "°C"

    await client.send_json_auto_id(
        {"type": "roomcanvas/series", "start": "yesterday", "resolution": "hour"}
    )
    reply = await client.receive_json()
    assert not reply["success"]
    assert reply["error"]["code"] == "invalid_request"
    assert "start" in reply["error"]["message"]


async def test_query_share_of_a_room_above_a_value(
    hass: HomeAssistant, home: MockConfigEntry
) -> None:
    response = await hass.services.async_call(
        DOMAIN,
        "query",
        {
            "room": "living",
            "above": 21.0,
            "hours": 24,
            "resolution": "hour",
            "include_sources": True,
        },
        blocking=True,
        return_response=True,
    )
    assert response is not None
    # The living room's mean: (20 + 22) / 2 = 21 (not above) for 12 hours, then 23 for 12.
    assert response["share_above"]["share_above"] == pytest.approx(0.5)
    assert response["share_above"]["buckets"] == 24
    assert response["share_above"]["interpolated"] is False
    assert set(response["series"]) >= {"sensor.living_t", "sensor.dining_t"}
    assert list(response["entities"]["rooms"]) == ["living"]


async def test_query_errors_are_named(hass: HomeAssistant, home: MockConfigEntry) -> None:
    with pytest.raises(ServiceValidationError) as caught:
        await hass.services.async_call(
            DOMAIN, "query", {"room": "garage"}, blocking=True, return_response=True
        )
    assert caught.value.translation_key == "unknown_room"
    with pytest.raises(ServiceValidationError) as caught:
        await hass.services.async_call(
            DOMAIN,
            "query",
            {"hours": 24 * 3000, "resolution": "5minute"},
            blocking=True,
            return_response=True,
        )
    assert caught.value.translation_key == "too_many_points"
    with pytest.raises(ServiceValidationError) as caught:
        await hass.services.async_call(
            DOMAIN, "query", {"config_entry_id": "nope"}, blocking=True, return_response=True
        )
    assert caught.value.translation_key == "no_entry"


async def test_series_command_answers_each_rooms_share_above_or_below_a_threshold(
    hass: HomeAssistant, home: MockConfigEntry, hass_ws_client: Any
) -> None:
    client = await hass_ws_client(hass)
    request = {
        "type": "roomcanvas/series",
        "start": START.isoformat(),
        "end": NOW.isoformat(),
        "resolution": "hour",
        "quantities": ["temperature"],
    }
    await client.send_json_auto_id({**request, "threshold": {"value": 21.5}})
    reply = await client.receive_json()
    assert reply["success"], reply
    result = reply["result"]
    assert result["threshold"] == {"value": 21.5, "quantity": "temperature", "direction": "above"}
    shares = result["shares"]
    assert list(shares) == [r["id"] for r in home.runtime_data.bundle.rooms]
    # The living room's mean: 21 for 12 hours, then 23 for 12 (see the action's test).
    assert shares["living"] == pytest.approx(0.5)
    # Rooms without a bound sensor and without history have no share.
    assert all(v is None for k, v in shares.items() if k != "living")
    # The same share as the action gives for one room, from the same code.
    response = await hass.services.async_call(
        DOMAIN,
        "query",
        {"room": "living", "above": 21.5, "hours": 24, "resolution": "hour"},
        blocking=True,
        return_response=True,
    )
    assert response is not None
    assert response["share_above"]["share_above"] == shares["living"]
    assert result["series"]["sensor.living_t"]["value"] == [20.0] * 12 + [24.0] * 12

    await client.send_json_auto_id(
        {**request, "threshold": {"value": 22.5, "direction": "below", "quantity": "temperature"}}
    )
    reply = await client.receive_json()
    assert reply["success"], reply
    assert reply["result"]["shares"]["living"] == pytest.approx(0.5)
    await client.send_json_auto_id({**request, "threshold": {"value": 20.0, "direction": "below"}})
    reply = await client.receive_json()
    assert reply["result"]["shares"]["living"] == pytest.approx(0.0)

    await client.send_json_auto_id({**request, "threshold": {"value": 20.0, "direction": "up"}})
    reply = await client.receive_json()
    assert not reply["success"]
    assert reply["error"]["code"] == "invalid_format"


async def test_history_replays_open_windows_by_the_same_rule(
    hass: HomeAssistant,
    make_bundle: Callable[..., Path],
    freezer: FrozenDateTimeFactory,
) -> None:
    # The example home with distance volumes; the kitchen's window open in the second hour only.
    start = NOW - timedelta(hours=3)
    freezer.move_to(start)
    make_bundle("example-copy")
    temperature = {"unit_of_measurement": "°C", "device_class": "temperature"}
    for sensor in ("hall", "living", "kitchen", "bedroom"):
        hass.states.async_set(f"sensor.{sensor}_t", "20.0", temperature)
    hass.states.async_set("sensor.balcony_t", "4.0", temperature)
    hass.states.async_set("binary_sensor.kitchen_window", "off")
    bindings = {s: {"temperature": f"sensor.{s}_t"} for s in ("hall", "living", "bedroom")}
    bindings["kitchen"] = {
        "temperature": "sensor.kitchen_t",
        "contact": "binary_sensor.kitchen_window",
    }
    bindings["balcony"] = {"temperature": "sensor.balcony_t"}
    entry = MockConfigEntry(
        domain=DOMAIN,
        title="Flat",
        unique_id="custom:flat",
        data={CONF_HOME: HOME_CUSTOM, CONF_BUNDLE_PATH: "example-copy"},
        options={CONF_BINDINGS: bindings, "stale_minutes": 0},
    )
    entry.add_to_hass(hass)
    assert await hass.config_entries.async_setup(entry.entry_id)
    await hass.async_block_till_done()
    await async_wait_recording_done(hass)
    for hour, contact in ((1, "on"), (2, "off")):
        freezer.move_to(start + timedelta(hours=hour))
        hass.states.async_set("binary_sensor.kitchen_window", contact)
        await hass.async_block_till_done()
        await async_wait_recording_done(hass)
    freezer.move_to(NOW)
    result = await hass.services.async_call(
        DOMAIN,
        "query",
        {"room": "kitchen", "above": 19.0, "hours": 3, "resolution": "hour"},
        blocking=True,
        return_response=True,
    )
    assert result is not None
    window = result["entities"]["rooms"]["kitchen"]["window"]
    # The room's window sensor: the share of each hour it was open.
    assert result["series"][window]["value"] == [0.0, 1.0, 0.0]
    # The kitchen's share above 19 °C: closed glass, then outdoor air, then glass again.
    aggregator = entry.runtime_data.runtime.aggregators["temperature"]
    values = dict.fromkeys(("hall", "living", "kitchen", "bedroom"), 20.0) | {"balcony": 4.0}
    closed = aggregator.share_above("kitchen", 19.0, values, 4.0)
    opened = aggregator.share_above(
        "kitchen", 19.0, values, 4.0, open_states={"kitchen-window": True}
    )
    assert closed is not None
    assert opened is not None
    assert opened < closed - 0.05
    share = result["share_above"]["share_above"]
    assert share == pytest.approx((2 * closed + opened) / 3, abs=1e-4)


@pytest.mark.parametrize(
    "data",
    [
        {"end": "0001-01-01T00:00:00"},
        {"start": "0001-01-01T00:00:00", "end": "9999-12-31T23:59:59"},
        {"end": "0001-01-01T00:30:00", "hours": 1},
    ],
    ids=["end-year-1", "year-1-to-9999", "start-before-year-1"],
)
async def test_query_dates_at_the_ends_of_the_calendar_get_a_named_error(
    hass: HomeAssistant, home: MockConfigEntry, data: dict[str, Any]
) -> None:
    with pytest.raises(ServiceValidationError) as caught:
        await hass.services.async_call(DOMAIN, "query", data, blocking=True, return_response=True)
    assert caught.value.translation_key is not None
    assert caught.value.translation_key != "unknown_error"


@pytest.mark.parametrize("above", ["nan", "inf", "-inf", float("nan")])
async def test_query_threshold_must_be_a_finite_number(
    hass: HomeAssistant, home: MockConfigEntry, above: object
) -> None:
    with pytest.raises(ServiceValidationError) as caught:
        await hass.services.async_call(
            DOMAIN,
            "query",
            {"room": "living", "above": above, "hours": 24},
            blocking=True,
            return_response=True,
        )
    assert caught.value.translation_key == "not_finite"
    assert caught.value.translation_placeholders == {"field": "above"}


async def test_query_years_accepted_by_the_schema_are_accepted_by_the_parser(
    hass: HomeAssistant, home: MockConfigEntry
) -> None:
    # The schema's last year is a year the history parser takes too.
    for year in (1970, 2200):
        response = await hass.services.async_call(
            DOMAIN, "query", {"hours": 24, "years": [year]}, blocking=True, return_response=True
        )
        assert response is not None
    with pytest.raises(vol.Invalid):
        await hass.services.async_call(
            DOMAIN, "query", {"hours": 24, "years": [2201]}, blocking=True, return_response=True
        )
