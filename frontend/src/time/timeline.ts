/**
 * The history the time bar plays: ranges, aggregation intervals, the series of a home and the
 * value of each entity at a moment. Pure functions and plain data, no DOM and no Home Assistant.
 *
 * Times are epoch seconds (UTC) as the `roomcanvas/series` answer gives them, except where a name
 * ends in `Ms`.
 */

/** Ranges the bar offers, each ending now. */
export const RANGE_PRESETS = ['24h', '7d', '30d', '365d'] as const;
export type RangePreset = (typeof RANGE_PRESETS)[number];
export const DEFAULT_RANGE: RangePreset = '24h';

export const PRESET_SECONDS: Readonly<Record<RangePreset, number>> = {
  '24h': 86_400,
  '7d': 7 * 86_400,
  '30d': 30 * 86_400,
  '365d': 365 * 86_400,
};

/** Aggregation intervals of `roomcanvas/series`. */
export const RESOLUTIONS = ['5minute', 'hour', 'day', 'week', 'month'] as const;
export type Resolution = (typeof RESOLUTIONS)[number];

/** How each bucket's value is made from the slots in it. */
export const AGGREGATES = ['mean', 'min', 'max'] as const;
export type Aggregate = (typeof AGGREGATES)[number];

/** Nominal length of one step of a resolution (s); the calendar ones vary around it. */
export const STEP_SECONDS: Readonly<Record<Resolution, number>> = {
  '5minute': 300,
  hour: 3600,
  day: 86_400,
  week: 7 * 86_400,
  month: 30.44 * 86_400,
};

/** A range of time: `[start, end)`, epoch seconds. */
export interface TimeRange {
  start: number;
  end: number;
}

/**
 * The interval a range is shown at by default: hours up to about a month (at most 840 steps,
 * well within the answer's limits for a home of 50 entities), days up to about a year, then
 * weeks and months.
 */
export function defaultResolution(range: TimeRange): Resolution {
  const span = range.end - range.start;
  if (span <= 35 * 86_400) return 'hour';
  if (span <= 400 * 86_400) return 'day';
  if (span <= 5 * 366 * 86_400) return 'week';
  return 'month';
}

/** The preset range ending at `nowS`, its end rounded up to the next full hour. */
export function presetRange(preset: RangePreset, nowS: number): TimeRange {
  const end = Math.ceil(nowS / 3600) * 3600;
  return { start: end - PRESET_SECONDS[preset], end };
}

/** One entity's buckets: parallel lists, sorted by start, as `roomcanvas/series` answers them. */
export interface SeriesPoints {
  start: readonly number[];
  end: readonly number[];
  value: readonly number[];
}

/** Entities of a home by role, per quantity (the `entities` part of the answer). */
export interface SeriesRoles {
  sensors: Readonly<Record<string, Readonly<Record<string, string>> | undefined>>;
  rooms: Readonly<Record<string, Readonly<Record<string, string>> | undefined>>;
  outdoor: Readonly<Record<string, string | undefined>>;
}

/** The answer of `roomcanvas/series`. */
export interface SeriesAnswer {
  series: Readonly<Record<string, SeriesPoints | undefined>>;
  entities: SeriesRoles;
  /** Per room: the share of its volume above (or below) the threshold over the range. */
  shares?: Readonly<Record<string, number | null | undefined>>;
}

/** Index of the bucket holding `t`, or -1. */
export function bucketAt(points: SeriesPoints, t: number): number {
  let lo = 0;
  let hi = points.start.length - 1;
  while (lo <= hi) {
    const mid = (lo + hi) >> 1;
    const start = points.start[mid] ?? 0;
    if (t < start) hi = mid - 1;
    else if (t >= (points.end[mid] ?? 0)) lo = mid + 1;
    else return mid;
  }
  return -1;
}

/**
 * The value of a series at `t`: each bucket's value stands at its middle; between the middles of
 * two adjacent buckets (one ends where the next starts) the value is interpolated linearly; in a
 * bucket whose neighbour on that side is missing, the bucket's own value holds. Outside every
 * bucket (a gap, or beyond the series) there is no value: null.
 */
export function valueAt(points: SeriesPoints | undefined, t: number): number | null {
  if (points === undefined) return null;
  const i = bucketAt(points, t);
  if (i < 0) return null;
  const start = points.start[i] ?? 0;
  const end = points.end[i] ?? 0;
  const value = points.value[i] ?? 0;
  const middle = (start + end) / 2;
  const j = t < middle ? i - 1 : i + 1;
  const adjacent = t < middle ? points.end[j] === start : points.start[j] === end;
  if (j < 0 || j >= points.start.length || !adjacent) return value;
  const otherStart = points.start[j] ?? 0;
  const otherEnd = points.end[j] ?? 0;
  const otherMiddle = (otherStart + otherEnd) / 2;
  const other = points.value[j] ?? value;
  const f = (t - middle) / (otherMiddle - middle);
  return value + (other - value) * f;
}

/** The bucket starts of all series, each once, sorted: the steps the slider moves along. */
export function stepsOf(series: Readonly<Record<string, SeriesPoints | undefined>>): number[] {
  const starts = new Set<number>();
  for (const points of Object.values(series)) {
    if (points === undefined) continue;
    for (const s of points.start) starts.add(s);
  }
  return [...starts].sort((a, b) => a - b);
}

/** The step at or before `t` (the first step when `t` precedes them all); undefined: no steps. */
export function stepAtOrBefore(steps: readonly number[], t: number): number | undefined {
  let lo = 0;
  let hi = steps.length - 1;
  let found: number | undefined = steps[0];
  while (lo <= hi) {
    const mid = (lo + hi) >> 1;
    const s = steps[mid] ?? 0;
    if (s <= t) {
      found = s;
      lo = mid + 1;
    } else hi = mid - 1;
  }
  return found;
}

/** Merges the series of several answers (chunks of one range) into sorted series. */
export function mergeSeries(
  answers: readonly SeriesAnswer[],
): Record<string, SeriesPoints | undefined> {
  const byEntity = new Map<string, [number, number, number][]>();
  for (const answer of answers) {
    for (const [entity, points] of Object.entries(answer.series)) {
      if (points === undefined) continue;
      const list = byEntity.get(entity) ?? [];
      points.start.forEach((s, i) => list.push([s, points.end[i] ?? s, points.value[i] ?? 0]));
      byEntity.set(entity, list);
    }
  }
  const merged: Record<string, SeriesPoints> = {};
  for (const [entity, list] of byEntity) {
    list.sort((a, b) => a[0] - b[0]);
    const unique = list.filter((p, i) => i === 0 || p[0] !== list[i - 1]?.[0]);
    merged[entity] = {
      start: unique.map((p) => p[0]),
      end: unique.map((p) => p[1]),
      value: unique.map((p) => p[2]),
    };
  }
  return merged;
}

/** What the scene needs at one moment of the history, for one quantity. */
export interface HistoryValues {
  /** Room means by room id (null: no value at that time). */
  rooms: Record<string, number | null>;
  /** Per room with window sensors: the share of the time a window was open (null: unknown). */
  windows: Record<string, number | null>;
  /** Bound sensors by bundle sensor id (null: no value at that time). */
  sensors: Record<string, number | null>;
  outdoor: number | null;
}

/** Each role's value at `t`. */
export function historyValuesAt(
  series: Readonly<Record<string, SeriesPoints | undefined>>,
  roles: SeriesRoles,
  quantity: string,
  t: number,
): HistoryValues {
  const rooms: Record<string, number | null> = {};
  const windows: Record<string, number | null> = {};
  for (const [room, per] of Object.entries(roles.rooms)) {
    const entity = per?.[quantity];
    rooms[room] = entity === undefined ? null : valueAt(series[entity], t);
    const window = per?.window;
    if (window !== undefined) windows[room] = valueAt(series[window], t);
  }
  const sensors: Record<string, number | null> = {};
  for (const [sensor, per] of Object.entries(roles.sensors)) {
    const entity = per?.[quantity];
    sensors[sensor] = entity === undefined ? null : valueAt(series[entity], t);
  }
  const outdoorEntity = roles.outdoor[quantity];
  const outdoor = outdoorEntity === undefined ? null : valueAt(series[outdoorEntity], t);
  return { rooms, windows, sensors, outdoor };
}

/**
 * Chunks a range is fetched in. Hours and five minutes come in chunks of a fixed length aligned
 * to the epoch (a week of hours, a day of five minutes), so the statistics slots never straddle
 * two chunks and a chunk's cache key does not change as "now" moves; calendar intervals (days,
 * weeks, months) come in one request, their buckets being few.
 */
export function chunksOf(range: TimeRange, resolution: Resolution): TimeRange[] {
  const length = resolution === 'hour' ? 7 * 86_400 : resolution === '5minute' ? 86_400 : Infinity;
  if (!Number.isFinite(length)) return [{ ...range }];
  const chunks: TimeRange[] = [];
  for (let s = Math.floor(range.start / length) * length; s < range.end; s += length) {
    chunks.push({ start: Math.max(range.start, s), end: Math.min(range.end, s + length) });
  }
  return chunks;
}

/** Index of the chunk holding `t` (clamped to the first and last). */
export function chunkIndexAt(chunks: readonly TimeRange[], t: number): number {
  const i = chunks.findIndex((c) => t >= c.start && t < c.end);
  if (i >= 0) return i;
  return t < (chunks[0]?.start ?? 0) ? 0 : chunks.length - 1;
}
