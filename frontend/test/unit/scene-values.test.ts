import { describe, expect, it } from 'vitest';

import {
  NO_VALUE_GREY,
  PLAIN_MARKER,
  rampOf,
  sceneUpdate,
  sceneValues,
  shownRoomValues,
  type SceneHome,
  type SceneTime,
  type SceneValuesInput,
} from '../../src/card/scene-values.js';
import { RAMPS, colourFor, sampleRamp } from '../../src/colour-scale.js';
import type { LiveRoomValue, LiveValues } from '../../src/live.js';
import { SHARE_ABOVE, SHARE_NONE, shareColour } from '../../src/time/threshold.js';
import type { HistoryValues, SeriesRoles } from '../../src/time/timeline.js';

const room = (id: string, name: string, outdoor = false) => ({
  id,
  name,
  level: 'ground',
  outdoor,
  polygon: [],
});

const HOME: SceneHome = {
  bundle: {
    format: 'roomcanvas-bundle',
    version: 1,
    name: 'Test',
    coordinates: { north: [0, 1, 0] },
    levels: [],
    rooms: [room('living', 'Living room'), room('bed', 'Bedroom'), room('garden', 'Garden', true)],
    openings: [],
    sensors: [
      {
        sensor: 'a',
        name: 'A',
        level: 'ground',
        outdoor: false,
        position: [0, 0, 0],
        quantities: [],
      },
      {
        sensor: 'b',
        name: 'B',
        level: 'ground',
        outdoor: false,
        position: [1, 0, 0],
        quantities: [],
      },
    ],
    files: {},
    distance_volumes: null,
  },
  boundaries: {
    rule: 'boundary',
    closed_gain: 0.2,
    other_room_gain: 0.5,
    r_si: 0.13,
    rooms: { bed: { k: 0.5, openings: ['w1'], always_open: false } },
  },
  idw_power: 2,
};

const SCALE = {
  spec: { scale: 'diverging', min: 16, max: 26, comfort: 21, steps: 10, discrete: false } as const,
  unit: '°C',
};

function roomValue(value: number | null, boundary: number | null = null): LiveRoomValue {
  return {
    value,
    sensor_mean: value,
    interpolated: false,
    boundary,
    boundary_gain: 1,
    open: false,
  };
}

const LIVE: LiveValues = {
  units: { temperature: '°C' },
  sensors: {
    a: { temperature: { entity_id: 'sensor.a', value: 21.5, problem: null } },
    b: { temperature: { entity_id: 'sensor.b', value: null, problem: 'stale' } },
  },
  rooms: {
    living: { window: null, temperature: roomValue(21.5) },
    bed: { window: false, temperature: roomValue(18, 16) },
  },
  openings: {},
  outdoor: { temperature: { value: 4, entity_id: 'sensor.outdoor' } },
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

function historyTime(
  history: HistoryValues | undefined,
  extra: Partial<SceneTime> = {},
): SceneTime {
  return { ...liveTime(), mode: 'history', values: () => history, ...extra };
}

function input(overrides: Partial<SceneValuesInput> = {}): SceneValuesInput {
  return {
    home: HOME,
    mode: 'rooms',
    quantity: 'temperature',
    scale: SCALE,
    language: 'en',
    surfaces: false,
    live: LIVE,
    time: liveTime(),
    ...overrides,
  };
}

describe('sceneValues', () => {
  it('labels and colours each room from the live values; rooms without one are grey', () => {
    const values = sceneValues(input());
    expect(values.rooms.living).toEqual({
      name: 'Living room',
      value: '21.5 °C',
      colour: colourFor(SCALE.spec, 21.5),
      reading: 21.5,
    });
    expect(values.rooms.garden).toEqual({
      name: 'Garden',
      value: '–',
      colour: NO_VALUE_GREY,
      reading: null,
    });
    expect(values.surfaces).toBeUndefined();
    expect(values.threshold).toBeUndefined();
  });

  it('colours sensors on the scale, leaves out those without a value, marks them in plain mode', () => {
    expect(sceneValues(input()).sensors).toEqual({ a: colourFor(SCALE.spec, 21.5), b: null });
    const plain = sceneValues(input({ mode: 'plain' }));
    expect(plain.sensors).toEqual({ a: PLAIN_MARKER, b: null });
    // Plain mode: no room colours at all.
    expect(plain.rooms.living?.colour).toBeNull();
    expect(plain.rooms.garden?.colour).toBeNull();
  });

  it('formats values in the language given', () => {
    expect(sceneValues(input({ language: 'de' })).rooms.living?.value).toBe('21,5 °C');
  });

  it('hands the surfaces their sources, the boundaries pushed and the ramp', () => {
    const values = sceneValues(input({ mode: 'surfaces', surfaces: true }));
    // The shader colours the surfaces; labels still take the colour of rooms with a value.
    expect(values.rooms.living?.colour).toEqual(colourFor(SCALE.spec, 21.5));
    expect(values.rooms.garden?.colour).toBeNull();
    expect(values.threshold).toBeNull();
    expect(values.surfaces).toMatchObject({
      sources: { a: 21.5, b: null },
      boundaries: { living: null, bed: { value: 16, gain: 1 }, garden: null },
      outdoor: 4,
      scale: SCALE.spec,
      diverging: true,
      power: 2,
    });
    expect(values.surfaces?.ramp).toBe(rampOf(SCALE.spec.scale));
  });

  it('shows the history at the shown time, with boundaries by the integration’s rule', () => {
    const history: HistoryValues = {
      rooms: { living: 20, bed: 18 },
      windows: { bed: 0.75 },
      sensors: { a: 19 },
      outdoor: 2,
    };
    const values = sceneValues(
      input({ mode: 'surfaces', surfaces: true, time: historyTime(history) }),
    );
    expect(values.rooms.living?.value).toBe('20.0 °C');
    expect(values.surfaces?.sources).toEqual({ a: 19, b: null });
    expect(values.surfaces?.outdoor).toBe(2);
    // The bedroom's window was open for most of the step: outdoor air; the garden is outdoors.
    expect(values.surfaces?.boundaries).toEqual({
      living: null,
      bed: { value: 2, gain: 1 },
      garden: { value: 2, gain: 1 },
    });
    const closed = sceneValues(
      input({
        mode: 'surfaces',
        surfaces: true,
        time: historyTime({ ...history, windows: { bed: 0 } }),
      }),
    );
    // Closed glass: air − k · (air − outdoor) at the closed gain.
    expect(closed.surfaces?.boundaries?.bed).toEqual({ value: 18 - 0.5 * 16, gain: 0.2 });
  });

  it('shows nothing but dashes in history before the history has come', () => {
    const values = sceneValues(input({ time: historyTime(undefined) }));
    expect(values.rooms.living?.value).toBe('–');
    expect(values.sensors).toEqual({ a: null, b: null });
  });

  it('shows each room’s share in the threshold view, and the steps over the surfaces', () => {
    const roles: SeriesRoles = {
      sensors: { a: { temperature: 'sensor.a' } },
      rooms: { living: { temperature: 'sensor.living' } },
      outdoor: { temperature: 'sensor.outdoor' },
    };
    const points = (value: number) => ({
      start: [0, 10],
      end: [10, 20],
      value: [value, value + 1],
    });
    const time = historyTime(undefined, {
      threshold: { enabled: true, value: 24, below: false },
      shares: { living: 0.25, bed: null },
      roles,
      series: { 'sensor.a': points(20), 'sensor.living': points(22), 'sensor.outdoor': points(3) },
      steps: [0, 10],
      range: { start: 0, end: 20 },
    });
    const values = sceneValues(input({ mode: 'surfaces', surfaces: true, time }));
    expect(values.rooms.living).toEqual({
      name: 'Living room',
      value: '25 % above 24.0 °C',
      colour: shareColour(0.25, false),
      reading: 0.25,
    });
    expect(values.rooms.bed).toEqual({
      name: 'Bedroom',
      value: '–',
      colour: NO_VALUE_GREY,
      reading: null,
    });
    // The shares come instead of the surfaces' current values.
    expect(values.surfaces).toBeUndefined();
    expect(values.threshold?.none).toEqual(SHARE_NONE);
    expect(values.threshold?.full).toEqual(SHARE_ABOVE);
    expect(
      values.threshold?.steps.map((step) => [step.length, step.sources, step.outdoor]),
    ).toEqual([
      [10, { a: 20, outside: 3 }, 3],
      [10, { a: 21, outside: 4 }, 4],
    ]);
    expect(values.threshold?.steps[0]?.boundaries?.garden).toEqual({ value: 3, gain: 1 });
  });
});

describe('shownRoomValues', () => {
  it('takes the history in history mode and the live values otherwise', () => {
    expect(shownRoomValues(HOME, 'temperature', LIVE, liveTime())).toEqual({
      living: 21.5,
      bed: 18,
      garden: null,
    });
    const history = { rooms: { living: 19 }, windows: {}, sensors: {}, outdoor: null };
    expect(shownRoomValues(HOME, 'temperature', LIVE, historyTime(history))).toEqual({
      living: 19,
    });
    expect(shownRoomValues(HOME, 'temperature', LIVE, historyTime(undefined))).toEqual({});
  });
});

describe('rampOf', () => {
  it('samples each scale once, evenly from its low end to its high end', () => {
    const ramp = rampOf('sequential');
    expect(ramp).toHaveLength(256);
    expect(ramp[0]).toEqual(sampleRamp(RAMPS.sequential, 0));
    expect(ramp[255]).toEqual(sampleRamp(RAMPS.sequential, 1));
    expect(ramp[128]).toEqual(sampleRamp(RAMPS.sequential, 128 / 255));
    expect(rampOf('sequential')).toBe(ramp);
    expect(rampOf('diverging')).not.toBe(ramp);
  });
});

describe('sceneUpdate', () => {
  it('hands over only the rooms whose label or colour changed', () => {
    const before = sceneValues(input());
    const live: LiveValues = {
      ...LIVE,
      rooms: { ...LIVE.rooms, living: { window: null, temperature: roomValue(22) } },
    };
    const after = sceneValues(input({ live }));
    const update = sceneUpdate(before, after);
    expect(Object.keys(update.rooms)).toEqual(['living']);
    expect(update.sensors).toBe(after.sensors);
    expect(sceneUpdate(after, after).rooms).toEqual({});
    expect(Object.keys(sceneUpdate(undefined, after).rooms)).toEqual(['living', 'bed', 'garden']);
  });

  it('keeps the surfaces and the threshold view as they are', () => {
    const next = sceneValues(input({ mode: 'surfaces', surfaces: true }));
    const update = sceneUpdate(next, next);
    expect(update.surfaces).toBe(next.surfaces);
    expect(update.threshold).toBeNull();
    expect('threshold' in sceneUpdate(undefined, sceneValues(input()))).toBe(false);
  });
});
