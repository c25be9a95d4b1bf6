"""What every part of the demo shares: where the repository is, the address the server listens
on, the home's time zone, the bounded waits, and the error that stops the demo.
"""

from __future__ import annotations

import sys
from collections.abc import Callable
from pathlib import Path
from typing import Final

#: The repository (this package is its scripts/roomcanvas_demo).
REPO_ROOT: Final = Path(__file__).resolve().parents[2]
DOMAIN: Final = "roomcanvas"

#: Home Assistant listens here only, and every request of the demo goes here.
HOST: Final = "127.0.0.1"
#: The demo home's time zone (configuration.yaml); an instant without an offset is read in it.
TIME_ZONE: Final = "Europe/Berlin"

#: Bounded waits, in seconds.
BOOT_TIMEOUT_S: Final = 180.0
STOP_TIMEOUT_S: Final = 60.0
REQUEST_TIMEOUT_S: Final = 30.0
ENTRY_LOAD_TIMEOUT_S: Final = 60.0
POLL_INTERVAL_S: Final = 0.2

type Report = Callable[[str], None]


class DemoError(Exception):
    """A step of the demo failed; the message says which step and why."""


def say(message: str) -> None:
    """Print a progress line of the demo."""
    print(f"demo: {message}", file=sys.stderr, flush=True)
