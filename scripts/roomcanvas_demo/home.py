"""The whole demo home: set up and run it (``demo_home``), and check what it set up."""

from __future__ import annotations

import contextlib
import shutil
import tempfile
from collections.abc import AsyncIterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import aiohttp

from .common import REQUEST_TIMEOUT_S, DemoError, Report, say
from .config_folder import UNIT_SYSTEMS, prepare_config_dir, require_example_bundle
from .dashboard import (
    CARD_RESOURCE_PATH,
    CARD_TYPE,
    DASHBOARD_URL_PATH,
    dashboard_cards,
    dashboard_config,
    ensure_dashboard,
    room_mean_entities,
)
from .http_api import OWNER_FILE, HomeApi, Owner, Tokens
from .logs import LogReader, LogRecord, roomcanvas_problems
from .onboarding import (
    ONBOARDING_NETWORK_INTEGRATIONS,
    is_onboarded,
    log_in,
    onboard,
    wait_until_running,
)
from .server import (
    DEFAULT_PORT,
    HassServer,
    ServerClock,
    ensure_port_free,
    free_port,
    hass_version,
    kept_port,
    require_frontend,
)
from .setup_flow import (
    EXAMPLE_HOME_ANSWERS,
    FlowAnswers,
    add_config_entry,
    config_entries,
    wait_until_loaded,
)
from .socket_api import HomeSocket


@dataclass
class DemoHome:
    """A running demo home: the server, the owner and what the demo set up."""

    server: HassServer
    api: HomeApi
    owner: Owner
    tokens: Tokens
    entry: dict[str, Any]
    dashboard_url_path: str
    boot_seconds: float
    #: Home Assistant's unit system (UNIT_SYSTEMS).
    unit_system: str = "metric"

    @property
    def temperature_unit(self) -> str:
        """The unit temperatures are shown in: °C or °F."""
        return UNIT_SYSTEMS[self.unit_system]

    @property
    def base_url(self) -> str:
        """The server's address, without a trailing slash."""
        return self.server.base_url

    @property
    def dashboard_url(self) -> str:
        """The address of the demo dashboard."""
        return f"{self.base_url}/{self.dashboard_url_path}/0"

    def socket(self) -> contextlib.AbstractAsyncContextManager[HomeSocket]:
        """A new websocket connection as the owner."""
        return HomeSocket.connect(self.api)

    def log_records(self) -> list[LogRecord]:
        """Every record of Home Assistant's log so far."""
        return LogReader(self.server.log_path).flush()

    @property
    def clock(self) -> ServerClock:
        """The server's clock (the real one unless the demo runs at another instant)."""
        return self.server.clock

    def now(self) -> float:
        """The server's current Unix time."""
        return self.server.clock.now()


@contextlib.asynccontextmanager
async def demo_home(
    config_dir: Path | None = None,
    port: int = DEFAULT_PORT,
    answers: FlowAnswers = EXAMPLE_HOME_ANSWERS,
    *,
    report: Report = say,
    at: float | None = None,
    unit_system: str = "metric",
) -> AsyncIterator[DemoHome]:
    """Set up and run the demo home; stop Home Assistant (and remove a temporary folder) on exit.

    ``config_dir`` None: a temporary folder. ``port`` 0: a free port, the same one on every
    start of a configuration folder while it stays free (``kept_port``). ``at``: the Unix time the
    server's clock starts at (its date and time of day; None: now); it runs on from there.
    ``unit_system``: Home Assistant's (``metric`` or ``us_customary``, see UNIT_SYSTEMS).
    """
    if unit_system not in UNIT_SYSTEMS:
        raise DemoError(f"unit system {unit_system!r} is not one of {', '.join(UNIT_SYSTEMS)}")
    require_frontend()
    if answers.get("user", {}).get("home") == "example":
        require_example_bundle()
    if port == 0:
        port = free_port() if config_dir is None else kept_port(config_dir)
    else:
        ensure_port_free(port)
    temporary = config_dir is None
    folder = Path(tempfile.mkdtemp(prefix="roomcanvas-demo-")) if config_dir is None else config_dir
    server = HassServer(folder.resolve(), port, ServerClock.at(at))
    try:
        prepare_config_dir(server.config_dir, port, hass_version(), unit_system)
        report(
            f"starting Home Assistant in {server.config_dir} on {server.base_url}"
            + server.clock.describe()
        )
        timeout = aiohttp.ClientTimeout(total=REQUEST_TIMEOUT_S)
        async with aiohttp.ClientSession(timeout=timeout) as http:
            boot_seconds = await server.start_and_wait(http, report)
            report(f"Home Assistant answers after {boot_seconds:.1f} s")
            api = HomeApi(http, server.base_url, server.clock)
            owner = Owner.load(server.config_dir)
            if await is_onboarded(api):
                if owner is None:
                    raise DemoError(
                        f"{server.config_dir} was set up without the demo; its owner's"
                        f" password is unknown (it would be in {OWNER_FILE})"
                    )
                tokens = await log_in(api, owner)
            else:
                owner = owner or Owner.generated()
                owner.save(server.config_dir)
                tokens = await onboard(api, owner)
            async with HomeSocket.connect(api) as socket_api:
                await wait_until_running(socket_api)
                entry = await add_config_entry(api, answers)
                await wait_until_loaded(api, entry["entry_id"])
                report(f"RoomCanvas entry {entry['title']!r} is loaded")
                history = await room_mean_entities(socket_api, entry["entry_id"])
                await ensure_dashboard(
                    socket_api, DASHBOARD_URL_PATH, dashboard_config(entry["entry_id"], history)
                )
            yield DemoHome(
                server=server,
                api=api,
                owner=owner,
                tokens=tokens,
                entry=entry,
                dashboard_url_path=DASHBOARD_URL_PATH,
                boot_seconds=boot_seconds,
                unit_system=unit_system,
            )
    except DemoError:
        raise
    except (aiohttp.ClientError, TimeoutError) as err:
        raise server.failure(f"talking to Home Assistant failed: {err!r}") from err
    finally:
        code = server.stop()
        if code is not None:
            report(f"Home Assistant stopped (exit code {code})")
        if temporary:
            shutil.rmtree(folder, ignore_errors=True)


# --- Checks -------------------------------------------------------------------------------------


async def check_demo_home(home: DemoHome) -> list[str]:
    """Check what the demo set up; return the problems found (none: all is well)."""
    problems: list[str] = []
    entries = await config_entries(home.api)
    states = {entry["entry_id"]: entry["state"] for entry in entries}
    if states.get(home.entry["entry_id"]) != "loaded":
        problems.append(f"the RoomCanvas entry is not loaded: {states}")
    every_entry = await home.api.get("/api/config/config_entries/entry")
    network = sorted({e["domain"] for e in every_entry} & ONBOARDING_NETWORK_INTEGRATIONS)
    if network:
        problems.append(f"integrations that need the internet are set up: {', '.join(network)}")

    async with home.socket() as socket_api:
        resources = await socket_api.call("lovelace/resources")
        ours = [r for r in resources if str(r.get("url", "")).split("?")[0] == CARD_RESOURCE_PATH]
        if len(ours) != 1 or ours[0].get("type") != "module":
            problems.append(f"the card is not one module resource: {resources}")
        config = await socket_api.call("lovelace/config", url_path=home.dashboard_url_path)
        cards = [card for view in config["views"][:1] for card in dashboard_cards(view)]
        if not any(card.get("type") == CARD_TYPE for card in cards):
            problems.append(f"the dashboard's first view has no RoomCanvas card: {config}")
    for resource in ours[:1]:
        async with home.api.http.get(f"{home.base_url}{resource['url']}") as response:
            body = await response.text()
            if response.status != 200 or "roomcanvas-card" not in body:
                problems.append(f"the card's module is not served: {response.status}")

    page = await home.api.request(
        "GET", f"/{home.dashboard_url_path}/0", expect=(200, 302), authenticated=False
    )
    if not isinstance(page, str) or "<html" not in page.lower():
        problems.append("the dashboard page is not served (is onboarding finished?)")

    problems.extend(
        f"Home Assistant logged: {record.text}"
        for record in roomcanvas_problems(home.log_records())
    )
    return problems
