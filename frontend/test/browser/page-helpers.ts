/**
 * Page helpers of the browser tests that drive the time bar: open the test page with the built
 * card, mount a card, read its canvas back. (The same steps as card.test.ts, shared here.)
 */
import type { Browser, Page } from 'playwright-core';

import { ensureProbes } from '../../scripts/probes-build.mjs';
import type { RoomCanvasCard } from '../../src/card/roomcanvas-card.js';
import type { RoomCanvasCardConfig } from '../../src/config/card-config.js';
import { decodePng } from '../unit/png.js';
import { installFakeHass, type FakeHassSpec } from './fake-home.js';
import { ENTRY_PATH, type TestServer } from './harness.js';

declare global {
  interface Window {
    renders: Record<string, number>;
  }
}

export interface CardPageOptions {
  viewport?: { width: number; height: number };
  /** A phone: touch events and a mobile viewport. */
  touch?: boolean;
  /** Device pixels per CSS pixel (1 unless given). */
  deviceScaleFactor?: number;
  /** Sets the page up before it loads (a fixed clock, init scripts, listeners). */
  before?: (page: Page) => Promise<void>;
}

/**
 * The browser's time zone in the tests: not the host's, and not Home Assistant's (the fake's is
 * Europe/Berlin), so a time shown in the browser's zone instead of Home Assistant's shows up.
 */
const BROWSER_TIME_ZONE = 'America/New_York';

/**
 * Opens the test page with the card's module and its test hook (src/testing/probes.ts) loaded
 * and the fake `hass` defined; page errors and console errors go to `errors`.
 */
export async function openCardPage(
  browser: Browser,
  server: TestServer,
  errors: string[],
  options: CardPageOptions = {},
): Promise<Page> {
  const page = await browser.newPage({
    viewport: options.viewport ?? { width: 800, height: 900 },
    timezoneId: BROWSER_TIME_ZONE,
    ...(options.touch === true ? { hasTouch: true, isMobile: true } : {}),
    ...(options.deviceScaleFactor === undefined
      ? {}
      : { deviceScaleFactor: options.deviceScaleFactor }),
  });
  page.on('pageerror', (error) => errors.push(error.message));
  page.on('console', (message) => {
    if (message.type() === 'error') errors.push(message.text());
  });
  await options.before?.(page);
  await page.addInitScript(installFakeHass);
  // `card.sceneForTesting` and `card.timeForTesting`, once the card is defined.
  await page.addInitScript({ path: ensureProbes() });
  await page.addInitScript(() => {
    window.renders = {};
  });
  await page.goto(`${server.origin}/`);
  await page.addScriptTag({ type: 'module', url: ENTRY_PATH });
  await page.evaluate(() => customElements.whenDefined('roomcanvas-card'));
  return page;
}

/**
 * Adds a card to the page (counting its frames in `window.renders`) without waiting for it:
 * `height`/`width` of its slot in px (unset: the card's own), `offScreen` puts a tall spacer
 * before it.
 */
export async function addCard(
  page: Page,
  id: string,
  config: RoomCanvasCardConfig,
  spec: FakeHassSpec,
  options: { height?: number; width?: number; offScreen?: boolean } = {},
): Promise<void> {
  await page.evaluate(
    ({ id, config, spec, options }) => {
      const cards = document.getElementById('cards');
      if (cards === null) throw new Error('test page without #cards');
      if (options.offScreen === true) {
        cards.append(Object.assign(document.createElement('div'), { className: 'spacer' }));
      }
      const slot = Object.assign(document.createElement('div'), { className: 'slot' });
      if (options.height !== undefined) slot.style.height = `${options.height}px`;
      if (options.width !== undefined) slot.style.width = `${options.width}px`;
      const card = document.createElement('roomcanvas-card');
      card.id = id;
      window.renders[id] = 0;
      card.addEventListener('roomcanvas-rendered', () => {
        window.renders[id] = (window.renders[id] ?? 0) + 1;
      });
      card.setConfig(config);
      card.hass = window.makeHass(spec);
      slot.append(card);
      cards.append(slot);
    },
    { id, config, spec, options },
  );
}

/** Adds a card in a slot of `size` and waits for its first frame. */
export async function mountCard(
  page: Page,
  id: string,
  config: RoomCanvasCardConfig,
  spec: FakeHassSpec,
  size: { height: number; width?: number } = { height: 640 },
): Promise<void> {
  await addCard(page, id, config, spec, size);
  await page.waitForFunction(
    (id) => {
      const card = document.getElementById(id) as RoomCanvasCard | null;
      return card?.sceneForTesting !== undefined && (window.renders[id] ?? 0) > 0;
    },
    id,
    { timeout: 30_000 },
  );
}

export function renderCount(page: Page, id: string): Promise<number> {
  return page.evaluate((id) => window.renders[id] ?? 0, id);
}

/** Waits for two animation frames (anything asked for has been drawn). */
export function settle(page: Page): Promise<unknown> {
  return page.evaluate(
    () => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))),
  );
}

/**
 * The frames a card draws over the next `frames` animation frames. A card that has more to draw
 * (a flight, damping, refinement, playback) draws in every animation frame, so counting frames,
 * not milliseconds, asks the same of a fast host and a slow one.
 */
export function framesDrawnOver(page: Page, id: string, frames = 10): Promise<number> {
  return page.evaluate(
    async ({ id, frames }) => {
      const frame = () => new Promise((resolve) => requestAnimationFrame(resolve));
      await frame();
      const before = window.renders[id] ?? 0;
      for (let i = 0; i < frames; i += 1) await frame();
      return (window.renders[id] ?? 0) - before;
    },
    { id, frames },
  );
}

/**
 * Waits until a card has stopped drawing: two animation frames go by without one of its own
 * (however long each frame takes); returns the frames it has drawn in all.
 */
export async function waitForRest(page: Page, id: string): Promise<number> {
  while ((await framesDrawnOver(page, id, 2)) > 0) {
    // Still drawing: look again.
  }
  return renderCount(page, id);
}

export interface ScreenPoint {
  x: number;
  y: number;
}

export function roomFloorPixels(page: Page, id: string, room: string): Promise<ScreenPoint[]> {
  return page.evaluate(
    ({ id, room }) => {
      const hook = (document.getElementById(id) as RoomCanvasCard | null)?.sceneForTesting;
      if (hook === undefined) throw new Error('no scene');
      return hook.visibleFloorPoints(room).map((p) => hook.project(p));
    },
    { id, room },
  );
}

/** A picture's pixels: RGBA bytes, row by row. */
export interface Picture {
  width: number;
  height: number;
  data: ArrayLike<number>;
}

/**
 * A screenshot of a card's canvas as pixels, decoded here rather than in the page (handing a
 * picture's bytes back from the page takes seconds on a busy machine).
 */
export async function canvasPicture(page: Page, id: string, path?: string): Promise<Picture> {
  const png = await page.locator(`#${id} canvas`).screenshot(path === undefined ? {} : { path });
  const { width, height, planes } = decodePng(png);
  const data = new Uint8Array(width * height * 4).fill(255);
  for (const [channel, plane] of planes.slice(0, 4).entries()) {
    for (let p = 0; p < plane.length; p += 1) data[p * 4 + channel] = plane[p] ?? 0;
  }
  return { width, height, data };
}

/**
 * A frame drawn through a card's test hook, antialiased (true or `still`), plain (false or
 * `plain`: a frame of playback) or at reduced resolution (`reduced`: a moving view), read back
 * from its canvas at once, as pixels (device pixels).
 */
export async function drawnFrame(
  page: Page,
  id: string,
  kind: boolean | 'still' | 'reduced' | 'plain',
): Promise<Picture> {
  const frame = await page.evaluate(
    ({ id, kind }) => {
      const hook = (document.getElementById(id) as RoomCanvasCard | null)?.sceneForTesting;
      if (hook === undefined) throw new Error('no scene');
      return hook.readFrame(kind);
    },
    { id, kind },
  );
  return { width: frame.width, height: frame.height, data: Buffer.from(frame.rgba, 'base64') };
}

export function pixelAt(picture: Picture, point: ScreenPoint): [number, number, number] {
  const x = Math.min(picture.width - 1, Math.max(0, Math.round(point.x)));
  const y = Math.min(picture.height - 1, Math.max(0, Math.round(point.y)));
  const i = (y * picture.width + x) * 4;
  return [picture.data[i] ?? 0, picture.data[i + 1] ?? 0, picture.data[i + 2] ?? 0];
}

/** Warmth of a pixel: red minus blue. */
export const warmth = ([r, , b]: [number, number, number]): number => r - b;

export const chroma = ([r, g, b]: [number, number, number]): number =>
  Math.max(r, g, b) - Math.min(r, g, b);

/** Visible floor points per card and room (the view does not move in these tests). */
const floorPoints = new Map<string, ScreenPoint[]>();

/** The share of a room's visible floor pixels that pass a test. */
export async function floorShare(
  page: Page,
  id: string,
  room: string,
  test: (pixel: [number, number, number]) => boolean,
): Promise<number> {
  const picture = await canvasPicture(page, id);
  const key = `${id}/${room}`;
  let points = floorPoints.get(key);
  if (points === undefined) {
    points = await roomFloorPixels(page, id, room);
    floorPoints.set(key, points);
  }
  if (points.length === 0) throw new Error(`${room} not visible`);
  return points.filter((p) => test(pixelAt(picture, p))).length / points.length;
}

/** Text of the card's time bar, whitespace collapsed. */
export function timeBarText(page: Page, id: string): Promise<string> {
  return page.evaluate((id) => {
    const bar = document.getElementById(id)?.shadowRoot?.querySelector('roomcanvas-time-bar');
    return (bar?.shadowRoot?.textContent ?? '').replace(/\s+/g, ' ').trim();
  }, id);
}

/** Clicks a control of the time bar (a CSS selector inside its shadow root). */
export async function clickInBar(page: Page, id: string, selector: string): Promise<void> {
  await page.locator(`#${id} roomcanvas-time-bar ${selector}`).click();
}

/** Moves the bar's slider to an epoch time (s), as dragging it does. */
export async function slideTo(page: Page, id: string, seconds: number): Promise<void> {
  // The slider comes with the history part of the bar, a lazy chunk: History may still be opening.
  await page.locator(`#${id} roomcanvas-time-bar input.slider`).waitFor({ state: 'attached' });
  await page.evaluate(
    ({ id, seconds }) => {
      const bar = document.getElementById(id)?.shadowRoot?.querySelector('roomcanvas-time-bar');
      const slider = bar?.shadowRoot?.querySelector<HTMLInputElement>('input.slider');
      if (slider === null || slider === undefined) throw new Error('no slider');
      slider.value = String(seconds);
      slider.dispatchEvent(new Event('input', { bubbles: true }));
    },
    { id, seconds },
  );
}
