/**
 * A fake Home Assistant for the browser tests: the `roomcanvas/home` answer for the example
 * bundle (built in Node from bundle.json) and a page script that turns it into a `hass` object
 * whose `callWS` answers it and whose `fetchWithAuth` is `fetch`.
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';

import type { Bundle, HomeAnswer } from '../../src/home.js';
import type { SeriesAnswer, SeriesPoints } from '../../src/time/timeline.js';
import type { HassEntityState, HomeAssistant } from '../../src/types.js';
import { BUNDLE_PATH, DAYTIME, EXAMPLE_DIR } from './harness.js';

export const EXAMPLE_BUNDLE = JSON.parse(
  readFileSync(join(EXAMPLE_DIR, 'bundle.json'), 'utf8'),
) as Bundle;

export const roomEntity = (room: string, quantity: string): string =>
  `sensor.${room.replace(/-/g, '_')}_mean_${quantity}`;
export const sensorEntity = (sensor: string, quantity: string): string =>
  `sensor.${sensor.replace(/-/g, '_')}_${quantity}`;

/** The integration's answer for the example home, every room and sensor bound. */
export function exampleAnswer(files: Partial<Record<string, string>> = {}): HomeAnswer {
  const bundle = EXAMPLE_BUNDLE;
  const fileUrls: Record<string, string> = {};
  for (const [name, info] of Object.entries(bundle.files)) {
    fileUrls[name] = files[name] ?? `${BUNDLE_PATH}${name}?v=${info.sha256.slice(0, 8)}`;
  }
  return {
    entry_id: 'example',
    title: bundle.name,
    bundle,
    files: fileUrls,
    sensors: Object.fromEntries(
      bundle.sensors.map((s) => [
        s.sensor,
        {
          temperature: sensorEntity(s.sensor, 'temperature'),
          humidity: sensorEntity(s.sensor, 'humidity'),
        },
      ]),
    ),
    rooms: Object.fromEntries(
      bundle.rooms.map((r) => [
        r.id,
        { temperature: roomEntity(r.id, 'temperature'), humidity: roomEntity(r.id, 'humidity') },
      ]),
    ),
    outdoor: { temperature: sensorEntity('balcony', 'temperature'), humidity: null },
    idw_power: 2,
    stale_after_s: 3600,
  };
}

/**
 * Entity states: each room's mean and each sensor at the given values, last updated at `updated`
 * (the pinned clock of the page they are shown in, so none is stale whatever the date of the run).
 */
export function exampleStates(
  temperatures: Record<string, number | 'unavailable'>,
  humidity = 45,
  updated: Date = DAYTIME,
): Record<string, HassEntityState> {
  const states: Record<string, HassEntityState> = {};
  const at = updated.toISOString();
  const put = (entity_id: string, state: string): void => {
    states[entity_id] = {
      entity_id,
      state,
      attributes: {},
      last_changed: at,
      last_updated: at,
    };
  };
  for (const room of EXAMPLE_BUNDLE.rooms) {
    const value = temperatures[room.id] ?? 21;
    put(roomEntity(room.id, 'temperature'), String(value));
    put(roomEntity(room.id, 'humidity'), String(humidity));
  }
  for (const sensor of EXAMPLE_BUNDLE.sensors) {
    const value = temperatures[sensor.room ?? ''] ?? 21;
    put(sensorEntity(sensor.sensor, 'temperature'), String(value));
    put(sensorEntity(sensor.sensor, 'humidity'), String(humidity));
  }
  return states;
}

/**
 * A fake history: hourly buckets from `start` to `end` (epoch seconds) for every entity of the
 * example home's temperature. `early` and `late` give each room's value (its mean and its
 * sensors) before and after `switchAt`; the outdoor sensor is `outdoor` throughout.
 */
export interface FakeHistory {
  start: number;
  end: number;
  switchAt: number;
  early: Record<string, number>;
  late: Record<string, number>;
  outdoor: number;
  /** Rooms without any bucket in this range (a gap). */
  gapFrom?: number;
  gapTo?: number;
  /** Share above the threshold per room, answered when a request has a threshold. */
  shares?: Record<string, number>;
  /** Rejects every series request with this error. */
  error?: { code: string; message: string };
}

/** The whole fake history as a series answer (the page cuts it to each request's range). */
export function historyAnswer(history: FakeHistory): SeriesAnswer {
  const series: Record<string, SeriesPoints> = {};
  const put = (entity: string, valueAt: (t: number) => number): void => {
    const start: number[] = [];
    const end: number[] = [];
    const value: number[] = [];
    for (let t = history.start; t < history.end; t += 3600) {
      if (history.gapFrom !== undefined && t >= history.gapFrom && t < (history.gapTo ?? 0))
        continue;
      start.push(t);
      end.push(t + 3600);
      value.push(valueAt(t));
    }
    series[entity] = { start, end, value };
  };
  const roomValue = (room: string, t: number): number =>
    (t < history.switchAt ? history.early[room] : history.late[room]) ?? 21;
  const sensors: Record<string, Record<string, string>> = {};
  const rooms: Record<string, Record<string, string>> = {};
  for (const room of EXAMPLE_BUNDLE.rooms) {
    const entity = roomEntity(room.id, 'temperature');
    rooms[room.id] = { temperature: entity };
    put(entity, (t) => roomValue(room.id, t));
  }
  for (const sensor of EXAMPLE_BUNDLE.sensors) {
    const entity = sensorEntity(sensor.sensor, 'temperature');
    sensors[sensor.sensor] = { temperature: entity };
    put(entity, (t) => (sensor.outdoor ? history.outdoor : roomValue(sensor.room ?? '', t)));
  }
  const outdoor = sensorEntity('balcony', 'temperature');
  put(outdoor, () => history.outdoor);
  return { series, entities: { sensors, rooms, outdoor: { temperature: outdoor } } };
}

/** What the page needs to build a fake `hass` (everything JSON). */
export interface FakeHassSpec {
  answer: HomeAnswer | null;
  /** The answer to `roomcanvas/series` (cut to each request's range) and its options. */
  history?: { answer: SeriesAnswer; shares?: Record<string, number>; error?: FakeHistory['error'] };
  timeZone?: string;
  /** Rejects `callWS` with this `{code, message}` instead of answering. */
  wsError?: { code: string; message: string };
  states: Record<string, HassEntityState>;
  unit?: '°C' | '°F';
  darkMode?: boolean;
}

declare global {
  interface Window {
    makeHass: (spec: FakeHassSpec) => HomeAssistant;
    /** `callWS` messages the fake received. */
    wsCalls: unknown[];
  }
}

/** Page script: defines `window.makeHass`. */
export function installFakeHass(): void {
  window.wsCalls = [];
  window.makeHass = (spec) => ({
    states: spec.states,
    themes: { darkMode: spec.darkMode ?? false },
    language: 'en',
    config: {
      unit_system: { temperature: spec.unit ?? '°C' },
      time_zone: spec.timeZone ?? 'Europe/Berlin',
    },
    callWS: <T>(message: { type: string } & Record<string, unknown>): Promise<T> => {
      window.wsCalls.push(message);
      const history = spec.history;
      if (message.type === 'roomcanvas/series' && history !== undefined) {
        // eslint-disable-next-line @typescript-eslint/prefer-promise-reject-errors
        if (history.error !== undefined) return Promise.reject(history.error);
        const start = Date.parse(String(message.start)) / 1000;
        const end = Date.parse(String(message.end)) / 1000;
        const series: Record<string, { start: number[]; end: number[]; value: number[] }> = {};
        for (const [entity, points] of Object.entries(history.answer.series)) {
          if (points === undefined) continue;
          const keep = points.start.map((s, i) => s < end && (points.end[i] ?? 0) > start);
          series[entity] = {
            start: points.start.filter((_, i) => keep[i]),
            end: points.end.filter((_, i) => keep[i]),
            value: points.value.filter((_, i) => keep[i]),
          };
        }
        const answer: Record<string, unknown> = { series, entities: history.answer.entities };
        if (message.threshold !== undefined) answer.shares = history.shares ?? {};
        // Answered a little later, like a real server.
        return new Promise((resolve) =>
          setTimeout(() => {
            resolve(answer as T);
          }, 20),
        );
      }
      // Home Assistant rejects with a plain `{code, message}` object, not an Error.
      // eslint-disable-next-line @typescript-eslint/prefer-promise-reject-errors
      if (spec.wsError !== undefined) return Promise.reject(spec.wsError);
      if (message.type !== 'roomcanvas/home' || spec.answer === null) {
        // eslint-disable-next-line @typescript-eslint/prefer-promise-reject-errors
        return Promise.reject({ code: 'unknown_command', message: 'Unknown command.' });
      }
      return Promise.resolve(spec.answer as T);
    },
    fetchWithAuth: (path: string, init?: RequestInit) => fetch(path, init),
  });
}
