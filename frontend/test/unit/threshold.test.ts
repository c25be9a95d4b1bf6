import { describe, expect, it } from 'vitest';

import { skyLight } from '../../src/scene/sky.js';
import {
  SHARE_ABOVE,
  SHARE_BELOW,
  SHARE_NONE,
  formatShare,
  shareColour,
  sourceSteps,
} from '../../src/time/threshold.js';
import { pickShareSteps } from '../../src/share-volume.js';

const H = 3600;

describe('the threshold view', () => {
  it('colours a share from the neutral colour to red above or blue below', () => {
    expect(shareColour(0, false)).toEqual(SHARE_NONE);
    shareColour(1, false).forEach((c, i) => {
      expect(c).toBeCloseTo(SHARE_ABOVE[i] ?? NaN, 10);
    });
    shareColour(2, true).forEach((c, i) => {
      expect(c).toBeCloseTo(SHARE_BELOW[i] ?? NaN, 10);
    });
    const half = shareColour(0.5, false);
    expect(half[0]).toBeCloseTo((SHARE_NONE[0] + SHARE_ABOVE[0]) / 2, 10);
  });

  it('writes the label line', () => {
    expect(formatShare(0.354, '24.0 °C', false)).toBe('35 % above 24.0 °C');
    expect(formatShare(1, '18.0 °C', true)).toBe('100 % below 18.0 °C');
    expect(formatShare(null, '18.0 °C', true)).toBe('–');
  });

  it('gives each step the sources’ and rooms’ bucket values and its length', () => {
    const series = {
      'sensor.a': { start: [0, H, 2 * H], end: [H, 2 * H, 3 * H], value: [1, 2, 3] },
      'sensor.out': { start: [H], end: [2 * H], value: [-5] },
      'sensor.room': { start: [0, 2 * H], end: [H, 3 * H], value: [20, 22] },
    };
    const roles = {
      sensors: { a: { temperature: 'sensor.a' }, b: { temperature: 'sensor.missing' } },
      rooms: { living: { temperature: 'sensor.room' } },
      outdoor: { temperature: 'sensor.out' },
    };
    const steps = [0, H, 2 * H];
    const out = sourceSteps(series, roles, 'temperature', steps, 3 * H);
    expect(out).toEqual([
      { length: H, sources: { a: 1, b: null, outside: null }, rooms: { living: 20 }, windows: {} },
      { length: H, sources: { a: 2, b: null, outside: -5 }, rooms: { living: null }, windows: {} },
      { length: H, sources: { a: 3, b: null, outside: null }, rooms: { living: 22 }, windows: {} },
    ]);
    // Asked again with the same series: the same answer, not computed anew.
    expect(sourceSteps(series, roles, 'temperature', steps, 3 * H)).toBe(out);
  });

  it('samples long ranges evenly and keeps the time each sample stands for', () => {
    const steps = Array.from({ length: 1000 }, (_, i) => ({ length: i < 500 ? 1 : 3, i }));
    const sampled = pickShareSteps(steps, 128);
    expect(sampled).toHaveLength(128);
    const total = (list: { length: number }[]) => list.reduce((a, s) => a + s.length, 0);
    expect(total(sampled)).toBe(total(steps));
    // In order, spread over the whole range.
    expect(sampled[0]?.i).toBeLessThan(8);
    expect(sampled.at(-1)?.i).toBeGreaterThan(990);
    expect(pickShareSteps(steps.slice(0, 10), 128)).toEqual(steps.slice(0, 10));
  });
});

describe('the sky by the sun’s elevation', () => {
  it('has no sunlight below the horizon and a dimmer, bluer sky at night', () => {
    const night = skyLight(-20);
    const dusk = skyLight(-3);
    const noon = skyLight(60);
    expect(night.sun).toBe(0);
    expect(skyLight(-0.5).sun).toBe(0);
    expect(noon.sun).toBeCloseTo(2.1, 5);
    expect(night.night).toBe(1);
    expect(noon.night).toBe(0);
    expect(dusk.night).toBeGreaterThan(0);
    expect(dusk.night).toBeLessThan(1);
    // Readable at night: the sky light keeps most of its strength.
    expect(night.hemisphere).toBeGreaterThanOrEqual(1);
    expect(noon.hemisphere).toBeGreaterThan(night.hemisphere);
    expect(skyLight(3).sunWarmth).toBeGreaterThan(skyLight(40).sunWarmth);
  });
});
