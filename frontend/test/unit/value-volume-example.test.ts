/**
 * The baked value volume against the reference sampling and IDW on the example home's floors,
 * where the grid is as fine as the card sees it (0.1 m voxels).
 */
import { readFileSync } from 'node:fs';

import { describe, expect, it } from 'vitest';

import {
  decodeField,
  idw,
  sampleDistance,
  type DistanceAtlasSpec,
} from '../../src/distance-atlas.js';
import type { Bundle, Vec3 } from '../../src/home.js';
import { bakeValueVolume, distanceSet, sampleValueVolume } from '../../src/value-volume.js';
import { decodePng } from './png.js';

const dir = new URL('../../../custom_components/roomcanvas/example/', import.meta.url);
const bundle = JSON.parse(readFileSync(new URL('bundle.json', dir), 'utf8')) as Bundle;
const spec = bundle.distance_volumes as DistanceAtlasSpec;

function plane(ref: { image: string; channel: number }): Uint8Array {
  const result = decodePng(readFileSync(new URL(ref.image, dir))).planes[ref.channel];
  if (result === undefined) throw new Error(`no channel ${ref.channel} in ${ref.image}`);
  return result;
}

describe('value volume on the example home', () => {
  it('agrees with IDW over sampled distances on every room floor', () => {
    const ids = Object.keys(spec.fields);
    const fields = ids.map((id) => {
      const field = spec.fields[id];
      if (field === undefined) throw new Error(`no field ${id}`);
      return decodeField(spec, id, plane);
    });
    const set = distanceSet(spec, ids, fields);
    // A hot bedroom, a cold living room, the others in between, 4 °C outside.
    const values = ids.map((id, i) =>
      id === 'outside' ? 4 : id === 'bedroom' ? 26 : id === 'living' ? 16 : 18 + (i % 5),
    );
    const volume = bakeValueVolume(set, values, 2);
    let seed = 7;
    const random = (): number => (seed = (seed * 16807) % 2147483647) / 2147483647;
    const differences: number[] = [];
    let uncovered = 0;
    for (const room of bundle.rooms) {
      const level = bundle.levels.find((l) => l.id === room.level);
      if (level === undefined) continue;
      const xs = room.polygon.map((p) => p[0]);
      const ys = room.polygon.map((p) => p[1]);
      for (let n = 0; n < 150; n += 1) {
        const x = Math.min(...xs) + random() * (Math.max(...xs) - Math.min(...xs));
        const y = Math.min(...ys) + random() * (Math.max(...ys) - Math.min(...ys));
        // A floor point as the shader samples it: 0.75 voxel above the floor.
        const point: Vec3 = [x, level.elevation + 0.75 * spec.grid.voxel_size, -y];
        const reference = idw(
          ids.map((id, s) => ({
            value: values[s] ?? null,
            distance: sampleDistance(
              fields[s] ?? new Uint16Array(),
              spec,
              spec.fields[id]?.position ?? null,
              point,
            ),
          })),
          2,
        );
        const baked = sampleValueVolume(set, volume, point);
        if (reference === null) continue;
        if (baked === null) uncovered += 1;
        else differences.push(Math.abs(reference - baked));
      }
    }
    differences.sort((a, b) => a - b);
    const quantile = (q: number): number =>
      differences[Math.floor(q * (differences.length - 1))] ?? Infinity;
    // A floor point right in a room's corner may have no covered voxel around it: drawn grey.
    expect(uncovered).toBeLessThan(differences.length / 100);
    expect(differences.length).toBeGreaterThan(500);
    expect(quantile(0.5)).toBeLessThan(0.02);
    expect(quantile(0.95)).toBeLessThan(0.1);
    expect(quantile(1)).toBeLessThan(0.4);
  });
});
