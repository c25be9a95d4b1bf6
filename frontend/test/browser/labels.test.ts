/**
 * The room chips in headless Chromium with the example home (8 rooms), at the card's size on a
 * phone and on a desktop: every room has a chip inside the canvas, no two overlap, a displaced
 * chip's leader line ends on its room's floor and meets the chip's edge, none hides under the
 * buttons over the view, and the value bubble leaves the chip of its room free.
 */
import { copyFile, mkdir } from 'node:fs/promises';
import { join } from 'node:path';

import type { Browser, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';

import type { RoomCanvasCard } from '../../src/card/roomcanvas-card.js';
import type { RoomCanvasCardConfig } from '../../src/config/card-config.js';
import type { LabelLayout } from '../../src/scene/scene-types.js';
import { EXAMPLE_BUNDLE, exampleAnswer, exampleStates, type FakeHassSpec } from './fake-home.js';
import {
  ARTIFACTS_DIR,
  launchChromium,
  pinDaytime,
  startServer,
  type TestServer,
} from './harness.js';
import {
  canvasPicture,
  mountCard,
  openCardPage,
  pixelAt,
  settle,
  waitForRest,
} from './page-helpers.js';

/** Loading the home and laying it out in software WebGL takes a while on a busy machine. */
const SLOW = 90_000;
const CONFIG: RoomCanvasCardConfig = { type: 'custom:roomcanvas-card', sensors: false };
/** The demo's picture: the bathroom warmest, the guest room and the WC off the middle too. */
const TEMPERATURES = {
  hall: 20.6,
  living: 21.2,
  kitchen: 21.8,
  bathroom: 25.4,
  wc: 18.9,
  bedroom: 19.6,
  'guest-room': 17.8,
  balcony: 9.5,
};
/** The card's size in a sections view on a 390 × 844 phone, and in a desktop's column. */
const PHONE_CARD = { width: 358, height: 376 };
const DESKTOP_CARD = { width: 560, height: 420 };

let server: TestServer;
let browser: Browser;
const pageErrors: string[] = [];

function spec(): FakeHassSpec {
  return { answer: exampleAnswer(), states: exampleStates(TEMPERATURES) };
}

beforeAll(async () => {
  server = await startServer();
  browser = await launchChromium();
  await mkdir(ARTIFACTS_DIR, { recursive: true });
});

afterAll(async () => {
  await browser.close();
  await server.close();
});

async function open(touch: boolean, viewport: { width: number; height: number }): Promise<Page> {
  return openCardPage(browser, server, pageErrors, { viewport, touch, before: pinDaytime });
}

function layout(page: Page, id: string): Promise<LabelLayout[]> {
  return page.evaluate(
    (id) =>
      (document.getElementById(id) as RoomCanvasCard | null)?.sceneForTesting?.labelLayout() ?? [],
    id,
  );
}

function canvasSize(page: Page, id: string): Promise<{ width: number; height: number }> {
  return page.evaluate((id) => {
    const canvas = document.getElementById(id)?.shadowRoot?.querySelector('canvas');
    return { width: canvas?.clientWidth ?? 0, height: canvas?.clientHeight ?? 0 };
  }, id);
}

type Box = LabelLayout['box'];
const overlap = (a: Box, b: Box): boolean =>
  a.left < b.right && b.left < a.right && a.top < b.bottom && b.top < a.bottom;

/** What the leader lines end on: the room and kind of the first surface at each room end. */
function leaderEnds(
  page: Page,
  id: string,
): Promise<{ room: string; kind: string | undefined; hit: string | null | undefined }[]> {
  return page.evaluate((id) => {
    const hook = (document.getElementById(id) as RoomCanvasCard | null)?.sceneForTesting;
    if (hook === undefined) return [];
    return hook.labelLayout().flatMap((chip) => {
      if (chip.leader === null) return [];
      const hit = hook.surfaceAt(chip.leader.from.x, chip.leader.from.y);
      return [{ room: chip.room, kind: hit?.kind, hit: hit?.room }];
    });
  }, id);
}

/** The checks every layout passes, whatever the card's size. */
async function expectEveryRoomLabelled(page: Page, id: string): Promise<LabelLayout[]> {
  const chips = await layout(page, id);
  const { width, height } = await canvasSize(page, id);
  expect(chips.map((c) => c.room).sort()).toEqual(EXAMPLE_BUNDLE.rooms.map((r) => r.id).sort());
  for (const chip of chips) {
    const { box } = chip;
    expect(box.left, chip.room).toBeGreaterThanOrEqual(0);
    expect(box.top, chip.room).toBeGreaterThanOrEqual(0);
    expect(box.right, chip.room).toBeLessThanOrEqual(width);
    expect(box.bottom, chip.room).toBeLessThanOrEqual(height);
    // Compact: a chip is small next to the view.
    expect((box.right - box.left) * (box.bottom - box.top)).toBeLessThan((width * height) / 40);
    if (chip.leader !== null) {
      // The leader meets the chip's edge, from a point outside it.
      const { from, to } = chip.leader;
      const onEdge =
        Math.min(
          Math.abs(to.x - box.left),
          Math.abs(to.x - box.right),
          Math.abs(to.y - box.top),
          Math.abs(to.y - box.bottom),
        ) < 0.01;
      expect(onEdge, chip.room).toBe(true);
      expect(Math.hypot(to.x - from.x, to.y - from.y), chip.room).toBeGreaterThan(1);
    }
  }
  for (const [i, a] of chips.entries()) {
    for (const b of chips.slice(i + 1)) {
      expect(overlap(a.box, b.box), `${a.room} and ${b.room}`).toBe(false);
    }
  }
  // Every leader ends where the picture shows its own room (its floor, or a wall of it).
  for (const end of await leaderEnds(page, id)) {
    expect(end.hit, `${end.room} leader on ${String(end.kind)}`).toBe(end.room);
  }
  // No chip under the buttons over the view.
  const controls = await page.evaluate((id) => {
    const stage = document.getElementById(id)?.shadowRoot?.querySelector('.stage');
    if (!stage) return [];
    const origin = stage.getBoundingClientRect();
    return [...stage.querySelectorAll('button')].map((b) => {
      const r = b.getBoundingClientRect();
      return {
        left: r.left - origin.left,
        top: r.top - origin.top,
        right: r.right - origin.left,
        bottom: r.bottom - origin.top,
      };
    });
  }, id);
  expect(controls.length).toBeGreaterThan(0);
  for (const chip of chips) {
    for (const control of controls) expect(overlap(chip.box, control), chip.room).toBe(false);
  }
  return chips;
}

async function picture(page: Page, id: string, name: string): Promise<void> {
  const path = join(ARTIFACTS_DIR, name);
  await page.locator(`#${id}`).screenshot({ path });
  await copyFile(path, join('/tmp', `roomcanvas-${name}`)).catch(() => undefined);
}

describe('room chips on a phone', { timeout: SLOW }, () => {
  let page: Page;

  beforeAll(async () => {
    page = await open(true, { width: 390, height: 844 });
  }, SLOW);

  afterAll(async () => {
    await page.close();
  });

  it('labels every room, inside the canvas, without overlaps, displaced ones led to their room', async () => {
    await mountCard(page, 'phone', { ...CONFIG, mode: 'rooms' }, spec(), PHONE_CARD);
    await waitForRest(page, 'phone');
    await picture(page, 'phone', 'labels-phone.png');
    const chips = await expectEveryRoomLabelled(page, 'phone');
    // The small rooms do not carry their chips on so small a picture: they are led to.
    const led = chips.filter((c) => c.leader !== null).map((c) => c.room);
    expect(led).toEqual(expect.arrayContaining(['wc']));
  });

  it('keeps every room labelled after the view turns', async () => {
    await page.evaluate(() => {
      (document.getElementById('phone') as RoomCanvasCard | null)?.sceneForTesting?.orbit(70);
    });
    await waitForRest(page, 'phone');
    await picture(page, 'phone', 'labels-phone-turned.png');
    await expectEveryRoomLabelled(page, 'phone');
  });

  it('draws its chips on the theme’s background, light or dark', async () => {
    /** Mean brightness of each chip's backdrop: a pixel inside its left edge, clear of text. */
    const backdrops = async (): Promise<number[]> => {
      const picture = await canvasPicture(page, 'phone');
      const scale = picture.width / (await canvasSize(page, 'phone')).width;
      return (await layout(page, 'phone')).map(({ box }) => {
        const [r, g, b] = pixelAt(picture, {
          x: (box.left + 2.5) * scale,
          y: ((box.top + box.bottom) / 2) * scale,
        });
        return (r + g + b) / 3;
      });
    };
    const light = await backdrops();
    expect(light).toHaveLength(EXAMPLE_BUNDLE.rooms.length);
    for (const level of light) expect(level).toBeGreaterThan(170);
    await page.evaluate(
      (spec) => {
        const card = document.getElementById('phone') as RoomCanvasCard | null;
        card?.style.setProperty('--card-background-color', '#1c1c1c');
        card?.style.setProperty('--primary-text-color', '#e1e1e1');
        if (card !== null) card.hass = window.makeHass(spec);
      },
      { ...spec(), darkMode: true },
    );
    await settle(page);
    await waitForRest(page, 'phone');
    await picture(page, 'phone', 'labels-phone-dark.png');
    const dark = await backdrops();
    expect(dark).toHaveLength(EXAMPLE_BUNDLE.rooms.length);
    for (const level of dark) expect(level).toBeLessThan(100);
  });

  it('opens the value bubble beside the chip of its room', async () => {
    await mountCard(page, 'bubble', { ...CONFIG, mode: 'surfaces' }, spec(), PHONE_CARD);
    await waitForRest(page, 'bubble');
    const chips = await layout(page, 'bubble');
    const canvas = await page.locator('#bubble canvas').boundingBox();
    if (canvas === null) throw new Error('no canvas');
    // The first point right under a chip on a room's wall, floor or ceiling (not on a cut face
    // or a sensor's marker).
    const pointUnder = async (box: { left: number; right: number; bottom: number }) => {
      const middle = (box.left + box.right) / 2;
      for (let dy = 8; dy <= 48; dy += 4) {
        for (const dx of [0, -16, 16, -32, 32]) {
          const point = { x: middle + dx, y: box.bottom + dy };
          const surface = await page.evaluate(
            ({ x, y }) =>
              (
                document.getElementById('bubble') as RoomCanvasCard | null
              )?.sceneForTesting?.surfaceAt(x, y) ?? null,
            point,
          );
          // A room's wall, floor or ceiling: where surfaces mode reads a value.
          const coloured = ['wall', 'floor', 'ceiling'].includes(surface?.kind ?? '');
          if (coloured && surface?.room != null) return point;
        }
      }
      throw new Error('no room surface under the chip');
    };
    // Taps right under each of a few chips: where a bubble above the point would cover it.
    for (const room of ['living', 'kitchen', 'bedroom']) {
      const chip = chips.find((c) => c.room === room);
      if (chip === undefined) throw new Error(`no chip for ${room}`);
      const point = chip.leader?.from ?? (await pointUnder(chip.box));
      await page.touchscreen.tap(canvas.x + point.x, canvas.y + point.y);
      const bubble = await page.waitForFunction(
        (id) => {
          const card = document.getElementById(id) as RoomCanvasCard | null;
          const element = card?.shadowRoot?.querySelector('.point-bubble');
          const state = card?.sceneForTesting?.bubble;
          if (!element || state === undefined || element.textContent.includes('–')) return null;
          const stage = card?.shadowRoot?.querySelector('.stage')?.getBoundingClientRect();
          const r = element.getBoundingClientRect();
          const [x, y] = [stage?.left ?? 0, stage?.top ?? 0];
          return {
            room: state.room,
            box: { left: r.left - x, top: r.top - y, right: r.right - x, bottom: r.bottom - y },
          };
        },
        'bubble',
        { timeout: 10_000 },
      );
      const { room: tapped, box } = (await bubble.jsonValue()) ?? { room: '', box: chip.box };
      await waitForRest(page, 'bubble');
      const own = (await layout(page, 'bubble')).find((c) => c.room === tapped);
      if (own !== undefined) expect(overlap(box, own.box), `bubble over ${tapped}`).toBe(false);
      if (room === 'living') await picture(page, 'bubble', 'labels-phone-bubble.png');
      await page.keyboard.press('Escape');
    }
  });
});

/** A generator of numbers in [0, 1) from a seed: the same values on every run. */
function seeded(seed: number): () => number {
  let state = seed >>> 0;
  return () => {
    state = (Math.imul(state, 1664525) + 1013904223) >>> 0;
    return state / 2 ** 32;
  };
}

describe('room chips whatever the values', { timeout: 4 * SLOW }, () => {
  // What the chips say decides their order and width, so their layout: values of a °F home,
  // from a seed, on the phone sizes of a sections view (each chip checked as above).
  it('labels every room of a °F home on a phone, for twelve sets of values', async () => {
    const page = await open(true, { width: 390, height: 844 });
    const next = seeded(18);
    const fahrenheit = (low: number, high: number): number =>
      Math.round((low + (high - low) * next()) * 10) / 10;
    const values = (): Record<string, number> => ({
      ...Object.fromEntries(EXAMPLE_BUNDLE.rooms.map((r) => [r.id, fahrenheit(60, 80)])),
      balcony: fahrenheit(25, 55),
    });
    for (const [i, size] of [PHONE_CARD, { width: 372, height: 376 }].entries()) {
      const id = `values-${String(i)}`;
      const first = {
        answer: exampleAnswer(),
        states: exampleStates(values()),
        unit: '°F' as const,
      };
      await mountCard(page, id, { ...CONFIG, mode: 'rooms' }, first, size);
      for (let k = 0; k < 6; k += 1) {
        const temperatures = values();
        await page.evaluate(
          ({ id, spec }) => {
            const card = document.getElementById(id) as RoomCanvasCard | null;
            if (card !== null) card.hass = window.makeHass(spec);
          },
          { id, spec: { ...first, states: exampleStates(temperatures) } },
        );
        await settle(page);
        await waitForRest(page, id);
        const shown = (await layout(page, id)).map((c) => c.room);
        expect(shown.length, JSON.stringify({ size, temperatures, shown })).toBe(
          EXAMPLE_BUNDLE.rooms.length,
        );
        await expectEveryRoomLabelled(page, id);
      }
    }
    await page.close();
  });
});

describe('room chips on a desktop', { timeout: SLOW }, () => {
  it('labels every room, inside the canvas, without overlaps', async () => {
    const page = await open(false, { width: 1280, height: 800 });
    await mountCard(page, 'desktop', { ...CONFIG, mode: 'rooms' }, spec(), DESKTOP_CARD);
    await waitForRest(page, 'desktop');
    await picture(page, 'desktop', 'labels-desktop.png');
    await expectEveryRoomLabelled(page, 'desktop');
    await page.close();
  });

  it('raised no errors in the pages', () => {
    expect(pageErrors).toEqual([]);
  });
});
