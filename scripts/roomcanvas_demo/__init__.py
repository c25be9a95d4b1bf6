"""The RoomCanvas demo home: a real Home Assistant server with RoomCanvas set up as a user would.

Creates a throwaway Home Assistant configuration folder with the integration linked in, starts
Home Assistant on 127.0.0.1, onboards an owner account without a browser, adds the RoomCanvas
integration through Home Assistant's own config-flow REST API and a dashboard holding the
RoomCanvas card through the Lovelace websocket API. Then it keeps Home Assistant running until
Ctrl-C and prints Home Assistant's warnings and errors that concern RoomCanvas, or, with
``--check``, verifies the set-up and exits.

The end-to-end tests (``tests/e2e/``) use the same functions, so the demo and the tests cannot
drift apart. Every request goes to 127.0.0.1.

    python -m roomcanvas_demo [--port PORT] [--config DIR] [--check] [--at INSTANT] [--units U]

Its modules, one job each: ``common`` (what they all share), ``config_folder`` (the configuration
folder), ``server`` (the Home Assistant process and its clock), ``logs`` (reading its log),
``http_api`` and ``socket_api`` (its REST and websocket APIs), ``onboarding``, ``setup_flow``
(the RoomCanvas config flow), ``dashboard``, ``home`` (all of it together, and its check) and
``cli`` (the command line). This module names what the tests use.
"""

from __future__ import annotations

from .common import DOMAIN, HOST, REPO_ROOT, TIME_ZONE, DemoError, say
from .config_folder import (
    EXAMPLE_BUNDLE_MANIFEST,
    INTEGRATION_SOURCE,
    UNIT_SYSTEMS,
    configuration_yaml,
    prepare_config_dir,
)
from .dashboard import CARD_RESOURCE_PATH, CARD_TYPE, dashboard_cards, dashboard_config
from .home import DemoHome, check_demo_home, demo_home
from .http_api import HomeApi, Owner, Tokens
from .logs import (
    LogReader,
    LogRecord,
    is_untested_custom_integration_notice,
    log_tail,
    roomcanvas_problems,
)
from .onboarding import ONBOARDING_NETWORK_INTEGRATIONS, log_in, onboard
from .server import HassServer, ServerClock, parse_instant
from .setup_flow import EXAMPLE_HOME_ANSWERS, FlowAnswers, add_config_entry, config_entries
from .socket_api import HomeSocket

__all__ = [
    "CARD_RESOURCE_PATH",
    "CARD_TYPE",
    "DOMAIN",
    "EXAMPLE_BUNDLE_MANIFEST",
    "EXAMPLE_HOME_ANSWERS",
    "HOST",
    "INTEGRATION_SOURCE",
    "ONBOARDING_NETWORK_INTEGRATIONS",
    "REPO_ROOT",
    "TIME_ZONE",
    "UNIT_SYSTEMS",
    "DemoError",
    "DemoHome",
    "FlowAnswers",
    "HassServer",
    "HomeApi",
    "HomeSocket",
    "LogReader",
    "LogRecord",
    "Owner",
    "ServerClock",
    "Tokens",
    "add_config_entry",
    "check_demo_home",
    "config_entries",
    "configuration_yaml",
    "dashboard_cards",
    "dashboard_config",
    "demo_home",
    "is_untested_custom_integration_notice",
    "log_in",
    "log_tail",
    "onboard",
    "parse_instant",
    "prepare_config_dir",
    "roomcanvas_problems",
    "say",
]
