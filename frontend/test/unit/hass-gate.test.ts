import { describe, expect, it } from 'vitest';

import { hassChangeMatters, valuesShownIn, type HassSeen } from '../../src/card/hass-gate.js';
import type { LiveConnection } from '../../src/live.js';

const CONNECTION: LiveConnection = {
  subscribeMessage: () => Promise.resolve(() => Promise.resolve()),
};

/** Home Assistant replaces `themes` when a theme changes, and keeps it otherwise. */
const THEMES = { darkMode: false };

function hass(overrides: Partial<HassSeen> = {}): HassSeen & { states: Record<string, string> } {
  return {
    states: { 'sensor.a': '21.5' },
    connection: CONNECTION,
    language: 'en',
    locale: { language: 'en', time_format: '24', time_zone: 'server' },
    themes: THEMES,
    config: { unit_system: { temperature: '°C' }, time_zone: 'Europe/Berlin' },
    user: { id: 'owner' },
    ...overrides,
  };
}

describe('hassChangeMatters', () => {
  it('lets the first hass through, and a hass taken away', () => {
    expect(hassChangeMatters(undefined, hass())).toBe(true);
    expect(hassChangeMatters(hass(), undefined)).toBe(true);
    const same = hass();
    expect(hassChangeMatters(same, same)).toBe(false);
  });

  it('ignores a new hass that only brings new states', () => {
    const before = hass();
    const after = { ...before, states: { 'sensor.a': '22.0' } };
    expect(hassChangeMatters(before, after)).toBe(false);
    // Equal parts in new objects (Home Assistant rebuilds some of them) are no change either.
    expect(
      hassChangeMatters(before, {
        ...after,
        locale: { ...before.locale, language: 'en' },
        config: { unit_system: { temperature: '°C' }, time_zone: 'Europe/Berlin' },
        user: { id: 'owner' },
      }),
    ).toBe(false);
  });

  it.each<[string, Partial<HassSeen>]>([
    ['language', { language: 'de' }],
    ['locale', { locale: { language: 'en', time_format: '12', time_zone: 'server' } }],
    ['unit system', { config: { unit_system: { temperature: '°F' }, time_zone: 'Europe/Berlin' } }],
    [
      'time zone',
      { config: { unit_system: { temperature: '°C' }, time_zone: 'America/New_York' } },
    ],
    ['theme', { themes: { darkMode: false } }],
    ['user', { user: { id: 'guest' } }],
    ['connection', { connection: { ...CONNECTION } }],
  ])('updates when the %s changed', (_, change) => {
    expect(hassChangeMatters(hass(), hass(change))).toBe(true);
  });
});

describe('valuesShownIn', () => {
  it('names the language and the temperature unit', () => {
    expect(valuesShownIn(hass())).toBe('en °C');
    expect(valuesShownIn(hass({ language: 'de' }))).not.toBe(valuesShownIn(hass()));
    expect(valuesShownIn(undefined)).toBe('');
  });
});
