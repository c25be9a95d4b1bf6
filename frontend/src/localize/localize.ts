/**
 * The card's strings in the user's language: `localize(hass, 'option.mode')`.
 *
 * English (`translations/en.json`) is part of the first chunk and stands in for a language the
 * card does not have and for a key a language lacks. Every other language is a lazy chunk of its
 * own, loaded by `loadTranslations` (the page's language starts loading when this module runs);
 * until it is there, `localize` answers in English.
 *
 * To add a language: copy `en.json` to `<language>.json`, translate the values (keep the keys and
 * the `{placeholders}`), and add it to `LOADERS` below.
 */
import en from './translations/en.json';

/** The strings of one language: nested groups of texts. */
export interface Strings {
  readonly [key: string]: string | Strings;
}

type Leaves<T, P extends string = ''> = {
  [K in keyof T & string]: T[K] extends string ? `${P}${K}` : Leaves<T[K], `${P}${K}.`>;
}[keyof T & string];

/** A key of the strings: the path to a text in `en.json`, e.g. `option.wall_height`. */
export type TranslationKey = Leaves<typeof en>;

/** Values for a text's `{placeholders}`. */
export type Placeholders = Readonly<Record<string, string | number>>;

/** The texts of one language, as render helpers take them: `LocalizeController.t`. */
export type Translate = (key: TranslationKey, values?: Placeholders) => string;

/**
 * What tells the language: Home Assistant's `hass` (its locale's language, or its language), a
 * language tag such as `de` or `de-CH`, or nothing for the page's language.
 */
export type LanguageSource =
  | string
  | { readonly language?: string; readonly locale?: { readonly language: string } }
  | undefined;

/** The languages besides English, each loaded as a chunk of its own when first needed. */
const LOADERS: Readonly<Record<string, () => Promise<{ default: Strings }>>> = {
  de: () => import('./translations/de.json'),
};

export const FALLBACK_LANGUAGE = 'en';
/** Every language the card speaks. */
export const LANGUAGES: readonly string[] = [FALLBACK_LANGUAGE, ...Object.keys(LOADERS)];

const loaded = new Map<string, Strings>([[FALLBACK_LANGUAGE, en]]);
const loading = new Map<string, Promise<void>>();

/** The language of the page: Home Assistant sets the `lang` of its document to the user's. */
function pageLanguage(): string {
  return typeof document === 'undefined' ? '' : document.documentElement.lang;
}

/** The language of `source` the card speaks: the tag itself, else its primary part, else English. */
export function languageOf(source: LanguageSource): string {
  const tag =
    source === undefined
      ? pageLanguage()
      : typeof source === 'string'
        ? source
        : (source.locale?.language ?? source.language ?? '');
  const lower = tag.toLowerCase();
  const primary = lower.split('-')[0] ?? lower;
  return [lower, primary].find((language) => LANGUAGES.includes(language)) ?? FALLBACK_LANGUAGE;
}

function lookup(strings: Strings | undefined, key: string): string | undefined {
  let node: string | Strings | undefined = strings;
  for (const part of key.split('.')) {
    if (node === undefined || typeof node === 'string') return undefined;
    node = node[part];
  }
  return typeof node === 'string' ? node : undefined;
}

/** Fills `{name}` placeholders; a placeholder without a value stays as it is. */
function fill(text: string, values: Placeholders | undefined): string {
  if (values === undefined) return text;
  return text.replace(/\{(\w+)\}/g, (placeholder, name: string) => {
    const value = values[name];
    return value === undefined ? placeholder : String(value);
  });
}

/** The text of `key` in `strings`, or in English where `strings` lack it, with `values` filled in. */
export function translate(
  strings: Strings | undefined,
  key: TranslationKey,
  values?: Placeholders,
): string {
  return fill(lookup(strings, key) ?? lookup(en, key) ?? key, values);
}

/** The text of `key` in the language of `source` (English until that language is loaded). */
export function localize(
  source: LanguageSource,
  key: TranslationKey,
  values?: Placeholders,
): string {
  return translate(loaded.get(languageOf(source)), key, values);
}

/** `localize` bound to `source`: the texts of that language as a `Translate`. */
export function localizer(source: LanguageSource): Translate {
  return (key, values) => localize(source, key, values);
}

/** Whether `localize` answers in the language of `source` already. */
export function isLoaded(source: LanguageSource): boolean {
  return loaded.has(languageOf(source));
}

/**
 * Loads the strings of the language of `source`; resolves when `localize` answers in it (at once
 * for English or a language already loaded). A failed load leaves English and is tried again on
 * the next call.
 */
export function loadTranslations(source: LanguageSource): Promise<void> {
  const language = languageOf(source);
  const loader = LOADERS[language];
  if (loader === undefined || loaded.has(language)) return Promise.resolve();
  let promise = loading.get(language);
  if (promise === undefined) {
    promise = loader().then(
      (module) => {
        loaded.set(language, module.default);
      },
      () => {
        // Stays English; the next call tries again.
        loading.delete(language);
      },
    );
    loading.set(language, promise);
  }
  return promise;
}

void loadTranslations(undefined);
