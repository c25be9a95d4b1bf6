"""The card's JavaScript is served, and registered as a dashboard resource exactly once."""

from __future__ import annotations

import gzip
from collections.abc import Callable
from pathlib import Path
from typing import Any
from unittest.mock import patch

import pytest
from homeassistant.components.lovelace import const as lovelace_const
from homeassistant.components.lovelace.const import LOVELACE_DATA
from homeassistant.config_entries import ConfigEntryState
from homeassistant.core import HomeAssistant
from homeassistant.helpers import issue_registry as ir
from homeassistant.setup import async_setup_component
from pytest_homeassistant_custom_component.common import MockConfigEntry

from custom_components.roomcanvas.card_resource import (
    CARD_BASE_URL,
    CARD_DIR,
    CARD_FILE,
    CARD_PATH,
    ISSUE_YAML_RESOURCE,
    card_url,
    card_version,
)
from custom_components.roomcanvas.const import CONF_BUNDLE_PATH, CONF_HOME, DOMAIN, HOME_CUSTOM

USER_RESOURCE = {"id": "mine", "type": "module", "url": "/local/my-card.js"}
#: The key of the resource mode in ``lovelace:`` YAML: ``mode`` up to 2026.1, then ``resource_mode``
#: (``mode`` was removed in 2026.12).
RESOURCE_MODE = getattr(lovelace_const, "CONF_RESOURCE_MODE", "mode")


@pytest.fixture(autouse=True)
def bundles(make_bundle: Callable[..., Path]) -> None:
    for name in ("one", "two"):
        make_bundle(name)


def entry_for(name: str) -> MockConfigEntry:
    return MockConfigEntry(
        domain=DOMAIN,
        unique_id=f"custom:{name}",
        data={CONF_HOME: HOME_CUSTOM, CONF_BUNDLE_PATH: name},
    )


async def setup_entry(hass: HomeAssistant, name: str) -> MockConfigEntry:
    entry = entry_for(name)
    entry.add_to_hass(hass)
    assert await hass.config_entries.async_setup(entry.entry_id)
    await hass.async_block_till_done()
    assert entry.state is ConfigEntryState.LOADED
    return entry


def resource_items(hass: HomeAssistant) -> list[dict[str, Any]]:
    return list(hass.data[LOVELACE_DATA].resources.async_items())


def ours(hass: HomeAssistant) -> list[dict[str, Any]]:
    return [item for item in resource_items(hass) if item["url"].startswith(CARD_PATH)]


def stored_resources(items: list[dict[str, Any]]) -> dict[str, Any]:
    return {"version": 1, "minor_version": 1, "key": "lovelace_resources", "data": {"items": items}}


def test_card_version_follows_the_file_content() -> None:
    version = card_version()
    assert len(version) == 12
    assert card_url(version) == f"/roomcanvas_static/roomcanvas-card.js?v={version}"
    with patch("pathlib.Path.read_bytes", return_value=b"another card"):
        assert card_version() != version


async def test_card_is_served_without_login(hass: HomeAssistant, hass_client_no_auth: Any) -> None:
    assert await async_setup_component(hass, DOMAIN, {})
    client = await hass_client_no_auth()
    response = await client.get(CARD_PATH)
    assert response.status == 200
    assert await response.read() == (CARD_DIR / CARD_FILE).read_bytes()
    assert "javascript" in response.headers["Content-Type"]


@pytest.mark.parametrize(("accepted", "suffix"), [("gzip, deflate", ".gz"), ("br, gzip", ".br")])
async def test_card_code_is_sent_compressed_to_a_browser_that_accepts_it(
    hass: HomeAssistant, hass_client_no_auth: Any, accepted: str, suffix: str
) -> None:
    # Home Assistant compresses no static file on the fly: the build's compressed copies are what
    # keeps the card's code small on the wire (gzip over plain HTTP, Brotli over HTTPS).
    assert await async_setup_component(hass, DOMAIN, {})
    client = await hass_client_no_auth()
    chunks = sorted((CARD_DIR / "chunks").glob("*.js"))
    assert chunks, "the card's build has no chunks"
    encoding = {".gz": "gzip", ".br": "br"}[suffix]
    for chunk in chunks:
        url = f"{CARD_BASE_URL}/chunks/{chunk.name}"
        response = await client.get(
            url, headers={"Accept-Encoding": accepted}, auto_decompress=False
        )
        assert response.status == 200, url
        assert response.headers.get("Content-Encoding") == encoding, url
        assert "javascript" in response.headers["Content-Type"], url
        sent = await response.read()
        assert sent == chunk.with_name(chunk.name + suffix).read_bytes(), url
        assert len(sent) < chunk.stat().st_size, url
        if encoding == "gzip":
            assert gzip.decompress(sent) == chunk.read_bytes(), url
    # The largest chunk, three.js and the scene, goes out at under a third of its size.
    largest = max(chunks, key=lambda chunk: chunk.stat().st_size)
    assert largest.with_name(largest.name + suffix).stat().st_size < largest.stat().st_size / 3


async def test_card_code_is_sent_as_it_is_without_an_accepted_encoding(
    hass: HomeAssistant, hass_client_no_auth: Any
) -> None:
    assert await async_setup_component(hass, DOMAIN, {})
    client = await hass_client_no_auth()
    chunk = max((CARD_DIR / "chunks").glob("*.js"), key=lambda chunk: chunk.stat().st_size)
    response = await client.get(
        f"{CARD_BASE_URL}/chunks/{chunk.name}", headers={"Accept-Encoding": "identity"}
    )
    assert response.status == 200
    assert "Content-Encoding" not in response.headers
    assert await response.read() == chunk.read_bytes()


async def test_storage_mode_adds_resource_and_keeps_the_users(
    hass: HomeAssistant, hass_storage: dict[str, Any]
) -> None:
    hass_storage["lovelace_resources"] = stored_resources([USER_RESOURCE])
    await setup_entry(hass, "one")
    assert ours(hass) == [
        {"id": ours(hass)[0]["id"], "type": "module", "url": card_url(card_version())}
    ]
    assert USER_RESOURCE in resource_items(hass)

    # A second home adds no second resource.
    await setup_entry(hass, "two")
    assert len(ours(hass)) == 1


async def test_storage_mode_updates_an_old_version_and_drops_duplicates(
    hass: HomeAssistant, hass_storage: dict[str, Any]
) -> None:
    hass_storage["lovelace_resources"] = stored_resources(
        [
            {"id": "old", "type": "js", "url": f"{CARD_PATH}?v=0123456789ab"},
            USER_RESOURCE,
            {"id": "dup", "type": "module", "url": CARD_PATH},
        ]
    )
    await setup_entry(hass, "one")
    assert ours(hass) == [{"id": "old", "type": "module", "url": card_url(card_version())}]
    assert USER_RESOURCE in resource_items(hass)


async def test_resource_removed_with_the_last_entry(hass: HomeAssistant) -> None:
    one = await setup_entry(hass, "one")
    two = await setup_entry(hass, "two")
    assert await hass.config_entries.async_remove(one.entry_id)
    await hass.async_block_till_done()
    assert len(ours(hass)) == 1
    assert await hass.config_entries.async_remove(two.entry_id)
    await hass.async_block_till_done()
    assert ours(hass) == []


async def test_yaml_mode_raises_a_repair_issue_with_the_line(hass: HomeAssistant) -> None:
    assert await async_setup_component(
        hass,
        "lovelace",
        {
            "lovelace": {
                RESOURCE_MODE: "yaml",
                "resources": [{"type": "module", "url": "/local/a.js"}],
            }
        },
    )
    entry = await setup_entry(hass, "one")
    issue = ir.async_get(hass).async_get_issue(DOMAIN, ISSUE_YAML_RESOURCE)
    assert issue is not None
    assert issue.translation_placeholders == {"url": card_url(card_version())}
    assert issue.severity is ir.IssueSeverity.WARNING

    assert await hass.config_entries.async_remove(entry.entry_id)
    await hass.async_block_till_done()
    assert ir.async_get(hass).async_get_issue(DOMAIN, ISSUE_YAML_RESOURCE) is None


async def test_yaml_mode_with_the_line_present_raises_nothing(hass: HomeAssistant) -> None:
    line = {"type": "module", "url": card_url(card_version())}
    assert await async_setup_component(
        hass, "lovelace", {"lovelace": {RESOURCE_MODE: "yaml", "resources": [line]}}
    )
    # The resources really are the YAML ones (there is nothing to add them to).
    assert not hasattr(hass.data[LOVELACE_DATA].resources, "async_create_item")
    await setup_entry(hass, "one")
    assert ir.async_get(hass).async_get_issue(DOMAIN, ISSUE_YAML_RESOURCE) is None


async def test_missing_card_file_does_not_break_setup(
    hass: HomeAssistant, caplog: pytest.LogCaptureFixture
) -> None:
    with patch(
        "custom_components.roomcanvas.card_resource.CARD_DIR", Path("/nonexistent-roomcanvas")
    ):
        await setup_entry(hass, "one")
    assert ours(hass) == []
    assert "card's JavaScript is missing" in caplog.text
