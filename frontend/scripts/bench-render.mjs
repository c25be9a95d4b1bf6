/**
 * Render benchmark: the built card with the example home in headless Chromium (SwiftShader, a
 * CPU renderer: a stand-in for a weak phone GPU) at 800 × 600 CSS pixels. Prints, per mode, the
 * time from adding the card to its first frame and the median frame time, with the ratio to
 * `plain`. `surfaces` runs with 1, 8 and 16 sensors: the example's distance fields, repeated
 * under new sensor ids where the home has fewer, plus the outside field. `volume` (8 sensors)
 * also measures frames while the view turns (0.5° per frame, the fast image) and the time from
 * a still view to the converged image.
 *
 *   node scripts/bench-render.mjs [--frames 30] [--runs 4] [--only volume] [--still] [--bare]
 *
 * The card shows its room labels and sensor markers, as by default; `--bare` turns both off.
 *
 * Two frame times per mode: the moving frame, as the card draws it while the view moves (at
 * reduced resolution, at most `movingBudget` pixels; the volume view its own fast image while
 * the view turns), and the full frame (full resolution, no antialiasing), with the ratio to
 * `plain`'s. `--still` also times the antialiased frame the card draws once the view holds
 * still, per mode.
 *
 * `--only` keeps the modes whose label starts with the given text (plain always runs, for the
 * ratio).
 */
import { parseArgs } from 'node:util';

import { launchChromium, openCardPage, startCardServer } from './card-page.mjs';

/** @typedef {import('../src/home.js').Bundle} Bundle */
/** @typedef {import('../src/card/roomcanvas-card.js').RoomCanvasCard} RoomCanvasCard */
/** @typedef {typeof import('./card-page.mjs').exampleHass} ExampleHass */

const { values: args } = parseArgs({
  options: {
    frames: { type: 'string', default: '30' },
    runs: { type: 'string', default: '4' },
    only: { type: 'string', default: '' },
    still: { type: 'boolean', default: false },
    bare: { type: 'boolean', default: false },
  },
});
const FRAMES = Number(args.frames);
const RUNS = Number(args.runs);

const PAGE = `<!doctype html><html><head><meta charset="utf-8"><style>
body { margin: 0; } #slot { width: 800px; height: 600px; }
roomcanvas-card { --ha-card-border-width: 0; }
</style></head><body><div id="slot"></div></body></html>`;

const { origin, bundle, close } = await startCardServer(PAGE);
const browser = await launchChromium();

/**
 * The example bundle with `count` sensors, each with its own distance field (the example's
 * fields, repeated under new ids when it has fewer), and the outside field.
 * @param {number} count
 * @returns {Bundle}
 */
function bundleWithSensors(count) {
  const atlas = /** @type {import('../src/distance-atlas.js').DistanceAtlasSpec} */ (
    bundle.distance_volumes
  );
  const real = bundle.sensors.filter((sensor) => sensor.sensor in atlas.fields);
  /** @type {Bundle['sensors'][number][]} */
  const sensors = [];
  /** @type {Record<string, import('../src/distance-atlas.js').DistanceAtlasSpec['fields'][string]>} */
  const fields = {};
  for (let i = 0; i < count; i += 1) {
    const source = real[i % real.length];
    const field = source === undefined ? undefined : atlas.fields[source.sensor];
    if (source === undefined || field === undefined) break;
    const id = i < real.length ? source.sensor : `${source.sensor}-${String(i)}`;
    sensors.push({ ...source, sensor: id });
    fields[id] = field;
  }
  const outside = atlas.fields.outside;
  if (outside !== undefined) fields.outside = outside;
  // only the images the kept fields (and the mask) use, as in a bundle of these sensors
  const used = new Set([
    ...Object.values(fields).flatMap((f) => [f.data?.image, f.hi?.image, f.lo?.image]),
    atlas.mask?.image,
  ]);
  const images = atlas.images.filter((image) => used.has(image.file));
  return { ...bundle, sensors, distance_volumes: { ...atlas, fields, images } };
}

/**
 * A fresh page showing the card in one mode, drawn once and warmed up: the time to its first
 * frame, the canvas size, draw calls and triangles.
 * @param {'plain' | 'rooms' | 'surfaces' | 'volume'} mode
 * @param {Bundle} bundle
 * @returns {Promise<{ page: import('playwright-core').Page, firstFrameMs: number, size: string, calls: number, triangles: number }>}
 */
async function openCase(mode, bundle) {
  const page = await openCardPage(browser, origin, { width: 800, height: 600 });
  const values = {
    rooms: bundle.rooms.map((_, i) => 17 + (i * 9) / bundle.rooms.length),
    sensors: bundle.sensors.map((_, i) => 16 + ((i * 7) % 11)),
    outdoor: 4,
    now: new Date().toISOString(),
    dark: false,
  };
  const result = await page.evaluate(
    async ({ mode, bundle, values, bare }) => {
      const make = /** @type {{ exampleHass: ExampleHass }} */ (/** @type {unknown} */ (window))
        .exampleHass;
      const hass = make(bundle, values);
      const card = /** @type {RoomCanvasCard} */ (document.createElement('roomcanvas-card'));
      card.style.display = 'block';
      card.style.height = '600px';
      const start = performance.now();
      /** @type {Promise<number>} */
      const first = new Promise((resolve) => {
        card.addEventListener(
          'roomcanvas-rendered',
          () => {
            resolve(performance.now() - start);
          },
          { once: true },
        );
      });
      card.setConfig({ type: 'custom:roomcanvas-card', mode, labels: !bare, sensors: !bare });
      card.hass = hass;
      document.getElementById('slot')?.append(card);
      const firstFrameMs = await first;
      // Grow the card by its chrome (title, legend) so that the canvas itself is 800 × 600.
      const canvas = card.shadowRoot?.querySelector('canvas');
      if (canvas === null || canvas === undefined) throw new Error('the card drew no canvas');
      card.style.height = `${String(600 + 600 - canvas.clientHeight)}px`;
      await new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve)));
      const size = `${String(canvas.width)} × ${String(canvas.height)}`;
      const hook = card.sceneForTesting;
      if (hook === undefined) throw new Error('the card has no scene');
      hook.timeFrames(3); // warm up
      return { firstFrameMs, size, ...hook.frameInfo };
    },
    { mode, bundle, values, bare: args.bare },
  );
  return { page, ...result };
}

/**
 * Draws `count` frames back to back in a page's card (each finished on the GPU) and returns
 * their durations (ms).
 * @param {import('playwright-core').Page} page
 * @param {number} count
 * @param {'plain' | 'still' | 'reduced'} [kind] how the frame is drawn (default: full resolution)
 * @returns {Promise<number[]>}
 */
function timeFrames(page, count, kind = /** @type {'plain' | 'still' | 'reduced'} */ ('plain')) {
  return page.evaluate(
    ({ count, kind }) => {
      const card = /** @type {RoomCanvasCard | null} */ (document.querySelector('roomcanvas-card'));
      const times = card?.sceneForTesting?.timeFrames(count, kind);
      if (times === undefined) throw new Error('the card has no scene');
      return times;
    },
    { count, kind },
  );
}

/** Frames each mode draws back to back in its turn (caches warm up as in a real card). */
const BATCH = 5;

/** @param {number[]} values */
const median = (values) => {
  const sorted = [...values].sort((a, b) => a - b);
  const middle = Math.floor(sorted.length / 2);
  return sorted.length % 2
    ? (sorted[middle] ?? 0)
    : ((sorted[middle - 1] ?? 0) + (sorted[middle] ?? 0)) / 2;
};

/** @type {{ label: string, mode: 'plain' | 'rooms' | 'surfaces' | 'volume', bundle: Bundle }[]} */
const cases = [
  { label: 'plain', mode: 'plain', bundle },
  { label: 'rooms', mode: 'rooms', bundle },
];
if (bundle.distance_volumes !== null) {
  for (const count of [1, 8, 16]) {
    cases.push({
      label: `surfaces ${String(count)}`,
      mode: 'surfaces',
      bundle: bundleWithSensors(count),
    });
  }
  cases.push({ label: 'volume 8', mode: 'volume', bundle: bundleWithSensors(8) });
}
if (args.only !== '') {
  for (let i = cases.length - 1; i >= 0; i -= 1) {
    const label = cases[i]?.label ?? '';
    if (label !== 'plain' && !label.startsWith(args.only)) cases.splice(i, 1);
  }
}

/**
 * Frames of a turning view (the fast image) and the time from a still view to the converged
 * image, in a page's card.
 * @param {import('playwright-core').Page} page
 * @param {number} count
 * @returns {Promise<{ moving: number[], convergeMs: number, frames: number }>}
 */
function timeMotion(page, count) {
  return page.evaluate((count) => {
    const card = /** @type {RoomCanvasCard | null} */ (document.querySelector('roomcanvas-card'));
    const result = card?.sceneForTesting?.timeMotion(count);
    if (result === undefined) throw new Error('the card has no scene');
    return result;
  }, count);
}
/**
 * Each run opens a fresh page per mode, then draws their frames in turns (a batch of frames of
 * every mode, then the next batch), so load on the machine that changes over time hits every mode alike and
 * each run's ratio to `plain` compares frames drawn moments apart.
 * @type {Record<string, { firsts: number[], runMedians: number[], movingMedians: number[], stillMedians: number[], calls: number, triangles: number, size: string }>}
 */
const samples = {};
/**
 * Per `volume` case and run: the median frame while the view turns, and per batch the time from
 * a still view to the converged image and its number of refinement frames.
 * @type {Record<string, { moving: number[], converge: number[], refineFrames: number[] }>}
 */
const motion = {};
for (let run = 0; run < RUNS; run += 1) {
  const opened = [];
  for (const { label, mode, bundle: caseBundle } of cases) {
    opened.push({ label, ...(await openCase(mode, caseBundle)) });
  }
  /** @type {number[][]} */
  const frames = opened.map(() => []);
  /** @type {number[][]} */
  const stills = opened.map(() => []);
  /** @type {number[][]} */
  const reduced = opened.map(() => []);
  for (let frame = 0; frame < FRAMES; frame += BATCH) {
    for (const [i, { page }] of opened.entries()) {
      const count = Math.min(BATCH, FRAMES - frame);
      frames[i]?.push(...(await timeFrames(page, count)));
      // The volume view draws its own fast image while moving (timed below), not reduced frames.
      if (cases[i]?.mode !== 'volume') {
        reduced[i]?.push(...(await timeFrames(page, count, 'reduced')));
      }
      if (args.still) stills[i]?.push(...(await timeFrames(page, count, 'still')));
    }
  }
  // The volume view's motion figures, in batches alternating with plain frames.
  for (const [i, r] of opened.entries()) {
    if (cases[i]?.mode !== 'volume') continue;
    const entry = (motion[r.label] ??= { moving: [], converge: [], refineFrames: [] });
    /** @type {number[]} */
    const moving = [];
    for (let frame = 0; frame < FRAMES; frame += BATCH) {
      const batch = await timeMotion(r.page, Math.min(BATCH, FRAMES - frame));
      moving.push(...batch.moving);
      entry.converge.push(batch.convergeMs);
      entry.refineFrames.push(batch.frames);
      const plain = opened.find((o) => o.label === 'plain');
      if (plain !== undefined) frames[0]?.push(...(await timeFrames(plain.page, BATCH)));
    }
    entry.moving.push(median(moving));
  }
  for (const [i, r] of opened.entries()) {
    const entry = (samples[r.label] ??= {
      firsts: [],
      runMedians: [],
      movingMedians: [],
      stillMedians: [],
      calls: 0,
      triangles: 0,
      size: '',
    });
    entry.firsts.push(r.firstFrameMs);
    entry.runMedians.push(median(frames[i] ?? []));
    const moving = cases[i]?.mode === 'volume' ? motion[r.label]?.moving.at(-1) : undefined;
    entry.movingMedians.push(moving ?? median(reduced[i] ?? []));
    if (args.still) entry.stillMedians.push(median(stills[i] ?? []));
    Object.assign(entry, { calls: r.calls, triangles: r.triangles, size: r.size });
    await r.page.close();
  }
}
/** @type {Record<string, { first: number, frame: number, best: number, ratio: number, moving: number, movingBest: number, movingRatio: number, calls: number, triangles: number, size: string }>} */
const results = {};
const plainRuns = samples.plain?.runMedians ?? [];
const plainMoving = samples.plain?.movingMedians ?? [];
for (const [label, entry] of Object.entries(samples)) {
  results[label] = {
    first: median(entry.firsts),
    frame: median(entry.runMedians),
    best: Math.min(...entry.runMedians),
    ratio: median(entry.runMedians.map((ms, run) => ms / (plainRuns[run] ?? ms))),
    moving: median(entry.movingMedians),
    movingBest: Math.min(...entry.movingMedians),
    movingRatio: median(entry.movingMedians.map((ms, run) => ms / (plainMoving[run] ?? ms))),
    calls: entry.calls,
    triangles: entry.triangles,
    size: entry.size,
  };
}
await browser.close();
close();

console.log(
  'RoomCanvas card, example home, headless Chromium (SwiftShader); ' +
    (args.bare ? 'no labels, no sensor markers' : 'room labels and sensor markers on'),
);
console.log(
  `canvas ${results.plain?.size ?? '?'} px; ${FRAMES} frames per run, ${RUNS} runs per mode; ` +
    "frame time = median over runs of each run's median (best run in brackets); " +
    "vs plain = median over runs of the ratio to plain's frame time in the same run",
);
console.log(
  'moving = as the card draws while the view moves (reduced resolution; volume: its fast ' +
    'image while turning); full = full resolution, no antialiasing',
);
console.log(
  'mode          first frame   moving frame     fps   vs plain     full frame     fps' +
    '   vs plain   draw calls   triangles',
);
for (const { label } of cases) {
  const r = results[label];
  if (r === undefined) continue;
  const moving = `${r.moving.toFixed(1)} ms (${r.movingBest.toFixed(1)})`;
  const frame = `${r.frame.toFixed(1)} ms (${r.best.toFixed(1)})`;
  console.log(
    `${label.padEnd(11)} ${`${r.first.toFixed(0)} ms`.padStart(11)}` +
      `   ${moving.padStart(15)}   ${(1000 / r.moving).toFixed(1).padStart(5)}` +
      `   ${r.movingRatio.toFixed(2).padStart(8)}` +
      `   ${frame.padStart(15)}   ${(1000 / r.frame).toFixed(1).padStart(5)}` +
      `   ${r.ratio.toFixed(2).padStart(8)}` +
      `   ${String(r.calls).padStart(10)}   ${String(r.triangles).padStart(9)}`,
  );
}
if (args.still) {
  console.log('still frame (antialiased, drawn once the view holds still), median over runs:');
  for (const { label } of cases) {
    const runs = samples[label]?.stillMedians ?? [];
    if (runs.length > 0) console.log(`  ${label.padEnd(11)} ${median(runs).toFixed(1)} ms`);
  }
}
for (const [label, entry] of Object.entries(motion)) {
  const moving = median(entry.moving);
  console.log(
    `${label} moving (fast image): ${moving.toFixed(1)} ms (best run ${Math.min(...entry.moving).toFixed(1)}), ` +
      `${(1000 / moving).toFixed(1)} fps; still to converged: ${median(entry.converge).toFixed(0)} ms ` +
      `(best ${Math.min(...entry.converge).toFixed(0)}), ${String(median(entry.refineFrames))} refinement frames`,
  );
}
