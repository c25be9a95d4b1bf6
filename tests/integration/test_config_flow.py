"""The config flow: choosing a home creates one entry per bundle."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from unittest.mock import patch

import pytest
from homeassistant import config_entries
from homeassistant.core import HomeAssistant
from homeassistant.data_entry_flow import FlowResultType
from pytest_homeassistant_custom_component.common import MockConfigEntry

from custom_components.roomcanvas.const import (
    CONF_BUNDLE_PATH,
    CONF_HOME,
    DOMAIN,
    HOME_CUSTOM,
    HOME_EXAMPLE,
)

from .conftest import EXAMPLE_BUNDLE


@pytest.fixture
def example_bundle() -> Path:
    """The built-in example home's bundle, committed with the integration."""
    return EXAMPLE_BUNDLE.resolve()


async def test_user_step_shows_home_choice(hass: HomeAssistant) -> None:
    result = await hass.config_entries.flow.async_init(
        DOMAIN, context={"source": config_entries.SOURCE_USER}
    )
    assert result["type"] is FlowResultType.FORM
    assert result["step_id"] == "user"
    assert result["errors"] == {}


async def test_example_home_creates_entry(hass: HomeAssistant, example_bundle: Path) -> None:
    result = await hass.config_entries.flow.async_init(
        DOMAIN, context={"source": config_entries.SOURCE_USER}
    )
    result = await hass.config_entries.flow.async_configure(
        result["flow_id"], {CONF_HOME: HOME_EXAMPLE}
    )
    assert result["type"] is FlowResultType.CREATE_ENTRY
    assert result["title"] == "Example home"
    assert result["data"] == {CONF_HOME: HOME_EXAMPLE}
    entry = result["result"]
    assert entry.unique_id == HOME_EXAMPLE
    await hass.async_block_till_done()
    assert entry.state is config_entries.ConfigEntryState.LOADED
    assert entry.runtime_data.bundle_dir == example_bundle


async def test_example_home_only_once(hass: HomeAssistant, example_bundle: Path) -> None:
    MockConfigEntry(
        domain=DOMAIN, unique_id=HOME_EXAMPLE, data={CONF_HOME: HOME_EXAMPLE}
    ).add_to_hass(hass)
    result = await hass.config_entries.flow.async_init(
        DOMAIN, context={"source": config_entries.SOURCE_USER}
    )
    result = await hass.config_entries.flow.async_configure(
        result["flow_id"], {CONF_HOME: HOME_EXAMPLE}
    )
    assert result["type"] is FlowResultType.ABORT
    assert result["reason"] == "already_configured"


async def test_missing_example_bundle_is_a_form_error(hass: HomeAssistant, tmp_path: Path) -> None:
    with patch(
        "custom_components.roomcanvas.bundle_location.EXAMPLE_BUNDLE_DIR", tmp_path / "missing"
    ):
        result = await hass.config_entries.flow.async_init(
            DOMAIN, context={"source": config_entries.SOURCE_USER}
        )
        result = await hass.config_entries.flow.async_configure(
            result["flow_id"], {CONF_HOME: HOME_EXAMPLE}
        )
    assert result["type"] is FlowResultType.FORM
    assert result["step_id"] == "user"
    assert result["errors"] == {"base": "bundle_not_found"}
    assert "missing" in result["description_placeholders"]["detail"]


async def test_custom_bundle_creates_entry(
    hass: HomeAssistant, make_bundle: Callable[[str], Path]
) -> None:
    make_bundle("flat")
    result = await hass.config_entries.flow.async_init(
        DOMAIN, context={"source": config_entries.SOURCE_USER}
    )
    result = await hass.config_entries.flow.async_configure(
        result["flow_id"], {CONF_HOME: HOME_CUSTOM}
    )
    assert result["type"] is FlowResultType.FORM
    assert result["step_id"] == "custom"
    result = await hass.config_entries.flow.async_configure(
        result["flow_id"], {CONF_BUNDLE_PATH: " flat "}
    )
    assert result["type"] is FlowResultType.CREATE_ENTRY
    assert result["title"] == "Altbau flat, Brandenburger Vorstadt, Potsdam"
    assert result["data"] == {CONF_HOME: HOME_CUSTOM, CONF_BUNDLE_PATH: "flat"}
    assert result["result"].unique_id == "custom:flat"


@pytest.mark.parametrize(
    ("bundle_path", "error"),
    [
        ("nothing-here", "bundle_not_found"),
        ("../../etc", "bundle_path_outside"),
        ("   ", "bundle_path_required"),
        ("no-manifest", "bundle_not_found"),
    ],
)
async def test_custom_bundle_errors_keep_the_form(
    hass: HomeAssistant, config_dir: Path, bundle_path: str, error: str
) -> None:
    (config_dir / "roomcanvas" / "no-manifest").mkdir(parents=True)
    result = await hass.config_entries.flow.async_init(
        DOMAIN, context={"source": config_entries.SOURCE_USER}
    )
    result = await hass.config_entries.flow.async_configure(
        result["flow_id"], {CONF_HOME: HOME_CUSTOM}
    )
    result = await hass.config_entries.flow.async_configure(
        result["flow_id"], {CONF_BUNDLE_PATH: bundle_path}
    )
    assert result["type"] is FlowResultType.FORM
    assert result["step_id"] == "custom"
    assert result["errors"] == {"base": error}
    # The form keeps what the user typed, so nothing they entered is lost.
    suggested = {
        str(key): key.description["suggested_value"] for key in result["data_schema"].schema
    }
    assert suggested == {CONF_BUNDLE_PATH: bundle_path}
