/**
 * The `views` and `view` options: a list of camera views `{name, position, target}` with unique,
 * non-empty names and a target apart from the position, and the name of the view to start in.
 * YAML only (the editor keeps them as they are); the store of saved views is `camera-views.ts`.
 */
import type { Vec3 } from '../home.js';
import type { LanguageSource } from '../localize/localize.js';
import { failIn, isRecord, quote, type Fail } from './errors.js';

/** A camera pose in bundle coordinates (metres, Y up; see docs/coordinates.md). */
export interface CameraView {
  name: string;
  position: Vec3;
  target: Vec3;
}

/** At most this many views in the config and in a browser's store. */
export const MAX_VIEWS = 20;

const VIEW_KEYS = ['name', 'position', 'target'];

function point(value: unknown, where: string, fail: Fail): Vec3 {
  if (
    !Array.isArray(value) ||
    value.length !== 3 ||
    !value.every((v) => typeof v === 'number' && Number.isFinite(v))
  ) {
    fail('config.views.point', { where, value: JSON.stringify(value) });
  }
  return [value[0] as number, value[1] as number, value[2] as number];
}

function checkView(entry: unknown, where: string, names: Set<string>, fail: Fail): CameraView {
  if (!isRecord(entry)) fail('config.views.not_mapping', { where, value: JSON.stringify(entry) });
  const unknownKeys = Object.keys(entry).filter((key) => !VIEW_KEYS.includes(key));
  if (unknownKeys.length > 0) {
    fail(unknownKeys.length > 1 ? 'config.views.unknown_keys' : 'config.views.unknown_key', {
      where,
      keys: quote(unknownKeys),
      allowed: quote(VIEW_KEYS),
    });
  }
  const name = entry.name;
  if (typeof name !== 'string' || name.trim() === '') {
    fail('config.non_empty_string', { key: `${where}.name` });
  }
  if (names.has(name)) fail('config.views.repeated_name', { where, name });
  names.add(name);
  const position = point(entry.position, `${where}.position`, fail);
  const target = point(entry.target, `${where}.target`, fail);
  if (
    Math.hypot(position[0] - target[0], position[1] - target[1], position[2] - target[2]) < 0.01
  ) {
    fail('config.views.same_point', { where });
  }
  return { name, position, target };
}

/** Checks the `views` option; returns the views (an empty list when unset). */
export function validateViews(value: unknown, language?: LanguageSource): CameraView[] {
  const fail: Fail = failIn(language);
  if (value === undefined) return [];
  if (!Array.isArray(value)) fail('config.views.not_list', { value: JSON.stringify(value) });
  if (value.length > MAX_VIEWS) {
    fail('config.views.too_many', { max: MAX_VIEWS, count: value.length });
  }
  const names = new Set<string>();
  return value.map((entry: unknown, index) => checkView(entry, `views[${index}]`, names, fail));
}

/** Checks the `view` option: the name of one of `views`. */
export function validateInitialView(
  value: unknown,
  views: readonly CameraView[],
  language?: LanguageSource,
): string | undefined {
  const fail: Fail = failIn(language);
  if (value === undefined) return undefined;
  const got = JSON.stringify(value);
  if (typeof value !== 'string' || value.trim() === '')
    fail('config.view.not_name', { value: got });
  if (!views.some((view) => view.name === value)) {
    if (views.length === 0) fail('config.view.no_views', { value: got });
    fail('config.view.unknown', { names: quote(views.map((view) => view.name)), value: got });
  }
  return value;
}
