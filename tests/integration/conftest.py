"""Fixtures for the integration's tests, which run against a real Home Assistant core."""

from __future__ import annotations

import json
import shutil
from collections.abc import Callable, Iterator
from pathlib import Path

import pytest
from freezegun.api import FrozenDateTimeFactory
from homeassistant.core import HomeAssistant
from pytest_homeassistant_custom_component.common import MockConfigEntry

from custom_components.roomcanvas.const import CONF_HOME, CONF_SIMULATED, DOMAIN, HOME_EXAMPLE


@pytest.fixture(autouse=True)
def auto_enable_custom_integrations(enable_custom_integrations: None) -> None:
    """Let Home Assistant load the integration from custom_components/."""


@pytest.fixture(autouse=True)
def no_deprecated_use(caplog: pytest.LogCaptureFixture) -> Iterator[None]:
    """Fail a test in which Home Assistant reports deprecated API use by the integration."""
    yield
    reports = [
        record.getMessage()
        for when in ("setup", "call")
        for record in caplog.get_records(when)
        if record.getMessage().startswith("Detected that custom integration 'roomcanvas'")
    ]
    assert not reports, reports


@pytest.fixture
def config_dir(hass: HomeAssistant, tmp_path: Path) -> Path:
    """Give the test's Home Assistant a configuration folder of its own."""
    hass.config.config_dir = str(tmp_path / "config")
    Path(hass.config.config_dir).mkdir()
    return Path(hass.config.config_dir)


EXAMPLE_BUNDLE = Path(__file__).resolve().parents[2] / "custom_components/roomcanvas/example"


@pytest.fixture
def bundle_copy(tmp_path: Path) -> Path:
    """A copy of the example bundle to change (outside any Home Assistant configuration)."""
    target = tmp_path / "bundle"
    shutil.copytree(EXAMPLE_BUNDLE, target)
    return target


def strip_distances(bundle: Path) -> None:
    """Turn a bundle into one without distance volumes (rooms then take their sensors' mean)."""
    manifest = bundle / "bundle.json"
    document = json.loads(manifest.read_text(encoding="utf-8"))
    for name in [n for n in document["files"] if n.endswith(".png")]:
        del document["files"][name]
        (bundle / name).unlink()
    document["distance_volumes"] = None
    manifest.write_text(json.dumps(document), encoding="utf-8")


@pytest.fixture
def make_bundle(config_dir: Path) -> Callable[..., Path]:
    """Return a function that copies the example bundle to ``<config>/roomcanvas/<name>``.

    ``distances=False`` leaves the distance volumes out.
    """

    def make(name: str, *, distances: bool = True) -> Path:
        target = config_dir / "roomcanvas" / name
        shutil.copytree(EXAMPLE_BUNDLE, target)
        if not distances:
            strip_distances(target)
        return target

    return make


async def setup_simulated_example(
    hass: HomeAssistant, freezer: FrozenDateTimeFactory, moment: str
) -> MockConfigEntry:
    """Set up the example home with simulated sensors in Berlin, with the clock at ``moment``."""
    await hass.config.async_set_time_zone("Europe/Berlin")
    freezer.move_to(moment)
    entry = MockConfigEntry(
        domain=DOMAIN,
        title="Example home",
        unique_id=HOME_EXAMPLE,
        data={CONF_HOME: HOME_EXAMPLE},
        options={CONF_SIMULATED: True},
    )
    entry.add_to_hass(hass)
    assert await hass.config_entries.async_setup(entry.entry_id)
    return entry
