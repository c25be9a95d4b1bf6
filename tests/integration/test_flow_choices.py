"""What the flows offer: the bundle folders found, never RoomCanvas's own entities as sources."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

from homeassistant import config_entries
from homeassistant.core import HomeAssistant
from homeassistant.data_entry_flow import FlowResultType
from homeassistant.helpers import entity_registry as er
from pytest_homeassistant_custom_component.common import MockConfigEntry

from custom_components.roomcanvas.bundle_location import FoundBundle, find_bundles
from custom_components.roomcanvas.const import (
    CONF_BUNDLE_PATH,
    CONF_HOME,
    CONF_SIMULATED,
    DOMAIN,
    HOME_CUSTOM,
    HOME_EXAMPLE,
)

from .flows import walk_sensor_steps


def field(result: Any, name: str) -> Any:
    """The selector of the form field ``name``."""
    return next(sel for key, sel in result["data_schema"].schema.items() if str(key) == name)


def suggested(result: Any, name: str) -> Any:
    key = next(key for key in result["data_schema"].schema if str(key) == name)
    return (key.description or {}).get("suggested_value")


async def custom_step(hass: HomeAssistant) -> Any:
    result = await hass.config_entries.flow.async_init(
        DOMAIN, context={"source": config_entries.SOURCE_USER}
    )
    return await hass.config_entries.flow.async_configure(
        result["flow_id"], {CONF_HOME: HOME_CUSTOM}
    )


def test_bundles_are_found_under_the_roomcanvas_folder(
    config_dir: Path, make_bundle: Callable[..., Path], tmp_path: Path
) -> None:
    make_bundle("flat")
    make_bundle("homes/cottage")
    (config_dir / "roomcanvas" / "notes").mkdir()
    (config_dir / "roomcanvas" / "broken").mkdir()
    (config_dir / "roomcanvas" / "broken" / "bundle.json").write_text("{not json")
    # A link to a bundle outside the folder is not offered.
    outside = tmp_path / "elsewhere"
    outside.mkdir()
    (outside / "bundle.json").write_text('{"name": "Elsewhere"}')
    (config_dir / "roomcanvas" / "link").symlink_to(outside)

    found = find_bundles(config_dir, 4_000_000)
    name = "Altbau flat, Brandenburger Vorstadt, Potsdam"
    assert found == [
        FoundBundle("broken", None),
        FoundBundle("flat", name),
        FoundBundle("homes/cottage", name),
    ]
    assert found[1].label == f"flat ({name})"
    assert found[0].label == "broken"
    # A manifest too large to be a bundle is offered by its folder alone.
    assert find_bundles(config_dir, 10)[1] == FoundBundle("flat", None)
    assert find_bundles(tmp_path / "no-config", 4_000_000) == []


async def test_the_custom_step_offers_the_bundle_folders_found(
    hass: HomeAssistant, make_bundle: Callable[..., Path]
) -> None:
    # None found: the folder is typed.
    result = await custom_step(hass)
    assert result["step_id"] == "custom"
    assert "select" not in field(result, CONF_BUNDLE_PATH).serialize()["selector"]

    # One found: chosen already.
    make_bundle("flat")
    result = await custom_step(hass)
    selector = field(result, CONF_BUNDLE_PATH).serialize()["selector"]["select"]
    assert [o["value"] for o in selector["options"]] == ["flat"]
    assert selector["custom_value"] is True
    assert suggested(result, CONF_BUNDLE_PATH) == "flat"

    # Several: offered by folder and home name, none chosen; another path can still be typed.
    make_bundle("second")
    result = await custom_step(hass)
    selector = field(result, CONF_BUNDLE_PATH).serialize()["selector"]["select"]
    assert [o["value"] for o in selector["options"]] == ["flat", "second"]
    assert selector["options"][0]["label"].startswith("flat (Altbau flat")
    assert suggested(result, CONF_BUNDLE_PATH) is None
    result = await hass.config_entries.flow.async_configure(
        result["flow_id"], {CONF_BUNDLE_PATH: "second"}
    )
    assert result["step_id"] == "sensor"


async def test_roomcanvas_entities_are_never_offered_as_sources(
    hass: HomeAssistant, make_bundle: Callable[..., Path]
) -> None:
    example = MockConfigEntry(
        domain=DOMAIN,
        title="Example home",
        unique_id=HOME_EXAMPLE,
        data={CONF_HOME: HOME_EXAMPLE},
        options={CONF_SIMULATED: True, "bindings": {}, "outdoor": []},
    )
    example.add_to_hass(hass)
    assert await hass.config_entries.async_setup(example.entry_id)
    await hass.async_block_till_done()
    own = {
        e.entity_id for e in er.async_entries_for_config_entry(er.async_get(hass), example.entry_id)
    }
    own_rooms = {e for e in own if e.endswith("_temperature") and e.startswith("sensor.")}
    assert own_rooms, "the example home has room entities"

    make_bundle("flat")
    result = await custom_step(hass)
    result = await hass.config_entries.flow.async_configure(
        result["flow_id"], {CONF_BUNDLE_PATH: "flat"}
    )
    result, seen = await walk_sensor_steps(hass, result, {})
    for step in seen:
        for excluded in step["excluded"].values():
            assert own_rooms <= set(excluded)
        # Nor are they suggested.
        assert not set(step["suggested"].values()) & own
    assert result["step_id"] == "outdoor"
    outdoor = field(result, "outdoor_sensors").serialize()["selector"]["entity"]
    assert own_rooms <= set(outdoor["exclude_entities"])
    result = await hass.config_entries.flow.async_configure(
        result["flow_id"], {"outdoor_priority": "sensors"}
    )
    assert result["type"] is FlowResultType.CREATE_ENTRY
