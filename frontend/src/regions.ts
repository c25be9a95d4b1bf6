/**
 * The region of every voxel of the distance grid: which room's air it is in, if any, decided
 * exactly as the integration's `room_mask` (custom_components/roomcanvas/room_values.py) does, so
 * the card and the integration agree on every voxel. Bundle axes: X = plan x, Y up, Z = −plan y.
 */
import type { Vec3 } from './home.js';

/** At most this many rooms get a region of their own (region values are bytes, 0 = no room). */
export const MAX_REGION_ROOMS = 254;

/**
 * Region per voxel, voxel = (k · ny + j) · nx + i: 0 = no room, 1 + r = `rooms[r]`. A voxel is in
 * a room when its centre's plan point lies inside the room's polygon (even-odd rule) and its
 * height strictly between the room's level's floor and ceiling (elevation, elevation + height);
 * where rooms overlap, the first one wins. A room whose level is not in `levels` has no voxels.
 * Throws beyond `MAX_REGION_ROOMS` rooms.
 */
export function roomRegions(
  grid: { dims: Vec3; origin: Vec3; voxel_size: number },
  rooms: readonly { polygon: readonly (readonly [number, number])[]; level: string }[],
  levels: readonly { id: string; elevation: number; height: number }[],
): Uint8Array {
  if (rooms.length > MAX_REGION_ROOMS)
    throw new Error(
      `at most ${MAX_REGION_ROOMS} rooms can have a region of their own, not ${rooms.length}.`,
    );
  const [nx, ny, nz] = grid.dims;
  const [ox, oy, oz] = grid.origin;
  const size = grid.voxel_size;
  const out = new Uint8Array(nx * ny * nz);
  // Voxel centres along each axis, computed as room_mask does (origin + (index + 0.5) · size).
  const xs = Float64Array.from({ length: nx }, (_, i) => ox + (i + 0.5) * size);
  const ys = Float64Array.from({ length: ny }, (_, j) => oy + (j + 0.5) * size);
  const planYs = Float64Array.from({ length: nz }, (_, k) => -(oz + (k + 0.5) * size));
  const levelById = new Map(levels.map((level) => [level.id, level]));
  const crossings: number[] = [];
  rooms.forEach((room, index) => {
    const level = levelById.get(room.level);
    if (level === undefined) return;
    const floor = level.elevation;
    const ceiling = floor + level.height;
    const layers: number[] = [];
    for (let j = 0; j < ny; j += 1) {
      const y = ys[j] ?? NaN;
      if (y > floor && y < ceiling) layers.push(j);
    }
    if (layers.length === 0) return;
    const { polygon } = room;
    const corners = polygon.length;
    const region = index + 1;
    for (let k = 0; k < nz; k += 1) {
      const y = planYs[k] ?? NaN;
      // The even-odd test of points_in_polygon for a whole row of plan points at this y: each
      // edge the row crosses flips "inside" for the points left of the crossing (x < at).
      crossings.length = 0;
      for (let c = 0; c < corners; c += 1) {
        const [x1, y1] = polygon[c] ?? [0, 0];
        const [x2, y2] = polygon[(c + 1) % corners] ?? [0, 0];
        if (y1 > y === y2 > y) continue;
        const at = x1 + ((y - y1) * (x2 - x1)) / (y2 - y1);
        // x < NaN is false for every x: such an edge flips nothing.
        if (!Number.isNaN(at)) crossings.push(at);
      }
      if (crossings.length === 0) continue;
      crossings.sort((a, b) => a - b);
      // With x increasing along the row, `left` counts the crossings at or left of x; the point
      // is inside when the number right of it (x < at) is odd.
      let left = 0;
      for (let i = 0; i < nx; i += 1) {
        const x = xs[i] ?? NaN;
        while (left < crossings.length && !(x < (crossings[left] ?? NaN))) left += 1;
        if ((crossings.length - left) % 2 === 0) continue;
        for (const j of layers) {
          const voxel = (k * ny + j) * nx + i;
          if (out[voxel] === 0) out[voxel] = region;
        }
      }
    }
  });
  return out;
}

/** What a room's openings to outside add to its field (see live.ts). */
export interface RegionBoundary {
  value: number;
  gain: number;
}

/**
 * Which sources reach each region and how strongly, and the outside field's value per region,
 * by the integration's rule (its `RoomAggregator`): a room's openings to outside are its
 * boundary, at the room's boundary value and gain; indoor sensors reach indoor rooms and the
 * voxels off every room, outdoor sensors outdoor rooms only, a sensor placed in a room weighs
 * `otherRoomGain` in every other room (in full off every room), and off every room the outside
 * field adds nothing — by the paper's rule (`outdoor`) every source reaches everywhere in full,
 * with the outdoor value off the rooms. Regions as `roomRegions`'.
 *
 * `gains[region * ids.length + s]` is source `s`'s weight gain there (0: left out); `values`
 * holds the outside field's value per region (null: none); `boundary` is its column (-1: none).
 */
export function regionSources(
  rooms: readonly { id: string; outdoor: boolean }[],
  sensors: readonly { sensor: string; outdoor: boolean; room?: string | undefined }[],
  ids: readonly string[],
  outsideId: string,
  rule: 'boundary' | 'outdoor',
  boundaries: Readonly<Record<string, RegionBoundary | null | undefined>>,
  outdoor: number | null,
  otherRoomGain: number,
): { count: number; gains: Float32Array; values: (number | null)[]; boundary: number } {
  const paper = rule === 'outdoor';
  const outdoorSensors = new Set(sensors.filter((s) => s.outdoor).map((s) => s.sensor));
  const sensorRoom = new Map(sensors.map((s) => [s.sensor, s.room]));
  const count = rooms.length + 1;
  const gains = new Float32Array(count * ids.length);
  const values: (number | null)[] = [];
  for (let r = 0; r < count; r += 1) {
    const room = r === 0 ? undefined : rooms[r - 1];
    const boundary = room === undefined ? null : (boundaries[room.id] ?? null);
    values.push(room === undefined ? (paper ? outdoor : null) : (boundary?.value ?? null));
    ids.forEach((id, s) => {
      let gain = 1;
      if (id === outsideId) {
        gain = room === undefined ? (paper ? 1 : 0) : (boundary?.gain ?? 0);
      } else if (!paper) {
        const outdoorRoom = room?.outdoor === true;
        const own = sensorRoom.get(id);
        if (room === undefined) gain = outdoorSensors.has(id) ? 0 : 1;
        else if (outdoorSensors.has(id) !== outdoorRoom) gain = 0;
        else if (own !== undefined && own !== room.id) gain = otherRoomGain;
      }
      gains[r * ids.length + s] = gain;
    });
  }
  return { count, gains, values, boundary: ids.indexOf(outsideId) };
}
