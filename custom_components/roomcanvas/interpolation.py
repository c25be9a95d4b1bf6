"""Inverse distance weighting over geodesic distances, and room statistics of the result.

Plain module (numpy only, no Home Assistant). Distances are in metres, ``inf`` = unreachable.

IDW: the value at a point is ``sum(w_i * v_i) / sum(w_i)`` with ``w_i = d_i ** -power``
(``power`` defaults to 2) over the sources that have a value (not None / NaN) and reach the
point (finite distance). A source at distance 0 (at most ``EXACT_DISTANCE_M``) gives its own
value exactly (several such sources: their mean). The outdoor value is one more source, whose
distance is the outside field (the geodesic distance to the nearest opening to outside). When no
source reaches a point the result is None (NaN in the vectorised functions): the point has no
value, rather than a made-up one.

Room statistics are taken over the room's air volume: the free voxels of a per-room mask, each
standing for the same volume, so the volume-weighted mean is the mean over voxels. Rooms with
many voxels are subsampled evenly to at most ``max_samples`` voxels; the inverse-distance weights
of those samples are computed once per room, so recomputing after a sensor change is one small
matrix-vector product.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .distance_fields import DistanceFields

DEFAULT_POWER = 2.0
#: Distances up to this (metres) count as "at the source": IDW returns its value exactly.
EXACT_DISTANCE_M = 1e-9
#: Room weights use distances of at least this (metres), so a voxel centre on a sensor is finite.
MIN_WEIGHT_DISTANCE_M = 1e-6
DEFAULT_MAX_SAMPLES = 4096
#: The conventional id of the outside field in a bundle's distance_volumes.
OUTSIDE_FIELD = "outside"


def _as_values(values: Sequence[float | None] | NDArray[np.float64]) -> NDArray[np.float64]:
    """Source values with None -> NaN, as float64."""
    return np.array([math.nan if v is None else float(v) for v in values], dtype=np.float64)


def idw(
    distances: Sequence[float] | NDArray[np.float64],
    values: Sequence[float | None] | NDArray[np.float64],
    power: float = DEFAULT_POWER,
) -> float | None:
    """IDW at one point from per-source distances (metres, inf = unreachable) and values.

    Sources with no value (None / NaN) or an infinite distance are ignored; None when none is
    left. A source at distance <= EXACT_DISTANCE_M returns its value (the mean of such sources).
    """
    result = idw_many(np.asarray(distances, dtype=np.float64)[None, :], _as_values(values), power)
    return None if math.isnan(result[0]) else float(result[0])


def idw_many(
    distances: NDArray[np.float64],
    values: NDArray[np.float64],
    power: float = DEFAULT_POWER,
    gains: NDArray[np.float64] | None = None,
) -> NDArray[np.float64]:
    """IDW at many points: distances (n_points, n_sources) metres, values (n_sources, or
    n_points × n_sources) -> (n,).

    Same rules as ``idw``; NaN where no source reaches a point. ``gains`` (same shapes as
    values) multiply each source's weight; a gain of 0 leaves the source out.
    """
    if power <= 0:
        raise ValueError("power must be positive")
    d = np.asarray(distances, dtype=np.float64)
    v = np.broadcast_to(np.asarray(values, dtype=np.float64), d.shape)
    g = np.ones(d.shape) if gains is None else np.broadcast_to(np.asarray(gains, float), d.shape)
    usable = np.isfinite(d) & np.isfinite(v) & (g > 0)
    exact = usable & (d <= EXACT_DISTANCE_M)
    v_filled = np.where(usable, v, 0.0)
    with np.errstate(divide="ignore"):
        weights = np.where(usable & ~exact, g * np.maximum(d, EXACT_DISTANCE_M) ** -power, 0.0)
    total = weights.sum(axis=1)
    with np.errstate(invalid="ignore", divide="ignore"):
        result = (weights * v_filled).sum(axis=1) / total
        n_exact = exact.sum(axis=1)
        exact_mean = (exact * v_filled).sum(axis=1) / n_exact
    result = np.where(n_exact > 0, exact_mean, result)
    result[(n_exact == 0) & (total <= 0.0)] = math.nan
    return np.asarray(result)


@dataclass(frozen=True)
class SourceValues:
    """Current values: sensor id -> value (None = no current value), and the outdoor value."""

    sensors: Mapping[str, float | None]
    outdoor: float | None = None


class Interpolator:
    """IDW over a bundle's distance fields: one field per sensor plus the outside field."""

    def __init__(
        self,
        fields: DistanceFields,
        sensor_ids: Iterable[str] | None = None,
        outside_field: str | None = OUTSIDE_FIELD,
        power: float = DEFAULT_POWER,
    ) -> None:
        """Sensors are the fields named by ``sensor_ids`` (default: every field but the outside,
        sorted by id)."""
        if power <= 0:
            raise ValueError("power must be positive")
        self.fields = fields
        if outside_field is not None and outside_field not in fields.fields:
            outside_field = None
        self.outside_field = outside_field
        ids = sorted(fields.fields) if sensor_ids is None else list(sensor_ids)
        self.sensor_ids = [s for s in ids if s != outside_field]
        missing = [s for s in self.sensor_ids if s not in fields.fields]
        if missing:
            raise KeyError(f"no distance field for sensors {missing}")
        self.power = power

    @property
    def source_ids(self) -> list[str]:
        """Field ids in the order of the sources' columns: the sensors, then the outside field."""
        return self.sensor_ids + ([self.outside_field] if self.outside_field else [])

    def source_vector(self, values: SourceValues) -> NDArray[np.float64]:
        """Values in ``source_ids`` order, NaN for sensors without a value."""
        vector = [values.sensors.get(s) for s in self.sensor_ids]
        if self.outside_field:
            vector.append(values.outdoor)
        return _as_values(vector)

    def distances(self, points: ArrayLike) -> NDArray[np.float64]:
        """Geodesic distances (n_points, n_sources) in metres at points (n, 3) x, y, z metres."""
        columns = [self.fields.sample(s, points) for s in self.source_ids]
        return np.stack(columns, axis=1)

    def values_at(self, points: ArrayLike, values: SourceValues) -> NDArray[np.float64]:
        """Interpolated values at points (n, 3) x, y, z metres; NaN where no source reaches."""
        return idw_many(self.distances(points), self.source_vector(values), self.power)

    def value_at(self, point: Sequence[float], values: SourceValues) -> float | None:
        """Interpolated value at one point (x, y, z metres); None when no source reaches it."""
        result = self.values_at([list(point)], values)[0]
        return None if math.isnan(result) else float(result)

    def room(self, mask: NDArray[np.bool_], max_samples: int = DEFAULT_MAX_SAMPLES) -> RoomWeights:
        """Precomputed weights for a room given by its voxel mask [z, y, x]."""
        return RoomWeights.build(self, mask, max_samples)


@dataclass(frozen=True)
class RoomStatistics:
    """Statistics of the interpolated field over a room's volume.

    ``covered_fraction`` is the part of the room's volume some source reaches; the other
    figures are over that part. ``fraction_above`` / ``fraction_below`` are the parts of it
    strictly above / below the thresholds (None when no threshold was given).
    """

    mean: float | None
    minimum: float | None
    maximum: float | None
    fraction_above: float | None
    fraction_below: float | None
    covered_fraction: float


def statistics(
    samples: NDArray[np.float64], above: float | None = None, below: float | None = None
) -> RoomStatistics:
    """Statistics of equal-volume samples (NaN = not covered) with optional thresholds."""
    covered = samples[np.isfinite(samples)]
    n = samples.size
    if covered.size == 0:
        return RoomStatistics(None, None, None, None, None, 0.0)
    return RoomStatistics(
        mean=float(covered.mean()),
        minimum=float(covered.min()),
        maximum=float(covered.max()),
        fraction_above=None if above is None else float(np.mean(covered > above)),
        fraction_below=None if below is None else float(np.mean(covered < below)),
        covered_fraction=covered.size / n,
    )


class RoomWeights:
    """One room's sampled voxels and their inverse-distance weights to every source."""

    def __init__(
        self,
        index: NDArray[np.intp],
        weights: NDArray[np.float64],
        source_ids: Sequence[str],
        interpolator: Interpolator,
    ) -> None:
        """index: flat [z, y, x] voxel indices (n,); weights: (n, n_sources), 0 = unreachable."""
        self.index = index
        self.weights = weights
        self.source_ids = list(source_ids)
        self.interpolator = interpolator

    @classmethod
    def build(
        cls, interpolator: Interpolator, mask: NDArray[np.bool_], max_samples: int
    ) -> RoomWeights:
        """Sample a room's free voxels (mask [z, y, x]) evenly and weight them once."""
        fields = interpolator.fields
        if mask.shape != fields.geometry.shape:
            raise ValueError(f"room mask shape {mask.shape} != grid shape {fields.geometry.shape}")
        candidates = np.flatnonzero(mask)
        ids = interpolator.source_ids
        if candidates.size:
            # blocked voxels are unreachable in every field: keep air only
            reachable = np.zeros(candidates.size, dtype=np.bool_)
            for s in ids:
                reachable |= np.isfinite(fields.metres_at_voxels(s, candidates))
            candidates = candidates[reachable]
        if candidates.size > max_samples:
            picks = np.linspace(0, candidates.size - 1, max_samples).round().astype(np.intp)
            candidates = candidates[np.unique(picks)]
        distances = np.stack([fields.metres_at_voxels(s, candidates) for s in ids], axis=1).reshape(
            candidates.size, len(ids)
        )
        with np.errstate(divide="ignore"):
            weights = np.where(
                np.isfinite(distances),
                np.maximum(distances, MIN_WEIGHT_DISTANCE_M) ** -interpolator.power,
                0.0,
            )
        return cls(candidates, weights, ids, interpolator)

    def values(
        self, source_values: NDArray[np.float64], gains: NDArray[np.float64] | None = None
    ) -> NDArray[np.float64]:
        """Interpolated values at the samples for values in ``source_ids`` order (NaN = none),
        each source's weights multiplied by its gain (default 1; 0 leaves it out)."""
        have = np.isfinite(source_values)
        if gains is not None:
            have &= gains > 0
        w = self.weights[:, have]
        if gains is not None:
            w = w * gains[have][None, :]
        total = w.sum(axis=1)
        with np.errstate(invalid="ignore", divide="ignore"):
            result = (w @ source_values[have]) / total
        result[total <= 0.0] = math.nan
        return np.asarray(result)

    def statistics(
        self, values: SourceValues, above: float | None = None, below: float | None = None
    ) -> RoomStatistics:
        """Room statistics of the interpolated field for the current values."""
        return statistics(self.values(self.interpolator.source_vector(values)), above, below)


def sensor_mean(values: Iterable[float | None]) -> float | None:
    """Plain mean of the sensors in a room that have a value; None when none has."""
    present = [float(v) for v in values if v is not None and math.isfinite(v)]
    return sum(present) / len(present) if present else None
