/**
 * The card's configuration: its type and its validation. Pure functions, no DOM, so they are
 * unit-tested directly.
 */
import {
  CARD_TYPE,
  DEFAULT_MODE,
  DEFAULT_QUANTITY,
  MODES,
  QUANTITIES,
  type Mode,
  type Quantity,
} from './const.js';

/** The configuration as the user writes it in the dashboard YAML. */
export interface RoomCanvasCardConfig {
  type: string;
  /** Config entry id of the RoomCanvas integration entry whose home this card shows. */
  entry?: string;
  title?: string;
  mode?: Mode;
  quantity?: Quantity;
}

/** The configuration with defaults applied: what the card works with. */
export interface ResolvedCardConfig {
  type: string;
  entry: string | undefined;
  title: string | undefined;
  mode: Mode;
  quantity: Quantity;
}

const KNOWN_KEYS: readonly string[] = ['type', 'entry', 'title', 'mode', 'quantity'];

/** The `type` a dashboard uses for this card (custom cards are prefixed with `custom:`). */
export const CUSTOM_CARD_TYPE = `custom:${CARD_TYPE}`;

function isRecord(value: unknown): value is Record<string, unknown> {
  return typeof value === 'object' && value !== null && !Array.isArray(value);
}

function optionalNonEmptyString(config: Record<string, unknown>, key: string): string | undefined {
  const value = config[key];
  if (value === undefined) return undefined;
  if (typeof value !== 'string' || value.trim() === '') {
    throw new Error(`RoomCanvas card: '${key}' must be a non-empty string.`);
  }
  return value;
}

function optionalChoice<T extends string>(
  config: Record<string, unknown>,
  key: string,
  allowed: readonly T[],
  fallback: T,
): T {
  const value = config[key];
  if (value === undefined) return fallback;
  const match = allowed.find((choice) => choice === value);
  if (match === undefined) {
    throw new Error(
      `RoomCanvas card: '${key}' must be one of ${allowed.map((a) => `'${a}'`).join(', ')}` +
        ` (got ${JSON.stringify(value)}).`,
    );
  }
  return match;
}

/**
 * Checks a configuration and applies the defaults. Throws an `Error` whose message names the bad
 * key and what it accepts; Home Assistant shows that message in an error card.
 */
export function validateConfig(config: unknown): ResolvedCardConfig {
  if (!isRecord(config)) {
    throw new Error('RoomCanvas card: the configuration must be a mapping of keys to values.');
  }
  const unknownKeys = Object.keys(config).filter((key) => !KNOWN_KEYS.includes(key));
  if (unknownKeys.length > 0) {
    throw new Error(
      `RoomCanvas card: unknown key${unknownKeys.length > 1 ? 's' : ''} ` +
        `${unknownKeys.map((k) => `'${k}'`).join(', ')}; allowed keys are ` +
        `${KNOWN_KEYS.map((k) => `'${k}'`).join(', ')}.`,
    );
  }
  const type = config.type;
  if (typeof type !== 'string' || type === '') {
    throw new Error(`RoomCanvas card: 'type' is required (use '${CUSTOM_CARD_TYPE}').`);
  }
  return {
    type,
    entry: optionalNonEmptyString(config, 'entry'),
    title: optionalNonEmptyString(config, 'title'),
    mode: optionalChoice(config, 'mode', MODES, DEFAULT_MODE),
    quantity: optionalChoice(config, 'quantity', QUANTITIES, DEFAULT_QUANTITY),
  };
}

/** A configuration that works as soon as the card is added from the card picker. */
export function stubConfig(): RoomCanvasCardConfig {
  return { type: CUSTOM_CARD_TYPE, mode: DEFAULT_MODE, quantity: DEFAULT_QUANTITY };
}
