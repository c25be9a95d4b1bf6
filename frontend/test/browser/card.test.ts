/**
 * The built card in headless Chromium with the example home served like the integration serves
 * it and a fake `hass`: it loads, draws and colours the home, labels it, follows `hass`, reacts to
 * taps and hovering, frees the GPU when removed, and explains itself when something is wrong.
 *
 * Over 500 lines: one browser and one served home for all of it, since starting Chromium and
 * loading the home cost more than the tests themselves; each `describe` is one concern.
 */
import { readFileSync } from 'node:fs';
import { mkdir, readFile } from 'node:fs/promises';
import { join } from 'node:path';

import type { Browser, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';

import type { RoomCanvasCard } from '../../src/card/roomcanvas-card.js';
import type { RoomCanvasCardConfig } from '../../src/config/card-config.js';
import { colourFor, type Rgb } from '../../src/colour-scale.js';
import {
  decodeField,
  idw,
  sampleDistance,
  type DistanceAtlasSpec,
} from '../../src/distance-atlas.js';
import type { Vec3 } from '../../src/home.js';
import {
  EXAMPLE_BUNDLE,
  exampleAnswer,
  exampleStates,
  roomEntity,
  sensorEntity,
  type FakeHassSpec,
} from './fake-home.js';
import { decodePng } from '../unit/png.js';
import {
  addCard as mountCard,
  canvasPicture as readCanvas,
  framesDrawnOver,
  openCardPage as openPage,
  pixelAt,
  roomFloorPixels,
  settle,
  waitForRest,
  warmth,
  type Picture,
  type ScreenPoint,
} from './page-helpers.js';
import {
  ARTIFACTS_DIR,
  ENTRY_PATH,
  EXAMPLE_DIR,
  STATIC_PATH,
  launchChromium,
  startServer,
  type TestServer,
  pinDaytime,
} from './harness.js';

declare global {
  interface Window {
    /** Frames drawn per card id, counted from the card's `roomcanvas-rendered` events. */
    renders: Record<string, number>;
    /** `hass-more-info` events seen by the page. */
    moreInfo: string[];
  }
}

const CARD = 'roomcanvas-card';
const CONFIG: RoomCanvasCardConfig = { type: `custom:${CARD}`, title: 'Our flat' };

let server: TestServer;
let browser: Browser;
let page: Page;
const pageErrors: string[] = [];
const requests: string[] = [];

/** The test page (page-helpers' opener) with a fixed clock and more-info dialogs recorded. */
function openCardPage(init?: () => void, touch = false): Promise<Page> {
  return openPage(browser, server, pageErrors, {
    viewport: { width: 800, height: 700 },
    touch,
    before: async (newPage) => {
      newPage.on('request', (request) => requests.push(new URL(request.url()).pathname));
      if (init) await newPage.addInitScript(init);
      await pinDaytime(newPage);
      await newPage.addInitScript(() => {
        window.moreInfo = [];
        document.addEventListener('hass-more-info', (event) => {
          window.moreInfo.push((event as CustomEvent<{ entityId: string }>).detail.entityId);
        });
      });
    },
  });
}

function homeSpec(
  temperatures: Record<string, number | 'unavailable'> = {},
  extra: Partial<FakeHassSpec> = {},
): FakeHassSpec {
  return { answer: exampleAnswer(), states: exampleStates(temperatures), ...extra };
}

function setHass(target: Page, id: string, spec: FakeHassSpec): Promise<void> {
  return target.evaluate(
    ({ id, spec }) => {
      const card = document.getElementById(id) as RoomCanvasCard | null;
      if (card !== null) card.hass = window.makeHass(spec);
    },
    { id, spec },
  );
}

function setConfig(target: Page, id: string, config: RoomCanvasCardConfig): Promise<void> {
  return target.evaluate(
    ({ id, config }) => {
      (document.getElementById(id) as RoomCanvasCard | null)?.setConfig(config);
    },
    { id, config },
  );
}

/** The colour the scene was handed for a room (sRGB 0..1), or null. */
function roomColour(target: Page, id: string, room: string): Promise<Rgb | null> {
  return target.evaluate(
    ({ id, room }) =>
      (document.getElementById(id) as RoomCanvasCard | null)?.sceneForTesting?.values?.rooms[room]
        ?.colour ?? null,
    { id, room },
  );
}

function renderCount(target: Page, id: string): Promise<number> {
  return target.evaluate((id) => window.renders[id] ?? 0, id);
}

async function waitForRenders(target: Page, id: string, atLeast: number): Promise<void> {
  await target.waitForFunction(
    ({ id, atLeast }) => (window.renders[id] ?? 0) >= atLeast,
    { id, atLeast },
    { timeout: 20_000 },
  );
}

/** Waits until the card's home is loaded and drawn at least once. */
async function waitForHome(target: Page, id: string): Promise<void> {
  await target.waitForFunction(
    (id) => {
      const card = document.getElementById(id) as RoomCanvasCard | null;
      return card?.sceneForTesting !== undefined && (window.renders[id] ?? 0) > 0;
    },
    id,
    { timeout: 30_000 },
  );
}

/** Text of the card's shadow DOM, whitespace collapsed. */
function cardText(target: Page, id: string): Promise<string> {
  return target.evaluate((id) => {
    const text = document.getElementById(id)?.shadowRoot?.textContent ?? '';
    return text.replace(/\s+/g, ' ').trim();
  }, id);
}

/** A point of the canvas: CSS pixels from its top left. */
/** The card's canvas as pixels (page-helpers' reader), saved as an artifact when named. */
function canvasPicture(target: Page, id: string, file?: string): Promise<Picture> {
  return readCanvas(target, id, file === undefined ? undefined : join(ARTIFACTS_DIR, file));
}

function distinctColours(picture: Picture): number {
  const colours = new Set<number>();
  for (let i = 0; i < picture.data.length; i += 4) {
    colours.add(
      ((picture.data[i] ?? 0) << 16) |
        ((picture.data[i + 1] ?? 0) << 8) |
        (picture.data[i + 2] ?? 0),
    );
  }
  return colours.size;
}

function meanLuminance(picture: Picture): number {
  let sum = 0;
  for (let i = 0; i < picture.data.length; i += 4) {
    sum +=
      0.2126 * (picture.data[i] ?? 0) +
      0.7152 * (picture.data[i + 1] ?? 0) +
      0.0722 * (picture.data[i + 2] ?? 0);
  }
  return sum / (picture.data.length / 4);
}

/** Hue angle in degrees, and chroma, of an sRGB pixel. */
function hue([r, g, b]: [number, number, number]): { angle: number; chroma: number } {
  const max = Math.max(r, g, b);
  const min = Math.min(r, g, b);
  const chroma = max - min;
  if (chroma === 0) return { angle: 0, chroma };
  let angle: number;
  if (max === r) angle = ((g - b) / chroma) % 6;
  else if (max === g) angle = (b - r) / chroma + 2;
  else angle = (r - g) / chroma + 4;
  return { angle: (angle * 60 + 360) % 360, chroma };
}

/**
 * The value the distance-atlas spec gives at a point of a room for the sensors' values in
 * `spec`: each field sampled with `sampleDistance`, then IDW (power 2), from the example's atlas
 * PNGs, by the integration's rule for openings: the outside field carries the room's closed
 * glass (its air − k · (air − outdoor)) at the closed gain; the balcony's outdoor sensor does not
 * reach an indoor room; a sensor of another room weighs the other-room gain.
 */
function referenceValue(spec: FakeHassSpec, point: Vec3, room: string): number {
  const atlas = EXAMPLE_BUNDLE.distance_volumes as DistanceAtlasSpec;
  const planes = new Map<string, Uint8Array>();
  const plane = (ref: { image: string; channel: number }): Uint8Array => {
    let result = planes.get(ref.image);
    if (result === undefined) {
      result = decodePng(readFileSync(join(EXAMPLE_DIR, ref.image))).planes[ref.channel];
      if (result === undefined) throw new Error(`no plane in ${ref.image}`);
      planes.set(ref.image, result);
    }
    return result;
  };
  const valueOf = (entity: string): number | null => {
    const state = spec.states[entity]?.state;
    return state === undefined || Number.isNaN(Number(state)) ? null : Number(state);
  };
  const answer = spec.answer ?? exampleAnswer();
  const outdoor = valueOf(sensorEntity('balcony', 'temperature'));
  const air = valueOf(roomEntity(room, 'temperature'));
  const glass = answer.boundaries.rooms[room];
  const outdoorSensors = new Set(
    EXAMPLE_BUNDLE.sensors.filter((s) => s.outdoor).map((s) => s.sensor),
  );
  const sensorRooms = new Map(EXAMPLE_BUNDLE.sensors.map((s) => [s.sensor, s.room]));
  const value = idw(
    Object.entries(atlas.fields)
      .filter(([id]) => (id === 'outside' ? glass !== undefined : !outdoorSensors.has(id)))
      .map(([id, field]) => {
        const distance = sampleDistance(
          decodeField(atlas, id, plane),
          atlas,
          field.position,
          point,
        );
        // A weight gain g is the distance divided by √g.
        if (id !== 'outside' || glass === undefined) {
          const own = sensorRooms.get(id);
          const gain = own !== undefined && own !== room ? answer.boundaries.other_room_gain : 1;
          return {
            value: valueOf(sensorEntity(id, 'temperature')),
            distance: distance === null ? null : distance / Math.sqrt(gain),
          };
        }
        return {
          value: air === null || outdoor === null ? null : air - glass.k * (air - outdoor),
          distance: distance === null ? null : distance / Math.sqrt(answer.boundaries.closed_gain),
        };
      }),
    2,
  );
  if (value === null) throw new Error('no reference value there');
  return value;
}

beforeAll(async () => {
  server = await startServer();
  browser = await launchChromium();
  page = await openCardPage();
  await mkdir(ARTIFACTS_DIR, { recursive: true });
});

afterAll(async () => {
  await browser.close();
  await server.close();
});

describe('roomcanvas-card in headless Chromium', () => {
  it('has WebGL2 available in the page', async () => {
    const version = await page.evaluate(() => {
      const gl = document.createElement('canvas').getContext('webgl2');
      return gl?.getParameter(gl.VERSION) as string | undefined;
    });
    expect(version).toMatch(/^WebGL 2\.0/);
  });

  it('loads the home, colours it by room and shows the legend in °C', async () => {
    await mountCard(
      page,
      'main',
      { ...CONFIG, labels: false, sensors: false },
      homeSpec({ living: 25.5, bedroom: 16.5, kitchen: 21 }),
      { height: 480 },
    );
    await waitForHome(page, 'main');
    const picture = await canvasPicture(page, 'main', 'card-rooms.png');
    expect(distinctColours(picture)).toBeGreaterThan(200);

    const text = await cardText(page, 'main');
    expect(text).toContain('Temperature (°C)');

    const living = await roomFloorPixels(page, 'main', 'living');
    const bedroom = await roomFloorPixels(page, 'main', 'bedroom');
    expect(living.length).toBeGreaterThan(10);
    expect(bedroom.length).toBeGreaterThan(5);
    const livingPixels = living.map((p) => pixelAt(picture, p));
    const bedroomPixels = bedroom.map((p) => pixelAt(picture, p));
    // The hot room is on the warm side, the cold one on the cold side.
    const share = (pixels: [number, number, number][], test: (w: number) => boolean): number =>
      pixels.filter((pixel) => test(warmth(pixel))).length / pixels.length;
    expect(share(livingPixels, (w) => w > 25)).toBeGreaterThan(0.98);
    expect(share(bedroomPixels, (w) => w < -25)).toBeGreaterThan(0.98);
    // Each room is one colour: light and shade change its brightness, not its hue.
    for (const pixels of [livingPixels, bedroomPixels]) {
      const angles = pixels.filter((p) => hue(p).chroma > 40).map((p) => hue(p).angle);
      expect(angles.length).toBeGreaterThan(pixels.length * 0.95);
      expect(Math.max(...angles) - Math.min(...angles)).toBeLessThan(20);
    }
  });

  it('fetches the 3D view as a separate chunk and the files with authentication', async () => {
    const entry = requests.indexOf(ENTRY_PATH);
    const chunk = requests.findIndex((path) =>
      new RegExp(`^${STATIC_PATH}chunks/scene-chunk-[\\w-]+\\.js$`).test(path),
    );
    expect(entry).toBeGreaterThanOrEqual(0);
    expect(chunk).toBeGreaterThan(entry);
    expect(requests).toContain('/api/roomcanvas/bundle/example/model.glb');
    expect(requests).toContain('/api/roomcanvas/bundle/example/structure.gltf');
    expect(await page.evaluate(() => window.wsCalls)).toContainEqual({ type: 'roomcanvas/home' });
  });

  it('updates only when a bound value changes, and recolours that room', async () => {
    const before = await renderCount(page, 'main');
    await setHass(page, 'main', homeSpec({ living: 25.5, bedroom: 16.5, kitchen: 21 }));
    await page.evaluate(
      () => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))),
    );
    expect(await renderCount(page, 'main')).toBe(before);

    await setHass(page, 'main', homeSpec({ living: 16, bedroom: 16.5, kitchen: 21 }));
    await waitForRenders(page, 'main', before + 1);
    const picture = await canvasPicture(page, 'main');
    const living = await roomFloorPixels(page, 'main', 'living');
    const cold = living.filter((point) => warmth(pixelAt(picture, point)) < -25);
    expect(cold.length).toBeGreaterThan(living.length * 0.95);
  });

  it('does not update for a new hass that only brings other states', async () => {
    const updates = await page.evaluate(async () => {
      const card = document.getElementById('main') as RoomCanvasCard;
      const element = card as unknown as { render(): unknown };
      let count = 0;
      const render = element.render.bind(card);
      element.render = () => {
        count += 1;
        return render();
      };
      const hass = card.hass;
      if (hass === undefined) throw new Error('no hass');
      const counts: number[] = [];
      for (const next of [
        // Every state change in the home: a new object, the same connection, theme, language.
        { ...hass, states: { ...hass.states } },
        { ...hass, states: {} },
        // What the card shows values in.
        { ...hass, language: 'de' },
        hass,
      ]) {
        card.hass = next;
        await card.updateComplete;
        counts.push(count);
      }
      delete (element as Partial<typeof element>).render;
      return counts;
    });
    expect(updates).toEqual([0, 0, 1, 2]);
  });

  it('greys a room without a value', async () => {
    await setHass(page, 'main', homeSpec({ living: 'unavailable', bedroom: 16.5 }));
    await expect
      .poll(async () => {
        const picture = await canvasPicture(page, 'main');
        const living = await roomFloorPixels(page, 'main', 'living');
        const grey = living.filter((p) => hue(pixelAt(picture, p)).chroma < 12);
        return grey.length / living.length;
      })
      .toBeGreaterThan(0.95);
  });

  it('opens the more-info dialog of the room mean when a room is tapped', async () => {
    const [point] = await roomFloorPixels(page, 'main', 'kitchen');
    if (point === undefined) throw new Error('kitchen not visible');
    const box = await page.locator('#main canvas').boundingBox();
    if (box === null) throw new Error('no canvas box');
    await page.mouse.click(box.x + point.x, box.y + point.y);
    await expect
      .poll(() => page.evaluate(() => window.moreInfo))
      .toEqual([roomEntity('kitchen', 'temperature')]);
  });

  it('shows °F from the user unit system', async () => {
    await setHass(page, 'main', {
      ...homeSpec({ living: 78, bedroom: 62 }),
      unit: '°F',
    });
    await expect.poll(() => cardText(page, 'main')).toContain('Temperature (°F)');
    expect(await cardText(page, 'main')).toContain('70');
  });

  it('marks values outside a set scale in the legend', async () => {
    const main = { ...CONFIG, labels: false, sensors: false };
    await setConfig(page, 'main', { ...main, min: 16, max: 26 });
    await setHass(page, 'main', homeSpec({ living: 29.2, bedroom: 12.4 }));
    await expect.poll(() => cardText(page, 'main')).toContain('◀ 12.4 °C');
    expect(await cardText(page, 'main')).toContain('29.2 °C ▶');
    expect(await cardText(page, 'main')).toContain('fixed 16–26 °C');
    // By default the range reaches the values: nothing is beyond it.
    await setConfig(page, 'main', main);
    await expect.poll(() => cardText(page, 'main')).toContain('auto 12–30 °C');
    expect(await cardText(page, 'main')).not.toContain('▶');
  });

  it("keeps the legend's tick labels inside the card under Home Assistant's line height", async () => {
    await setHass(page, 'main', homeSpec({ living: 21, bedroom: 22 }));
    await expect.poll(() => cardText(page, 'main')).toContain('Temperature (°C)');
    // Home Assistant's pages set a 20 px line height, which the card's texts inherit.
    const outside = await page.evaluate(() => {
      document.body.style.lineHeight = '20px';
      const root = document.getElementById('main')?.shadowRoot;
      const frame = root?.querySelector('ha-card');
      if (!root || !frame) return null;
      const bottom = frame.getBoundingClientRect().bottom - frame.clientTop;
      const ticks = [...root.querySelectorAll('.legend-ticks span')];
      return ticks.length === 0
        ? null
        : ticks.map((tick) => tick.getBoundingClientRect().bottom - bottom).filter((d) => d > 0);
    });
    await page.evaluate(() => {
      document.body.style.lineHeight = '';
    });
    expect(outside).toEqual([]);
  });

  it('by default colours two rooms 1 K apart clearly differently, on an automatic range', async () => {
    // Every other room (and the balcony, outdoors) at 21 °C: the range is comfort ±2 K.
    await setHass(page, 'main', homeSpec({ living: 21, bedroom: 22 }));
    await expect.poll(() => cardText(page, 'main')).toContain('auto 19–23 °C');
    await waitForRest(page, 'main');
    const living = await roomColour(page, 'main', 'living');
    const bedroom = await roomColour(page, 'main', 'bedroom');
    if (living === null || bedroom === null) throw new Error('no room colours');
    // The warmer room is a clear salmon (a quarter of the ramp from the white middle).
    expect(Math.hypot(...bedroom.map((c, i) => c - (living[i] ?? 0)))).toBeGreaterThan(0.35);
    const picture = await canvasPicture(page, 'main', 'card-rooms-1k.png');
    await page.locator('#main').screenshot({ path: join(ARTIFACTS_DIR, 'card-legend-auto.png') });
    const pixels = async (room: string): Promise<[number, number, number][]> =>
      (await roomFloorPixels(page, 'main', room)).map((p) => pixelAt(picture, p));
    const share = (list: [number, number, number][], test: (w: number) => boolean): number =>
      list.filter((pixel) => test(warmth(pixel))).length / list.length;
    // On the fixed 16–26 °C scale 22 °C was a faint pink (red − blue about 44 of 255).
    expect(share(await pixels('bedroom'), (w) => w > 60)).toBeGreaterThan(0.95);
    expect(share(await pixels('living'), (w) => Math.abs(w) < 20)).toBeGreaterThan(0.95);
  });

  it('reads the distance atlas PNGs bit for bit the way the card does', async () => {
    const atlas = exampleAnswer().bundle.distance_volumes as { images: { file: string }[] };
    for (const { file } of atlas.images.slice(0, 4)) {
      const png = await readFile(join(EXAMPLE_DIR, file));
      const expected = decodePng(png).planes[0] ?? new Uint8Array();
      const browserBase64 = await page.evaluate(async (base64) => {
        const bytes = Uint8Array.from(atob(base64), (c) => c.charCodeAt(0));
        // The same calls as the scene's decodeImagePlanes.
        const bitmap = await createImageBitmap(new Blob([bytes], { type: 'image/png' }), {
          premultiplyAlpha: 'none',
          colorSpaceConversion: 'none',
        });
        const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
        const context = canvas.getContext('2d', { willReadFrequently: true });
        if (context === null) throw new Error('no 2D context');
        context.drawImage(bitmap, 0, 0);
        const { data } = context.getImageData(0, 0, bitmap.width, bitmap.height, {
          colorSpace: 'srgb',
        });
        // The red plane, handed back as base64 (an array of numbers takes seconds to hand over).
        let text = '';
        for (let p = 0; p < data.length; p += 4) text += String.fromCharCode(data[p] ?? 0);
        return btoa(text);
      }, png.toString('base64'));
      const browserPlane = Buffer.from(browserBase64, 'base64');
      expect(browserPlane.length).toBe(expected.length);
      const differing = browserPlane.filter((value, i) => value !== expected[i]).length;
      expect(differing).toBe(0);
    }
  });

  it('interpolates over the surfaces from the sensors, without leaking through walls', async () => {
    await mountCard(
      page,
      'surfaces',
      { ...CONFIG, mode: 'surfaces', labels: false, sensors: false },
      homeSpec({ bedroom: 26, living: 16 }),
      { height: 480 },
    );
    await waitForHome(page, 'surfaces');
    await page.locator('#surfaces').scrollIntoViewIfNeeded();
    const text = await cardText(page, 'surfaces');
    expect(text).not.toContain('needs the home');
    const picture = await canvasPicture(page, 'surfaces', 'card-surfaces.png');
    const bedroom = await roomFloorPixels(page, 'surfaces', 'bedroom');
    const living = await roomFloorPixels(page, 'surfaces', 'living');
    expect(bedroom.length).toBeGreaterThan(5);
    expect(living.length).toBeGreaterThan(10);
    const warmShare = (points: ScreenPoint[]): number =>
      points.filter((p) => warmth(pixelAt(picture, p)) > 15).length / points.length;
    const coldShare = (points: ScreenPoint[]): number =>
      points.filter((p) => warmth(pixelAt(picture, p)) < -15).length / points.length;
    // The hot sensor's room is warm up to the shared wall, the cold sensors' room cold up to it.
    expect(warmShare(bedroom)).toBeGreaterThan(0.6);
    expect(coldShare(living)).toBeGreaterThan(0.6);
    // Floor points within `reach` metres of the wall between the two rooms (plan x = 4).
    const nearWall = (room: string, reach: number): Promise<ScreenPoint[]> =>
      page.evaluate(
        ({ room, reach }) => {
          const hook = (document.getElementById('surfaces') as RoomCanvasCard | null)
            ?.sceneForTesting;
          if (hook === undefined) return [];
          return hook
            .visibleFloorPoints(room)
            .filter((p) => Math.abs(p[0] - 4) < reach && p[2] > -4.2)
            .map((p) => hook.project(p));
        },
        { room, reach },
      );
    // The cut wall hides the bedroom's floor right at the wall from this view; the living room's
    // side, where the hot sensor's colour would leak to, is seen up to the wall.
    const bedroomNearWall = await nearWall('bedroom', 1.4);
    const livingNearWall = await nearWall('living', 0.9);
    expect(bedroomNearWall.length).toBeGreaterThan(0);
    expect(livingNearWall.length).toBeGreaterThan(0);
    // Far from its sensor the bedroom fades towards the other sources, but stays warm.
    for (const point of bedroomNearWall) expect(warmth(pixelAt(picture, point))).toBeGreaterThan(5);
    await page.evaluate(() => document.getElementById('surfaces')?.parentElement?.remove());
    expect(coldShare(livingNearWall)).toBe(1);
  });

  it('shows the interpolated value of a tapped surface point in a bubble', async () => {
    const spec = homeSpec({ bedroom: 26, living: 16 });
    await mountCard(
      page,
      'tap',
      { ...CONFIG, mode: 'surfaces', labels: false, sensors: false },
      spec,
      { height: 480 },
    );
    await waitForHome(page, 'tap');
    await page.locator('#tap').scrollIntoViewIfNeeded();
    const sensor = EXAMPLE_BUNDLE.sensors.find((s) => s.room === 'bedroom');
    if (sensor === undefined) throw new Error('no bedroom sensor');
    // The visible bedroom floor point nearest below the hot sensor, and a cold living room one.
    const floorPoints = (room: string): Promise<{ point: Vec3; screen: ScreenPoint }[]> =>
      page.evaluate(
        ({ room }) => {
          const hook = (document.getElementById('tap') as RoomCanvasCard | null)?.sceneForTesting;
          if (hook === undefined) return [];
          return hook
            .visibleFloorPoints(room)
            .map((point) => ({ point, screen: hook.project(point) }));
        },
        { room },
      );
    const plan = (p: Vec3): number =>
      Math.hypot(p[0] - sensor.position[0], p[2] - sensor.position[2]);
    const [hot] = (await floorPoints('bedroom')).sort((a, b) => plan(a.point) - plan(b.point));
    const [cold] = (await floorPoints('living')).sort((a, b) => plan(b.point) - plan(a.point));
    if (hot === undefined || cold === undefined) throw new Error('floors not visible');
    const picture = await canvasPicture(page, 'tap');
    const box = await page.locator('#tap canvas').boundingBox();
    if (box === null) throw new Error('no canvas box');
    const bubbleText = (): Promise<string | null> =>
      page.evaluate(() => {
        const bubble = document.getElementById('tap')?.shadowRoot?.querySelector('.point-bubble');
        return bubble?.textContent.replace(/\s+/g, ' ').trim() ?? null;
      });
    const bubbleState = (): Promise<{ samplePoint: Vec3 } | undefined> =>
      page.evaluate(
        () =>
          (
            document.getElementById('tap') as unknown as {
              sceneForTesting?: { bubble?: { samplePoint: Vec3 } };
            } | null
          )?.sceneForTesting?.bubble,
      );
    const valueOf = (text: string | null): number => Number(/(-?[\d.]+) °C/.exec(text ?? '')?.[1]);
    const moreInfoBefore = (await page.evaluate(() => window.moreInfo)).length;

    await page.mouse.click(box.x + hot.screen.x, box.y + hot.screen.y);
    await expect.poll(bubbleText).toContain('Bedroom');
    const hotText = await bubbleText();
    await page.locator('#tap').screenshot({ path: join(ARTIFACTS_DIR, 'card-point-value.png') });
    const hotValue = valueOf(hotText);
    // Right below the 26 °C sensor the value is near it, far above the 21 °C of the other rooms.
    expect(hotValue).toBeGreaterThan(24);
    expect(hotValue).toBeLessThanOrEqual(26);
    // The value is the interpolation the spec defines (IDW over the sampled distances) there.
    const state = await bubbleState();
    if (state === undefined) throw new Error('no bubble state');
    const reference = referenceValue(spec, state.samplePoint, 'bedroom');
    expect(Math.abs(hotValue - reference)).toBeLessThan(0.15);
    // And it agrees with the colour drawn there: warm, of the scale's hue for that value.
    // The scale the card handed the scene: the automatic range over 16–26 °C here.
    const scale = await page.evaluate(
      () =>
        (document.getElementById('tap') as RoomCanvasCard | null)?.sceneForTesting?.values?.surfaces
          ?.scale,
    );
    if (scale === undefined) throw new Error('no surface scale');
    expect([scale.min, scale.max]).toEqual([16, 26]);
    const expected = colourFor(scale, hotValue).map((c) => Math.round(c * 255)) as [
      number,
      number,
      number,
    ];
    const drawn = pixelAt(picture, hot.screen);
    expect(warmth(drawn)).toBeGreaterThan(15);
    // Hue angles wrap round at 360°.
    const turn = Math.abs(hue(drawn).angle - hue(expected).angle) % 360;
    expect(Math.min(turn, 360 - turn)).toBeLessThan(15);
    // A tap in surfaces mode opens no dialog by itself; the bubble's Details button does.
    expect((await page.evaluate(() => window.moreInfo)).length).toBe(moreInfoBefore);
    await page.locator('#tap .point-details').click();
    await expect
      .poll(() => page.evaluate(() => window.moreInfo.slice(-1)))
      .toEqual([roomEntity('bedroom', 'temperature')]);

    // New values update the open bubble.
    await setHass(page, 'tap', homeSpec({ bedroom: 30, living: 16 }));
    await expect.poll(async () => valueOf(await bubbleText())).toBeGreaterThan(hotValue + 2);

    // A tap on the cold room moves it there; Escape closes it.
    await page.mouse.click(box.x + cold.screen.x, box.y + cold.screen.y);
    await expect.poll(bubbleText).toContain('Living room');
    const coldValue = valueOf(await bubbleText());
    expect(coldValue).toBeLessThan(19);
    expect(warmth(pixelAt(picture, cold.screen))).toBeLessThan(-15);
    await page.keyboard.press('Escape');
    await expect.poll(bubbleText).toBeNull();

    // Moving the camera closes it.
    await page.mouse.click(box.x + cold.screen.x, box.y + cold.screen.y);
    await expect.poll(bubbleText).toContain('Living room');
    await page.mouse.move(box.x + cold.screen.x, box.y + cold.screen.y);
    await page.mouse.down();
    await page.mouse.move(box.x + cold.screen.x + 60, box.y + cold.screen.y + 10, { steps: 5 });
    await page.mouse.up();
    await expect.poll(bubbleText).toBeNull();
    await page.evaluate(() => document.getElementById('tap')?.parentElement?.remove());
  });

  it('opens the value bubble with a finger on a touch screen', async () => {
    const phone = await openCardPage(undefined, true);
    await mountCard(
      phone,
      'finger',
      { ...CONFIG, mode: 'surfaces', labels: false, sensors: false },
      homeSpec({ bedroom: 26, living: 16 }),
      { height: 480 },
    );
    await waitForHome(phone, 'finger');
    const [point] = await roomFloorPixels(phone, 'finger', 'living');
    const box = await phone.locator('#finger canvas').boundingBox();
    if (point === undefined || box === null) throw new Error('living room not visible');
    await phone.touchscreen.tap(box.x + point.x, box.y + point.y);
    await expect
      .poll(() =>
        phone.evaluate(
          () =>
            document
              .getElementById('finger')
              ?.shadowRoot?.querySelector('.point-bubble')
              ?.textContent.replace(/\s+/g, ' ')
              .trim() ?? null,
        ),
      )
      .toMatch(/^1\d\.\d °C Living room Details ×$/);
    await phone.close();
  });

  it('flies to a stored view on demand, then stops drawing; saves, copies and deletes views', async () => {
    const kitchen = EXAMPLE_BUNDLE.rooms.find((r) => r.id === 'kitchen');
    const level = EXAMPLE_BUNDLE.levels.find((l) => l.id === kitchen?.level);
    if (kitchen === undefined || level === undefined) throw new Error('no kitchen');
    const cx = kitchen.polygon.reduce((a, p) => a + p[0], 0) / kitchen.polygon.length;
    const cy = kitchen.polygon.reduce((a, p) => a + p[1], 0) / kitchen.polygon.length;
    const target: Vec3 = [cx, level.elevation, -cy];
    const views = [
      { name: 'Kitchen', position: [cx + 2.5, level.elevation + 6, -cy + 3.5] as Vec3, target },
      { name: 'Overview', position: [cx - 12, level.elevation + 14, -cy + 12] as Vec3, target },
    ];
    await mountCard(
      page,
      'views',
      { ...CONFIG, labels: false, sensors: false, views, view: 'Overview' },
      homeSpec(),
      { height: 480 },
    );
    await waitForHome(page, 'views');
    await page.locator('#views').scrollIntoViewIfNeeded();
    const project = (point: Vec3): Promise<{ x: number; y: number }> =>
      page.evaluate(
        ({ point }) => {
          const hook = (document.getElementById('views') as RoomCanvasCard | null)?.sceneForTesting;
          if (hook === undefined) throw new Error('no scene');
          return hook.project(point);
        },
        { point },
      );
    const box = await page.locator('#views canvas').boundingBox();
    if (box === null) throw new Error('no canvas box');
    const centre = { x: box.width / 2, y: box.height / 2 };
    const near = (a: { x: number; y: number }, b: { x: number; y: number }): number =>
      Math.hypot(a.x - b.x, a.y - b.y);
    // The initial view looks at its target: it is in the middle of the canvas.
    expect(near(await project(target), centre)).toBeLessThan(2);
    const far: Vec3 = [target[0] + 3, target[1], target[2] - 2];
    const before = await project(far);

    const start = await waitForRest(page, 'views');
    await page.locator('#views .view-chip', { hasText: 'Kitchen' }).click();
    await waitForRenders(page, 'views', start + 1);
    const landed = await waitForRest(page, 'views');
    // A flight of frames (a jump would be one; the flight's clock starts on its first frame, so
    // however slowly this machine draws, landing takes another), then no frame at all.
    expect(landed - start).toBeGreaterThan(1);
    expect(await framesDrawnOver(page, 'views')).toBe(0);
    const after = await project(far);
    expect(near(after, before)).toBeGreaterThan(40);
    expect(near(await project(target), centre)).toBeLessThan(2);
    // The camera stands where the view says.
    const pose = await page.evaluate(
      () =>
        (document.getElementById('views') as unknown as { scene: { cameraPose: unknown } }).scene
          .cameraPose,
    );
    expect(pose).toEqual({
      position: views[0]?.position.map((v) => expect.closeTo(v, 3) as unknown),
      target: target.map((v) => expect.closeTo(v, 3) as unknown),
    });

    // Reset returns to the initial view.
    const beforeReset = await renderCount(page, 'views');
    await page.locator('#views .reset').click();
    await waitForRenders(page, 'views', beforeReset + 1);
    await waitForRest(page, 'views');
    expect(near(await project(far), before)).toBeLessThan(2);

    // Save the current view: a chip of this browser, kept in localStorage for the entry.
    await page.evaluate(() => {
      localStorage.clear();
      Object.defineProperty(navigator, 'clipboard', {
        configurable: true,
        value: {
          writeText: (text: string) => {
            (window as unknown as { copied: string }).copied = text;
            return Promise.resolve();
          },
        },
      });
    });
    await page.locator('#views .save-view').click();
    await expect.poll(() => cardText(page, 'views')).toContain('View 1');
    await page.locator('#views').screenshot({ path: join(ARTIFACTS_DIR, 'card-views.png') });
    // The view chips and the live chip of the time bar share the top left corner, one above the
    // other.
    const live = await page.locator('#views roomcanvas-time-bar').boundingBox();
    const chips = await page.locator('#views .views').boundingBox();
    expect(live).not.toBeNull();
    expect(chips).not.toBeNull();
    if (live !== null && chips !== null)
      expect(chips.y).toBeGreaterThanOrEqual(live.y + live.height);
    const stored = await page.evaluate(() => localStorage.getItem('roomcanvas-card.views.example'));
    expect(JSON.parse(stored ?? '[]')).toEqual([
      {
        name: 'View 1',
        position: views[1]?.position.map((v) => expect.closeTo(v, 2) as unknown),
        target: target.map((v) => expect.closeTo(v, 2) as unknown),
      },
    ]);
    await page.locator('#views .view-copy').click();
    await expect
      .poll(() => page.evaluate(() => (window as unknown as { copied?: string }).copied))
      .toMatch(/^- name: View 1\n {2}position: \[[-\d., ]+\]\n {2}target: \[[-\d., ]+\]\n$/);
    await page.locator('#views .view-delete').click();
    await expect.poll(() => page.locator('#views .view-chip.saved').count()).toBe(0);
    expect(await page.evaluate(() => localStorage.getItem('roomcanvas-card.views.example'))).toBe(
      null,
    );
    await page.evaluate(() => document.getElementById('views')?.parentElement?.remove());
  });

  it('labels the rooms with their names and values', async () => {
    await mountCard(page, 'labelled', CONFIG, homeSpec({ living: 23.4, bedroom: 18.2 }), {
      height: 480,
    });
    await waitForHome(page, 'labelled');
    await page.locator('#labelled').scrollIntoViewIfNeeded();
    const labels = await page.evaluate(() => {
      const hook = (document.getElementById('labelled') as RoomCanvasCard | null)?.sceneForTesting;
      return hook?.values?.rooms;
    });
    expect(labels?.living).toMatchObject({ name: 'Living room', value: '23.4 °C' });
    await canvasPicture(page, 'labelled', 'card-labels.png');
  });

  it('lights up the room under the mouse', async () => {
    await page.locator('#main').scrollIntoViewIfNeeded();
    const [point] = await roomFloorPixels(page, 'main', 'bedroom');
    if (point === undefined) throw new Error('bedroom not visible');
    const box = await page.locator('#main canvas').boundingBox();
    if (box === null) throw new Error('no canvas box');
    await page.mouse.move(box.x + 2, box.y + 2);
    await waitForRest(page, 'main');
    const before = pixelAt(await canvasPicture(page, 'main'), point);
    const renders = await renderCount(page, 'main');
    await page.mouse.move(box.x + point.x, box.y + point.y);
    await waitForRenders(page, 'main', renders + 1);
    const after = pixelAt(await canvasPicture(page, 'main'), point);
    expect(after[0] + after[1] + after[2]).toBeGreaterThan(before[0] + before[1] + before[2] + 30);
    await page.mouse.move(box.x + 2, box.y + 2);
  });

  it('follows a dark theme', async () => {
    const light = meanLuminance(await canvasPicture(page, 'main'));
    const before = await renderCount(page, 'main');
    await page.evaluate(() => {
      const card = document.getElementById('main');
      card?.style.setProperty('--card-background-color', '#1c1c1c');
      card?.style.setProperty('--primary-text-color', '#e1e1e1');
    });
    await setHass(page, 'main', { ...homeSpec({ living: 29.2, bedroom: 12.4 }), darkMode: true });
    await waitForRenders(page, 'main', before + 1);
    const dark = meanLuminance(await canvasPicture(page, 'main', 'card-dark.png'));
    expect(dark).toBeLessThan(light - 60);
  });

  it('waits with its first frame until it is on screen', async () => {
    await mountCard(page, 'below', CONFIG, homeSpec(), { offScreen: true });
    await page.waitForFunction(
      () =>
        (document.getElementById('below') as RoomCanvasCard | null)?.sceneForTesting !== undefined,
      undefined,
      { timeout: 20_000 },
    );
    await page.evaluate(
      () => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))),
    );
    expect(await renderCount(page, 'below')).toBe(0);
    await page.locator('#below').scrollIntoViewIfNeeded();
    await waitForRenders(page, 'below', 1);
  });

  it('draws again after the browser restores a lost WebGL context', async () => {
    await page.locator('#main').scrollIntoViewIfNeeded();
    await page.evaluate(() => {
      const canvas = document.getElementById('main')?.shadowRoot?.querySelector('canvas');
      const lose = canvas?.getContext('webgl2')?.getExtension('WEBGL_lose_context');
      if (!lose) throw new Error('no WEBGL_lose_context');
      (window as unknown as { lose: WEBGL_lose_context }).lose = lose;
      lose.loseContext();
    });
    await expect.poll(() => cardText(page, 'main')).toContain('graphics context was lost');
    const before = await renderCount(page, 'main');
    await page.evaluate(() => {
      (window as unknown as { lose: WEBGL_lose_context }).lose.restoreContext();
    });
    await waitForRenders(page, 'main', before + 1);
    expect(await cardText(page, 'main')).not.toContain('graphics context was lost');
    const picture = await canvasPicture(page, 'main');
    expect(distinctColours(picture)).toBeGreaterThan(200);
  });

  it('frees its WebGL context when removed and starts a new one when added back', async () => {
    const lost = await page.evaluate(() => {
      const card = document.getElementById('main');
      const canvas = card?.shadowRoot?.querySelector('canvas');
      const gl = canvas?.getContext('webgl2');
      if (!card || !canvas || !gl) throw new Error('card without a WebGL2 canvas');
      const slot = card.parentElement;
      card.remove();
      const result = { contextLost: gl.isContextLost(), canvasDetached: !canvas.isConnected };
      window.renders.main = 0;
      slot?.append(card);
      return result;
    });
    expect(lost).toEqual({ contextLost: true, canvasDetached: true });
    await page.locator('#main').scrollIntoViewIfNeeded();
    await waitForRenders(page, 'main', 1);
    expect(await page.locator('#main canvas').count()).toBe(1);
  });

  it('draws the home again when its entry reloads with other options, and keeps it otherwise', async () => {
    const target = await openCardPage();
    await mountCard(target, 'reload', CONFIG, homeSpec({ living: 23 }));
    await waitForRenders(target, 'reload', 1);
    const homeCalls = (): Promise<number> =>
      target.evaluate(
        () =>
          window.wsCalls.filter((m) => (m as { type?: string }).type === 'roomcanvas/home').length,
      );
    // The canvas the card draws on now, marked; a new view draws on a new canvas.
    const firstCanvasShown = (): Promise<boolean> =>
      target.evaluate(() => {
        const canvas = document.getElementById('reload')?.shadowRoot?.querySelector('canvas');
        return canvas?.dataset.first === 'yes';
      });
    await target.evaluate(() => {
      const canvas = document.getElementById('reload')?.shadowRoot?.querySelector('canvas');
      if (canvas !== null && canvas !== undefined) canvas.dataset.first = 'yes';
    });
    expect(await firstCanvasShown()).toBe(true);
    expect(await homeCalls()).toBe(1);
    // A reload with nothing new: the card subscribes again, asks for the home, keeps its view.
    await target.evaluate(() => {
      window.reloadEntry();
    });
    await expect.poll(homeCalls, { timeout: 10_000 }).toBe(2);
    await settle(target);
    expect(await firstCanvasShown()).toBe(true);
    // The window rule changed: the card builds its view anew from the new answer.
    const changed = { ...exampleAnswer(), idw_power: 3 };
    changed.boundaries = { ...changed.boundaries, rule: 'outdoor' };
    await target.evaluate((answer) => {
      window.reloadEntry(answer);
    }, changed);
    await expect.poll(firstCanvasShown, { timeout: 10_000 }).toBe(false);
    await expect
      .poll(
        () =>
          target.evaluate(
            () => document.getElementById('reload')?.shadowRoot?.querySelector('canvas') !== null,
          ),
        { timeout: 30_000 },
      )
      .toBe(true);
    expect(await homeCalls()).toBeGreaterThanOrEqual(4);
    await target.close();
  });

  it('explains a websocket error instead of breaking', async () => {
    const target = await openCardPage();
    await mountCard(target, 'ambiguous', CONFIG, {
      answer: null,
      states: {},
      wsError: { code: 'ambiguous_entry', message: 'Several entries' },
    });
    await expect
      .poll(() => cardText(target, 'ambiguous'))
      .toContain("there are several RoomCanvas homes; set 'entry'");
    await mountCard(
      target,
      'entry',
      { ...CONFIG, entry: 'nope' },
      {
        answer: null,
        states: {},
        wsError: { code: 'no_entry', message: 'No entry' },
      },
    );
    await expect
      .poll(() => cardText(target, 'entry'))
      .toContain("there is no RoomCanvas home with entry id 'nope'");
    expect(await target.evaluate(() => window.wsCalls)).toContainEqual({
      type: 'roomcanvas/home',
      entry_id: 'nope',
    });
    await target.close();
  });

  it('explains a failed fetch and a damaged model file', async () => {
    const target = await openCardPage();
    await mountCard(target, 'missing', CONFIG, {
      answer: exampleAnswer({ 'model.glb': '/api/roomcanvas/bundle/example/missing.glb' }),
      states: {},
    });
    await expect
      .poll(() => cardText(target, 'missing'))
      .toContain('model.glb could not be fetched (HTTP 404)');
    await mountCard(target, 'damaged', CONFIG, {
      answer: exampleAnswer({ 'model.glb': '/damaged/model.glb' }),
      states: {},
    });
    await expect.poll(() => cardText(target, 'damaged')).toContain('model files are damaged');
    expect(await target.locator('#damaged canvas').count()).toBe(0);
    await target.close();
  });

  it('rejects a bad config with a message naming the key and the allowed values', async () => {
    const message = await page.evaluate(() => {
      try {
        document.createElement('roomcanvas-card').setConfig({
          type: 'custom:roomcanvas-card',
          mode: 'heatmap' as 'rooms',
        });
        return 'no error';
      } catch (error) {
        return error instanceof Error ? error.message : String(error);
      }
    });
    expect(message).toContain(
      "'mode' must be one of 'rooms', 'surfaces', 'volume', 'slice', 'plain'",
    );
  });

  it('has a lazily loaded visual editor that fires config-changed', async () => {
    const result = await page.evaluate(async () => {
      const Card = customElements.get('roomcanvas-card') as typeof RoomCanvasCard | undefined;
      if (Card === undefined) throw new Error('not defined');
      const editor = (await Card.getConfigElement()) as HTMLElement & {
        setConfig(config: unknown): void;
      };
      editor.setConfig({ type: 'custom:roomcanvas-card', mode: 'rooms' });
      document.body.append(editor);
      const form = editor.querySelector<HTMLElement & { schema: unknown }>('ha-form');
      const changed = new Promise<unknown>((resolve) => {
        editor.addEventListener('config-changed', (event) => {
          resolve((event as CustomEvent<{ config: unknown }>).detail.config);
        });
      });
      form?.dispatchEvent(
        new CustomEvent('value-changed', { detail: { value: { mode: 'plain', title: '' } } }),
      );
      const config = await changed;
      editor.remove();
      return { hasSchema: Array.isArray(form?.schema), config };
    });
    expect(result).toEqual({
      hasSchema: true,
      config: { type: 'custom:roomcanvas-card', mode: 'plain' },
    });
    expect(requests.some((path) => /chunks\/roomcanvas-card-editor-[\w-]+\.js$/.test(path))).toBe(
      true,
    );
  });

  it('shows a clear message instead of a blank card without WebGL2', async () => {
    const noWebGL = await openCardPage(() => {
      // The original is called with `apply` and the right `this` below.
      // eslint-disable-next-line @typescript-eslint/unbound-method
      const getContext = HTMLCanvasElement.prototype.getContext;
      // Simulates a browser without WebGL2 (hardware acceleration turned off, say).
      HTMLCanvasElement.prototype.getContext = function (
        this: HTMLCanvasElement,
        ...args: Parameters<HTMLCanvasElement['getContext']>
      ) {
        return args[0] === 'webgl2' ? null : getContext.apply(this, args);
      } as HTMLCanvasElement['getContext'];
    });
    await mountCard(noWebGL, 'plain', CONFIG, homeSpec());
    await expect.poll(() => cardText(noWebGL, 'plain')).toContain('WebGL2 is not available');
    expect(await noWebGL.locator('#plain canvas').count()).toBe(0);
    await noWebGL.close();
  });

  it('raised no errors in the pages', () => {
    // The expected 404 of the failed-fetch test is the only error the pages may log.
    expect(pageErrors.filter((e) => !e.includes('404'))).toEqual([]);
  });
});
