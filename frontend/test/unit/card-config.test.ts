import { describe, expect, it } from 'vitest';

import { MODES, QUANTITIES } from '../../src/const.js';
import { stubConfig, validateConfig } from '../../src/config/card-config.js';

const TYPE = 'custom:roomcanvas-card';

describe('validateConfig', () => {
  it('applies the defaults to a minimal config', () => {
    expect(validateConfig({ type: TYPE })).toEqual({
      type: TYPE,
      entry: undefined,
      title: undefined,
      mode: 'rooms',
      quantity: 'temperature',
      scale: 'diverging',
      min: undefined,
      max: undefined,
      comfort: undefined,
      steps: 9,
      discrete: false,
      wall_height: 1.4,
      ceiling: 'hidden',
      labels: true,
      sensors: true,
      transfer: 'extremes',
      opacity: 0.8,
      slice_height: 1.1,
      time_bar: true,
      history_range: '24h',
      speed: 2,
      threshold: undefined,
      threshold_direction: 'above',
      views: [],
      view: undefined,
    });
  });

  it('keeps every valid key as given', () => {
    const config = {
      type: TYPE,
      entry: '01JABCDEF',
      title: 'Flat',
      mode: 'surfaces',
      quantity: 'humidity',
      scale: 'colorblind',
      min: 30,
      max: 70,
      comfort: 45,
      steps: 6,
      discrete: true,
      wall_height: 1.2,
      ceiling: 'faded',
      labels: false,
      sensors: false,
      transfer: 'threshold',
      opacity: 0.5,
      slice_height: 0.8,
      time_bar: false,
      history_range: '30d',
      speed: 8,
      threshold: 24.5,
      threshold_direction: 'below',
      views: [
        { name: 'Kitchen', position: [2, 14, 3], target: [2.5, 9.5, -1] },
        { name: 'From the garden', position: [-6, 12, 8], target: [4, 9, -4] },
      ],
      view: 'Kitchen',
    };
    expect(validateConfig(config)).toEqual(config);
  });

  it('rejects bad volume and slice options with the accepted values', () => {
    expect(() => validateConfig({ type: TYPE, transfer: 'glow' })).toThrow(
      "RoomCanvas card: 'transfer' must be one of 'extremes', 'fog', 'threshold' (got \"glow\").",
    );
    expect(() => validateConfig({ type: TYPE, opacity: 1.5 })).toThrow(
      "RoomCanvas card: 'opacity' must be between 0.02 and 0.95 (got 1.5).",
    );
    expect(() => validateConfig({ type: TYPE, slice_height: 0 })).toThrow(
      "RoomCanvas card: 'slice_height' must be between 0.05 and 3 (got 0).",
    );
    expect(() => validateConfig({ type: TYPE, threshold: 'hot' })).toThrow(
      'RoomCanvas card: \'threshold\' must be a number (got "hot").',
    );
  });

  it.each(MODES)('accepts mode %s', (mode) => {
    expect(validateConfig({ type: TYPE, mode }).mode).toBe(mode);
  });

  it.each(QUANTITIES)('accepts quantity %s', (quantity) => {
    expect(validateConfig({ type: TYPE, quantity }).quantity).toBe(quantity);
  });

  it('rejects a mode outside the allowed values, naming the key and the values', () => {
    expect(() => validateConfig({ type: TYPE, mode: 'heatmap' })).toThrow(
      "RoomCanvas card: 'mode' must be one of 'rooms', 'surfaces', 'volume', 'slice', 'plain'" +
        ' (got "heatmap").',
    );
  });

  it('rejects a quantity outside the allowed values, naming the key and the values', () => {
    expect(() => validateConfig({ type: TYPE, quantity: 'co2' })).toThrow(
      "'quantity' must be one of 'temperature', 'humidity'",
    );
  });

  it('rejects unknown keys and lists the allowed ones', () => {
    expect(() => validateConfig({ type: TYPE, entity: 'sensor.x', colour: 'red' })).toThrow(
      "unknown keys 'entity', 'colour'; allowed keys are 'type', 'title', 'entry', 'mode', 'quantity', 'scale',",
    );
  });

  it('accepts the keys dashboards add to every card', () => {
    const config = validateConfig({
      type: TYPE,
      grid_options: { columns: 12, rows: 8 },
      visibility: [{ condition: 'screen', media_query: '(min-width: 0px)' }],
      view_layout: { position: 'main' },
      layout_options: { grid_columns: 4 },
    });
    expect(config.mode).toBe('rooms');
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

  it.each([
    [{ wall_height: 0.1 }, "'wall_height' must be between 0.3 and 6 (got 0.1)."],
    [{ wall_height: '1.4' }, "'wall_height' must be a number"],
    [{ steps: 2.5 }, "'steps' must be a whole number"],
    [{ steps: 40 }, "'steps' must be between 2 and 20"],
    [{ min: 25, max: 18 }, "'min' (25) must be below 'max' (18)."],
    [{ min: 18, max: 25, comfort: 30 }, "'comfort' (30) must lie between 'min' and 'max'."],
    [{ discrete: 'yes' }, "'discrete' must be true or false"],
    [{ ceiling: 'glass' }, "'ceiling' must be one of 'hidden', 'faded', 'shown'"],
    [{ scale: 'rainbow' }, "'scale' must be one of 'diverging', 'sequential', 'colorblind'"],
    [{ time_bar: 'on' }, '\'time_bar\' must be true or false (got "on").'],
    [
      { history_range: '2w' },
      "'history_range' must be one of '24h', '7d', '30d', '365d' (got \"2w\").",
    ],
    [{ speed: 0 }, "'speed' must be a number of steps per second between 0.1 and 60 (got 0)."],
    [{ speed: '2x' }, "'speed' must be a number of steps per second"],
    [{ threshold: '24' }, '\'threshold\' must be a number (got "24").'],
    [{ threshold_direction: 'over' }, "'threshold_direction' must be one of 'above', 'below'"],
  ])('rejects %j', (extra, message) => {
    expect(() => validateConfig({ type: TYPE, ...extra })).toThrow(message);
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
  it('is the type alone, a valid config without any default written out', () => {
    const stub = stubConfig();
    expect(stub).toEqual({ type: TYPE });
    expect(() => validateConfig(stub)).not.toThrow();
  });
});
