"""The RoomCanvas demo home: a real Home Assistant server with RoomCanvas set up as a user would.

Creates a throwaway Home Assistant configuration folder with the integration linked in, starts
Home Assistant on 127.0.0.1, onboards an owner account without a browser, adds the RoomCanvas
integration through Home Assistant's own config-flow REST API and a dashboard holding the
RoomCanvas card through the Lovelace websocket API. Then it keeps Home Assistant running until
Ctrl-C and prints Home Assistant's warnings and errors that concern RoomCanvas, or, with
``--check``, verifies the set-up and exits.

The end-to-end tests (``tests/e2e/``) use the same functions, so the demo and the tests cannot
drift apart. Every request goes to 127.0.0.1.

    python scripts/roomcanvas_demo.py [--port PORT] [--config DIR] [--check] [--at INSTANT]

Why one file of this size: the demo command and the end-to-end tests import it as one module
(``tests/e2e`` puts ``scripts/`` on the path). Splitting it by concern (configuration folder,
server process and clock, log reading, the HTTP/websocket client, the set-up steps) into a
package is planned with the split of the other large files; until then each concern
keeps to its own section below.
"""

from __future__ import annotations

import argparse
import asyncio
import contextlib
import importlib.util
import json
import os
import re
import secrets
import shlex
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
from collections.abc import AsyncIterator, Callable, Mapping, Sequence
from dataclasses import dataclass
from datetime import datetime
from pathlib import Path
from typing import Any, Final, Self
from zoneinfo import ZoneInfo

import aiohttp

REPO_ROOT: Final = Path(__file__).resolve().parent.parent
DOMAIN: Final = "roomcanvas"
#: The integration's folder in this repository; the demo links it into the configuration folder.
INTEGRATION_SOURCE: Final = REPO_ROOT / "custom_components" / DOMAIN
#: The built-in example home's bundle; the config flow's "example" choice needs it.
EXAMPLE_BUNDLE_MANIFEST: Final = INTEGRATION_SOURCE / "example" / "bundle.json"

HOST: Final = "127.0.0.1"
#: The demo home's time zone (configuration.yaml); an instant without an offset is read in it.
TIME_ZONE: Final = "Europe/Berlin"
#: A launcher (shell words) that runs a command in another environment, e.g. the newest release
#: on another Python (``scripts/in-current``): Home Assistant starts as ``LAUNCHER [env NAME=VALUE
#: ...] hass --config DIR ...`` there. Unset: this environment's ``hass``.
HASS_LAUNCHER_ENV: Final = "ROOMCANVAS_HASS_LAUNCHER"
#: Folders of that other environment (separated by ``os.pathsep``) that say nothing about a log
#: record's subject, like this environment's own (see ``local_paths``).
HASS_PATHS_ENV: Final = "ROOMCANVAS_HASS_PATHS"
#: Debian's libfaketime (package faketime), preloaded into Home Assistant to run it at another
#: instant (``--at``); the same path inside a Debian chroot.
FAKETIME_SHIM: Final = REPO_ROOT / "scripts" / "faketime"
#: Its thread-safe build: the plain one crashes Home Assistant (SIGSEGV) now and then at start.
FAKETIME_LIBRARIES: Final = (
    "/usr/lib/x86_64-linux-gnu/faketime/libfaketimeMT.so.1",
    "/usr/lib/aarch64-linux-gnu/faketime/libfaketimeMT.so.1",
    "/usr/lib/faketime/libfaketimeMT.so.1",
)
DEFAULT_PORT: Final = 8123
#: Where the integration serves the card's entry module (without its version query).
CARD_RESOURCE_PATH: Final = "/roomcanvas_static/roomcanvas-card.js"
CARD_TYPE: Final = "custom:roomcanvas-card"

#: Lovelace requires a hyphen in the URL path of a dashboard.
DASHBOARD_URL_PATH: Final = "roomcanvas-demo"
DASHBOARD_TITLE: Final = "RoomCanvas"
#: The dashboard's history graph shows this many rooms' mean temperatures: the entry's entities
#: with the translation key below, in the order the integration registered them. While the entry
#: has none, the dashboard has no history graph (a graph of missing entities shows an error).
HISTORY_GRAPH_ROOMS: Final = 2
ROOM_MEAN_TRANSLATION_KEY: Final = "mean_temperature"

#: Answers to the RoomCanvas config flow, keyed by the step id the flow asks. A step the flow asks
#: that is not in the table stops the demo with a message naming it; answers to steps it does not
#: ask are unused.
type FlowAnswers = Mapping[str, Mapping[str, Any]]
#: The built-in example home, with simulated sensors (no real sensors to bind).
EXAMPLE_HOME_ANSWERS: Final[FlowAnswers] = {
    "user": {"home": "example"},
    "example": {"simulated": True},
}

#: Aborts of a config flow that mean the entry exists already (a re-run on the same folder).
_ALREADY_SET_UP: Final = frozenset({"already_configured", "single_instance_allowed"})

#: Bounded waits, in seconds.
BOOT_TIMEOUT_S: Final = 180.0
STOP_TIMEOUT_S: Final = 60.0
REQUEST_TIMEOUT_S: Final = 30.0
ENTRY_LOAD_TIMEOUT_S: Final = 60.0
POLL_INTERVAL_S: Final = 0.2

#: Written into the configuration folder so a later run on the same folder can log in again.
OWNER_FILE: Final = "roomcanvas-demo-owner.json"
#: Home Assistant's console output of the current run: its whole log, and crashes before logging.
CONSOLE_LOG: Final = "home-assistant-console.log"

type Report = Callable[[str], None]


class DemoError(Exception):
    """A step of the demo failed; the message says which step and why."""


def say(message: str) -> None:
    """Print a progress line of the demo."""
    print(f"demo: {message}", file=sys.stderr, flush=True)


# --- The configuration folder -------------------------------------------------------------------


#: From this release on, Home Assistant keeps its HTTP settings in ``.storage/http``: an ``http:``
#: block in configuration.yaml becomes a trial that reverts to port 8123 on every interface after
#: five minutes unless confirmed in the frontend. Before it, only configuration.yaml sets them.
HTTP_SETTINGS_STORED_FROM: Final = (2026, 12)


#: Home Assistant's unit systems the demo can run with, and their temperature unit.
UNIT_SYSTEMS: Final = {"metric": "°C", "us_customary": "°F"}


def configuration_yaml(
    config_dir: Path, port: int, http_in_yaml: bool = True, unit_system: str = "metric"
) -> str:
    """Return the demo's configuration.yaml: only what a dashboard with RoomCanvas needs.

    No ``default_config:``: it brings integrations that reach for the internet (cloud, analytics,
    zeroconf, ...), and the demo runs without it. ``http_in_yaml`` False: no ``http:`` block
    (the settings are in ``.storage/http``, see ``write_http_settings``).
    """
    database = json.dumps(f"sqlite:///{config_dir.resolve() / 'home-assistant_v2.db'}")
    http = f'http:\n  server_host: "{HOST}"\n  server_port: {port}\n' if http_in_yaml else ""
    return f"""\
homeassistant:
  name: "RoomCanvas demo"
  latitude: 52.39
  longitude: 13.06
  elevation: 35
  time_zone: "{TIME_ZONE}"
  country: "DE"
  currency: "EUR"
  unit_system: "{unit_system}"

frontend:
{http}lovelace:
recorder:
  db_url: {database}
history:
api:
websocket_api:
config:
onboarding:
auth:
logger:
  default: warning
"""


#: The integrations Home Assistant sets up when onboarding's ``core_config`` step is posted. Three
#: reach for the internet (weather, radio stations, text to speech) and log errors without it.
ONBOARDING_NETWORK_INTEGRATIONS: Final = frozenset(
    {"google_translate", "met", "radio_browser", "shopping_list"}
)

#: Home Assistant's onboarding store (``.storage/onboarding``). The ``core_config`` step is marked
#: done before the first start, so it is never posted and ONBOARDING_NETWORK_INTEGRATIONS are never
#: set up. The location it would ask for is in configuration.yaml already.
_ONBOARDING_STORE: Final = {
    "version": 4,
    "minor_version": 1,
    "key": "onboarding",
    "data": {"done": ["core_config"]},
}


def write_http_settings(storage: Path, port: int) -> None:
    """Set the stored HTTP settings of Home Assistant 2026.12+ to ``HOST``:``port``.

    A new folder gets the store's first version (what older releases kept for recovery mode),
    which Home Assistant migrates and takes as its confirmed settings; a folder it has migrated
    already gets its confirmed settings changed and any trial dropped.
    """
    path = storage / "http"
    wanted: dict[str, Any] = {"server_host": [HOST], "server_port": port}
    document: dict[str, Any] | None = None
    if path.is_file():
        with contextlib.suppress(ValueError):
            document = json.loads(path.read_text("utf-8"))
    if not isinstance(document, dict) or document.get("version", 1) <= 1:
        document = {"version": 1, "minor_version": 1, "key": "http", "data": wanted}
    else:
        document["data"]["stable"].update(wanted)
        document["data"]["pending"] = None
    path.write_text(json.dumps(document, indent=2), "utf-8")


def prepare_config_dir(
    config_dir: Path, port: int, version: tuple[int, int] = (0, 0), unit_system: str = "metric"
) -> None:
    """Write the configuration for Home Assistant ``version`` (year, month) and link the
    integration in; keeps what a previous run stored."""
    if not (INTEGRATION_SOURCE / "manifest.json").is_file():
        raise DemoError(f"the integration is missing: {INTEGRATION_SOURCE / 'manifest.json'}")
    config_dir.mkdir(parents=True, exist_ok=True)
    stored = version >= HTTP_SETTINGS_STORED_FROM
    (config_dir / "configuration.yaml").write_text(
        configuration_yaml(config_dir, port, http_in_yaml=not stored, unit_system=unit_system),
        "utf-8",
    )

    components = config_dir / "custom_components"
    components.mkdir(exist_ok=True)
    link = components / DOMAIN
    if link.is_symlink() and link.resolve() != INTEGRATION_SOURCE.resolve():
        link.unlink()
    if not link.is_symlink():
        if link.exists():
            raise DemoError(f"{link} exists and is not the demo's link to {INTEGRATION_SOURCE}")
        link.symlink_to(INTEGRATION_SOURCE, target_is_directory=True)

    storage = config_dir / ".storage"
    storage.mkdir(exist_ok=True)
    onboarding = storage / "onboarding"
    if not onboarding.exists():
        onboarding.write_text(json.dumps(_ONBOARDING_STORE, indent=2), "utf-8")
    if stored:
        write_http_settings(storage, port)


def require_example_bundle() -> None:
    """Stop with a clear message when the example home's bundle is not in the integration."""
    if not EXAMPLE_BUNDLE_MANIFEST.is_file():
        missing = EXAMPLE_BUNDLE_MANIFEST.relative_to(REPO_ROOT)
        raise DemoError(
            f"the example home's bundle is missing: {missing} does not exist; "
            "the config flow's example home needs it"
        )


def require_frontend() -> None:
    """Stop with a clear message when Home Assistant's frontend is not installed (here; a server
    of HASS_LAUNCHER_ENV brings its own)."""
    if external_hass() is None and importlib.util.find_spec("hass_frontend") is None:
        raise DemoError(
            "Home Assistant's frontend is not installed in this environment; install "
            f"requirements_demo.txt (with Home Assistant's package constraints) into {sys.prefix}"
        )


def ensure_port_free(port: int) -> None:
    """Stop with a clear message when something listens on ``port`` of 127.0.0.1 already."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as probe:
        probe.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        try:
            probe.bind((HOST, port))
        except OSError as err:
            raise DemoError(
                f"port {port} on {HOST} is in use ({err.strerror}); choose another with --port, "
                "or --port 0 for a free one"
            ) from err


def free_port() -> int:
    """Return a TCP port on 127.0.0.1 that is free right now."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as probe:
        probe.bind((HOST, 0))
        port: int = probe.getsockname()[1]
        return port


# --- Home Assistant's log -----------------------------------------------------------------------

#: The first line of a record: a timestamp (Home Assistant 2026 adds the UTC offset, "+00:00"),
#: the level, the thread and the logger.
_RECORD_START = re.compile(
    r"^\d{4}-\d\d-\d\d[ T]\d\d:\d\d:\d\d(?:[.,]\d+)?(?: ?(?:Z|[+-]\d\d:?\d\d))? "
    r"(?P<level>DEBUG|INFO|WARNING|ERROR|CRITICAL) "
    r"\((?P<thread>[^)]*)\) \[(?P<logger>[^\]]+)\] "
)
_LEVELS: Final = {"DEBUG": 10, "INFO": 20, "WARNING": 30, "ERROR": 40, "CRITICAL": 50}


def local_paths(*more: Path) -> tuple[str, ...]:
    """Folders of this machine whose names say nothing about a log record's subject (a clone of
    the repository may well be called "roomcanvas"): the Python environment, the server's (see
    HASS_PATHS_ENV), the repository and ``more``, longest first so that nested folders are
    replaced whole."""
    folders = {sys.prefix, str(Path(sys.prefix).resolve()), str(REPO_ROOT)}
    folders.update(path for path in os.environ.get(HASS_PATHS_ENV, "").split(os.pathsep) if path)
    folders.update(str(folder) for folder in more)
    folders.update(str(folder.resolve()) for folder in more)
    return tuple(sorted(folders, key=len, reverse=True))


@dataclass(frozen=True)
class LogRecord:
    """One record of Home Assistant's log: its first line and any traceback lines after it."""

    level: str
    logger: str
    text: str
    #: Folders replaced before looking for RoomCanvas in the text (see ``local_paths``).
    ignored_paths: tuple[str, ...] = ()

    @property
    def concerns_roomcanvas(self) -> bool:
        """Whether the record names RoomCanvas: its logger, its message or its traceback (a file
        under ``custom_components/roomcanvas``), not merely a folder of this machine."""
        text = self.text
        for folder in self.ignored_paths:
            text = text.replace(folder, "<local>")
        return DOMAIN in text.lower()

    def at_least(self, level: str) -> bool:
        """Whether the record's level is ``level`` or more severe."""
        return _LEVELS[self.level] >= _LEVELS[level]


def is_untested_custom_integration_notice(record: LogRecord) -> bool:
    """Whether the record is the warning Home Assistant logs for every custom integration."""
    return "custom integration" in record.text and "not been tested" in record.text


def is_refused_request_notice(record: LogRecord) -> bool:
    """Whether the record is Home Assistant noting a request without valid login (a bundle file
    asked for without a token is refused with 401, as it must be; the notice is about the
    caller, not about RoomCanvas)."""
    return record.logger == "homeassistant.components.http.ban" and (
        "invalid authentication" in record.text
    )


def roomcanvas_problems(records: Sequence[LogRecord]) -> list[LogRecord]:
    """The warnings and errors that concern RoomCanvas (blocking calls in the event loop and
    deprecations are warnings), without the notice every custom integration gets and the notes
    on refused logins."""
    return [
        record
        for record in records
        if record.concerns_roomcanvas
        and record.at_least("WARNING")
        and not is_untested_custom_integration_notice(record)
        and not is_refused_request_notice(record)
    ]


class LogReader:
    """Reads Home Assistant's console log record by record, from where it stopped last time.

    ``ignored_paths`` (default: ``local_paths`` with the log's folder, the configuration folder)
    are replaced in the records' text before they are checked for RoomCanvas.
    """

    def __init__(self, path: Path, ignored_paths: tuple[str, ...] | None = None) -> None:
        self.path = path
        self.ignored_paths = local_paths(path.parent) if ignored_paths is None else ignored_paths
        self._offset = 0
        self._pending: list[str] = []

    @property
    def offset(self) -> int:
        """How many bytes of the file have been read."""
        return self._offset

    def read_new(self) -> list[LogRecord]:
        """Return the records completed since the last call (a record ends where the next starts).

        The last record of the file is held back until a further record starts or ``flush()``.
        """
        try:
            with self.path.open("rb") as log:
                log.seek(self._offset)
                chunk = log.read()
        except FileNotFoundError:
            return []
        # Only whole lines: a line still being written is read next time.
        whole = chunk[: chunk.rfind(b"\n") + 1]
        self._offset += len(whole)
        records: list[LogRecord] = []
        for line in whole.decode("utf-8", "replace").splitlines():
            if _RECORD_START.match(line) and self._pending:
                records.append(self._finish())
            if self._pending or _RECORD_START.match(line):
                self._pending.append(line)
        return records

    def flush(self) -> list[LogRecord]:
        """Return every record not returned yet, including the last one."""
        records = self.read_new()
        if self._pending:
            records.append(self._finish())
        return records

    def _finish(self) -> LogRecord:
        lines, self._pending = self._pending, []
        match = _RECORD_START.match(lines[0])
        assert match is not None
        return LogRecord(match["level"], match["logger"], "\n".join(lines), self.ignored_paths)


def log_tail(path: Path, lines: int = 40) -> str:
    """Return the last lines of a log file (or a note that it does not exist)."""
    try:
        text = path.read_text("utf-8", "replace")
    except FileNotFoundError:
        return f"({path} does not exist)"
    return "\n".join(text.splitlines()[-lines:])


# --- The Home Assistant process -----------------------------------------------------------------


def external_hass() -> list[str] | None:
    """The launcher of HASS_LAUNCHER_ENV, split into words, or None when it is not set."""
    command = os.environ.get(HASS_LAUNCHER_ENV, "").strip()
    return shlex.split(command) if command else None


def faketime_library() -> str:
    """Debian's libfaketime, or DemoError saying how to install it."""
    for library in FAKETIME_LIBRARIES:
        if Path(library).is_file():
            return library
    raise DemoError(
        "running Home Assistant at another instant (--at) needs libfaketime: "
        "apt-get install faketime"
    )


@dataclass(frozen=True)
class ServerClock:
    """The server's clock: ``offset_s`` seconds ahead of this machine's (negative: behind)."""

    offset_s: float = 0.0

    @classmethod
    def at(cls, instant: float | None) -> Self:
        """A clock that reads ``instant`` (a Unix time) now and runs on from there."""
        return cls(0.0 if instant is None else round(instant - time.time()))

    def now(self) -> float:
        """The server's current Unix time."""
        return time.time() + self.offset_s

    def describe(self) -> str:
        """Where the clock stands now, for the demo's messages ("" for the real clock)."""
        if self.offset_s == 0:
            return ""
        now = datetime.fromtimestamp(self.now(), ZoneInfo(TIME_ZONE))
        return f", its clock at {now.isoformat(timespec='seconds')} ({TIME_ZONE})"

    def environment(self) -> dict[str, str]:
        """The variables that run a process on this clock (libfaketime; none for the real one).

        The monotonic clock stays real: only the time of day and the date move.
        """
        if self.offset_s == 0:
            return {}
        return {
            "LD_PRELOAD": faketime_library(),
            "FAKETIME": f"{self.offset_s:+.0f}",
            "FAKETIME_DONT_FAKE_MONOTONIC": "1",
            # Works around Debian 12's libfaketime and time.sleep (see its docstring).
            "PYTHONPATH": str(FAKETIME_SHIM),
        }


def parse_instant(text: str, time_zone: str = TIME_ZONE) -> float:
    """An ISO 8601 date and time as a Unix time; without an offset, in ``time_zone``.

    Raises ValueError naming the expected form.
    """
    try:
        moment = datetime.fromisoformat(text.strip())
    except ValueError:
        raise ValueError(
            f"{text!r} is not a date and time like 2026-01-15T03:00 or 2026-07-15T12:00+02:00"
        ) from None
    if moment.tzinfo is None:
        moment = moment.replace(tzinfo=ZoneInfo(time_zone))
    return moment.timestamp()


def hass_start(variables: Mapping[str, str] | None = None) -> list[str]:
    """The command that starts Home Assistant with the environment ``variables``: this
    environment's ``hass``, or ``hass`` through the launcher of HASS_LAUNCHER_ENV."""
    assignments = [f"{name}={value}" for name, value in (variables or {}).items()]
    prefix = ["env", *assignments] if assignments else []
    launcher = external_hass()
    if launcher is not None:
        return [*launcher, *prefix, "hass"]
    hass = Path(sys.executable).with_name("hass")
    return [*prefix, *([str(hass)] if hass.is_file() else [sys.executable, "-m", "homeassistant"])]


def hass_version() -> tuple[int, int]:
    """The (year, month) of the Home Assistant that ``hass_start`` starts; DemoError if none."""
    try:
        answer = subprocess.run(
            [*hass_start(), "--version"],
            capture_output=True,
            text=True,
            timeout=REQUEST_TIMEOUT_S * 2,
            check=False,
        )
    except (OSError, subprocess.TimeoutExpired) as err:
        raise DemoError(f"cannot run Home Assistant ({' '.join(hass_start())}): {err}") from err
    match = re.search(r"(\d{4})\.(\d{1,2})\.", answer.stdout)
    if answer.returncode != 0 or match is None:
        raise DemoError(
            f"'{' '.join(hass_start())} --version' did not name a release: "
            f"{(answer.stdout + answer.stderr).strip()[-500:]}"
        )
    return int(match[1]), int(match[2])


def hass_command(config_dir: Path, clock: ServerClock = ServerClock()) -> list[str]:
    """Return the command that starts Home Assistant on ``config_dir`` on ``clock``."""
    start = hass_start(clock.environment())
    # --skip-pip: never install packages at run time (nothing the demo needs is missing).
    command = [*start, "--config", str(config_dir), "--log-no-color", "--skip-pip"]
    setpriv = shutil.which("setpriv")
    if setpriv is not None:
        # The parent-death signal: even when the demo is killed outright, Home Assistant gets
        # SIGTERM and does not outlive it.
        return [setpriv, "--pdeathsig", "TERM", "--", *command]
    return command


class HassServer:
    """A Home Assistant server in a child process, listening on 127.0.0.1:``port``."""

    def __init__(self, config_dir: Path, port: int, clock: ServerClock = ServerClock()) -> None:
        self.config_dir = config_dir
        self.port = port
        self.clock = clock
        self.log_path = config_dir / CONSOLE_LOG
        self._process: subprocess.Popen[bytes] | None = None

    @property
    def base_url(self) -> str:
        """The server's address, without a trailing slash."""
        return f"http://{HOST}:{self.port}"

    def start(self) -> None:
        """Start Home Assistant; its console output goes to ``log_path``."""
        if self._process is not None:
            raise DemoError("Home Assistant is started already")
        with self.log_path.open("wb") as log:
            # A process group of its own: Ctrl-C in the terminal reaches the demo, which then stops
            # Home Assistant in order, instead of both at once.
            self._process = subprocess.Popen(
                hass_command(self.config_dir, self.clock),
                stdin=subprocess.DEVNULL,
                stdout=log,
                stderr=subprocess.STDOUT,
                cwd=self.config_dir,
                start_new_session=True,
            )

    def exit_code(self) -> int | None:
        """The exit code once the process has ended, else None."""
        return None if self._process is None else self._process.poll()

    def stop(self, timeout_s: float = STOP_TIMEOUT_S) -> int | None:
        """Stop Home Assistant (SIGTERM, then SIGKILL after ``timeout_s``); return its exit code."""
        process = self._process
        if process is None:
            return None
        if process.poll() is None:
            process.terminate()
            try:
                process.wait(timeout=timeout_s)
            except subprocess.TimeoutExpired:
                with contextlib.suppress(ProcessLookupError):
                    os.killpg(process.pid, signal.SIGKILL)
                process.wait(timeout=timeout_s)
        return process.returncode

    def failure(self, what: str) -> DemoError:
        """An error about ``what`` that carries the end of Home Assistant's log."""
        return DemoError(
            f"{what}\nThe end of Home Assistant's log ({self.log_path}):\n{log_tail(self.log_path)}"
        )

    async def start_and_wait(self, http: aiohttp.ClientSession, report: Report) -> float:
        """Start Home Assistant and wait until it answers; return the seconds that took.

        On a moved clock, Debian 12's libfaketime now and then crashes Home Assistant (SIGSEGV)
        while it starts: then it is started again, at most twice, and the demo says so.
        """
        for attempt in range(3):
            self.start()
            try:
                return await self.wait_until_answering(http)
            except DemoError:
                if self.exit_code() != -signal.SIGSEGV or self.clock.offset_s == 0 or attempt == 2:
                    raise
                report(
                    "Home Assistant crashed at start under libfaketime (SIGSEGV); starting again"
                )
                self._process = None
        raise AssertionError("unreachable")

    async def wait_until_answering(
        self, http: aiohttp.ClientSession, timeout_s: float = BOOT_TIMEOUT_S
    ) -> float:
        """Wait until the HTTP server answers; return the seconds it took since ``start``."""
        started = time.monotonic()
        deadline = started + timeout_s
        while True:
            code = self.exit_code()
            if code is not None:
                raise self.failure(f"Home Assistant exited with code {code} before it answered")
            try:
                async with http.get(
                    f"{self.base_url}/manifest.json", allow_redirects=False
                ) as response:
                    await response.read()
                    return time.monotonic() - started
            except (aiohttp.ClientConnectionError, TimeoutError):
                pass
            if time.monotonic() > deadline:
                raise self.failure(
                    f"Home Assistant did not answer on {self.base_url} within {timeout_s:.0f} s"
                )
            await asyncio.sleep(POLL_INTERVAL_S)


# --- Talking to Home Assistant ------------------------------------------------------------------


@dataclass(frozen=True)
class Owner:
    """The owner account the demo creates (or logs in with, on a folder set up before)."""

    name: str
    username: str
    password: str
    language: str = "en"

    @classmethod
    def generated(cls) -> Self:
        """An owner with a fresh random password."""
        return cls(name="Demo Owner", username="demo", password=secrets.token_urlsafe(12))

    def save(self, config_dir: Path) -> None:
        """Keep the credentials in the configuration folder (readable by its owner only)."""
        path = config_dir / OWNER_FILE
        path.unlink(missing_ok=True)
        descriptor = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
        with os.fdopen(descriptor, "w", encoding="utf-8") as file:
            json.dump(
                {"name": self.name, "username": self.username, "password": self.password}, file
            )

    @classmethod
    def load(cls, config_dir: Path) -> Self | None:
        """The credentials a previous run saved in ``config_dir``, if any."""
        path = config_dir / OWNER_FILE
        if not path.is_file():
            return None
        data = json.loads(path.read_text("utf-8"))
        return cls(name=data["name"], username=data["username"], password=data["password"])


@dataclass(frozen=True)
class Tokens:
    """An owner's tokens, as ``/auth/token`` returned them."""

    access_token: str
    refresh_token: str
    token_type: str
    expires_in: int
    client_id: str
    issued_at: float

    def browser_storage(self, base_url: str) -> dict[str, Any]:
        """The ``hassTokens`` entry of the frontend's localStorage that logs a browser in."""
        return {
            "access_token": self.access_token,
            "token_type": self.token_type,
            "refresh_token": self.refresh_token,
            "expires_in": self.expires_in,
            "hassUrl": base_url,
            "clientId": self.client_id,
            "expires": int((self.issued_at + self.expires_in) * 1000),
        }


class HomeApi:
    """Home Assistant's REST API at ``base_url``, as the owner (once ``tokens`` is set)."""

    def __init__(
        self, http: aiohttp.ClientSession, base_url: str, clock: ServerClock = ServerClock()
    ) -> None:
        self.http = http
        self.base_url = base_url
        self.clock = clock
        self.tokens: Tokens | None = None

    @property
    def client_id(self) -> str:
        """The OAuth client id of the demo: the server's own address, as the frontend uses."""
        return f"{self.base_url}/"

    def _headers(self) -> dict[str, str]:
        if self.tokens is None:
            return {}
        return {"Authorization": f"Bearer {self.tokens.access_token}"}

    async def request(
        self,
        method: str,
        path: str,
        *,
        json_body: Any = None,
        form: Mapping[str, str] | None = None,
        expect: Sequence[int] = (200, 201),
        authenticated: bool = True,
    ) -> Any:
        """Send a request; return the decoded JSON answer, or raise DemoError with the body."""
        headers = self._headers() if authenticated else {}
        async with self.http.request(
            method,
            f"{self.base_url}{path}",
            json=json_body,
            data=dict(form) if form is not None else None,
            headers=headers,
            allow_redirects=False,
        ) as response:
            body = await response.text()
            if response.status not in expect:
                raise DemoError(f"{method} {path} answered {response.status}: {body[:500]}")
            if not body:
                return None
            try:
                return json.loads(body)
            except json.JSONDecodeError:
                return body

    async def get(self, path: str, **kwargs: Any) -> Any:
        """GET ``path``; see ``request``."""
        return await self.request("GET", path, **kwargs)

    async def post(self, path: str, json_body: Any = None, **kwargs: Any) -> Any:
        """POST ``json_body`` to ``path``; see ``request``."""
        return await self.request("POST", path, json_body=json_body, **kwargs)

    async def fetch_tokens(self, code: str) -> Tokens:
        """Exchange an authorization code for tokens, and use them from now on."""
        issued_at = self.clock.now()
        answer = await self.request(
            "POST",
            "/auth/token",
            form={"grant_type": "authorization_code", "code": code, "client_id": self.client_id},
            authenticated=False,
        )
        self.tokens = Tokens(
            access_token=answer["access_token"],
            refresh_token=answer["refresh_token"],
            token_type=answer["token_type"],
            expires_in=int(answer["expires_in"]),
            client_id=self.client_id,
            issued_at=issued_at,
        )
        return self.tokens


class HomeSocket:
    """Home Assistant's websocket API, authenticated as the owner."""

    def __init__(self, ws: aiohttp.ClientWebSocketResponse) -> None:
        self._ws = ws
        self._next_id = 1

    @classmethod
    @contextlib.asynccontextmanager
    async def connect(cls, api: HomeApi) -> AsyncIterator[HomeSocket]:
        """Open and authenticate a websocket connection; close it on exit."""
        if api.tokens is None:
            raise DemoError("the websocket API needs the owner's tokens; log in first")
        url = f"{api.base_url}/api/websocket"
        async with api.http.ws_connect(url, heartbeat=30) as ws:
            hello = await ws.receive_json(timeout=REQUEST_TIMEOUT_S)
            if hello.get("type") != "auth_required":
                raise DemoError(f"unexpected websocket greeting: {hello}")
            await ws.send_json({"type": "auth", "access_token": api.tokens.access_token})
            answer = await ws.receive_json(timeout=REQUEST_TIMEOUT_S)
            if answer.get("type") != "auth_ok":
                raise DemoError(f"websocket authentication failed: {answer}")
            yield cls(ws)

    async def call(self, command: str, **data: Any) -> Any:
        """Send a command and return its result; raise DemoError when it fails."""
        message_id = self._next_id
        self._next_id += 1
        await self._ws.send_json({"id": message_id, "type": command, **data})
        deadline = time.monotonic() + REQUEST_TIMEOUT_S
        while True:
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                raise DemoError(f"websocket command {command!r} got no answer")
            answer = await self._ws.receive_json(timeout=remaining)
            if answer.get("id") != message_id or answer.get("type") != "result":
                continue  # an event of a subscription, or an answer to an older command
            if not answer.get("success"):
                error = answer.get("error") or {}
                raise DemoError(
                    f"websocket command {command!r} failed: "
                    f"{error.get('code', '?')}: {error.get('message', answer)}"
                )
            return answer.get("result")


# --- Onboarding ---------------------------------------------------------------------------------


async def onboard(api: HomeApi, owner: Owner) -> Tokens:
    """Create the owner account and finish onboarding without a browser; return the tokens."""
    steps = await api.get("/api/onboarding", authenticated=False)
    done = {step["step"] for step in steps if step["done"]}
    if "user" in done:
        raise DemoError("this Home Assistant has an owner already; log in instead of onboarding")
    answer = await api.post(
        "/api/onboarding/users",
        {
            "client_id": api.client_id,
            "name": owner.name,
            "username": owner.username,
            "password": owner.password,
            "language": owner.language,
        },
        authenticated=False,
    )
    tokens = await api.fetch_tokens(answer["auth_code"])
    # "core_config" is marked done in the store before the first start (see _ONBOARDING_STORE).
    if "analytics" not in done:
        await api.post("/api/onboarding/analytics")
    if "integration" not in done:
        await api.post(
            "/api/onboarding/integration",
            {"client_id": api.client_id, "redirect_uri": f"{api.client_id}?auth_callback=1"},
        )
    steps = await api.get("/api/onboarding", authenticated=False)
    missing = [step["step"] for step in steps if not step["done"]]
    if missing:
        raise DemoError(f"onboarding is not finished; open steps: {', '.join(missing)}")
    return tokens


async def log_in(api: HomeApi, owner: Owner) -> Tokens:
    """Log the owner in through Home Assistant's login flow; return the tokens."""
    flow = await api.post(
        "/auth/login_flow",
        {
            "client_id": api.client_id,
            "handler": ["homeassistant", None],
            "redirect_uri": api.client_id,
        },
        authenticated=False,
    )
    result = await api.post(
        f"/auth/login_flow/{flow['flow_id']}",
        {"client_id": api.client_id, "username": owner.username, "password": owner.password},
        authenticated=False,
    )
    if result.get("type") != "create_entry":
        raise DemoError(f"logging in as {owner.username!r} failed: {result.get('errors', result)}")
    return await api.fetch_tokens(result["result"])


async def is_onboarded(api: HomeApi) -> bool:
    """Whether an owner account exists already (a folder that was set up before)."""
    answer = await api.request("GET", "/api/onboarding", expect=(200, 404), authenticated=False)
    if not isinstance(answer, list):
        return True  # the onboarding views are gone once onboarding is complete
    return any(step["step"] == "user" and step["done"] for step in answer)


async def wait_until_running(socket_api: HomeSocket, timeout_s: float = BOOT_TIMEOUT_S) -> None:
    """Wait until Home Assistant has finished starting (its state is RUNNING)."""
    deadline = time.monotonic() + timeout_s
    while True:
        config = await socket_api.call("get_config")
        if config.get("state") == "RUNNING":
            return
        if time.monotonic() > deadline:
            raise DemoError(f"Home Assistant is still {config.get('state')} after {timeout_s} s")
        await asyncio.sleep(POLL_INTERVAL_S)


# --- The integration ----------------------------------------------------------------------------


async def config_entries(api: HomeApi, domain: str = DOMAIN) -> list[dict[str, Any]]:
    """The config entries of ``domain``, as Home Assistant's REST API lists them."""
    entries: list[dict[str, Any]] = await api.get(
        f"/api/config/config_entries/entry?domain={domain}"
    )
    return entries


async def add_config_entry(
    api: HomeApi, answers: FlowAnswers, domain: str = DOMAIN, max_steps: int = 20
) -> dict[str, Any]:
    """Add an entry through the config-flow REST API, answering each step from ``answers``.

    Returns the entry (as the REST API shows it). A step without an answer, a step that refuses
    its answer and an abort stop with DemoError; an abort because the entry exists already (a
    re-run on the same folder) returns the existing entry.
    """
    result = await api.post("/api/config/config_entries/flow", {"handler": domain})
    answered: str | None = None
    for _ in range(max_steps):
        kind = result.get("type")
        if kind == "create_entry":
            entry: dict[str, Any] = result["result"]
            return entry
        if kind == "abort":
            reason = result.get("reason")
            existing = await config_entries(api, domain)
            if reason in _ALREADY_SET_UP and existing:
                return existing[0]
            raise DemoError(f"the {domain} config flow aborted: {reason}")
        if kind not in {"form", "menu"}:
            raise DemoError(
                f"the {domain} config flow returned a {kind!r} step, which the demo "
                f"cannot answer: {result}"
            )
        step_id = result["step_id"]
        errors = result.get("errors") or {}
        if errors and step_id == answered:
            raise DemoError(
                f"the {domain} config flow refused the answer to step {step_id!r} "
                f"{dict(answers[step_id])}: {errors} {result.get('description_placeholders') or ''}"
            )
        if step_id not in answers:
            raise DemoError(
                f"the {domain} config flow asks step {step_id!r}, which the demo has no answer "
                f"for (it answers {', '.join(sorted(answers)) or 'no step'})"
            )
        answered = step_id
        result = await api.post(
            f"/api/config/config_entries/flow/{result['flow_id']}", dict(answers[step_id])
        )
    raise DemoError(f"the {domain} config flow did not finish within {max_steps} steps")


async def wait_until_loaded(
    api: HomeApi, entry_id: str, timeout_s: float = ENTRY_LOAD_TIMEOUT_S
) -> None:
    """Wait until the entry is loaded; stop with its state and reason when it does not load."""
    deadline = time.monotonic() + timeout_s
    while True:
        entry = next((e for e in await config_entries(api) if e["entry_id"] == entry_id), None)
        if entry is None:
            raise DemoError(f"config entry {entry_id} does not exist")
        state = entry["state"]
        if state == "loaded":
            return
        if state not in {"not_loaded", "setup_in_progress", "setup_retry"} or (
            time.monotonic() > deadline
        ):
            raise DemoError(
                f"config entry {entry['title']!r} is {state}: {entry.get('reason') or 'no reason'}"
            )
        await asyncio.sleep(POLL_INTERVAL_S)


# --- The dashboard ------------------------------------------------------------------------------


async def room_mean_entities(
    socket_api: HomeSocket, entry_id: str, count: int = HISTORY_GRAPH_ROOMS
) -> list[str]:
    """The entity ids of the first ``count`` room mean temperatures of the entry."""
    registry = await socket_api.call("config/entity_registry/list")
    return [
        entity["entity_id"]
        for entity in registry
        if entity.get("config_entry_id") == entry_id
        and entity.get("translation_key") == ROOM_MEAN_TRANSLATION_KEY
    ][:count]


def dashboard_config(entry_id: str, history_entities: Sequence[str] = ()) -> dict[str, Any]:
    """The demo dashboard: the RoomCanvas card first, then a history graph of the room means."""
    cards: list[dict[str, Any]] = [{"type": CARD_TYPE, "entry": entry_id}]
    if history_entities:
        cards.append(
            {
                "type": "history-graph",
                "title": "Room temperatures",
                "hours_to_show": 24,
                "entities": list(history_entities),
            }
        )
    return {
        "title": DASHBOARD_TITLE,
        "views": [
            {
                "title": "Home",
                "path": "home",
                "type": "sections",
                "max_columns": 1,
                "sections": [{"type": "grid", "cards": cards}],
            }
        ],
    }


async def ensure_dashboard(
    socket_api: HomeSocket, url_path: str, config: Mapping[str, Any]
) -> None:
    """Create the dashboard (unless it exists) and save ``config`` as its configuration."""
    dashboards = await socket_api.call("lovelace/dashboards/list")
    if not any(dashboard.get("url_path") == url_path for dashboard in dashboards):
        await socket_api.call(
            "lovelace/dashboards/create",
            url_path=url_path,
            title=str(config.get("title", url_path)),
            icon="mdi:floor-plan",
            show_in_sidebar=True,
            require_admin=False,
        )
    await socket_api.call("lovelace/config/save", url_path=url_path, config=dict(config))


# --- The whole demo home ------------------------------------------------------------------------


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

    ``config_dir`` None: a temporary folder. ``port`` 0: a free port. ``at``: the Unix time the
    server's clock starts at (its date and time of day; None: now); it runs on from there.
    ``unit_system``: Home Assistant's (``metric`` or ``us_customary``, see UNIT_SYSTEMS).
    """
    if unit_system not in UNIT_SYSTEMS:
        raise DemoError(f"unit system {unit_system!r} is not one of {', '.join(UNIT_SYSTEMS)}")
    require_frontend()
    if answers.get("user", {}).get("home") == "example":
        require_example_bundle()
    if port == 0:
        port = free_port()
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


def dashboard_cards(view: Mapping[str, Any]) -> list[dict[str, Any]]:
    """The cards of a dashboard view, in masonry views and in the sections of sections views."""
    cards: list[dict[str, Any]] = list(view.get("cards", []))
    for section in view.get("sections", []):
        cards.extend(section.get("cards", []))
    return cards


# --- Command line -------------------------------------------------------------------------------


async def follow_log(home: DemoHome, stop: asyncio.Event, report: Report = print) -> int:
    """Print Home Assistant's warnings and errors that concern RoomCanvas until ``stop`` is set.

    Returns 0 when stopped, or 1 when Home Assistant exited by itself.
    """
    reader = LogReader(home.server.log_path)
    while not stop.is_set():
        offset = reader.offset
        records = reader.read_new()
        if reader.offset == offset:
            # Nothing new since the last look: the record held back is complete.
            records.extend(reader.flush())
        for record in roomcanvas_problems(records):
            report(record.text)
        if home.server.exit_code() is not None:
            for record in reader.flush():
                if record.at_least("ERROR"):
                    report(record.text)
            say(f"Home Assistant exited by itself (code {home.server.exit_code()})")
            return 1
        with contextlib.suppress(TimeoutError):
            await asyncio.wait_for(stop.wait(), timeout=0.5)
    return 0


async def run(args: argparse.Namespace) -> int:
    """Run the demo as the command line asked; return the exit code."""
    config_dir = None if args.config is None else Path(args.config)
    loop = asyncio.get_running_loop()
    main_task = asyncio.current_task()
    assert main_task is not None
    # SIGTERM while setting up: cancel, so Home Assistant is stopped on the way out (SIGINT does
    # the same through KeyboardInterrupt).
    loop.add_signal_handler(signal.SIGTERM, main_task.cancel)
    async with demo_home(
        config_dir=config_dir, port=args.port, at=args.at, unit_system=args.units
    ) as home:
        if args.check:
            problems = await check_demo_home(home)
            for problem in problems:
                say(f"check failed: {problem}")
            say(
                f"check: {'ok' if not problems else f'{len(problems)} problem(s)'} "
                f"(Home Assistant answered after {home.boot_seconds:.1f} s)"
            )
            return 1 if problems else 0
        print(
            f"\nRoomCanvas demo is running\n"
            f"  open       {home.dashboard_url}\n"
            f"  user name  {home.owner.username}\n"
            f"  password   {home.owner.password}\n"
            f"  config     {home.server.config_dir}\n"
            f"  log        {home.server.log_path}\n"
            f"Press Ctrl-C to stop. Warnings and errors concerning RoomCanvas follow.\n",
            flush=True,
        )
        stop = asyncio.Event()
        for signum in (signal.SIGINT, signal.SIGTERM):
            loop.add_signal_handler(signum, stop.set)
        code = await follow_log(home, stop)
        say("stopping Home Assistant")
        return code


def parse_args(argv: Sequence[str] | None = None) -> argparse.Namespace:
    """Parse the command line."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0] if __doc__ else None)
    parser.add_argument(
        "--port",
        type=int,
        default=DEFAULT_PORT,
        help=f"port on {HOST} (default {DEFAULT_PORT}; 0 picks a free one)",
    )
    parser.add_argument(
        "--config",
        metavar="DIR",
        help="Home Assistant configuration folder to use and keep "
        "(default: a temporary folder, removed on exit)",
    )
    parser.add_argument(
        "--check", action="store_true", help="set up, check that everything works, stop and exit"
    )
    parser.add_argument(
        "--at",
        metavar="INSTANT",
        help="run Home Assistant's clock from this date and time on, e.g. 2026-01-15T03:00 (in "
        f"the home's time zone, {TIME_ZONE}) or 2026-07-15T12:00+02:00; needs Debian's faketime "
        "(default: now)",
    )
    parser.add_argument(
        "--units",
        choices=sorted(UNIT_SYSTEMS),
        default="metric",
        help="Home Assistant's unit system (default metric: °C; us_customary: °F)",
    )
    args = parser.parse_args(argv)
    if not 0 <= args.port <= 65535:
        parser.error("--port must be between 0 and 65535")
    if args.at is not None:
        try:
            args.at = parse_instant(args.at)
        except ValueError as err:
            parser.error(f"--at: {err}")
    return args


def main(argv: Sequence[str] | None = None) -> int:
    """Command-line entry point."""
    args = parse_args(argv)
    try:
        return asyncio.run(run(args))
    except DemoError as err:
        say(f"error: {err}")
        return 1
    except KeyboardInterrupt:
        return 130
    except asyncio.CancelledError:
        return 143


if __name__ == "__main__":
    sys.exit(main())
