"""The command line: run the demo home until Ctrl-C and print what concerns RoomCanvas in Home
Assistant's log, or, with ``--check``, set up, verify and exit.
"""

from __future__ import annotations

import argparse
import asyncio
import contextlib
import signal
from collections.abc import Sequence
from pathlib import Path

from . import __doc__ as PACKAGE_DOC
from .common import HOST, TIME_ZONE, DemoError, Report, say
from .config_folder import UNIT_SYSTEMS
from .home import DemoHome, check_demo_home, demo_home
from .logs import LogReader, roomcanvas_problems
from .server import DEFAULT_PORT, parse_instant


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
    parser = argparse.ArgumentParser(
        prog="roomcanvas_demo",
        description=PACKAGE_DOC.split("\n\n")[0] if PACKAGE_DOC else None,
    )
    parser.add_argument(
        "--port",
        type=int,
        default=DEFAULT_PORT,
        help=f"port on {HOST} (default {DEFAULT_PORT}; 0 picks a free one, with --config the same "
        "one on every start while it is free)",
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
