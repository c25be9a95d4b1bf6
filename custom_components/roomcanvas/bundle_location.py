"""Where a config entry's bundle lives, and a first check that a folder holds a bundle.

Plain logic without Home Assistant, so it is tested directly.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Final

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


@dataclass(frozen=True, slots=True)
class FoundBundle:
    """A folder under ``<config>/roomcanvas/`` that holds a bundle's manifest."""

    #: The folder relative to ``<config>/roomcanvas/``, as the flows take it (``"flat"``).
    path: str
    #: The home's name from its manifest; None when the manifest cannot be read.
    name: str | None

    @property
    def label(self) -> str:
        """How the flows offer it: the folder, and the home's name where it differs."""
        if self.name is None or self.name == self.path:
            return self.path
        return f"{self.path} ({self.name})"


#: How deep under ``<config>/roomcanvas/`` bundles are looked for (``flat``, ``homes/flat``).
FIND_DEPTH: Final = 2
#: At most this many bundles are offered.
MAX_FOUND: Final = 100


def find_bundles(config_dir: Path, max_manifest_bytes: int) -> list[FoundBundle]:
    """The bundle folders under ``<config>/roomcanvas/`` (blocking), sorted by path.

    A folder counts when it holds a ``bundle.json``; symbolic links are not followed out of
    the folder. The home's name is read from manifests of at most ``max_manifest_bytes``;
    whether the bundle is usable is checked when it is chosen.
    """
    base = config_dir / USER_BUNDLES_DIR
    if not base.is_dir():
        return []
    root = base.resolve()
    found: list[FoundBundle] = []
    for pattern in ("/".join(["*"] * depth) for depth in range(1, FIND_DEPTH + 1)):
        for manifest in sorted(base.glob(f"{pattern}/{BUNDLE_MANIFEST}")):
            folder = manifest.parent
            if not folder.resolve().is_relative_to(root) or not manifest.is_file():
                continue
            found.append(
                FoundBundle(
                    folder.relative_to(base).as_posix(), _home_name(manifest, max_manifest_bytes)
                )
            )
            if len(found) >= MAX_FOUND:
                return sorted(found, key=lambda f: f.path)
    return sorted(found, key=lambda f: f.path)


def _home_name(manifest: Path, max_bytes: int) -> str | None:
    try:
        if manifest.stat().st_size > max_bytes:
            return None
        document = json.loads(manifest.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, ValueError, RecursionError):
        return None
    name = document.get("name") if isinstance(document, dict) else None
    if not isinstance(name, str) or not name.strip():
        return None
    # One line of printable text, as short as a label should be.
    text = "".join(ch for ch in name if ch.isprintable()).strip()
    return text[:80] or None
