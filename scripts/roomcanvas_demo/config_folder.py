"""The Home Assistant configuration folder the demo writes: configuration.yaml, the stored HTTP
settings and onboarding state, and the link to the integration of this repository.
"""

from __future__ import annotations

import contextlib
import json
from pathlib import Path
from typing import Any, Final

from .common import DOMAIN, HOST, REPO_ROOT, TIME_ZONE, DemoError
from .onboarding import ONBOARDING_STORE

#: The integration's folder in this repository; the demo links it into the configuration folder.
INTEGRATION_SOURCE: Final = REPO_ROOT / "custom_components" / DOMAIN
#: The built-in example home's bundle; the config flow's "example" choice needs it.
EXAMPLE_BUNDLE_MANIFEST: Final = INTEGRATION_SOURCE / "example" / "bundle.json"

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
        onboarding.write_text(json.dumps(ONBOARDING_STORE, indent=2), "utf-8")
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
