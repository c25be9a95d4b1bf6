/**
 * The shared boundary vectors (tests/vectors/boundaries.json, written by the integration's
 * code): from what the integration pushes, the card's field must be the integration's to
 * 0.01 K at every sampled voxel, its regions the integration's room masks, and history's
 * boundary rule the integration's.
 */
import { readFileSync } from 'node:fs';

import { describe, expect, it } from 'vitest';

import { roomBoundary, type BoundaryRule } from '../../src/live.js';
import { regionSources, roomRegions } from '../../src/regions.js';
import { voxelValue, type DistanceSet, type RegionTable } from '../../src/value-volume.js';

interface Vectors {
  document: {
    levels: { id: string; elevation: number; height: number }[];
    rooms: { id: string; level: string; outdoor: boolean; polygon: [number, number][] }[];
    sensors: { sensor: string; outdoor: boolean; room?: string }[];
  };
  grid: { dims: [number, number, number]; origin: [number, number, number]; voxel_size: number };
  fields: Record<string, number[]>;
  regions: number[];
  power: number;
  cases: {
    name: string;
    quantity: string;
    rule: 'boundary' | 'outdoor';
    unit: string;
    boundaries: BoundaryRule;
    open: Record<string, boolean>;
    live: {
      sensors: Record<string, { value: number | null; problem: string | null }>;
      rooms: Record<
        string,
        { value: number | null; boundary: number | null; boundary_gain: number }
      >;
      outdoor: number | null;
    };
    voxels: number[];
    expected: (number | null)[];
  }[];
}

const vectors = JSON.parse(
  readFileSync(new URL('../../../tests/vectors/boundaries.json', import.meta.url), 'utf8'),
) as Vectors;

const sensorIds = vectors.document.sensors.map((s) => s.sensor);
const ids = [...sensorIds, 'outside'];

function distanceSet(): DistanceSet {
  const [nx, ny, nz] = vectors.grid.dims;
  const voxels = nx * ny * nz;
  const raw = new Uint16Array(voxels * ids.length);
  ids.forEach((id, s) => {
    const field = vectors.fields[id] ?? [];
    for (let v = 0; v < voxels; v += 1) raw[v * ids.length + s] = field[v] ?? 65535;
  });
  return {
    dims: vectors.grid.dims,
    origin: vectors.grid.origin,
    voxelSize: vectors.grid.voxel_size,
    unit: 0.001,
    unreachable: 65535,
    ids,
    raw,
  };
}

describe('the sources of each region', () => {
  const rooms = [
    { id: 'west', outdoor: false },
    { id: 'east', outdoor: false },
    { id: 'balcony', outdoor: true },
  ];
  const sensors = [
    { sensor: 'w', outdoor: false, room: 'west' },
    { sensor: 'e', outdoor: false, room: 'east' },
    { sensor: 'b', outdoor: true, room: 'balcony' },
    { sensor: 'loose', outdoor: false },
  ];
  const columns = ['w', 'e', 'b', 'loose', 'outside'];
  const gainsOf = (rule: 'boundary' | 'outdoor'): number[][] => {
    const { count, gains } = regionSources(rooms, sensors, columns, 'outside', rule, {}, 4, 0.5);
    return Array.from({ length: count }, (_, r) =>
      Array.from(gains.subarray(r * columns.length, (r + 1) * columns.length)),
    );
  };

  it('weigh a sensor of another room at the other-room gain, in full off every room', () => {
    expect(gainsOf('boundary')).toEqual([
      [1, 1, 0, 1, 0], // off every room: the indoor sensors in full
      [1, 0.5, 0, 1, 0], // west: its own sensor in full, the east's at half
      [0.5, 1, 0, 1, 0], // east
      [0, 0, 1, 0, 0], // the balcony: its outdoor sensor only
    ]);
  });

  it("weigh every sensor in full everywhere by the paper's rule", () => {
    for (const region of gainsOf('outdoor')) expect(region.slice(0, 4)).toEqual([1, 1, 1, 1]);
  });
});

describe('the boundary vectors', () => {
  const regions = roomRegions(vectors.grid, vectors.document.rooms, vectors.document.levels);

  it('put every voxel in the room the integration puts it in', () => {
    expect(Array.from(regions)).toEqual(vectors.regions);
  });

  const set = distanceSet();
  for (const vector of vectors.cases) {
    it(`give the integration's field: ${vector.name}`, () => {
      const boundaries: Record<string, { value: number; gain: number } | null> = {};
      for (const [room, value] of Object.entries(vector.live.rooms)) {
        boundaries[room] =
          value.boundary === null ? null : { value: value.boundary, gain: value.boundary_gain };
      }
      const sources = regionSources(
        vectors.document.rooms,
        vectors.document.sensors,
        ids,
        'outside',
        vector.rule,
        boundaries,
        vector.live.outdoor,
        vector.boundaries.other_room_gain,
      );
      const table: RegionTable = {
        regions,
        count: sources.count,
        gains: sources.gains,
        boundary: sources.boundary,
      };
      const values = [...sensorIds.map((id) => vector.live.sensors[id]?.value ?? null), null];
      vector.voxels.forEach((voxel, i) => {
        const expected = vector.expected[i] ?? null;
        const value = voxelValue(set, voxel, values, vectors.power, table, sources.values);
        if (expected === null) expect(value).toBeNull();
        else expect(Math.abs((value ?? NaN) - expected)).toBeLessThan(0.01);
      });
    });

    it(`replay history by the integration's rule: ${vector.name}`, () => {
      for (const room of vectors.document.rooms) {
        const live = vector.live.rooms[room.id];
        if (live === undefined) continue;
        // The room's window sensor: on while any of its openings is open.
        const open = (vector.boundaries.rooms[room.id]?.openings ?? []).some(
          (id) => vector.open[id] === true,
        );
        const replayed = roomBoundary(
          vector.boundaries,
          room,
          vector.quantity,
          live.value,
          vector.live.outdoor,
          open,
        );
        if (live.boundary === null) {
          expect(replayed).toBeNull();
        } else {
          expect(Math.abs((replayed?.value ?? NaN) - live.boundary)).toBeLessThan(0.01);
          expect(replayed?.gain).toBe(live.boundary_gain);
        }
      }
    });
  }
});
