import { readFileSync } from 'node:fs';

import { describe, expect, it } from 'vitest';

import { requestHome, requestHomes } from '../../src/home-loader.js';
import {
  HomeChoiceError,
  checkHomeAnswer,
  checkHomesAnswer,
  describeWebSocketError,
  formatValue,
  unitOf,
  type Bundle,
  type HomeAnswer,
} from '../../src/home.js';

const bundle = JSON.parse(
  readFileSync(
    new URL('../../../custom_components/roomcanvas/example/bundle.json', import.meta.url),
    'utf8',
  ),
) as Bundle;

const home: HomeAnswer = {
  entry_id: 'e1',
  title: 'Flat',
  bundle,
  files: { 'model.glb': '/m.glb', 'structure.gltf': '/s.gltf' },
  sensors: { hall: { temperature: 'sensor.hall_t' }, living: { temperature: 'sensor.living_t' } },
  rooms: {
    living: { temperature: 'sensor.living_mean' },
    hall: { temperature: 'sensor.hall_mean' },
  },
  outdoor: { temperature: null, humidity: null },
  idw_power: 2,
  stale_after_s: 600,
  boundaries: { rule: 'boundary', closed_gain: 0.02, other_room_gain: 0.5, r_si: 0.13, rooms: {} },
};

describe('the home answer', () => {
  it('accepts the example bundle and refuses other versions', () => {
    expect(checkHomeAnswer(home)).toBe(home);
    expect(() => checkHomeAnswer({ ...home, bundle: { ...bundle, version: 2 } })).toThrow(
      'version 2; this card reads roomcanvas-bundle version 1',
    );
    expect(() => checkHomeAnswer({ ...home, files: {} })).toThrow('the home has no model.glb.');
    expect(() => checkHomeAnswer(null)).toThrow('no home bundle');
  });

  it('explains websocket errors', () => {
    expect(describeWebSocketError({ code: 'ambiguous_entry', message: 'x' }, undefined)).toContain(
      "set 'entry'",
    );
    expect(describeWebSocketError({ code: 'no_entry', message: 'x' }, undefined)).toContain(
      'add the RoomCanvas integration',
    );
    expect(describeWebSocketError({ code: 'no_entry', message: 'x' }, 'abc')).toContain("'abc'");
    // What the integration answers for an entry id no loaded home has.
    expect(describeWebSocketError({ code: 'not_found', message: 'No loaded' }, 'abc')).toBe(
      "there is no RoomCanvas home with entry id 'abc'.",
    );
    expect(describeWebSocketError({ code: 'other', message: 'Boom' }, undefined)).toBe(
      'the home could not be loaded (Boom).',
    );
  });
});

describe('units and formats', () => {
  it('uses the unit system for temperature and % for humidity', () => {
    const config = (t: string) => ({ config: { unit_system: { temperature: t } } });
    expect(unitOf('temperature', config('°C'))).toBe('°C');
    expect(unitOf('temperature', config('°F'))).toBe('°F');
    expect(unitOf('humidity', config('°F'))).toBe('%');
  });

  it('formats values with one decimal (temperature) or none (humidity)', () => {
    expect(formatValue(21.04, '°C')).toBe('21.0 °C');
    expect(formatValue(70.26, '°F')).toBe('70.3 °F');
    expect(formatValue(45.6, '%')).toBe('46 %');
    expect(formatValue(null, '°C')).toBe('–');
    // Never a negative zero, whatever rounds to it.
    expect(formatValue(-0.04, '°C')).toBe('0.0 °C');
    expect(formatValue(-0, '°C')).toBe('0.0 °C');
    expect(formatValue(-0.4, '%')).toBe('0 %');
    expect(formatValue(-0.05, '°C')).toBe('-0.1 °C');
  });
});

describe('the list of homes', () => {
  const homes = [
    { entry_id: 'e1', title: 'Flat' },
    { entry_id: 'e2', title: 'Cabin' },
  ];

  it('reads the roomcanvas/homes answer, skipping what is not a home', () => {
    expect(checkHomesAnswer({ homes })).toEqual(homes);
    expect(
      checkHomesAnswer({ homes: [{ entry_id: 'e3', title: '' }, { title: 'x' }, null] }),
    ).toEqual([{ entry_id: 'e3', title: 'e3' }]);
    expect(() => checkHomesAnswer({})).toThrow('no list of homes');
    expect(() => checkHomesAnswer(null)).toThrow('no list of homes');
  });

  /** A `hass` whose `roomcanvas/home` without an entry is ambiguous, and what it was asked. */
  function ambiguousHass(list: () => Promise<unknown>): {
    hass: Parameters<typeof requestHome>[0];
    asked: string[];
  } {
    const asked: string[] = [];
    const hass = {
      callWS: (message: { type: string }) => {
        asked.push(message.type);
        if (message.type === 'roomcanvas/homes') return list();
        // Home Assistant rejects with a plain `{code, message}` object, not an Error.
        // eslint-disable-next-line @typescript-eslint/prefer-promise-reject-errors
        return Promise.reject({ code: 'ambiguous_entry', message: 'Several' });
      },
    } as unknown as Parameters<typeof requestHome>[0];
    return { hass, asked };
  }

  it('names the homes when the card has no entry and there are several', async () => {
    const { hass, asked } = ambiguousHass(() => Promise.resolve({ homes }));
    const failure: unknown = await requestHome(hass, undefined).catch((error: unknown) => error);
    expect(failure).toBeInstanceOf(HomeChoiceError);
    expect((failure as HomeChoiceError).homes).toEqual(homes);
    expect(asked).toEqual(['roomcanvas/home', 'roomcanvas/homes']);
    expect(await requestHomes(hass)).toEqual(homes);
  });

  it('falls back to the sentence when the homes cannot be listed', async () => {
    // eslint-disable-next-line @typescript-eslint/prefer-promise-reject-errors
    const { hass } = ambiguousHass(() => Promise.reject({ code: 'unknown_command' }));
    const failure: unknown = await requestHome(hass, undefined).catch((error: unknown) => error);
    expect(failure).not.toBeInstanceOf(HomeChoiceError);
    expect((failure as Error).message).toContain("set 'entry'");
  });
});
