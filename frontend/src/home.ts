/**
 * The home as the integration describes it (the `roomcanvas/home` websocket answer, with the
 * bundle's `bundle.json`). The values it shows come from the integration (live.ts). Pure
 * functions, no DOM.
 */
import type { Quantity } from './const.js';
import type { DistanceAtlasSpec } from './distance-atlas.js';
import type { BoundaryRule } from './live.js';
import { localizer, type LanguageSource } from './localize/localize.js';
import type * as Generated from './generated/bundle.js';
import type { HomeAssistant } from './types.js';

/** A point or direction in bundle axes (metres). */
export type Vec3 = Readonly<Generated.Vec3>;

/** The generated bundle types as the card holds them: read only, all the way down. */
type Reading<T> = T extends object ? { readonly [K in keyof T]: Reading<T[K]> } : T;

// The parts of `bundle.json` (format version 1) the card reads, picked from the types generated
// from the bundle's JSON Schema (src/generated/bundle.ts), so a change of the schema that the
// card's code does not follow fails to compile.
export type BundleLevel = Reading<Generated.BundleLevel>;
export type BundleRoom = Reading<
  Pick<Generated.BundleRoom, 'id' | 'name' | 'level' | 'outdoor' | 'polygon'>
>;
export type BundleOpening = Reading<Omit<Generated.BundleOpening, 'rooms'>>;
export type BundleSensor = Reading<Omit<Generated.BundleSensor, 'opening'>>;

export interface Bundle extends Reading<
  Pick<Generated.Bundle, 'format' | 'version' | 'name' | 'files'>
> {
  coordinates: Reading<Pick<Generated.BundleCoordinates, 'north'>>;
  /** WGS 84 degrees: where the sun is seen from. */
  location?: Reading<Generated.BundleLocation>;
  levels: readonly BundleLevel[];
  rooms: readonly BundleRoom[];
  openings: readonly BundleOpening[];
  sensors: readonly BundleSensor[];
  /** Checked where it is read (isReadableAtlas): a bundle may come from a newer preprocessor. */
  distance_volumes: unknown;
}

export interface SensorBinding {
  temperature?: string;
  humidity?: string;
  pressure?: string;
  contact?: string;
}

export interface RoomBinding {
  temperature?: string;
  humidity?: string;
  window?: string;
}

/** The answer to `{type: "roomcanvas/home", entry_id?}`. */
export interface HomeAnswer {
  entry_id: string;
  title: string;
  bundle: Bundle;
  /** URL of every bundle file, to be fetched with `hass.fetchWithAuth`. */
  files: Readonly<Record<string, string>>;
  sensors: Readonly<Record<string, SensorBinding | undefined>>;
  rooms: Readonly<Record<string, RoomBinding | undefined>>;
  outdoor: { temperature: string | null; humidity: string | null };
  idw_power: number;
  stale_after_s: number | null;
  /** How openings to outside enter the field (for history playback). */
  boundaries: BoundaryRule;
  /** The unit of each quantity in the integration's values. */
  units?: Readonly<Record<string, string>>;
}

/** One home a card can show: an entry of `{type: "roomcanvas/homes"}`'s answer. */
export interface HomeChoice {
  entry_id: string;
  title: string;
}

/** The homes of a `roomcanvas/homes` answer; throws a readable error when it holds none. */
export function checkHomesAnswer(answer: unknown): HomeChoice[] {
  const homes = (answer as { homes?: unknown } | null)?.homes;
  if (!Array.isArray(homes)) throw new Error('the integration sent no list of homes.');
  return homes.flatMap((home: unknown) => {
    const { entry_id, title } = (home ?? {}) as Partial<Record<string, unknown>>;
    if (typeof entry_id !== 'string' || entry_id === '') return [];
    return [{ entry_id, title: typeof title === 'string' && title !== '' ? title : entry_id }];
  });
}

/**
 * The home cannot be chosen without `entry`: several are set up. The card shows them and how to
 * choose one instead of a sentence.
 */
export class HomeChoiceError extends Error {
  constructor(
    readonly homes: readonly HomeChoice[],
    message: string,
  ) {
    super(message);
    this.name = 'HomeChoiceError';
  }
}

export const BUNDLE_FORMAT = 'roomcanvas-bundle';
export const BUNDLE_VERSION = 1;

/** Throws a readable error when the answer does not hold a bundle this card can draw. */
export function checkHomeAnswer(answer: unknown): HomeAnswer {
  const home = answer as Partial<HomeAnswer> | null;
  if (typeof home !== 'object' || home === null || typeof home.bundle !== 'object') {
    throw new Error('the integration sent no home bundle.');
  }
  const bundle = home.bundle as Partial<Bundle>;
  if (bundle.format !== BUNDLE_FORMAT || bundle.version !== BUNDLE_VERSION) {
    throw new Error(
      `the home bundle has format ${JSON.stringify(bundle.format)} version ` +
        `${JSON.stringify(bundle.version)}; this card reads ${BUNDLE_FORMAT} version ` +
        `${BUNDLE_VERSION}. Update the card or rebuild the bundle.`,
    );
  }
  for (const name of ['model.glb', 'structure.gltf']) {
    if (typeof home.files?.[name] !== 'string') throw new Error(`the home has no ${name}.`);
  }
  return home as HomeAnswer;
}

/** A websocket error as a sentence for the card's message line. */
export function describeWebSocketError(
  error: unknown,
  entry: string | undefined,
  language?: LanguageSource,
): string {
  const code = (error as { code?: unknown } | null)?.code;
  const message = (error as { message?: unknown } | null)?.message;
  const t = localizer(language);
  if (code === 'ambiguous_entry') return t('home_error.ambiguous_entry');
  // The integration answers `not_found` for an entry id no loaded home has.
  if (code === 'not_found' && entry !== undefined) return t('home_error.no_entry', { entry });
  if (code === 'no_entry') {
    return entry === undefined ? t('home_error.no_home') : t('home_error.no_entry', { entry });
  }
  if (code === 'unknown_command') return t('home_error.not_loaded');
  if (typeof message === 'string' && message !== '')
    return t('home_error.failed_because', { message });
  if (error instanceof Error) return t('home_error.failed_because', { message: error.message });
  return t('home_error.failed');
}

/** The unit values of a quantity are shown in: Home Assistant's temperature unit, or %. */
export function unitOf(quantity: Quantity, hass: Pick<HomeAssistant, 'config'>): string {
  if (quantity === 'humidity') return '%';
  return hass.config.unit_system.temperature === '°F' ? '°F' : '°C';
}

/**
 * A number in `language` with `minDigits` to `maxDigits` fraction digits; never "-0" or "-0.0":
 * a value that rounds to zero is written as zero.
 */
export function formatNumber(
  value: number,
  language: string,
  minDigits: number,
  maxDigits: number,
): string {
  const shown = Math.abs(value) < 0.5 * 10 ** -maxDigits ? 0 : value;
  return new Intl.NumberFormat(language, {
    minimumFractionDigits: minDigits,
    maximumFractionDigits: maxDigits,
  }).format(shown);
}

/** A value with the precision people read a room climate at, and its unit. */
export function formatValue(value: number | null, unit: string, language = 'en'): string {
  if (value === null) return '–';
  const digits = unit === '%' ? 0 : 1;
  const text = formatNumber(value, language, digits, digits);
  return unit === '%' ? `${text} %` : `${text} ${unit}`;
}

export const ATLAS_FORMAT = 'roomcanvas-distance-atlas';

/**
 * Whether the card reads this `distance_volumes` section (kept here, in the first chunk, so the
 * element can decide what to fetch without loading the scene's code).
 */
export function isReadableAtlas(spec: unknown): spec is DistanceAtlasSpec {
  const s = spec as Partial<DistanceAtlasSpec> | null;
  return (
    typeof s === 'object' &&
    s !== null &&
    s.format === ATLAS_FORMAT &&
    s.version === 1 &&
    (s.encoding === 'x-delta-u16' ||
      (s.encoding === 'lorenzo-mean-2bit' &&
        typeof s.mask?.image === 'string' &&
        typeof s.stream_width === 'number')) &&
    s.grid?.axis_order === 'zyx' &&
    s.tiles?.slice_axis === 'z'
  );
}
