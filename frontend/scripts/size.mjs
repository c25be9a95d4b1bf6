/**
 * Prints the size of the built card: raw and gzip bytes of the entry module (what every
 * dashboard load fetches first), of each other chunk, the total, and what the card needs before
 * its first paint: the entry and every chunk it imports statically, followed through the static
 * imports of each (dynamic `import()`s are not followed: they load later). Fails when the entry
 * or the bytes before the first paint exceed their targets (gzip).
 */
import { readdir, readFile } from 'node:fs/promises';
import { dirname, join, normalize, relative, sep } from 'node:path';
import { fileURLToPath } from 'node:url';
import { gzipSync } from 'node:zlib';

const buildDir = fileURLToPath(
  new URL('../../custom_components/roomcanvas/frontend', import.meta.url),
);
const ENTRY = 'roomcanvas-card.js';
/** Targets, gzip bytes (kB of 1000 bytes). */
const FIRST_CHUNK_TARGET = 30_000;
const FIRST_PAINT_TARGET = 30_000;

const files = (await readdir(buildDir, { recursive: true, withFileTypes: true }))
  .filter((entry) => entry.isFile() && entry.name.endsWith('.js'))
  .map((entry) => relative(buildDir, join(entry.parentPath, entry.name)).split(sep).join('/'))
  .sort((a, b) => (a === ENTRY ? -1 : b === ENTRY ? 1 : a.localeCompare(b)));

if (!files.includes(ENTRY)) {
  console.error(`size: ${ENTRY} not found; run \`npm run build\` first.`);
  process.exit(1);
}

/** @type {Map<string, Buffer>} */
const bodies = new Map();
for (const file of files) bodies.set(file, await readFile(join(buildDir, file)));

/**
 * The files `file` imports statically (`import … from`, `import "…"`, `export … from`), as paths
 * of the build folder. Minified output: a specifier follows `from` or a bare `import`, never
 * `import(`.
 * @param {string} file
 * @returns {string[]}
 */
function staticImports(file) {
  const text = bodies.get(file)?.toString('utf8') ?? '';
  const found = [];
  for (const match of text.matchAll(/(?:\bfrom\s*|\bimport\s*)(["'])(\.{1,2}\/[^"']+)\1/g)) {
    const target = normalize(join(dirname(file), match[2] ?? ''))
      .split(sep)
      .join('/');
    if (!bodies.has(target)) throw new Error(`size: ${file} imports ${target}, which is missing`);
    found.push(target);
  }
  return found;
}

/** The entry and every chunk it reaches through static imports. */
const firstPaint = new Set([ENTRY]);
for (const file of firstPaint) for (const target of staticImports(file)) firstPaint.add(target);

const kB = (/** @type {number} */ bytes) => `${(bytes / 1000).toFixed(1)} kB`;
/** @type {{ label: string, raw: number, gzip: number }[]} */
const rows = [];
for (const file of files) {
  const body = bodies.get(file) ?? Buffer.alloc(0);
  const role = file === ENTRY ? 'first chunk' : firstPaint.has(file) ? 'static' : 'lazy';
  rows.push({
    label: `${file} (${role})`,
    raw: body.length,
    gzip: gzipSync(body, { level: 9 }).length,
  });
}
const sum = (/** @type {typeof rows} */ some) => ({
  raw: some.reduce((total, row) => total + row.raw, 0),
  gzip: some.reduce((total, row) => total + row.gzip, 0),
});
const entryRow = rows[0];
const beforePaint = {
  label: 'before first paint',
  ...sum(rows.filter((_, i) => firstPaint.has(files[i] ?? ''))),
};
rows.push({ label: 'total', ...sum(rows) }, beforePaint);

const width = Math.max(...rows.map((row) => row.label.length));
console.log(`${'file'.padEnd(width)}  ${'raw'.padStart(9)}  ${'gzip'.padStart(9)}`);
for (const row of rows) {
  console.log(
    `${row.label.padEnd(width)}  ${kB(row.raw).padStart(9)}  ${kB(row.gzip).padStart(9)}`,
  );
}

let failed = false;
for (const [what, gzip, target] of /** @type {const} */ ([
  ['the first chunk', entryRow?.gzip ?? 0, FIRST_CHUNK_TARGET],
  ['the bytes before the first paint', beforePaint.gzip, FIRST_PAINT_TARGET],
])) {
  if (gzip > target) {
    console.error(`size: ${what}: ${kB(gzip)} gzip, more than the target of ${kB(target)}`);
    failed = true;
  }
}
if (failed) process.exit(1);
