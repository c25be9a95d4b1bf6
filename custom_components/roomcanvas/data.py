"""Typed runtime data of a RoomCanvas config entry."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from homeassistant.config_entries import ConfigEntry


@dataclass(slots=True)
class RoomCanvasData:
    """What a loaded RoomCanvas entry keeps at run time."""

    bundle_dir: Path


type RoomCanvasConfigEntry = ConfigEntry[RoomCanvasData]
