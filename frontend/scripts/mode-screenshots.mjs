/**
 * Screenshots of the built card with the example home in each mode, in headless Chromium
 * (SwiftShader), for the docs and for comparing looks: one PNG per mode and page size, named
 * `mode-<mode>-<width>x<height>[-dark].png`, of the whole card filling the page. The clock is
 * pinned (the sun stands where it stands at that moment) and the values are fixed: each room
 * and sensor a little warmer than the last, so the scale's whole range shows.
 *
 *   node scripts/mode-screenshots.mjs [--out DIR] [--modes rooms,surfaces,volume,slice]
 *     [--sizes 1280x800,390x844] [--at 2026-03-20T11:00:00Z] [--dark] [--config '{"opacity":0.5}']
 *
 * It loads the committed build output (`npm run build` first to see the working tree's card).
 */
import { mkdir } from 'node:fs/promises';
import { join, resolve } from 'node:path';
import { parseArgs } from 'node:util';

import { launchChromium, openCardPage, startCardServer } from './card-page.mjs';

/** @typedef {import('../src/card/roomcanvas-card.js').RoomCanvasCard} RoomCanvasCard */
/** @typedef {typeof import('./card-page.mjs').exampleHass} ExampleHass */

const { values: args } = parseArgs({
  options: {
    out: { type: 'string', default: '../artifacts/screenshots' },
    modes: { type: 'string', default: 'rooms,surfaces,volume,slice' },
    sizes: { type: 'string', default: '1280x800,390x844' },
    at: { type: 'string', default: '2026-03-20T11:00:00Z' },
    dark: { type: 'boolean', default: false },
    config: { type: 'string', default: '{}' },
  },
});
const outDir = resolve(args.out);
const modes = /** @type {import('../src/const.js').Mode[]} */ (
  args.modes.split(',').filter((m) => m !== '')
);
const sizes = args.sizes.split(',').map((s) => {
  const [width, height] = s.split('x').map(Number);
  if (!width || !height) throw new Error(`not a size: ${s}`);
  return { width, height };
});
/** @type {unknown} */
const parsedConfig = JSON.parse(args.config);
const extraConfig = /** @type {Record<string, unknown>} */ (parsedConfig);
const at = new Date(args.at);
if (Number.isNaN(at.getTime())) throw new Error(`not a time: ${args.at}`);

const LIGHT = '--card-background-color: #fff; --primary-text-color: #212121;';
const DARK =
  '--card-background-color: #1c1c1c; --primary-text-color: #e1e1e1; --ha-card-border-color: #333;';
const PAGE = `<!doctype html><html><head><meta charset="utf-8"><style>
html, body { margin: 0; height: 100%; font-family: Roboto, sans-serif; }
body { box-sizing: border-box; padding: 8px; background: ${args.dark ? '#111' : '#fafafa'}; }
#slot { height: 100%; ${args.dark ? DARK : LIGHT} }
</style></head><body><div id="slot"></div></body></html>`;

const { origin, bundle, close } = await startCardServer(PAGE);
const browser = await launchChromium();
await mkdir(outDir, { recursive: true });
// Each room and sensor a little warmer than the last, so the scale's whole range shows.
const spread = (/** @type {number} */ from, /** @type {number} */ span, /** @type {number} */ n) =>
  Array.from({ length: n }, (_, i) => from + (i * span) / Math.max(1, n - 1));
const values = {
  rooms: spread(17, 9, bundle.rooms.length),
  sensors: spread(16, 10, bundle.sensors.length),
  outdoor: 4,
  now: at.toISOString(),
  dark: args.dark,
};

for (const size of sizes) {
  for (const mode of modes) {
    const page = await openCardPage(browser, origin, size, (page) => page.clock.setFixedTime(at));
    await page.evaluate(
      async ({ mode, bundle, values, extra }) => {
        const make = /** @type {{ exampleHass: ExampleHass }} */ (/** @type {unknown} */ (window))
          .exampleHass;
        const hass = make(bundle, values);
        const card = /** @type {RoomCanvasCard} */ (document.createElement('roomcanvas-card'));
        card.style.display = 'block';
        card.style.height = '100%';
        card.setConfig({ type: 'custom:roomcanvas-card', mode, time_bar: false, ...extra });
        card.hass = hass;
        document.getElementById('slot')?.append(card);
        // Until the scene is there and has drawn, then until it stops drawing (labels placed,
        // the volume refined).
        /** @type {() => Promise<void>} */
        const frame = () =>
          new Promise((done) => {
            requestAnimationFrame(() => {
              done();
            });
          });
        let drawn = 0;
        card.addEventListener('roomcanvas-rendered', () => {
          drawn += 1;
        });
        while (card.sceneForTesting === undefined || drawn === 0) await frame();
        for (;;) {
          const before = drawn;
          for (let i = 0; i < 4; i += 1) await frame();
          if (drawn === before) break;
        }
      },
      { mode, bundle, values, extra: extraConfig },
    );
    const name = `mode-${mode}-${String(size.width)}x${String(size.height)}${args.dark ? '-dark' : ''}.png`;
    await page.screenshot({ path: join(outDir, name) });
    console.log(join(outDir, name));
    await page.close();
  }
}
await browser.close();
close();
