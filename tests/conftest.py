"""Shared pytest set-up.

The Home Assistant test plugin puts its own ``custom_components`` package first on ``sys.path``;
importing ours here makes Python resolve this repository's integration.
"""

from __future__ import annotations

from custom_components.roomcanvas.const import DOMAIN

assert DOMAIN == "roomcanvas"
