/**
 * The volume view's transfer functions: how much a value makes the air opaque. Pure functions,
 * no three.js; the volume shader (`scene/shaders/volume.ts`) computes the same thing per sample.
 *
 * A preset maps a value to a factor in 0..1; the factor times the density of `opacity` (the
 * opacity of one metre of air at factor 1) gives the extinction per metre. Composited front to
 * back, a ray through `d` metres at factor `f` reaches an opacity of `1 - (1 - opacity)^(f d)`.
 */

/** `extremes`: opacity grows with the distance from comfort (0 at comfort, 1 at the scale's end
 * on that side), as its square root: fast near comfort, so air a few degrees off it already
 * shows its colour, and levelling off towards the ends; `fog`: the same everywhere;
 * `threshold`: only where the value is above the threshold. */
export const TRANSFERS = ['extremes', 'fog', 'threshold'] as const;
export type TransferName = (typeof TRANSFERS)[number];
export const DEFAULT_TRANSFER: TransferName = 'extremes';

/**
 * Opacity of one metre of air at the transfer function's full strength: dense enough that the
 * rooms' air reads as coloured air at a glance, not as a haze over the surfaces.
 */
export const DEFAULT_OPACITY = 0.8;
export const OPACITY_RANGE = [0.02, 0.95] as const;

/** Height of the slice view above each level's floor (m). */
export const DEFAULT_SLICE_HEIGHT_M = 1.1;
export const SLICE_HEIGHT_RANGE_M = [0.05, 3] as const;

/** Shader codes of the presets (the `x` of the `volumeTransfer` uniform). */
export const TRANSFER_CODES: Readonly<Record<TransferName, number>> = {
  extremes: 0,
  fog: 1,
  threshold: 2,
};

/** Width of the soft edge of the `threshold` preset, in the value's unit. */
export const THRESHOLD_SOFTNESS = 0.2;
/** The `fog` preset's factor: a uniform haze, lighter than the extremes at full strength. */
export const FOG_FACTOR = 0.5;

export interface TransferSpec {
  transfer: TransferName;
  /** The scale's comfort value and its ends: `extremes` measures the distance from comfort. */
  min: number;
  comfort: number;
  max: number;
  /** `threshold`: the value above which the air shows. */
  threshold: number;
  opacity: number;
}

function smoothstep(edge0: number, edge1: number, x: number): number {
  const t = Math.min(1, Math.max(0, (x - edge0) / (edge1 - edge0)));
  return t * t * (3 - 2 * t);
}

/** The preset's factor (0..1) for a value. */
export function transferFactor(spec: TransferSpec, value: number): number {
  switch (spec.transfer) {
    case 'fog':
      return FOG_FACTOR;
    case 'threshold':
      return smoothstep(
        spec.threshold - THRESHOLD_SOFTNESS / 2,
        spec.threshold + THRESHOLD_SOFTNESS / 2,
        value,
      );
    case 'extremes': {
      const side = value >= spec.comfort ? spec.max - spec.comfort : spec.comfort - spec.min;
      return Math.sqrt(Math.min(1, Math.abs(value - spec.comfort) / Math.max(side, 1e-6)));
    }
  }
}

/** Extinction per metre at full strength for an opacity of one metre of air. */
export function densityOf(opacity: number): number {
  return -Math.log1p(-Math.min(0.999, Math.max(0, opacity))) + 0;
}

/** Opacity of one ray step of `step` metres through air of that value. */
export function stepOpacity(spec: TransferSpec, value: number, step: number): number {
  return 1 - Math.exp(-densityOf(spec.opacity) * transferFactor(spec, value) * step);
}

/**
 * Front-to-back compositing of samples (colour premultiplied by nothing, opacity per step):
 * the accumulated colour (premultiplied) and opacity, stopping once `stopAt` is reached.
 */
export function composite(
  samples: readonly { colour: readonly [number, number, number]; alpha: number }[],
  stopAt = 0.98,
): { colour: [number, number, number]; alpha: number; used: number } {
  const colour: [number, number, number] = [0, 0, 0];
  let alpha = 0;
  let used = 0;
  for (const sample of samples) {
    if (alpha >= stopAt) break;
    const weight = (1 - alpha) * sample.alpha;
    colour[0] += weight * sample.colour[0];
    colour[1] += weight * sample.colour[1];
    colour[2] += weight * sample.colour[2];
    alpha += weight;
    used += 1;
  }
  return { colour, alpha, used };
}

/** The threshold used when the config sets none: halfway between comfort and the scale's top. */
export function defaultThreshold(comfort: number, max: number): number {
  return (comfort + max) / 2;
}

/**
 * The shader's `volumeTransfer` uniform: preset code, threshold, extinction per metre at full
 * strength and the threshold's softness. For `fog` the extinction already includes its factor
 * (the shader's fog factor is 1), so the shader stays free of the constants here.
 */
export function transferUniform(spec: TransferSpec): [number, number, number, number] {
  const density = densityOf(spec.opacity) * (spec.transfer === 'fog' ? FOG_FACTOR : 1);
  return [TRANSFER_CODES[spec.transfer], spec.threshold, density, THRESHOLD_SOFTNESS];
}
