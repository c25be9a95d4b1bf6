"""``roomcanvas.calibrate`` and ``roomcanvas.cancel_calibration``: a co-location calibration.

The sensors lie side by side for a while, then get new offsets; the arithmetic is in
``calibration.py``.
"""

from __future__ import annotations

from datetime import datetime, timedelta
from typing import Any

import voluptuous as vol
from homeassistant.components import persistent_notification
from homeassistant.core import (
    CALLBACK_TYPE,
    Event,
    EventStateChangedData,
    EventStateReportedData,
    HomeAssistant,
    ServiceCall,
    ServiceResponse,
    State,
    callback,
)
from homeassistant.exceptions import ServiceValidationError
from homeassistant.helpers import config_validation as cv
from homeassistant.helpers.event import (
    async_call_later,
    async_track_state_change_event,
    async_track_state_report_event,
)
from homeassistant.util import dt as dt_util
from homeassistant.util.hass_dict import HassKey

from ..calibration import (
    STATUS_DONE,
    CalibrationOutcome,
    Report,
    calibrate_quantity,
    outcome_markdown,
    parse_offsets,
)
from ..const import (
    CONF_CALIBRATION,
    DEFAULT_CALIBRATION_MINUTES,
    DEFAULT_CALIBRATION_QUANTITIES,
    DOMAIN,
    EVENT_CALIBRATION_FINISHED,
    MAX_CALIBRATION_MINUTES,
    MIN_CALIBRATION_MINUTES,
)
from ..data import RoomCanvasConfigEntry, async_update_options_and_reload
from ..sources import MEASURED_QUANTITIES, read_measurement
from .entry_lookup import ATTR_CONFIG_ENTRY_ID, service_entry

SERVICE_CALIBRATE = "calibrate"
SERVICE_CANCEL_CALIBRATION = "cancel_calibration"

CALIBRATE_SCHEMA = vol.Schema(
    {
        vol.Required(ATTR_CONFIG_ENTRY_ID): cv.string,
        vol.Optional("duration", default=DEFAULT_CALIBRATION_MINUTES): vol.All(
            vol.Coerce(int), vol.Range(MIN_CALIBRATION_MINUTES, MAX_CALIBRATION_MINUTES)
        ),
        vol.Optional("quantities"): vol.All(
            cv.ensure_list, [vol.In(MEASURED_QUANTITIES)], vol.Length(min=1)
        ),
        vol.Optional("sensors"): vol.All(cv.ensure_list, [cv.string], vol.Length(min=1)),
    }
)
CANCEL_CALIBRATION_SCHEMA = vol.Schema({vol.Required(ATTR_CONFIG_ENTRY_ID): cv.string})

#: The running calibration of each entry, and the result of each entry's last one.
_CALIBRATIONS: HassKey[dict[str, CalibrationRun]] = HassKey(f"{DOMAIN}_calibrations")
_LAST_CALIBRATIONS: HassKey[dict[str, dict[str, Any]]] = HassKey(f"{DOMAIN}_last_calibrations")

#: Why a run stopped before its end.
CANCELLED_BY_ACTION = "cancelled"
CANCELLED_BY_UNLOAD = "unloaded"
_CANCEL_TEXTS = {
    CANCELLED_BY_ACTION: "cancelled with roomcanvas.cancel_calibration",
    CANCELLED_BY_UNLOAD: "the home was reloaded or unloaded",
}


def _rounded(value: float | None) -> float | None:
    return None if value is None else round(value, 3)


def _local(moment: datetime) -> str:
    return dt_util.as_local(moment).strftime("%Y-%m-%d %H:%M")


class CalibrationRun:
    """A co-location calibration of one entry: records its sensors' reports, then finds offsets.

    Every value each bound entity reports (its state at the start, changes and unchanged
    reports) is kept uncalibrated, in the compute unit. At the end the offsets go into the
    entry's options (the entry then reloads), and a notification and an event tell the result.
    """

    def __init__(
        self,
        hass: HomeAssistant,
        entry: RoomCanvasConfigEntry,
        targets: dict[str, dict[str, str]],
        duration: timedelta,
    ) -> None:
        """``targets``: quantity -> bundle sensor id -> bound entity id."""
        self.hass = hass
        self.entry = entry
        self.targets = targets
        self.duration = duration
        self.started = dt_util.utcnow()
        self.ends = self.started + duration
        self.names = {s.id: s.name for s in entry.runtime_data.home.sensors}
        self.reports: dict[str, dict[str, list[Report]]] = {
            quantity: {sid: [] for sid in per} for quantity, per in targets.items()
        }
        self._by_entity: dict[str, list[tuple[str, str]]] = {}
        for quantity, per in targets.items():
            for sid, entity_id in per.items():
                self._by_entity.setdefault(entity_id, []).append((quantity, sid))
        self._unsubscribe: list[CALLBACK_TYPE] = []
        self._done = False

    @property
    def notification_id(self) -> str:
        """The notification that tells about the entry's calibration."""
        return f"{DOMAIN}_calibration_{self.entry.entry_id}"

    @callback
    def async_start(self) -> None:
        """Take the states at the start, follow every report, and end after the duration."""
        for entity_id in self._by_entity:
            self._record(entity_id, self.hass.states.get(entity_id), self.started)
        entities = sorted(self._by_entity)
        self._unsubscribe = [
            async_track_state_change_event(self.hass, entities, self._on_report),
            async_track_state_report_event(self.hass, entities, self._on_report),
            async_call_later(self.hass, self.duration, self._on_end),
        ]
        self.hass.data.setdefault(_CALIBRATIONS, {})[self.entry.entry_id] = self
        self.entry.async_on_unload(self._on_unload)
        sensors = ", ".join(
            dict.fromkeys(self.names.get(sid, sid) for per in self.targets.values() for sid in per)
        )
        persistent_notification.async_create(
            self.hass,
            f"Keep the sensors side by side until {_local(self.ends)}: {sensors}.",
            title=f"Calibrating the sensors of {self.entry.title}",
            notification_id=self.notification_id,
        )

    @callback
    def _on_report(
        self, event: Event[EventStateChangedData] | Event[EventStateReportedData]
    ) -> None:
        self._record(event.data["entity_id"], event.data["new_state"], dt_util.utcnow())

    def _record(self, entity_id: str, state: State | None, now: datetime) -> None:
        for quantity, sid in self._by_entity.get(entity_id, []):
            reading = read_measurement(state, entity_id, quantity, now, None)
            self.reports[quantity][sid].append((now, reading.value))

    def _stop(self) -> bool:
        """Stop following; False when the run had stopped already."""
        if self._done:
            return False
        self._done = True
        while self._unsubscribe:
            self._unsubscribe.pop()()
        runs = self.hass.data.get(_CALIBRATIONS, {})
        if runs.get(self.entry.entry_id) is self:
            del runs[self.entry.entry_id]
        return True

    @callback
    def _on_end(self, now: datetime) -> None:
        if not self._stop():
            return
        end = max(now, self.started)
        calibration = parse_offsets(self.entry.options.get(CONF_CALIBRATION))
        outcome = CalibrationOutcome(self.started, end)
        for quantity, reports in self.reports.items():
            outcome.quantities[quantity] = calibrate_quantity(
                quantity,
                reports,
                self.started,
                end,
                {sid: calibration.get(sid, {}).get(quantity, 0.0) for sid in reports},
            )
        self._tell(outcome)
        if outcome.status == STATUS_DONE:
            # The entry reloads with the new offsets.
            async_update_options_and_reload(
                self.hass,
                self.entry,
                {**self.entry.options, CONF_CALIBRATION: outcome.new_calibration(calibration)},
            )

    @callback
    def async_cancel(self, reason: str = CANCELLED_BY_ACTION) -> None:
        """Stop the run before its end; no offset changes."""
        if self._stop():
            self._tell(CalibrationOutcome(self.started, dt_util.utcnow(), cancelled=reason))

    @callback
    def _on_unload(self) -> None:
        self.async_cancel(CANCELLED_BY_UNLOAD)

    def result_data(self, outcome: CalibrationOutcome) -> dict[str, Any]:
        """The run's result as the event carries it: sensors with their names and entities."""
        data: dict[str, Any] = {ATTR_CONFIG_ENTRY_ID: self.entry.entry_id, **outcome.as_dict()}
        for quantity, result in data["quantities"].items():
            for sid, sensor in result["sensors"].items():
                sensor["name"] = self.names.get(sid, sid)
                sensor["entity_id"] = self.targets[quantity][sid]
        return data

    def _tell(self, outcome: CalibrationOutcome) -> None:
        """Keep the result for diagnostics, show it in a notification, fire the event."""
        data = self.result_data(outcome)
        self.hass.data.setdefault(_LAST_CALIBRATIONS, {})[self.entry.entry_id] = data
        text = outcome_markdown(
            outcome,
            self.names,
            cancelled=_CANCEL_TEXTS.get(outcome.cancelled or "", outcome.cancelled),
        )
        persistent_notification.async_create(
            self.hass,
            f"Sensors side by side from {_local(outcome.started)} to {_local(outcome.ended)}."
            f"\n\n{text}",
            title=f"Calibration of the sensors of {self.entry.title}",
            notification_id=self.notification_id,
        )
        self.hass.bus.async_fire(EVENT_CALIBRATION_FINISHED, data)

    def as_dict(self) -> dict[str, Any]:
        """The run's state so far (for diagnostics)."""
        return {
            "started": self.started.isoformat(),
            "ends": self.ends.isoformat(),
            "quantities": {
                quantity: {
                    sid: {
                        "entity_id": self.targets[quantity][sid],
                        "reports": sum(value is not None for _, value in reports),
                        "last_value": _rounded(reports[-1][1]) if reports else None,
                    }
                    for sid, reports in per.items()
                }
                for quantity, per in self.reports.items()
            },
        }


def running_calibration(hass: HomeAssistant, entry_id: str) -> CalibrationRun | None:
    """The entry's running calibration, if any."""
    return hass.data.get(_CALIBRATIONS, {}).get(entry_id)


def last_calibration(hass: HomeAssistant, entry_id: str) -> dict[str, Any] | None:
    """The result of the entry's last calibration since Home Assistant started, if any."""
    return hass.data.get(_LAST_CALIBRATIONS, {}).get(entry_id)


def calibration_targets(
    entry: RoomCanvasConfigEntry, quantities: list[str] | None, sensors: list[str] | None
) -> dict[str, dict[str, str]]:
    """Quantity -> sensor id -> entity of the sensors a calibration follows (in bundle order).

    Raises ServiceValidationError for an unknown sensor, or when a quantity asked for (or,
    without ``quantities``, every default quantity) has fewer than two bound sensors.
    """
    order = entry.runtime_data.home.sensor_ids
    unknown = [sid for sid in sensors or [] if sid not in order]
    if unknown:
        raise ServiceValidationError(
            translation_domain=DOMAIN,
            translation_key="calibration_unknown_sensor",
            translation_placeholders={"sensors": ", ".join(unknown), "known": ", ".join(order)},
        )
    bindings = entry.runtime_data.runtime.bindings
    targets: dict[str, dict[str, str]] = {}
    counts: dict[str, int] = {}
    for quantity in dict.fromkeys(quantities or DEFAULT_CALIBRATION_QUANTITIES):
        bound = {
            sid: bindings[sid][quantity]
            for sid in order
            if bindings.get(sid, {}).get(quantity) and (sensors is None or sid in sensors)
        }
        counts[quantity] = len(bound)
        if len(bound) >= 2:
            targets[quantity] = bound
    short = {q: n for q, n in counts.items() if n < 2}
    if not targets or (quantities and short):
        raise ServiceValidationError(
            translation_domain=DOMAIN,
            translation_key="calibration_too_few_sensors",
            translation_placeholders={
                "detail": ", ".join(f"{q}: {n}" for q, n in (short or counts).items())
            },
        )
    return targets


async def async_handle_calibrate(call: ServiceCall) -> ServiceResponse:
    """Start a co-location calibration of an entry's sensors; answer at once what it follows."""
    hass = call.hass
    entry = service_entry(hass, call.data[ATTR_CONFIG_ENTRY_ID])
    if (running := running_calibration(hass, entry.entry_id)) is not None:
        raise ServiceValidationError(
            translation_domain=DOMAIN,
            translation_key="calibration_running",
            translation_placeholders={"title": entry.title, "ends": _local(running.ends)},
        )
    targets = calibration_targets(entry, call.data.get("quantities"), call.data.get("sensors"))
    run = CalibrationRun(hass, entry, targets, timedelta(minutes=call.data["duration"]))
    run.async_start()
    return {
        "started": run.started.isoformat(),
        "ends": run.ends.isoformat(),
        "sensors": {quantity: list(per) for quantity, per in targets.items()},
    }


async def async_handle_cancel_calibration(call: ServiceCall) -> None:
    """Stop an entry's running calibration; its offsets stay as they were."""
    entry_id = call.data[ATTR_CONFIG_ENTRY_ID]
    run = running_calibration(call.hass, entry_id)
    if run is None:
        raise ServiceValidationError(
            translation_domain=DOMAIN, translation_key="calibration_not_running"
        )
    run.async_cancel(CANCELLED_BY_ACTION)
