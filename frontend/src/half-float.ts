/** Half floats (IEEE 754 binary16) in typed arrays: what the value and share volumes upload. */
import { toHalf } from './distance-atlas.js';

/**
 * Writes numbers as half-float bits into `texels`: through a native `Float16Array` view where the
 * browser has one (the same rounding, to nearest even), else with `toHalf`.
 */
export function halfWriter(texels: Uint16Array): (index: number, value: number) => void {
  const Native = (
    globalThis as {
      Float16Array?: new (
        buffer: ArrayBufferLike,
        offset: number,
        length: number,
      ) => Record<number, number>;
    }
  ).Float16Array;
  if (Native !== undefined) {
    const view = new Native(texels.buffer, texels.byteOffset, texels.length);
    return (index, value) => {
      view[index] = value;
    };
  }
  return (index, value) => {
    texels[index] = toHalf(value);
  };
}

/** IEEE half-float bits to a number. */
export function fromHalf(bits: number): number {
  const sign = bits & 0x8000 ? -1 : 1;
  const exponent = (bits >> 10) & 0x1f;
  const mantissa = bits & 0x3ff;
  if (exponent === 0) return sign * mantissa * 2 ** -24;
  if (exponent === 31) return mantissa === 0 ? sign * Infinity : NaN;
  return sign * (1 + mantissa / 1024) * 2 ** (exponent - 15);
}
