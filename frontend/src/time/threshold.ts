/**
 * The threshold view's colours and texts: a share of time (0..1) from a neutral light grey to a
 * strong red (above) or blue (below). Pure.
 */
import type { Rgb } from '../colour-scale.js';
import { bucketAt, type SeriesPoints, type SeriesRoles } from './timeline.js';

/** Share 0: the model's calm wall colour (sRGB). */
export const SHARE_NONE: Rgb = [0.949, 0.945, 0.933];
/** Share 1 above the threshold (ColorBrewer Reds end) and below it (RdBu's blue end). */
export const SHARE_ABOVE: Rgb = [0.843, 0.188, 0.122];
export const SHARE_BELOW: Rgb = [0.129, 0.4, 0.675];

/** The colour of a share of time (clamped to 0..1). */
export function shareColour(share: number, below: boolean): Rgb {
  const f = Math.min(1, Math.max(0, share));
  const end = below ? SHARE_BELOW : SHARE_ABOVE;
  const mix = (a: number, b: number): number => a + (b - a) * f;
  return [mix(SHARE_NONE[0], end[0]), mix(SHARE_NONE[1], end[1]), mix(SHARE_NONE[2], end[2])];
}

/** A room label's value line in the threshold view: `35 % above 24.0 °C`. */
export function formatShare(
  share: number | null | undefined,
  threshold: string,
  below: boolean,
  language = 'en',
): string {
  if (share === null || share === undefined) return '–';
  const percent = new Intl.NumberFormat(language, { maximumFractionDigits: 0 }).format(share * 100);
  return `${percent} % ${below ? 'below' : 'above'} ${threshold}`;
}

/** The distance field of the outdoor value. */
const OUTSIDE = 'outside';

/** One time step of the range: its length (s) and each distance source's value (null: none). */
export interface SourceStep {
  length: number;
  sources: Record<string, number | null>;
  /** Each room's value at the step (null: none). */
  rooms: Record<string, number | null>;
  /** Per room with window sensors: the share of the step a window was open (null: unknown). */
  windows: Record<string, number | null>;
}

let memo:
  | { series: object; steps: readonly number[]; quantity: string; end: number; out: SourceStep[] }
  | undefined;

/**
 * The sources' bucket values at each step of the range (bundle sensor ids, and `outside` for the
 * outdoor value) and the rooms' values, each step lasting until the next one (the last until `end`). Remembered for
 * the last series it was asked for: the card asks on every update.
 */
export function sourceSteps(
  series: Readonly<Record<string, SeriesPoints | undefined>>,
  roles: SeriesRoles,
  quantity: string,
  steps: readonly number[],
  end: number,
): SourceStep[] {
  if (
    memo?.series === series &&
    memo.steps === steps &&
    memo.quantity === quantity &&
    memo.end === end
  ) {
    return memo.out;
  }
  const entities: [string, string][] = [];
  for (const [sensor, per] of Object.entries(roles.sensors)) {
    const entity = per?.[quantity];
    if (entity !== undefined) entities.push([sensor, entity]);
  }
  const outdoor = roles.outdoor[quantity];
  if (outdoor !== undefined) entities.push([OUTSIDE, outdoor]);
  const roomEntities: [string, string][] = [];
  const windowEntities: [string, string][] = [];
  for (const [room, per] of Object.entries(roles.rooms)) {
    const entity = per?.[quantity];
    if (entity !== undefined) roomEntities.push([room, entity]);
    if (per?.window !== undefined) windowEntities.push([room, per.window]);
  }
  const valueAtStep = (entity: string, start: number): number | null => {
    const points = series[entity];
    const index = points === undefined ? -1 : bucketAt(points, start);
    return index < 0 ? null : (points?.value[index] ?? null);
  };
  const out = steps.map((start, i) => {
    const sources: Record<string, number | null> = {};
    for (const [source, entity] of entities) sources[source] = valueAtStep(entity, start);
    const rooms: Record<string, number | null> = {};
    for (const [room, entity] of roomEntities) rooms[room] = valueAtStep(entity, start);
    const windows: Record<string, number | null> = {};
    for (const [room, entity] of windowEntities) windows[room] = valueAtStep(entity, start);
    const next = steps[i + 1] ?? Math.max(end, start);
    return { length: Math.max(0, next - start), sources, rooms, windows };
  });
  memo = { series, steps, quantity, end, out };
  return out;
}
