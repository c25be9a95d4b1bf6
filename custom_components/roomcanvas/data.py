"""Typed runtime data of a RoomCanvas config entry."""

from __future__ import annotations

from dataclasses import dataclass, field
from datetime import timedelta
from pathlib import Path
from typing import Any

from homeassistant.config_entries import ConfigEntry

from .bundle import Bundle
from .const import (
    CONF_BINDINGS,
    CONF_IDW_POWER,
    CONF_OUTDOOR,
    CONF_STALE_MINUTES,
    DEFAULT_IDW_POWER,
    DEFAULT_STALE_MINUTES,
)


@dataclass(slots=True)
class RoomCanvasData:
    """What a loaded RoomCanvas entry keeps at run time."""

    bundle: Bundle
    options: dict[str, Any] = field(default_factory=dict)

    @property
    def bundle_dir(self) -> Path:
        """The folder of the entry's bundle."""
        return self.bundle.directory

    @property
    def bindings(self) -> dict[str, dict[str, str]]:
        """Bundle sensor id -> quantity -> bound entity id."""
        return dict(self.options.get(CONF_BINDINGS, {}))

    @property
    def outdoor(self) -> list[str]:
        """Outdoor source entities in priority order (first with a current value wins)."""
        return list(self.options.get(CONF_OUTDOOR, []))

    @property
    def idw_power(self) -> float:
        """The power of inverse distance weighting."""
        return float(self.options.get(CONF_IDW_POWER, DEFAULT_IDW_POWER))

    @property
    def stale_after(self) -> timedelta | None:
        """How old a source's last report may be; None when staleness is turned off."""
        minutes = float(self.options.get(CONF_STALE_MINUTES, DEFAULT_STALE_MINUTES))
        return timedelta(minutes=minutes) if minutes > 0 else None


type RoomCanvasConfigEntry = ConfigEntry[RoomCanvasData]
