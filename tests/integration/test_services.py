"""The roomcanvas.configure_reporting action, on a real zigpy stack with a fake radio."""

from __future__ import annotations

import json
from collections.abc import Callable
from pathlib import Path
from unittest.mock import patch

import pytest
import yaml
from homeassistant.core import HomeAssistant
from homeassistant.exceptions import ServiceValidationError
from homeassistant.helpers import device_registry as dr
from homeassistant.helpers import entity_registry as er
from pytest_homeassistant_custom_component.common import MockConfigEntry
from zigpy.zcl import foundation

from custom_components.roomcanvas import services
from custom_components.roomcanvas.const import (
    CONF_BINDINGS,
    CONF_BUNDLE_PATH,
    CONF_HOME,
    CONF_ZIGBEE,
    DOMAIN,
    HOME_CUSTOM,
)

from .zigpy_fake import FakeControllerApplication, FakeDevice

LIVING = "00:15:8d:00:00:00:00:01"
KITCHEN = "00:15:8d:00:00:00:00:02"


def zha_sensor(hass: HomeAssistant, zha: MockConfigEntry, ieee: str, name: str, kind: str) -> str:
    device = dr.async_get(hass).async_get_or_create(
        config_entry_id=zha.entry_id, connections={("zigbee", ieee)}, name=name
    )
    entity = er.async_get(hass).async_get_or_create(
        "sensor", "zha", f"{ieee}-{kind}", device_id=device.id, original_device_class=kind
    )
    hass.states.async_set(entity.entity_id, "20", {"device_class": kind})
    return entity.entity_id


@pytest.fixture
async def home(hass: HomeAssistant, make_bundle: Callable[..., Path]) -> MockConfigEntry:
    make_bundle("flat")
    zha = MockConfigEntry(domain="zha")
    zha.add_to_hass(hass)
    living_t = zha_sensor(hass, zha, LIVING, "Aqara living", "temperature")
    living_h = zha_sensor(hass, zha, LIVING, "Aqara living", "humidity")
    kitchen_t = zha_sensor(hass, zha, KITCHEN, "Kitchen thermometer", "temperature")
    hass.states.async_set("sensor.wifi_t", "20", {"device_class": "temperature"})
    entry = MockConfigEntry(
        domain=DOMAIN,
        unique_id="custom:flat",
        data={CONF_HOME: HOME_CUSTOM, CONF_BUNDLE_PATH: "flat"},
        options={
            CONF_BINDINGS: {
                "living": {"temperature": living_t, "humidity": living_h},
                "kitchen": {"temperature": kitchen_t},
                "hall": {"temperature": "sensor.wifi_t"},
            },
            CONF_ZIGBEE: {living_t: LIVING, kitchen_t: KITCHEN},
        },
    )
    entry.add_to_hass(hass)
    assert await hass.config_entries.async_setup(entry.entry_id)
    await hass.async_block_till_done()
    return entry


async def test_reporting_is_configured_on_bound_zigbee_sensors(
    hass: HomeAssistant, home: MockConfigEntry
) -> None:
    devices = [
        FakeDevice(
            LIVING, 0x1001, {0x0402: foundation.Status.SUCCESS, 0x0405: foundation.Status.SUCCESS}
        ),
        FakeDevice(KITCHEN, 0x1002, {0x0402: foundation.Status.UNSUPPORTED_ATTRIBUTE}),
    ]
    app = FakeControllerApplication(devices)
    hass.config.components.add("zha")
    with patch(
        "custom_components.roomcanvas.services.configure_reporting.zigbee_application",
        return_value=app,
    ):
        response = await hass.services.async_call(
            DOMAIN,
            "configure_reporting",
            {"min_interval": 30, "max_interval": 600, "temperature_change": 0.2},
            blocking=True,
            return_response=True,
        )
    assert response == {
        "devices": {
            LIVING: {
                "name": "Aqara living",
                "quantities": {"humidity": "success", "temperature": "success"},
            },
            KITCHEN: {
                "name": "Kitchen thermometer",
                "quantities": {"temperature": "unsupported_attribute"},
            },
        }
    }
    living_requests = {cluster: records[0] for cluster, records in devices[0].requests}
    assert living_requests[0x0402].reportable_change == 20
    assert (living_requests[0x0402].min_interval, living_requests[0x0402].max_interval) == (30, 600)


async def test_without_zha_the_action_says_so(hass: HomeAssistant, home: MockConfigEntry) -> None:
    with pytest.raises(ServiceValidationError) as caught:
        await hass.services.async_call(
            DOMAIN, "configure_reporting", {}, blocking=True, return_response=True
        )
    assert caught.value.translation_key == "zha_not_loaded"
    # ZHA marked loaded, but its gateway cannot be reached: the same clear error.
    hass.config.components.add("zha")
    with pytest.raises(ServiceValidationError) as caught:
        await hass.services.async_call(
            DOMAIN, "configure_reporting", {}, blocking=True, return_response=True
        )
    assert caught.value.translation_key == "zha_not_loaded"


async def test_unknown_home_and_bad_settings(hass: HomeAssistant, home: MockConfigEntry) -> None:
    with pytest.raises(ServiceValidationError) as caught:
        await hass.services.async_call(
            DOMAIN,
            "configure_reporting",
            {"config_entry_id": "nope"},
            blocking=True,
            return_response=True,
        )
    assert caught.value.translation_key == "no_entry"
    hass.config.components.add("zha")
    with (
        patch(
            "custom_components.roomcanvas.services.configure_reporting.zigbee_application",
            return_value=object(),
        ),
        pytest.raises(ServiceValidationError) as caught,
    ):
        await hass.services.async_call(
            DOMAIN,
            "configure_reporting",
            {"min_interval": 900, "max_interval": 60},
            blocking=True,
            return_response=True,
        )
    assert caught.value.translation_key == "invalid_reporting"


def test_every_action_is_described_translated_and_has_an_icon() -> None:
    """services.yaml, translations and icons name each action's fields as its schema does."""
    folder = Path(services.__file__).parent.parent
    described = yaml.safe_load((folder / "services.yaml").read_text(encoding="utf-8"))
    strings = json.loads((folder / "translations" / "en.json").read_text(encoding="utf-8"))
    icons = json.loads((folder / "icons.json").read_text(encoding="utf-8"))
    schemas = {
        services.SERVICE_CONFIGURE_REPORTING: services.CONFIGURE_REPORTING_SCHEMA,
        services.SERVICE_QUERY: services.QUERY_SCHEMA,
        services.SERVICE_CALIBRATE: services.CALIBRATE_SCHEMA,
        services.SERVICE_CANCEL_CALIBRATION: services.CANCEL_CALIBRATION_SCHEMA,
    }
    assert set(described) == set(schemas) == set(strings["services"]) == set(icons["services"])
    for action, schema in schemas.items():
        fields = {str(key) for key in schema.schema}
        assert set(described[action]["fields"]) == fields, action
        translated = strings["services"][action]
        assert translated["name"] and translated["description"], action
        assert set(translated["fields"]) == fields, action
        for key in schema.schema:
            default = getattr(key, "default", None)
            if callable(default) and "default" in described[action]["fields"][str(key)]:
                assert described[action]["fields"][str(key)]["default"] == default(), (action, key)
