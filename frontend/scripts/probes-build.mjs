/**
 * The card's test hook built alone (src/testing/probes.ts, vite.probes.config.ts):
 * `dist-testing/roomcanvas-probes.js`, a classic script the browser tests, the render benchmark
 * and the end-to-end tests add to their pages next to the production card. `ensureProbes()`
 * builds it when it is missing or older than a source file; run as a script, it does that and
 * prints the file's path:
 *
 *   node scripts/probes-build.mjs
 */
import { spawnSync } from 'node:child_process';
import { readdirSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

const frontendDir = fileURLToPath(new URL('..', import.meta.url));
export const PROBES_FILE = join(frontendDir, 'dist-testing', 'roomcanvas-probes.js');

/**
 * The latest change to a file below `dir` (ms since the epoch).
 * @param {string} dir
 * @returns {number}
 */
function newestChange(dir) {
  let newest = 0;
  for (const entry of readdirSync(dir, { recursive: true, withFileTypes: true })) {
    if (!entry.isFile()) continue;
    newest = Math.max(newest, statSync(join(entry.parentPath, entry.name)).mtimeMs);
  }
  return newest;
}

/**
 * Builds the probes unless a build newer than every source is there; returns the file's path.
 * @returns {string}
 */
export function ensureProbes() {
  /** @type {number} */
  let built;
  try {
    built = statSync(PROBES_FILE).mtimeMs;
  } catch {
    built = 0;
  }
  if (built > newestChange(join(frontendDir, 'src'))) return PROBES_FILE;
  const vite = join(frontendDir, 'node_modules', 'vite', 'bin', 'vite.js');
  const build = spawnSync(
    process.execPath,
    [vite, 'build', '-c', 'vite.probes.config.ts', '--logLevel', 'warn'],
    { cwd: frontendDir, stdio: ['ignore', 'ignore', 'inherit'] },
  );
  if (build.status !== 0) throw new Error('the build of the card’s test probes failed');
  return PROBES_FILE;
}

if (process.argv[1] === fileURLToPath(import.meta.url)) console.log(ensureProbes());
