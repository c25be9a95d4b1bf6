/**
 * The compressed copies of the card's build: a gzip (`.gz`) and a Brotli (`.br`) copy next to
 * every JavaScript file but the smallest. Home Assistant serves static files with aiohttp's
 * `FileResponse`, which sends such a sibling with its `Content-Encoding` to a browser that
 * accepts it (Brotli over HTTPS, gzip over plain HTTP) and never compresses on the fly: without
 * them the card's code goes out uncompressed. Both are deterministic (gzip with no time or name
 * in its header), so a fresh build gives the same bytes as the committed one. Used by the build
 * (vite.config.ts) and by check-build.mjs.
 */
import {
  brotliCompressSync,
  brotliDecompressSync,
  constants,
  gunzipSync,
  gzipSync,
} from 'node:zlib';

/** JavaScript files smaller than this (bytes) get no compressed copies (the entry's stub). */
export const PRECOMPRESS_MIN_BYTES = 1024;

/**
 * The compressed copies of a file's bytes: file name suffix, compress, decompress.
 * @type {readonly { suffix: string, compress: (body: Buffer) => Buffer, decompress: (body: Buffer) => Buffer }[]}
 */
export const COPIES = [
  {
    suffix: '.gz',
    compress: (body) => gzipSync(body, { level: 9 }),
    decompress: (body) => gunzipSync(body),
  },
  {
    suffix: '.br',
    compress: (body) =>
      brotliCompressSync(body, {
        params: {
          [constants.BROTLI_PARAM_QUALITY]: constants.BROTLI_MAX_QUALITY,
          [constants.BROTLI_PARAM_MODE]: constants.BROTLI_MODE_TEXT,
          [constants.BROTLI_PARAM_SIZE_HINT]: body.length,
        },
      }),
    decompress: (body) => brotliDecompressSync(body),
  },
];
