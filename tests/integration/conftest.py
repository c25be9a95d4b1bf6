"""Fixtures for the integration's tests, which run against a real Home Assistant core."""

from __future__ import annotations

import shutil
from collections.abc import Callable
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


EXAMPLE_BUNDLE = Path(__file__).resolve().parents[2] / "custom_components/roomcanvas/example"


@pytest.fixture
def make_bundle(config_dir: Path) -> Callable[[str], Path]:
    """Return a function that copies the example bundle to ``<config>/roomcanvas/<name>``."""

    def make(name: str) -> Path:
        target = config_dir / "roomcanvas" / name
        shutil.copytree(EXAMPLE_BUNDLE, target)
        return target

    return make
