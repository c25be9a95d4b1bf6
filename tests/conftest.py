"""Shared pytest set-up.

The Home Assistant test plugin puts its own ``custom_components`` package first on ``sys.path``;
importing ours here makes Python resolve this repository's integration.
"""

from __future__ import annotations

import os

from hypothesis import settings

from custom_components.roomcanvas.const import DOMAIN

assert DOMAIN == "roomcanvas"

# Property-based tests draw the same examples on every run (a fixed seed), so a test run is
# reproducible; HYPOTHESIS_PROFILE=explore draws new ones to search for new failures.
settings.register_profile("repeatable", derandomize=True, print_blob=True)
settings.register_profile("explore", derandomize=False, print_blob=True)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "repeatable"))
