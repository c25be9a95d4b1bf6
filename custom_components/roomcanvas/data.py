"""Typed runtime data of a RoomCanvas config entry."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from datetime import timedelta
from pathlib import Path
from typing import Any

from homeassistant.config_entries import ConfigEntry, ConfigEntryState
from homeassistant.core import HomeAssistant, callback

from .boundary import RULE_BOUNDARY, RULE_OUTDOOR
from .bundle import Bundle
from .bundle_model import Home
from .calibration import parse_offsets
from .const import (
    CONF_BINDINGS,
    CONF_CALIBRATION,
    CONF_COALESCE_SECONDS,
    CONF_IDW_POWER,
    CONF_OUTDOOR,
    CONF_SIMULATED,
    CONF_STALE_MINUTES,
    CONF_WINDOW_RULE,
    DEFAULT_COALESCE_SECONDS,
    DEFAULT_IDW_POWER,
    DEFAULT_STALE_MINUTES,
    DOMAIN,
)
from .runtime import HomeRuntime
from .simulation.sensors import SimulatedHome


@dataclass(frozen=True, slots=True)
class HomeOptions:
    """An entry's options, read once: bindings, outdoor sources and interpolation settings."""

    #: Bundle sensor id -> quantity -> bound entity id.
    bindings: dict[str, dict[str, str]] = field(default_factory=dict)
    #: Outdoor source entities in priority order (first with a current value wins).
    outdoor: list[str] = field(default_factory=list)
    idw_power: float = DEFAULT_IDW_POWER
    #: How old a source's last report may be; None when staleness is turned off.
    stale_after: timedelta | None = timedelta(minutes=DEFAULT_STALE_MINUTES)
    #: The example home's own simulated sensors feed it (no bindings needed).
    simulated: bool = False
    #: How openings to outside enter the field: ``boundary`` (closed glass at its inner surface
    #: temperature, open windows as outdoor air) or ``outdoor`` (the paper's rule).
    window_rule: str = RULE_BOUNDARY
    #: Bundle sensor id -> quantity -> calibration offset in the compute unit (K, % or hPa);
    #: a sensor's value is reading + offset. Zero offsets are left out.
    calibration: dict[str, dict[str, float]] = field(default_factory=dict)
    #: Seconds over which source changes are gathered into one recomputation (0: none).
    coalesce_seconds: float = DEFAULT_COALESCE_SECONDS

    @classmethod
    def from_options(cls, options: Mapping[str, Any]) -> HomeOptions:
        """Read an entry's options, with defaults for what is not set."""
        minutes = float(options.get(CONF_STALE_MINUTES, DEFAULT_STALE_MINUTES))
        return cls(
            bindings={
                str(sensor): {str(q): str(e) for q, e in per.items()}
                for sensor, per in dict(options.get(CONF_BINDINGS, {})).items()
            },
            outdoor=[str(e) for e in options.get(CONF_OUTDOOR, [])],
            idw_power=float(options.get(CONF_IDW_POWER, DEFAULT_IDW_POWER)),
            stale_after=timedelta(minutes=minutes) if minutes > 0 else None,
            simulated=bool(options.get(CONF_SIMULATED, False)),
            window_rule=RULE_OUTDOOR
            if options.get(CONF_WINDOW_RULE) == RULE_OUTDOOR
            else RULE_BOUNDARY,
            calibration=parse_offsets(options.get(CONF_CALIBRATION)),
            coalesce_seconds=max(
                0.0, float(options.get(CONF_COALESCE_SECONDS, DEFAULT_COALESCE_SECONDS))
            ),
        )


@dataclass(slots=True)
class RoomCanvasData:
    """What a loaded RoomCanvas entry keeps at run time."""

    bundle: Bundle
    #: The bundle's home as typed values, parsed once at set-up.
    home: Home
    options: HomeOptions
    runtime: HomeRuntime
    #: The example home's simulated sensors, when the entry uses them.
    simulation: SimulatedHome | None = None
    #: The registry id of the home's device, which room and simulated devices are attached to.
    home_device_id: str | None = None

    @property
    def bundle_dir(self) -> Path:
        """The folder of the entry's bundle."""
        return self.bundle.directory


type RoomCanvasConfigEntry = ConfigEntry[RoomCanvasData]


class EntryLookupError(LookupError):
    """No single loaded home answers a request; ``key`` says why."""

    def __init__(self, key: str, entries: list[RoomCanvasConfigEntry]) -> None:
        """``key``: ``not_found`` (no loaded entry has the id asked for), ``no_entry`` (none is
        loaded) or ``ambiguous_entry`` (several are, and none was asked for)."""
        super().__init__(key)
        self.key = key
        self.entries = entries


def loaded_entries(hass: HomeAssistant) -> list[RoomCanvasConfigEntry]:
    """Return the RoomCanvas entries that are set up."""
    return [
        entry
        for entry in hass.config_entries.async_entries(DOMAIN)
        if entry.state is ConfigEntryState.LOADED
    ]


def loaded_entry(hass: HomeAssistant, entry_id: str | None) -> RoomCanvasConfigEntry:
    """Return the loaded entry with ``entry_id``, or the only one; raise EntryLookupError."""
    entries = loaded_entries(hass)
    if entry_id is not None:
        for entry in entries:
            if entry.entry_id == entry_id:
                return entry
        reason = "not_found"
    elif len(entries) == 1:
        return entries[0]
    else:
        reason = "ambiguous_entry" if entries else "no_entry"
    raise EntryLookupError(reason, entries)


@callback
def async_update_options_and_reload(
    hass: HomeAssistant, entry: RoomCanvasConfigEntry, options: Mapping[str, Any]
) -> bool:
    """Save new options of an entry and reload it with them; False when nothing changed.

    Entries have no update listener (Home Assistant refuses one next to
    ``async_update_reload_and_abort`` from 2026.12): whoever changes options reloads.
    """
    if not hass.config_entries.async_update_entry(entry, options=options):
        return False
    hass.config_entries.async_schedule_reload(entry.entry_id)
    return True
