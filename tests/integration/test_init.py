"""Setting up and unloading a config entry."""

from __future__ import annotations

import shutil
from collections.abc import Callable
from pathlib import Path

from homeassistant.config_entries import ConfigEntryState
from homeassistant.core import HomeAssistant
from homeassistant.helpers import issue_registry as ir
from homeassistant.helpers.translation import async_get_translations
from pytest_homeassistant_custom_component.common import MockConfigEntry

from custom_components.roomcanvas.const import CONF_BUNDLE_PATH, CONF_HOME, DOMAIN, HOME_CUSTOM

from .bundles import replace_file


def custom_entry(bundle_path: str) -> MockConfigEntry:
    return MockConfigEntry(
        domain=DOMAIN,
        unique_id=f"custom:{bundle_path}",
        data={CONF_HOME: HOME_CUSTOM, CONF_BUNDLE_PATH: bundle_path},
    )


async def test_setup_and_unload(hass: HomeAssistant, make_bundle: Callable[..., Path]) -> None:
    bundle = make_bundle("flat")
    entry = custom_entry("flat")
    entry.add_to_hass(hass)

    assert await hass.config_entries.async_setup(entry.entry_id)
    await hass.async_block_till_done()
    assert entry.state is ConfigEntryState.LOADED
    assert entry.runtime_data.bundle_dir == bundle.resolve()

    assert await hass.config_entries.async_unload(entry.entry_id)
    await hass.async_block_till_done()
    assert entry.state is ConfigEntryState.NOT_LOADED


async def test_missing_bundle_retries_setup(hass: HomeAssistant, config_dir: Path) -> None:
    entry = custom_entry("gone")
    entry.add_to_hass(hass)
    assert not await hass.config_entries.async_setup(entry.entry_id)
    await hass.async_block_till_done()
    assert entry.state is ConfigEntryState.SETUP_RETRY
    assert "cannot be read" in (entry.reason or "")
    # Told once, as the entry's reason: no repair issue besides.
    assert ir.async_get(hass).issues == {}


async def test_a_bundle_damaged_after_set_up_fails_it_with_one_repair_issue_until_fixed(
    hass: HomeAssistant, make_bundle: Callable[..., Path]
) -> None:
    bundle = make_bundle("flat")
    entry = custom_entry("flat")
    entry.add_to_hass(hass)
    assert await hass.config_entries.async_setup(entry.entry_id)
    await hass.async_block_till_done()
    assert entry.state is ConfigEntryState.LOADED

    # A distance image cut short, its size and hash rewritten: only decoding finds it.
    image = "distances-hall.png"
    original = (bundle / image).read_bytes()
    replace_file(bundle, image, original[: len(original) // 2])
    translations = await async_get_translations(hass, "en", "issues", [DOMAIN])
    for _ in range(2):  # two reloads: still one issue, replaced
        assert not await hass.config_entries.async_reload(entry.entry_id)
        await hass.async_block_till_done()
        assert entry.state is ConfigEntryState.SETUP_ERROR
        assert entry.reason is not None
        assert entry.reason.startswith("The home's bundle cannot be used: ")
        assert image in entry.reason
        issues = [i for (domain, _), i in ir.async_get(hass).issues.items() if domain == DOMAIN]
        assert len(issues) == 1
        issue = issues[0]
        assert issue.issue_id == f"bundle_{entry.entry_id}"
        assert issue.severity is ir.IssueSeverity.ERROR
        assert issue.translation_key == "bundle_invalid"
        placeholders = issue.translation_placeholders or {}
        assert Path(placeholders["file"]).parts[-2:] == ("flat", image)
        assert "cannot be decoded as a PNG image" in placeholders["detail"]
        # The issue's text is translated, with every placeholder it uses given.
        for part in ("title", "description"):
            text = translations[f"component.{DOMAIN}.issues.bundle_invalid.{part}"]
            assert text.format(**placeholders)
        assert placeholders["file"] in translations[
            f"component.{DOMAIN}.issues.bundle_invalid.description"
        ].format(**placeholders)

    # Fixed: the entry sets up and the issue goes.
    replace_file(bundle, image, original)
    assert await hass.config_entries.async_reload(entry.entry_id)
    await hass.async_block_till_done()
    assert entry.state is ConfigEntryState.LOADED
    assert ir.async_get(hass).async_get_issue(DOMAIN, f"bundle_{entry.entry_id}") is None


async def test_a_bundle_that_is_gone_takes_the_issue_of_its_damage_along(
    hass: HomeAssistant, make_bundle: Callable[..., Path]
) -> None:
    bundle = make_bundle("flat")
    (bundle / "model.glb").write_bytes(b"damaged")
    entry = custom_entry("flat")
    entry.add_to_hass(hass)
    assert not await hass.config_entries.async_setup(entry.entry_id)
    assert ir.async_get(hass).async_get_issue(DOMAIN, f"bundle_{entry.entry_id}") is not None
    # The folder is gone (a share not mounted): set-up retries, the reason says why.
    shutil.rmtree(bundle)
    assert not await hass.config_entries.async_reload(entry.entry_id)
    assert entry.state is ConfigEntryState.SETUP_RETRY
    assert ir.async_get(hass).async_get_issue(DOMAIN, f"bundle_{entry.entry_id}") is None
    # Removing the entry removes any issue of it.
    assert await hass.config_entries.async_remove(entry.entry_id)
    assert ir.async_get(hass).issues == {}
