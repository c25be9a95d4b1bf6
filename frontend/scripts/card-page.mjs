/**
 * What the scripts that drive the built card in headless Chromium share (bench-render.mjs,
 * mode-screenshots.mjs): a local server of the committed build and the example bundle, Chromium
 * with software WebGL, a page with the card defined and its test hook, and a stand-in for Home
 * Assistant showing the example home with given values (what the integration would push, no
 * window boundaries).
 */
import { readFile } from 'node:fs/promises';
import { createServer } from 'node:http';
import { extname, join, normalize, sep } from 'node:path';
import { fileURLToPath } from 'node:url';

import { ensureProbes } from './probes-build.mjs';

export { launchChromium } from './chromium.mjs';

/** @typedef {import('../src/home.js').Bundle} Bundle */
/** @typedef {import('../src/home.js').HomeAnswer} HomeAnswer */
/** @typedef {import('../src/types.js').HomeAssistant} HomeAssistant */
/** @typedef {import('../src/types.js').HassEntityState} HassEntityState */
/** @typedef {import('../src/live.js').LiveValues} LiveValues */

/**
 * The values of the example home's stand-in: each room's mean and each sensor (°C, in the
 * bundle's order), the outdoor value, the time they were reported, and the theme.
 * @typedef {{ rooms: number[], sensors: number[], outdoor: number, now: string, dark: boolean }} ExampleValues
 */

const repo = fileURLToPath(new URL('../../', import.meta.url));
const ROOTS = {
  '/roomcanvas_static/': join(repo, 'custom_components', 'roomcanvas', 'frontend'),
  '/api/roomcanvas/bundle/example/': join(repo, 'custom_components', 'roomcanvas', 'example'),
};
const TYPES = { '.js': 'text/javascript', '.json': 'application/json', '.html': 'text/html' };

/**
 * Serves `page` at `/`, the committed card build and the example bundle; returns the origin,
 * the example bundle and a way to stop.
 * @param {string} page
 * @returns {Promise<{ origin: string, bundle: Bundle, close: () => void }>}
 */
export async function startCardServer(page) {
  const server = createServer((request, response) => {
    const path = new URL(request.url ?? '/', 'http://localhost').pathname;
    if (path === '/') {
      response.writeHead(200, { 'content-type': TYPES['.html'] }).end(page);
      return;
    }
    for (const [prefix, root] of Object.entries(ROOTS)) {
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
  const parsed = JSON.parse(
    await readFile(join(ROOTS['/api/roomcanvas/bundle/example/'], 'bundle.json'), 'utf8'),
  );
  return {
    origin,
    bundle: /** @type {Bundle} */ (parsed),
    close: () => {
      server.close();
    },
  };
}

/**
 * A new page at `origin` with the card defined, its test hook (`card.sceneForTesting`) and the
 * example home's stand-in (`window.exampleHass`, see `exampleHass`); `before` runs first (to pin
 * the clock, say).
 * @param {import('playwright-core').Browser} browser
 * @param {string} origin
 * @param {{ width: number, height: number }} viewport
 * @param {(page: import('playwright-core').Page) => Promise<void>} [before]
 */
export async function openCardPage(browser, origin, viewport, before) {
  const page = await browser.newPage({ viewport });
  if (before !== undefined) await before(page);
  await page.addInitScript({ path: ensureProbes() });
  await page.addInitScript(`window.exampleHass = ${exampleHass.toString()};`);
  await page.goto(`${origin}/`);
  await page.addScriptTag({ type: 'module', url: '/roomcanvas_static/roomcanvas-card.js' });
  await page.evaluate(() => customElements.whenDefined('roomcanvas-card'));
  return page;
}

/**
 * Page function (run in the page, from its source: self-contained): a `hass` showing the
 * example bundle with the given values, answering `roomcanvas/home` and pushing the live values
 * once subscribed.
 * @param {Bundle} bundle
 * @param {ExampleValues} values
 * @returns {HomeAssistant}
 */
export function exampleHass(bundle, values) {
  /** @type {Record<string, HassEntityState>} */
  const states = {};
  /** @type {(entity: string, value: number) => void} */
  const put = (entity, value) => {
    states[entity] = {
      entity_id: entity,
      state: String(value),
      attributes: {},
      last_changed: values.now,
      last_updated: values.now,
    };
  };
  /** @type {Record<string, { temperature: string }>} */
  const rooms = {};
  for (const [i, room] of bundle.rooms.entries()) {
    const entity = `sensor.${room.id}_mean_temperature`;
    rooms[room.id] = { temperature: entity };
    put(entity, values.rooms[i] ?? 21);
  }
  /** @type {Record<string, { temperature: string }>} */
  const sensors = {};
  for (const [i, sensor] of bundle.sensors.entries()) {
    const entity = `sensor.${sensor.sensor}_temperature`;
    sensors[sensor.sensor] = { temperature: entity };
    put(entity, values.sensors[i] ?? 21);
  }
  put('sensor.outdoor_temperature', values.outdoor);
  /** @type {(entity: string) => number} */
  const value = (entity) => Number(states[entity]?.state);
  /** @type {LiveValues} */
  const live = {
    units: { temperature: '°C', humidity: '%', pressure: 'hPa' },
    sensors: Object.fromEntries(
      Object.entries(sensors).map(([id, per]) => [
        id,
        {
          temperature: { entity_id: per.temperature, value: value(per.temperature), problem: null },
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
    outdoor: { temperature: { value: values.outdoor, entity_id: 'sensor.outdoor_temperature' } },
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
    boundaries: {
      rule: 'boundary',
      closed_gain: 0.02,
      other_room_gain: 0.5,
      r_si: 0.13,
      rooms: {},
    },
  };
  return {
    states,
    themes: { darkMode: values.dark },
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
}
