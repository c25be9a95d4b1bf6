import { describe, expect, it } from 'vitest';

import {
  RAMPS,
  colourFor,
  defaultRange,
  legendFor,
  niceTicks,
  rampPosition,
  sampleRamp,
  valueAt,
  type ScaleSpec,
} from '../../src/colour-scale.js';
import { SCALES } from '../../src/const.js';

const DIVERGING: ScaleSpec = {
  scale: 'diverging',
  min: 16,
  max: 26,
  comfort: 21,
  steps: 9,
  discrete: false,
};

describe('colour scales', () => {
  it('maps the comfort value to the white middle of a diverging scale', () => {
    const [r, g, b] = colourFor(DIVERGING, 21);
    expect(Math.min(r, g, b)).toBeGreaterThan(0.95);
  });

  it('is blue below comfort and red above, more so further away', () => {
    const cold = colourFor(DIVERGING, 17);
    const cool = colourFor(DIVERGING, 19.5);
    const warm = colourFor(DIVERGING, 22.5);
    const hot = colourFor(DIVERGING, 25);
    expect(cold[2] - cold[0]).toBeGreaterThan(cool[2] - cool[0]);
    expect(cool[2]).toBeGreaterThan(cool[0]);
    expect(warm[0]).toBeGreaterThan(warm[2]);
    expect(hot[0] - hot[2]).toBeGreaterThan(warm[0] - warm[2]);
  });

  it('stretches each side of a diverging scale to its end, off-centre comfort included', () => {
    const spec = { ...DIVERGING, comfort: 20 };
    expect(rampPosition(spec, 16)).toBe(0);
    expect(rampPosition(spec, 20)).toBe(0.5);
    expect(rampPosition(spec, 23)).toBe(0.75);
    expect(rampPosition(spec, 26)).toBe(1);
  });

  it('clamps values outside the range to the ends', () => {
    expect(colourFor(DIVERGING, -40)).toEqual(RAMPS.diverging[0]);
    expect(colourFor(DIVERGING, 99)).toEqual(RAMPS.diverging.at(-1));
  });

  it('snaps to the middle of a class when discrete', () => {
    const spec = { ...DIVERGING, scale: 'sequential' as const, discrete: true, steps: 4 };
    expect(rampPosition(spec, 16)).toBe(0.125);
    expect(rampPosition(spec, 18.4)).toBe(0.125);
    expect(rampPosition(spec, 18.6)).toBe(0.375);
    expect(rampPosition(spec, 26)).toBe(0.875);
    expect(colourFor(spec, 17)).toEqual(colourFor(spec, 18));
  });

  it('has value and position as inverses for continuous scales', () => {
    for (const scale of SCALES) {
      const spec = { ...DIVERGING, scale, comfort: 22 };
      for (const t of [0, 0.1, 0.5, 0.77, 1])
        expect(rampPosition(spec, valueAt(spec, t))).toBeCloseTo(t, 12);
    }
  });

  it('interpolates linearly between stops', () => {
    const ramp = [
      [0, 0, 0],
      [1, 0.5, 0],
    ] as const;
    expect(sampleRamp(ramp, 0.5)).toEqual([0.5, 0.25, 0]);
  });

  it('has a colour-blind-safe diverging scale that keeps its ends apart in lightness', () => {
    const low = RAMPS.colorblind[0] ?? [0, 0, 0];
    const high = RAMPS.colorblind.at(-1) ?? [0, 0, 0];
    // Purple and orange: their blue-yellow opponent channel differs strongly.
    expect(low[2] - low[0]).toBeGreaterThan(0.1);
    expect(high[0] - high[2]).toBeGreaterThan(0.5);
  });

  it('defaults the range by quantity and unit', () => {
    expect(defaultRange('temperature', '°C')).toEqual({ min: 16, max: 26, comfort: 21 });
    expect(defaultRange('temperature', '°F')).toEqual({ min: 61, max: 79, comfort: 70 });
    expect(defaultRange('humidity', '%')).toEqual({ min: 20, max: 80, comfort: 50 });
  });

  it('builds a legend with class-edge ticks and out-of-range markers', () => {
    const spec = { ...DIVERGING, discrete: true, steps: 5 };
    const legend = legendFor(spec, [15.2, 14.1, 20, null, 27.5]);
    expect(legend.ticks.map((t) => t.position)).toEqual([0, 0.2, 0.4, 0.6, 0.8, 1]);
    expect(legend.ticks[0]?.value).toBe(16);
    expect(legend.ticks.at(-1)?.value).toBe(26);
    expect(legend.below).toBe(14.1);
    expect(legend.above).toBe(27.5);
    // Hard edges: each class colour appears twice, at its two ends.
    expect(legend.gradient.split('%,').length).toBe(10);
  });

  it('has no markers when every value is inside the range', () => {
    const legend = legendFor(DIVERGING, [16, 21, 26]);
    expect([legend.below, legend.above]).toEqual([null, null]);
    // Readable ticks around the white middle, each where its value lies on the bar.
    expect(legend.ticks.map((t) => t.value)).toEqual([17, 19, 21, 23, 25]);
    expect(legend.ticks.map((t) => t.position)).toEqual([0.1, 0.3, 0.5, 0.7, 0.9]);
  });

  it('puts ticks at round values, at most seven, comfort labelled on a diverging scale', () => {
    const ticks = (spec: Partial<ScaleSpec>): number[] => niceTicks({ ...DIVERGING, ...spec });
    expect(ticks({ min: 19, max: 23 })).toEqual([19, 20, 21, 22, 23]);
    expect(ticks({ min: 18, max: 24 })).toEqual([18, 19, 20, 21, 22, 23, 24]);
    expect(ticks({ min: 20, max: 80, comfort: 50 })).toEqual([20, 30, 40, 50, 60, 70, 80]);
    expect(ticks({ min: 40, max: 60, comfort: 50 })).toEqual([40, 45, 50, 55, 60]);
    expect(ticks({ min: -2, max: 2, comfort: 0 })).toEqual([-2, -1, 0, 1, 2]);
    // A comfort off the half-degree grid, or a sequential scale: multiples of the spacing.
    expect(ticks({ min: 19, max: 24, comfort: 21.3 })).toEqual([19, 20, 21, 22, 23, 24]);
    expect(ticks({ scale: 'sequential', min: 16, max: 26 })).toEqual([16, 18, 20, 22, 24, 26]);
    expect(ticks({ min: 66, max: 74, comfort: 70 })).toEqual([66, 68, 70, 72, 74]);
  });

  it('places the ticks of a lopsided diverging range where the colours are', () => {
    const spec = { ...DIVERGING, min: 10, max: 23 };
    const legend = legendFor(spec, []);
    for (const tick of legend.ticks) {
      expect(tick.position).toBeCloseTo(rampPosition(spec, tick.value), 12);
    }
    expect(legend.ticks.find((t) => t.value === 21)?.position).toBe(0.5);
  });
});
