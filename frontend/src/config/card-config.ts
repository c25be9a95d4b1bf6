/**
 * The card's configuration: its type and its validation. Pure functions, no DOM, so they are
 * unit-tested directly.
 */
import {
  CARD_TYPE,
  CEILINGS,
  DEFAULT_CEILING,
  DEFAULT_MODE,
  DEFAULT_QUANTITY,
  DEFAULT_SCALE,
  DEFAULT_STEPS,
  DEFAULT_WALL_HEIGHT_M,
  MODES,
  QUANTITIES,
  SCALES,
  STEPS_RANGE,
  WALL_HEIGHT_RANGE_M,
  type CeilingMode,
  type Mode,
  type Quantity,
  type ScaleName,
} from '../const.js';
import {
  DEFAULT_OPACITY,
  DEFAULT_SLICE_HEIGHT_M,
  DEFAULT_TRANSFER,
  OPACITY_RANGE,
  SLICE_HEIGHT_RANGE_M,
  TRANSFERS,
  type TransferName,
} from '../transfer-function.js';
import {
  TIME_KEYS,
  validateTimeConfig,
  type ResolvedTimeConfig,
  type TimeConfig,
} from '../time/time-config.js';
import { validateInitialView, validateViews, type CameraView } from '../camera-views.js';

/** The configuration as the user writes it in the dashboard YAML. */
export interface RoomCanvasCardConfig extends TimeConfig {
  type: string;
  /** Config entry id of the RoomCanvas integration entry whose home this card shows. */
  entry?: string;
  title?: string;
  mode?: Mode;
  quantity?: Quantity;
  /** Colour scale. */
  scale?: ScaleName;
  /** Lower and upper end of the colour scale, in the user's unit (°C/°F or %). */
  min?: number;
  max?: number;
  /** The value drawn white by the diverging scales, in the user's unit. */
  comfort?: number;
  /** Number of classes when `discrete`, and of legend ticks otherwise. */
  steps?: number;
  discrete?: boolean;
  /** Height above each floor at which walls are cut open, in metres. */
  wall_height?: number;
  ceiling?: CeilingMode;
  /** Room names and values in the scene. */
  labels?: boolean;
  /** Small spheres where the sensors are. */
  sensors?: boolean;
  /** Volume view: which values make the air opaque. */
  transfer?: TransferName;
  /** Volume view: opacity of one metre of air at the transfer function's full strength. */
  opacity?: number;
  /** Slice view: height of the slice above each floor, in metres. */
  slice_height?: number;
  /** Camera views offered as buttons, in bundle coordinates; `view` names the initial one. */
  views?: CameraView[];
  view?: string;
}

/** The configuration with defaults applied: what the card works with. */
export interface ResolvedCardConfig extends ResolvedTimeConfig {
  type: string;
  entry: string | undefined;
  title: string | undefined;
  mode: Mode;
  quantity: Quantity;
  scale: ScaleName;
  /** Unset range ends and comfort value take defaults that depend on the unit (see colour-scale). */
  min: number | undefined;
  max: number | undefined;
  comfort: number | undefined;
  steps: number;
  discrete: boolean;
  wall_height: number;
  ceiling: CeilingMode;
  labels: boolean;
  sensors: boolean;
  transfer: TransferName;
  opacity: number;
  slice_height: number;
  views: CameraView[];
  view: string | undefined;
}

const KNOWN_KEYS: readonly string[] = [
  'type',
  'entry',
  'title',
  'mode',
  'quantity',
  'scale',
  'min',
  'max',
  'comfort',
  'steps',
  'discrete',
  'wall_height',
  'ceiling',
  'labels',
  'sensors',
  'transfer',
  'opacity',
  'slice_height',
  ...TIME_KEYS,
  'views',
  'view',
];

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

function optionalNumber(
  config: Record<string, unknown>,
  key: string,
  range?: readonly [number, number],
  integer = false,
): number | undefined {
  const value = config[key];
  if (value === undefined) return undefined;
  if (
    typeof value !== 'number' ||
    !Number.isFinite(value) ||
    (integer && !Number.isInteger(value))
  ) {
    throw new Error(
      `RoomCanvas card: '${key}' must be ${integer ? 'a whole number' : 'a number'}` +
        ` (got ${JSON.stringify(value)}).`,
    );
  }
  if (range !== undefined && (value < range[0] || value > range[1])) {
    throw new Error(
      `RoomCanvas card: '${key}' must be between ${range[0]} and ${range[1]} (got ${value}).`,
    );
  }
  return value;
}

function optionalBoolean(config: Record<string, unknown>, key: string, fallback: boolean): boolean {
  const value = config[key];
  if (value === undefined) return fallback;
  if (typeof value !== 'boolean') {
    throw new Error(
      `RoomCanvas card: '${key}' must be true or false (got ${JSON.stringify(value)}).`,
    );
  }
  return value;
}

/**
 * Checks a configuration and applies the defaults. Throws an `Error` whose message names the bad
 * key and what it accepts; Home Assistant shows that message in an error card.
 */
export function validateConfig(config: unknown): ResolvedCardConfig {
  if (!isRecord(config)) {
    throw new Error('RoomCanvas card: the configuration must be a mapping of keys to values.');
  }
  const unknownKeys = Object.keys(config).filter(
    (key) => !KNOWN_KEYS.includes(key) && !DASHBOARD_KEYS.includes(key),
  );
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
  const min = optionalNumber(config, 'min');
  const max = optionalNumber(config, 'max');
  const comfort = optionalNumber(config, 'comfort');
  if (min !== undefined && max !== undefined && !(min < max)) {
    throw new Error(`RoomCanvas card: 'min' (${min}) must be below 'max' (${max}).`);
  }
  if (
    comfort !== undefined &&
    ((min !== undefined && comfort <= min) || (max !== undefined && comfort >= max))
  ) {
    throw new Error(`RoomCanvas card: 'comfort' (${comfort}) must lie between 'min' and 'max'.`);
  }
  const views = validateViews(config.views);
  const view = validateInitialView(config.view, views);
  return {
    type,
    entry: optionalNonEmptyString(config, 'entry'),
    title: optionalNonEmptyString(config, 'title'),
    mode: optionalChoice(config, 'mode', MODES, DEFAULT_MODE),
    quantity: optionalChoice(config, 'quantity', QUANTITIES, DEFAULT_QUANTITY),
    scale: optionalChoice(config, 'scale', SCALES, DEFAULT_SCALE),
    min,
    max,
    comfort,
    steps: optionalNumber(config, 'steps', STEPS_RANGE, true) ?? DEFAULT_STEPS,
    discrete: optionalBoolean(config, 'discrete', false),
    wall_height:
      optionalNumber(config, 'wall_height', WALL_HEIGHT_RANGE_M) ?? DEFAULT_WALL_HEIGHT_M,
    ceiling: optionalChoice(config, 'ceiling', CEILINGS, DEFAULT_CEILING),
    labels: optionalBoolean(config, 'labels', true),
    sensors: optionalBoolean(config, 'sensors', true),
    transfer: optionalChoice(config, 'transfer', TRANSFERS, DEFAULT_TRANSFER),
    opacity: optionalNumber(config, 'opacity', OPACITY_RANGE) ?? DEFAULT_OPACITY,
    slice_height:
      optionalNumber(config, 'slice_height', SLICE_HEIGHT_RANGE_M) ?? DEFAULT_SLICE_HEIGHT_M,
    ...validateTimeConfig(config),
    views,
    view,
  };
}

/** A configuration that works as soon as the card is added from the card picker. */
export function stubConfig(): RoomCanvasCardConfig {
  return { type: CUSTOM_CARD_TYPE, mode: DEFAULT_MODE, quantity: DEFAULT_QUANTITY };
}
