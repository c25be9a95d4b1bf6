"""The Home Assistant process: which ``hass`` starts (here or through a launcher), its clock
(libfaketime for another instant), its port, and starting, waiting for and stopping it.
"""

from __future__ import annotations

import asyncio
import contextlib
import importlib.util
import os
import re
import shlex
import shutil
import signal
import socket
import subprocess
import sys
import time
from collections.abc import Mapping
from dataclasses import dataclass
from datetime import datetime
from pathlib import Path
from typing import Final, Self
from zoneinfo import ZoneInfo

import aiohttp

from .common import (
    BOOT_TIMEOUT_S,
    HOST,
    POLL_INTERVAL_S,
    REPO_ROOT,
    REQUEST_TIMEOUT_S,
    STOP_TIMEOUT_S,
    TIME_ZONE,
    DemoError,
    Report,
)
from .logs import log_tail

#: A launcher (shell words) that runs a command in another environment, e.g. the newest release
#: on another Python (``scripts/in-current``): Home Assistant starts as ``LAUNCHER [env NAME=VALUE
#: ...] hass --config DIR ...`` there. Unset: this environment's ``hass``.
HASS_LAUNCHER_ENV: Final = "ROOMCANVAS_HASS_LAUNCHER"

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

#: Home Assistant's console output of the current run: its whole log, and crashes before logging.
CONSOLE_LOG: Final = "home-assistant-console.log"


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


#: The file in a demo's configuration folder that keeps the port ``--port 0`` picked for it.
PORT_FILE: Final = ".roomcanvas-demo-port"


def port_is_free(port: int) -> bool:
    """Whether nothing listens on ``port`` of 127.0.0.1."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as probe:
        probe.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        try:
            probe.bind((HOST, port))
        except OSError:
            return False
        return True


def kept_port(config_dir: Path) -> int:
    """The port ``--port 0`` picked for ``config_dir`` before, while it is free; otherwise a
    free one, kept in the folder for the next start.

    The browser's login belongs to the address: with the same port on every restart of a
    configuration folder, a tab left open keeps working.
    """
    path = config_dir / PORT_FILE
    with contextlib.suppress(OSError, ValueError):
        kept = int(path.read_text(encoding="utf-8").strip())
        if 1024 <= kept <= 65535 and port_is_free(kept):
            return kept
    port = free_port()
    config_dir.mkdir(parents=True, exist_ok=True)
    path.write_text(f"{port}\n", encoding="utf-8")
    return port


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


#: This machine's clock, the default of everything that takes a ServerClock.
REAL_CLOCK: Final = ServerClock()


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


def hass_command(config_dir: Path, clock: ServerClock = REAL_CLOCK) -> list[str]:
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

    def __init__(self, config_dir: Path, port: int, clock: ServerClock = REAL_CLOCK) -> None:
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
