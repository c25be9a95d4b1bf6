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
import { mkdir, readFile } from 'node:fs/promises';
import { createServer } from 'node:http';
import { extname, join, normalize, resolve, sep } from 'node:path';
import { fileURLToPath } from 'node:url';
import { parseArgs } from 'node:util';

import { chromium } from 'playwright-core';

import { ensureProbes } from './probes-build.mjs';

/** @typedef {import('../src/home.js').Bundle} Bundle */
/** @typedef {import('../src/home.js').HomeAnswer} HomeAnswer */
/** @typedef {import('../src/types.js').HomeAssistant} HomeAssistant */
/** @typedef {import('../src/types.js').HassEntityState} HassEntityState */
/** @typedef {import('../src/live.js').LiveValues} LiveValues */
/** @typedef {import('../src/card/roomcanvas-card.js').RoomCanvasCard} RoomCanvasCard */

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

const repo = fileURLToPath(new URL('../../', import.meta.url));
const roots = {
  '/roomcanvas_static/': join(repo, 'custom_components', 'roomcanvas', 'frontend'),
  '/api/roomcanvas/bundle/example/': join(repo, 'custom_components', 'roomcanvas', 'example'),
};
const TYPES = { '.js': 'text/javascript', '.json': 'application/json', '.html': 'text/html' };
const LIGHT = '--card-background-color: #fff; --primary-text-color: #212121;';
const DARK =
  '--card-background-color: #1c1c1c; --primary-text-color: #e1e1e1; --ha-card-border-color: #333;';
const PAGE = `<!doctype html><html><head><meta charset="utf-8"><style>
html, body { margin: 0; height: 100%; font-family: Roboto, sans-serif; }
body { box-sizing: border-box; padding: 8px; background: ${args.dark ? '#111' : '#fafafa'}; }
#slot { height: 100%; ${args.dark ? DARK : LIGHT} }
</style></head><body><div id="slot"></div></body></html>`;

const server = createServer((request, response) => {
  const path = new URL(request.url ?? '/', 'http://localhost').pathname;
  if (path === '/') {
    response.writeHead(200, { 'content-type': TYPES['.html'] }).end(PAGE);
    return;
  }
  for (const [prefix, root] of Object.entries(roots)) {
    if (!path.startsWith(prefix)) continue;
    const file = normalize(join(root, path.slice(prefix.length)));
    if (!file.startsWith(root + sep)) break;
    readFile(file).then(
      (body) => {
        const type = /** @type {Record<string, string>} */ (TYPES)[extname(file)];
        response.writeHead(200, { 'content-type': type ?? 'application/octet-stream' }).end(body);
      },
      () => {
        response.writeHead(404).end();
      },
    );
    return;
  }
  response.writeHead(404).end();
});
await new Promise((done) => {
  server.listen(0, '127.0.0.1', () => {
    done(undefined);
  });
});
const address = server.address();
const origin = `http://127.0.0.1:${typeof address === 'object' && address ? address.port : 0}`;
/** @type {unknown} */
const parsedBundle = JSON.parse(
  await readFile(join(roots['/api/roomcanvas/bundle/example/'], 'bundle.json'), 'utf8'),
);
const bundle = /** @type {Bundle} */ (parsedBundle);

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM_PATH ?? '/usr/bin/chromium',
  args: [
    '--headless',
    '--no-sandbox',
    '--disable-quic',
    '--no-first-run',
    '--disable-background-networking',
    '--disable-component-update',
    '--disable-sync',
    '--enable-unsafe-swiftshader',
  ],
});
const probesFile = ensureProbes();
await mkdir(outDir, { recursive: true });

for (const size of sizes) {
  for (const mode of modes) {
    const page = await browser.newPage({ viewport: size });
    await page.clock.setFixedTime(at);
    await page.addInitScript({ path: probesFile });
    await page.goto(`${origin}/`);
    await page.addScriptTag({ type: 'module', url: '/roomcanvas_static/roomcanvas-card.js' });
    await page.evaluate(() => customElements.whenDefined('roomcanvas-card'));
    await page.evaluate(
      async ({ mode, bundle, now, dark, extra }) => {
        /** @type {Record<string, HassEntityState>} */
        const states = {};
        /** @type {(entity: string, value: number) => void} */
        const put = (entity, value) => {
          states[entity] = {
            entity_id: entity,
            state: String(value),
            attributes: {},
            last_changed: now,
            last_updated: now,
          };
        };
        /** @type {Record<string, { temperature: string }>} */
        const rooms = {};
        for (const [i, room] of bundle.rooms.entries()) {
          const entity = `sensor.${room.id}_mean_temperature`;
          rooms[room.id] = { temperature: entity };
          put(entity, 17 + (i * 9) / Math.max(1, bundle.rooms.length - 1));
        }
        /** @type {Record<string, { temperature: string }>} */
        const sensors = {};
        for (const [i, sensor] of bundle.sensors.entries()) {
          const entity = `sensor.${sensor.sensor}_temperature`;
          sensors[sensor.sensor] = { temperature: entity };
          put(entity, 16 + (i * 10) / Math.max(1, bundle.sensors.length - 1));
        }
        put('sensor.outdoor_temperature', 4);
        /** @type {(entity: string) => number} */
        const value = (entity) => Number(states[entity]?.state);
        /** @type {LiveValues} */
        const live = {
          units: { temperature: '°C', humidity: '%', pressure: 'hPa' },
          sensors: Object.fromEntries(
            Object.entries(sensors).map(([id, per]) => [
              id,
              {
                temperature: {
                  entity_id: per.temperature,
                  value: value(per.temperature),
                  problem: null,
                },
              },
            ]),
          ),
          rooms: Object.fromEntries(
            Object.entries(rooms).map(([id, per]) => [
              id,
              {
                window: null,
                temperature: {
                  value: value(per.temperature),
                  sensor_mean: null,
                  interpolated: true,
                  boundary: null,
                  boundary_gain: 0,
                  open: false,
                },
              },
            ]),
          ),
          openings: {},
          outdoor: { temperature: { value: 4, entity_id: 'sensor.outdoor_temperature' } },
        };
        const files = Object.fromEntries(
          Object.keys(bundle.files).map((name) => [name, `/api/roomcanvas/bundle/example/${name}`]),
        );
        /** @type {HomeAnswer} */
        const answer = {
          entry_id: 'example',
          title: bundle.name,
          bundle,
          files,
          sensors,
          rooms,
          outdoor: { temperature: 'sensor.outdoor_temperature', humidity: null },
          idw_power: 2,
          stale_after_s: null,
          boundaries: { rule: 'boundary', closed_gain: 0.02, r_si: 0.13, rooms: {} },
        };
        /** @type {HomeAssistant} */
        const hass = {
          states,
          themes: { darkMode: dark },
          language: 'en',
          config: { unit_system: { temperature: '°C' } },
          callWS: (message) =>
            message.type === 'roomcanvas/home'
              ? /** @type {Promise<never>} */ (Promise.resolve(answer))
              : Promise.reject(new Error('unknown command')),
          fetchWithAuth: (url) => fetch(url),
          connection: {
            subscribeMessage: (callback) => {
              setTimeout(() => {
                callback(/** @type {never} */ ({ values: live }));
              }, 0);
              return Promise.resolve(() => Promise.resolve());
            },
          },
        };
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
      { mode, bundle, now: at.toISOString(), dark: args.dark, extra: extraConfig },
    );
    const name = `mode-${mode}-${String(size.width)}x${String(size.height)}${args.dark ? '-dark' : ''}.png`;
    await page.screenshot({ path: join(outDir, name) });
    console.log(join(outDir, name));
    await page.close();
  }
}
await browser.close();
server.close();
