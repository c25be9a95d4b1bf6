"""A home's room values from its sensors: interpolated over each room's air, or plain means.

Plain logic without Home Assistant. With distance fields in the bundle, a room's value is the
volume-weighted mean of the IDW field over the room's air: the room's sensors and those of
other rooms reaching it through doors, and its openings to outside as boundaries (see
``boundary.py``: closed glass at its inner surface temperature, open windows as outdoor air).
Without fields, and as an attribute always, it is the plain mean of the room's sensors (the
paper's per-room display). Indoor sensors reach indoor rooms, outdoor sensors and the outdoor
value outdoor rooms (every sensor every room under the paper's rule); an outdoor room without
sensors of its own takes the outdoor value.

Recomputing after one sensor change is cheap: while the set of sources that have a value stays
the same, each room's mean is a fixed linear combination of the source values, whose
coefficients are computed once per set (one pass over the room's sampled voxels) and cached.
The boundary depends on the room's own value (glass is colder than the air by a share of the
difference to outside); being affine in it, the room value is solved in closed form.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from .boundary import (
    RULE_BOUNDARY,
    RULE_OUTDOOR,
    TEMPERATURE,
    Boundary,
    ExteriorOpening,
    exterior_openings,
    opening_values,
    outdoor_boundary,
    room_boundary,
    source_gain,
)
from .distance_fields import DistanceFields, GridGeometry
from .interpolation import (
    OUTSIDE_FIELD,
    Interpolator,
    RoomWeights,
    idw_many,
    sensor_mean,
    statistics,
)


@dataclass(frozen=True, slots=True)
class RoomValue:
    """One room's value of one quantity."""

    value: float | None
    #: Plain mean of the room's own sensors that have a value.
    sensor_mean: float | None
    #: True when ``value`` comes from the interpolated field, False for a plain mean.
    interpolated: bool
    #: What the room's openings add to its field: their (area-weighted) value and weight gain;
    #: None when they add nothing (no openings to outside, closed glass for humidity, no
    #: outdoor value).
    boundary: float | None = None
    boundary_gain: float = 0.0
    #: True when outdoor air comes in through an open opening (or by the paper's rule).
    open: bool = False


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
    """Computes every room's value of a quantity from the current source values."""

    def __init__(
        self,
        document: Mapping[str, Any],
        fields: DistanceFields | None = None,
        power: float = 2.0,
        rule: str = RULE_BOUNDARY,
    ) -> None:
        """``document`` is the bundle.json; ``fields`` its decoded distance fields, if any;
        ``rule`` how openings enter (``boundary.RULE_BOUNDARY`` or ``RULE_OUTDOOR``)."""
        self.rule = rule
        self.rooms = [dict(room) for room in document["rooms"]]
        self.sensors_in_room: dict[str, list[str]] = {room["id"]: [] for room in self.rooms}
        #: Sensors outdoors (on a balcony): like the outdoor value, they reach outdoor rooms only.
        self.outdoor_sensors = {s["sensor"] for s in document["sensors"] if s.get("outdoor")}
        #: Sensor id -> the room it is placed in (None: in none).
        self.sensor_room: dict[str, str | None] = {}
        for sensor in document["sensors"]:
            self.sensor_room[sensor["sensor"]] = sensor.get("room")
            if sensor.get("room") in self.sensors_in_room:
                self.sensors_in_room[sensor["room"]].append(sensor["sensor"])
        #: Indoor room id -> its openings to outside.
        self.openings: dict[str, list[ExteriorOpening]] = exterior_openings(document)
        self.interpolator: Interpolator | None = None
        self.weights: dict[str, RoomWeights] = {}
        self._coefficients: dict[tuple[Any, ...], NDArray[np.float64] | None] = {}
        self._levels = [dict(level) for level in document["levels"]]
        self._regions: NDArray[np.uint8] | None = None
        if fields is not None:
            sensor_ids = [s["sensor"] for s in document["sensors"] if s["sensor"] in fields.fields]
            self.interpolator = Interpolator(fields, sensor_ids, OUTSIDE_FIELD, power)
            levels = {level["id"]: level for level in document["levels"]}
            for room in self.rooms:
                mask = room_mask(fields.geometry, room, levels[room["level"]])
                self.weights[room["id"]] = self.interpolator.room(mask)

    def gain(self, room: Mapping[str, Any] | None, sensor_id: str) -> float:
        """A sensor's weight gain in a room's field (``None``: off every room), 0 where it does
        not reach: ``boundary.source_gain``."""
        return source_gain(
            self.rule,
            None if room is None else room["id"],
            room is not None and bool(room["outdoor"]),
            self.sensor_room.get(sensor_id),
            sensor_id in self.outdoor_sensors,
        )

    def boundary(
        self,
        room: Mapping[str, Any],
        quantity: str,
        outdoor: float | None,
        open_states: Mapping[str, bool | None],
    ) -> Boundary | None:
        """What a room's openings (an outdoor room: the outdoor air) add to its field."""
        if room["outdoor"] or self.rule == RULE_OUTDOOR:
            # The paper's rule: the outside at every opening, the field's outside source.
            return outdoor_boundary(outdoor)
        return room_boundary(
            quantity, self.openings.get(room["id"], []), open_states, outdoor, self.rule
        )

    def _vector(
        self,
        room: Mapping[str, Any],
        sensors: Mapping[str, float | None],
        boundary: Boundary | None,
    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """The room's source columns: values (NaN = left out; the boundary's column holds 0) and
        weight gains."""
        assert self.interpolator is not None
        gains = [self.gain(room, s) for s in self.interpolator.sensor_ids]
        values: list[float | None] = [
            sensors.get(s) if gain > 0 else None
            for s, gain in zip(self.interpolator.sensor_ids, gains, strict=True)
        ]
        if self.interpolator.outside_field:
            values.append(None if boundary is None else 0.0)
            gains.append(0.0 if boundary is None else boundary.gain)
        vector = np.array([math.nan if v is None else float(v) for v in values], dtype=np.float64)
        return vector, np.asarray(gains, dtype=np.float64)

    def _coefficients_for(
        self, room_id: str, have: NDArray[np.bool_], gains: NDArray[np.float64]
    ) -> NDArray[np.float64] | None:
        """Per source column: its share of the room's mean (0 where it has no value)."""
        key = (room_id, tuple(bool(h) for h in have), tuple(float(g) for g in gains[have]))
        if key in self._coefficients:
            return self._coefficients[key]
        weights = self.weights[room_id].weights[:, have] * gains[have][None, :]
        total = weights.sum(axis=1)
        reached = total > 0
        result: NDArray[np.float64] | None = None
        if reached.any():
            # mean over reached voxels of w_i / sum(w): the mean is linear in the values
            result = np.zeros(have.size, dtype=np.float64)
            result[have] = (weights[reached] / total[reached, None]).mean(axis=0)
        if len(self._coefficients) > 256:
            self._coefficients.clear()
        self._coefficients[key] = result
        return result

    def compute(
        self,
        sensors: Mapping[str, float | None],
        outdoor: float | None,
        *,
        quantity: str = TEMPERATURE,
        open_states: Mapping[str, bool | None] | None = None,
    ) -> dict[str, RoomValue]:
        """Return each room's value of ``quantity`` from sensor values by sensor id, the outdoor
        value and the open state of openings by opening id (missing or None: closed)."""
        states = open_states or {}
        result: dict[str, RoomValue] = {}
        for room in self.rooms:
            room_id = room["id"]
            plain = sensor_mean(sensors.get(s) for s in self.sensors_in_room[room_id])
            boundary = self.boundary(room, quantity, outdoor, states)
            value: float | None = None
            interpolated = False
            if self.interpolator is not None:
                vector, gains = self._vector(room, sensors, boundary)
                have = np.isfinite(vector)
                c = self._coefficients_for(room_id, have, gains) if have.any() else None
                if c is not None:
                    known = float(c[have] @ vector[have])
                    if boundary is not None and self.interpolator.outside_field:
                        share = float(c[-1])
                        # value = known + share * (slope * value + offset), solved for value
                        denominator = 1.0 - share * boundary.slope
                        if denominator > 1e-9:
                            value = (known + share * boundary.offset) / denominator
                    else:
                        value = known
                    interpolated = value is not None
            if value is None and plain is not None:
                value = plain
            elif value is None and room["outdoor"]:
                value = outdoor
            boundary_value = (
                None
                if boundary is None or (value is None and boundary.slope != 0.0)
                else boundary.value(0.0 if value is None else value)
            )
            result[room_id] = RoomValue(
                value,
                plain,
                interpolated,
                boundary_value,
                0.0 if boundary_value is None or boundary is None else boundary.gain,
                bool(boundary and boundary.open),
            )
        return result

    def opening_values(
        self,
        quantity: str,
        rooms: Mapping[str, RoomValue],
        outdoor: float | None,
        open_states: Mapping[str, bool | None] | None = None,
    ) -> dict[str, float | None]:
        """Each opening to outside's own value (see ``boundary.opening_values``)."""
        values: dict[str, float | None] = {}
        for room_id, openings in self.openings.items():
            room = rooms.get(room_id)
            values.update(
                opening_values(
                    quantity,
                    openings,
                    open_states or {},
                    None if room is None else room.value,
                    outdoor,
                    rule=self.rule,
                )
            )
        return values

    def share_above(
        self,
        room_id: str,
        threshold: float,
        sensors: Mapping[str, float | None],
        outdoor: float | None,
        *,
        quantity: str = TEMPERATURE,
        open_states: Mapping[str, bool | None] | None = None,
        rooms: Mapping[str, RoomValue] | None = None,
    ) -> float | None:
        """Return the fraction (0-1) of a room's air above ``threshold``; None without fields.

        ``rooms`` are the room values for these sources, when already computed.
        """
        weights = self.weights.get(room_id)
        if weights is None or self.interpolator is None:
            return None
        room = next(r for r in self.rooms if r["id"] == room_id)
        if rooms is None:
            rooms = self.compute(sensors, outdoor, quantity=quantity, open_states=open_states)
        solved = rooms[room_id]
        boundary = None
        if solved.boundary is not None:
            boundary = Boundary(0.0, solved.boundary, solved.boundary_gain, solved.open)
        vector, gains = self._vector(room, sensors, boundary)
        if boundary is not None and self.interpolator.outside_field:
            vector[-1] = boundary.offset
        stats = statistics(weights.values(vector, gains), above=threshold)
        return stats.fraction_above

    def regions(self) -> NDArray[np.uint8]:
        """Region of every voxel, flat [z, y, x]: 0 no room, 1 + i the bundle's room i (the
        first whose mask holds it), as the card's ``roomRegions``."""
        if self._regions is None:
            assert self.interpolator is not None
            geometry = self.interpolator.fields.geometry
            regions = np.zeros(geometry.shape, dtype=np.uint8)
            levels = {level["id"]: level for level in self._levels}
            for i, room in enumerate(self.rooms):
                mask = room_mask(geometry, room, levels[room["level"]]) & (regions == 0)
                regions[mask] = i + 1
            self._regions = regions.reshape(-1)
        return self._regions

    def field_values(
        self,
        index: NDArray[np.intp],
        sensors: Mapping[str, float | None],
        outdoor: float | None,
        rooms: Mapping[str, RoomValue],
    ) -> NDArray[np.float64]:
        """The field at voxels (flat [z, y, x] indices) as the card bakes it: each voxel's
        region decides which sources reach it, and the outside field carries its room's boundary
        (``rooms``: this quantity's ``compute`` answer). NaN where no source reaches."""
        interpolator = self.interpolator
        if interpolator is None:
            return np.full(index.shape, math.nan)
        fields = interpolator.fields
        ids = interpolator.source_ids
        distances = np.stack([fields.metres_at_voxels(s, index) for s in ids], axis=1).reshape(
            index.size, len(ids)
        )
        region = self.regions()[index]
        values = np.full(distances.shape, math.nan)
        gains = np.ones(distances.shape)
        paper = self.rule == RULE_OUTDOOR
        for r, room in enumerate([None, *self.rooms]):
            chosen = region == r
            for s, sensor_id in enumerate(interpolator.sensor_ids):
                value = sensors.get(sensor_id)
                gain = self.gain(room, sensor_id)
                if gain > 0 and value is not None:
                    values[chosen, s] = value
                    gains[chosen, s] = gain
            if interpolator.outside_field:
                boundary: float | None
                gain = 1.0
                if room is None:
                    boundary = outdoor if paper else None
                else:
                    solved = rooms[room["id"]]
                    boundary, gain = solved.boundary, solved.boundary_gain
                if boundary is not None:
                    values[chosen, -1] = boundary
                    gains[chosen, -1] = gain
        return idw_many(distances, values, interpolator.power, gains)
