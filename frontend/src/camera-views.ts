/**
 * Stored camera views: the `views` and `view` config options (validated here), the views a user
 * saves in the card (kept per browser in localStorage, per RoomCanvas entry), and the YAML to
 * copy a saved view into the card's config. Pure functions and a small store over a `Storage`.
 */
import type { Vec3 } from './home.js';

/** A camera pose in bundle coordinates (metres, Y up; see docs/coordinates.md). */
export interface CameraView {
  name: string;
  position: Vec3;
  target: Vec3;
}

/** At most this many views in the config and in a browser's store. */
export const MAX_VIEWS = 20;
const VIEW_KEYS = ['name', 'position', 'target'];
const PREFIX = 'RoomCanvas card:';

function isRecord(value: unknown): value is Record<string, unknown> {
  return typeof value === 'object' && value !== null && !Array.isArray(value);
}

function point(value: unknown, where: string): Vec3 {
  if (
    !Array.isArray(value) ||
    value.length !== 3 ||
    !value.every((v) => typeof v === 'number' && Number.isFinite(v))
  ) {
    throw new Error(
      `${PREFIX} '${where}' must be a list of three numbers [x, y, z] in metres` +
        ` (got ${JSON.stringify(value)}).`,
    );
  }
  return [value[0] as number, value[1] as number, value[2] as number];
}

/**
 * Checks the `views` option: a list of `{name, position, target}` with unique, non-empty names
 * and a target apart from the position. Returns the views (an empty list when unset).
 */
export function validateViews(value: unknown): CameraView[] {
  if (value === undefined) return [];
  if (!Array.isArray(value)) {
    throw new Error(
      `${PREFIX} 'views' must be a list of views, each with 'name', 'position' and 'target'` +
        ` (got ${JSON.stringify(value)}).`,
    );
  }
  if (value.length > MAX_VIEWS) {
    throw new Error(`${PREFIX} 'views' may hold at most ${MAX_VIEWS} views (got ${value.length}).`);
  }
  const names = new Set<string>();
  return value.map((entry: unknown, index) => {
    const where = `views[${index}]`;
    if (!isRecord(entry)) {
      throw new Error(
        `${PREFIX} '${where}' must be a mapping with 'name', 'position' and 'target'` +
          ` (got ${JSON.stringify(entry)}).`,
      );
    }
    const unknownKeys = Object.keys(entry).filter((key) => !VIEW_KEYS.includes(key));
    if (unknownKeys.length > 0) {
      throw new Error(
        `${PREFIX} '${where}' has unknown key${unknownKeys.length > 1 ? 's' : ''} ` +
          `${unknownKeys.map((k) => `'${k}'`).join(', ')}; allowed keys are 'name', 'position', 'target'.`,
      );
    }
    const name = entry.name;
    if (typeof name !== 'string' || name.trim() === '') {
      throw new Error(`${PREFIX} '${where}.name' must be a non-empty string.`);
    }
    if (names.has(name)) {
      throw new Error(`${PREFIX} '${where}.name' repeats the view name '${name}'.`);
    }
    names.add(name);
    const position = point(entry.position, `${where}.position`);
    const target = point(entry.target, `${where}.target`);
    if (
      Math.hypot(position[0] - target[0], position[1] - target[1], position[2] - target[2]) < 0.01
    ) {
      throw new Error(`${PREFIX} '${where}': 'position' and 'target' must not be the same point.`);
    }
    return { name, position, target };
  });
}

/** Checks the `view` option: the name of one of `views`. */
export function validateInitialView(
  value: unknown,
  views: readonly CameraView[],
): string | undefined {
  if (value === undefined) return undefined;
  if (typeof value !== 'string' || value.trim() === '') {
    throw new Error(
      `${PREFIX} 'view' must be the name of one of 'views' (got ${JSON.stringify(value)}).`,
    );
  }
  if (!views.some((view) => view.name === value)) {
    const names = views.map((view) => `'${view.name}'`).join(', ');
    throw new Error(
      `${PREFIX} 'view' must be the name of one of 'views'` +
        (views.length === 0 ? ', but there are no views' : ` (${names})`) +
        ` (got ${JSON.stringify(value)}).`,
    );
  }
  return value;
}

/** Rounds coordinates to millimetres, enough for a view and short in YAML. */
export function roundPoint(p: Vec3): Vec3 {
  return [roundMm(p[0]), roundMm(p[1]), roundMm(p[2])];
}

function roundMm(value: number): number {
  const rounded = Math.round(value * 1000) / 1000;
  return Object.is(rounded, -0) ? 0 : rounded;
}

/** A YAML string scalar: plain when that reads back the same, else double-quoted (JSON). */
function yamlString(text: string): string {
  const plain =
    /^[A-Za-z0-9][A-Za-z0-9 _.()/-]*$/.test(text) &&
    !/^(true|false|null|yes|no|on|off|~)$/i.test(text) &&
    !/^[-+.\d]/.test(text) &&
    !text.endsWith(' ');
  return plain ? text : JSON.stringify(text);
}

/** The YAML of one view as an item of the card's `views:` list. */
export function viewYaml(view: CameraView): string {
  const list = (p: Vec3): string => `[${roundPoint(p).join(', ')}]`;
  return (
    `- name: ${yamlString(view.name)}\n` +
    `  position: ${list(view.position)}\n` +
    `  target: ${list(view.target)}\n`
  );
}

/** The first of "View 1", "View 2", … not among `taken`. */
export function nextViewName(taken: readonly string[]): string {
  for (let n = 1; ; n += 1) {
    const name = `View ${n}`;
    if (!taken.includes(name)) return name;
  }
}

/** The localStorage key of an entry's saved views. */
export function storageKey(entryId: string): string {
  return `roomcanvas-card.views.${entryId}`;
}

/**
 * The views a user saved in this browser for one RoomCanvas entry. Reads and writes through on
 * every call (another card of the same home may have changed them); broken or foreign data in
 * the store reads as no views. Storage errors (quota, private mode) are swallowed: saving a view
 * is a convenience.
 */
export class ViewStore {
  constructor(
    private readonly storage: Pick<Storage, 'getItem' | 'setItem' | 'removeItem'> | undefined,
    private readonly entryId: string,
  ) {}

  list(): CameraView[] {
    let text: string | null;
    try {
      text = this.storage?.getItem(storageKey(this.entryId)) ?? null;
    } catch {
      return [];
    }
    if (text === null) return [];
    try {
      return validateViews(JSON.parse(text));
    } catch {
      return [];
    }
  }

  /** Saves a view under a fresh name (unique among `taken` and the stored ones); returns it. */
  save(position: Vec3, target: Vec3, taken: readonly string[] = []): CameraView | undefined {
    const views = this.list();
    if (views.length >= MAX_VIEWS) return undefined;
    const view: CameraView = {
      name: nextViewName([...taken, ...views.map((v) => v.name)]),
      position: roundPoint(position),
      target: roundPoint(target),
    };
    return this.write([...views, view]) ? view : undefined;
  }

  remove(name: string): void {
    const views = this.list();
    const rest = views.filter((view) => view.name !== name);
    if (rest.length !== views.length) this.write(rest);
  }

  private write(views: readonly CameraView[]): boolean {
    try {
      if (views.length === 0) this.storage?.removeItem(storageKey(this.entryId));
      else this.storage?.setItem(storageKey(this.entryId), JSON.stringify(views));
      return this.storage !== undefined;
    } catch {
      return false;
    }
  }
}
