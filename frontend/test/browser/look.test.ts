/**
 * How the card looks, in headless Chromium with the example home: the cut faces are light (in
 * a light and in a dark theme), the frame shown at rest is antialiased, the base under the home
 * stays small while the home fills the card, and the volume view shows its coloured air at the
 * default settings. Pixels are read back from canvas screenshots and from frames drawn through
 * the test hook; what lies under a canvas point comes from the scene's own picking.
 */
import type { Browser, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';

import type { RoomCanvasCard } from '../../src/card/roomcanvas-card.js';
import type { RoomCanvasCardConfig } from '../../src/config/card-config.js';
import { exampleAnswer, exampleStates, historyAnswer, type FakeHassSpec } from './fake-home.js';
import { DAYTIME, launchChromium, pinDaytime, startServer, type TestServer } from './harness.js';
import {
  addCard,
  canvasPicture,
  chroma,
  clickInBar,
  drawnFrame,
  openCardPage,
  pixelAt,
  renderCount,
  roomFloorPixels,
  waitForRest,
  warmth,
  type Picture,
  type ScreenPoint,
} from './page-helpers.js';

/** Software WebGL: loading the home and refining the volume take seconds. */
const SLOW = 120_000;
const SIZE = { height: 480 };
const PLAIN: RoomCanvasCardConfig = {
  type: 'custom:roomcanvas-card',
  labels: false,
  sensors: false,
  time_bar: false,
};
/** A warm bedroom, a cold living room, the rest at comfort (the default scale: 16-21-26 °C). */
const TEMPERATURES = { bedroom: 25, living: 17.5 };

let server: TestServer;
let browser: Browser;
let page: Page;
const pageErrors: string[] = [];

function spec(darkMode = false): FakeHassSpec {
  return { answer: exampleAnswer(), states: exampleStates(TEMPERATURES), darkMode };
}

/**
 * Adds a card under the theme's CSS custom properties `style` (set on the cards' column before
 * the card is added: the card reads the theme once its scene is ready) and waits until it rests.
 */
async function mount(
  id: string,
  config: RoomCanvasCardConfig,
  hass: FakeHassSpec,
  style = '',
): Promise<void> {
  await page.evaluate((style) => {
    document.getElementById('cards')?.setAttribute('style', style);
  }, style);
  await addCard(page, id, config, hass, SIZE);
  await page.locator(`#${id}`).scrollIntoViewIfNeeded();
  await page.waitForFunction(
    (id) => {
      const card = document.getElementById(id) as RoomCanvasCard | null;
      return card?.sceneForTesting !== undefined && (window.renders[id] ?? 0) > 0;
    },
    id,
    { timeout: 60_000 },
  );
  await waitForRest(page, id);
}

async function unmount(id: string): Promise<void> {
  await page.evaluate((id) => document.getElementById(id)?.parentElement?.remove(), id);
}

/** The kind of the first drawn surface under each point of a grid over the canvas (CSS px). */
async function kindsOnGrid(
  id: string,
  step: number,
): Promise<{ width: number; height: number; points: (ScreenPoint & { kind: string | null })[] }> {
  return page.evaluate(
    ({ id, step }) => {
      const card = document.getElementById(id) as RoomCanvasCard | null;
      const hook = card?.sceneForTesting;
      const canvas = card?.shadowRoot?.querySelector('canvas');
      if (hook === undefined || canvas === null || canvas === undefined)
        throw new Error('no scene');
      const points: { x: number; y: number; kind: string | null }[] = [];
      for (let y = step / 2; y < canvas.clientHeight; y += step) {
        for (let x = step / 2; x < canvas.clientWidth; x += step) {
          points.push({ x, y, kind: hook.surfaceAt(x, y)?.kind ?? null });
        }
      }
      return { width: canvas.clientWidth, height: canvas.clientHeight, points };
    },
    { id, step },
  );
}

/** Canvas points well inside the wall tops (the cut faces): every neighbour a wall top too. */
async function cutFacePoints(id: string): Promise<ScreenPoint[]> {
  return page.evaluate((id) => {
    const hook = (document.getElementById(id) as RoomCanvasCard | null)?.sceneForTesting;
    if (hook === undefined) throw new Error('no scene');
    const isTop = (x: number, y: number): boolean => hook.surfaceAt(x, y)?.kind === 'wall_top';
    const found: { x: number; y: number }[] = [];
    for (let y = 2; y < 480; y += 3) {
      for (let x = 2; x < 600; x += 3) {
        if (!isTop(x, y)) continue;
        if ([-2, 2].every((d) => isTop(x + d, y) && isTop(x, y + d))) found.push({ x, y });
      }
    }
    return found;
  }, id);
}

const luminance = ([r, g, b]: [number, number, number]): number =>
  0.2126 * r + 0.7152 * g + 0.0722 * b;

function median(values: number[]): number {
  const sorted = [...values].sort((a, b) => a - b);
  return sorted[Math.floor(sorted.length / 2)] ?? Number.NaN;
}

beforeAll(async () => {
  server = await startServer();
  browser = await launchChromium();
  page = await openCardPage(browser, server, pageErrors, { before: pinDaytime });
});

afterAll(async () => {
  await browser.close();
  await server.close();
});

describe('the look', { timeout: SLOW }, () => {
  it('draws the cut faces white in a light theme and light grey in a dark one', async () => {
    await mount('light', PLAIN, spec());
    const lightPoints = await cutFacePoints('light');
    expect(lightPoints.length).toBeGreaterThan(30);
    const light = await canvasPicture(page, 'light');
    const lightTops = lightPoints.map((p) => pixelAt(light, p));
    // White: bright and without colour, not the heavy dark band of a shaded top.
    expect(median(lightTops.map(luminance))).toBeGreaterThan(225);
    expect(median(lightTops.map(chroma))).toBeLessThan(16);
    await unmount('light');

    await mount(
      'dark',
      PLAIN,
      spec(true),
      '--card-background-color: #1c1c1c; --primary-text-color: #e1e1e1;',
    );
    const darkPoints = await cutFacePoints('dark');
    expect(darkPoints.length).toBeGreaterThan(30);
    const dark = await canvasPicture(page, 'dark');
    const darkTops = median(darkPoints.map((p) => luminance(pixelAt(dark, p))));
    const backdrop = luminance(pixelAt(dark, { x: 3, y: 3 }));
    expect(backdrop).toBeLessThan(60);
    // Light grey on the dark backdrop: far lighter than it, darker than the white of a light theme.
    expect(darkTops).toBeGreaterThan(backdrop + 100);
    expect(darkTops).toBeLessThan(median(lightTops.map(luminance)));
    await unmount('dark');
  });

  it('shows an antialiased frame once the view holds still', async () => {
    await mount('still', PLAIN, spec());
    const cheap = await drawnFrame(page, 'still', false);
    const smooth = await drawnFrame(page, 'still', true);
    // What the card left on the canvas at rest is the antialiased frame.
    await page.evaluate(() => {
      (document.getElementById('still') as RoomCanvasCard | null)?.sceneForTesting?.orbit(0);
    });
    await waitForRest(page, 'still');
    const shown = await canvasPicture(page, 'still');
    expect([shown.width, shown.height]).toEqual([cheap.width, cheap.height]);
    // Edges of the cheap frame: a pixel whose right neighbour differs strongly.
    let edges = 0;
    let blendedSmooth = 0;
    let blendedShown = 0;
    const inside: number[] = [];
    for (let y = 0; y < cheap.height; y += 1) {
      for (let x = 0; x + 1 < cheap.width; x += 1) {
        const a = pixelAt(cheap, { x, y });
        const b = pixelAt(cheap, { x: x + 1, y });
        const contrast = Math.max(...[0, 1, 2].map((c) => Math.abs((a[c] ?? 0) - (b[c] ?? 0))));
        const s = pixelAt(smooth, { x, y });
        if (contrast < 60) {
          if (contrast === 0)
            inside.push(Math.max(...[0, 1, 2].map((c) => Math.abs((a[c] ?? 0) - (s[c] ?? 0)))));
          continue;
        }
        edges += 1;
        // A blend: strictly between the two sides, by a tenth of the contrast at least.
        const between = (p: [number, number, number]): boolean =>
          [0, 1, 2].every((c) => {
            const lo = Math.min(a[c] ?? 0, b[c] ?? 0);
            const hi = Math.max(a[c] ?? 0, b[c] ?? 0);
            return (p[c] ?? 0) >= lo - 4 && (p[c] ?? 0) <= hi + 4;
          }) &&
          Math.max(...[0, 1, 2].map((c) => Math.abs((p[c] ?? 0) - (a[c] ?? 0)))) > contrast / 10;
        if (between(s)) blendedSmooth += 1;
        if (between(pixelAt(shown, { x, y }))) blendedShown += 1;
      }
    }
    expect(edges).toBeGreaterThan(500);
    expect(blendedSmooth / edges).toBeGreaterThan(0.3);
    expect(blendedShown / edges).toBeGreaterThan(0.3);
    // Away from edges the picture is the same.
    expect(median(inside)).toBeLessThanOrEqual(2);
    await unmount('still');
  });

  it('draws the frames of a playing history the cheap way and the still frame after', async () => {
    const end = Math.ceil(DAYTIME.getTime() / 3_600_000) * 3600;
    const history = historyAnswer({
      start: end - 3 * 86_400,
      end,
      switchAt: end - 12 * 3600,
      early: { living: 17, bedroom: 25 },
      late: { living: 25, bedroom: 17 },
      outdoor: 5,
    });
    await mount(
      'playing',
      { ...PLAIN, time_bar: true },
      { ...spec(), history: { answer: history } },
    );
    const antialiased = (): Promise<boolean | undefined> =>
      page.evaluate(
        () =>
          (document.getElementById('playing') as RoomCanvasCard | null)?.sceneForTesting
            ?.antialiased,
      );
    expect(await antialiased()).toBe(true);
    // History comes in the bar's lazy chunk: opened as a user opens it.
    await clickInBar(page, 'playing', 'button.history');
    await expect
      .poll(() =>
        page.evaluate(
          () => (document.getElementById('playing') as RoomCanvasCard | null)?.timeForTesting?.mode,
        ),
      )
      .toBe('history');
    await page.evaluate(() => {
      const time = (document.getElementById('playing') as RoomCanvasCard | null)?.timeForTesting;
      time?.setTime(time.range.start);
      time?.play();
    });
    const before = await renderCount(page, 'playing');
    // Frames follow the shown time, each drawn without antialiasing.
    await expect
      .poll(async () => (await renderCount(page, 'playing')) > before + 3 && !(await antialiased()))
      .toBe(true);
    await page.evaluate(() => {
      (document.getElementById('playing') as RoomCanvasCard | null)?.timeForTesting?.pause();
    });
    await waitForRest(page, 'playing');
    expect(await antialiased()).toBe(true);
    await unmount('playing');
  });

  it('keeps the base under the home small and lets the home fill the card', async () => {
    const isHome = (kind: string | null): boolean =>
      kind !== null && kind !== 'ground' && kind !== 'context';
    await mount('base', PLAIN, spec());
    const grid = await kindsOnGrid('base', 8);
    const share = (test: (kind: string | null) => boolean): number =>
      grid.points.filter((p) => test(p.kind)).length / grid.points.length;
    // The plinth (the storeys below the home, cut down); the ground is the backdrop's colour.
    expect(share((kind) => kind === 'context')).toBeLessThan(0.03);
    expect(share(isHome)).toBeGreaterThan(0.25);
    await unmount('base');

    // A tall, narrow card (a phone): the whole home, as wide as the card.
    const step = 6;
    await addCard(page, 'tall', PLAIN, spec(), { height: 720, width: 360 });
    await page.locator('#tall').scrollIntoViewIfNeeded();
    await page.waitForFunction(
      () =>
        (document.getElementById('tall') as RoomCanvasCard | null)?.sceneForTesting !== undefined,
      undefined,
      { timeout: 60_000 },
    );
    await waitForRest(page, 'tall');
    const tall = await kindsOnGrid('tall', step);
    const home = tall.points.filter((p) => isHome(p.kind));
    const left = Math.min(...home.map((p) => p.x));
    const right = Math.max(...home.map((p) => p.x));
    const top = Math.min(...home.map((p) => p.y));
    const bottom = Math.max(...home.map((p) => p.y));
    // Nothing cut off at the edges...
    expect(left).toBeGreaterThan(step);
    expect(right).toBeLessThan(tall.width - step);
    expect(top).toBeGreaterThan(step);
    expect(bottom).toBeLessThan(tall.height - step);
    // ...and the home as wide as the card, nearly.
    expect((right - left) / tall.width).toBeGreaterThan(0.8);
    await unmount('tall');
  });

  it('colours the air of the volume view at its defaults, unlike surfaces in a fog', async () => {
    await mount('volume', { ...PLAIN, mode: 'volume' }, spec());
    await page.waitForFunction(
      () =>
        (document.getElementById('volume') as RoomCanvasCard | null)?.sceneForTesting
          ?.volumeProgress?.converged === true,
      undefined,
      { timeout: 60_000 },
    );
    await waitForRest(page, 'volume');
    const volume = await canvasPicture(page, 'volume');
    const warm = await roomFloorPixels(page, 'volume', 'bedroom');
    const cold = await roomFloorPixels(page, 'volume', 'living');
    expect(warm.length).toBeGreaterThan(10);
    expect(cold.length).toBeGreaterThan(10);
    // The gradient between the rooms is obvious: the warm room's air red, the cold room's blue.
    const warmAir = median(warm.map((p) => warmth(pixelAt(volume, p))));
    const coldAir = median(cold.map((p) => warmth(pixelAt(volume, p))));
    expect(warmAir).toBeGreaterThan(60);
    expect(coldAir).toBeLessThan(-20);
    expect(warmAir - coldAir).toBeGreaterThan(100);
    await unmount('volume');

    const difference = (a: Picture, b: Picture, p: ScreenPoint): number => {
      const x = pixelAt(a, p);
      const y = pixelAt(b, p);
      return Math.max(...[0, 1, 2].map((c) => Math.abs((x[c] ?? 0) - (y[c] ?? 0))));
    };
    // Over the floors the air hides the model's own colours: not a faint haze over it.
    await mount('plain', { ...PLAIN, mode: 'plain' }, spec());
    const plain = await canvasPicture(page, 'plain');
    expect(median([...warm, ...cold].map((p) => difference(volume, plain, p)))).toBeGreaterThan(45);
    await unmount('plain');
    // And the picture is not the surfaces view's: the walls keep the model's colours, tinted
    // only by the air in front of them.
    await mount('surfaces', { ...PLAIN, mode: 'surfaces' }, spec());
    const surfaces = await canvasPicture(page, 'surfaces');
    let differing = 0;
    let all = 0;
    for (let y = 0; y < volume.height; y += 2) {
      for (let x = 0; x < volume.width; x += 2) {
        all += 1;
        if (difference(volume, surfaces, { x, y }) > 24) differing += 1;
      }
    }
    expect(differing / all).toBeGreaterThan(0.05);
    await unmount('surfaces');
  });

  it('raised no errors in the page', () => {
    expect(pageErrors).toEqual([]);
  });
});
