import { readFileSync } from 'node:fs';

import { describe, expect, it } from 'vitest';

import {
  decodeField,
  idw,
  sampleDistance,
  toHalf,
  type DistanceAtlasSpec,
} from '../../src/distance-atlas.js';
import { fromHalf } from '../../src/half-float.js';
import type { Vec3 } from '../../src/home.js';
import {
  ValueBaker,
  bakeValueVolume,
  distanceSet,
  sampleValueVolume,
  voxelValue,
  type DistanceSet,
  type RegionTable,
  type ValueVolume,
} from '../../src/value-volume.js';
import { decodePng } from './png.js';

interface Vectors {
  distances: DistanceAtlasSpec;
  images: Record<string, string>;
  points: Vec3[];
  source_order: string[];
  cases: {
    name: string;
    sensors: Record<string, number | null>;
    outdoor: number | null;
    power: number;
  }[];
}

const vectors = JSON.parse(
  readFileSync(new URL('../../../tests/vectors/distance_atlas.json', import.meta.url), 'utf8'),
) as Vectors;
const spec = vectors.distances;

function plane(ref: { image: string; channel: number }): Uint8Array {
  const result = decodePng(Buffer.from(vectors.images[ref.image] ?? '', 'base64')).planes[
    ref.channel
  ];
  if (result === undefined) throw new Error(`no channel ${ref.channel}`);
  return result;
}

const ids = vectors.source_order;
const fields = ids.map((id) => {
  const field = spec.fields[id];
  if (field === undefined) throw new Error(`no field ${id}`);
  return decodeField(spec, id, plane);
});
const set = distanceSet(spec, ids, fields);
const [nx, ny, nz] = spec.grid.dims;
const size = spec.grid.voxel_size;

function caseValues(c: Vectors['cases'][number]): (number | null)[] {
  return ids.map((id) => (id === 'outside' ? c.outdoor : (c.sensors[id] ?? null)));
}

function voxelCentre(i: number, j: number, k: number): Vec3 {
  const [ox, oy, oz] = spec.grid.origin;
  return [ox + (i + 0.5) * size, oy + (j + 0.5) * size, oz + (k + 0.5) * size];
}

/** The reference value at a point: distances sampled per field, then IDW. */
function referenceValue(values: (number | null)[], power: number, point: Vec3): number | null {
  return idw(
    ids.map((id, s) => ({
      value: values[s] ?? null,
      distance: sampleDistance(
        fields[s] ?? new Uint16Array(),
        spec,
        spec.fields[id]?.position ?? null,
        point,
      ),
    })),
    power,
  );
}

describe('value volume', () => {
  it('interleaves the fields per voxel', () => {
    expect(set.raw.length).toBe(nx * ny * nz * ids.length);
    for (const v of [0, 7, nx * ny * nz - 1]) {
      ids.forEach((_, s) => {
        expect(set.raw[v * ids.length + s]).toBe(fields[s]?.[v]);
      });
    }
  });

  it.each(vectors.cases.map((c) => [c.name, c] as const))(
    'bakes each voxel to the IDW of its own distances (%s)',
    (_, c) => {
      const values = caseValues(c);
      const volume = bakeValueVolume(set, values, c.power);
      let covered = 0;
      for (let v = 0; v < nx * ny * nz; v += 1) {
        const expected = idw(
          ids.map((_, s) => {
            const raw = fields[s]?.[v] ?? spec.unreachable;
            return {
              value: values[s] ?? null,
              distance: raw === spec.unreachable ? null : raw * spec.unit_m,
            };
          }),
          c.power,
        );
        const g = fromHalf(volume.texels[v * 2 + 1] ?? 0);
        const r = fromHalf(volume.texels[v * 2] ?? 0);
        if (expected === null) {
          expect(g).toBe(0);
          continue;
        }
        covered += 1;
        expect(g).toBe(1);
        // Half floats keep 11 significant bits of the value relative to the reference.
        expect(Math.abs(volume.reference + r - expected)).toBeLessThanOrEqual(
          Math.max(Math.abs(expected - volume.reference), 1) / 1024,
        );
        expect(voxelValue(set, v, values, c.power)).toBeCloseTo(expected, 9);
      }
      expect(covered > 0).toBe(values.some((v) => v !== null));
    },
  );

  it('samples a voxel centre as its value and blends neighbours linearly', () => {
    const c = vectors.cases[0];
    if (c === undefined) throw new Error('no case');
    const volume = bakeValueVolume(set, caseValues(c), c.power);
    const at = (i: number, j: number, k: number): number | null =>
      voxelValue(set, (k * ny + j) * nx + i, caseValues(c), c.power);
    // A pair of reachable x-neighbours whose 2 × 2 × 2 block around their midpoint is covered.
    let checked = 0;
    for (let k = 0; k < nz - 1; k += 1) {
      for (let j = 0; j < ny - 1; j += 1) {
        for (let i = 0; i < nx - 1; i += 1) {
          const a = at(i, j, k);
          const b = at(i + 1, j, k);
          if (a === null || b === null) continue;
          const centre = sampleValueVolume(set, volume, voxelCentre(i, j, k));
          expect(centre).not.toBeNull();
          expect(Math.abs((centre ?? 0) - a)).toBeLessThan(0.02);
          const p = voxelCentre(i, j, k);
          const quarter = sampleValueVolume(set, volume, [p[0] + size / 4, p[1], p[2]]);
          expect(Math.abs((quarter ?? 0) - (0.75 * a + 0.25 * b))).toBeLessThan(0.02);
          checked += 1;
        }
      }
    }
    expect(checked).toBeGreaterThan(10);
  });

  it('leaves out uncovered corners instead of mixing them in', () => {
    const c = vectors.cases[0];
    if (c === undefined) throw new Error('no case');
    const values = caseValues(c);
    const volume = bakeValueVolume(set, values, c.power);
    let checked = 0;
    for (let k = 0; k < nz; k += 1) {
      for (let j = 0; j < ny; j += 1) {
        for (let i = 0; i < nx - 1; i += 1) {
          const a = voxelValue(set, (k * ny + j) * nx + i, values, c.power);
          const b = voxelValue(set, (k * ny + j) * nx + i + 1, values, c.power);
          if (a === null || b !== null) continue;
          // Half way towards an uncovered neighbour: only the covered voxel counts.
          const p = voxelCentre(i, j, k);
          const sampled = sampleValueVolume(set, volume, [p[0] + size / 2, p[1], p[2]]);
          expect(Math.abs((sampled ?? Infinity) - a)).toBeLessThan(0.02);
          checked += 1;
        }
      }
    }
    expect(checked).toBeGreaterThan(0);
  });

  it('agrees with the reference sampling and IDW at the vectors’ points', () => {
    for (const c of vectors.cases) {
      const values = caseValues(c);
      if (values.every((v) => v === null)) continue;
      const volume = bakeValueVolume(set, values, c.power);
      const differences: number[] = [];
      for (const point of vectors.points) {
        const reference = referenceValue(values, c.power, point);
        const baked = sampleValueVolume(set, volume, point);
        if (reference === null || baked === null) continue;
        differences.push(Math.abs(reference - baked));
      }
      expect(differences.length).toBeGreaterThan(3);
      differences.sort((a, b) => a - b);
      // The vectors' grid is coarse and steep (4 °C outside next to 21 °C rooms): interpolating
      // the baked value instead of the distances moves the value by a fraction of a degree.
      expect(differences[Math.floor(differences.length / 2)]).toBeLessThan(0.6);
      expect(differences[differences.length - 1]).toBeLessThan(1.5);
    }
  });

  it('is null where no source has a value, and reads half floats back', () => {
    const volume = bakeValueVolume(
      set,
      ids.map(() => null),
      2,
    );
    expect(sampleValueVolume(set, volume, voxelCentre(1, 1, 1))).toBeNull();
    for (const x of [0, 1, -2.5, 21.375, 65504]) expect(fromHalf(toHalf(x))).toBe(x);
  });

  it('keeps the baked volume current incrementally, as a full bake would be', () => {
    const c = vectors.cases[0];
    if (c === undefined) throw new Error('no case');
    const baker = new ValueBaker(set, c.power);
    const values = caseValues(c);
    const steps: (number | null)[][] = [
      values,
      values.map((v, s) => (s === 0 && v !== null ? v + 3.5 : v)),
      values.map((v, s) => (s === 0 && v !== null ? v - 2 : s === 2 && v !== null ? v + 1 : v)),
      // A source losing its value bakes in full.
      values.map((v, s) => (s === 1 ? null : v)),
      values.map((v, s) => (s === 1 ? null : v !== null ? v + 0.25 : v)),
    ];
    for (const step of steps) {
      expect(baker.update(step, c.power)).toBe(true);
      const full = bakeValueVolume(set, step, c.power);
      for (let v = 0; v < nx * ny * nz; v += 1) {
        const g = fromHalf(baker.volume.texels[v * 2 + 1] ?? 0);
        expect(g).toBe(fromHalf(full.texels[v * 2 + 1] ?? 0));
        if (g === 0) continue;
        const incremental = baker.volume.reference + fromHalf(baker.volume.texels[v * 2] ?? 0);
        const expected = full.reference + fromHalf(full.texels[v * 2] ?? 0);
        expect(Math.abs(incremental - expected)).toBeLessThan(0.02);
      }
    }
    // The same values again change nothing; a new power bakes in full.
    const last = steps[steps.length - 1] ?? [];
    expect(baker.update(last, c.power)).toBe(false);
    expect(baker.update(last, 3)).toBe(true);
    const cubed = bakeValueVolume(set, last, 3);
    expect(Array.from(baker.volume.texels)).toEqual(Array.from(cubed.texels));
  });
});

/** A small deterministic generator (LCG) for the random sets and series below. */
function random(seed: number): () => number {
  let state = seed;
  return () => {
    state = (state * 1103515245 + 12345) % 2147483648;
    return state / 2147483648;
  };
}

/**
 * The value at a voxel straight from the rule: per source its value (the boundary column's from
 * the voxel's region), its gain there and its distance; gain 0 or no value leaves a source out;
 * sources at distance 0 give their plain mean, else gain · d^-power weighs.
 */
function regionIdw(
  s: DistanceSet,
  voxel: number,
  values: readonly (number | null)[],
  power: number,
  table: RegionTable,
  boundaryValues: readonly (number | null)[],
): number | null {
  const n = s.ids.length;
  const region = table.regions[voxel] ?? 0;
  const terms: { value: number; distance: number; gain: number }[] = [];
  for (let c = 0; c < n; c += 1) {
    const value = c === table.boundary ? boundaryValues[region] : values[c];
    const gain = table.gains[region * n + c] ?? 0;
    const raw = s.raw[voxel * n + c] ?? s.unreachable;
    if (value === null || value === undefined || Number.isNaN(value)) continue;
    if (gain === 0 || raw === s.unreachable) continue;
    terms.push({ value, distance: raw * s.unit, gain });
  }
  const exact = terms.filter((t) => t.distance <= 1e-9);
  if (exact.length > 0) return exact.reduce((a, t) => a + t.value, 0) / exact.length;
  if (terms.length === 0) return null;
  const weights = terms.map((t) => t.gain / t.distance ** power);
  const total = weights.reduce((a, w) => a + w, 0);
  return terms.reduce((a, t, c) => a + (weights[c] ?? 0) * t.value, 0) / total;
}

/** A random set: some voxels unreachable per source, some at a source. */
function randomSet(next: () => number, dims: Vec3, count: number): DistanceSet {
  const voxels = dims[0] * dims[1] * dims[2];
  const raw = new Uint16Array(voxels * count);
  for (let i = 0; i < raw.length; i += 1) {
    const u = next();
    raw[i] = u < 0.15 ? 65535 : u < 0.2 ? 0 : 1 + Math.floor(next() * 2000);
  }
  return {
    dims,
    origin: [0, 0, 0],
    voxelSize: 0.25,
    unit: 0.005,
    unreachable: 65535,
    ids: Array.from({ length: count }, (_, s) => (s === count - 1 ? 'outside' : `s${s}`)),
    raw,
  };
}

/** A random table: regions per voxel, gains 0, 1 or in between, the last column the boundary. */
function randomTable(next: () => number, s: DistanceSet, count: number): RegionTable {
  const voxels = s.dims[0] * s.dims[1] * s.dims[2];
  const regions = Uint8Array.from({ length: voxels }, () => Math.floor(next() * count));
  const gains = Float32Array.from({ length: count * s.ids.length }, () => {
    const u = next();
    return u < 0.3 ? 0 : u < 0.7 ? 1 : 0.02 + next();
  });
  return { regions, count, gains, boundary: s.ids.length - 1 };
}

/** Whether a baked voxel holds `expected` (null: uncovered) to half-float precision. */
function expectTexel(volume: ValueVolume, v: number, expected: number | null): void {
  const g = fromHalf(volume.texels[v * 2 + 1] ?? 0);
  if (expected === null) {
    expect(g).toBe(0);
    return;
  }
  expect(g).toBe(1);
  const baked = volume.reference + fromHalf(volume.texels[v * 2] ?? 0);
  expect(Math.abs(baked - expected)).toBeLessThanOrEqual(
    Math.max(Math.abs(expected - volume.reference), 1) / 1024,
  );
}

describe('value volume with regions', () => {
  // Two voxels, one per region; columns a, b, c and the boundary (outside); 1 raw unit = 1 cm.
  const tiny: DistanceSet = {
    dims: [2, 1, 1],
    origin: [0, 0, 0],
    voxelSize: 1,
    unit: 0.01,
    unreachable: 65535,
    ids: ['a', 'b', 'c', 'outside'],
    // Voxel 0: a 1 m, b 2 m, c 0.5 m, outside 3 m. Voxel 1: a at 0 m, b 1 m, c 2 m, outside 1 m.
    raw: Uint16Array.from([100, 200, 50, 300, 0, 100, 200, 100]),
  };
  const tinyTable: RegionTable = {
    regions: Uint8Array.from([0, 1]),
    count: 2,
    // Region 0: a 1, b 0, c 0.02, outside 1. Region 1: a 0, b 1, c 1, outside 0.02.
    gains: Float32Array.from([1, 0, 0.02, 1, 0, 1, 1, 0.02]),
    boundary: 3,
  };
  const tinyValues = [20, 30, 10, 999];

  it('weighs each source by its gain in the voxel’s region and takes its boundary value', () => {
    const g = Math.fround(0.02);
    // Voxel 0: a 1 · 1⁻², c 0.02 · 0.5⁻², outside (5) 1 · 3⁻²; b has gain 0.
    const first = (20 * 1 + 10 * g * 4 + 5 / 9) / (1 + g * 4 + 1 / 9);
    // Voxel 1: a is at distance 0 but has gain 0; b 1 · 1⁻², c 1 · 2⁻², outside (7) 0.02 · 1⁻².
    const second = (30 * 1 + 10 / 4 + 7 * g) / (1 + 1 / 4 + g);
    const boundaryValues = [5, 7];
    expect(voxelValue(tiny, 0, tinyValues, 2, tinyTable, boundaryValues)).toBeCloseTo(first, 12);
    expect(voxelValue(tiny, 1, tinyValues, 2, tinyTable, boundaryValues)).toBeCloseTo(second, 12);
    const volume = bakeValueVolume(tiny, tinyValues, 2, undefined, tinyTable, boundaryValues);
    expectTexel(volume, 0, first);
    expectTexel(volume, 1, second);
    // The boundary's own entry in `values` does not count, only per region; null or NaN there
    // leaves the boundary out in that region.
    const without = (20 + 10 * g * 4) / (1 + g * 4);
    for (const missing of [null, NaN]) {
      expect(voxelValue(tiny, 0, tinyValues, 2, tinyTable, [missing, 7])).toBeCloseTo(without, 12);
      const baked = bakeValueVolume(tiny, tinyValues, 2, undefined, tinyTable, [missing, 7]);
      expectTexel(baked, 0, without);
      expectTexel(baked, 1, second);
    }
    // Without a table: every gain 1, one boundary value, and a at distance 0 gives voxel 1 its value.
    expect(voxelValue(tiny, 1, tinyValues, 2)).toBe(20);
    expectTexel(bakeValueVolume(tiny, tinyValues, 2), 1, 20);
  });

  it('leaves out sources at distance 0 with gain 0, and does not weigh exact ones by gain', () => {
    // Voxel 1 with a, b and c all at distance 0: only those with a gain count, as a plain mean.
    const exact: DistanceSet = {
      ...tiny,
      raw: Uint16Array.from([100, 200, 50, 300, 0, 0, 0, 100]),
    };
    const table: RegionTable = {
      ...tinyTable,
      gains: Float32Array.from([1, 0, 0.02, 1, 0, 0.02, 1, 0.02]),
    };
    expect(voxelValue(exact, 1, tinyValues, 2, table, [5, 7])).toBe(20);
    expectTexel(bakeValueVolume(exact, tinyValues, 2, undefined, table, [5, 7]), 1, 20);
    // With every exact source at gain 0, the weighted ones decide: here the boundary alone.
    const none: RegionTable = { ...table, gains: Float32Array.from([1, 0, 0.02, 1, 0, 0, 0, 1]) };
    expect(voxelValue(exact, 1, tinyValues, 2, none, [5, 7])).toBeCloseTo(7, 12);
    expectTexel(bakeValueVolume(exact, tinyValues, 2, undefined, none, [5, 7]), 1, 7);
    // No source with a gain: uncovered.
    const dark: RegionTable = { ...table, gains: Float32Array.from([1, 0, 0.02, 1, 0, 0, 0, 0]) };
    expect(voxelValue(exact, 1, tinyValues, 2, dark, [5, 7])).toBeNull();
    expectTexel(bakeValueVolume(exact, tinyValues, 2, undefined, dark, [5, 7]), 1, null);
  });

  it.each([2, 3, 1.5])('bakes random sets and tables as the rule says (power %s)', (power) => {
    const next = random(7 + power * 10);
    const s = randomSet(next, [5, 4, 3], 5);
    const table = randomTable(next, s, 4);
    const values = s.ids.map(() => (next() < 0.2 ? null : 15 + next() * 10));
    const boundaryValues = [null, -3 + next() * 10, 30 * next(), NaN];
    const volume = bakeValueVolume(s, values, power, undefined, table, boundaryValues);
    let covered = 0;
    for (let v = 0; v < 60; v += 1) {
      const expected = regionIdw(s, v, values, power, table, boundaryValues);
      expectTexel(volume, v, expected);
      const value = voxelValue(s, v, values, power, table, boundaryValues);
      if (expected === null) expect(value).toBeNull();
      else expect(value).toBeCloseTo(expected, 9);
      if (expected !== null) covered += 1;
    }
    expect(covered).toBeGreaterThan(30);
  });

  it('keeps a volume with regions current incrementally, as a full bake would be', () => {
    const next = random(99);
    const s = randomSet(next, [6, 5, 4], 6);
    const table = randomTable(next, s, 5);
    const baker = new ValueBaker(s, 2);
    let values: (number | null)[] = s.ids.map(() => 15 + next() * 10);
    let boundaryValues: (number | null)[] = [null, 4, 12, 20, 8];
    const check = (): void => {
      const full = bakeValueVolume(s, values, 2, undefined, table, boundaryValues);
      for (let v = 0; v < 120; v += 1) {
        const g = fromHalf(baker.volume.texels[v * 2 + 1] ?? 0);
        expect(g).toBe(fromHalf(full.texels[v * 2 + 1] ?? 0));
        if (g === 0) continue;
        const incremental = baker.volume.reference + fromHalf(baker.volume.texels[v * 2] ?? 0);
        const expected = full.reference + fromHalf(full.texels[v * 2] ?? 0);
        // Both rounded to half floats, relative to their references: within a unit in the last place.
        expect(Math.abs(incremental - expected)).toBeLessThanOrEqual(
          Math.max(Math.abs(expected - full.reference), 1) / 512,
        );
      }
    };
    expect(baker.update(values, 2, table, boundaryValues)).toBe(true);
    check();
    // More updates than FULL_BAKE_EVERY: value changes (some sources, some regions' boundary
    // values, the ignored boundary entry of `values`), now and then a value gained or lost.
    for (let t = 0; t < 150; t += 1) {
      values = values.map((v, c) =>
        c === 1 && t % 40 === 20 ? null : next() < 0.4 ? 15 + next() * 10 : (v ?? 18),
      );
      boundaryValues = boundaryValues.map((v, r) =>
        r === 0 ? (t % 50 === 30 ? 2 : v) : next() < 0.5 ? -5 + next() * 30 : v,
      );
      baker.update(values, 2, table, boundaryValues);
      check();
    }
    // The same values change nothing, whatever the boundary's entry in `values`.
    expect(baker.update(values, 2, table, boundaryValues)).toBe(false);
    const other = values.map((v, c) => (c === table.boundary ? 1234 : v));
    expect(baker.update(other, 2, table, boundaryValues)).toBe(false);
    // Another table object with the same contents bakes in full: exactly a full bake.
    const copy: RegionTable = { ...table };
    expect(baker.update(values, 2, copy, boundaryValues)).toBe(true);
    const full = bakeValueVolume(s, values, 2, undefined, copy, boundaryValues);
    expect(Array.from(baker.volume.texels)).toEqual(Array.from(full.texels));
    expect(baker.volume.reference).toBe(full.reference);
    // Without a table again: as bakeValueVolume without one.
    expect(baker.update(values, 2)).toBe(true);
    expect(Array.from(baker.volume.texels)).toEqual(
      Array.from(bakeValueVolume(s, values, 2).texels),
    );
  });

  it('bakes the vectors’ set with a table over its grid as the rule says', () => {
    const next = random(5);
    const table: RegionTable = {
      ...randomTable(next, set, 3),
      boundary: ids.indexOf('outside'),
    };
    const c = vectors.cases[0];
    if (c === undefined) throw new Error('no case');
    const values = caseValues(c);
    const boundaryValues = [3, 14, null];
    const volume = bakeValueVolume(set, values, c.power, undefined, table, boundaryValues);
    for (let v = 0; v < nx * ny * nz; v += 1)
      expectTexel(volume, v, regionIdw(set, v, values, c.power, table, boundaryValues));
  });
});
