"""A home's room values from its sensors: interpolated over each room's air, or plain means.

Plain logic without Home Assistant. With distance fields in the bundle, a room's value is the
volume-weighted mean of the IDW field over the room's air (the outdoor value entering through
windows); without them, and as an attribute always, it is the plain mean of the room's sensors
(the paper's per-room display). Indoor rooms leave the outdoor value and outdoor sensors out of
their value (they enter the card's surface view through the windows and balcony doors); an
outdoor room takes them as sources, and without sensors of its own it takes the outdoor value.

Recomputing after one sensor change is cheap: while the set of sources that have a value stays
the same, each room's mean is a fixed linear combination of the source values, whose
coefficients are computed once per set (one pass over the room's sampled voxels) and cached.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from .distance_fields import DistanceFields, GridGeometry
from .interpolation import OUTSIDE_FIELD, Interpolator, RoomWeights, sensor_mean, statistics


@dataclass(frozen=True, slots=True)
class RoomValue:
    """One room's value of one quantity."""

    value: float | None
    #: Plain mean of the room's own sensors that have a value.
    sensor_mean: float | None
    #: True when ``value`` comes from the interpolated field, False for a plain mean.
    interpolated: bool


def points_in_polygon(
    x: NDArray[np.float64], y: NDArray[np.float64], polygon: list[list[float]]
) -> NDArray[np.bool_]:
    """Return which plan points (x, y metres) lie inside a polygon (even-odd rule)."""
    inside = np.zeros(x.shape, dtype=np.bool_)
    count = len(polygon)
    for i in range(count):
        x1, y1 = polygon[i]
        x2, y2 = polygon[(i + 1) % count]
        crosses = (y1 > y) != (y2 > y)
        with np.errstate(divide="ignore", invalid="ignore"):
            at = x1 + (y - y1) * (x2 - x1) / (y2 - y1)
        inside ^= crosses & (x < at)
    return inside


def room_mask(
    geometry: GridGeometry, room: Mapping[str, Any], level: Mapping[str, Any]
) -> NDArray[np.bool_]:
    """Return the voxels [z, y, x] whose centres lie in a room, between its floor and ceiling.

    Bundle axes: X = plan x, Y up, Z = -plan y (metres).
    """
    nx, ny, nz = geometry.dims
    ox, oy, oz = geometry.origin
    size = geometry.voxel_size
    xs = ox + (np.arange(nx) + 0.5) * size
    ys = oy + (np.arange(ny) + 0.5) * size
    zs = oz + (np.arange(nz) + 0.5) * size
    plan_x, plan_y = np.meshgrid(xs, -zs)  # shape (nz, nx)
    footprint = points_in_polygon(plan_x, plan_y, room["polygon"])
    floor = float(level["elevation"])
    heights = (ys > floor) & (ys < floor + float(level["height"]))
    return footprint[:, None, :] & heights[None, :, None]


class RoomAggregator:
    """Computes every room's value of one quantity from the current source values."""

    def __init__(
        self,
        document: Mapping[str, Any],
        fields: DistanceFields | None = None,
        power: float = 2.0,
    ) -> None:
        """``document`` is the bundle.json; ``fields`` its decoded distance fields, if any."""
        self.rooms = [dict(room) for room in document["rooms"]]
        self.sensors_in_room: dict[str, list[str]] = {room["id"]: [] for room in self.rooms}
        #: Sensors outdoors (on a balcony): like the outdoor value, they stay out of indoor rooms.
        self.outdoor_sensors = {s["sensor"] for s in document["sensors"] if s.get("outdoor")}
        for sensor in document["sensors"]:
            if sensor.get("room") in self.sensors_in_room:
                self.sensors_in_room[sensor["room"]].append(sensor["sensor"])
        self.interpolator: Interpolator | None = None
        self.weights: dict[str, RoomWeights] = {}
        self._coefficients: dict[tuple[bool, ...], dict[str, NDArray[np.float64] | None]] = {}
        if fields is not None:
            sensor_ids = [s["sensor"] for s in document["sensors"] if s["sensor"] in fields.fields]
            self.interpolator = Interpolator(fields, sensor_ids, OUTSIDE_FIELD, power)
            levels = {level["id"]: level for level in document["levels"]}
            for room in self.rooms:
                mask = room_mask(fields.geometry, room, levels[room["level"]])
                self.weights[room["id"]] = self.interpolator.room(mask)

    def _source_vector(
        self, sensors: Mapping[str, float | None], outdoor: float | None
    ) -> NDArray[np.float64]:
        assert self.interpolator is not None
        values = [sensors.get(s) for s in self.interpolator.sensor_ids]
        if self.interpolator.outside_field:
            values.append(outdoor)
        return np.array([math.nan if v is None else float(v) for v in values], dtype=np.float64)

    def _coefficients_for(self, have: NDArray[np.bool_]) -> dict[str, NDArray[np.float64] | None]:
        key = tuple(bool(h) for h in have)
        cached = self._coefficients.get(key)
        if cached is None:
            cached = {}
            for room_id, weights in self.weights.items():
                w = weights.weights[:, have]
                total = w.sum(axis=1)
                reached = total > 0
                if not reached.any():
                    cached[room_id] = None
                    continue
                # mean over reached voxels of w_i / sum(w): the mean is linear in the values
                cached[room_id] = (w[reached] / total[reached, None]).mean(axis=0)
            if len(self._coefficients) > 64:
                self._coefficients.clear()
            self._coefficients[key] = cached
        return cached

    def _sources_for(
        self, room: Mapping[str, Any], sensors: Mapping[str, float | None], outdoor: float | None
    ) -> tuple[Mapping[str, float | None], float | None]:
        # An indoor room's value is its air as the indoor sensors see it: behind closed windows
        # the weather (the outdoor value, a balcony sensor) would drag a well-measured room
        # towards it. Outdoor rooms (a balcony) take every source.
        if room["outdoor"]:
            return sensors, outdoor
        return {k: v for k, v in sensors.items() if k not in self.outdoor_sensors}, None

    def compute(
        self, sensors: Mapping[str, float | None], outdoor: float | None
    ) -> dict[str, RoomValue]:
        """Return each room's value for sensor values by sensor id and the outdoor value.

        Indoor rooms leave the outdoor value and outdoor sensors out (see ``_sources_for``);
        outdoor rooms use them.
        """
        result: dict[str, RoomValue] = {}
        prepared: dict[bool, tuple[dict[str, NDArray[np.float64] | None], NDArray[np.float64]]] = {}
        for room in self.rooms:
            room_id = room["id"]
            plain = sensor_mean(sensors.get(s) for s in self.sensors_in_room[room_id])
            value: float | None = None
            interpolated = False
            if self.interpolator is not None:
                key = bool(room["outdoor"])
                if key not in prepared:
                    vector = self._source_vector(*self._sources_for(room, sensors, outdoor))
                    have = np.isfinite(vector)
                    coefficients = self._coefficients_for(have) if have.any() else {}
                    prepared[key] = (coefficients, vector[have])
                coefficients, vector = prepared[key]
                if (c := coefficients.get(room_id)) is not None:
                    value = float(c @ vector)
                    interpolated = True
            if value is None and plain is not None:
                value = plain
            elif value is None and room["outdoor"]:
                value = outdoor
            result[room_id] = RoomValue(value, plain, interpolated)
        return result

    def share_above(
        self,
        room_id: str,
        threshold: float,
        sensors: Mapping[str, float | None],
        outdoor: float | None,
    ) -> float | None:
        """Return the fraction (0-1) of a room's air above ``threshold``; None without fields."""
        weights = self.weights.get(room_id)
        if weights is None or self.interpolator is None:
            return None
        room = next(r for r in self.rooms if r["id"] == room_id)
        vector = self._source_vector(*self._sources_for(room, sensors, outdoor))
        stats = statistics(weights.values(vector), above=threshold)
        return stats.fraction_above
