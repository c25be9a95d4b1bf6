/**
 * The first load's User Timing marks, and frames while the view moves, in headless Chromium with
 * the example home: a drag draws them at reduced resolution (at most MOVING_PIXELS pixels, the
 * canvas's drawing buffer shrunk and stretched over its place) showing the same
 * picture, the view at rest gets the full-resolution antialiased frame, and the volume view keeps
 * its own fast image at the canvas's size.
 */
import type { Browser, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';

import type { RoomCanvasCard } from '../../src/card/roomcanvas-card.js';
import type { RoomCanvasCardConfig } from '../../src/config/card-config.js';
import { MOVING_PIXELS } from '../../src/scene/reduced-frame.js';
import { exampleAnswer, exampleStates } from './fake-home.js';
import { launchChromium, startServer, type TestServer } from './harness.js';
import {
  drawnFrame,
  mountCard,
  openCardPage,
  pixelAt,
  waitForRest,
  type Picture,
} from './page-helpers.js';

const SLOW = 120_000;
/** A canvas of about 760 × 480 CSS pixels (device scale 1): over MOVING_PIXELS. */
const SIZE = { height: 480, width: 760 };
const CONFIG: RoomCanvasCardConfig = {
  type: 'custom:roomcanvas-card',
  labels: false,
  sensors: false,
  time_bar: false,
};

let server: TestServer;
let browser: Browser;
let page: Page;
const pageErrors: string[] = [];

interface Frame {
  kind: string;
  width: number;
  height: number;
  samples: number;
  warmed: boolean;
}

function lastFrame(id: string, on: Page = page): Promise<Frame | undefined> {
  return on.evaluate(
    (id) => (document.getElementById(id) as RoomCanvasCard | null)?.sceneForTesting?.lastFrame,
    id,
  );
}

/** Drags across the canvas with the mouse; returns how each frame drawn meanwhile was drawn. */
async function dragAndWatch(id: string, on: Page = page): Promise<Frame[]> {
  const box = await on.locator(`#${id} canvas`).boundingBox();
  if (box === null) throw new Error('no canvas');
  const y = box.y + box.height / 2;
  const frames: Frame[] = [];
  await on.mouse.move(box.x + box.width * 0.3, y);
  await on.mouse.down();
  for (let step = 1; step <= 12; step += 1) {
    await on.mouse.move(box.x + box.width * (0.3 + step * 0.03), y);
    // One animation frame later the card has drawn the moved view.
    await on.evaluate(() => new Promise((resolve) => requestAnimationFrame(resolve)));
    const frame = await lastFrame(id, on);
    if (frame !== undefined) frames.push(frame);
  }
  await on.mouse.up();
  return frames;
}

/** Mean difference per channel between two pictures of one view, `b` at any size (scaled). */
function meanDifference(a: Picture, b: Picture): number {
  let sum = 0;
  let count = 0;
  for (let y = 0; y < b.height; y += 3) {
    for (let x = 0; x < b.width; x += 3) {
      const p = pixelAt(a, {
        x: Math.floor(((x + 0.5) * a.width) / b.width),
        y: Math.floor(((y + 0.5) * a.height) / b.height),
      });
      const q = pixelAt(b, { x, y });
      for (const c of [0, 1, 2]) sum += Math.abs((p[c] ?? 0) - (q[c] ?? 0));
      count += 3;
    }
  }
  return sum / count;
}

beforeAll(async () => {
  server = await startServer();
  browser = await launchChromium();
  // The page's real clock: a faked one (Playwright's) has no User Timing marks.
  page = await openCardPage(browser, server, pageErrors);
});

afterAll(async () => {
  await browser.close();
  await server.close();
});

describe('the first load', { timeout: SLOW }, () => {
  it('shows a reduced frame first, marks its steps and the first coloured frame', async () => {
    // How each frame was drawn (the event does not bubble: a capturing listener sees it).
    await page.evaluate(() => {
      const seen: unknown[] = [];
      Object.assign(window, { framesSeen: seen });
      window.addEventListener(
        'roomcanvas-rendered',
        (event) => seen.push((event.target as RoomCanvasCard).sceneForTesting?.lastFrame),
        true,
      );
    });
    const spec = { answer: exampleAnswer(), states: exampleStates({ bedroom: 25, living: 17 }) };
    await mountCard(page, 'first', CONFIG, spec, SIZE);
    await waitForRest(page, 'first');
    // The first frame (in colour: the values came with the home) at reduced resolution, then
    // the sharp one.
    const frames = await page.evaluate(
      () => (window as unknown as { framesSeen: Frame[] }).framesSeen,
    );
    expect(frames.map((frame) => frame.kind)).toEqual(['reduced', 'still']);
    const [first, sharp] = frames as [Frame, Frame];
    expect(first.width * first.height).toBeLessThanOrEqual(MOVING_PIXELS);
    expect(sharp.width * sharp.height).toBeGreaterThan(MOVING_PIXELS);
    const marks = await page.evaluate(() =>
      performance
        .getEntriesByType('mark')
        .filter((mark) => mark.name.startsWith('roomcanvas-'))
        .map((mark) => [mark.name, mark.startTime] as const),
    );
    expect(marks.map(([name]) => name)).toEqual([
      'roomcanvas-home-answered',
      'roomcanvas-files-fetched',
      'roomcanvas-scene-built',
      'roomcanvas-first-coloured-frame',
    ]);
    const times = marks.map(([, time]) => time);
    expect(times).toEqual([...times].sort((a, b) => a - b));
    await page.evaluate(() => document.getElementById('first')?.parentElement?.remove());
  });
});

describe('frames of a moving view', { timeout: SLOW }, () => {
  it('are drawn at reduced resolution during a drag, and sharp once the view rests', async () => {
    const spec = { answer: exampleAnswer(), states: exampleStates({ bedroom: 25, living: 17 }) };
    await mountCard(page, 'rooms', CONFIG, spec, SIZE);
    await waitForRest(page, 'rooms');
    const rest = await lastFrame('rooms');
    if (rest === undefined) throw new Error('no frame');
    expect(rest.kind).toBe('still');
    expect(rest.width * rest.height).toBeGreaterThan(MOVING_PIXELS);
    // Antialiased at rest; the moving frames' pipeline drawn once after it, so that the first
    // moving frame finds it compiled.
    expect(rest.samples).toBeGreaterThan(0);
    expect(rest.warmed).toBe(true);

    const moving = await dragAndWatch('rooms');
    const reduced = moving.filter((frame) => frame.kind === 'reduced');
    expect(reduced.length).toBeGreaterThan(moving.length / 2);
    for (const frame of reduced) {
      // No multisampling while moving: it would cost about what the fewer pixels save.
      expect(frame.samples).toBe(0);
      expect(frame.width * frame.height).toBeLessThanOrEqual(MOVING_PIXELS);
      expect(frame.width * frame.height).toBeGreaterThan(MOVING_PIXELS * 0.9);
      // The canvas's shape, stretched back over it.
      expect(frame.width / frame.height).toBeCloseTo(rest.width / rest.height, 1);
    }
    await waitForRest(page, 'rooms');
    expect(await lastFrame('rooms')).toEqual(rest);

    // The same picture as the full frame, only softer: no blank or shifted image.
    const full = await drawnFrame(page, 'rooms', 'plain');
    // The canvas's drawing buffer itself shrinks while the view moves (its CSS size stays).
    const soft = await drawnFrame(page, 'rooms', 'reduced');
    expect(soft.width * soft.height).toBeLessThanOrEqual(MOVING_PIXELS);
    expect(soft.width / soft.height).toBeCloseTo(full.width / full.height, 1);
    expect(meanDifference(full, soft)).toBeLessThan(10);
    const box = await page.locator('#rooms canvas').boundingBox();
    expect(box?.width).toBeCloseTo(full.width, -1);
    const blank: Picture = { ...soft, data: new Uint8Array(soft.data.length).fill(255) };
    expect(meanDifference(full, blank)).toBeGreaterThan(20);
    // Back at rest, the full size.
    expect((await drawnFrame(page, 'rooms', 'still')).width).toBe(full.width);
  });

  it('keep the volume view at the canvas size, its march has its own fast image', async () => {
    const spec = { answer: exampleAnswer(), states: exampleStates({ bedroom: 25, living: 17 }) };
    await mountCard(page, 'volume', { ...CONFIG, mode: 'volume' }, spec, SIZE);
    await waitForRest(page, 'volume');
    const moving = await dragAndWatch('volume');
    expect(moving.length).toBeGreaterThan(0);
    expect(moving.every((frame) => frame.kind !== 'reduced')).toBe(true);
  });

  it("draw half the pixels on a screen of device scale 2 (a phone's)", async () => {
    const dense = await openCardPage(browser, server, pageErrors, { deviceScaleFactor: 2 });
    const spec = { answer: exampleAnswer(), states: exampleStates({ bedroom: 25, living: 17 }) };
    // 400 × 300 CSS pixels: 480,000 device pixels at rest.
    await mountCard(dense, 'dense', CONFIG, spec, { width: 400, height: 300 });
    await waitForRest(dense, 'dense');
    const rest = await lastFrame('dense', dense);
    if (rest === undefined) throw new Error('no frame');
    expect(rest.width * rest.height).toBeGreaterThan(MOVING_PIXELS);
    const reduced = (await dragAndWatch('dense', dense)).filter((f) => f.kind === 'reduced');
    expect(reduced.length).toBeGreaterThan(0);
    for (const frame of reduced) {
      expect(frame.width * frame.height).toBeLessThanOrEqual(MOVING_PIXELS / 2);
      expect(frame.width * frame.height).toBeGreaterThan((MOVING_PIXELS / 2) * 0.9);
    }
    await dense.close();
  });

  it('raised no errors in the page', () => {
    expect(pageErrors).toEqual([]);
  });
});
