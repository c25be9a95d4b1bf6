/**
 * Camera views: the views a user saves in the card (kept per browser in localStorage, per
 * RoomCanvas entry), and the YAML to copy a saved view into the card's `views` option (validated
 * in `config/views-config.ts`). Pure functions and a small store over a `Storage`.
 */
import { MAX_VIEWS, validateViews, type CameraView } from './config/views-config.js';
import type { Vec3 } from './home.js';

export { MAX_VIEWS, type CameraView };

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
