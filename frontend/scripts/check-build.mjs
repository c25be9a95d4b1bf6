/**
 * Fails when the committed build output differs from a fresh build of the sources: builds into a
 * temporary folder and compares every file byte for byte with
 * custom_components/roomcanvas/frontend/. Fails too when the card's build holds its test hook
 * (`sceneForTesting`, `timeForTesting` or a probe of src/testing/), which only the test build of
 * the probes may have, and when a JavaScript file's gzip or Brotli copy is missing or does not
 * decompress to it.
 */
import { spawnSync } from 'node:child_process';
import { mkdtemp, readdir, readFile, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join, relative, sep } from 'node:path';
import { fileURLToPath } from 'node:url';

import { COPIES, PRECOMPRESS_MIN_BYTES } from './precompress.mjs';

const frontendDir = fileURLToPath(new URL('..', import.meta.url));
const committedDir = fileURLToPath(
  new URL('../../custom_components/roomcanvas/frontend', import.meta.url),
);

/**
 * Paths (with `/` separators) of every file below `dir`; empty when `dir` does not exist.
 * @param {string} dir
 * @returns {Promise<string[]>}
 */
async function listFiles(dir) {
  const entries = await readdir(dir, { recursive: true, withFileTypes: true }).catch(
    (/** @type {unknown} */ error) => {
      if (error instanceof Error && 'code' in error && error.code === 'ENOENT') return [];
      throw error;
    },
  );
  return entries
    .filter((entry) => entry.isFile())
    .map((entry) => relative(dir, join(entry.parentPath, entry.name)).split(sep).join('/'))
    .sort();
}

/**
 * Whether `name` is a word of `text`.
 * @param {string} text
 * @param {string} name
 */
const hasWord = (text, name) => new RegExp(`\\b${name}\\b`).test(text);

/**
 * Names of the test hook: its getters and every function src/testing/ exports, but those that
 * name something else too in the card's other sources or in three.js (`project`, `memory`:
 * a build holding them says nothing).
 * @returns {Promise<string[]>}
 */
async function hookNames() {
  /** @type {Set<string>} */
  const probes = new Set();
  const srcDir = join(frontendDir, 'src');
  const threeDir = join(frontendDir, 'node_modules', 'three', 'build');
  /** @type {string[]} */
  const others = [];
  for (const file of await listFiles(srcDir)) {
    const text = await readFile(join(srcDir, file), 'utf8');
    if (!file.startsWith('testing/')) {
      others.push(text);
      continue;
    }
    for (const match of text.matchAll(/^export (?:async )?function (\w+)/gm)) {
      if (match[1] !== undefined) probes.add(match[1]);
    }
  }
  for (const file of await listFiles(threeDir)) {
    if (file.endsWith('.js')) others.push(await readFile(join(threeDir, file), 'utf8'));
  }
  const distinct = [...probes].filter((name) => !others.some((text) => hasWord(text, name)));
  return ['sceneForTesting', 'timeForTesting', 'SceneTestHook', ...distinct];
}

/**
 * The hook's names found in the .js files below `dir`, as `file: name` lines.
 * @param {string} dir
 * @param {string[]} names
 * @returns {Promise<string[]>}
 */
async function hookLeaks(dir, names) {
  /** @type {string[]} */
  const leaks = [];
  for (const file of (await listFiles(dir)).filter((name) => name.endsWith('.js'))) {
    const text = await readFile(join(dir, file), 'utf8');
    for (const name of names) {
      if (hasWord(text, name)) leaks.push(`${file}: ${name}`);
    }
  }
  return leaks;
}

const freshDir = await mkdtemp(join(tmpdir(), 'roomcanvas-build-'));
try {
  const vite = join(frontendDir, 'node_modules', 'vite', 'bin', 'vite.js');
  const build = spawnSync(
    process.execPath,
    [vite, 'build', '--outDir', freshDir, '--emptyOutDir', '--logLevel', 'warn'],
    { cwd: frontendDir, stdio: 'inherit' },
  );
  if (build.status !== 0) {
    console.error('check:build: the build failed.');
    process.exit(1);
  }

  const names = await hookNames();
  const leaks = [...(await hookLeaks(freshDir, names)), ...(await hookLeaks(committedDir, names))];
  if (leaks.length > 0) {
    console.error('check:build: the card holds its test hook (src/testing/ is for tests only):');
    for (const leak of new Set(leaks)) console.error(`  ${leak}`);
    process.exit(1);
  }

  const fresh = await listFiles(freshDir);
  const committed = await listFiles(committedDir);
  const missing = fresh.filter((file) => !committed.includes(file));
  const extra = committed.filter((file) => !fresh.includes(file));
  /** @type {string[]} */
  const differing = [];
  for (const file of fresh.filter((name) => committed.includes(name))) {
    const [a, b] = await Promise.all([
      readFile(join(freshDir, file)),
      readFile(join(committedDir, file)),
    ]);
    if (!a.equals(b)) differing.push(file);
  }

  if (missing.length + extra.length + differing.length > 0) {
    const where = relative(process.cwd(), committedDir) || '.';
    console.error(`check:build: the committed build in ${where} is not a fresh build.`);
    for (const file of differing) console.error(`  differs: ${file}`);
    for (const file of missing) console.error(`  missing: ${file}`);
    for (const file of extra) console.error(`  extra:   ${file}`);
    console.error('Run `npm run build` in frontend/ and commit the output.');
    process.exit(1);
  }
  // Every JavaScript file but the smallest has a gzip and a Brotli copy, each its exact bytes.
  /** @type {string[]} */
  const badCopies = [];
  for (const file of committed.filter((name) => name.endsWith('.js'))) {
    const body = await readFile(join(committedDir, file));
    for (const { suffix, decompress } of COPIES) {
      if (!committed.includes(file + suffix)) {
        if (body.length >= PRECOMPRESS_MIN_BYTES) badCopies.push(`${file}${suffix} is missing`);
        continue;
      }
      const copy = decompress(await readFile(join(committedDir, file + suffix)));
      if (!copy.equals(body)) badCopies.push(`${file}${suffix} is not ${file}`);
    }
  }
  if (badCopies.length > 0) {
    console.error('check:build: the compressed copies of the build do not match it:');
    for (const problem of badCopies) console.error(`  ${problem}`);
    process.exit(1);
  }
  console.log(`check:build: the committed build matches a fresh build (${fresh.length} files).`);
} finally {
  await rm(freshDir, { recursive: true, force: true });
}
