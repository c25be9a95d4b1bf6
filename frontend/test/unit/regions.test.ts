import { describe, expect, it } from 'vitest';

import type { Vec3 } from '../../src/home.js';
import { MAX_REGION_ROOMS, roomRegions } from '../../src/regions.js';

type Point = readonly [number, number];

/** points_in_polygon of room_values.py for one point: the even-odd rule, edge by edge. */
function inside(x: number, y: number, polygon: readonly Point[]): boolean {
  let result = false;
  for (let c = 0; c < polygon.length; c += 1) {
    const [x1, y1] = polygon[c] ?? [0, 0];
    const [x2, y2] = polygon[(c + 1) % polygon.length] ?? [0, 0];
    const crosses = y1 > y !== y2 > y;
    const at = x1 + ((y - y1) * (x2 - x1)) / (y2 - y1);
    if (crosses && x < at) result = !result;
  }
  return result;
}

/** room_mask per voxel, for every room in order: the first room a voxel is in. */
function reference(
  grid: { dims: Vec3; origin: Vec3; voxel_size: number },
  rooms: readonly { polygon: readonly Point[]; level: string }[],
  levels: readonly { id: string; elevation: number; height: number }[],
): Uint8Array {
  const [nx, ny, nz] = grid.dims;
  const [ox, oy, oz] = grid.origin;
  const s = grid.voxel_size;
  const out = new Uint8Array(nx * ny * nz);
  for (let k = 0; k < nz; k += 1) {
    for (let j = 0; j < ny; j += 1) {
      for (let i = 0; i < nx; i += 1) {
        const X = ox + (i + 0.5) * s;
        const Y = oy + (j + 0.5) * s;
        const Z = oz + (k + 0.5) * s;
        const index = rooms.findIndex((room) => {
          const level = levels.find((l) => l.id === room.level);
          if (level === undefined) return false;
          const inHeight = Y > level.elevation && Y < level.elevation + level.height;
          return inHeight && inside(X, -Z, room.polygon);
        });
        out[(k * ny + j) * nx + i] = index + 1;
      }
    }
  }
  return out;
}

// 0.5 m voxels, centres at x = 0.25, 0.75, …; y = 0, 0.5, …, 5.5 (exactly on the floors at 0 and
// 2.5 and on the ceiling 2.5 + 2.5); z = 0.25, 0.75, … (plan y = −z).
const grid = { dims: [8, 12, 7] as Vec3, origin: [0, -0.25, 0] as Vec3, voxel_size: 0.5 };
const levels = [
  { id: 'ground', elevation: 0, height: 2.5 },
  { id: 'upper', elevation: 2.5, height: 2.5 },
];
// An L: 3 m along x at the top (plan y 0 … −1.5), then 1.5 m wide down to plan y −3.5. Corners
// on voxel centres' coordinates, so rows and columns run exactly along edges and through corners.
const ell: Point[] = [
  [0.25, -0.25],
  [3.25, -0.25],
  [3.25, -1.25],
  [1.75, -1.25],
  [1.75, -3.25],
  [0.25, -3.25],
];
const rooms = [
  { polygon: ell, level: 'ground' },
  // Overlaps the L's foot: the L wins there.
  {
    polygon: [
      [1, -1],
      [3.9, -1],
      [3.9, -3.4],
      [1, -3.4],
    ] as Point[],
    level: 'ground',
  },
  {
    polygon: [
      [0, 0],
      [4, 0],
      [2, -3.6],
    ] as Point[],
    level: 'upper',
  },
  {
    polygon: [
      [0, 0],
      [1, 0],
      [1, -1],
    ] as Point[],
    level: 'attic',
  },
];

describe('room regions', () => {
  const regions = roomRegions(grid, rooms, levels);
  const [nx, ny] = grid.dims;
  const at = (i: number, j: number, k: number): number => regions[(k * ny + j) * nx + i] ?? -1;

  it('matches the per-voxel room_mask rule, first room first', () => {
    expect(Array.from(regions)).toEqual(Array.from(reference(grid, rooms, levels)));
    const counts = [0, 1, 2, 3, 4].map((r) => regions.filter((x) => x === r).length);
    for (const r of [1, 2, 3]) expect(counts[r]).toBeGreaterThan(0);
    // A room on an unknown level has no voxels.
    expect(counts[4]).toBe(0);
  });

  it('puts the L’s voxels in the L, by the even-odd rule at its edges', () => {
    // Plan point (0.75, −0.75): inside the L's top bar; (2.75, −2.75) outside the L, in room 2.
    expect(at(1, 2, 1)).toBe(1);
    expect(at(5, 2, 5)).toBe(2);
    // (1.25, −2.75) in the L's foot, which room 2 overlaps: the L wins.
    expect(at(2, 2, 5)).toBe(1);
    // Centres exactly on an edge: x < at counts the edges right of a point, so on the left edge
    // x = 0.25 it is in, on the right edge x = 3.25 out.
    expect(at(0, 2, 1)).toBe(1);
    expect(at(6, 2, 1)).toBe(0);
    // Rows exactly on an edge: (y1 > y) != (y2 > y) counts an edge's lower corner, not its upper
    // one, so the row on the top edge (plan y −0.25) is out, the one on the bottom edge (−3.25) in.
    expect(at(1, 2, 0)).toBe(0);
    expect(at(1, 2, 6)).toBe(1);
  });

  it('leaves out voxels exactly on a floor or a ceiling', () => {
    // y = 0: the ground floor; y = 2.5: the ground's ceiling and the upper floor; y = 5: the
    // upper ceiling.
    for (const [j, region] of [
      [0, 0],
      [1, 1],
      [4, 1],
      [5, 0],
      [6, 3],
      [9, 3],
      [10, 0],
      [11, 0],
    ] as const) {
      expect(at(1, j, 1)).toBe(region);
    }
  });

  it('matches the rule on random polygons over an unaligned grid', () => {
    let state = 17;
    const next = (): number => {
      state = (state * 1103515245 + 12345) % 2147483648;
      return state / 2147483648;
    };
    const unaligned = {
      dims: [23, 9, 19] as Vec3,
      origin: [-0.37, -0.11, -0.6] as Vec3,
      voxel_size: 0.2,
    };
    const shapes = Array.from({ length: 6 }, (_, r) => ({
      // Star-like polygons, some self-intersecting (the even-odd rule decides).
      polygon: Array.from({ length: 5 + r }, (_, c): Point => {
        const angle = (c * (r % 2 === 0 ? 2 : 3) * 2 * Math.PI) / (5 + r);
        const radius = 0.5 + 1.5 * next();
        return [2 + radius * Math.cos(angle), -1.8 + radius * Math.sin(angle)];
      }),
      level: r % 2 === 0 ? 'ground' : 'upper',
    }));
    const split = [
      { id: 'ground', elevation: 0, height: 0.9 },
      { id: 'upper', elevation: 0.9, height: 0.7 },
    ];
    const regions = roomRegions(unaligned, shapes, split);
    expect(Array.from(regions)).toEqual(Array.from(reference(unaligned, shapes, split)));
    expect(new Set(regions).size).toBeGreaterThan(4);
  });

  it('refuses more rooms than regions fit a byte', () => {
    const many = Array.from({ length: MAX_REGION_ROOMS + 1 }, () => ({
      polygon: ell,
      level: 'ground',
    }));
    expect(() => roomRegions(grid, many, levels)).toThrow(/at most 254 rooms/);
    const most = roomRegions(grid, many.slice(0, MAX_REGION_ROOMS), levels);
    expect(Math.max(...most)).toBe(1);
  });
});
