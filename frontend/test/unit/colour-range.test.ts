import { describe, expect, it } from 'vitest';

import { autoRange, rangeGrid, scaleSpecOf, type RangeOptions } from '../../src/colour-range.js';
import { RAMPS, colourFor, legendFor } from '../../src/colour-scale.js';

const NONE: RangeOptions = { min: undefined, max: undefined, comfort: undefined };
const celsius = (values: (number | null)[], options: Partial<RangeOptions> = {}) =>
  autoRange(values, 'temperature', '°C', { ...NONE, ...options });

describe('the automatic colour range', () => {
  it('spans at least ±2 K around comfort when the rooms are closer together', () => {
    expect(celsius([20, 20.5, 21])).toEqual({ min: 19, max: 23, comfort: 21, kind: 'auto' });
    // 1 K apart is then a quarter of the ramp: clearly two colours.
    const spec = scaleSpecOf({ scale: 'diverging', steps: 9, discrete: false }, celsius([20, 21]));
    expect(colourFor(spec, 20)).not.toEqual(colourFor(spec, 21));
    expect(colourFor(spec, 20)[0]).toBeLessThan(colourFor(spec, 21)[0] - 0.2);
  });

  it('reaches as far as the farther value on both sides, rounded out to whole kelvins', () => {
    expect(celsius([18.4, 21, 22])).toEqual({ min: 18, max: 24, comfort: 21, kind: 'auto' });
    expect(celsius([21.5, 26.2])).toEqual({ min: 15, max: 27, comfort: 21, kind: 'auto' });
  });

  it('rounds the ends out to the grid around a comfort off it', () => {
    expect(celsius([21, 22], { comfort: 21.5 })).toEqual({
      min: 19,
      max: 24,
      comfort: 21.5,
      kind: 'auto',
    });
  });

  it('keeps a set end; the other follows the values on its own side', () => {
    expect(celsius([20, 22.5], { min: 16 })).toEqual({
      min: 16,
      max: 23,
      comfort: 21,
      kind: 'fixed_min',
    });
    expect(celsius([17.2, 21], { max: 30 })).toEqual({
      min: 17,
      max: 30,
      comfort: 21,
      kind: 'fixed_max',
    });
    expect(celsius([10, 35], { min: 16, max: 26 })).toEqual({
      min: 16,
      max: 26,
      comfort: 21,
      kind: 'fixed',
    });
  });

  it('clamps a value beyond a set end to the end colour and marks it in the legend', () => {
    const range = celsius([14.2, 21], { min: 16 });
    const spec = scaleSpecOf({ scale: 'diverging', steps: 9, discrete: false }, range);
    expect(colourFor(spec, 14.2)).toEqual(RAMPS.diverging[0]);
    expect(legendFor(spec, [14.2, 21]).below).toBe(14.2);
  });

  it('gives a set end on the wrong side the default width, and moves comfort into the range', () => {
    expect(celsius([20, 21], { min: 30 })).toMatchObject({ min: 30, max: 40, comfort: 35 });
    expect(celsius([20, 21], { max: 12 })).toMatchObject({ min: 2, max: 12, comfort: 7 });
    expect(celsius([20, 21], { min: 22 })).toMatchObject({ min: 22, max: 23, comfort: 22.5 });
  });

  it('falls back to the default width around comfort without values', () => {
    const auto = { kind: 'auto' };
    expect(celsius([])).toEqual({ min: 16, max: 26, comfort: 21, ...auto });
    expect(celsius([null, Number.NaN, null])).toEqual({ min: 16, max: 26, comfort: 21, ...auto });
    expect(celsius([], { comfort: 22 })).toEqual({ min: 17, max: 27, comfort: 22, ...auto });
    expect(celsius([], { min: 18 })).toEqual({ min: 18, max: 26, comfort: 21, kind: 'fixed_min' });
    expect(autoRange([], 'temperature', '°F', NONE)).toEqual({
      min: 61,
      max: 79,
      comfort: 70,
      ...auto,
    });
    expect(autoRange([null], 'humidity', '%', NONE)).toEqual({
      min: 20,
      max: 80,
      comfort: 50,
      ...auto,
    });
    // Values that go missing for a moment keep the range they made.
    const shown = celsius([19.5, 21]);
    expect(autoRange([], 'temperature', '°C', NONE, shown)).toEqual(shown);
  });

  it('spans humidity at least ±10 %RH around 50 %, in steps of 5 %', () => {
    const humidity = (values: number[]) => autoRange(values, 'humidity', '%', NONE);
    expect(humidity([45, 52])).toEqual({ min: 40, max: 60, comfort: 50, kind: 'auto' });
    expect(humidity([31, 55])).toEqual({ min: 30, max: 70, comfort: 50, kind: 'auto' });
    expect(rangeGrid('humidity', '%')).toEqual({ tick: 5, minHalfWidth: 10 });
  });

  it('spans °F at least ±4 °F, in steps of 2 °F', () => {
    expect(autoRange([69.5, 71], 'temperature', '°F', NONE)).toMatchObject({ min: 66, max: 74 });
    expect(autoRange([64.9, 71], 'temperature', '°F', NONE)).toMatchObject({ min: 64, max: 76 });
  });

  it('moves out at once, but in only once the values are well inside', () => {
    let range = celsius([21, 22.9]);
    expect(range).toMatchObject({ min: 19, max: 23 });
    const step = (values: number[]) => {
      range = autoRange(values, 'temperature', '°C', NONE, range);
      return [range.min, range.max];
    };
    // A value passing the end widens the range straight away: nothing is clamped.
    expect(step([21, 23.1])).toEqual([18, 24]);
    // Wavering around the old end keeps it.
    expect(step([21, 22.95])).toEqual([18, 24]);
    expect(step([21, 23.05])).toEqual([18, 24]);
    expect(step([21, 22.6])).toEqual([18, 24]);
    // Half a kelvin inside the narrower end: back to it.
    expect(step([21, 22.5])).toEqual([19, 23]);
    expect(step([21, 22.5])).toEqual([19, 23]);
    // A jump in shrinks only as far as the margin allows at once.
    range = celsius([15.2, 21]);
    expect([range.min, range.max]).toEqual([15, 27]);
    expect(step([18.7, 21])).toEqual([18, 24]);
  });

  it('gives the same range again for the same values', () => {
    for (const values of [[20.2], [21, 23.4], [16.3, 25.9], [22.51]]) {
      const first = celsius(values);
      expect(autoRange(values, 'temperature', '°C', NONE, first)).toEqual(first);
    }
  });
});
