"""The sun's position, checked against astral (which Home Assistant ships) and known geometry."""

from __future__ import annotations

from datetime import UTC, datetime, timedelta

import astral
import astral.sun
import pytest

from custom_components.roomcanvas.sun import sun_at, sun_position

PLACES = [(52.3906, 13.0645), (-33.87, 151.21), (64.15, -21.94), (1.29, 103.85), (40.71, -74.0)]


@pytest.mark.parametrize(("latitude", "longitude"), PLACES)
def test_agrees_with_astral_through_a_year(latitude: float, longitude: float) -> None:
    observer = astral.Observer(latitude, longitude)
    moment = datetime(2026, 1, 1, 0, 17, tzinfo=UTC)
    for _ in range(0, 365 * 24, 37):
        elevation, azimuth = sun_at(moment, latitude, longitude)
        expected_elevation = astral.sun.elevation(observer, moment, with_refraction=False)
        assert elevation == pytest.approx(expected_elevation, abs=0.5)
        if expected_elevation > -80:
            difference = (azimuth - astral.sun.azimuth(observer, moment) + 180) % 360 - 180
            assert abs(difference) < 0.5
        moment += timedelta(hours=37)


def test_solar_noon_at_the_june_solstice() -> None:
    """At solar noon the sun stands due south at 90° - latitude + the earth's tilt."""
    latitude, longitude = 52.3906, 13.0645
    day = datetime(2026, 6, 21, tzinfo=UTC)
    moments = [day + timedelta(seconds=s) for s in range(9 * 3600, 13 * 3600, 30)]
    elevations, azimuths = sun_position([m.timestamp() for m in moments], latitude, longitude)
    noon = int(elevations.argmax())
    assert elevations[noon] == pytest.approx(90.0 - latitude + 23.44, abs=0.5)
    assert azimuths[noon] == pytest.approx(180.0, abs=1.0)
    # Local solar noon at 13.06° E is about 52 minutes before 12:00 UTC.
    assert moments[noon].hour == 11
    assert moments[noon].minute == pytest.approx(8, abs=3)


def test_night_is_below_the_horizon() -> None:
    elevation, _ = sun_at(datetime(2026, 12, 21, 23, 0, tzinfo=UTC), 52.39, 13.06)
    assert elevation < -50


def test_naive_moment_is_refused() -> None:
    with pytest.raises(ValueError, match="timezone-aware"):
        sun_at(datetime(2026, 1, 1), 52.0, 13.0)
