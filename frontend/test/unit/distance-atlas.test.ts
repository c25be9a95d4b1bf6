import { readFileSync } from 'node:fs';

import { describe, expect, it } from 'vitest';

import {
  decodeField,
  idw,
  sampleDistance,
  toHalf,
  type DistanceAtlasSpec,
} from '../../src/distance-atlas.js';
import { isReadableAtlas, type Vec3 } from '../../src/home.js';
import { decodePng } from './png.js';

interface Vectors {
  distances: DistanceAtlasSpec;
  images: Record<string, string>;
  decoded: Record<string, number[]>;
  points: Vec3[];
  sampled_distances: Record<string, (number | null)[]>;
  source_order: string[];
  cases: {
    name: string;
    sensors: Record<string, number | null>;
    outdoor: number | null;
    power: number;
    expected: (number | null)[];
  }[];
}

const vectors = JSON.parse(
  readFileSync(new URL('../../../tests/vectors/distance_atlas.json', import.meta.url), 'utf8'),
) as Vectors;
const spec = vectors.distances;

function plane(ref: { image: string; channel: number }): Uint8Array {
  const png = Buffer.from(vectors.images[ref.image] ?? '', 'base64');
  const decoded = decodePng(png);
  const result = decoded.planes[ref.channel];
  if (result === undefined) throw new Error(`no channel ${ref.channel}`);
  return result;
}

const volumes = Object.fromEntries(
  Object.entries(spec.fields).map(([id, field]) => [
    id,
    decodeField(plane(field.hi), plane(field.lo), spec),
  ]),
);

describe('distance atlases (shared vectors)', () => {
  it('reads the vectors’ atlas section', () => {
    expect(isReadableAtlas(spec)).toBe(true);
    expect(isReadableAtlas({ ...spec, version: 2 })).toBe(false);
  });

  it.each(Object.keys(spec.fields))('decodes field %s bit for bit', (id) => {
    expect(Array.from(volumes[id] ?? [])).toEqual(vectors.decoded[id]);
  });

  it.each(Object.keys(spec.fields))('samples field %s like the reference (to 1 µm)', (id) => {
    const position = spec.fields[id]?.position ?? null;
    const expected = vectors.sampled_distances[id] ?? [];
    vectors.points.forEach((point, i) => {
      const got = sampleDistance(volumes[id] ?? new Uint16Array(), spec, position, point);
      const want = expected[i] ?? null;
      if (want === null) expect(got).toBeNull();
      else expect(got).toBeCloseTo(want, 6);
    });
  });

  it.each(vectors.cases.map((c) => [c.name, c] as const))(
    'interpolates: %s (within 0.01 K)',
    (_name, c) => {
      vectors.points.forEach((point, i) => {
        const sources = vectors.source_order.map((id) => ({
          value: id === 'outside' ? c.outdoor : (c.sensors[id] ?? null),
          distance: sampleDistance(
            volumes[id] ?? new Uint16Array(),
            spec,
            spec.fields[id]?.position ?? null,
            point,
          ),
        }));
        const got = idw(sources, c.power);
        const want = c.expected[i] ?? null;
        if (want === null) expect(got).toBeNull();
        else expect(Math.abs((got ?? NaN) - want)).toBeLessThan(0.01);
      });
    },
  );
});

describe('half floats', () => {
  it('encodes exactly representable values exactly', () => {
    expect(toHalf(0)).toBe(0);
    expect(toHalf(1)).toBe(0x3c00);
    expect(toHalf(-2)).toBe(0xc000);
    expect(toHalf(0.5)).toBe(0x3800);
    expect(toHalf(65504)).toBe(0x7bff);
    expect(toHalf(1e6)).toBe(0x7c00);
  });

  it('rounds to the nearest half float', () => {
    // 1 + 2^-11 is halfway between 1 and 1 + 2^-10: ties go to even (1).
    expect(toHalf(1 + 2 ** -11)).toBe(0x3c00);
    expect(toHalf(1 + 3 * 2 ** -11)).toBe(0x3c02);
    expect(toHalf(12.345)).toBe(0x4a2c);
  });
});
