/**
 * The colour scale's range: by default centred on comfort and as wide as the indoor values
 * reach from it (at least a minimum width), its ends rounded outwards to whole ticks; an end the
 * config sets is kept as it is. Pure functions, no DOM.
 *
 * The range is kept stable: an automatic end moves out at once when a value passes it (so no
 * value is clamped on that side), but moves in only when every value is at least half a tick
 * inside the next narrower end, so values wavering around a tick do not make the colours flicker.
 */
import { defaultRange, type ScaleSpec } from './colour-scale.js';
import type { Quantity, ScaleName } from './const.js';

/** Which ends of the range the config sets (`fixed`: both, `auto`: neither). */
export type RangeKind = 'auto' | 'fixed' | 'fixed_min' | 'fixed_max';

export interface ColourRange {
  min: number;
  max: number;
  /** The value at the middle of a diverging ramp, strictly between `min` and `max`. */
  comfort: number;
  kind: RangeKind;
}

/** The range options of the card's config (user unit; undefined: not set). */
export interface RangeOptions {
  min: number | undefined;
  max: number | undefined;
  comfort: number | undefined;
}

/**
 * How an automatic range is rounded and how narrow it may get, per quantity and unit: its ends
 * are multiples of `tick`, each at least `minHalfWidth` from comfort. Temperature: ±2 K, in
 * whole kelvins (°F: ±4 °F, about ±2.2 K, in steps of 2 °F); humidity: ±10 %RH in steps of 5 %
 * (a room's humidity wanders by a few per cent in an hour, so a narrower scale would flicker
 * between colours; 10 % is also about the step people notice as drier or damper).
 */
export function rangeGrid(
  quantity: Quantity,
  unit: string,
): { tick: number; minHalfWidth: number } {
  if (quantity === 'humidity') return { tick: 5, minHalfWidth: 10 };
  if (unit === '°F') return { tick: 2, minHalfWidth: 4 };
  return { tick: 1, minHalfWidth: 2 };
}

/** An automatic end moves in only when the values are this share of a tick inside the new end. */
const SHRINK_MARGIN = 0.5;

/** `value` rounded up (`up`) or down to a multiple of `step`, free of float noise. */
function toGrid(value: number, step: number, up: boolean): number {
  const q = value / step;
  // A value a hair off a multiple (21.000000001 from 20.1 + 0.9) counts as on it.
  const n = up ? Math.ceil(q - 1e-9) : Math.floor(q + 1e-9);
  return Number((n * step).toFixed(9));
}

/**
 * One automatic end: at the extreme value (at least `minHalfWidth` from comfort) rounded outwards
 * to the grid; against the end shown before (`previous`), further out at once, further in only
 * with the margin. `up`: the upper end.
 */
function autoEnd(
  comfort: number,
  extreme: number,
  grid: { tick: number; minHalfWidth: number },
  up: boolean,
  previous: number | undefined,
): number {
  const sign = up ? 1 : -1;
  const reach = Math.max(sign * (extreme - comfort), grid.minHalfWidth);
  const end = toGrid(comfort + sign * reach, grid.tick, up);
  if (previous === undefined || sign * (end - previous) >= 0) return end;
  // Inwards: no further than half a tick beyond the extreme value.
  const inward = toGrid(extreme + sign * SHRINK_MARGIN * grid.tick, grid.tick, up);
  const candidate = up ? Math.max(end, inward) : Math.min(end, inward);
  return sign * (candidate - previous) < 0 ? candidate : previous;
}

/**
 * The range for the indoor `values` (user unit; nulls and non-finite values are skipped): the
 * config's `min` and `max` where set; each other end from the values around comfort (the
 * config's, else the unit's default). With both ends automatic the range is symmetric around
 * comfort (as far out as the farther value, before rounding); with one end set, the other follows
 * the values on its own side. Without values the range is the one shown before (`previous`),
 * else the unit's default width around comfort. A set end on the wrong side of the other (a `min`
 * above every value and comfort) gets the other end the default width away; a comfort outside the
 * range moves to its middle.
 */
export function autoRange(
  values: Iterable<number | null>,
  quantity: Quantity,
  unit: string,
  options: RangeOptions,
  previous?: ColourRange,
): ColourRange {
  const defaults = defaultRange(quantity, unit);
  const width = defaults.max - defaults.min;
  const kind: RangeKind =
    options.min !== undefined
      ? options.max !== undefined
        ? 'fixed'
        : 'fixed_min'
      : options.max !== undefined
        ? 'fixed_max'
        : 'auto';
  let comfort = options.comfort ?? defaults.comfort;
  let low = Infinity;
  let high = -Infinity;
  for (const value of values) {
    if (value === null || !Number.isFinite(value)) continue;
    low = Math.min(low, value);
    high = Math.max(high, value);
  }
  // A range kept from before only counts for the same ends set.
  const kept = previous?.kind === kind ? previous : undefined;
  let min: number;
  let max: number;
  if (low > high) {
    // No values: what was shown, else the default width around comfort.
    min = options.min ?? kept?.min ?? comfort - (defaults.comfort - defaults.min);
    max = options.max ?? kept?.max ?? comfort + (defaults.max - defaults.comfort);
  } else {
    const grid = rangeGrid(quantity, unit);
    if (kind === 'auto') {
      // Symmetric: the farther value sets both sides.
      const reach = Math.max(comfort - low, high - comfort, 0);
      low = comfort - reach;
      high = comfort + reach;
    }
    min = options.min ?? autoEnd(comfort, low, grid, false, kept?.min);
    max = options.max ?? autoEnd(comfort, high, grid, true, kept?.max);
  }
  if (!(min < max)) {
    // One end was set, on the wrong side of the other.
    if (options.min !== undefined) max = min + width;
    else min = max - width;
  }
  if (!(comfort > min && comfort < max)) comfort = (min + max) / 2;
  return { min, max, comfort, kind };
}

/** The scale of a range with the config's ramp and classes. */
export function scaleSpecOf(
  config: { scale: ScaleName; steps: number; discrete: boolean },
  range: ColourRange,
): ScaleSpec {
  return {
    scale: config.scale,
    min: range.min,
    max: range.max,
    comfort: range.comfort,
    steps: config.steps,
    discrete: config.discrete,
  };
}
