import { readFileSync } from 'node:fs';

import { describe, expect, it } from 'vitest';

import type { DistanceAtlasSpec } from '../../src/distance-atlas.js';
import type { Bundle } from '../../src/home.js';
import { roomMask } from '../../src/scene/air-mask.js';
import { depthToViewZ, unpackDepth } from '../../src/scene/depth-pass.js';

const bundle = JSON.parse(
  readFileSync(
    new URL('../../../custom_components/roomcanvas/example/bundle.json', import.meta.url),
    'utf8',
  ),
) as Bundle;
const spec = bundle.distance_volumes as DistanceAtlasSpec;

/** The mask at a point in bundle axes (the voxel containing it). */
function maskAt(mask: Uint8Array, [x, y, z]: [number, number, number]): number {
  const [nx, ny] = spec.grid.dims;
  const [ox, oy, oz] = spec.grid.origin;
  const s = spec.grid.voxel_size;
  const i = Math.floor((x - ox) / s);
  const j = Math.floor((y - oy) / s);
  const k = Math.floor((z - oz) / s);
  return mask[(k * ny + j) * nx + i] ?? -1;
}

describe('the volume view’s room mask', () => {
  const mask = roomMask(bundle, spec);
  const floor = bundle.levels[0]?.elevation ?? 0;

  it('is set in the rooms’ air, from floor to ceiling', () => {
    // Bedroom (plan 0..4 × 0..4.4), living room, kitchen; plan y is -Z.
    expect(maskAt(mask, [2.03, floor + 1.23, -2.03])).toBe(255);
    expect(maskAt(mask, [8.03, floor + 0.23, -1.53])).toBe(255);
    expect(maskAt(mask, [11.03, floor + 2.53, -6.03])).toBe(255);
  });

  it('is clear outdoors, under the floor and above the ceiling', () => {
    expect(maskAt(mask, [-0.33, floor + 1.23, -2.03])).toBe(0);
    expect(maskAt(mask, [2.03, floor - 0.17, -2.03])).toBe(0);
    expect(maskAt(mask, [2.03, floor + 2.93, -2.03])).toBe(0);
    // The notch north of the hall (plan 7.2..9.8 × 6.8..8.6) is outside the flat.
    expect(maskAt(mask, [8.53, floor + 1.23, -7.73])).toBe(0);
  });

  it('covers about the rooms’ volume', () => {
    const filled = mask.filter((v) => v === 255).length * spec.grid.voxel_size ** 3;
    // The bundle gives each room's volume (area × height) next to the fields the card reads.
    const volume = bundle.rooms.reduce(
      (sum, room) => sum + (room as unknown as { volume_m3: number }).volume_m3,
      0,
    );
    expect(filled / volume).toBeGreaterThan(0.93);
    expect(filled / volume).toBeLessThan(1.07);
  });
});

describe('the room mask under a wall cut', () => {
  const floor = bundle.levels[0]?.elevation ?? 0;
  const cut = roomMask(bundle, spec, 1.4);

  it('keeps the air below the cut and clears the air above it, as the walls', () => {
    expect(maskAt(cut, [2.03, floor + 0.23, -2.03])).toBe(255);
    expect(maskAt(cut, [2.03, floor + 1.23, -2.03])).toBe(255);
    expect(maskAt(cut, [2.03, floor + 1.53, -2.03])).toBe(0);
    expect(maskAt(cut, [11.03, floor + 2.53, -6.03])).toBe(0);
  });

  it('is the whole air when the walls are not cut below the ceiling', () => {
    expect(roomMask(bundle, spec, 10)).toEqual(roomMask(bundle, spec));
  });

  it('gives the shown air its share of the rooms’ volume', () => {
    const full = roomMask(bundle, spec).filter((v) => v === 255).length;
    const shown = cut.filter((v) => v === 255).length;
    const height = bundle.levels[0]?.height ?? 2.6;
    expect(shown / full).toBeGreaterThan((1.4 / height) * 0.9);
    expect(shown / full).toBeLessThan((1.4 / height) * 1.1);
  });
});

describe('packed depth', () => {
  it('undoes three’s packDepthToRGBA to within a byte step of the last channel', () => {
    for (const depth of [0, 0.25, 0.5, 0.987654, 0.99999]) {
      // packDepthToRGBA: successive base-256 digits of depth · 255/256 (packing.glsl).
      let rest = depth * (256 / 255) * 255;
      const bytes: number[] = [];
      for (let c = 0; c < 3; c += 1) {
        const byte = Math.min(255, Math.floor(rest));
        bytes.push(byte);
        rest = (rest - byte) * 256;
      }
      bytes.push(Math.min(255, Math.round(rest)));
      const [r = 0, g = 0, b = 0, a = 0] = bytes;
      expect(Math.abs(unpackDepth(r, g, b, a) - depth)).toBeLessThan(1e-6);
    }
    expect(unpackDepth(255, 255, 255, 255)).toBeGreaterThan(0.99999);
  });

  it('turns window depth into view distance', () => {
    expect(depthToViewZ(0, 0.5, 50)).toBeCloseTo(-0.5, 10);
    expect(depthToViewZ(1, 0.5, 50)).toBeCloseTo(-50, 10);
  });
});
