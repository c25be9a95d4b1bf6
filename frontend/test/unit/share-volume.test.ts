import { readFileSync } from 'node:fs';

import { describe, expect, it } from 'vitest';

import { decodeField, type DistanceAtlasSpec } from '../../src/distance-atlas.js';
import { ShareBake, bakeShareVolume, type ShareStep } from '../../src/share-volume.js';
import { fromHalf } from '../../src/half-float.js';
import { distanceSet, voxelValue, type RegionTable } from '../../src/value-volume.js';
import { decodePng } from './png.js';

interface Vectors {
  distances: DistanceAtlasSpec;
  images: Record<string, string>;
  source_order: string[];
}

const vectors = JSON.parse(
  readFileSync(new URL('../../../tests/vectors/distance_atlas.json', import.meta.url), 'utf8'),
) as Vectors;
const spec = vectors.distances;
const ids = vectors.source_order;
const fields = ids.map((id) => {
  const field = spec.fields[id];
  if (field === undefined) throw new Error(`no field ${id}`);
  const plane = (ref: { image: string; channel: number }): Uint8Array => {
    const p = decodePng(Buffer.from(vectors.images[ref.image] ?? '', 'base64')).planes[ref.channel];
    if (p === undefined) throw new Error(`no channel ${ref.channel}`);
    return p;
  };
  return decodeField(spec, id, plane);
});
const set = distanceSet(spec, ids, fields);
const voxels = spec.grid.dims[0] * spec.grid.dims[1] * spec.grid.dims[2];

/** Steps whose values sweep every source through a range, one source missing now and then. */
function sweep(count: number): ShareStep[] {
  return Array.from({ length: count }, (_, t) => ({
    length: 600 + 300 * (t % 3),
    values: ids.map((_, s) => (t % 5 === s % 5 && s > 0 ? null : 17 + ((t * 7 + s * 3) % 11))),
  }));
}

describe('the threshold view’s share volume', () => {
  it('gives every voxel the share of time its interpolated value was above the threshold', () => {
    const steps = sweep(12);
    const threshold = 21.5;
    const { texels, reference } = bakeShareVolume(set, steps, threshold, false, 2);
    expect(reference).toBe(0);
    let checked = 0;
    for (let v = 0; v < voxels; v += 1) {
      // Independently: the IDW value at this voxel per step, then the time-weighted share.
      let known = 0;
      let over = 0;
      for (const step of steps) {
        const value = voxelValue(set, v, step.values, 2);
        if (value === null) continue;
        known += step.length;
        if (value > threshold) over += step.length;
      }
      const covered = fromHalf(texels[v * 2 + 1] ?? 0);
      if (known === 0) {
        expect(covered).toBe(0);
        continue;
      }
      expect(covered).toBe(1);
      // Half floats keep about three decimal digits.
      expect(fromHalf(texels[v * 2] ?? 0)).toBeCloseTo(over / known, 3);
      checked += 1;
    }
    expect(checked).toBeGreaterThan(voxels / 4);
  });

  it('counts the time below the threshold with `below`, and only strictly below', () => {
    const steps = sweep(6);
    const above = bakeShareVolume(set, steps, 21, false, 2).texels;
    const below = bakeShareVolume(set, steps, 21, true, 2).texels;
    let some = 0;
    for (let v = 0; v < voxels; v += 11) {
      if (fromHalf(above[v * 2 + 1] ?? 0) === 0) continue;
      const a = fromHalf(above[v * 2] ?? 0);
      const b = fromHalf(below[v * 2] ?? 0);
      // Time exactly at the threshold is neither above nor below it.
      expect(a + b).toBeLessThanOrEqual(1.001);
      if (a > 0 && b > 0) some += 1;
    }
    expect(some).toBeGreaterThan(0);
  });

  it('leaves voxels no source reaches, and steps without any value, uncovered', () => {
    const none: ShareStep[] = [{ length: 3600, values: ids.map(() => null) }];
    const { texels } = bakeShareVolume(set, none, 20, false, 2);
    expect(texels.every((t) => t === 0)).toBe(true);
  });

  it('bakes the same volume in slices as at once', () => {
    const steps = sweep(9);
    const whole = bakeShareVolume(set, steps, 20.5, true, 2).texels;
    const bake = new ShareBake(set, steps, 20.5, true, 2);
    let slices = 0;
    while (!bake.run(7)) slices += 1;
    expect(slices).toBeGreaterThan(3);
    expect(bake.done).toBe(true);
    expect(Array.from(bake.texels)).toEqual(Array.from(whole));
  });
});

describe('the share volume with regions', () => {
  const boundary = ids.indexOf('outside');
  const regionCount = 3;
  // Regions in slabs along x; per region some sources left out, some weakened.
  const regions = Uint8Array.from({ length: voxels }, (_, v) => (v % spec.grid.dims[0]) % 3);
  const gains = Float32Array.from({ length: regionCount * ids.length }, (_, index) => {
    const region = Math.floor(index / ids.length);
    const s = index % ids.length;
    if (s === boundary) return [1, 0.02, 0][region] ?? 0;
    return (s + region) % 3 === 0 ? 0 : (s + region) % 3 === 1 ? 1 : 0.3;
  });
  const table: RegionTable = { regions, count: regionCount, gains, boundary };

  /** Steps as `sweep`, with the boundary's value per region (now and then none in one). */
  function regionSweep(count: number): ShareStep[] {
    return sweep(count).map((step, t) => ({
      ...step,
      boundaryValues: [5 + (t % 4) * 6, t % 3 === 1 ? null : 12 + t, t % 2 === 0 ? NaN : 30],
    }));
  }

  /** The value at a voxel straight from the rule (gain · d^-power, exact sources as a mean). */
  function reference(v: number, step: ShareStep): number | null {
    const n = ids.length;
    const region = regions[v] ?? 0;
    let exactCount = 0;
    let exactSum = 0;
    let total = 0;
    let sum = 0;
    for (let s = 0; s < n; s += 1) {
      const value = s === boundary ? step.boundaryValues?.[region] : step.values[s];
      const gain = gains[region * n + s] ?? 0;
      const raw = set.raw[v * n + s] ?? set.unreachable;
      if (value === null || value === undefined || Number.isNaN(value)) continue;
      if (gain === 0 || raw === set.unreachable) continue;
      const d = raw * set.unit;
      if (d <= 1e-9) {
        exactCount += 1;
        exactSum += value;
      } else {
        total += gain / d ** 2;
        sum += (gain / d ** 2) * value;
      }
    }
    if (exactCount > 0) return exactSum / exactCount;
    return total > 0 ? sum / total : null;
  }

  it('gives every voxel its share with the region’s gains and boundary values', () => {
    const steps = regionSweep(12);
    // Thresholds no step's value is at (rounding could put such a value on either side).
    for (const [threshold, below] of [
      [19.37, false],
      [22.21, true],
    ] as const) {
      const { texels } = bakeShareVolume(set, steps, threshold, below, 2, undefined, table);
      let checked = 0;
      for (let v = 0; v < voxels; v += 1) {
        let known = 0;
        let over = 0;
        for (const step of steps) {
          const value = reference(v, step);
          if (value === null) continue;
          known += step.length;
          if (below ? value < threshold : value > threshold) over += step.length;
        }
        const covered = fromHalf(texels[v * 2 + 1] ?? 0);
        if (known === 0) {
          expect(covered).toBe(0);
          continue;
        }
        expect(covered).toBe(1);
        expect(fromHalf(texels[v * 2] ?? 0)).toBeCloseTo(over / known, 3);
        checked += 1;
      }
      expect(checked).toBeGreaterThan(voxels / 4);
    }
  });

  it('matches voxelValue per step, bakes the same in slices, and ignores boundary values without a table', () => {
    const steps = regionSweep(7);
    for (let v = 0; v < voxels; v += 5) {
      for (const step of steps) {
        const expected = reference(v, step);
        const value = voxelValue(set, v, step.values, 2, table, step.boundaryValues);
        if (expected === null) expect(value).toBeNull();
        else expect(value).toBeCloseTo(expected, 9);
      }
    }
    const whole = bakeShareVolume(set, steps, 21, false, 2, undefined, table).texels;
    const bake = new ShareBake(set, steps, 21, false, 2, undefined, table);
    while (!bake.run(13));
    expect(Array.from(bake.texels)).toEqual(Array.from(whole));
    const plain = bakeShareVolume(set, sweep(7), 21, false, 2).texels;
    expect(Array.from(bakeShareVolume(set, steps, 21, false, 2).texels)).toEqual(Array.from(plain));
  });
});
