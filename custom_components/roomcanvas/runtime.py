"""The live side of a home: source states in, room values out, pushed to the entities.

``HomeRuntime`` is a push ``DataUpdateCoordinator`` (no ``update_interval``): it follows the bound
entities with ``async_track_state_change_event`` and, when one changes, recomputes and hands the
new ``Snapshot`` to its listeners (the entities, the card's subscriptions) with
``async_set_updated_data``. A timer only fires at the moment the oldest usable reading would turn
stale, so a sensor that stops reporting drops out. Every recomputation goes through
``async_recompute``: coalescing bursts of changes (a ``Debouncer`` that gathers the changed
quantities) fits in front of it.
"""

from __future__ import annotations

import logging
from collections.abc import Callable
from dataclasses import dataclass, field
from datetime import datetime, timedelta
from typing import Any

from homeassistant.config_entries import ConfigEntry
from homeassistant.core import CALLBACK_TYPE, Event, EventStateChangedData, HomeAssistant, callback
from homeassistant.helpers.debounce import Debouncer
from homeassistant.helpers.event import (
    async_track_point_in_utc_time,
    async_track_state_change_event,
)
from homeassistant.helpers.update_coordinator import DataUpdateCoordinator
from homeassistant.util import dt as dt_util

from .bundle import Bundle
from .bundle_model import Home, parse_home
from .const import DEFAULT_COALESCE_SECONDS, DOMAIN
from .room_values import RoomAggregator, RoomValue
from .sources import (
    MEASURED_QUANTITIES,
    QUANTITY_CONTACT,
    Reading,
    first_usable,
    read_contact,
    read_measurement,
)
from .units import converter, home_units

_LOGGER = logging.getLogger(__name__)


@dataclass(slots=True)
class Snapshot:
    """What the entities show: per quantity, room values; the outdoor readings; windows."""

    rooms: dict[str, dict[str, RoomValue]] = field(default_factory=dict)
    outdoor: dict[str, Reading | None] = field(default_factory=dict)
    #: Room id -> True when any of its watched windows is open, None when none reports.
    windows: dict[str, bool | None] = field(default_factory=dict)
    #: Quantity -> sensor id -> reading of its bound entity (calibrated).
    readings: dict[str, dict[str, Reading]] = field(default_factory=dict)
    #: Opening id (openings to outside) -> True open, False closed, None unknown.
    openings: dict[str, bool | None] = field(default_factory=dict)
    #: Quantity -> opening id -> the opening's own value (glass or outdoor air; None: none).
    opening_values: dict[str, dict[str, float | None]] = field(default_factory=dict)


class HomeRuntime(DataUpdateCoordinator[Snapshot]):
    """Follows a home's sources and keeps its room values current (``data``: the snapshot)."""

    def __init__(
        self,
        hass: HomeAssistant,
        *,
        bundle: Bundle,
        bindings: dict[str, dict[str, str]],
        outdoor_sources: list[str],
        stale_after: timedelta | None,
        aggregators: dict[str, RoomAggregator],
        calibration: dict[str, dict[str, float]] | None = None,
        config_entry: ConfigEntry[Any] | None = None,
        home: Home | None = None,
        coalesce: float = DEFAULT_COALESCE_SECONDS,
    ) -> None:
        """``aggregators`` hold one RoomAggregator per measured quantity; ``calibration`` the
        offsets by bundle sensor id and quantity (compute units); ``home`` the bundle's home
        (parsed from the bundle when not given); ``coalesce`` the seconds over which source
        changes are gathered into one recomputation (0: every change at once)."""
        super().__init__(
            hass,
            _LOGGER,
            config_entry=config_entry,
            name=f"{DOMAIN} {bundle.name}",
            update_interval=None,
        )
        self.data = Snapshot()
        self.bundle = bundle
        self.home = home if home is not None else parse_home(bundle.document)
        self.bindings = bindings
        self.stale_after = stale_after
        self.aggregators = aggregators
        self.calibration = calibration or {}
        sensors = {s.id: s for s in self.home.sensors}
        self._outdoor_sensor_ids = [sid for sid, s in sensors.items() if s.outdoor]
        self.outdoor_sources = outdoor_sources
        # Window contacts per room: a contact sensor watches an opening, or sits in the room.
        openings = {o.id: o for o in self.home.openings}
        outdoor_rooms = {r.id for r in self.home.rooms if r.outdoor}
        self._window_rooms: dict[str, str] = {}
        for sid, sensor in sensors.items():
            if QUANTITY_CONTACT not in sensor.quantities:
                continue
            room = sensor.room
            opening = openings.get(sensor.opening or "")
            if opening is not None:
                indoor = [r for r in opening.rooms if r is not None and r not in outdoor_rooms]
                room = indoor[0] if indoor else room
            if room is not None:
                self._window_rooms[sid] = room
        #: Contact sensor id -> the openings to outside it watches: its opening, or (a contact
        #: placed in a room) every opening of the room to outside.
        exterior = (
            {o.id: o for per in next(iter(aggregators.values())).openings.values() for o in per}
            if aggregators
            else {}
        )
        self._contact_openings: dict[str, list[str]] = {}
        for sid, sensor in sensors.items():
            if QUANTITY_CONTACT not in sensor.quantities:
                continue
            if (opening_id := sensor.opening) is not None:
                watched = [opening_id] if opening_id in exterior else []
            else:
                watched = [o.id for o in exterior.values() if o.room == sensor.room]
            self._contact_openings[sid] = watched
        self.exterior_openings = exterior
        self._unsubscribe: list[CALLBACK_TYPE] = []
        self._stale_timer: CALLBACK_TYPE | None = None
        self._stop_listeners: list[Callable[[], None]] = []
        #: Quantities changed since the last recomputation (None in it: everything).
        self._pending: set[str | None] = set()
        self.coalesce = max(0.0, coalesce)
        self._debouncer: Debouncer[None] = Debouncer(
            hass,
            _LOGGER,
            cooldown=self.coalesce,
            immediate=True,
            function=self._async_flush,
        )
        #: Source changes received and recomputations made (diagnostics, the load benchmark).
        self.changes_received = 0
        self.recomputations = 0

    @property
    def snapshot(self) -> Snapshot:
        """The current values (the coordinator's data)."""
        return self.data

    @property
    def window_rooms(self) -> set[str]:
        """Rooms with at least one window contact sensor in the bundle."""
        return set(self._window_rooms.values())

    @property
    def tracked_entities(self) -> set[str]:
        """Every entity whose state changes the home's values."""
        tracked = {e for per in self.bindings.values() for e in per.values()}
        return tracked | set(self.outdoor_sources)

    @callback
    def async_start(self) -> None:
        """Compute the first values and follow the sources."""
        self._unsubscribe.append(
            async_track_state_change_event(
                self.hass, sorted(self.tracked_entities), self._on_change
            )
        )
        self.async_recompute()

    @callback
    def async_add_stop_listener(self, listener: Callable[[], None]) -> CALLBACK_TYPE:
        """Call ``listener`` once when the runtime stops; returns the function that cancels it."""
        self._stop_listeners.append(listener)

        @callback
        def remove() -> None:
            if listener in self._stop_listeners:
                self._stop_listeners.remove(listener)

        return remove

    @callback
    def async_stop(self) -> None:
        """Stop following the sources; tell whoever asked (the card's subscriptions)."""
        for listener in list(self._stop_listeners):
            listener()
        self._stop_listeners.clear()
        self._debouncer.async_shutdown()
        self._pending.clear()
        while self._unsubscribe:
            self._unsubscribe.pop()()
        if self._stale_timer is not None:
            self._stale_timer()
            self._stale_timer = None

    @callback
    def _on_change(self, event: Event[EventStateChangedData]) -> None:
        entity_id = event.data["entity_id"]
        quantities = {
            quantity
            for per in self.bindings.values()
            for quantity, bound in per.items()
            if bound == entity_id
        }
        if entity_id in self.outdoor_sources or QUANTITY_CONTACT in quantities:
            # The outdoor value and the windows' state change every room's boundary.
            quantities.update(MEASURED_QUANTITIES)
        self.changes_received += 1
        if quantities:
            self._pending.update(quantities)
        else:
            self._pending.add(None)
        if self.coalesce > 0:
            self._debouncer.async_schedule_call()
        else:
            self._async_flush()

    @callback
    def _async_flush(self) -> None:
        """Recompute what changed since the last recomputation (the debouncer's function)."""
        if not self._pending:
            return
        pending, self._pending = self._pending, set()
        quantities = None if None in pending else {q for q in pending if q is not None}
        self.async_recompute(quantities=quantities)

    def _reading(
        self, entity_id: str, quantity: str, now: datetime, sensor_id: str | None = None
    ) -> Reading:
        state = self.hass.states.get(entity_id)
        if quantity == QUANTITY_CONTACT:
            return read_contact(state, entity_id)
        offset = self.calibration.get(sensor_id or "", {}).get(quantity, 0.0)
        return read_measurement(state, entity_id, quantity, now, self.stale_after, offset=offset)

    def open_states(self, contacts: dict[str, Reading]) -> dict[str, bool | None]:
        """Each opening to outside: open when a contact watching it says so, closed when its
        contacts all say closed, None (counted as closed) when none reports."""
        states: dict[str, bool | None] = dict.fromkeys(self.exterior_openings)
        for sid, watched in self._contact_openings.items():
            reading = contacts.get(sid)
            if reading is None or reading.value is None:
                continue
            for opening_id in watched:
                is_open = reading.value > 0.5
                states[opening_id] = bool(states[opening_id]) or is_open
        return states

    @callback
    def async_recompute(
        self, now: datetime | None = None, *, quantities: set[str] | None = None
    ) -> None:
        """Read the sources, recompute rooms, the outdoor values and windows, and push them.

        ``quantities`` limits the work to what the source changes can affect (None: everything).
        """
        self.recomputations += 1
        self.async_set_updated_data(self._compute(quantities))

    async def _async_update_data(self) -> Snapshot:
        """A refresh asked for (``homeassistant.update_entity``): everything anew."""
        return self._compute(None)

    def _compute(self, quantities: set[str] | None) -> Snapshot:
        """Return the snapshot after reading the sources of ``quantities`` (None: all)."""
        now = dt_util.utcnow()
        previous = self.snapshot
        everything = (*MEASURED_QUANTITIES, QUANTITY_CONTACT)
        chosen = (
            everything if quantities is None else tuple(q for q in everything if q in quantities)
        )
        snapshot = Snapshot(
            rooms=dict(previous.rooms),
            outdoor=dict(previous.outdoor),
            windows=dict(previous.windows),
            readings=dict(previous.readings),
            openings=dict(previous.openings),
            opening_values=dict(previous.opening_values),
        )
        for quantity in chosen:
            snapshot.readings[quantity] = {
                sid: self._reading(per[quantity], quantity, now, sid)
                for sid, per in self.bindings.items()
                if quantity in per
            }
        if QUANTITY_CONTACT in chosen:
            snapshot.openings = self.open_states(snapshot.readings[QUANTITY_CONTACT])
        for quantity in (q for q in chosen if q in MEASURED_QUANTITIES):
            readings = snapshot.readings[quantity]
            outdoor_candidates = [readings[s] for s in self._outdoor_sensor_ids if s in readings]
            outdoor_candidates += [self._reading(e, quantity, now) for e in self.outdoor_sources]
            outdoor = first_usable(outdoor_candidates)
            snapshot.outdoor[quantity] = outdoor
            aggregator = self.aggregators.get(quantity)
            if aggregator is not None:
                values = {sid: r.value for sid, r in readings.items()}
                outdoor_value = outdoor.value if outdoor else None
                rooms = aggregator.compute(
                    values, outdoor_value, quantity=quantity, open_states=snapshot.openings
                )
                snapshot.rooms[quantity] = rooms
                snapshot.opening_values[quantity] = aggregator.opening_values(
                    quantity, rooms, outdoor_value, snapshot.openings
                )
        if QUANTITY_CONTACT in chosen:
            contacts = snapshot.readings[QUANTITY_CONTACT]
            for room_id in self.window_rooms:
                states = [
                    contacts[sid].value
                    for sid, room in self._window_rooms.items()
                    if room == room_id and sid in contacts
                ]
                known = [v for v in states if v is not None]
                snapshot.windows[room_id] = any(v > 0.5 for v in known) if known else None
        self._schedule_staleness(snapshot, now)
        return snapshot

    def _schedule_staleness(self, snapshot: Snapshot, now: datetime) -> None:
        if self._stale_timer is not None:
            self._stale_timer()
            self._stale_timer = None
        if self.stale_after is None:
            return
        reported = [
            r.updated
            for per in snapshot.readings.values()
            for r in per.values()
            if r.usable and r.updated is not None
        ]
        reported += [r.updated for r in snapshot.outdoor.values() if r and r.updated]
        if not reported:
            return
        when = min(reported) + self.stale_after + timedelta(seconds=1)
        self._stale_timer = async_track_point_in_utc_time(
            self.hass, self._on_stale_timer, max(when, now + timedelta(seconds=1))
        )

    @callback
    def _on_stale_timer(self, now: datetime) -> None:
        self._stale_timer = None
        self.async_recompute()

    def room_attributes(self, quantity: str, room_id: str) -> dict[str, Any]:
        """Attributes of a room mean entity: sensor mean, sources used and left out."""
        readings = self.snapshot.readings.get(quantity, {})
        room_sensors = self.aggregators[quantity].sensors_in_room.get(room_id, [])
        value = self.snapshot.rooms.get(quantity, {}).get(room_id)
        used = [readings[s].entity_id for s in room_sensors if s in readings and readings[s].usable]
        left_out = {
            readings[s].entity_id: readings[s].problem
            for s in room_sensors
            if s in readings and not readings[s].usable
        }
        # In the entity's own unit: Home Assistant converts the state, not the attributes.
        convert = converter(quantity, home_units(self.hass.config.units.temperature_unit))
        sensor_mean = None if value is None else convert(value.sensor_mean)
        boundary = None if value is None else convert(value.boundary)
        return {
            "sensor_mean": None if sensor_mean is None else round(sensor_mean, 2),
            "interpolated": bool(value and value.interpolated),
            "sources": used,
            "left_out": left_out,
            # What the room's openings to outside add: closed glass or, open, outdoor air.
            "boundary": None if boundary is None else round(boundary, 2),
            "outdoor_air_in": bool(value and value.open),
        }
