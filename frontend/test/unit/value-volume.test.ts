import { readFileSync } from 'node:fs';

import { describe, expect, it } from 'vitest';

import {
  decodeField,
  idw,
  sampleDistance,
  toHalf,
  type DistanceAtlasSpec,
} from '../../src/distance-atlas.js';
import type { Vec3 } from '../../src/home.js';
import {
  ValueBaker,
  bakeValueVolume,
  distanceSet,
  fromHalf,
  sampleValueVolume,
  voxelValue,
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
  return decodeField(plane(field.hi), plane(field.lo), spec);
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
