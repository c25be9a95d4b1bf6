/**
 * Distance atlases (docs/distance-atlases.md): decoding a field's two byte planes into its
 * uint16 volume, sampling a distance at a point, and inverse distance weighting. Pure functions
 * on typed arrays, pinned by the shared test vectors (tests/vectors/distance_atlas.json).
 */
import type { Vec3 } from './home.js';

export interface PlaneRef {
  image: string;
  channel: number;
}

/** The bundle's `distance_volumes` section (format `roomcanvas-distance-atlas`, version 1). */
export interface DistanceAtlasSpec {
  format: string;
  version: number;
  unit_m: number;
  unreachable: number;
  encoding: string;
  grid: { origin: Vec3; voxel_size: number; dims: Vec3; axis_order: string };
  tiles: {
    slice_axis: string;
    tile_width: number;
    tile_height: number;
    columns: number;
    rows: number;
    width: number;
    height: number;
  };
  images: readonly { file: string; channels: number }[];
  /** Per field: its byte planes (`x-delta-u16`) or its residual stream (`lorenzo-mean-2bit`). */
  fields: Readonly<
    Record<
      string,
      {
        hi?: PlaneRef;
        lo?: PlaneRef;
        data?: { image: string; bytes: number };
        position: Vec3 | null;
      }
    >
  >;
  /** `lorenzo-mean-2bit` only: the plane that is non-zero where a voxel carries a value. */
  mask?: PlaneRef;
  /** `lorenzo-mean-2bit` only: pixels per row of a residual image. */
  stream_width?: number;
}

/** The encoding the preprocessor writes, and the first one (earlier bundles). */
export const PREDICTED_ENCODING = 'lorenzo-mean-2bit';
export const X_DELTA_ENCODING = 'x-delta-u16';

export const OUTSIDE_FIELD = 'outside';
/** Distances up to this (m) count as at the source: IDW returns its value. */
export const EXACT_DISTANCE_M = 1e-9;

/**
 * One field's volume, `[z][y][x]` with X fastest, from the atlas' images (`plane` returns the
 * channel of an image a reference names, one byte per pixel, row by row) in either encoding.
 */
export function decodeField(
  spec: DistanceAtlasSpec,
  id: string,
  plane: (ref: PlaneRef) => Uint8Array,
): Uint16Array {
  const field = spec.fields[id];
  if (field === undefined) throw new Error(`the distance atlas has no field ${id}.`);
  const [nx, ny] = spec.grid.dims;
  if (spec.tiles.tile_width !== nx || spec.tiles.tile_height !== ny)
    throw new Error('distance atlas tiles do not match the grid');
  if (spec.encoding === X_DELTA_ENCODING && field.hi !== undefined && field.lo !== undefined)
    return decodeXDelta(plane(field.hi), plane(field.lo), spec);
  if (spec.encoding !== PREDICTED_ENCODING || spec.mask === undefined || field.data === undefined)
    throw new Error(`the distance atlas encoding ${spec.encoding} cannot be read.`);
  const stream = plane({ image: field.data.image, channel: 0 }).subarray(0, field.data.bytes);
  return decodePredicted(stream, plane(spec.mask), spec, field.data.image);
}

/** The size (pixels) an atlas image must have: a residual image's, or the tiled atlas'. */
export function imageSize(spec: DistanceAtlasSpec, file: string): [number, number] {
  const width = spec.stream_width ?? 1;
  for (const field of Object.values(spec.fields)) {
    if (field.data?.image === file)
      return [width, Math.max(1, Math.ceil(field.data.bytes / width))];
  }
  return [spec.tiles.width, spec.tiles.height];
}

/** The atlas pixel of voxel [k][j][i] is `pixelRow(k, j) + i`. */
function pixelRows(spec: DistanceAtlasSpec): (k: number, j: number) => number {
  const { tile_width: tw, tile_height: th, columns, width } = spec.tiles;
  return (k, j) => (Math.floor(k / columns) * th + j) * width + (k % columns) * tw;
}

/** `x-delta-u16`: each tile row's differences along X, undone modulo 2^16. */
function decodeXDelta(hi: Uint8Array, lo: Uint8Array, spec: DistanceAtlasSpec): Uint16Array {
  const [nx, ny, nz] = spec.grid.dims;
  const pixelRow = pixelRows(spec);
  const out = new Uint16Array(nx * ny * nz);
  for (let k = 0; k < nz; k += 1) {
    for (let j = 0; j < ny; j += 1) {
      const row = pixelRow(k, j);
      const base = (k * ny + j) * nx;
      let value = 0;
      for (let i = 0; i < nx; i += 1) {
        const p = row + i;
        const stored = ((hi[p] ?? 0) << 8) | (lo[p] ?? 0);
        value = i === 0 ? stored : (value + stored) & 0xffff;
        out[base + i] = value;
      }
    }
  }
  return out;
}

/**
 * `lorenzo-mean-2bit`: every voxel in the mask is predicted from its causal neighbours a (X),
 * b (Y), c (Z) and ab, ac, bc, those in the grid and the mask: the mean of the planar Lorenzo
 * predictors p + q - pq with all three voxels, rounded half up; without one, the mean of a, b,
 * c; without those, 0; clamped to 0..65534. Its zigzag residual is the next 2-bit symbol of the
 * stream (four to a byte, from the lowest bits up), or, for a symbol 3, the next 16-bit escape
 * after the symbols (high byte first); it is added modulo 2^16. Voxels outside the mask are
 * unreachable.
 */
function decodePredicted(
  stream: Uint8Array,
  mask: Uint8Array,
  spec: DistanceAtlasSpec,
  file: string,
): Uint16Array {
  const [nx, ny, nz] = spec.grid.dims;
  const nxy = nx * ny;
  const { terms, divisor, count } = maskPlan(mask, spec);
  const out = new Uint16Array(nxy * nz);
  const symbolBytes = Math.ceil(count / 4);
  if (stream.length < symbolBytes)
    throw new Error(`the distance atlas ${file} is shorter than its voxels need.`);
  let escape = symbolBytes;
  let n = 0;
  for (let v = 0; v < out.length; v += 1) {
    const t = terms[v] ?? 0;
    if (t === 0) {
      out[v] = 0xffff;
      continue;
    }
    const a = t & A ? (out[v - 1] ?? 0) : 0;
    const b = t & B ? (out[v - nx] ?? 0) : 0;
    const c = t & C ? (out[v - nxy] ?? 0) : 0;
    let total: number;
    if (t & (XY | XZ | YZ)) {
      total = 0;
      if (t & XY) total += a + b - (out[v - nx - 1] ?? 0);
      if (t & XZ) total += a + c - (out[v - nxy - 1] ?? 0);
      if (t & YZ) total += b + c - (out[v - nxy - nx] ?? 0);
    } else {
      total = a + b + c;
    }
    const d = divisor[v] ?? 1;
    const predicted = Math.min(Math.max(Math.floor((2 * total + d) / (2 * d)), 0), 65534);
    let stored = ((stream[n >> 2] ?? 0) >> ((n & 3) * 2)) & 3;
    n += 1;
    if (stored === 3) {
      if (escape + 2 > stream.length)
        throw new Error(`the distance atlas ${file} is shorter than its escapes need.`);
      stored = ((stream[escape] ?? 0) << 8) | (stream[escape + 1] ?? 0);
      escape += 2;
    }
    out[v] = (predicted + ((stored >>> 1) ^ -(stored & 1))) & 0xffff;
  }
  return out;
}

/** Terms of a voxel's prediction: its a, b, c values and its X-Y, X-Z, Y-Z Lorenzo planes. */
const A = 1;
const B = 2;
const C = 4;
const XY = 8;
const XZ = 16;
const YZ = 32;
/** Set on every voxel of the mask, so that 0 means "not in the mask". */
const CODED = 64;

interface MaskPlan {
  /** Per voxel `[z][y][x]`: CODED and the terms of its prediction, or 0 outside the mask. */
  terms: Uint8Array;
  /** Per voxel: how many planes (or, without one, values) its prediction averages; at least 1. */
  divisor: Uint8Array;
  /** Voxels in the mask. */
  count: number;
}

/** Every field of an atlas shares its mask, so its prediction terms are worked out once. */
const maskPlans = new WeakMap<Uint8Array, MaskPlan>();

function maskPlan(mask: Uint8Array, spec: DistanceAtlasSpec): MaskPlan {
  const known = maskPlans.get(mask);
  if (known !== undefined) return known;
  const [nx, ny, nz] = spec.grid.dims;
  const nxy = nx * ny;
  const pixelRow = pixelRows(spec);
  const coded = new Uint8Array(nxy * nz);
  let count = 0;
  for (let k = 0; k < nz; k += 1) {
    for (let j = 0; j < ny; j += 1) {
      const row = pixelRow(k, j);
      const base = (k * ny + j) * nx;
      for (let i = 0; i < nx; i += 1) {
        if ((mask[row + i] ?? 0) !== 0) {
          coded[base + i] = 1;
          count += 1;
        }
      }
    }
  }
  const terms = new Uint8Array(nxy * nz);
  const divisor = new Uint8Array(nxy * nz).fill(1);
  const has = (v: number): boolean => coded[v] === 1;
  for (let k = 0; k < nz; k += 1) {
    for (let j = 0; j < ny; j += 1) {
      for (let i = 0; i < nx; i += 1) {
        const v = (k * ny + j) * nx + i;
        if (!has(v)) continue;
        const a = i > 0 && has(v - 1);
        const b = j > 0 && has(v - nx);
        const c = k > 0 && has(v - nxy);
        let t = CODED;
        let planes = 0;
        if (a && b && has(v - nx - 1)) {
          t |= XY | A | B;
          planes += 1;
        }
        if (a && c && has(v - nxy - 1)) {
          t |= XZ | A | C;
          planes += 1;
        }
        if (b && c && has(v - nxy - nx)) {
          t |= YZ | B | C;
          planes += 1;
        }
        if (planes === 0) {
          if (a) t |= A;
          if (b) t |= B;
          if (c) t |= C;
          planes = Number(a) + Number(b) + Number(c);
        }
        terms[v] = t;
        divisor[v] = Math.max(planes, 1);
      }
    }
  }
  const plan = { terms, divisor, count };
  maskPlans.set(mask, plan);
  return plan;
}

/**
 * Geodesic distance (m) of a field at a point, or null when unreachable: trilinear over the
 * eight voxel centres around it, leaving out unreachable corners and corners across an obstacle
 * (their distance differs from the reference corner's by more than the straight distance between
 * the two), relative to the straight distance for point sources.
 */
export function sampleDistance(
  values: Uint16Array,
  spec: DistanceAtlasSpec,
  position: Vec3 | null,
  point: Vec3,
): number | null {
  const { origin, voxel_size: size, dims } = spec.grid;
  const u = [0, 1, 2].map((a) => ((point[a] ?? 0) - (origin[a] ?? 0)) / size - 0.5);
  for (let a = 0; a < 3; a += 1) {
    const ua = u[a] ?? 0;
    if (ua < -0.5 || ua > (dims[a] ?? 0) - 0.5) return null;
  }
  const clamped = u.map((ua, a) => Math.min(Math.max(ua, 0), (dims[a] ?? 1) - 1));
  const base = clamped.map((ua, a) => Math.min(Math.floor(ua), Math.max((dims[a] ?? 1) - 2, 0)));
  const frac = clamped.map((ua, a) => ua - (base[a] ?? 0));
  const [nx, ny] = dims;
  interface Corner {
    value: number;
    weight: number;
    centre: Vec3;
  }
  const corners: Corner[] = [];
  for (let c = 0; c < 8; c += 1) {
    const offset = [c & 1, (c >> 1) & 1, (c >> 2) & 1];
    const ijk = offset.map((o, a) => Math.min((base[a] ?? 0) + o, (dims[a] ?? 1) - 1));
    let weight = 1;
    for (let a = 0; a < 3; a += 1) {
      weight *= offset[a] === 1 ? (frac[a] ?? 0) : 1 - (frac[a] ?? 0);
    }
    const raw =
      values[((ijk[2] ?? 0) * ny + (ijk[1] ?? 0)) * nx + (ijk[0] ?? 0)] ?? spec.unreachable;
    const centre: Vec3 = [
      origin[0] + ((ijk[0] ?? 0) + 0.5) * size,
      origin[1] + ((ijk[1] ?? 0) + 0.5) * size,
      origin[2] + ((ijk[2] ?? 0) + 0.5) * size,
    ];
    corners.push({
      value: raw === spec.unreachable ? Infinity : raw * spec.unit_m,
      weight,
      centre,
    });
  }
  let reference: Corner | undefined;
  for (const corner of corners) {
    if (!Number.isFinite(corner.value)) continue;
    if (reference === undefined || corner.weight > reference.weight) reference = corner;
  }
  if (reference === undefined) return null;
  const ref = reference;
  const use = corners.map(
    (corner) =>
      Number.isFinite(corner.value) &&
      Math.abs(corner.value - ref.value) <= distance(corner.centre, ref.centre) + 2 * spec.unit_m,
  );
  let weights = corners.map((corner, c) => (use[c] === true ? corner.weight : 0));
  let total = weights.reduce((a, b) => a + b, 0);
  if (total <= 0) {
    weights = use.map((u) => (u ? 1 : 0));
    total = weights.reduce((a, b) => a + b, 0);
  }
  if (total <= 0) return null;
  let result = 0;
  for (const [c, corner] of corners.entries()) {
    const w = weights[c] ?? 0;
    if (w === 0) continue;
    result +=
      w * (position === null ? corner.value : corner.value - distance(corner.centre, position));
  }
  result /= total;
  if (position !== null) result += distance(point, position);
  return Math.max(result, 0);
}

function distance(a: Vec3, b: Vec3): number {
  return Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

/**
 * Inverse distance weighting: `sum(w v) / sum(w)`, `w = d^-power`, over the sources with a value
 * and a finite distance; sources at distance 0 give their (mean) value. Null: no source.
 */
export function idw(
  sources: readonly { value: number | null; distance: number | null }[],
  power: number,
): number | null {
  let total = 0;
  let sum = 0;
  let exactCount = 0;
  let exactSum = 0;
  for (const { value, distance: d } of sources) {
    if (value === null || d === null || !Number.isFinite(value) || !Number.isFinite(d)) continue;
    if (d <= EXACT_DISTANCE_M) {
      exactCount += 1;
      exactSum += value;
      continue;
    }
    const w = Math.pow(Math.max(d, EXACT_DISTANCE_M), -power);
    total += w;
    sum += w * value;
  }
  if (exactCount > 0) return exactSum / exactCount;
  return total > 0 ? sum / total : null;
}

const halfScratch = new Float32Array(1);
const halfBits = new Uint32Array(halfScratch.buffer);

/** Float32 to IEEE half-float bits (round to nearest even), for half-float textures. */
export function toHalf(value: number): number {
  halfScratch[0] = value;
  const bits = halfBits[0] ?? 0;
  const sign = (bits >>> 16) & 0x8000;
  const exponent = ((bits >>> 23) & 0xff) - 127 + 15;
  let mantissa = bits & 0x7fffff;
  if (exponent >= 31) return sign | 0x7c00;
  if (exponent <= 0) {
    if (exponent < -10) return sign;
    mantissa = (mantissa | 0x800000) >> (1 - exponent);
    return sign | ((mantissa + 0x1000) >> 13);
  }
  const half = sign | (exponent << 10) | (mantissa >> 13);
  const rest = mantissa & 0x1fff;
  return rest > 0x1000 || (rest === 0x1000 && (half & 1) === 1) ? half + 1 : half;
}
