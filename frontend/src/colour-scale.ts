/**
 * Colour scales: from a value (in the user's unit) to an sRGB colour, and the legend that
 * explains them. Pure functions, no DOM and no three.js, shared by the element and the scene.
 */
import type { Quantity, ScaleName } from './const.js';

/** An sRGB colour with channels in 0..1. */
export type Rgb = readonly [number, number, number];

function hex(value: string): Rgb {
  const n = Number.parseInt(value.slice(1), 16);
  return [((n >> 16) & 255) / 255, ((n >> 8) & 255) / 255, (n & 255) / 255];
}

/**
 * Colour ramps from the low end (t = 0) to the high end (t = 1), as evenly spaced sRGB stops.
 * `diverging`: ColorBrewer RdBu (blue, white, red; perceptually even lightness steps).
 * `sequential`: viridis. `colorblind`: ColorBrewer PuOr (purple, white, orange), which stays
 * distinct for the common colour-vision deficiencies.
 */
export const RAMPS: Readonly<Record<ScaleName, readonly Rgb[]>> = {
  diverging: [
    '#2166ac',
    '#4393c3',
    '#92c5de',
    '#d1e5f0',
    '#f7f7f7',
    '#fddbc7',
    '#f4a582',
    '#d6604d',
    '#b2182b',
  ].map(hex),
  sequential: [
    '#440154',
    '#472d7b',
    '#3b528b',
    '#2c728e',
    '#21918c',
    '#28ae80',
    '#5ec962',
    '#addc30',
    '#fde725',
  ].map(hex),
  colorblind: [
    '#542788',
    '#8073ac',
    '#b2abd2',
    '#d8daeb',
    '#f7f7f7',
    '#fee0b6',
    '#fdb863',
    '#e08214',
    '#b35806',
  ].map(hex),
};

/** Whether a scale has a neutral middle that the comfort value is mapped to. */
export function isDiverging(scale: ScaleName): boolean {
  return scale !== 'sequential';
}

export interface ScaleSpec {
  scale: ScaleName;
  min: number;
  max: number;
  /** Value at the middle of a diverging ramp; ignored by sequential ramps. */
  comfort: number;
  steps: number;
  discrete: boolean;
}

/** Samples a ramp at t in 0..1 (clamped), linearly between its stops. */
export function sampleRamp(ramp: readonly Rgb[], t: number): Rgb {
  const clamped = Math.min(1, Math.max(0, t));
  const position = clamped * (ramp.length - 1);
  const index = Math.min(ramp.length - 2, Math.floor(position));
  const f = position - index;
  const a = ramp[index] ?? [0, 0, 0];
  const b = ramp[index + 1] ?? a;
  return [a[0] + (b[0] - a[0]) * f, a[1] + (b[1] - a[1]) * f, a[2] + (b[2] - a[2]) * f];
}

/**
 * Where a value falls on the ramp, 0..1 (clamped). Diverging scales put `comfort` at 0.5 and
 * stretch each side to its end of the range; discrete scales snap to the middle of a class.
 */
export function rampPosition(spec: ScaleSpec, value: number): number {
  let t: number;
  if (isDiverging(spec.scale)) {
    t =
      value <= spec.comfort
        ? 0.5 * ((value - spec.min) / (spec.comfort - spec.min))
        : 0.5 + 0.5 * ((value - spec.comfort) / (spec.max - spec.comfort));
  } else {
    t = (value - spec.min) / (spec.max - spec.min);
  }
  t = Math.min(1, Math.max(0, t));
  if (spec.discrete) {
    const k = Math.min(spec.steps - 1, Math.floor(t * spec.steps));
    t = (k + 0.5) / spec.steps;
  }
  return t;
}

/** The colour of a value. */
export function colourFor(spec: ScaleSpec, value: number): Rgb {
  return sampleRamp(RAMPS[spec.scale], rampPosition(spec, value));
}

/** The value at ramp position t (the inverse of `rampPosition` for continuous scales). */
export function valueAt(spec: ScaleSpec, t: number): number {
  if (isDiverging(spec.scale)) {
    return t <= 0.5
      ? spec.min + (spec.comfort - spec.min) * (t / 0.5)
      : spec.comfort + (spec.max - spec.comfort) * ((t - 0.5) / 0.5);
  }
  return spec.min + (spec.max - spec.min) * t;
}

/**
 * Range and comfort defaults per quantity and unit: comfort where the config sets none, and the
 * range's width where there are no values to span (see colour-range.ts).
 */
export function defaultRange(
  quantity: Quantity,
  unit: string,
): { min: number; max: number; comfort: number } {
  if (quantity === 'humidity') return { min: 20, max: 80, comfort: 50 };
  if (unit === '°F') return { min: 61, max: 79, comfort: 70 };
  return { min: 16, max: 26, comfort: 21 };
}

/**
 * Where the time bar's threshold view starts when the config sets no `threshold`: a warm room
 * in the user's unit (24 °C, 75 °F), a humid one (65 %).
 */
export function defaultBarThreshold(quantity: string, unit: string): number {
  if (quantity === 'humidity') return 65;
  return unit === '°F' ? 75 : 24;
}

/** A CSS colour for an sRGB colour. */
export function cssColour(rgb: Rgb): string {
  const to255 = (c: number): number => Math.round(Math.min(1, Math.max(0, c)) * 255);
  return `rgb(${to255(rgb[0])}, ${to255(rgb[1])}, ${to255(rgb[2])})`;
}

export interface Legend {
  /** CSS `linear-gradient` arguments from the low end (left) to the high end. */
  gradient: string;
  /** Tick values with their position along the bar (0..1). */
  ticks: { value: number; position: number }[];
  /** The lowest value below the range and the highest above it (null: none). */
  below: number | null;
  above: number | null;
}

/** Tick spacings the legend chooses from, per power of ten. */
const TICK_STEPS = [1, 2, 2.5, 5];
/** At most this many ticks under a continuous scale. */
const MAX_TICKS = 7;

/**
 * Readable tick values of a continuous scale: the finest spacing of 1, 2, 2.5 or 5 times a power
 * of ten that puts at most `MAX_TICKS` ticks in the range, at multiples of the spacing, or for a
 * diverging scale whose comfort is a multiple of 0.5 at comfort plus multiples of it (so the
 * white middle is labelled).
 */
export function niceTicks(spec: ScaleSpec): number[] {
  const span = spec.max - spec.min;
  if (!(span > 0) || !Number.isFinite(span)) return [spec.min];
  const anchor = isDiverging(spec.scale) && Number.isInteger(spec.comfort * 2) ? spec.comfort : 0;
  let exponent = Math.floor(Math.log10(span / MAX_TICKS)) - 1;
  for (;;) {
    for (const base of TICK_STEPS) {
      const step = base * 10 ** exponent;
      const first = Math.ceil((spec.min - anchor) / step - 1e-9);
      const last = Math.floor((spec.max - anchor) / step + 1e-9);
      if (last - first + 1 <= MAX_TICKS) {
        return Array.from({ length: last - first + 1 }, (_, i) =>
          Number((anchor + (first + i) * step).toFixed(9)),
        );
      }
    }
    exponent += 1;
  }
}

/**
 * What the legend shows: the ramp as a gradient (hard class edges when discrete), ticks at the
 * class edges (discrete) or at readable values (`niceTicks`), each with its position along the
 * bar, and markers for the values that fall outside the range.
 */
export function legendFor(spec: ScaleSpec, values: readonly (number | null)[]): Legend {
  const ramp = RAMPS[spec.scale];
  const stops: string[] = [];
  if (spec.discrete) {
    for (let k = 0; k < spec.steps; k += 1) {
      const colour = cssColour(sampleRamp(ramp, (k + 0.5) / spec.steps));
      const from = ((k / spec.steps) * 100).toFixed(2);
      const to = (((k + 1) / spec.steps) * 100).toFixed(2);
      stops.push(`${colour} ${from}%`, `${colour} ${to}%`);
    }
  } else {
    const n = 16;
    for (let i = 0; i <= n; i += 1) {
      stops.push(`${cssColour(sampleRamp(ramp, i / n))} ${((i / n) * 100).toFixed(2)}%`);
    }
  }
  const ticks = spec.discrete
    ? Array.from({ length: spec.steps + 1 }, (_, i) => {
        const position = i / spec.steps;
        return { value: valueAt(spec, position), position };
      })
    : niceTicks(spec).map((value) => ({
        value,
        position: rampPosition(spec, value),
      }));
  let below: number | null = null;
  let above: number | null = null;
  for (const value of values) {
    if (value === null) continue;
    if (value < spec.min && (below === null || value < below)) below = value;
    if (value > spec.max && (above === null || value > above)) above = value;
  }
  return { gradient: `to right, ${stops.join(', ')}`, ticks, below, above };
}
