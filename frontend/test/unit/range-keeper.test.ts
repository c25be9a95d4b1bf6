import { describe, expect, it } from 'vitest';

import { RangeKeeper, indoorValues } from '../../src/card/range-keeper.js';
import type { SceneHome, SceneTime } from '../../src/card/scene-values.js';
import { autoRange, type RangeOptions } from '../../src/colour-range.js';
import type { LiveRoomValue, LiveValues } from '../../src/live.js';
import type { HistoryValues, SeriesPoints, SeriesRoles } from '../../src/time/timeline.js';

const room = (id: string, outdoor = false) => ({
  id,
  name: id,
  level: 'ground',
  outdoor,
  polygon: [],
});
const sensor = (id: string, room: string, outdoor = false) => ({
  sensor: id,
  name: id,
  level: 'ground',
  room,
  outdoor,
  position: [0, 0, 0] as const,
  quantities: ['temperature' as const],
});

/** Two rooms, a balcony with a sensor of its own, and an outdoor sensor on the wall. */
const HOME: SceneHome = {
  bundle: {
    format: 'roomcanvas-bundle',
    version: 1,
    name: 'Test',
    coordinates: { north: [0, 1, 0] },
    levels: [],
    rooms: [room('living'), room('bed'), room('balcony', true)],
    openings: [],
    sensors: [
      sensor('a', 'living'),
      sensor('b', 'bed'),
      sensor('c', 'balcony'),
      sensor('wall', 'living', true),
    ],
    files: {},
    distance_volumes: null,
  },
  boundaries: { rule: 'boundary', closed_gain: 0.2, other_room_gain: 0.5, r_si: 0.13, rooms: {} },
  idw_power: 2,
};

function roomValue(value: number | null): LiveRoomValue {
  return {
    value,
    sensor_mean: value,
    interpolated: false,
    boundary: null,
    boundary_gain: 1,
    open: false,
  };
}

const reading = (value: number | null) => ({
  temperature: { entity_id: 'sensor.x', value, problem: null },
});

/** Indoors 20–21.6 °C; the balcony, its sensor, the wall sensor and the outdoor value far off. */
const LIVE: LiveValues = {
  units: { temperature: '°C' },
  sensors: { a: reading(21.6), b: reading(20), c: reading(3), wall: reading(-4) },
  rooms: {
    living: { window: null, temperature: roomValue(21) },
    bed: { window: null, temperature: roomValue(20.2) },
    balcony: { window: null, temperature: roomValue(2) },
  },
  openings: {},
  outdoor: { temperature: { value: -5, entity_id: 'sensor.outdoor' } },
};

function liveTime(): SceneTime {
  return {
    mode: 'live',
    threshold: { enabled: false, value: 24, below: false },
    shares: undefined,
    roles: undefined,
    series: {},
    steps: [],
    range: { start: 0, end: 1 },
    values: () => undefined,
  };
}

const ROLES: SeriesRoles = {
  rooms: {
    living: { temperature: 'sensor.living' },
    bed: { temperature: 'sensor.bed' },
    balcony: { temperature: 'sensor.balcony' },
  },
  sensors: {
    a: { temperature: 'sensor.a' },
    c: { temperature: 'sensor.c' },
    wall: { temperature: 'sensor.wall' },
  },
  outdoor: { temperature: 'sensor.outdoor' },
};

const points = (...value: number[]): SeriesPoints => ({
  start: value.map((_, i) => i * 3600),
  end: value.map((_, i) => (i + 1) * 3600),
  value,
});

/** A day: the living room from 19.5 to 24.3 °C, the bedroom steady; outdoors far colder. */
const SERIES = {
  'sensor.living': points(19.5, 21, 24.3),
  'sensor.bed': points(20, 20, 20),
  'sensor.a': points(20.5, 21, 22),
  'sensor.balcony': points(4, 2, 0),
  'sensor.c': points(5, 1, -1),
  'sensor.wall': points(3, -3, -8),
  'sensor.outdoor': points(2, -2, -9),
};

const FRAME: HistoryValues = {
  rooms: { living: 22.4, bed: 20, balcony: -1 },
  windows: {},
  sensors: { a: 22, c: -1, wall: -6 },
  outdoor: -7,
};

function historyTime(extra: Partial<SceneTime>): SceneTime {
  return { ...liveTime(), mode: 'history', values: () => FRAME, ...extra };
}

const NONE: RangeOptions = { min: undefined, max: undefined, comfort: undefined };

/** The values that are there, in order. */
const sorted = (values: (number | null)[]): number[] =>
  values.filter((v): v is number => v !== null).sort((a, b) => a - b);

describe('the values the colour range spans', () => {
  it('are the indoor rooms and sensors live, not the outdoor ones', () => {
    const values = indoorValues(HOME, 'temperature', LIVE, liveTime());
    expect(sorted(values)).toEqual([20, 20.2, 21, 21.6]);
    // So the balcony's 2 °C and the outdoor −5 °C do not stretch the range.
    expect(autoRange(values, 'temperature', '°C', NONE)).toMatchObject({ min: 19, max: 23 });
    expect(indoorValues(HOME, 'humidity', LIVE, liveTime()).every((v) => v === null)).toBe(true);
  });

  it('are every indoor value of the history fetched for the range, in history mode', () => {
    const time = historyTime({ roles: ROLES, series: SERIES });
    expect(indoorValues(HOME, 'temperature', LIVE, time)).toEqual([19.5, 24.3]);
    expect(
      autoRange(indoorValues(HOME, 'temperature', LIVE, time), 'temperature', '°C', NONE),
    ).toMatchObject({ min: 17, max: 25 });
    // New chunks come as a new series object: their values count.
    const more = historyTime({
      roles: ROLES,
      series: { ...SERIES, 'sensor.bed': points(20, 17.2, 20) },
    });
    expect(indoorValues(HOME, 'temperature', LIVE, more)).toEqual([17.2, 24.3]);
  });

  it('are those at the shown time while no history of the indoor entities is there', () => {
    const time = historyTime({ roles: ROLES, series: { 'sensor.outdoor': points(1) } });
    expect(sorted(indoorValues(HOME, 'temperature', LIVE, time))).toEqual([20, 22, 22.4]);
    expect(
      indoorValues(HOME, 'temperature', LIVE, historyTime({ values: () => undefined })),
    ).toEqual([]);
  });
});

describe('the range the card keeps', () => {
  it('moves only as the range allows, and starts afresh when the options change', () => {
    const keeper = new RangeKeeper();
    expect(keeper.update(NONE, 'temperature', '°C', [21, 23.2])).toMatchObject({ max: 24 });
    // Back a little: kept.
    expect(keeper.update(NONE, 'temperature', '°C', [21, 22.8])).toMatchObject({ max: 24 });
    // Other options: no memory of the range before.
    expect(keeper.update({ ...NONE, comfort: 21 }, 'temperature', '°C', [21, 22.8])).toMatchObject({
      max: 23,
    });
  });

  it('keeps the range the values made while there are none, and starts from it after', () => {
    const keeper = new RangeKeeper();
    expect(keeper.update(NONE, 'temperature', '°C', [20.5, 21])).toMatchObject({
      min: 19,
      max: 23,
    });
    expect(keeper.update(NONE, 'temperature', '°C', [null, null])).toMatchObject({
      min: 19,
      max: 23,
    });
    // A first range without values (the default width) holds nothing back when values come.
    const fresh = new RangeKeeper();
    expect(fresh.update(NONE, 'temperature', '°C', [])).toMatchObject({ min: 16, max: 26 });
    expect(fresh.update(NONE, 'temperature', '°C', [19.2, 22.8])).toMatchObject({
      min: 19,
      max: 23,
    });
  });
});
