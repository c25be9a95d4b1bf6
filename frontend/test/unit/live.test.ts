import { readFileSync } from 'node:fs';

import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';

import type { Bundle } from '../../src/home.js';
import {
  LiveClient,
  liveBoundaries,
  liveRoomValues,
  liveSensorValues,
  roomBoundary,
  type BoundaryRule,
  type LiveConnection,
  type LiveEvent,
  type LiveValues,
} from '../../src/live.js';

const bundle = JSON.parse(
  readFileSync(
    new URL('../../../custom_components/roomcanvas/example/bundle.json', import.meta.url),
    'utf8',
  ),
) as Bundle;

const roomValue = (value: number | null, boundary: number | null, gain: number) => ({
  value,
  sensor_mean: value,
  interpolated: true,
  boundary,
  boundary_gain: gain,
  open: gain === 1,
});

const values: LiveValues = {
  units: { temperature: '°C', humidity: '%', pressure: 'hPa' },
  sensors: {
    living: {
      temperature: { entity_id: 'sensor.l', value: 21.5, problem: null, offset: -0.2 },
      humidity: { entity_id: 'sensor.lh', value: null, problem: 'stale' },
    },
    kitchen: { contact: { entity_id: 'binary_sensor.k', value: true, problem: null } },
  },
  rooms: {
    living: { window: false, temperature: roomValue(21.2, 19.1, 0.02) },
    balcony: { window: null, temperature: roomValue(4, 4, 1) },
    hall: { window: null, temperature: roomValue(null, null, 0) },
  },
  openings: {},
  outdoor: { temperature: { value: 4, entity_id: 'sensor.o' } },
};

describe('the live values', () => {
  it('give every room its value and boundary, null where there is none', () => {
    const rooms = liveRoomValues(values, bundle.rooms, 'temperature');
    expect(rooms.living).toBe(21.2);
    expect(rooms.hall).toBeNull();
    expect(rooms.kitchen).toBeNull();
    expect(Object.keys(rooms).sort()).toEqual(bundle.rooms.map((r) => r.id).sort());
    const boundaries = liveBoundaries(values, bundle.rooms, 'temperature');
    expect(boundaries.living).toEqual({ value: 19.1, gain: 0.02 });
    expect(boundaries.balcony).toEqual({ value: 4, gain: 1 });
    expect(boundaries.hall).toBeNull();
    expect(liveRoomValues(undefined, bundle.rooms, 'temperature').living).toBeNull();
  });

  it('give each sensor its value, and none where the integration left it out', () => {
    const temperatures = liveSensorValues(values, bundle.sensors, 'temperature');
    expect(temperatures.living).toBe(21.5);
    expect(temperatures.kitchen).toBeNull();
    expect(liveSensorValues(values, bundle.sensors, 'humidity').living).toBeNull();
  });
});

describe('the boundary rule for history', () => {
  const rule: BoundaryRule = {
    rule: 'boundary',
    closed_gain: 0.02,
    other_room_gain: 0.5,
    r_si: 0.13,
    rooms: {
      living: { k: 0.143, openings: ['w'], always_open: false },
      porch: { k: 0.2, openings: ['p'], always_open: true },
    },
  };
  const indoor = { id: 'living', outdoor: false };

  it('puts closed glass between the air and the outside', () => {
    const boundary = roomBoundary(rule, indoor, 'temperature', 21, 4);
    expect(boundary?.value).toBeCloseTo(21 - 0.143 * 17, 10);
    expect(boundary?.gain).toBe(0.02);
  });

  it('lets no outdoor humidity through glass, and nothing without openings or values', () => {
    expect(roomBoundary(rule, indoor, 'humidity', 50, 80)).toBeNull();
    expect(roomBoundary(rule, { id: 'hall', outdoor: false }, 'temperature', 21, 4)).toBeNull();
    expect(roomBoundary(rule, indoor, 'temperature', null, 4)).toBeNull();
    expect(roomBoundary(rule, indoor, 'temperature', 21, null)).toBeNull();
  });

  it('takes outdoor air in outdoor rooms, through openings without glass, by the paper’s rule', () => {
    expect(roomBoundary(rule, { id: 'balcony', outdoor: true }, 'humidity', 50, 80)).toEqual({
      value: 80,
      gain: 1,
    });
    expect(roomBoundary(rule, { id: 'porch', outdoor: false }, 'temperature', 21, 4)).toEqual({
      value: 4,
      gain: 1,
    });
    // A window open (its room's window sensor in history): outdoor air, humidity too.
    expect(roomBoundary(rule, indoor, 'humidity', 50, 80, true)).toEqual({ value: 80, gain: 1 });
    expect(roomBoundary({ ...rule, rule: 'outdoor' }, indoor, 'temperature', 21, 4)).toEqual({
      value: 4,
      gain: 1,
    });
  });
});

describe('the subscription', () => {
  beforeEach(() => {
    vi.useFakeTimers();
  });
  afterEach(() => {
    vi.useRealTimers();
  });

  function fakeConnection() {
    const calls: { message: Record<string, unknown>; callback: (event: unknown) => void }[] = [];
    let unsubscribed = 0;
    const connection: LiveConnection = {
      subscribeMessage: (
        callback: (event: LiveEvent) => void,
        message: Record<string, unknown>,
      ) => {
        calls.push({ message, callback: callback as (event: unknown) => void });
        return Promise.resolve(() => {
          unsubscribed += 1;
          return Promise.resolve();
        });
      },
    };
    return { connection, calls, unsubscribed: () => unsubscribed };
  }

  it('hands over every event and subscribes again when the integration ends it', async () => {
    const { connection, calls, unsubscribed } = fakeConnection();
    const received: LiveValues[] = [];
    const reloads: boolean[] = [];
    const client = new LiveClient(
      (v, afterReload) => {
        received.push(v);
        reloads.push(afterReload);
      },
      () => undefined,
    );
    client.start(connection, 'entry-1');
    await vi.runAllTimersAsync();
    expect(calls.map((c) => c.message)).toEqual([
      { type: 'roomcanvas/subscribe', entry_id: 'entry-1' },
    ]);
    calls[0]?.callback({ values });
    expect(received).toEqual([values]);
    // The entry reloads: a new subscription follows after a short wait.
    calls[0]?.callback({ ended: 'reloaded' });
    expect(calls).toHaveLength(1);
    await vi.advanceTimersByTimeAsync(600);
    expect(calls).toHaveLength(2);
    calls[1]?.callback({ values });
    calls[1]?.callback({ values });
    expect(received).toHaveLength(3);
    // The first values after the reload say so (the card checks whether the home changed).
    expect(reloads).toEqual([false, true, false]);
    client.stop();
    await vi.runAllTimersAsync();
    expect(unsubscribed()).toBe(1);
    // Events of a stopped subscription are dropped.
    calls[1]?.callback({ values });
    expect(received).toHaveLength(3);
  });

  it('retries with growing delays while the home is not there, and says why', async () => {
    const errors: unknown[] = [];
    let attempts = 0;
    const connection: LiveConnection = {
      subscribeMessage: () => {
        attempts += 1;
        // eslint-disable-next-line @typescript-eslint/prefer-promise-reject-errors
        return Promise.reject({ code: 'not_found', message: 'no home' });
      },
    };
    const client = new LiveClient(
      () => undefined,
      (e) => errors.push(e),
    );
    client.start(connection, 'entry-1');
    await vi.advanceTimersByTimeAsync(0);
    expect(attempts).toBe(1);
    await vi.advanceTimersByTimeAsync(500);
    expect(attempts).toBe(2);
    await vi.advanceTimersByTimeAsync(999);
    expect(attempts).toBe(2);
    await vi.advanceTimersByTimeAsync(1);
    expect(attempts).toBe(3);
    expect(errors[0]).toEqual({ code: 'not_found', message: 'no home' });
    client.stop();
    await vi.advanceTimersByTimeAsync(60_000);
    expect(attempts).toBe(3);
  });
});
