"""The demo command as a user runs it: it prints how to log in, serves the dashboard, and stops
Home Assistant on Ctrl-C; ``--check`` sets up, checks and exits."""

from __future__ import annotations

import asyncio
import json
import os
import re
import signal
import socket
import sys
from pathlib import Path

import aiohttp
import pytest
import roomcanvas_demo
from roomcanvas_demo import DemoError, HomeApi, Owner

from .conftest import AT_ENV

pytestmark = pytest.mark.asyncio

#: The demo command (scripts/demo runs the same after its set-up).
DEMO = (sys.executable, "-m", "roomcanvas_demo")


def at_the_chosen_instant() -> list[str]:
    """The demo's ``--at`` option for the instant the suite runs at (none: now)."""
    text = os.environ.get(AT_ENV, "").strip()
    return ["--at", text] if text else []


#: Bounded waits for the command, in seconds.
START_TIMEOUT_S = 120.0
STOP_TIMEOUT_S = 90.0


async def read_banner(stream: asyncio.StreamReader) -> dict[str, str]:
    """Read the demo's banner up to its "Press Ctrl-C" line; return its fields by name."""
    fields: dict[str, str] = {}
    while True:
        line = (await stream.readline()).decode()
        if not line:
            raise AssertionError(f"the demo's output ended within its banner: {fields}")
        if line.startswith("Press Ctrl-C"):
            return fields
        match = re.match(r"^\s+(open|user name|password|config|log)\s+(\S+)\s*$", line)
        if match:
            fields[match[1]] = match[2]


async def test_demo_prints_a_working_login_and_stops_home_assistant_on_ctrl_c(
    tmp_path: Path,
) -> None:
    with (tmp_path / "demo.err").open("wb") as errors:
        process = await asyncio.create_subprocess_exec(
            *DEMO,
            "--port",
            "0",
            *at_the_chosen_instant(),
            stdout=asyncio.subprocess.PIPE,
            stderr=errors,
        )
    try:
        assert process.stdout is not None
        banner = await asyncio.wait_for(read_banner(process.stdout), START_TIMEOUT_S)
        base_url = banner["open"].split("/roomcanvas-demo")[0]
        assert base_url.startswith("http://127.0.0.1:")
        owner = Owner(name="", username=banner["user name"], password=banner["password"])
        async with aiohttp.ClientSession() as http:
            api = HomeApi(http, base_url)
            await roomcanvas_demo.log_in(api, owner)
            async with http.get(banner["open"], allow_redirects=False) as response:
                assert response.status == 200
                assert "<html" in (await response.text()).lower()

            process.send_signal(signal.SIGINT)
            assert await asyncio.wait_for(process.wait(), STOP_TIMEOUT_S) == 0
            with pytest.raises(aiohttp.ClientConnectionError):
                async with http.get(base_url):
                    pass
        left_behind = await asyncio.to_thread(Path(banner["config"]).exists)
        assert not left_behind, "the temporary folder was left behind"
    finally:
        if process.returncode is None:
            process.kill()  # Home Assistant follows: it gets SIGTERM when the demo dies
            await process.wait()


async def test_demo_check_sets_up_checks_and_exits(tmp_path: Path) -> None:
    config_dir = tmp_path / "config"
    process = await asyncio.create_subprocess_exec(
        *DEMO,
        "--port",
        "0",
        "--check",
        "--config",
        str(config_dir),
        *at_the_chosen_instant(),
        stdout=asyncio.subprocess.PIPE,
        stderr=asyncio.subprocess.STDOUT,
    )
    try:
        output, _ = await asyncio.wait_for(process.communicate(), START_TIMEOUT_S)
    finally:
        if process.returncode is None:
            process.kill()
            await process.wait()
    text = output.decode()
    assert process.returncode == 0, text
    assert "demo: check: ok" in text
    # --port 0 picked a port and kept it in the folder for the next start.
    kept = int((config_dir / roomcanvas_demo.server.PORT_FILE).read_text())
    assert f"127.0.0.1:{kept}" in text
    # The folder given with --config is kept, with the integration linked in.
    link = config_dir / "custom_components" / "roomcanvas"
    assert link.is_symlink()
    assert link.resolve() == roomcanvas_demo.INTEGRATION_SOURCE.resolve()
    # Home Assistant listened on 127.0.0.1 only, wherever its release keeps that setting.
    configuration = (config_dir / "configuration.yaml").read_text()
    http_store = config_dir / ".storage" / "http"
    if 'server_host: "127.0.0.1"' not in configuration:
        assert "http:" not in configuration
        stored = json.loads(http_store.read_text())["data"]
        assert stored["stable"]["server_host"] == ["127.0.0.1"], stored
        assert stored["pending"] is None, stored


async def test_demo_names_a_missing_example_bundle_before_starting(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    missing = roomcanvas_demo.REPO_ROOT / "custom_components" / "roomcanvas" / "no-such-example"
    monkeypatch.setattr(
        roomcanvas_demo.config_folder, "EXAMPLE_BUNDLE_MANIFEST", missing / "bundle.json"
    )
    config_dir = tmp_path / "config"
    with pytest.raises(DemoError, match=r"example home's bundle is missing: .*no-such-example"):
        async with roomcanvas_demo.demo_home(config_dir=config_dir, port=0):
            pass
    assert not config_dir.exists(), "the demo started before it checked the bundle"


async def test_demo_reports_home_assistant_ending_early_with_the_end_of_its_log(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    def crashing_hass(config_dir: Path, *_: object) -> list[str]:
        return [sys.executable, "-c", "print('Error loading configuration.yaml'); exit(3)"]

    monkeypatch.setattr(roomcanvas_demo.server, "hass_command", crashing_hass)
    with pytest.raises(DemoError, match=r"exited with code 3(.|\n)*Error loading configuration"):
        async with roomcanvas_demo.demo_home(config_dir=tmp_path / "config", port=0):
            pass


async def test_demo_names_a_port_in_use_before_starting(tmp_path: Path) -> None:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as listener:
        listener.bind(("127.0.0.1", 0))
        listener.listen()
        port = listener.getsockname()[1]
        config_dir = tmp_path / "config"
        with pytest.raises(DemoError, match=f"port {port} on 127.0.0.1 is in use"):
            async with roomcanvas_demo.demo_home(config_dir=config_dir, port=port):
                pass
    assert not config_dir.exists(), "the demo started before it checked the port"


async def test_port_zero_keeps_its_port_per_configuration_folder(tmp_path: Path) -> None:
    first = roomcanvas_demo.server.kept_port(tmp_path / "a")
    assert roomcanvas_demo.server.kept_port(tmp_path / "a") == first
    assert (tmp_path / "a" / roomcanvas_demo.server.PORT_FILE).read_text().strip() == str(first)
    # While something else listens on the kept port, another is picked and kept.
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as listener:
        listener.bind(("127.0.0.1", first))
        listener.listen()
        second = roomcanvas_demo.server.kept_port(tmp_path / "a")
    assert second != first
    assert roomcanvas_demo.server.kept_port(tmp_path / "a") == second
    # A damaged file is replaced by a free port.
    (tmp_path / "a" / roomcanvas_demo.server.PORT_FILE).write_text("not a port")
    third = roomcanvas_demo.server.kept_port(tmp_path / "a")
    assert 1024 <= third <= 65535
    assert roomcanvas_demo.server.kept_port(tmp_path / "a") == third
