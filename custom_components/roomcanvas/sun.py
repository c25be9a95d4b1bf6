"""The sun's position in the sky, for solar gains and for the card's light.

NOAA's solar position equations (the spreadsheet "General Solar Position Calculations"),
vectorised with numpy: accurate to a few hundredths of a degree between 1950 and 2050, without
atmospheric refraction. Plain logic without Home Assistant.
"""

from __future__ import annotations

from datetime import UTC, datetime
from typing import Any

import numpy as np
import numpy.typing as npt

FloatArray = npt.NDArray[np.floating[Any]]

_UNIX_EPOCH_JULIAN_DAY = 2440587.5


def julian_century(timestamps: npt.ArrayLike) -> FloatArray:
    """Return Julian centuries since J2000.0 for POSIX timestamps (seconds, UTC)."""
    julian_day = np.asarray(timestamps, dtype=np.float64) / 86400.0 + _UNIX_EPOCH_JULIAN_DAY
    return (julian_day - 2451545.0) / 36525.0


def sun_position(
    timestamps: npt.ArrayLike, latitude_deg: float, longitude_deg: float
) -> tuple[FloatArray, FloatArray]:
    """Return the sun's (elevation, azimuth) in degrees for POSIX timestamps at a place.

    Latitude and longitude in degrees (north and east positive). Azimuth is measured clockwise
    from true north (90 = east); elevation is above the horizon, without refraction.
    """
    t = julian_century(timestamps)
    seconds_of_day = np.mod(np.asarray(timestamps, dtype=np.float64), 86400.0)

    mean_longitude = np.mod(280.46646 + t * (36000.76983 + t * 0.0003032), 360.0)
    mean_anomaly = 357.52911 + t * (35999.05029 - 0.0001537 * t)
    eccentricity = 0.016708634 - t * (0.000042037 + 0.0000001267 * t)
    m = np.radians(mean_anomaly)
    center = (
        np.sin(m) * (1.914602 - t * (0.004817 + 0.000014 * t))
        + np.sin(2 * m) * (0.019993 - 0.000101 * t)
        + np.sin(3 * m) * 0.000289
    )
    true_longitude = mean_longitude + center
    omega = np.radians(125.04 - 1934.136 * t)
    apparent_longitude = np.radians(true_longitude - 0.00569 - 0.00478 * np.sin(omega))
    mean_obliquity = (
        23.0 + (26.0 + (21.448 - t * (46.815 + t * (0.00059 - t * 0.001813))) / 60.0) / 60.0
    )
    obliquity = np.radians(mean_obliquity + 0.00256 * np.cos(omega))
    declination = np.arcsin(np.sin(obliquity) * np.sin(apparent_longitude))

    y = np.tan(obliquity / 2.0) ** 2
    l0 = np.radians(mean_longitude)
    equation_of_time = 4.0 * np.degrees(
        y * np.sin(2 * l0)
        - 2 * eccentricity * np.sin(m)
        + 4 * eccentricity * y * np.sin(m) * np.cos(2 * l0)
        - 0.5 * y * y * np.sin(4 * l0)
        - 1.25 * eccentricity * eccentricity * np.sin(2 * m)
    )
    true_solar_minutes = np.mod(
        seconds_of_day / 60.0 + equation_of_time + 4.0 * longitude_deg, 1440
    )
    hour_angle = np.radians(true_solar_minutes / 4.0 - 180.0)

    latitude = np.radians(latitude_deg)
    cos_zenith = np.sin(latitude) * np.sin(declination) + np.cos(latitude) * np.cos(
        declination
    ) * np.cos(hour_angle)
    zenith = np.arccos(np.clip(cos_zenith, -1.0, 1.0))
    elevation = 90.0 - np.degrees(zenith)
    azimuth = np.mod(
        np.degrees(
            np.arctan2(
                np.sin(hour_angle),
                np.cos(hour_angle) * np.sin(latitude) - np.tan(declination) * np.cos(latitude),
            )
        )
        + 180.0,
        360.0,
    )
    return elevation, azimuth


def sun_at(moment: datetime, latitude_deg: float, longitude_deg: float) -> tuple[float, float]:
    """Return the sun's (elevation, azimuth) in degrees at one aware moment."""
    if moment.tzinfo is None:
        raise ValueError("moment must be timezone-aware")
    elevation, azimuth = sun_position(
        [moment.astimezone(UTC).timestamp()], latitude_deg, longitude_deg
    )
    return float(elevation[0]), float(azimuth[0])
