/**
 * The interpolated value as a volume: IDW evaluated once per voxel of the distance grid whenever
 * the sources' values change, instead of once per fragment and frame. Pure functions on typed
 * arrays; the scene uploads the result as one two-channel half-float 3D texture, and tapping a
 * surface samples the same texels the same way (`sampleValueVolume`), so the value shown in the
 * bubble is the value the shader coloured.
 *
 * Texel layout (RG, half floats): R = (value - reference) · covered, G = covered, where covered
 * is 1 at voxels some source with a value reaches and 0 elsewhere (walls, slabs, unreached
 * space). Trilinear filtering of both channels and R / G is the weighted mean of the reachable
 * corners only: the "leave out unreachable corners and renormalise" rule of the distance atlas
 * sampling, done by the texture unit. The reference (the mean of the current values) keeps the
 * half floats' precision where the values are.
 *
 * Where a voxel is matters too (`RegionTable`): every voxel belongs to a region (a room, or
 * none), each region scales each source's weight by a gain (0: the source does not reach it),
 * and one column, the boundary (the outside distance field), takes a value per region.
 */
import { EXACT_DISTANCE_M, toHalf, type DistanceAtlasSpec } from './distance-atlas.js';
import { fromHalf, halfWriter } from './half-float.js';
import type { Vec3 } from './home.js';

/** Every source's raw distance (atlas units, `unreachable` for none) per voxel, interleaved. */
export interface DistanceSet {
  /** Grid dimensions (x, y, z), minimum corner (m) and voxel edge (m), as in the atlas. */
  dims: Vec3;
  origin: Vec3;
  voxelSize: number;
  /** Metres per raw unit, and the raw value of unreachable voxels. */
  unit: number;
  unreachable: number;
  /** Source ids in the order of `raw`'s innermost axis. */
  ids: readonly string[];
  /** `raw[voxel * ids.length + source]`, voxel = (k · ny + j) · nx + i. */
  raw: Uint16Array;
}

/** Which sources reach each region and how strongly, and the boundary column. */
export interface RegionTable {
  /** Region of each voxel, voxel = (k · ny + j) · nx + i; values 0..count-1. */
  regions: Uint8Array;
  /** Number of regions. */
  count: number;
  /**
   * `gains[region * ids.length + s]` multiplies source s's IDW weight in the region; 0 leaves it
   * out (also at distance 0).
   */
  gains: Float32Array;
  /** Index into `ids` of the column whose value is per region (`boundaryValues[region]`), or -1. */
  boundary: number;
}

/** The baked volume: RG half-float texels and the reference value they are relative to. */
export interface ValueVolume {
  texels: Uint16Array;
  reference: number;
}

/** Interleaves decoded fields (`decodeField` output, one per id) into a `DistanceSet`. */
export function distanceSet(
  spec: DistanceAtlasSpec,
  ids: readonly string[],
  fields: readonly Uint16Array[],
): DistanceSet {
  const [nx, ny, nz] = spec.grid.dims;
  const voxels = nx * ny * nz;
  const count = ids.length;
  const raw = new Uint16Array(voxels * count);
  fields.forEach((field, s) => {
    for (let v = 0; v < voxels; v += 1) raw[v * count + s] = field[v] ?? spec.unreachable;
  });
  return {
    dims: spec.grid.dims,
    origin: spec.grid.origin,
    voxelSize: spec.grid.voxel_size,
    unit: spec.unit_m,
    unreachable: spec.unreachable,
    ids,
    raw,
  };
}

/**
 * The IDW value at one voxel (as `idw` of distance-atlas.ts), or null: no source reaches it.
 * With a `table`, each source's weight is scaled by its gain in the voxel's region (gain 0: left
 * out, also at distance 0), and the boundary column takes `boundaryValues[region]` (null or NaN:
 * left out) instead of its entry in `values`.
 */
export function voxelValue(
  set: DistanceSet,
  voxel: number,
  values: readonly (number | null)[],
  power: number,
  table?: RegionTable,
  boundaryValues?: readonly (number | null)[],
): number | null {
  const count = set.ids.length;
  const base = voxel * count;
  const region = table === undefined ? 0 : (table.regions[voxel] ?? 0);
  const boundary = table === undefined ? -1 : table.boundary;
  let total = 0;
  let sum = 0;
  let exactCount = 0;
  let exactSum = 0;
  for (let s = 0; s < count; s += 1) {
    const value = s === boundary ? (boundaryValues?.[region] ?? null) : (values[s] ?? null);
    if (value === null || (s === boundary && Number.isNaN(value))) continue;
    const gain = table === undefined ? 1 : (table.gains[region * count + s] ?? 0);
    if (!(gain > 0)) continue;
    const raw = set.raw[base + s] ?? set.unreachable;
    if (raw === set.unreachable) continue;
    const d = raw * set.unit;
    if (d <= EXACT_DISTANCE_M) {
      exactCount += 1;
      exactSum += value;
      continue;
    }
    const w = gain * (power === 2 ? 1 / (d * d) : Math.pow(d, -power));
    total += w;
    sum += w * value;
  }
  if (exactCount > 0) return exactSum / exactCount;
  return total > 0 ? sum / total : null;
}

/**
 * Bakes the volume for the sources' current values (null: no value, left out). Writes into
 * `out` when given (length 2 per voxel), so live updates reuse one buffer. With a `table`, the
 * weights and the boundary column's values are per region, as in `voxelValue`.
 */
export function bakeValueVolume(
  set: DistanceSet,
  values: readonly (number | null)[],
  power: number,
  out?: Uint16Array,
  table?: RegionTable,
  boundaryValues?: readonly (number | null)[],
): ValueVolume {
  const [nx, ny, nz] = set.dims;
  return bakeInto(
    set,
    values,
    power,
    out ?? new Uint16Array(nx * ny * nz * 2),
    table,
    boundaryValues,
  );
}

/** A finite number as itself, anything else (null, undefined, NaN, ±Infinity) as null. */
function finiteOrNull(value: number | null | undefined): number | null {
  return value !== null && value !== undefined && Number.isFinite(value) ? value : null;
}

/** Whether the table's boundary column is one of the set's columns. */
export function hasBoundary(
  set: DistanceSet,
  table: RegionTable | undefined,
): table is RegionTable {
  return table !== undefined && table.boundary >= 0 && table.boundary < set.ids.length;
}

/**
 * The values a bake works from: the sources' (finite or null; the boundary column's null when a
 * table gives it per region) and the boundary column's per region (finite or null; none without
 * a boundary column).
 */
function bakeValues(
  set: DistanceSet,
  values: readonly (number | null)[],
  table: RegionTable | undefined,
  boundaryValues: readonly (number | null)[] | undefined,
): { values: (number | null)[]; boundary: (number | null)[] } {
  const boundary = hasBoundary(set, table) ? table.boundary : -1;
  return {
    values: set.ids.map((_, s) => (s === boundary ? null : finiteOrNull(values[s]))),
    boundary:
      table === undefined || boundary < 0
        ? []
        : Array.from({ length: table.count }, (_, r) => finiteOrNull(boundaryValues?.[r])),
  };
}

/** The sources that count in one region: their columns, values (relative) and gains. */
interface RegionSources {
  columns: number[];
  values: number[];
  gains: number[];
}

/**
 * The full bake; with `weights` and `current` (one per voxel) it also keeps, per voxel, the sum
 * of the weights (or minus the number of sources at distance 0) and the value relative to the
 * reference, for `ValueBaker`'s incremental updates.
 */
function bakeInto(
  set: DistanceSet,
  values: readonly (number | null)[],
  power: number,
  texels: Uint16Array,
  table?: RegionTable,
  boundaryValues?: readonly (number | null)[],
  weights?: Float64Array,
  current?: Float64Array,
): ValueVolume {
  const [nx, ny, nz] = set.dims;
  const voxels = nx * ny * nz;
  const count = set.ids.length;
  let reference: number;
  // Per region, the sources with a value there and a gain above 0, their raw distances read
  // straight from the interleaved array. Without a table: one region, every gain 1.
  const sources: RegionSources[] = [];
  if (table === undefined) {
    const present = values.filter((v): v is number => v !== null && Number.isFinite(v));
    reference =
      present.length === 0 ? 0 : Math.round(present.reduce((a, b) => a + b, 0) / present.length);
    const all: RegionSources = { columns: [], values: [], gains: [] };
    values.forEach((v, s) => {
      if (s < count && v !== null && Number.isFinite(v)) {
        all.columns.push(s);
        all.values.push(v - reference);
        all.gains.push(1);
      }
    });
    sources.push(all);
  } else {
    const own = bakeValues(set, values, table, boundaryValues);
    const present = [...own.values, ...own.boundary].filter((v): v is number => v !== null);
    reference =
      present.length === 0 ? 0 : Math.round(present.reduce((a, b) => a + b, 0) / present.length);
    for (let region = 0; region < table.count; region += 1) {
      const here: RegionSources = { columns: [], values: [], gains: [] };
      for (let s = 0; s < count; s += 1) {
        const v = s === table.boundary ? (own.boundary[region] ?? null) : (own.values[s] ?? null);
        const gain = table.gains[region * count + s] ?? 0;
        if (v === null || !(gain > 0)) continue;
        here.columns.push(s);
        here.values.push(v - reference);
        here.gains.push(gain);
      }
      sources.push(here);
    }
  }
  const none: RegionSources = { columns: [], values: [], gains: [] };
  const regions = table?.regions;
  const { raw, unreachable, unit } = set;
  const exactRaw = EXACT_DISTANCE_M / unit;
  const one = toHalf(1);
  const write = halfWriter(texels);
  for (let v = 0, base = 0; v < voxels; v += 1, base += count) {
    const here = sources[regions === undefined ? 0 : (regions[v] ?? 0)] ?? none;
    const { columns, gains } = here;
    const activeValues = here.values;
    let total = 0;
    let sum = 0;
    let exactCount = 0;
    let exactSum = 0;
    for (let a = 0; a < columns.length; a += 1) {
      const r = raw[base + (columns[a] ?? 0)] ?? unreachable;
      if (r === unreachable) continue;
      const value = activeValues[a] ?? 0;
      if (r <= exactRaw) {
        exactCount += 1;
        exactSum += value;
        continue;
      }
      const d = r * unit;
      const w = (gains[a] ?? 0) * (power === 2 ? 1 / (d * d) : Math.pow(d, -power));
      total += w;
      sum += w * value;
    }
    let relative = 0;
    if (exactCount > 0) {
      relative = exactSum / exactCount;
      write(v * 2, relative);
      texels[v * 2 + 1] = one;
    } else if (total > 0) {
      relative = sum / total;
      write(v * 2, relative);
      texels[v * 2 + 1] = one;
    } else {
      texels[v * 2] = 0;
      texels[v * 2 + 1] = 0;
    }
    if (weights !== undefined && current !== undefined) {
      weights[v] = exactCount > 0 ? -exactCount : total;
      current[v] = relative;
    }
  }
  return { texels, reference };
}

/** After this many incremental updates the baker bakes in full again (no drift). */
const FULL_BAKE_EVERY = 64;

/**
 * Keeps the value volume current as values arrive. A change of values only (the same sources
 * have a value, in the same regions, the same power and region table) is applied incrementally:
 * each voxel's value moves by the changed source's share of its weights times the change, one
 * pass over that source's distances (for the boundary column, the change of its value in the
 * voxel's region). A source gaining or losing its value (the boundary column: in some region),
 * a new power or another table (by identity) bakes in full.
 */
export class ValueBaker {
  readonly volume: ValueVolume;
  private readonly weights: Float64Array;
  private readonly current: Float64Array;
  private values: (number | null)[];
  private boundaryValues: (number | null)[] = [];
  private table: RegionTable | undefined;
  private power: number;
  private incremental = 0;

  constructor(
    private readonly set: DistanceSet,
    power: number,
  ) {
    const [nx, ny, nz] = set.dims;
    const voxels = nx * ny * nz;
    this.weights = new Float64Array(voxels);
    this.current = new Float64Array(voxels);
    this.values = set.ids.map(() => null);
    this.power = power;
    this.volume = { texels: new Uint16Array(voxels * 2), reference: 0 };
    this.full();
  }

  /**
   * Takes the sources' values (in `set.ids` order) and, with a region `table`, the boundary
   * column's value per region (`values`' entry for that column is then ignored). Returns
   * whether the volume changed.
   */
  update(
    values: readonly (number | null)[],
    power: number,
    table?: RegionTable,
    boundaryValues?: readonly (number | null)[],
  ): boolean {
    const next = bakeValues(this.set, values, table, boundaryValues);
    const same = (a: readonly (number | null)[], b: readonly (number | null)[]): boolean =>
      a.length === b.length && a.every((v, s) => v === b[s]);
    const sameKind = (a: readonly (number | null)[], b: readonly (number | null)[]): boolean =>
      a.length === b.length && a.every((v, s) => (v === null) === ((b[s] ?? null) === null));
    if (
      power === this.power &&
      table === this.table &&
      same(next.values, this.values) &&
      same(next.boundary, this.boundaryValues)
    )
      return false;
    const sameSources =
      sameKind(next.values, this.values) && sameKind(next.boundary, this.boundaryValues);
    const previous = this.values;
    const previousBoundary = this.boundaryValues;
    this.values = next.values;
    this.boundaryValues = next.boundary;
    if (
      power !== this.power ||
      table !== this.table ||
      !sameSources ||
      this.incremental >= FULL_BAKE_EVERY
    ) {
      this.power = power;
      this.table = table;
      this.full();
      return true;
    }
    this.incremental += 1;
    const regionCount = table?.count ?? 1;
    next.values.forEach((v, s) => {
      const before = previous[s] ?? null;
      if (v !== null && before !== null && v !== before)
        this.shift(s, new Float64Array(regionCount).fill(v - before));
    });
    if (table !== undefined && next.boundary.length > 0) {
      // One pass over the boundary column, each voxel moved by its own region's change.
      const deltas = Float64Array.from(next.boundary, (v, r) => {
        const before = previousBoundary[r] ?? null;
        return v !== null && before !== null ? v - before : 0;
      });
      if (deltas.some((d) => d !== 0)) this.shift(table.boundary, deltas);
    }
    return true;
  }

  private full(): void {
    this.incremental = 0;
    const volume = bakeInto(
      this.set,
      this.values,
      this.power,
      this.volume.texels,
      this.table,
      this.boundaryValues,
      this.weights,
      this.current,
    );
    this.volume.reference = volume.reference;
  }

  /**
   * Moves every voxel source `s` reaches by its share of the weights times the change in the
   * voxel's region (`deltas[region]`; one region without a table).
   */
  private shift(s: number, deltas: Float64Array): void {
    const { raw, unreachable, unit, ids } = this.set;
    const count = ids.length;
    const exactRaw = EXACT_DISTANCE_M / unit;
    const power = this.power;
    const write = halfWriter(this.volume.texels);
    const { weights, current, table } = this;
    const regions = table?.regions;
    const gains = table?.gains;
    for (let v = 0, index = s; v < weights.length; v += 1, index += count) {
      const region = regions === undefined ? 0 : (regions[v] ?? 0);
      const delta = deltas[region] ?? 0;
      if (delta === 0) continue;
      const gain = gains === undefined ? 1 : (gains[region * count + s] ?? 0);
      if (!(gain > 0)) continue;
      const r = raw[index] ?? unreachable;
      if (r === unreachable) continue;
      const total = weights[v] ?? 0;
      let share: number;
      if (total < 0) {
        // Voxels with sources at distance 0 take their mean; other sources do not count.
        if (r > exactRaw) continue;
        share = -1 / total;
      } else {
        if (total === 0) continue;
        const d = r * unit;
        share = (gain * (power === 2 ? 1 / (d * d) : Math.pow(d, -power))) / total;
      }
      const value = (current[v] ?? 0) + share * delta;
      current[v] = value;
      write(v * 2, value);
    }
  }
}

/**
 * The value at a point (bundle axes, m) as the shader reads it: the texture unit's trilinear
 * filter over the voxel centres around the point, clamped at the grid's edges, then R / G plus
 * the reference. Null where no reachable voxel is near (the shader draws such surfaces grey).
 */
export function sampleValueVolume(
  set: Pick<DistanceSet, 'dims' | 'origin' | 'voxelSize'>,
  volume: ValueVolume,
  point: Vec3,
): number | null {
  const { dims, origin, voxelSize } = set;
  const base: number[] = [];
  const frac: number[] = [];
  for (let a = 0; a < 3; a += 1) {
    const u = ((point[a] ?? 0) - (origin[a] ?? 0)) / voxelSize - 0.5;
    const b = Math.floor(u);
    base.push(b);
    frac.push(u - b);
  }
  const [nx, ny, nz] = dims;
  const clampIndex = (i: number, n: number): number => Math.min(Math.max(i, 0), n - 1);
  let r = 0;
  let g = 0;
  for (let c = 0; c < 8; c += 1) {
    const ox = c & 1;
    const oy = (c >> 1) & 1;
    const oz = (c >> 2) & 1;
    const i = clampIndex((base[0] ?? 0) + ox, nx);
    const j = clampIndex((base[1] ?? 0) + oy, ny);
    const k = clampIndex((base[2] ?? 0) + oz, nz);
    const weight =
      (ox === 1 ? (frac[0] ?? 0) : 1 - (frac[0] ?? 0)) *
      (oy === 1 ? (frac[1] ?? 0) : 1 - (frac[1] ?? 0)) *
      (oz === 1 ? (frac[2] ?? 0) : 1 - (frac[2] ?? 0));
    if (weight === 0) continue;
    const texel = ((k * ny + j) * nx + i) * 2;
    r += weight * fromHalf(volume.texels[texel] ?? 0);
    g += weight * fromHalf(volume.texels[texel + 1] ?? 0);
  }
  return g > COVERED_MIN ? volume.reference + r / g : null;
}

/** Below this filtered coverage a point counts as not covered (the shader uses the same). */
export const COVERED_MIN = 1e-3;
