/**
 * A fake Home Assistant for the browser tests: the `roomcanvas/home` answer for the example
 * bundle (built in Node from bundle.json) and a page script that turns it into a `hass` object
 * whose `callWS` answers it and whose `fetchWithAuth` is `fetch`.
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';

import type { Bundle, HomeAnswer } from '../../src/home.js';
import type { BoundaryRule, LiveEvent, LiveValues } from '../../src/live.js';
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
    boundaries: exampleBoundaries(bundle),
    units: { temperature: '°C', humidity: '%', pressure: 'hPa' },
  };
}

/** Glass' share of the difference to outside per room, as the integration describes it. */
function exampleBoundaries(bundle: Bundle): BoundaryRule {
  const outdoorRooms = new Set(bundle.rooms.filter((r) => r.outdoor).map((r) => r.id));
  const perRoom = new Map<string, { area: number; ua: number; ids: string[]; open: boolean }>();
  for (const opening of bundle.openings) {
    const rooms = (opening as unknown as { rooms: (string | null)[] }).rooms;
    const indoor = rooms.filter((r): r is string => r !== null && !outdoorRooms.has(r));
    const outside = rooms.filter((r) => r === null || outdoorRooms.has(r));
    if (indoor.length !== 1 || outside.length !== 1) continue;
    const room = indoor[0] ?? '';
    const area = opening.width * opening.height;
    const u = opening.u_value ?? (opening.type === 'door' ? 1.8 : 1.1);
    const entry = perRoom.get(room) ?? { area: 0, ua: 0, ids: [], open: false };
    entry.area += area;
    entry.ua += area * u;
    entry.ids.push(opening.id);
    entry.open ||= opening.type === 'passage';
    perRoom.set(room, entry);
  }
  const rooms: Record<string, { k: number; openings: string[]; always_open: boolean }> = {};
  for (const [room, entry] of perRoom) {
    rooms[room] = {
      k: (entry.ua / entry.area) * 0.13,
      openings: entry.ids,
      always_open: entry.open,
    };
  }
  return { rule: 'boundary', closed_gain: 0.02, other_room_gain: 0.5, r_si: 0.13, rooms };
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
  /**
   * The loaded homes `roomcanvas/homes` lists (without, the command is unknown); with more than
   * one, `roomcanvas/home` without an `entry_id` is ambiguous, as the integration answers.
   */
  homes?: { entry_id: string; title: string }[];
  states: Record<string, HassEntityState>;
  /** What the integration pushes; by default derived from `states` as the integration would. */
  live?: LiveValues;
  unit?: '°C' | '°F';
  darkMode?: boolean;
}

declare global {
  interface Window {
    makeHass: (spec: FakeHassSpec) => HomeAssistant;
    /** `callWS` messages the fake received. */
    wsCalls: unknown[];
    /** The open live subscriptions. */
    liveSubscribers: ((values: LiveValues) => void)[];
    /**
     * The integration's entry reloads: every open subscription gets `{ended}`, and from now on
     * `roomcanvas/home` answers `answer` (when given).
     */
    reloadEntry: (answer?: HomeAnswer) => void;
  }
}

/** Page script: defines `window.makeHass`. */
export function installFakeHass(): void {
  window.wsCalls = [];
  window.liveSubscribers = [];
  let reloadedAnswer: HomeAnswer | undefined;
  const enders = new Map<(values: LiveValues) => void, () => void>();
  window.reloadEntry = (answer) => {
    reloadedAnswer = answer ?? reloadedAnswer;
    for (const subscriber of [...window.liveSubscribers]) enders.get(subscriber)?.();
  };
  /** The values the integration would push for the states (see the integration's live.py). */
  const liveValues = (spec: FakeHassSpec): LiveValues => {
    const answer = spec.answer;
    const number = (entity: string | null | undefined): number | null => {
      if (entity === null || entity === undefined) return null;
      const state = spec.states[entity]?.state;
      if (state === undefined || state === '' || state === 'unavailable' || state === 'unknown')
        return null;
      const value = Number(state);
      return Number.isFinite(value) ? value : null;
    };
    const sensors: LiveValues['sensors'] = {};
    const rooms: Record<string, NonNullable<LiveValues['rooms'][string]>> = {};
    const outdoor = number(answer?.outdoor.temperature);
    for (const sensor of answer?.bundle.sensors ?? []) {
      const per: Record<
        string,
        { entity_id: string; value: number | null; problem: string | null }
      > = {};
      const bound: Readonly<Record<string, string | undefined>> = {
        ...answer?.sensors[sensor.sensor],
      };
      for (const [quantity, entity] of Object.entries(bound)) {
        if (entity === undefined) continue;
        const value = number(entity);
        per[quantity] = {
          entity_id: entity,
          value,
          problem: value === null ? 'unavailable' : null,
        };
      }
      (sensors as Record<string, unknown>)[sensor.sensor] = per;
    }
    for (const room of answer?.bundle.rooms ?? []) {
      const per: NonNullable<LiveValues['rooms'][string]> = { window: null };
      for (const quantity of ['temperature', 'humidity'] as const) {
        const air = number(answer?.rooms[room.id]?.[quantity]);
        const openings = answer?.boundaries.rooms[room.id];
        let boundary: number | null = null;
        let gain = 0;
        if (outdoor !== null && quantity === 'temperature') {
          if (room.outdoor || openings?.always_open === true) {
            boundary = outdoor;
            gain = 1;
          } else if (openings !== undefined && air !== null) {
            boundary = air - openings.k * (air - outdoor);
            gain = answer?.boundaries.closed_gain ?? 0;
          }
        }
        per[quantity] = {
          value: air,
          sensor_mean: air,
          interpolated: true,
          boundary,
          boundary_gain: gain,
          open: gain === 1,
        };
      }
      rooms[room.id] = per;
    }
    return {
      units: { temperature: spec.unit ?? '°C', humidity: '%', pressure: 'hPa' },
      sensors,
      rooms,
      openings: {},
      outdoor: { temperature: { value: outdoor, entity_id: answer?.outdoor.temperature ?? null } },
    };
  };
  // Each fake `hass` has a connection of its own, pushing that spec's values: a card given a
  // new `hass` subscribes on its connection (Home Assistant keeps one connection object).
  window.makeHass = (spec) => makeHass(spec, spec.live ?? liveValues(spec));
  const makeHass = (spec: FakeHassSpec, values: LiveValues): HomeAssistant => ({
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
      if (message.type === 'roomcanvas/homes' && spec.homes !== undefined) {
        return Promise.resolve({ homes: spec.homes } as T);
      }
      if (
        message.type === 'roomcanvas/home' &&
        message.entry_id === undefined &&
        (spec.homes?.length ?? 0) > 1
      ) {
        // eslint-disable-next-line @typescript-eslint/prefer-promise-reject-errors
        return Promise.reject({ code: 'ambiguous_entry', message: 'Several RoomCanvas homes' });
      }
      if (message.type !== 'roomcanvas/home' || spec.answer === null) {
        // eslint-disable-next-line @typescript-eslint/prefer-promise-reject-errors
        return Promise.reject({ code: 'unknown_command', message: 'Unknown command.' });
      }
      return Promise.resolve((reloadedAnswer ?? spec.answer) as T);
    },
    fetchWithAuth: (path: string, init?: RequestInit) => fetch(path, init),
    connection: {
      subscribeMessage: (
        callback: (event: LiveEvent) => void,
        message: { type: string } & Record<string, unknown>,
      ): Promise<() => Promise<void>> => {
        window.wsCalls.push(message);
        if (message.type !== 'roomcanvas/subscribe' || spec.answer === null) {
          // eslint-disable-next-line @typescript-eslint/prefer-promise-reject-errors
          return Promise.reject({ code: 'unknown_command', message: 'Unknown command.' });
        }
        const subscriber = (live: LiveValues): void => {
          callback({ values: live });
        };
        window.liveSubscribers.push(subscriber);
        enders.set(subscriber, () => {
          window.liveSubscribers = window.liveSubscribers.filter((s) => s !== subscriber);
          enders.delete(subscriber);
          callback({ ended: 'reloaded' });
        });
        // The first values follow the subscription at once, as the integration sends them.
        void Promise.resolve().then(() => {
          if (window.liveSubscribers.includes(subscriber)) subscriber(values);
        });
        return Promise.resolve(() => {
          window.liveSubscribers = window.liveSubscribers.filter((s) => s !== subscriber);
          enders.delete(subscriber);
          return Promise.resolve();
        });
      },
    },
  });
}
