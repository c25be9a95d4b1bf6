/**
 * The card's configuration: its validation against the option table (`options.ts`), with the
 * defaults applied. Pure functions, no DOM, so they are unit-tested directly.
 */
import { autoRange } from '../colour-range.js';
import { CARD_TYPE, QUANTITIES } from '../const.js';
import { unitOf } from '../home.js';
import type { LanguageSource } from '../localize/localize.js';
import { failIn, isRecord, quote, type Fail } from './errors.js';
import {
  OPTIONS,
  type NumberOption,
  type OptionSpec,
  type ResolvedCardConfig,
  type ResolvedOptionValues,
  type RoomCanvasCardConfig,
} from './options.js';
import { validateInitialView, validateViews } from './views-config.js';

export type { ResolvedCardConfig, RoomCanvasCardConfig } from './options.js';

/** The `type` a dashboard uses for this card (custom cards are prefixed with `custom:`). */
export const CUSTOM_CARD_TYPE = `custom:${CARD_TYPE}`;

const KNOWN_KEYS: readonly string[] = ['type', ...Object.keys(OPTIONS), 'views', 'view'];

/**
 * Keys that Home Assistant's dashboards add to every card's configuration themselves (sizing in
 * sections dashboards, visibility conditions, layout of other views). They are not the card's
 * options but must not make it an error card.
 */
const DASHBOARD_KEYS: readonly string[] = [
  'grid_options',
  'layout_options',
  'view_layout',
  'visibility',
];

/** The time options, which the time bar's controller takes on their own. */
export type ResolvedTimeConfig = Pick<
  ResolvedCardConfig,
  'time_bar' | 'history_range' | 'speed' | 'threshold' | 'threshold_direction'
>;

function checkNumber(key: string, spec: NumberOption, value: unknown, fail: Fail): number {
  const got = JSON.stringify(value);
  const range = spec.range;
  const isNumber = typeof value === 'number' && Number.isFinite(value);
  const inRange = isNumber && (range === undefined || (value >= range[0] && value <= range[1]));
  if (spec.error !== undefined && !inRange) {
    fail(spec.error, { key, min: range?.[0] ?? '', max: range?.[1] ?? '', value: got });
  }
  if (!isNumber || (spec.integer === true && !Number.isInteger(value))) {
    fail(spec.integer === true ? 'config.whole_number' : 'config.number', { key, value: got });
  }
  if (!inRange && range !== undefined) {
    fail('config.between', { key, min: range[0], max: range[1], value: got });
  }
  return value;
}

/** The value of one option, checked against its row of the table; `undefined` when unset. */
function checkOption(key: string, spec: OptionSpec, value: unknown, fail: Fail): unknown {
  if (value === undefined) return 'default' in spec ? spec.default : undefined;
  switch (spec.kind) {
    case 'text':
    case 'entry':
      if (typeof value !== 'string' || value.trim() === '')
        fail('config.non_empty_string', { key });
      return value;
    case 'choice':
      if (!spec.values.some((choice) => choice === value)) {
        fail('config.one_of', { key, allowed: quote(spec.values), value: JSON.stringify(value) });
      }
      return value;
    case 'boolean':
      if (typeof value !== 'boolean') fail('config.boolean', { key, value: JSON.stringify(value) });
      return value;
    case 'number':
      return checkNumber(key, spec, value, fail);
  }
}

/** The checks between options: the scale's ends in order, comfort between them. */
function checkScale(options: ResolvedOptionValues, fail: Fail): void {
  const { min, max, comfort } = options;
  if (min !== undefined && max !== undefined && !(min < max)) {
    fail('config.min_below_max', { min, max });
  }
  if (
    comfort !== undefined &&
    ((min !== undefined && comfort <= min) || (max !== undefined && comfort >= max))
  ) {
    fail('config.comfort_between', { comfort });
  }
}

/**
 * Checks a configuration and applies the defaults. Throws an `Error` whose message names the bad
 * key and what it accepts, in the user's language (by default the page's); Home Assistant shows
 * that message in an error card.
 */
export function validateConfig(config: unknown, language?: LanguageSource): ResolvedCardConfig {
  const fail: Fail = failIn(language);
  if (!isRecord(config)) fail('config.not_mapping');
  const unknownKeys = Object.keys(config).filter(
    (key) => !KNOWN_KEYS.includes(key) && !DASHBOARD_KEYS.includes(key),
  );
  if (unknownKeys.length > 0) {
    fail(unknownKeys.length > 1 ? 'config.unknown_keys' : 'config.unknown_key', {
      keys: quote(unknownKeys),
      allowed: quote(KNOWN_KEYS),
    });
  }
  const type = config.type;
  if (typeof type !== 'string' || type === '') {
    fail('config.type_required', { type: CUSTOM_CARD_TYPE });
  }
  // Each value is checked against its own row, so it has the row's type.
  const options = Object.fromEntries(
    Object.entries(OPTIONS).map(([key, spec]) => [key, checkOption(key, spec, config[key], fail)]),
  ) as ResolvedOptionValues;
  checkScale(options, fail);
  const views = validateViews(config.views, language);
  const view = validateInitialView(config.view, views, language);
  return { type, ...options, views, view };
}

/** The time options of a configuration, checked, with their defaults. */
export function validateTimeConfig(config: Record<string, unknown>): ResolvedTimeConfig {
  const { time_bar, history_range, speed, threshold, threshold_direction } = validateConfig({
    type: CUSTOM_CARD_TYPE,
    ...config,
  });
  return { time_bar, history_range, speed, threshold, threshold_direction };
}

/**
 * The configuration the card picker adds: the type alone, which works (every option has its
 * default, and the only home is found), so the YAML holds no default the user did not choose.
 */
export function stubConfig(): RoomCanvasCardConfig {
  return { type: CUSTOM_CARD_TYPE };
}

/**
 * The default the option table cannot hold, for the editor to show: the scale's comfort value,
 * which depends on the quantity, the user's temperature unit and the ends set (a comfort outside
 * them moves to their middle), as the card resolves it (`autoRange`). The ends themselves have
 * no fixed default: unset, they follow the indoor values, so the editor leaves them empty
 * ("automatic"). A value of the wrong type counts as unset.
 */
export function scaleDefaults(
  config: Readonly<Record<string, unknown>>,
  temperatureUnit: string | undefined,
): { comfort: number } {
  const quantity = QUANTITIES.find((q) => q === config.quantity) ?? OPTIONS.quantity.default;
  const number = (key: string): number | undefined => {
    const value = config[key];
    return typeof value === 'number' && Number.isFinite(value) ? value : undefined;
  };
  const unit = unitOf(quantity, {
    config: { unit_system: { temperature: temperatureUnit ?? '' } },
  });
  const { comfort } = autoRange([], quantity, unit, {
    min: number('min'),
    max: number('max'),
    comfort: number('comfort'),
  });
  return { comfort };
}
