import { readdirSync, readFileSync } from 'node:fs';

import { describe, expect, it } from 'vitest';

import {
  LANGUAGES,
  languageOf,
  loadTranslations,
  localize,
  translate,
  type Strings,
} from '../../src/localize/localize.js';
import { validateConfig } from '../../src/config/card-config.js';
import type { HomeAssistant } from '../../src/types.js';

const DIR = new URL('../../src/localize/translations/', import.meta.url);
const read = (language: string): Strings =>
  JSON.parse(readFileSync(new URL(`${language}.json`, DIR), 'utf8')) as Strings;

/** Every text of a language by its dotted key. */
function flatten(strings: Strings, prefix = ''): Map<string, string> {
  const texts = new Map<string, string>();
  for (const [key, value] of Object.entries(strings)) {
    if (typeof value === 'string') texts.set(`${prefix}${key}`, value);
    else for (const entry of flatten(value, `${prefix}${key}.`)) texts.set(...entry);
  }
  return texts;
}

const placeholders = (text: string): string[] => (text.match(/\{\w+\}/g) ?? []).sort();

const EN = flatten(read('en'));
const OTHERS = LANGUAGES.filter((language) => language !== 'en');

describe('the translations', () => {
  it('are one file per language the card speaks', () => {
    const files = readdirSync(DIR).filter((name) => name.endsWith('.json'));
    expect(files.map((name) => name.slice(0, -5)).sort()).toEqual([...LANGUAGES].sort());
    expect(LANGUAGES).toContain('de');
  });

  it.each(OTHERS)('%s has every English key and no other, with the same placeholders', (lang) => {
    const texts = flatten(read(lang));
    expect([...texts.keys()].sort()).toEqual([...EN.keys()].sort());
    for (const [key, text] of texts) {
      expect(placeholders(text), key).toEqual(placeholders(EN.get(key) ?? ''));
      expect(text.trim(), key).not.toBe('');
    }
  });
});

describe('localize', () => {
  it('answers in English, filling in the placeholders', () => {
    expect(localize('en', 'config.between', { key: 'speed', min: 1, max: 2, value: 3 })).toBe(
      "'speed' must be between 1 and 2 (got 3).",
    );
    expect(localize('en', 'config.error')).toBe('RoomCanvas card: {message}');
  });

  it('falls back to English for a language it does not speak', async () => {
    await loadTranslations('fr');
    expect(localize('fr', 'option.title')).toBe('Title');
    expect(localize({ language: 'fr' }, 'option.title')).toBe('Title');
  });

  it('falls back to English for a key the language lacks', () => {
    expect(translate({ option: {} }, 'option.title')).toBe('Title');
    expect(translate({ option: { title: 'Titel' } }, 'option.title')).toBe('Titel');
  });

  it("answers in hass's language once it is loaded, and in its regional variants", async () => {
    // The card hands over its `hass` as it is.
    const hass = { language: 'en', locale: { language: 'de-CH' } } as HomeAssistant;
    expect(languageOf(hass)).toBe('de');
    expect(languageOf('DE')).toBe('de');
    expect(languageOf('en-GB')).toBe('en');
    expect(languageOf(undefined)).toBe('en');
    await loadTranslations(hass);
    expect(localize(hass, 'option.wall_height')).toBe('Wandhöhe');
    expect(localize('de', 'choice.mode.rooms')).toBe('Raummittel');
  });

  it('gives the configuration errors in the language asked for', async () => {
    await loadTranslations('de');
    expect(() => validateConfig({ type: 'custom:roomcanvas-card', wall_height: 9 }, 'de')).toThrow(
      "RoomCanvas-Karte: 'wall_height' muss zwischen 0.3 und 6 liegen (erhalten: 9).",
    );
    expect(() => validateConfig({ type: 'custom:roomcanvas-card', wall_height: 9 })).toThrow(
      "RoomCanvas card: 'wall_height' must be between 0.3 and 6 (got 9).",
    );
  });
});
