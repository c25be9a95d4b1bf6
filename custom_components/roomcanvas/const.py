"""Constants of the RoomCanvas integration."""

from __future__ import annotations

from pathlib import Path
from typing import Final

DOMAIN: Final = "roomcanvas"

#: Folder of the integration; every runtime file lives inside it (HACS installs only this folder).
INTEGRATION_DIR: Final = Path(__file__).parent
#: The built-in example home's bundle, committed with the integration.
EXAMPLE_BUNDLE_DIR: Final = INTEGRATION_DIR / "example"
#: The file that describes a bundle; its presence marks a folder as a bundle.
BUNDLE_MANIFEST: Final = "bundle.json"
#: Where users put their own bundles, relative to the Home Assistant configuration folder.
USER_BUNDLES_DIR: Final = "roomcanvas"

CONF_HOME: Final = "home"
CONF_BUNDLE_PATH: Final = "bundle_path"

HOME_EXAMPLE: Final = "example"
HOME_CUSTOM: Final = "custom"

# Options of an entry (entry.options), set up by the config flow and changed in the options flow.
CONF_BINDINGS: Final = "bindings"
CONF_OUTDOOR: Final = "outdoor"
CONF_IDW_POWER: Final = "idw_power"
CONF_STALE_MINUTES: Final = "stale_minutes"
CONF_SIMULATED: Final = "simulated"
CONF_ZIGBEE: Final = "zigbee"

DEFAULT_IDW_POWER: Final = 2.0
#: Minutes after which a source without a new report is left out; 0 turns this off.
DEFAULT_STALE_MINUTES: Final = 60
