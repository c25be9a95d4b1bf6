/**
 * The built card in headless Chromium: it loads, finds WebGL2, lazily fetches its 3D chunk,
 * draws the stage, follows property changes, frees the GPU when removed, and explains itself when
 * WebGL2 is missing or the config is wrong.
 */
import { mkdir } from 'node:fs/promises';
import { join } from 'node:path';

import type { Browser, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';

import type { RoomCanvasCard } from '../../src/roomcanvas-card.js';
import type { RoomCanvasCardConfig } from '../../src/roomcanvas-card-config.js';
import type { HomeAssistant } from '../../src/types.js';
import {
  ARTIFACTS_DIR,
  ENTRY_PATH,
  STATIC_PATH,
  launchChromium,
  startServer,
  type TestServer,
} from './harness.js';

declare global {
  interface Window {
    /** Frames drawn per card id, counted from the card's `roomcanvas-rendered` events. */
    renders: Record<string, number>;
    /** The fake `hass` object the tests hand to cards (functions do not cross into the page). */
    fakeHass: (darkMode: boolean) => HomeAssistant;
  }
}

const CARD = 'roomcanvas-card';
const CONFIG: RoomCanvasCardConfig = { type: `custom:${CARD}`, title: 'Our flat' };

let server: TestServer;
let browser: Browser;
let page: Page;
const pageErrors: string[] = [];
const requests: string[] = [];

/** Opens the test page with the card's module loaded and the fake `hass` defined. */
async function openCardPage(init?: () => void): Promise<Page> {
  const newPage = await browser.newPage({ viewport: { width: 800, height: 700 } });
  newPage.on('pageerror', (error) => pageErrors.push(error.message));
  newPage.on('console', (message) => {
    if (message.type() === 'error') pageErrors.push(message.text());
  });
  newPage.on('request', (request) => requests.push(new URL(request.url()).pathname));
  if (init) await newPage.addInitScript(init);
  await newPage.addInitScript(() => {
    window.renders = {};
    window.fakeHass = (darkMode) => ({
      states: {},
      themes: { darkMode },
      language: 'en',
      config: { unit_system: { temperature: '°C' } },
      callWS: <T>() => Promise.reject<T>(new Error('no websocket in the test page')),
    });
  });
  await newPage.goto(`${server.origin}/`);
  await newPage.addScriptTag({ type: 'module', url: ENTRY_PATH });
  await newPage.evaluate(() => customElements.whenDefined('roomcanvas-card'));
  return newPage;
}

/** Adds a card in its own 360 px slot, optionally below a tall spacer (off screen). */
async function mountCard(
  target: Page,
  id: string,
  config: RoomCanvasCardConfig,
  offScreen = false,
): Promise<void> {
  await target.evaluate(
    ({ id, config, offScreen }) => {
      const cards = document.getElementById('cards');
      if (cards === null) throw new Error('test page without #cards');
      if (offScreen)
        cards.append(Object.assign(document.createElement('div'), { className: 'spacer' }));
      const slot = Object.assign(document.createElement('div'), { className: 'slot' });
      const card = document.createElement('roomcanvas-card');
      card.id = id;
      window.renders[id] = 0;
      card.addEventListener('roomcanvas-rendered', () => {
        window.renders[id] = (window.renders[id] ?? 0) + 1;
      });
      card.setConfig(config);
      card.hass = window.fakeHass(false);
      slot.append(card);
      cards.append(slot);
    },
    { id, config, offScreen },
  );
}

function renderCount(target: Page, id: string): Promise<number> {
  return target.evaluate((id) => window.renders[id] ?? 0, id);
}

async function waitForRenders(target: Page, id: string, atLeast: number): Promise<void> {
  await target.waitForFunction(({ id, atLeast }) => (window.renders[id] ?? 0) >= atLeast, {
    id,
    atLeast,
  });
}

/** Text of the card's shadow DOM, whitespace collapsed. */
function cardText(target: Page, id: string): Promise<string> {
  return target.evaluate((id) => {
    const text = document.getElementById(id)?.shadowRoot?.textContent ?? '';
    return text.replace(/\s+/g, ' ').trim();
  }, id);
}

interface PixelStats {
  distinctColours: number;
  meanLuminance: number;
}

/**
 * Screenshots the card's canvas and measures the picture. The screenshot shows what the
 * compositor shows, so this works without `preserveDrawingBuffer`; the PNG is decoded by the page.
 */
async function canvasPixels(target: Page, id: string): Promise<PixelStats> {
  const png = await target.locator(`#${id} canvas`).screenshot();
  return target.evaluate(async (base64) => {
    const bytes = Uint8Array.from(atob(base64), (c) => c.charCodeAt(0));
    const bitmap = await createImageBitmap(new Blob([bytes], { type: 'image/png' }));
    const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
    const context = canvas.getContext('2d');
    if (context === null) throw new Error('no 2D context');
    context.drawImage(bitmap, 0, 0);
    const { data } = context.getImageData(0, 0, bitmap.width, bitmap.height);
    const colours = new Set<number>();
    let luminance = 0;
    for (let i = 0; i < data.length; i += 4) {
      const r = data[i] ?? 0;
      const g = data[i + 1] ?? 0;
      const b = data[i + 2] ?? 0;
      colours.add((r << 16) | (g << 8) | b);
      luminance += 0.2126 * r + 0.7152 * g + 0.0722 * b;
    }
    return { distinctColours: colours.size, meanLuminance: luminance / (data.length / 4) };
  }, png.toString('base64'));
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

  it('registers itself with the card picker once', async () => {
    const entries = await page.evaluate(() =>
      window.customCards?.filter((c) => c.type === 'roomcanvas-card'),
    );
    expect(entries).toEqual([expect.objectContaining({ name: 'RoomCanvas', preview: true })]);
  });

  it('gives Home Assistant its sizes and a stub config it accepts', async () => {
    const answers = await page.evaluate(() => {
      const Card = customElements.get('roomcanvas-card') as typeof RoomCanvasCard | undefined;
      if (Card === undefined) throw new Error('roomcanvas-card is not defined');
      const card = new Card();
      const stub = Card.getStubConfig();
      card.setConfig(stub);
      return { stub, cardSize: card.getCardSize(), grid: card.getGridOptions() };
    });
    expect(answers).toEqual({
      stub: { type: 'custom:roomcanvas-card', mode: 'rooms', quantity: 'temperature' },
      cardSize: 6,
      grid: { columns: 12, rows: 6, min_columns: 6, min_rows: 4 },
    });
  });

  it('renders the stage on a canvas and says it is waiting for the home', async () => {
    await mountCard(page, 'main', CONFIG);
    await waitForRenders(page, 'main', 1);

    expect(await cardText(page, 'main')).toBe('Our flat Waiting for the home…');
    const pixels = await canvasPixels(page, 'main');
    // Backdrop, ground disc, grid lines and their antialiased edges: far from one flat colour.
    expect(pixels.distinctColours).toBeGreaterThan(20);

    await page.locator('#main').screenshot({ path: join(ARTIFACTS_DIR, 'card-skeleton.png') });
  });

  it('fetches the 3D view as a separate chunk, relative to the entry module', () => {
    const entry = requests.indexOf(ENTRY_PATH);
    const chunk = requests.findIndex((path) =>
      new RegExp(`^${STATIC_PATH}chunks/home-scene-[\\w-]+\\.js$`).test(path),
    );
    expect(entry).toBeGreaterThanOrEqual(0);
    expect(chunk).toBeGreaterThan(entry);
  });

  it('re-renders when its config and hass properties change', async () => {
    await page.evaluate((config) => {
      const card = document.getElementById('main') as RoomCanvasCard | null;
      card?.setConfig({ ...config, title: 'New title', entry: 'abc123' });
    }, CONFIG);
    await expect
      .poll(() => cardText(page, 'main'))
      .toBe('New title Waiting for the home of entry abc123…');

    const light = await canvasPixels(page, 'main');
    const before = await renderCount(page, 'main');
    // Home Assistant sets the theme's variables and hands over a new `hass.themes`.
    await page.evaluate(() => {
      const card = document.getElementById('main') as RoomCanvasCard | null;
      if (card === null) return;
      card.style.setProperty('--card-background-color', '#1c1c1c');
      card.style.setProperty('--primary-text-color', '#e1e1e1');
      card.hass = window.fakeHass(true);
    });
    await waitForRenders(page, 'main', before + 1);
    const dark = await canvasPixels(page, 'main');
    expect(dark.meanLuminance).toBeLessThan(light.meanLuminance - 100);
  });

  it('draws again at the new size when the card is resized', async () => {
    const before = await renderCount(page, 'main');
    await page.evaluate(() => {
      const slot = document.getElementById('main')?.parentElement;
      if (slot) slot.style.height = '420px';
    });
    await waitForRenders(page, 'main', before + 1);
    const size = await page.evaluate(() => {
      const canvas = document.getElementById('main')?.shadowRoot?.querySelector('canvas');
      const stage = canvas?.parentElement;
      return {
        drawingBuffer: [canvas?.width, canvas?.height],
        stage: [stage?.clientWidth, stage?.clientHeight].map((px) => (px ?? 0) * devicePixelRatio),
      };
    });
    // The drawing buffer follows the stage box, at the device's pixel ratio.
    expect(size.drawingBuffer).toEqual(size.stage);
    expect((await canvasPixels(page, 'main')).distinctColours).toBeGreaterThan(20);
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
    expect(message).toContain("'mode' must be one of 'rooms', 'surfaces', 'plain'");
  });

  it('waits with its first frame until it is on screen', async () => {
    await mountCard(page, 'below', CONFIG, true);
    await expect.poll(() => cardText(page, 'below')).toContain('Waiting for the home');
    // Let a few frames pass: none of them may draw the off-screen card.
    await page.evaluate(
      () => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))),
    );
    expect(await renderCount(page, 'below')).toBe(0);

    await page.locator('#below').scrollIntoViewIfNeeded();
    await waitForRenders(page, 'below', 1);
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
    await mountCard(noWebGL, 'plain', CONFIG);
    await expect.poll(() => cardText(noWebGL, 'plain')).toContain('WebGL2 is not available');
    expect(await noWebGL.locator('#plain canvas').count()).toBe(0);
    await noWebGL.close();
  });

  it('raised no errors in the pages', () => {
    expect(pageErrors).toEqual([]);
  });
});
