import { readFileSync } from 'node:fs';

import { describe, expect, it } from 'vitest';

import { decodeField, type DistanceAtlasSpec } from '../../src/distance-atlas.js';
import {
  ShareBake,
  bakeShareVolume,
  distanceSet,
  fromHalf,
  voxelValue,
  type ShareStep,
} from '../../src/value-volume.js';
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
  return decodeField(plane(field.hi), plane(field.lo), spec);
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
