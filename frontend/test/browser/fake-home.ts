/**
 * A fake Home Assistant for the browser tests: the `roomcanvas/home` answer for the example
 * bundle (built in Node from bundle.json) and a page script that turns it into a `hass` object
 * whose `callWS` answers it and whose `fetchWithAuth` is `fetch`.
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';

import type { Bundle, HomeAnswer } from '../../src/home.js';
import type { HassEntityState, HomeAssistant } from '../../src/types.js';
import { BUNDLE_PATH, EXAMPLE_DIR } from './harness.js';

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

/** Entity states: each room's mean and each sensor at the given values. */
export function exampleStates(
  temperatures: Record<string, number | 'unavailable'>,
  humidity = 45,
  updated = new Date().toISOString(),
): Record<string, HassEntityState> {
  const states: Record<string, HassEntityState> = {};
  const put = (entity_id: string, state: string): void => {
    states[entity_id] = {
      entity_id,
      state,
      attributes: {},
      last_changed: updated,
      last_updated: updated,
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

/** What the page needs to build a fake `hass` (everything JSON). */
export interface FakeHassSpec {
  answer: HomeAnswer | null;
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
    config: { unit_system: { temperature: spec.unit ?? '°C' } },
    callWS: <T>(message: { type: string } & Record<string, unknown>): Promise<T> => {
      window.wsCalls.push(message);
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
