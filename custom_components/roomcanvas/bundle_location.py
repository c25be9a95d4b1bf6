"""Where a config entry's bundle lives, and a first check that a folder holds a bundle.

Plain logic without Home Assistant, so it is tested directly.
"""

from __future__ import annotations

from pathlib import Path

from .const import BUNDLE_MANIFEST, EXAMPLE_BUNDLE_DIR, HOME_EXAMPLE, USER_BUNDLES_DIR


class BundleLocationError(ValueError):
    """A bundle folder that cannot be used; ``key`` is the config flow's error key."""

    def __init__(self, key: str, detail: str) -> None:
        super().__init__(detail)
        self.key = key
        self.detail = detail


def resolve_bundle_dir(config_dir: Path, home: str, bundle_path: str | None) -> Path:
    """Return the bundle folder for a home choice, refusing folders outside ``<config>/roomcanvas``.

    ``bundle_path`` is relative to ``<config>/roomcanvas/`` (for example ``"flat"``).
    """
    if home == HOME_EXAMPLE:
        directory = EXAMPLE_BUNDLE_DIR
    else:
        if not bundle_path or not bundle_path.strip():
            raise BundleLocationError("bundle_path_required", "no bundle folder was given")
        base = (config_dir / USER_BUNDLES_DIR).resolve()
        directory = (base / bundle_path.strip()).resolve()
        if directory != base and base not in directory.parents:
            raise BundleLocationError(
                "bundle_path_outside",
                f"{bundle_path!r} is outside {base}; put the bundle in a folder there",
            )
    if not directory.is_dir():
        raise BundleLocationError("bundle_not_found", f"{directory} is not a folder")
    if not (directory / BUNDLE_MANIFEST).is_file():
        raise BundleLocationError(
            "bundle_not_found", f"{directory} has no {BUNDLE_MANIFEST}; is it a RoomCanvas bundle?"
        )
    return directory
