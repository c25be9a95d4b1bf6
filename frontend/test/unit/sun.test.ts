import { readFileSync } from 'node:fs';

import { describe, expect, it } from 'vitest';

import { sunDeclination, sunPosition } from '../../src/sun.js';

interface SunCase {
  place: string;
  latitude: number;
  longitude: number;
  timestamps: number[];
  elevation: number[];
  azimuth: number[];
}

const VECTORS = JSON.parse(
  readFileSync(new URL('../../../tests/vectors/sun.json', import.meta.url), 'utf8'),
) as { cases: SunCase[] };

const angleDifference = (a: number, b: number): number => Math.abs(((a - b + 540) % 360) - 180);

describe('sunPosition', () => {
  it('matches sun.py on every shared vector within 0.01°', () => {
    expect(VECTORS.cases.length).toBeGreaterThanOrEqual(50);
    let checked = 0;
    for (const c of VECTORS.cases) {
      c.timestamps.forEach((t, i) => {
        const { elevation, azimuth } = sunPosition(t, c.latitude, c.longitude);
        expect(Math.abs(elevation - (c.elevation[i] ?? NaN)), c.place).toBeLessThan(0.01);
        expect(angleDifference(azimuth, c.azimuth[i] ?? NaN), c.place).toBeLessThan(0.01);
        checked += 1;
      });
    }
    expect(checked).toBeGreaterThan(400);
  });

  it('puts the noon sun at 90° - |latitude - declination|, due south in the north', () => {
    // Potsdam at the June solstice: solar noon is about 11:08 UTC.
    const latitude = 52.3906;
    const day = Date.UTC(2026, 5, 21) / 1000;
    let best = { t: 0, elevation: -90, azimuth: 0 };
    for (let t = day + 9 * 3600; t < day + 13 * 3600; t += 30) {
      const p = sunPosition(t, latitude, 13.0645);
      if (p.elevation > best.elevation) best = { t, ...p };
    }
    const declination = sunDeclination(best.t);
    // The earth's tilt, independently: the June solstice declination is 23.44°.
    expect(declination).toBeCloseTo(23.44, 1);
    expect(Math.abs(best.elevation - (90 - Math.abs(latitude - 23.44)))).toBeLessThan(0.5);
    expect(angleDifference(best.azimuth, 180)).toBeLessThan(1);
    const noon = new Date(best.t * 1000);
    expect(noon.getUTCHours()).toBe(11);
    expect(Math.abs(noon.getUTCMinutes() - 8)).toBeLessThanOrEqual(3);
  });

  it('stands north at noon south of the tropics and below the horizon at night', () => {
    const sydneyNoon = sunPosition(Date.UTC(2026, 11, 21, 1, 50) / 1000, -33.87, 151.21);
    expect(angleDifference(sydneyNoon.azimuth, 0)).toBeLessThan(5);
    expect(sunPosition(Date.UTC(2026, 11, 21, 23) / 1000, 52.39, 13.06).elevation).toBeLessThan(
      -50,
    );
  });
});
