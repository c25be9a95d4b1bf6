"""A small thermal model of a home, driving the example home's simulated sensors.

Each room is one well-mixed air node with an effective heat capacity (air plus the furniture and
wall surfaces that follow it within hours). Rooms exchange heat with each other through interior
walls and open doors, and with the outside through exterior walls, windows and the air that comes
in through gaps and open windows. The sun shines in through windows facing it; radiators follow a
day/night schedule; windows are opened now and then to air the rooms. Moisture from people,
cooking and showers raises the humidity, which ventilation carries away.

Plain logic without Home Assistant: the same inputs give the same values, so the simulated home
can be replayed (for a week of history on first start) and tested.
"""

from __future__ import annotations

import math
import random
from dataclasses import dataclass, field, replace
from datetime import UTC, datetime, timedelta
from typing import Literal
from zoneinfo import ZoneInfo

from ..sun import sun_position

#: Volumetric heat capacity of air, J/(m³·K).
AIR_HEAT_CAPACITY = 1206.0
#: Effective heat capacity per m³ of room, J/(m³·K): air plus furniture and wall surface layers.
ROOM_HEAT_CAPACITY = 20.0 * AIR_HEAT_CAPACITY
#: Thermal transmittance of an interior wall, W/(m²·K).
U_INTERIOR_WALL = 1.8
#: Heat exchange through an open interior door, W/K (buoyancy-driven air exchange).
OPEN_DOOR_CONDUCTANCE = 45.0
#: Thermal transmittance of an exterior wall (insulated older building), W/(m²·K).
U_EXTERIOR_WALL = 0.6
#: Thermal transmittance of a double-glazed window, W/(m²·K).
U_WINDOW = 1.3
#: Air changes per hour through gaps with every window closed.
INFILTRATION_ACH = 0.35
#: Air flow through an open window per m² of window, m³/s.
OPEN_WINDOW_FLOW = 0.12
#: Share of the sun's energy that passes the glazing.
GLAZING_G_VALUE = 0.55
#: Clear-sky direct normal irradiance at the top of the sky, W/m² (reduced by air mass).
SOLAR_CONSTANT_CLEAR = 1000.0
#: Simulation step, seconds.
STEP_SECONDS = 60.0

RoomUse = Literal["living", "kitchen", "bathroom", "bedroom", "hall", "other"]


@dataclass(frozen=True, slots=True)
class SimRoom:
    """A heated indoor room."""

    room_id: str
    volume_m3: float
    floor_area_m2: float
    use: RoomUse = "other"
    #: Exterior wall area without windows, m².
    exterior_wall_m2: float = 0.0
    #: Radiator power, W; 0 for an unheated room.
    heating_w: float = 0.0


@dataclass(frozen=True, slots=True)
class SimWindow:
    """A window (or balcony door) of a room, to the outside."""

    window_id: str
    room_id: str
    area_m2: float
    #: Direction the window faces (its outward normal), degrees clockwise from true north.
    azimuth_deg: float


@dataclass(frozen=True, slots=True)
class SimLink:
    """Two rooms next to each other: a shared interior wall, maybe with a door."""

    room_a: str
    room_b: str
    wall_area_m2: float
    has_door: bool = False


@dataclass(frozen=True, slots=True)
class SimHome:
    """What the model needs to know of a home."""

    rooms: tuple[SimRoom, ...]
    windows: tuple[SimWindow, ...]
    links: tuple[SimLink, ...]
    latitude: float
    longitude: float
    time_zone: str = "UTC"
    #: Seed of the occupants' habits (window airing, showers, cooking).
    seed: int = 1


@dataclass(slots=True)
class SimState:
    """The model's state at one moment."""

    moment: datetime
    temperature: dict[str, float]
    #: Absolute humidity per room, g/m³.
    moisture: dict[str, float]
    open_windows: frozenset[str] = field(default_factory=frozenset)
    outside_temperature: float = 0.0
    outside_humidity: float = 80.0


def saturation_vapour_density(temperature_c: float) -> float:
    """Return the saturation vapour density of air in g/m³ at a temperature in °C (Magnus)."""
    pressure_hpa = 6.112 * math.exp(17.62 * temperature_c / (243.12 + temperature_c))
    return 216.7 * pressure_hpa / (273.15 + temperature_c)


def relative_humidity(moisture_g_m3: float, temperature_c: float) -> float:
    """Return relative humidity in % for absolute humidity (g/m³) at a temperature (°C)."""
    return max(0.0, min(100.0, 100.0 * moisture_g_m3 / saturation_vapour_density(temperature_c)))


class ThermalModel:
    """Steps a home's room temperatures and humidities through time."""

    def __init__(self, home: SimHome) -> None:
        self.home = home
        self._zone = ZoneInfo(home.time_zone)
        self._rooms = {room.room_id: room for room in home.rooms}
        self._windows_of: dict[str, list[SimWindow]] = {r.room_id: [] for r in home.rooms}
        for window in home.windows:
            self._windows_of[window.room_id].append(window)

    # --- the weather -----------------------------------------------------------------------

    def outside(self, moment: datetime) -> tuple[float, float]:
        """Return the outside (temperature °C, relative humidity %) at a moment.

        A seasonal mean for a mid-latitude climate with a daily swing: coldest around 5:00 local
        time, warmest around 15:00; the night is damper than the afternoon.
        """
        local = moment.astimezone(self._zone)
        day_of_year = local.timetuple().tm_yday
        hemisphere = 1.0 if self.home.latitude >= 0 else -1.0
        season = -math.cos(2 * math.pi * (day_of_year - 20) / 365.25) * hemisphere
        mean = 9.5 + 9.5 * season
        swing = 3.0 + 2.5 * (season + 1) / 2
        hour = local.hour + local.minute / 60
        daily = math.cos(2 * math.pi * (hour - 15.0) / 24.0)
        temperature = mean + swing * daily
        humidity = 78.0 - 12.0 * daily - 6.0 * season
        return temperature, max(30.0, min(98.0, humidity))

    # --- the occupants -----------------------------------------------------------------------

    def _day_rng(self, local_date: str, what: str) -> random.Random:
        return random.Random(f"{self.home.seed}:{local_date}:{what}")

    def setpoint(self, room: SimRoom, moment: datetime) -> float:
        """Return the radiator thermostat's setpoint in °C."""
        local = moment.astimezone(self._zone)
        hour = local.hour + local.minute / 60
        day = 6.0 <= hour < 22.5
        if room.use == "bathroom":
            return 23.0 if day else 20.0
        if room.use == "bedroom":
            return 19.0 if day else 17.5
        return 21.0 if day else 18.0

    def open_windows(self, moment: datetime) -> frozenset[str]:
        """Return the windows that stand open: airing in the morning, after cooking, at times."""
        local = moment.astimezone(self._zone)
        minute_of_day = local.hour * 60 + local.minute
        date_key = local.date().isoformat()
        opened: set[str] = set()
        for window in self.home.windows:
            rng = self._day_rng(date_key, window.window_id)
            room = self._rooms[window.room_id]
            sessions: list[tuple[int, int]] = []
            if room.use == "bedroom" and rng.random() < 0.85:
                sessions.append((6 * 60 + 30 + rng.randrange(90), 8 + rng.randrange(15)))
            if room.use == "kitchen" and rng.random() < 0.6:
                sessions.append((18 * 60 + 45 + rng.randrange(60), 10 + rng.randrange(15)))
            if room.use == "bathroom" and rng.random() < 0.7:
                sessions.append((7 * 60 + 20 + rng.randrange(40), 10 + rng.randrange(10)))
            if room.use == "living" and rng.random() < 0.5:
                sessions.append((12 * 60 + rng.randrange(240), 10 + rng.randrange(20)))
            if any(start <= minute_of_day < start + length for start, length in sessions):
                opened.add(window.window_id)
        return frozenset(opened)

    def moisture_source(self, room: SimRoom, moment: datetime) -> float:
        """Return the moisture released into a room, g/s (people, cooking, showers)."""
        local = moment.astimezone(self._zone)
        minute_of_day = local.hour * 60 + local.minute
        rng = self._day_rng(local.date().isoformat(), f"moisture:{room.room_id}")
        person = 50.0 / 3600.0  # g/s while at rest
        if room.use == "bedroom":
            return 2 * person if minute_of_day < 6 * 60 + 30 or minute_of_day >= 22 * 60 else 0.0
        if room.use == "living":
            return 2 * person if 17 * 60 <= minute_of_day < 22 * 60 else 0.3 * person
        if room.use == "kitchen":
            dinner = 18 * 60 + rng.randrange(45)
            return 600.0 / 2400.0 if dinner <= minute_of_day < dinner + 40 else 0.0
        if room.use == "bathroom":
            shower = 6 * 60 + 45 + rng.randrange(45)
            return 450.0 / 900.0 if shower <= minute_of_day < shower + 15 else 0.0
        return 0.0

    # --- physics -----------------------------------------------------------------------------

    def clear_sky(self, moment: datetime) -> float:
        """Return the share of the sun's direct light that the day's clouds let through (0-1)."""
        local = moment.astimezone(self._zone)
        return 0.1 + 0.9 * self._day_rng(local.date().isoformat(), "sky").random()

    def solar_gain(
        self, window: SimWindow, elevation_deg: float, azimuth_deg: float, clear: float = 1.0
    ) -> float:
        """Return the sun's heat through a window in W (direct light times ``clear``, diffuse)."""
        if elevation_deg <= 0:
            return 0.0
        elevation = math.radians(elevation_deg)
        air_mass = 1.0 / max(math.sin(elevation), 0.05)
        direct_normal = SOLAR_CONSTANT_CLEAR * float(0.7 ** (air_mass**0.678))
        facing = math.cos(elevation) * math.cos(math.radians(azimuth_deg - window.azimuth_deg))
        diffuse = 0.12 * direct_normal * math.sin(elevation) + 20.0
        on_glass = clear * direct_normal * max(0.0, facing) + diffuse * 0.5
        return GLAZING_G_VALUE * window.area_m2 * on_glass

    def initial_state(self, moment: datetime) -> SimState:
        """Return a plausible state to start from: rooms at their setpoints, average humidity."""
        outside_t, outside_rh = self.outside(moment)
        temperature = {r.room_id: self.setpoint(r, moment) for r in self.home.rooms}
        moisture = {
            r.room_id: saturation_vapour_density(temperature[r.room_id]) * 0.45
            for r in self.home.rooms
        }
        return SimState(
            moment=moment,
            temperature=temperature,
            moisture=moisture,
            open_windows=self.open_windows(moment),
            outside_temperature=outside_t,
            outside_humidity=outside_rh,
        )

    def step(
        self, state: SimState, seconds: float = STEP_SECONDS, sun: tuple[float, float] | None = None
    ) -> SimState:
        """Advance the model by ``seconds`` (one explicit Euler step; stable for a minute).

        ``sun`` is the sun's (elevation, azimuth) in degrees at ``state.moment`` when the caller
        has it already; it is computed otherwise.
        """
        moment = state.moment
        if sun is None:
            elevations, azimuths = sun_position(
                [moment.timestamp()], self.home.latitude, self.home.longitude
            )
            sun = (float(elevations[0]), float(azimuths[0]))
        elevation, azimuth = sun
        outside_t, outside_rh = self.outside(moment)
        outside_moisture = saturation_vapour_density(outside_t) * outside_rh / 100.0
        open_now = self.open_windows(moment)
        clear = self.clear_sky(moment)
        heat = dict.fromkeys(self._rooms, 0.0)
        water = dict.fromkeys(self._rooms, 0.0)
        temperature = state.temperature
        moisture = state.moisture

        for link in self.home.links:
            conductance = U_INTERIOR_WALL * link.wall_area_m2
            exchange = 0.0
            if link.has_door:
                conductance += OPEN_DOOR_CONDUCTANCE
                exchange = OPEN_DOOR_CONDUCTANCE / AIR_HEAT_CAPACITY  # m³/s of air swapped
            flow = conductance * (temperature[link.room_b] - temperature[link.room_a])
            heat[link.room_a] += flow
            heat[link.room_b] -= flow
            vapour = exchange * (moisture[link.room_b] - moisture[link.room_a])
            water[link.room_a] += vapour
            water[link.room_b] -= vapour

        for room_id, room in self._rooms.items():
            t = temperature[room_id]
            windows = self._windows_of[room_id]
            conductance = U_EXTERIOR_WALL * room.exterior_wall_m2
            conductance += sum(U_WINDOW * w.area_m2 for w in windows)
            air_flow = INFILTRATION_ACH * room.volume_m3 / 3600.0
            air_flow += sum(
                OPEN_WINDOW_FLOW * w.area_m2 for w in windows if w.window_id in open_now
            )
            heat[room_id] += (conductance + AIR_HEAT_CAPACITY * air_flow) * (outside_t - t)
            heat[room_id] += sum(self.solar_gain(w, elevation, azimuth, clear) for w in windows)
            if room.heating_w > 0:
                # A thermostatic valve: proportional over 1 K, off while the window is open.
                demand = (self.setpoint(room, moment) + 0.5 - t) / 1.0
                if any(w.window_id in open_now for w in windows):
                    demand = 0.0
                heat[room_id] += room.heating_w * max(0.0, min(1.0, demand))
            water[room_id] += air_flow * (outside_moisture - moisture[room_id])
            water[room_id] += self.moisture_source(room, moment)

        new_temperature = {
            room_id: temperature[room_id]
            + heat[room_id] * seconds / (ROOM_HEAT_CAPACITY * room.volume_m3)
            for room_id, room in self._rooms.items()
        }
        # Walls and furniture buffer moisture too: an effective volume a few times the room's.
        new_moisture = {
            room_id: max(
                0.5,
                moisture[room_id] + water[room_id] * seconds / (4.0 * room.volume_m3),
            )
            for room_id, room in self._rooms.items()
        }
        for room_id, value in new_temperature.items():
            saturation = saturation_vapour_density(value)
            new_moisture[room_id] = min(new_moisture[room_id], saturation)
        return replace(
            state,
            moment=moment + timedelta(seconds=seconds),
            temperature=new_temperature,
            moisture=new_moisture,
            open_windows=open_now,
            outside_temperature=outside_t,
            outside_humidity=outside_rh,
        )

    def run(self, state: SimState, until: datetime) -> SimState:
        """Step the model from ``state`` until ``until`` (aware), in whole steps."""
        if until.tzinfo is None:
            raise ValueError("until must be timezone-aware")
        steps = max(0, int((until - state.moment).total_seconds() // STEP_SECONDS))
        start = state.moment.timestamp()
        elevations, azimuths = sun_position(
            [start + i * STEP_SECONDS for i in range(steps)],
            self.home.latitude,
            self.home.longitude,
        )
        for i in range(steps):
            state = self.step(state, sun=(float(elevations[i]), float(azimuths[i])))
        return state

    def humidity(self, state: SimState, room_id: str) -> float:
        """Return a room's relative humidity in % for a state."""
        return relative_humidity(state.moisture[room_id], state.temperature[room_id])


def utc(moment: datetime) -> datetime:
    """Return an aware datetime in UTC."""
    return moment.astimezone(UTC)
