"""Fixtures for the integration's tests, which run against a real Home Assistant core."""

from __future__ import annotations

from pathlib import Path

import pytest
from homeassistant.core import HomeAssistant


@pytest.fixture(autouse=True)
def auto_enable_custom_integrations(enable_custom_integrations: None) -> None:
    """Let Home Assistant load the integration from custom_components/."""


@pytest.fixture
def config_dir(hass: HomeAssistant, tmp_path: Path) -> Path:
    """Give the test's Home Assistant a configuration folder of its own."""
    hass.config.config_dir = str(tmp_path / "config")
    Path(hass.config.config_dir).mkdir()
    return Path(hass.config.config_dir)
