import { readFileSync } from 'node:fs';

import { describe, expect, it } from 'vitest';

import {
  decodeField,
  idw,
  imageSize,
  sampleDistance,
  toHalf,
  type DistanceAtlasSpec,
} from '../../src/distance-atlas.js';
import { isReadableAtlas, type Vec3 } from '../../src/home.js';
import { decodePng } from './png.js';

interface Vectors {
  distances: DistanceAtlasSpec;
  images: Record<string, string>;
  /** The same fields in the earlier encoding. */
  x_delta: { distances: DistanceAtlasSpec; images: Record<string, string> };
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

function planeOf(images: Record<string, string>, ref: { image: string; channel: number }) {
  const png = Buffer.from(images[ref.image] ?? '', 'base64');
  const decoded = decodePng(png);
  const result = decoded.planes[ref.channel];
  if (result === undefined) throw new Error(`no channel ${ref.channel}`);
  return result;
}

function plane(ref: { image: string; channel: number }): Uint8Array {
  return planeOf(vectors.images, ref);
}

const volumes = Object.fromEntries(
  Object.keys(spec.fields).map((id) => [id, decodeField(spec, id, plane)]),
);

describe('distance atlases (shared vectors)', () => {
  it('reads the vectors’ atlas section', () => {
    expect(isReadableAtlas(spec)).toBe(true);
    expect(isReadableAtlas({ ...spec, version: 2 })).toBe(false);
  });

  it.each(Object.keys(spec.fields))('decodes field %s bit for bit', (id) => {
    expect(spec.encoding).toBe('lorenzo-mean-2bit');
    expect(Array.from(volumes[id] ?? [])).toEqual(vectors.decoded[id]);
  });

  it.each(Object.keys(spec.fields))(
    'decodes field %s of the earlier encoding bit for bit',
    (id) => {
      const earlier = vectors.x_delta;
      expect(earlier.distances.encoding).toBe('x-delta-u16');
      expect(isReadableAtlas(earlier.distances)).toBe(true);
      const volume = decodeField(earlier.distances, id, (ref) => planeOf(earlier.images, ref));
      expect(Array.from(volume)).toEqual(vectors.decoded[id]);
    },
  );

  it('names a residual image shorter than its voxels or its escapes need', () => {
    const outside = spec.fields.outside;
    const data = outside?.data;
    if (outside === undefined || data === undefined) throw new Error('no outside stream');
    const cut = (bytes: number): DistanceAtlasSpec => ({
      ...spec,
      fields: { ...spec.fields, outside: { ...outside, data: { ...data, bytes } } },
    });
    expect(() => decodeField(cut(3), 'outside', plane)).toThrow(
      `the distance atlas ${data.image} is shorter than its voxels need.`,
    );
    expect(() => decodeField(cut(data.bytes - 1), 'outside', plane)).toThrow(
      `the distance atlas ${data.image} is shorter than its escapes need.`,
    );
  });

  it('knows the size of every image: a residual image’s rows, or the tiled atlas', () => {
    const data = spec.fields.outside?.data;
    if (data === undefined || spec.mask === undefined) throw new Error('no stream');
    expect(imageSize(spec, data.image)).toEqual([1024, Math.ceil(data.bytes / 1024)]);
    expect(imageSize(spec, spec.mask.image)).toEqual([spec.tiles.width, spec.tiles.height]);
  });

  it('refuses an encoding it does not know, and a predicted atlas without its mask', () => {
    const noMask: DistanceAtlasSpec = { ...spec };
    delete noMask.mask;
    expect(isReadableAtlas(noMask)).toBe(false);
    expect(isReadableAtlas({ ...spec, encoding: 'webp' })).toBe(false);
    expect(() => decodeField(noMask, 'outside', plane)).toThrow(/cannot be read/);
    expect(() => decodeField(spec, 'nowhere', plane)).toThrow(/no field nowhere/);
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
