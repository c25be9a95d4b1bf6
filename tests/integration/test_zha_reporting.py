"""Configuring ZCL attribute reporting through a real zigpy stack with a fake radio."""

from __future__ import annotations

import pytest
import zigpy.device
from zigpy.zcl import foundation

from custom_components.roomcanvas.zha_reporting import (
    ReportingSettings,
    ReportingTarget,
    async_configure_reporting,
)

from .zigpy_fake import FakeControllerApplication, FakeDevice

TEMPERATURE, HUMIDITY, PRESSURE = 0x0402, 0x0405, 0x0403
GOOD = "00:11:22:33:44:55:66:01"
PARTLY = "00:11:22:33:44:55:66:02"
ASLEEP = "00:11:22:33:44:55:66:03"
THERMOMETER = "00:11:22:33:44:55:66:04"


@pytest.fixture
def devices() -> list[FakeDevice]:
    return [
        FakeDevice(
            GOOD,
            0x1001,
            {
                TEMPERATURE: foundation.Status.SUCCESS,
                HUMIDITY: foundation.Status.SUCCESS,
                PRESSURE: foundation.Status.SUCCESS,
            },
        ),
        FakeDevice(
            PARTLY,
            0x1002,
            {
                TEMPERATURE: foundation.Status.SUCCESS,
                HUMIDITY: foundation.Status.UNREPORTABLE_ATTRIBUTE,
            },
        ),
        FakeDevice(ASLEEP, 0x1003, {TEMPERATURE: None}),
        FakeDevice(THERMOMETER, 0x1004, {TEMPERATURE: foundation.Status.SUCCESS}),
    ]


async def test_reporting_is_configured_with_the_zcl_units(devices: list[FakeDevice]) -> None:
    app = FakeControllerApplication(devices)
    settings = ReportingSettings(
        min_interval=5,
        max_interval=600,
        temperature_change=0.2,
        humidity_change=2,
        pressure_change=0.5,
    )
    result = await async_configure_reporting(
        app,
        [
            ReportingTarget(
                GOOD, "Living room sensor", frozenset({"temperature", "humidity", "pressure"})
            )
        ],
        settings,
    )
    assert result == {
        GOOD: {
            "name": "Living room sensor",
            "quantities": {"humidity": "success", "pressure": "success", "temperature": "success"},
        }
    }
    sent = {cluster: records[0] for cluster, records in devices[0].requests}
    assert sent.keys() == {TEMPERATURE, HUMIDITY, PRESSURE}
    for record in sent.values():
        assert record.attrid == 0x0000
        assert (record.min_interval, record.max_interval) == (5, 600)
    # 0.2 K in 0.01 °C, 2 % in 0.01 %, 0.5 hPa rounded to the cluster's 1 hPa (at least 1).
    assert sent[TEMPERATURE].reportable_change == 20
    assert sent[HUMIDITY].reportable_change == 200
    assert sent[PRESSURE].reportable_change == 1


async def test_each_device_and_quantity_says_what_happened(
    devices: list[FakeDevice], monkeypatch: pytest.MonkeyPatch
) -> None:
    # A sleeping device does not answer; do not wait zigpy's full 30 s for it.
    monkeypatch.setattr(zigpy.device, "APS_REPLY_TIMEOUT_EXTENDED", 0.2)
    app = FakeControllerApplication(devices)
    result = await async_configure_reporting(
        app,
        [
            ReportingTarget(PARTLY, "Bathroom", frozenset({"temperature", "humidity"})),
            ReportingTarget(ASLEEP, "Balcony", frozenset({"temperature"})),
            ReportingTarget(THERMOMETER, "Hall", frozenset({"temperature", "humidity", "contact"})),
            ReportingTarget("00:11:22:33:44:55:66:99", "Gone", frozenset({"temperature"})),
        ],
        ReportingSettings(),
    )
    assert result[PARTLY]["quantities"] == {
        "humidity": "unreportable_attribute",
        "temperature": "success",
    }
    # zigpy gives up with a TimeoutError that has no message: its kind is named instead.
    assert result[ASLEEP]["quantities"] == {"temperature": "error: TimeoutError"}
    # Contact sensors have nothing to configure; a missing cluster is named.
    assert result[THERMOMETER]["quantities"] == {"humidity": "no_cluster", "temperature": "success"}
    assert result["00:11:22:33:44:55:66:99"] == {
        "name": "Gone",
        "quantities": {},
        "error": "not_in_network",
    }


@pytest.mark.parametrize(
    ("changes", "message"),
    [
        ({"min_interval": -1}, "min_interval"),
        ({"max_interval": 0}, "max_interval"),
        ({"max_interval": 70000}, "max_interval"),
        ({"min_interval": 600, "max_interval": 60}, "shorter than min_interval"),
        ({"temperature_change": 0}, "temperature_change"),
        ({"humidity_change": -1}, "humidity_change"),
    ],
)
def test_settings_a_device_cannot_take_are_refused(changes: dict[str, float], message: str) -> None:
    with pytest.raises(ValueError, match=message):
        ReportingSettings(**changes)  # type: ignore[arg-type]
