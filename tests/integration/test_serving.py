"""Bundle files only for logged-in users, and the card's websocket command."""

from __future__ import annotations

import gzip
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
from homeassistant.core import HomeAssistant
from homeassistant.exceptions import ServiceValidationError
from pytest_homeassistant_custom_component.common import MockConfigEntry

from custom_components.roomcanvas.bundle import load_bundle
from custom_components.roomcanvas.const import (
    CONF_BINDINGS,
    CONF_BUNDLE_PATH,
    CONF_HOME,
    CONF_IDW_POWER,
    CONF_OUTDOOR,
    CONF_STALE_MINUTES,
    DOMAIN,
    HOME_CUSTOM,
)


async def add_home(
    hass: HomeAssistant,
    make_bundle: Callable[..., Path],
    name: str,
    options: dict[str, Any] | None = None,
) -> MockConfigEntry:
    make_bundle(name)
    entry = MockConfigEntry(
        domain=DOMAIN,
        title=name,
        unique_id=f"custom:{name}",
        data={CONF_HOME: HOME_CUSTOM, CONF_BUNDLE_PATH: name},
        options=options or {},
    )
    entry.add_to_hass(hass)
    assert await hass.config_entries.async_setup(entry.entry_id)
    await hass.async_block_till_done()
    return entry


@pytest.fixture
async def home(hass: HomeAssistant, make_bundle: Callable[..., Path]) -> MockConfigEntry:
    return await add_home(
        hass,
        make_bundle,
        "flat",
        {
            CONF_BINDINGS: {"hall": {"temperature": "sensor.hall_t"}},
            CONF_OUTDOOR: ["weather.home"],
            CONF_IDW_POWER: 3.0,
            CONF_STALE_MINUTES: 30,
        },
    )


async def test_bundle_files_need_a_login(
    hass: HomeAssistant, home: MockConfigEntry, hass_client_no_auth: Any
) -> None:
    client = await hass_client_no_auth()
    for name in load_bundle(home.runtime_data.bundle_dir).files:
        response = await client.get(f"/api/roomcanvas/bundle/{home.entry_id}/{name}")
        assert response.status == 401, name


async def test_bundle_files_are_served_with_cache_validation(
    hass: HomeAssistant, home: MockConfigEntry, hass_client: Any
) -> None:
    client = await hass_client()
    bundle = home.runtime_data.bundle
    listed = bundle.files["model.glb"]
    url = f"/api/roomcanvas/bundle/{home.entry_id}/model.glb"
    plain = {"Accept-Encoding": "identity"}
    response = await client.get(url, headers=plain)
    assert response.status == 200
    assert await response.read() == (bundle.directory / "model.glb").read_bytes()
    assert response.headers["Content-Type"] == "model/gltf-binary"
    assert "Content-Encoding" not in response.headers
    assert response.headers["ETag"] == f'"{listed["sha256"]}"'
    assert response.headers["Cache-Control"] == "private, no-cache"

    again = await client.get(url, headers={**plain, "If-None-Match": response.headers["ETag"]})
    assert again.status == 304

    versioned = await client.get(f"{url}?v={listed['sha256'][:16]}", headers=plain)
    assert versioned.status == 200
    assert "immutable" in versioned.headers["Cache-Control"]
    assert versioned.headers["Cache-Control"].startswith("private")

    structure = await client.get(f"/api/roomcanvas/bundle/{home.entry_id}/structure.gltf")
    assert structure.headers["Content-Type"] == "model/gltf+json"


@pytest.mark.parametrize(
    ("accepted", "compressed"),
    [
        ("gzip, deflate, br", True),
        ("br;q=1.0, gzip;q=0.8", True),
        ("*", True),
        ("gzip;q=0, *", False),
        ("identity", False),
        ("", False),
    ],
)
async def test_the_model_goes_out_gzip_compressed_to_a_browser_that_takes_it(
    hass: HomeAssistant, home: MockConfigEntry, hass_client: Any, accepted: str, compressed: bool
) -> None:
    client = await hass_client()
    bundle = home.runtime_data.bundle
    url = f"/api/roomcanvas/bundle/{home.entry_id}/model.glb"
    model = (bundle.directory / "model.glb").read_bytes()
    response = await client.get(url, headers={"Accept-Encoding": accepted}, auto_decompress=False)
    assert response.status == 200
    sent = await response.read()
    assert response.headers["Vary"] == "Accept-Encoding"
    if compressed:
        assert response.headers["Content-Encoding"] == "gzip"
        assert gzip.decompress(sent) == model
        assert len(sent) < len(model) / 2
        # A tag of its own, and the browser's copy of it is still good.
        etag = response.headers["ETag"]
        assert etag == f'"{bundle.files["model.glb"]["sha256"]}-gzip"'
        again = await client.get(url, headers={"Accept-Encoding": accepted, "If-None-Match": etag})
        assert again.status == 304
    else:
        assert "Content-Encoding" not in response.headers
        assert sent == model


async def test_pictures_go_out_as_they_are(
    hass: HomeAssistant, home: MockConfigEntry, hass_client: Any
) -> None:
    client = await hass_client()
    bundle = home.runtime_data.bundle
    pictures = [name for name in bundle.files if name.endswith(".png")]
    assert pictures, "the bundle has no distance atlases"
    for name in pictures:
        response = await client.get(
            f"/api/roomcanvas/bundle/{home.entry_id}/{name}",
            headers={"Accept-Encoding": "gzip"},
            auto_decompress=False,
        )
        assert "Content-Encoding" not in response.headers, name
        assert await response.read() == (bundle.directory / name).read_bytes(), name


@pytest.mark.parametrize(
    "path",
    [
        "bundle.json",
        "plan.yaml",
        "../example/model.glb",
        "%2e%2e/%2e%2e/configuration.yaml",
        "..%2F..%2Fsecrets.yaml",
    ],
)
async def test_only_listed_files_are_served(
    hass: HomeAssistant, home: MockConfigEntry, hass_client: Any, path: str
) -> None:
    client = await hass_client()
    response = await client.get(f"/api/roomcanvas/bundle/{home.entry_id}/{path}")
    # Our view answers 404; Home Assistant's own filter stops encoded traversal earlier (400).
    assert response.status in (400, 404)
    assert response.status == 404 or "%2F" in path


async def test_unknown_entries_are_not_found(
    hass: HomeAssistant, home: MockConfigEntry, hass_client: Any
) -> None:
    client = await hass_client()
    response = await client.get("/api/roomcanvas/bundle/nope/model.glb")
    assert response.status == 404
    other = MockConfigEntry(domain="sun")
    other.add_to_hass(hass)
    response = await client.get(f"/api/roomcanvas/bundle/{other.entry_id}/model.glb")
    assert response.status == 404


async def test_home_command_describes_the_home(
    hass: HomeAssistant, home: MockConfigEntry, hass_ws_client: Any
) -> None:
    client = await hass_ws_client(hass)
    await client.send_json_auto_id({"type": "roomcanvas/home"})
    reply = await client.receive_json()
    assert reply["success"], reply
    result = reply["result"]
    bundle = home.runtime_data.bundle
    assert result["entry_id"] == home.entry_id
    assert result["bundle"] == bundle.document
    assert set(result["files"]) == set(bundle.files)
    sha = bundle.files["model.glb"]["sha256"]
    assert result["files"]["model.glb"] == (
        f"/api/roomcanvas/bundle/{home.entry_id}/model.glb?v={sha[:16]}"
    )
    assert result["sensors"] == {"hall": {"temperature": "sensor.hall_t"}}
    assert result["outdoor_sources"] == ["weather.home"]
    assert result["outdoor"]["temperature"].startswith("sensor.")
    assert hass.states.get(result["outdoor"]["temperature"]) is not None
    assert result["idw_power"] == 3.0
    assert result["stale_after_s"] == 1800.0
    assert set(result["rooms"]) == {room["id"] for room in bundle.rooms}

    # The same answer when asked for the entry by id.
    await client.send_json_auto_id({"type": "roomcanvas/home", "entry_id": home.entry_id})
    assert (await client.receive_json())["result"] == result


async def test_home_command_errors(
    hass: HomeAssistant,
    make_bundle: Callable[..., Path],
    hass_ws_client: Any,
) -> None:
    await add_home(hass, make_bundle, "one")
    client = await hass_ws_client(hass)
    await client.send_json_auto_id({"type": "roomcanvas/home", "entry_id": "missing"})
    reply = await client.receive_json()
    assert not reply["success"]
    assert reply["error"]["code"] == "not_found"

    await client.send_json_auto_id({"type": "roomcanvas/home", "entry_id": 5})
    reply = await client.receive_json()
    assert reply["error"]["code"] == "invalid_format"

    await add_home(hass, make_bundle, "two")
    await client.send_json_auto_id({"type": "roomcanvas/home"})
    reply = await client.receive_json()
    assert reply["error"]["code"] == "ambiguous_entry"
    assert "one" in reply["error"]["message"]


async def test_home_command_without_homes(
    hass: HomeAssistant, make_bundle: Callable[..., Path], hass_ws_client: Any
) -> None:
    entry = await add_home(hass, make_bundle, "one")
    assert await hass.config_entries.async_unload(entry.entry_id)
    client = await hass_ws_client(hass)
    await client.send_json_auto_id({"type": "roomcanvas/home"})
    reply = await client.receive_json()
    assert reply["error"]["code"] == "no_entry"


async def test_homes_command_lists_the_loaded_homes_to_any_user(
    hass: HomeAssistant,
    make_bundle: Callable[..., Path],
    hass_ws_client: Any,
    hass_read_only_access_token: str,
) -> None:
    one = await add_home(hass, make_bundle, "one")
    two = await add_home(hass, make_bundle, "two")
    # A user who is not an administrator asks: the titles and ids are not privileged.
    client = await hass_ws_client(hass, hass_read_only_access_token)
    await client.send_json_auto_id({"type": "roomcanvas/homes"})
    reply = await client.receive_json()
    assert reply["success"], reply
    assert reply["result"] == {
        "homes": [
            {"entry_id": one.entry_id, "title": "one"},
            {"entry_id": two.entry_id, "title": "two"},
        ]
    }

    # A home that is not set up cannot be shown, so it is not offered.
    assert await hass.config_entries.async_unload(one.entry_id)
    await client.send_json_auto_id({"type": "roomcanvas/homes"})
    assert (await client.receive_json())["result"] == {
        "homes": [{"entry_id": two.entry_id, "title": "two"}]
    }
    # Each home is then shown by its id, as the card asks once the editor chose it.
    await client.send_json_auto_id({"type": "roomcanvas/home", "entry_id": two.entry_id})
    reply = await client.receive_json()
    assert reply["success"], reply
    assert reply["result"]["title"] == "two"

    assert await hass.config_entries.async_unload(two.entry_id)
    await client.send_json_auto_id({"type": "roomcanvas/homes"})
    assert (await client.receive_json())["result"] == {"homes": []}


async def test_a_file_removed_after_setup_is_not_found(
    hass: HomeAssistant, home: MockConfigEntry, hass_client: Any
) -> None:
    (home.runtime_data.bundle_dir / "structure.gltf").unlink()
    client = await hass_client()
    response = await client.get(f"/api/roomcanvas/bundle/{home.entry_id}/structure.gltf")
    assert response.status == 404


async def test_history_needs_the_recorder(
    hass: HomeAssistant, home: MockConfigEntry, hass_ws_client: Any
) -> None:
    client = await hass_ws_client(hass)
    await client.send_json_auto_id(
        {"type": "roomcanvas/series", "start": "2026-12-01T00:00:00+00:00", "resolution": "day"}
    )
    reply = await client.receive_json()
    assert reply["error"]["code"] == "recorder_not_loaded"
    with pytest.raises(ServiceValidationError) as caught:
        await hass.services.async_call(DOMAIN, "query", {}, blocking=True, return_response=True)
    assert caught.value.translation_key == "recorder_not_loaded"


async def test_a_file_replaced_by_a_link_after_setup_is_not_served(
    hass: HomeAssistant, home: MockConfigEntry, hass_client: Any, tmp_path: Path
) -> None:
    # The same bytes (and hash) through a link to a file outside the bundle: never served.
    listed = home.runtime_data.bundle_dir / "structure.gltf"
    outside = tmp_path / "configuration.yaml"
    outside.write_bytes(listed.read_bytes())
    listed.unlink()
    listed.symlink_to(outside)
    client = await hass_client()
    response = await client.get(f"/api/roomcanvas/bundle/{home.entry_id}/structure.gltf")
    assert response.status == 404
    assert "structure.gltf" in await response.text()
