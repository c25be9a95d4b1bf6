/**
 * How the configuration's checks fail: an `Error` whose message, in the user's language, names
 * the bad option; Home Assistant shows it in an error card.
 */
import {
  localize,
  type LanguageSource,
  type Placeholders,
  type TranslationKey,
} from '../localize/localize.js';

/** Throws the message of `key` with `values` filled in. */
export type Fail = (key: TranslationKey, values?: Placeholders) => never;

export function failIn(language: LanguageSource): Fail {
  return (key, values) => {
    throw new Error(
      localize(language, 'config.error', { message: localize(language, key, values) }),
    );
  };
}

/** `'a', 'b', 'c'`: the values a message lists. */
export const quote = (values: readonly string[]): string => values.map((v) => `'${v}'`).join(', ');

export function isRecord(value: unknown): value is Record<string, unknown> {
  return typeof value === 'object' && value !== null && !Array.isArray(value);
}
