/**
 * A minimal PNG decoder for the tests (8-bit greyscale, RGB or RGBA, no interlacing): returns one
 * byte plane per channel. The card decodes PNGs with the browser; this reads the shared vectors
 * and the browser tests' screenshots in Node.
 */
import { inflateSync } from 'node:zlib';

export function decodePng(png: Uint8Array): {
  width: number;
  height: number;
  planes: Uint8Array[];
} {
  const view = new DataView(png.buffer, png.byteOffset, png.byteLength);
  let offset = 8;
  let width = 0;
  let height = 0;
  let channels = 1;
  const data: Uint8Array[] = [];
  while (offset < png.length) {
    const length = view.getUint32(offset);
    const type = String.fromCharCode(...png.subarray(offset + 4, offset + 8));
    const body = png.subarray(offset + 8, offset + 8 + length);
    if (type === 'IHDR') {
      width = view.getUint32(offset + 8);
      height = view.getUint32(offset + 12);
      const colourType = body[9];
      if (
        body[8] !== 8 ||
        (colourType !== 0 && colourType !== 2 && colourType !== 6) ||
        body[12] !== 0
      ) {
        throw new Error('unsupported PNG');
      }
      channels = colourType === 6 ? 4 : colourType === 2 ? 3 : 1;
    } else if (type === 'IDAT') {
      data.push(body);
    }
    offset += 12 + length;
  }
  const raw = inflateSync(Buffer.concat(data));
  const stride = width * channels;
  const pixels = new Uint8Array(height * stride);
  for (let y = 0; y < height; y += 1) {
    const filter = raw[y * (stride + 1)] ?? 0;
    for (let x = 0; x < stride; x += 1) {
      const byte = raw[y * (stride + 1) + 1 + x] ?? 0;
      const a = x >= channels ? (pixels[y * stride + x - channels] ?? 0) : 0;
      const b = y > 0 ? (pixels[(y - 1) * stride + x] ?? 0) : 0;
      const c = x >= channels && y > 0 ? (pixels[(y - 1) * stride + x - channels] ?? 0) : 0;
      let predictor = 0;
      if (filter === 1) predictor = a;
      else if (filter === 2) predictor = b;
      else if (filter === 3) predictor = (a + b) >> 1;
      else if (filter === 4) {
        const p = a + b - c;
        const pa = Math.abs(p - a);
        const pb = Math.abs(p - b);
        const pc = Math.abs(p - c);
        predictor = pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      }
      pixels[y * stride + x] = (byte + predictor) & 255;
    }
  }
  const planes = Array.from({ length: channels }, (_, ch) => {
    const plane = new Uint8Array(width * height);
    for (let p = 0; p < width * height; p += 1) plane[p] = pixels[p * channels + ch] ?? 0;
    return plane;
  });
  return { width, height, planes };
}
