"""Loaded (through PYTHONPATH) into a Home Assistant that the demo runs at another instant.

Debian 12's libfaketime (0.9.10) fails ``clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME)`` with
EINVAL when the monotonic clock is left real, so ``time.sleep`` raises ``OSError``; waits with a
timeout (events, queues, conditions, the event loop) work. Where ``time.sleep`` fails, it sleeps
by waiting on an event that is never set. Newer libfaketime (0.9.12) needs nothing: then this
does nothing.
"""

from __future__ import annotations

import threading
import time


def _sleep_works() -> bool:
    try:
        time.sleep(0.0001)
    except OSError:
        return False
    return True


def _sleep(seconds: float) -> None:
    """``time.sleep`` by a wait with a timeout."""
    if seconds < 0:
        raise ValueError("sleep length must be non-negative")
    threading.Event().wait(seconds)


if not _sleep_works():
    time.sleep = _sleep
