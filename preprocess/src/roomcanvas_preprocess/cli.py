"""Command line interface: ``roomcanvas-preprocess``."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence

from . import __version__


def build_parser() -> argparse.ArgumentParser:
    """Return the argument parser for ``roomcanvas-preprocess``."""
    parser = argparse.ArgumentParser(
        prog="roomcanvas-preprocess",
        description="Turn a RoomCanvas floor plan into a bundle.",
    )
    parser.add_argument("--version", action="version", version=f"%(prog)s {__version__}")
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line interface and return its exit code."""
    parser = build_parser()
    parser.parse_args(argv)
    parser.print_help()
    return 0


if __name__ == "__main__":
    sys.exit(main())
