"""Calibration offsets of a home's sensors, and the arithmetic of a co-location calibration.

Offsets live in an entry's options under ``calibration``: bundle sensor id -> quantity -> offset,
in the unit RoomCanvas computes in (K for temperature, percentage points for humidity, hPa for
pressure). A sensor's value is ``reading + offset``.

A co-location calibration puts the sensors side by side for a while and records every value they
report (uncalibrated). Each quantity is then judged on a common time grid (once a minute): each
sensor holds its last report until the next one, the group's median at each grid time is the
reference, and a sensor's offset is the mean of (median - its reading) over the grid. A sensor
with too few reports, or with a value at too few grid times, keeps its old offset; with fewer
than two sensors left the quantity keeps all its old offsets. The spread is the standard
deviation of the calibrated readings about their median, over every sensor and grid time.

No ``homeassistant`` import: this module is tested directly.
"""

from __future__ import annotations

import math
import statistics
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from datetime import datetime, timedelta
from typing import Any

from .const import (
    CALIBRATION_GRID_SECONDS,
    CALIBRATION_LIMITS,
    CALIBRATION_MIN_COVERAGE,
    CALIBRATION_MIN_REPORTS,
    CALIBRATION_UNITS,
)

#: A sensor's report during a run: when, and its uncalibrated value (None: no usable value).
type Report = tuple[datetime, float | None]

#: Why a sensor keeps its old offset.
TOO_FEW_REPORTS = "too_few_reports"
TOO_LITTLE_COVERAGE = "too_little_coverage"
NO_OVERLAP = "no_overlap"
OUT_OF_RANGE = "offset_out_of_range"
TOO_FEW_SENSORS = "too_few_sensors"

#: Outcomes of a quantity, and of a whole run.
STATUS_DONE = "done"
STATUS_REFUSED = "refused"
STATUS_CANCELLED = "cancelled"

REASON_TEXTS = {
    TOO_FEW_REPORTS: "fewer than {min_reports} reports",
    TOO_LITTLE_COVERAGE: "a value at less than {min_coverage} of the run",
    NO_OVERLAP: "never reported together with another sensor",
    OUT_OF_RANGE: "the offset would be beyond ±{limit} {unit}",
    TOO_FEW_SENSORS: "fewer than two sensors could be used",
}
QUANTITY_NAMES = {"temperature": "Temperature", "humidity": "Humidity", "pressure": "Air pressure"}


def parse_offsets(raw: object) -> dict[str, dict[str, float]]:
    """Read stored offsets; leave out zeros, unknown quantities and what is not a number."""
    parsed: dict[str, dict[str, float]] = {}
    if not isinstance(raw, Mapping):
        return parsed
    for sensor, per_quantity in raw.items():
        if not isinstance(per_quantity, Mapping):
            continue
        offsets: dict[str, float] = {}
        for quantity, value in per_quantity.items():
            if quantity not in CALIBRATION_LIMITS or isinstance(value, bool):
                continue
            try:
                number = float(value)
            except (TypeError, ValueError):
                continue
            if math.isfinite(number) and number != 0.0:
                offsets[str(quantity)] = number
        if offsets:
            parsed[str(sensor)] = offsets
    return parsed


def round_offset(quantity: str, value: float) -> float:
    """Round an offset to the step offsets of its quantity are given in."""
    step = CALIBRATION_LIMITS[quantity][2]
    rounded = round(round(value / step) * step, 6)
    return rounded + 0.0 if rounded != 0.0 else 0.0


def with_offsets(
    calibration: Mapping[str, Mapping[str, float]], changes: Mapping[str, Mapping[str, float]]
) -> dict[str, dict[str, float]]:
    """Return ``calibration`` with the offsets in ``changes`` set (zero offsets dropped)."""
    merged = {sensor: dict(per) for sensor, per in calibration.items()}
    for sensor, per in changes.items():
        for quantity, offset in per.items():
            merged.setdefault(sensor, {})[quantity] = offset
    return parse_offsets(merged)


def grid_times(start: datetime, end: datetime, step: timedelta) -> list[datetime]:
    """The grid of a run: from its start, every ``step``, up to its end."""
    count = int((end - start) / step) if end > start else 0
    return [start + index * step for index in range(count + 1)]


def held_values(reports: Sequence[Report], grid: Sequence[datetime]) -> list[float | None]:
    """Each grid time's value: the last report at or before it (None before the first)."""
    ordered = sorted(reports, key=lambda report: report[0])
    held: list[float | None] = []
    index = 0
    value: float | None = None
    for moment in grid:
        while index < len(ordered) and ordered[index][0] <= moment:
            value = ordered[index][1]
            index += 1
        held.append(value)
    return held


@dataclass(frozen=True, slots=True)
class SensorOutcome:
    """What a run found for one sensor and quantity."""

    sensor: str
    old_offset: float
    new_offset: float
    #: Reports with a usable value during the run (the state at the start counts as one).
    reports: int
    #: Share of the grid times at which the sensor had a value.
    coverage: float
    #: Standard deviation of its calibrated readings about the group median (None: refused).
    spread: float | None = None
    #: Why it keeps its old offset; None when the new offset is its own.
    refused: str | None = None

    def as_dict(self) -> dict[str, Any]:
        """The outcome as plain data (for events, notifications and diagnostics)."""
        return {
            "old_offset": self.old_offset,
            "new_offset": self.new_offset,
            "reports": self.reports,
            "coverage": round(self.coverage, 3),
            "spread": None if self.spread is None else round(self.spread, 3),
            "refused": self.refused,
        }


@dataclass(frozen=True, slots=True)
class QuantityOutcome:
    """What a run found for one quantity."""

    quantity: str
    sensors: dict[str, SensorOutcome]
    #: Standard deviation of every calibrated reading about the group median (None: refused).
    spread: float | None = None
    #: Largest minus smallest new offset of the sensors used (None: refused).
    offset_range: float | None = None
    refused: str | None = None

    @property
    def status(self) -> str:
        """``done`` when new offsets were found, else ``refused``."""
        return STATUS_REFUSED if self.refused else STATUS_DONE

    @property
    def new_offsets(self) -> dict[str, float]:
        """The offsets found, by sensor (only the sensors used)."""
        return {
            sid: outcome.new_offset for sid, outcome in self.sensors.items() if not outcome.refused
        }

    def as_dict(self) -> dict[str, Any]:
        """The outcome as plain data (for events, notifications and diagnostics)."""
        return {
            "status": self.status,
            "refused": self.refused,
            "unit": CALIBRATION_UNITS[self.quantity],
            "spread": None if self.spread is None else round(self.spread, 3),
            "offset_range": None if self.offset_range is None else round(self.offset_range, 3),
            "sensors": {sid: outcome.as_dict() for sid, outcome in self.sensors.items()},
        }


def _median_per_time(
    held: Mapping[str, Sequence[float | None]], sensors: Sequence[str], size: int
) -> list[float | None]:
    """The median of the sensors' values at each grid time where at least two have one."""
    medians: list[float | None] = []
    for index in range(size):
        values = [v for sid in sensors if (v := held[sid][index]) is not None]
        medians.append(statistics.median(values) if len(values) >= 2 else None)
    return medians


def _fit_offsets(
    quantity: str, held: Mapping[str, Sequence[float | None]], refused: dict[str, str]
) -> dict[str, float]:
    """Each usable sensor's offset to the group median; refuse (in ``refused``) what cannot be.

    A sensor refused on the way leaves the group, and the others are fitted again without it.
    Returns no offsets when fewer than two sensors are left.
    """
    limit = CALIBRATION_LIMITS[quantity][1]
    size = len(next(iter(held.values()), []))
    while True:
        used = [sid for sid in held if sid not in refused]
        if len(used) < 2:
            return {}
        medians = _median_per_time(held, used, size)
        offsets: dict[str, float] = {}
        for sid in used:
            differences = [
                median - value
                for median, value in zip(medians, held[sid], strict=True)
                if median is not None and value is not None
            ]
            if not differences:
                refused[sid] = NO_OVERLAP
                continue
            offset = round_offset(quantity, statistics.fmean(differences))
            if abs(offset) > limit:
                refused[sid] = OUT_OF_RANGE
                continue
            offsets[sid] = offset
        if len(offsets) == len(used):
            return offsets


def _residuals(
    held: Mapping[str, Sequence[float | None]], offsets: Mapping[str, float]
) -> dict[str, list[float]]:
    """Per sensor: its calibrated readings minus their median, where two or more have one."""
    residuals: dict[str, list[float]] = {sid: [] for sid in offsets}
    size = len(next(iter(held.values()), []))
    for index in range(size):
        calibrated = {
            sid: value + offset
            for sid, offset in offsets.items()
            if (value := held[sid][index]) is not None
        }
        if len(calibrated) < 2:
            continue
        median = statistics.median(calibrated.values())
        for sid, value in calibrated.items():
            residuals[sid].append(value - median)
    return residuals


def calibrate_quantity(
    quantity: str,
    reports: Mapping[str, Sequence[Report]],
    start: datetime,
    end: datetime,
    old_offsets: Mapping[str, float],
    *,
    step: timedelta = timedelta(seconds=CALIBRATION_GRID_SECONDS),
    min_reports: int = CALIBRATION_MIN_REPORTS,
    min_coverage: float = CALIBRATION_MIN_COVERAGE,
) -> QuantityOutcome:
    """Find each sensor's offset from the values co-located sensors reported between two times.

    ``reports`` holds each sensor's uncalibrated reports in the compute unit; ``old_offsets``
    the offsets a refused sensor keeps.
    """
    grid = grid_times(start, end, step)
    held = {sid: held_values(series, grid) for sid, series in reports.items()}
    counts = {
        sid: sum(1 for moment, value in series if value is not None and start <= moment <= end)
        for sid, series in reports.items()
    }
    coverage = {sid: sum(v is not None for v in values) / len(grid) for sid, values in held.items()}
    refused: dict[str, str] = {}
    for sid in reports:
        if counts[sid] < min_reports:
            refused[sid] = TOO_FEW_REPORTS
        elif coverage[sid] < min_coverage:
            refused[sid] = TOO_LITTLE_COVERAGE
    offsets = _fit_offsets(quantity, held, refused)
    residuals = _residuals(held, offsets)

    def outcome(sid: str, reason: str | None) -> SensorOutcome:
        old = float(old_offsets.get(sid, 0.0))
        if reason is not None:
            return SensorOutcome(sid, old, old, counts[sid], coverage[sid], None, reason)
        spread = statistics.pstdev(residuals[sid]) if residuals[sid] else 0.0
        return SensorOutcome(sid, old, offsets[sid], counts[sid], coverage[sid], spread)

    if not offsets:
        return QuantityOutcome(
            quantity,
            {sid: outcome(sid, refused.get(sid, TOO_FEW_SENSORS)) for sid in reports},
            refused=TOO_FEW_SENSORS,
        )
    pooled = [residual for values in residuals.values() for residual in values]
    return QuantityOutcome(
        quantity,
        {sid: outcome(sid, refused.get(sid)) for sid in reports},
        spread=statistics.pstdev(pooled) if pooled else 0.0,
        offset_range=max(offsets.values()) - min(offsets.values()),
    )


@dataclass(slots=True)
class CalibrationOutcome:
    """The result of a co-location calibration run, for every quantity it measured."""

    started: datetime
    ended: datetime
    quantities: dict[str, QuantityOutcome] = field(default_factory=dict)
    #: Set when the run stopped before its end (then no quantity has an outcome).
    cancelled: str | None = None

    @property
    def status(self) -> str:
        """``done`` when any quantity found new offsets, ``refused`` or ``cancelled`` else."""
        if self.cancelled is not None:
            return STATUS_CANCELLED
        if any(outcome.status == STATUS_DONE for outcome in self.quantities.values()):
            return STATUS_DONE
        return STATUS_REFUSED

    def new_calibration(
        self, calibration: Mapping[str, Mapping[str, float]]
    ) -> dict[str, dict[str, float]]:
        """Return ``calibration`` with the offsets this run found."""
        changes: dict[str, dict[str, float]] = {}
        for quantity, outcome in self.quantities.items():
            for sid, offset in outcome.new_offsets.items():
                changes.setdefault(sid, {})[quantity] = offset
        return with_offsets(calibration, changes)

    def as_dict(self) -> dict[str, Any]:
        """The result as plain data (for the event, the notification and diagnostics)."""
        return {
            "status": self.status,
            "cancelled": self.cancelled,
            "started": self.started.isoformat(),
            "ended": self.ended.isoformat(),
            "quantities": {q: outcome.as_dict() for q, outcome in self.quantities.items()},
        }


def _number(value: float, decimals: int) -> str:
    text = f"{value:+.{decimals}f}" if value else f"{0:.{decimals}f}"
    return text.replace("-", "−")


def reason_text(reason: str, quantity: str) -> str:
    """A reason why a sensor kept its offset, in words."""
    return REASON_TEXTS.get(reason, reason).format(
        min_reports=CALIBRATION_MIN_REPORTS,
        min_coverage=f"{CALIBRATION_MIN_COVERAGE:.0%}",
        limit=f"{CALIBRATION_LIMITS[quantity][1]:g}",
        unit=CALIBRATION_UNITS[quantity],
    )


def outcome_markdown(
    outcome: CalibrationOutcome, names: Mapping[str, str], cancelled: str | None = None
) -> str:
    """A readable account of a run: per quantity its spread and a table of the offsets.

    ``names`` name the sensors; ``cancelled`` says in words why a cancelled run stopped.
    """
    if outcome.cancelled is not None:
        why = cancelled or outcome.cancelled
        return f"The calibration stopped before its end ({why}); no offset changed."
    parts: list[str] = []
    for quantity, result in outcome.quantities.items():
        unit = CALIBRATION_UNITS[quantity]
        decimals = 2 if quantity == "temperature" else 1
        title = f"**{QUANTITY_NAMES.get(quantity, quantity)}** ({unit})"
        if result.refused:
            parts.append(f"{title}: not calibrated, {reason_text(result.refused, quantity)}.")
        else:
            parts.append(
                f"{title}: spread after calibration {result.spread or 0.0:.{decimals + 1}f} "
                f"{unit}, offsets range over {result.offset_range or 0.0:.{decimals}f} {unit}."
            )
        rows = ["| Sensor | Old offset | New offset | Reports |", "| --- | ---: | ---: | ---: |"]
        for sid, sensor in result.sensors.items():
            new = _number(sensor.new_offset, decimals)
            if sensor.refused:
                new = f"{new} (kept: {reason_text(sensor.refused, quantity)})"
            rows.append(
                f"| {names.get(sid, sid)} | {_number(sensor.old_offset, decimals)} | {new} "
                f"| {sensor.reports} |"
            )
        parts.append("\n".join(rows))
    return "\n\n".join(parts)
