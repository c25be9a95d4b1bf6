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
#: Seconds over which source changes are gathered into one recomputation of the home.
CONF_COALESCE_SECONDS: Final = "coalesce_seconds"
CONF_SIMULATED: Final = "simulated"
#: How openings to outside enter the field: "boundary" (default) or "outdoor" (the paper's rule).
CONF_WINDOW_RULE: Final = "window_rule"
CONF_ZIGBEE: Final = "zigbee"

DEFAULT_IDW_POWER: Final = 2.0
#: Minutes after which a source without a new report is left out; 0 turns this off.
DEFAULT_STALE_MINUTES: Final = 60
#: A burst of source changes (a Zigbee network rejoining, a scene) recomputes the home at once
#: for the first change and then at most once per this many seconds; 0 recomputes at every one.
DEFAULT_COALESCE_SECONDS: Final = 0.5

# Calibration offsets (entry.options[CONF_CALIBRATION]): bundle sensor id -> quantity -> offset,
# in the unit RoomCanvas computes in (K for temperature, percentage points for humidity, hPa
# for pressure). A value is used as reading + offset.
CONF_CALIBRATION: Final = "calibration"
#: Per quantity: the smallest and largest offset, and the step an offset is given in.
CALIBRATION_LIMITS: Final = {
    "temperature": (-5.0, 5.0, 0.05),
    "humidity": (-20.0, 20.0, 0.1),
    "pressure": (-20.0, 20.0, 0.1),
}
#: The unit an offset of each quantity is in.
CALIBRATION_UNITS: Final = {"temperature": "K", "humidity": "%", "pressure": "hPa"}
#: The quantities a co-location calibration measures when none are given.
DEFAULT_CALIBRATION_QUANTITIES: Final = ("temperature", "humidity")
#: Length of a co-location calibration run, in minutes: default, shortest and longest.
DEFAULT_CALIBRATION_MINUTES: Final = 60
MIN_CALIBRATION_MINUTES: Final = 5
MAX_CALIBRATION_MINUTES: Final = 1440
#: A sensor takes part in a calibration's result with at least this many reports during the run
#: (the state at the start counts as one) ...
CALIBRATION_MIN_REPORTS: Final = 3
#: ... and with a value at no less than this share of the run's grid times.
CALIBRATION_MIN_COVERAGE: Final = 0.5
#: The common time grid the sensors' readings are compared on, in seconds.
CALIBRATION_GRID_SECONDS: Final = 60
#: Fired when a co-location calibration ends (done, refused or cancelled).
EVENT_CALIBRATION_FINISHED: Final = "roomcanvas_calibration_finished"
