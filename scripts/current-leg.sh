# shellcheck shell=bash
# What the current test leg is: the Home Assistant release users run today, on the Python it needs.
# Sourced by scripts/setup-current, scripts/in-current and scripts/test.

# Home Assistant 2026.3 and later need Python >= 3.14.2: Debian forky has it (3.14.8).
CURRENT_HA_VERSION="2026.12.2"
CURRENT_FRONTEND_VERSION="20261125.5"
# No release of the test plugin pins 2026.12.2; the newest (which pins 2026.10.4) is installed
# without its Home Assistant pin, and tests/ha_compat.py bridges the two changes it trips over.
CURRENT_PLUGIN_VERSION="0.13.375"
# ZHA 2.5.2 pins zigpy 2.5.2, which the package registry does not serve; 2.4.0 is its newest there
# and has the answer format of zigpy >= 0.92 that matters to us.
CURRENT_ZIGPY_VERSION="2.4.0"
CURRENT_PYTHON="python3.14"

# The chroot lives outside the repository (a bind mount of the repository inside it must never be
# reachable from the repository itself, e.g. by git clean).
CURRENT_CHROOT="${ROOMCANVAS_CURRENT_CHROOT:-/var/lib/roomcanvas/forky}"
# The virtual environment, as a path inside the chroot.
CURRENT_VENV="/opt/roomcanvas-venv"
