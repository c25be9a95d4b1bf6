"""The shared sun vectors (tests/vectors/sun.json): current, and what sun.py computes."""

from __future__ import annotations

import json
import math
from datetime import UTC, datetime
from typing import Any

import numpy as np
import pytest

from custom_components.roomcanvas.sun import sun_at, sun_position

from .vector_files import VECTORS, assert_current, load_generator


def stored() -> dict[str, Any]:
    content: dict[str, Any] = json.loads((VECTORS / "sun.json").read_text())
    return content


def test_sun_vectors_are_current() -> None:
    generator = load_generator()
    assert_current(json.loads(generator.render(generator.build_sun())), stored())


def test_sun_vectors_match_sun_py_one_moment_at_a_time() -> None:
    cases = stored()["cases"]
    assert len(cases) >= 50
    for case in cases:
        for t, elevation, azimuth in zip(
            case["timestamps"], case["elevation"], case["azimuth"], strict=True
        ):
            got = sun_at(datetime.fromtimestamp(t, UTC), case["latitude"], case["longitude"])
            assert got[0] == pytest.approx(elevation, abs=1e-5), case["place"]
            difference = (got[1] - azimuth + 180) % 360 - 180
            assert abs(difference) < 1e-5, case["place"]


def test_sun_vectors_cover_polar_day_and_night() -> None:
    cases = stored()["cases"]
    tromso = [c for c in cases if c["place"].startswith("Tromso")]
    june = next(c for c in tromso if datetime.fromtimestamp(c["timestamps"][0], UTC).month == 6)
    december = next(
        c for c in tromso if datetime.fromtimestamp(c["timestamps"][0], UTC).month == 12
    )
    # Midnight sun: up all day; polar night: down all day.
    assert min(june["elevation"]) > 0
    assert max(december["elevation"]) < 0


@pytest.mark.parametrize(
    ("latitude", "longitude", "day"),
    [
        (52.3906, 13.0645, "2026-06-21"),
        (-33.87, 151.21, "2026-12-21"),
        (1.29, 103.85, "2026-03-20"),
    ],
)
def test_solar_noon_elevation_is_90_minus_latitude_plus_declination(
    latitude: float, longitude: float, day: str
) -> None:
    """Reference within 0.5°: the highest sun of the day stands at 90° - |latitude - declination|.

    The declination is taken from Spencer's Fourier series (1971, within 0.04°), independent of
    sun.py's equations.
    """
    midnight = datetime.fromisoformat(day).replace(tzinfo=UTC)
    g = 2 * math.pi * (midnight.timetuple().tm_yday - 0.5) / 365
    declination = math.degrees(
        0.006918
        - 0.399912 * math.cos(g)
        + 0.070257 * math.sin(g)
        - 0.006758 * math.cos(2 * g)
        + 0.000907 * math.sin(2 * g)
        - 0.002697 * math.cos(3 * g)
        + 0.00148 * math.sin(3 * g)
    )
    start = midnight.timestamp() - longitude / 15 * 3600
    moments = np.arange(start, start + 86400, 30.0)
    elevation, _ = sun_position(moments, latitude, longitude)
    assert float(elevation.max()) == pytest.approx(90 - abs(latitude - declination), abs=0.5)
