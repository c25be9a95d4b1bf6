import { readFileSync } from 'node:fs';

import { describe, expect, it } from 'vitest';

import {
  checkHomeAnswer,
  describeWebSocketError,
  formatValue,
  numericState,
  roomValues,
  sensorReadings,
  unitOf,
  type Bundle,
  type HomeAnswer,
} from '../../src/home.js';
import type { HassEntityState } from '../../src/types.js';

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
};

function state(
  entity_id: string,
  value: string,
  updated = '2026-01-01T12:00:00Z',
): HassEntityState {
  return { entity_id, state: value, attributes: {}, last_changed: updated, last_updated: updated };
}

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
    expect(describeWebSocketError({ code: 'other', message: 'Boom' }, undefined)).toBe(
      'the home could not be loaded (Boom).',
    );
  });
});

describe('values from hass', () => {
  it('reads numbers and treats unavailable, unknown and text as no value', () => {
    expect(numericState(state('a', '21.5'))).toBe(21.5);
    expect(numericState(state('a', 'unavailable'))).toBeNull();
    expect(numericState(state('a', 'unknown'))).toBeNull();
    expect(numericState(state('a', 'warm'))).toBeNull();
    expect(numericState(undefined)).toBeNull();
  });

  it('gives every bundle room a value or null', () => {
    const values = roomValues(
      home,
      { 'sensor.living_mean': state('sensor.living_mean', '22.25') },
      'temperature',
    );
    expect(values.living).toBe(22.25);
    expect(values.hall).toBeNull();
    expect(values.kitchen).toBeNull();
    expect(Object.keys(values).sort()).toEqual(bundle.rooms.map((r) => r.id).sort());
  });

  it('marks sensors without a value or older than stale_after_s as unusable', () => {
    const now = Date.parse('2026-01-01T12:20:00Z');
    const readings = sensorReadings(
      home,
      {
        'sensor.hall_t': state('sensor.hall_t', '20', '2026-01-01T12:15:00Z'),
        'sensor.living_t': state('sensor.living_t', '21', '2026-01-01T12:00:00Z'),
      },
      'temperature',
      now,
    );
    expect(readings.hall).toEqual({ value: 20, unusable: false });
    expect(readings.living).toEqual({ value: 21, unusable: true });
    expect(readings.kitchen).toEqual({ value: null, unusable: true });
  });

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
  });
});
