"""Fixtures of the end-to-end tests: one real Home Assistant and one headless Chromium per module.

These tests open real sockets (to 127.0.0.1 only) and run their own event loop, so they run in a
pytest invocation of their own with the Home Assistant test plugin disabled:

    pytest tests/e2e -p no:homeassistant

and the other suites run with ``--ignore=tests/e2e``. Named on a command line that loads the
plugin, this folder stops the run with that advice; a run of the whole tree under the plugin
leaves it out and says so at the end.

``ROOMCANVAS_E2E_AT`` (an ISO 8601 date and time, e.g. ``2026-01-15T03:00+01:00``) runs the whole
suite at that instant: Home Assistant's clock (through libfaketime) and the browser's ``Date``
start there and run on. ``ROOMCANVAS_HASS_LAUNCHER`` starts Home Assistant in another environment
than this one (see ``roomcanvas_demo.server``, in ``scripts/roomcanvas_demo/``).
"""

from __future__ import annotations

import contextlib
import functools
import json
import os
import subprocess
from collections.abc import AsyncIterator, Generator
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

import pytest
import pytest_asyncio
import roomcanvas_demo

if TYPE_CHECKING:
    from _pytest.terminal import TerminalReporter
    from playwright.async_api import Browser, BrowserContext, ConsoleMessage, Error, Locator, Page

REPO_ROOT = Path(__file__).resolve().parents[2]

#: Screenshots of the end-to-end run (ignored by git).
ARTIFACTS_DIR = REPO_ROOT / "artifacts" / "e2e"
CHROMIUM = os.environ.get("CHROMIUM_PATH", "/usr/bin/chromium")
CHROMIUM_ARGS = [
    "--headless",
    "--no-sandbox",
    "--disable-quic",
    "--no-first-run",
    # Without these Chromium keeps trying to reach Google's services.
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    # WebGL2 through SwiftShader where there is no GPU.
    "--enable-unsafe-swiftshader",
]
#: Bounded waits in the browser, in milliseconds (SwiftShader and a loaded machine are slow).
PAGE_TIMEOUT_MS = 60_000
#: The instant the suite runs at (see the module's docstring); unset or empty: now.
AT_ENV = "ROOMCANVAS_E2E_AT"
#: Home Assistant's unit system for the run (``metric``, the default, or ``us_customary``).
UNITS_ENV = "ROOMCANVAS_E2E_UNITS"


def chosen_instant() -> float | None:
    """The Unix time of AT_ENV, or None to run now."""
    text = os.environ.get(AT_ENV, "").strip()
    return roomcanvas_demo.parse_instant(text) if text else None


E2E_DIR = Path(__file__).resolve().parent
_LEFT_OUT = pytest.StashKey[bool]()


def _asked_for_explicitly(config: pytest.Config) -> bool:
    """Whether the command line names this folder or something in it."""
    for arg in config.args:
        path = Path(arg.split("::")[0]).resolve()
        if path == E2E_DIR or E2E_DIR in path.parents:
            return True
    return False


def _under_home_assistant_plugin(config: pytest.Config) -> bool:
    return config.pluginmanager.has_plugin("homeassistant")


def pytest_configure(config: pytest.Config) -> None:
    """Refuse to run under the Home Assistant test plugin, which blocks the sockets these need."""
    if _under_home_assistant_plugin(config) and _asked_for_explicitly(config):
        raise pytest.UsageError(
            "tests/e2e talks to a real Home Assistant server and needs sockets: run it on its own "
            "with 'pytest tests/e2e -p no:homeassistant', and the other suites with "
            "'pytest tests --ignore=tests/e2e'"
        )


def pytest_ignore_collect(collection_path: Path, config: pytest.Config) -> bool | None:
    """Leave these tests to their own run when a run of the whole tree loads the plugin."""
    if _under_home_assistant_plugin(config) and collection_path != E2E_DIR:
        config.stash[_LEFT_OUT] = True
        return True
    return None


def pytest_terminal_summary(terminalreporter: TerminalReporter, config: pytest.Config) -> None:
    """Say so when a run of the whole tree left these tests out."""
    if config.stash.get(_LEFT_OUT, False):
        terminalreporter.write_line(
            "tests/e2e was not collected in this run: run it with "
            "'pytest tests/e2e -p no:homeassistant'"
        )


@pytest.hookimpl(wrapper=True)
def pytest_runtest_makereport(
    item: pytest.Item, call: pytest.CallInfo[None]
) -> Generator[None, pytest.TestReport, pytest.TestReport]:
    """Add the end of Home Assistant's log to the report of a failed test that used it."""
    report = yield
    running = getattr(item, "funcargs", {}).get("home")
    if report.failed and isinstance(running, roomcanvas_demo.DemoHome):
        report.sections.append(
            ("Home Assistant's log (end)", roomcanvas_demo.log_tail(running.server.log_path, 80))
        )
    return report


def roomcanvas_log_problems(log_path: Path) -> list[str]:
    """The warnings and errors concerning RoomCanvas in a Home Assistant log (see
    ``roomcanvas_demo.roomcanvas_problems``), as text."""
    records = roomcanvas_demo.LogReader(log_path).flush()
    return [record.text for record in roomcanvas_demo.roomcanvas_problems(records)]


@pytest_asyncio.fixture(loop_scope="module", scope="module")
async def home(
    tmp_path_factory: pytest.TempPathFactory,
) -> AsyncIterator[roomcanvas_demo.DemoHome]:
    """The demo home on a free port: onboarded, RoomCanvas added, the dashboard created.

    Once the module's tests are done and Home Assistant has stopped, any warning or error
    concerning RoomCanvas in its whole log (start, every test, shutdown) fails the module.
    """
    config_dir = tmp_path_factory.mktemp("home-assistant")
    async with roomcanvas_demo.demo_home(
        config_dir=config_dir,
        port=0,
        answers=roomcanvas_demo.EXAMPLE_HOME_ANSWERS,
        at=chosen_instant(),
        unit_system=os.environ.get(UNITS_ENV, "").strip() or "metric",
    ) as running:
        yield running
    problems = roomcanvas_log_problems(running.server.log_path)
    if problems:
        pytest.fail(
            "Home Assistant logged warnings or errors concerning RoomCanvas:\n"
            + "\n".join(problems),
            pytrace=False,
        )


@pytest_asyncio.fixture(loop_scope="module", scope="module")
async def browser() -> AsyncIterator[Browser]:
    """Headless Chromium (the system's; nothing is downloaded), with a fresh profile."""
    # Imported here: a run of the other suites loads this file without needing Playwright.
    from playwright.async_api import async_playwright

    async with async_playwright() as playwright:
        chromium = await playwright.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
        try:
            yield chromium
        finally:
            await chromium.close()


@dataclass
class DashboardPage:
    """The demo dashboard open in a browser tab, logged in as the owner."""

    name: str
    page: Page
    console_errors: list[str] = field(default_factory=list)
    #: Every URL the page requested.
    requested_urls: list[str] = field(default_factory=list)
    #: What share of the canvas was drawn, once a test has waited for it (None: not yet).
    drawn_share: float | None = None

    @property
    def card(self) -> Locator:
        """The RoomCanvas card in the dashboard's view (inside the frontend's shadow roots)."""
        return self.page.locator("hui-view roomcanvas-card")

    @property
    def canvas(self) -> Locator:
        """The card's 3D canvas."""
        return self.card.locator("canvas")

    async def screenshot(self) -> Path:
        """Save a screenshot of the whole page under artifacts/e2e/; return its path."""
        ARTIFACTS_DIR.mkdir(parents=True, exist_ok=True)
        path = ARTIFACTS_DIR / f"dashboard-{self.name}.png"
        await self.page.screenshot(path=str(path))
        return path


def pinned_date_script(start_s: float) -> str:
    """A script that pins the page's ``Date`` to ``start_s`` (a Unix time) when the page starts,
    running on with the page's monotonic clock (run before the page's own scripts).

    Only the date and time of day are pinned: timers, animation frames and ``performance.now()``
    stay real, so the page renders and waits as it would now (Playwright's fake timers would drive
    the card's animation frames themselves).
    """
    return f"""(() => {{
        const RealDate = Date;
        const start = {start_s * 1000:.0f};
        const pinnedNow = () => start + performance.now();
        function PinnedDate(...args) {{
            if (!new.target) return new RealDate(pinnedNow()).toString();
            if (args.length === 0) return new RealDate(pinnedNow());
            return new RealDate(...args);
        }}
        PinnedDate.prototype = RealDate.prototype;
        PinnedDate.now = pinnedNow;
        PinnedDate.parse = RealDate.parse;
        PinnedDate.UTC = RealDate.UTC;
        Object.defineProperty(PinnedDate, "name", {{ value: "Date" }});
        globalThis.Date = PinnedDate;
    }})();"""


@functools.cache
def probes_script() -> str:
    """Path of the card's test hook, built when missing or older than the card's sources.

    It only patches the card the production bundle defines (frontend/src/testing/probes.ts).
    """
    return subprocess.run(
        ["node", "scripts/probes-build.mjs"],
        cwd=REPO_ROOT / "frontend",
        check=True,
        capture_output=True,
        text=True,
    ).stdout.strip()


async def open_dashboard(
    browser: Browser,
    home: roomcanvas_demo.DemoHome,
    name: str,
    viewport: tuple[int, int],
    *,
    mobile: bool = False,
) -> tuple[DashboardPage, BrowserContext]:
    """Open the demo dashboard in a new browser context; return the page and the context."""
    from playwright.async_api import TimeoutError as PlaywrightTimeoutError

    width, height = viewport
    context = await browser.new_context(
        viewport={"width": width, "height": height},
        device_scale_factor=2 if mobile else 1,
        is_mobile=mobile,
        has_touch=mobile,
        locale="en-GB",
        timezone_id="Europe/Berlin",
    )
    context.set_default_timeout(PAGE_TIMEOUT_MS)
    if home.clock.offset_s != 0:
        # The page's clock starts where the server's stands as the context opens (each context
        # opens one page, once) and runs on from there.
        await context.add_init_script(pinned_date_script(home.now()))
    # Logged in as the owner: the frontend reads its tokens from localStorage before it starts.
    tokens = json.dumps(json.dumps(home.tokens.browser_storage(home.base_url)))
    await context.add_init_script(f"window.localStorage.setItem('hassTokens', {tokens});")
    # The card's test hook (card.sceneForTesting, card.timeForTesting).
    await context.add_init_script(path=probes_script())
    page = await context.new_page()
    dashboard = DashboardPage(name=name, page=page)

    def on_console(message: ConsoleMessage) -> None:
        if message.type == "error":
            dashboard.console_errors.append(f"{message.text} ({message.location.get('url', '')})")

    def on_page_error(error: Error) -> None:
        dashboard.console_errors.append(f"uncaught: {error.message}\n{error.stack or ''}")

    page.on("console", on_console)
    page.on("pageerror", on_page_error)
    page.on("request", lambda request: dashboard.requested_urls.append(request.url))
    await page.goto(home.dashboard_url)
    # The card. The frontend may show an error card in its place for a moment, until the card's
    # module has defined it; if the card never comes, the tests say what the page shows instead.
    with contextlib.suppress(PlaywrightTimeoutError):
        await page.locator("hui-view roomcanvas-card").first.wait_for(state="attached")
    return dashboard, context


@pytest_asyncio.fixture(loop_scope="module", scope="module")
async def desktop(browser: Browser, home: roomcanvas_demo.DemoHome) -> AsyncIterator[DashboardPage]:
    """The dashboard in a desktop-sized window (1280 x 800)."""
    dashboard, context = await open_dashboard(browser, home, "desktop", (1280, 800))
    yield dashboard
    await context.close()


@pytest_asyncio.fixture(loop_scope="module", scope="module")
async def phone(browser: Browser, home: roomcanvas_demo.DemoHome) -> AsyncIterator[DashboardPage]:
    """The dashboard on a phone-sized touch screen (390 x 844)."""
    dashboard, context = await open_dashboard(browser, home, "phone", (390, 844), mobile=True)
    yield dashboard
    await context.close()
