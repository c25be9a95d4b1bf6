/**
 * The sun's position in the sky: a port of the integration's `sun.py` (NOAA's solar position
 * equations, "General Solar Position Calculations"), accurate to a few hundredths of a degree
 * between 1950 and 2050, without atmospheric refraction. Shared test vectors
 * (`tests/vectors/sun.json`) keep the two equal. Pure.
 */

const UNIX_EPOCH_JULIAN_DAY = 2440587.5;
const RAD = Math.PI / 180;

/** The sun's elevation above the horizon and its azimuth clockwise from true north (degrees). */
export interface SunPosition {
  elevation: number;
  azimuth: number;
}

/** Julian centuries since J2000.0 of a POSIX time (seconds, UTC). */
export function julianCentury(seconds: number): number {
  const julianDay = seconds / 86400 + UNIX_EPOCH_JULIAN_DAY;
  return (julianDay - 2451545) / 36525;
}

/** Python's `%` (and numpy's `mod`): the result has the sign of the divisor. */
function mod(a: number, n: number): number {
  return ((a % n) + n) % n;
}

/** The sun's position at a POSIX time (seconds, UTC) at a place (degrees, north and east > 0). */
export function sunPosition(
  seconds: number,
  latitudeDeg: number,
  longitudeDeg: number,
): SunPosition {
  const t = julianCentury(seconds);
  const secondsOfDay = mod(seconds, 86400);

  const meanLongitude = mod(280.46646 + t * (36000.76983 + t * 0.0003032), 360);
  const meanAnomaly = 357.52911 + t * (35999.05029 - 0.0001537 * t);
  const eccentricity = 0.016708634 - t * (0.000042037 + 0.0000001267 * t);
  const m = meanAnomaly * RAD;
  const center =
    Math.sin(m) * (1.914602 - t * (0.004817 + 0.000014 * t)) +
    Math.sin(2 * m) * (0.019993 - 0.000101 * t) +
    Math.sin(3 * m) * 0.000289;
  const trueLongitude = meanLongitude + center;
  const omega = (125.04 - 1934.136 * t) * RAD;
  const apparentLongitude = (trueLongitude - 0.00569 - 0.00478 * Math.sin(omega)) * RAD;
  const meanObliquity =
    23 + (26 + (21.448 - t * (46.815 + t * (0.00059 - t * 0.001813))) / 60) / 60;
  const obliquity = (meanObliquity + 0.00256 * Math.cos(omega)) * RAD;
  const declination = Math.asin(Math.sin(obliquity) * Math.sin(apparentLongitude));

  const y = Math.tan(obliquity / 2) ** 2;
  const l0 = meanLongitude * RAD;
  const equationOfTime =
    (4 *
      (y * Math.sin(2 * l0) -
        2 * eccentricity * Math.sin(m) +
        4 * eccentricity * y * Math.sin(m) * Math.cos(2 * l0) -
        0.5 * y * y * Math.sin(4 * l0) -
        1.25 * eccentricity * eccentricity * Math.sin(2 * m))) /
    RAD;
  const trueSolarMinutes = mod(secondsOfDay / 60 + equationOfTime + 4 * longitudeDeg, 1440);
  const hourAngle = (trueSolarMinutes / 4 - 180) * RAD;

  const latitude = latitudeDeg * RAD;
  const cosZenith =
    Math.sin(latitude) * Math.sin(declination) +
    Math.cos(latitude) * Math.cos(declination) * Math.cos(hourAngle);
  const zenith = Math.acos(Math.min(1, Math.max(-1, cosZenith)));
  const elevation = 90 - zenith / RAD;
  const azimuth = mod(
    Math.atan2(
      Math.sin(hourAngle),
      Math.cos(hourAngle) * Math.sin(latitude) - Math.tan(declination) * Math.cos(latitude),
    ) /
      RAD +
      180,
    360,
  );
  return { elevation, azimuth };
}

/** The sun's declination (degrees) at a POSIX time: for the reference checks. */
export function sunDeclination(seconds: number): number {
  const t = julianCentury(seconds);
  const meanLongitude = mod(280.46646 + t * (36000.76983 + t * 0.0003032), 360);
  const m = (357.52911 + t * (35999.05029 - 0.0001537 * t)) * RAD;
  const center =
    Math.sin(m) * (1.914602 - t * (0.004817 + 0.000014 * t)) +
    Math.sin(2 * m) * (0.019993 - 0.000101 * t) +
    Math.sin(3 * m) * 0.000289;
  const omega = (125.04 - 1934.136 * t) * RAD;
  const apparentLongitude = (meanLongitude + center - 0.00569 - 0.00478 * Math.sin(omega)) * RAD;
  const meanObliquity =
    23 + (26 + (21.448 - t * (46.815 + t * (0.00059 - t * 0.001813))) / 60) / 60;
  const obliquity = (meanObliquity + 0.00256 * Math.cos(omega)) * RAD;
  return Math.asin(Math.sin(obliquity) * Math.sin(apparentLongitude)) / RAD;
}
