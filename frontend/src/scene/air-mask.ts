/** Where the volume view shows air: the rooms' boundary volumes, cut like the walls. */
import type { DistanceAtlasSpec } from '../distance-atlas.js';
import type { Bundle } from '../home.js';
import { pointInPolygon } from './geometry.js';

/** The top of a level's shown air: its ceiling, or the wall cut where the walls are cut lower. */
export function airTop(level: { elevation: number; height: number }, wallHeight: number): number {
  return level.elevation + Math.min(level.height, wallHeight);
}

/**
 * 1 for the atlas voxels whose centre lies in a room's boundary volume (its outline from the
 * floor to the ceiling, or to the wall cut when the walls are cut lower: the air above the cut
 * is cut away with the walls), 0 elsewhere: walls, slabs and the outdoors get no fog.
 */
export function roomMask(
  bundle: Bundle,
  spec: DistanceAtlasSpec,
  wallHeight = Infinity,
): Uint8Array {
  const [nx, ny, nz] = spec.grid.dims;
  const [ox, oy, oz] = spec.grid.origin;
  const step = spec.grid.voxel_size;
  const mask = new Uint8Array(nx * ny * nz);
  for (const room of bundle.rooms) {
    const level = bundle.levels.find((l) => l.id === room.level);
    if (level === undefined) continue;
    const xs = room.polygon.map((p) => p[0]);
    const ys = room.polygon.map((p) => p[1]);
    const i0 = Math.max(0, Math.floor((Math.min(...xs) - ox) / step));
    const i1 = Math.min(nx - 1, Math.ceil((Math.max(...xs) - ox) / step));
    // Plan y is -Z.
    const k0 = Math.max(0, Math.floor((-Math.max(...ys) - oz) / step));
    const k1 = Math.min(nz - 1, Math.ceil((-Math.min(...ys) - oz) / step));
    const j0 = Math.max(0, Math.floor((level.elevation - oy) / step));
    const top = airTop(level, wallHeight);
    const j1 = Math.min(ny - 1, Math.ceil((top - oy) / step));
    for (let k = k0; k <= k1; k += 1) {
      const planY = -(oz + (k + 0.5) * step);
      for (let i = i0; i <= i1; i += 1) {
        if (!pointInPolygon(ox + (i + 0.5) * step, planY, room.polygon)) continue;
        for (let j = j0; j <= j1; j += 1) {
          const y = oy + (j + 0.5) * step;
          if (y > level.elevation && y < top) {
            mask[(k * ny + j) * nx + i] = 255;
          }
        }
      }
    }
  }
  return mask;
}
