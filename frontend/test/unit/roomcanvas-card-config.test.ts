import { describe, expect, it } from 'vitest';

import { MODES, QUANTITIES } from '../../src/const.js';
import { stubConfig, validateConfig } from '../../src/roomcanvas-card-config.js';

const TYPE = 'custom:roomcanvas-card';

describe('validateConfig', () => {
  it('applies the defaults to a minimal config', () => {
    expect(validateConfig({ type: TYPE })).toEqual({
      type: TYPE,
      entry: undefined,
      title: undefined,
      mode: 'rooms',
      quantity: 'temperature',
    });
  });

  it('keeps every valid key as given', () => {
    const config = {
      type: TYPE,
      entry: '01JABCDEF',
      title: 'Flat',
      mode: 'surfaces',
      quantity: 'humidity',
    };
    expect(validateConfig(config)).toEqual(config);
  });

  it.each(MODES)('accepts mode %s', (mode) => {
    expect(validateConfig({ type: TYPE, mode }).mode).toBe(mode);
  });

  it.each(QUANTITIES)('accepts quantity %s', (quantity) => {
    expect(validateConfig({ type: TYPE, quantity }).quantity).toBe(quantity);
  });

  it('rejects a mode outside the allowed values, naming the key and the values', () => {
    expect(() => validateConfig({ type: TYPE, mode: 'heatmap' })).toThrow(
      "RoomCanvas card: 'mode' must be one of 'rooms', 'surfaces', 'plain' (got \"heatmap\").",
    );
  });

  it('rejects a quantity outside the allowed values, naming the key and the values', () => {
    expect(() => validateConfig({ type: TYPE, quantity: 'co2' })).toThrow(
      "'quantity' must be one of 'temperature', 'humidity'",
    );
  });

  it('rejects unknown keys and lists the allowed ones', () => {
    expect(() => validateConfig({ type: TYPE, entity: 'sensor.x', colour: 'red' })).toThrow(
      "unknown keys 'entity', 'colour'; allowed keys are 'type', 'entry', 'title', 'mode', 'quantity'.",
    );
  });

  it.each([
    ['entry', ''],
    ['entry', 42],
    ['title', '   '],
    ['title', ['a']],
  ])('rejects %s = %j as not a non-empty string', (key, value) => {
    expect(() => validateConfig({ type: TYPE, [key]: value })).toThrow(
      `'${key}' must be a non-empty string.`,
    );
  });

  it('requires a type', () => {
    expect(() => validateConfig({ mode: 'rooms' })).toThrow("'type' is required");
  });

  it.each([null, undefined, 'rooms', 3, ['type']])(
    'rejects a config that is not a mapping: %j',
    (config) => {
      expect(() => validateConfig(config)).toThrow('must be a mapping');
    },
  );

  it('throws plain Error objects (Home Assistant shows their message)', () => {
    expect(() => validateConfig({ type: TYPE, mode: 1 })).toThrow(Error);
  });
});

describe('stubConfig', () => {
  it('is a valid config for the custom card type', () => {
    const stub = stubConfig();
    expect(stub.type).toBe(TYPE);
    expect(() => validateConfig(stub)).not.toThrow();
  });
});
