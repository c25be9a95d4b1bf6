"""Simulated sensors for the example home, driven by the thermal model.

The model runs in whole minutes of real time: on start it warms up over the past day and a half
(in the executor, so start-up never blocks the event loop), then it steps once a minute. Each
bundle sensor gets its own temperature, humidity and pressure readings (its room's value with a
small, fixed offset, as real sensors differ) and a window contact where it watches a window.
``SimulatedHome`` is a push ``DataUpdateCoordinator`` (its data: the model's state), so the
simulated entities are coordinator entities like the room entities.
"""

from __future__ import annotations

import hashlib
import logging
import math
from datetime import datetime, timedelta
from typing import Any

from homeassistant.config_entries import ConfigEntry
from homeassistant.core import CALLBACK_TYPE, HomeAssistant, callback
from homeassistant.helpers.event import async_track_time_interval
from homeassistant.helpers.update_coordinator import DataUpdateCoordinator
from homeassistant.util import dt as dt_util

from ..bundle import Bundle
from ..bundle_model import Home, Sensor, parse_home
from ..const import DOMAIN
from .home_model import simulated_home
from .thermal_model import STEP_SECONDS, SimState, ThermalModel

_LOGGER = logging.getLogger(__name__)

#: How far back the model starts, so rooms have settled when the first value is shown.
WARM_UP = timedelta(hours=36)
#: At most this much model time is caught up in one go (after the clock jumped).
MAX_CATCH_UP = timedelta(days=2)


def _offset(sensor_id: str, what: str, spread: float) -> float:
    """A fixed, sensor-specific offset in [-spread, spread]."""
    digest = hashlib.sha256(f"{sensor_id}:{what}".encode()).digest()
    return (digest[0] / 255.0 * 2.0 - 1.0) * spread


class SimulatedHome(DataUpdateCoordinator[SimState | None]):
    """The example home's simulated sensors, one thermal model behind them."""

    def __init__(
        self,
        hass: HomeAssistant,
        bundle: Bundle,
        time_zone: str,
        config_entry: ConfigEntry[Any] | None = None,
        home: Home | None = None,
    ) -> None:
        """Prepare the model for a bundle (``home``: its parsed home, read from the bundle
        when not given); nothing runs until ``async_start``."""
        super().__init__(
            hass,
            _LOGGER,
            config_entry=config_entry,
            name=f"{DOMAIN} simulated sensors",
            update_interval=None,
        )
        self.data = None
        self.bundle = bundle
        self.home = home if home is not None else parse_home(bundle.document)
        self.model = ThermalModel(simulated_home(bundle.document, time_zone))
        self._unsubscribe: CALLBACK_TYPE | None = None
        self._rooms = {room.room_id for room in self.model.home.rooms}

    async def async_start(self) -> None:
        """Warm the model up to now and step it every minute."""
        now = dt_util.utcnow()
        start = now - WARM_UP

        def warm_up() -> SimState:
            return self.model.run(self.model.initial_state(start), now)

        self.data = await self.hass.async_add_executor_job(warm_up)
        self._unsubscribe = async_track_time_interval(
            self.hass, self._on_tick, timedelta(seconds=STEP_SECONDS)
        )

    @callback
    def async_stop(self) -> None:
        """Stop stepping the model."""
        if self._unsubscribe is not None:
            self._unsubscribe()
            self._unsubscribe = None

    @property
    def state(self) -> SimState | None:
        """The model's current state (the coordinator's data); None before the warm-up."""
        return self.data

    @callback
    def _on_tick(self, now: datetime) -> None:
        state = self.data
        if state is None:
            return
        target = min(now, state.moment + MAX_CATCH_UP)
        if target - state.moment > MAX_CATCH_UP / 2:
            state = self.model.initial_state(now - timedelta(minutes=1))
        steps = int((target - state.moment).total_seconds() // STEP_SECONDS)
        for _ in range(max(steps, 0)):
            state = self.model.step(state)
        self.async_set_updated_data(state)

    def value(self, sensor: Sensor, quantity: str) -> float | bool | None:
        """Return a bundle sensor's current simulated reading of ``quantity``."""
        state = self.state
        if state is None:
            return None
        sensor_id = sensor.id
        room = sensor.room or ""
        indoor = room in self._rooms
        if quantity == "contact":
            opening = sensor.opening
            return bool(opening and opening in state.open_windows)
        if quantity == "pressure":
            hours = state.moment.timestamp() / 3600.0
            return round(1013.0 + 6.0 * math.sin(hours / 37.0) + _offset(sensor_id, "p", 0.8), 1)
        temperature = state.temperature[room] if indoor else state.outside_temperature
        temperature += _offset(sensor_id, "t", 0.35)
        if sensor.opening and state.open_windows:
            temperature -= 0.3 if sensor.opening in state.open_windows else 0.0
        if quantity == "temperature":
            return round(temperature, 2)
        humidity = (
            self.model.humidity(state, room) if indoor else state.outside_humidity
        ) + _offset(sensor_id, "h", 1.5)
        return round(max(0.0, min(100.0, humidity)), 1)
