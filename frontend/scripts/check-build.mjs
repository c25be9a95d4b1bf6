/**
 * Fails when the committed build output differs from a fresh build of the sources: builds into a
 * temporary folder and compares every file byte for byte with
 * custom_components/roomcanvas/frontend/.
 */
import { spawnSync } from 'node:child_process';
import { mkdtemp, readdir, readFile, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join, relative, sep } from 'node:path';
import { fileURLToPath } from 'node:url';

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
  console.log(`check:build: the committed build matches a fresh build (${fresh.length} files).`);
} finally {
  await rm(freshDir, { recursive: true, force: true });
}
