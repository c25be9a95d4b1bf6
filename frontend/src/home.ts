/**
 * The home as the integration describes it (the `roomcanvas/home` websocket answer and the parts
 * of the bundle the card reads), and the values the card shows, read from `hass.states`. Pure
 * functions, no DOM.
 */
import type { Quantity } from './const.js';
import type { DistanceAtlasSpec } from './distance-atlas.js';
import type { HassEntityState, HomeAssistant } from './types.js';

export type Vec3 = readonly [number, number, number];

export interface BundleLevel {
  id: string;
  name: string;
  elevation: number;
  height: number;
  slab_thickness: number;
}

export interface BundleRoom {
  id: string;
  name: string;
  level: string;
  outdoor: boolean;
  polygon: readonly (readonly [number, number])[];
}

export interface BundleOpening {
  id: string;
  type: string;
  level: string;
  center: Vec3;
  width: number;
  height: number;
  sill: number;
  normal: Vec3;
}

export interface BundleSensor {
  sensor: string;
  name: string;
  level: string;
  room?: string;
  outdoor: boolean;
  position: Vec3;
  quantities: readonly string[];
}

/** The part of `bundle.json` (format version 1) the card reads. */
export interface Bundle {
  format: string;
  version: number;
  name: string;
  coordinates: { north: Vec3 };
  /** WGS 84 degrees: where the sun is seen from. */
  location?: { latitude: number; longitude: number; elevation?: number };
  levels: readonly BundleLevel[];
  rooms: readonly BundleRoom[];
  openings: readonly BundleOpening[];
  sensors: readonly BundleSensor[];
  files: Readonly<Record<string, { size: number; sha256: string }>>;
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
export function describeWebSocketError(error: unknown, entry: string | undefined): string {
  const code = (error as { code?: unknown } | null)?.code;
  const message = (error as { message?: unknown } | null)?.message;
  if (code === 'ambiguous_entry') {
    return "there are several RoomCanvas homes; set 'entry' in the card's configuration to the one to show.";
  }
  if (code === 'no_entry') {
    return entry === undefined
      ? 'no RoomCanvas home is set up yet: add the RoomCanvas integration first.'
      : `there is no RoomCanvas home with entry id '${entry}'.`;
  }
  if (code === 'unknown_command') {
    return 'the RoomCanvas integration is not loaded (or too old for this card); restart Home Assistant after installing it.';
  }
  if (typeof message === 'string' && message !== '')
    return `the home could not be loaded (${message}).`;
  if (error instanceof Error) return `the home could not be loaded (${error.message}).`;
  return 'the home could not be loaded.';
}

/** The unit values of a quantity are shown in: Home Assistant's temperature unit, or %. */
export function unitOf(quantity: Quantity, hass: Pick<HomeAssistant, 'config'>): string {
  if (quantity === 'humidity') return '%';
  return hass.config.unit_system.temperature === '°F' ? '°F' : '°C';
}

/** The numeric state of an entity, or null when it is missing, unavailable or not a number. */
export function numericState(state: HassEntityState | undefined): number | null {
  if (state === undefined) return null;
  if (state.state === '' || state.state === 'unavailable' || state.state === 'unknown') return null;
  const value = Number(state.state);
  return Number.isFinite(value) ? value : null;
}

/** Each room's mean of the quantity (null: no value), keyed by room id, for every bundle room. */
export function roomValues(
  home: HomeAnswer,
  states: HomeAssistant['states'],
  quantity: Quantity,
): Record<string, number | null> {
  const values: Record<string, number | null> = {};
  for (const room of home.bundle.rooms) {
    const entity = home.rooms[room.id]?.[quantity];
    values[room.id] = entity === undefined ? null : numericState(states[entity]);
  }
  return values;
}

export interface SensorReading {
  value: number | null;
  /** No value, or the last update is older than `stale_after_s`. */
  unusable: boolean;
}

/** Each bundle sensor's reading of the quantity at time `nowMs`. */
export function sensorReadings(
  home: HomeAnswer,
  states: HomeAssistant['states'],
  quantity: Quantity,
  nowMs: number,
): Record<string, SensorReading> {
  const readings: Record<string, SensorReading> = {};
  for (const sensor of home.bundle.sensors) {
    const entity = home.sensors[sensor.sensor]?.[quantity];
    const state = entity === undefined ? undefined : states[entity];
    const value = numericState(state);
    let stale = false;
    if (state !== undefined && home.stale_after_s !== null) {
      const updated = Date.parse(state.last_updated);
      stale = Number.isFinite(updated) && nowMs - updated > home.stale_after_s * 1000;
    }
    readings[sensor.sensor] = { value, unusable: value === null || stale };
  }
  return readings;
}

/** A value with the precision people read a room climate at, and its unit. */
export function formatValue(value: number | null, unit: string, language = 'en'): string {
  if (value === null) return '–';
  const digits = unit === '%' ? 0 : 1;
  const text = new Intl.NumberFormat(language, {
    minimumFractionDigits: digits,
    maximumFractionDigits: digits,
  }).format(value);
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
    s.encoding === 'x-delta-u16' &&
    s.grid?.axis_order === 'zyx' &&
    s.tiles?.slice_axis === 'z'
  );
}
