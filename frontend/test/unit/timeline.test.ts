import { describe, expect, it } from 'vitest';

import {
  bucketAt,
  chunkIndexAt,
  chunksOf,
  defaultResolution,
  historyValuesAt,
  mergeSeries,
  presetRange,
  stepAtOrBefore,
  stepsOf,
  valueAt,
  type SeriesPoints,
} from '../../src/time/timeline.js';

const H = 3600;
/** Hours 0..5 with values 10, 12, 14, (gap at 3), 20, 22. */
const POINTS: SeriesPoints = {
  start: [0, H, 2 * H, 4 * H, 5 * H],
  end: [H, 2 * H, 3 * H, 5 * H, 6 * H],
  value: [10, 12, 14, 20, 22],
};

describe('bucket lookup', () => {
  it('finds the bucket holding a time, start included, end excluded', () => {
    expect(bucketAt(POINTS, 0)).toBe(0);
    expect(bucketAt(POINTS, H - 1)).toBe(0);
    expect(bucketAt(POINTS, H)).toBe(1);
    expect(bucketAt(POINTS, 5.5 * H)).toBe(4);
    expect(bucketAt(POINTS, 3.5 * H)).toBe(-1);
    expect(bucketAt(POINTS, -1)).toBe(-1);
    expect(bucketAt(POINTS, 6 * H)).toBe(-1);
    expect(bucketAt({ start: [], end: [], value: [] }, 0)).toBe(-1);
  });
});

describe('valueAt', () => {
  it('is the bucket value at its middle', () => {
    expect(valueAt(POINTS, 0.5 * H)).toBe(10);
    expect(valueAt(POINTS, 1.5 * H)).toBe(12);
  });

  it('interpolates linearly between the middles of adjacent buckets', () => {
    expect(valueAt(POINTS, H)).toBeCloseTo(11, 10);
    expect(valueAt(POINTS, 0.75 * H)).toBeCloseTo(10.5, 10);
    expect(valueAt(POINTS, 2.25 * H)).toBeCloseTo(13.5, 10);
    expect(valueAt(POINTS, 5 * H)).toBeCloseTo(21, 10);
  });

  it('holds a bucket value next to a gap or at the ends, and has none in a gap', () => {
    expect(valueAt(POINTS, 2.9 * H)).toBe(14);
    expect(valueAt(POINTS, 4.1 * H)).toBe(20);
    expect(valueAt(POINTS, 0.1 * H)).toBe(10);
    expect(valueAt(POINTS, 5.9 * H)).toBe(22);
    expect(valueAt(POINTS, 3.5 * H)).toBeNull();
    expect(valueAt(POINTS, 7 * H)).toBeNull();
    expect(valueAt(undefined, H)).toBeNull();
  });

  it('interpolates between calendar buckets of different lengths by their middles', () => {
    // A 23-hour day (spring forward) followed by a 24-hour one.
    const days: SeriesPoints = { start: [0, 23 * H], end: [23 * H, 47 * H], value: [0, 10] };
    const first = 11.5 * H;
    const second = 35 * H;
    expect(valueAt(days, (first + second) / 2)).toBeCloseTo(5, 10);
  });
});

describe('steps, merging and roles', () => {
  it('lists every bucket start once, sorted', () => {
    const steps = stepsOf({ a: POINTS, b: { start: [3 * H, 0], end: [4 * H, H], value: [1, 2] } });
    expect(steps).toEqual([0, H, 2 * H, 3 * H, 4 * H, 5 * H]);
    expect(stepAtOrBefore(steps, 3.2 * H)).toBe(3 * H);
    expect(stepAtOrBefore(steps, -5)).toBe(0);
    expect(stepAtOrBefore([], 5)).toBeUndefined();
  });

  it('merges chunks in time order without repeating a bucket', () => {
    const roles = { sensors: {}, rooms: {}, outdoor: {} };
    const merged = mergeSeries([
      {
        series: { a: { start: [2 * H, 3 * H], end: [3 * H, 4 * H], value: [3, 4] } },
        entities: roles,
      },
      {
        series: { a: { start: [0, H, 2 * H], end: [H, 2 * H, 3 * H], value: [1, 2, 3] } },
        entities: roles,
      },
    ]);
    expect(merged.a).toEqual({
      start: [0, H, 2 * H, 3 * H],
      end: [H, 2 * H, 3 * H, 4 * H],
      value: [1, 2, 3, 4],
    });
  });

  it('reads each role at a time; a missing entity or bucket is null', () => {
    const values = historyValuesAt(
      {
        'sensor.a': POINTS,
        'sensor.out': { start: [0], end: [6 * H], value: [4] },
        'binary_sensor.w': { start: [0, H], end: [H, 2 * H], value: [0, 1] },
      },
      {
        sensors: { a: { temperature: 'sensor.a' }, b: { humidity: 'sensor.b' } },
        rooms: {
          living: { temperature: 'sensor.a', window: 'binary_sensor.w' },
          hall: { temperature: 'sensor.none' },
        },
        outdoor: { temperature: 'sensor.out' },
      },
      'temperature',
      1.5 * H,
    );
    expect(values).toEqual({
      rooms: { living: 12, hall: null },
      windows: { living: 1 },
      sensors: { a: 12, b: null },
      outdoor: 4,
    });
  });
});

describe('ranges and chunks', () => {
  it('picks the interval from the range', () => {
    const range = (days: number) => ({ start: 0, end: days * 86_400 });
    expect(defaultResolution(range(1))).toBe('hour');
    expect(defaultResolution(range(30))).toBe('hour');
    expect(defaultResolution(range(365))).toBe('day');
    expect(defaultResolution(range(3 * 365))).toBe('week');
    expect(defaultResolution(range(20 * 365))).toBe('month');
  });

  it('ends a preset at the next full hour', () => {
    expect(presetRange('24h', 10 * H + 5)).toEqual({ start: -13 * H, end: 11 * H });
    expect(presetRange('7d', 10 * H)).toEqual({ start: 10 * H - 7 * 86_400, end: 10 * H });
  });

  it('cuts hours into epoch-aligned weeks and calendar intervals not at all', () => {
    const week = 7 * 86_400;
    const range = { start: week - 2 * H, end: 2 * week + 5 * H };
    expect(chunksOf(range, 'hour')).toEqual([
      { start: week - 2 * H, end: week },
      { start: week, end: 2 * week },
      { start: 2 * week, end: 2 * week + 5 * H },
    ]);
    expect(chunksOf(range, 'day')).toEqual([range]);
    expect(chunksOf({ start: 0, end: 2 * 86_400 }, '5minute')).toHaveLength(2);
    const chunks = chunksOf(range, 'hour');
    expect(chunkIndexAt(chunks, week + 1)).toBe(1);
    expect(chunkIndexAt(chunks, 0)).toBe(0);
    expect(chunkIndexAt(chunks, 3 * week)).toBe(2);
  });
});
