/**
 * The threshold view's volume: per voxel, the share of a time range during which the
 * interpolated value lay above (or below) a threshold, baked over time steps in slices so the
 * page stays responsive. The same voxel rule as the value volume (`value-volume.ts`).
 */
import { EXACT_DISTANCE_M, toHalf } from './distance-atlas.js';
import { halfWriter } from './half-float.js';
import {
  hasBoundary,
  type DistanceSet,
  type RegionTable,
  type ValueVolume,
} from './value-volume.js';

/**
 * One time step of the threshold view: its length (s), each source's value (`ids` order) and,
 * with a region table, the boundary column's value per region (then used instead of `values`'
 * entry for that column; null or NaN: left out there).
 */
export interface ShareStep {
  length: number;
  values: readonly (number | null)[];
  boundaryValues?: readonly (number | null)[];
}

/** At most this many steps are baked; longer ranges are sampled evenly (see `pickShareSteps`). */
export const MAX_SHARE_STEPS = 96;

/**
 * At most `max` of the steps, evenly spread over the range; each kept step stands for the steps
 * up to the next kept one, so the lengths still add up to the range.
 */
export function pickShareSteps<T extends { length: number }>(
  steps: readonly T[],
  max = MAX_SHARE_STEPS,
): T[] {
  if (steps.length <= max) return [...steps];
  const out: T[] = [];
  for (let k = 0; k < max; k += 1) {
    const from = Math.floor((k * steps.length) / max);
    const to = Math.floor(((k + 1) * steps.length) / max);
    let length = 0;
    for (let i = from; i < to; i += 1) length += steps[i]?.length ?? 0;
    const first = steps[from];
    if (first !== undefined) out.push({ ...first, length });
  }
  return out;
}

/**
 * The threshold view as a volume: per voxel, the share of the steps' time at which the value
 * interpolated there (IDW as `voxelValue`, with each step's sources and, with a `table`, the
 * voxel's region's gains and boundary value) was above `threshold` (strictly below it with
 * `below`), of the time it had a value at all. Texels as the value
 * volume's, with reference 0: R = share · covered, G = covered (1 where some step had a value).
 * The distances are read once per voxel; the steps then cost one multiply-add per source.
 *
 * The bake runs in slices (`run`), so a caller can spread a large grid over several tasks and
 * keep the page responsive; `bakeShareVolume` runs it to the end at once.
 */
export class ShareBake {
  readonly texels: Uint16Array;
  private readonly values: Float64Array;
  /** The boundary column's value per step and region (NaN: none), `t * regionCount + region`. */
  private readonly boundaryValues: Float64Array;
  private readonly regionCount: number;
  private readonly lengths: Float64Array;
  private readonly weights: Float64Array;
  /** Per source at the current voxel: 0 unreachable, 1 at the source (exact), 2 weighted. */
  private readonly kinds: Uint8Array;
  private readonly write: (index: number, value: number) => void;
  private readonly voxels: number;
  private next = 0;

  constructor(
    private readonly set: DistanceSet,
    steps: readonly ShareStep[],
    private readonly threshold: number,
    private readonly below: boolean,
    private readonly power: number,
    out?: Uint16Array,
    private readonly table?: RegionTable,
  ) {
    const [nx, ny, nz] = set.dims;
    this.voxels = nx * ny * nz;
    this.texels = out ?? new Uint16Array(this.voxels * 2);
    const count = set.ids.length;
    const boundary = hasBoundary(set, table) ? table.boundary : -1;
    this.regionCount = table?.count ?? 1;
    this.values = new Float64Array(steps.length * count);
    this.boundaryValues = new Float64Array(boundary < 0 ? 0 : steps.length * this.regionCount);
    this.lengths = new Float64Array(steps.length);
    steps.forEach((step, t) => {
      this.lengths[t] = step.length;
      for (let s = 0; s < count; s += 1) {
        const v = s === boundary ? null : (step.values[s] ?? null);
        this.values[t * count + s] = v !== null && Number.isFinite(v) ? v : NaN;
      }
      if (boundary < 0) return;
      for (let r = 0; r < this.regionCount; r += 1) {
        const v = step.boundaryValues?.[r] ?? null;
        this.boundaryValues[t * this.regionCount + r] = v !== null && Number.isFinite(v) ? v : NaN;
      }
    });
    this.weights = new Float64Array(count);
    this.kinds = new Uint8Array(count);
    this.write = halfWriter(this.texels);
  }

  /** Whether every voxel is baked. */
  get done(): boolean {
    return this.next >= this.voxels;
  }

  /** Bakes up to `budget` more voxels; returns whether the bake is done. */
  run(budget = Infinity): boolean {
    const { set, values, lengths, weights, kinds, texels, write, threshold, below, power } = this;
    const { table, boundaryValues, regionCount } = this;
    const count = set.ids.length;
    const stepCount = lengths.length;
    const { raw, unreachable, unit } = set;
    const exactRaw = EXACT_DISTANCE_M / unit;
    const one = toHalf(1);
    const regions = table?.regions;
    const gains = table?.gains;
    const boundary = boundaryValues.length > 0 && table !== undefined ? table.boundary : -1;
    const end = Math.min(this.voxels, this.next + budget);
    for (let v = this.next, base = this.next * count; v < end; v += 1, base += count) {
      const region = regions === undefined ? 0 : (regions[v] ?? 0);
      let reached = false;
      for (let s = 0; s < count; s += 1) {
        const r = raw[base + s] ?? unreachable;
        const gain = gains === undefined ? 1 : (gains[region * count + s] ?? 0);
        if (r === unreachable || !(gain > 0)) {
          kinds[s] = 0;
          continue;
        }
        reached = true;
        if (r <= exactRaw) {
          kinds[s] = 1;
          continue;
        }
        kinds[s] = 2;
        const d = r * unit;
        weights[s] = gain * (power === 2 ? 1 / (d * d) : Math.pow(d, -power));
      }
      let known = 0;
      let over = 0;
      if (reached) {
        for (let t = 0, row = 0; t < stepCount; t += 1, row += count) {
          let exactCount = 0;
          let exactSum = 0;
          let total = 0;
          let sum = 0;
          for (let s = 0; s < count; s += 1) {
            const kind = kinds[s];
            if (kind === 0) continue;
            const value =
              s === boundary
                ? (boundaryValues[t * regionCount + region] ?? NaN)
                : (values[row + s] ?? NaN);
            if (Number.isNaN(value)) continue;
            if (kind === 1) {
              exactCount += 1;
              exactSum += value;
            } else {
              const w = weights[s] ?? 0;
              total += w;
              sum += w * value;
            }
          }
          let value: number;
          if (exactCount > 0) value = exactSum / exactCount;
          else if (total > 0) value = sum / total;
          else continue;
          const length = lengths[t] ?? 0;
          known += length;
          if (below ? value < threshold : value > threshold) over += length;
        }
      }
      if (known > 0) {
        write(v * 2, over / known);
        texels[v * 2 + 1] = one;
      } else {
        texels[v * 2] = 0;
        texels[v * 2 + 1] = 0;
      }
    }
    this.next = end;
    return this.done;
  }
}

/** `ShareBake` run to the end at once. */
export function bakeShareVolume(
  set: DistanceSet,
  steps: readonly ShareStep[],
  threshold: number,
  below: boolean,
  power: number,
  out?: Uint16Array,
  table?: RegionTable,
): ValueVolume {
  const bake = new ShareBake(set, steps, threshold, below, power, out, table);
  bake.run();
  return { texels: bake.texels, reference: 0 };
}
