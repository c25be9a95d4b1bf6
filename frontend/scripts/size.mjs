/**
 * Prints the size of the committed build: raw and gzip bytes of the entry module (what every
 * dashboard load fetches first), of each lazy chunk, and the total.
 */
import { readdir, readFile } from 'node:fs/promises';
import { join, relative, sep } from 'node:path';
import { fileURLToPath } from 'node:url';
import { gzipSync } from 'node:zlib';

const buildDir = fileURLToPath(
  new URL('../../custom_components/roomcanvas/frontend', import.meta.url),
);
const ENTRY = 'roomcanvas-card.js';

const files = (await readdir(buildDir, { recursive: true, withFileTypes: true }))
  .filter((entry) => entry.isFile() && entry.name.endsWith('.js'))
  .map((entry) => relative(buildDir, join(entry.parentPath, entry.name)).split(sep).join('/'))
  .sort((a, b) => (a === ENTRY ? -1 : b === ENTRY ? 1 : a.localeCompare(b)));

if (!files.includes(ENTRY)) {
  console.error(`size: ${ENTRY} not found; run \`npm run build\` first.`);
  process.exit(1);
}

const kB = (/** @type {number} */ bytes) => `${(bytes / 1000).toFixed(1)} kB`;
/** @type {{ label: string, raw: number, gzip: number }[]} */
const rows = [];
for (const file of files) {
  const body = await readFile(join(buildDir, file));
  rows.push({
    label: file === ENTRY ? `${file} (first chunk)` : `${file} (lazy)`,
    raw: body.length,
    gzip: gzipSync(body, { level: 9 }).length,
  });
}
rows.push({
  label: 'total',
  raw: rows.reduce((sum, row) => sum + row.raw, 0),
  gzip: rows.reduce((sum, row) => sum + row.gzip, 0),
});

const width = Math.max(...rows.map((row) => row.label.length));
console.log(`${'file'.padEnd(width)}  ${'raw'.padStart(9)}  ${'gzip'.padStart(9)}`);
for (const row of rows) {
  console.log(
    `${row.label.padEnd(width)}  ${kB(row.raw).padStart(9)}  ${kB(row.gzip).padStart(9)}`,
  );
}
