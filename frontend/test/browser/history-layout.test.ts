/**
 * Opening History in the containers Home Assistant puts the card in, at a desktop card's width
 * and a phone's: a sections grid cell (sized from `getGridOptions()` and sized again on
 * `card-updated`, as Home Assistant's grid section does) and a masonry column (the card's own
 * height). The 3D view keeps its height, the card grows by the bar, and every control of the bar
 * lies inside the card, unclipped, the shown time fully visible.
 */
import { copyFile, mkdir } from 'node:fs/promises';
import { join } from 'node:path';

import type { Browser, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';

import type { RoomCanvasCard } from '../../src/card/roomcanvas-card.js';
import type { RoomCanvasCardConfig } from '../../src/config/card-config.js';
import { exampleAnswer, exampleStates, historyAnswer, type FakeHassSpec } from './fake-home.js';
import {
  ARTIFACTS_DIR,
  TIME_BAR_NOW,
  launchChromium,
  pinClock,
  startServer,
  type TestServer,
} from './harness.js';
import { clickInBar, openCardPage, settle } from './page-helpers.js';

let server: TestServer;
let browser: Browser;
let page: Page;
const errors: string[] = [];

const NOW = Math.floor(TIME_BAR_NOW.getTime() / 1000);
const HOUR_END = Math.ceil(NOW / 3600) * 3600;

const SPEC: FakeHassSpec = {
  answer: exampleAnswer(),
  states: exampleStates({ living: 21, bedroom: 21 }, 45, TIME_BAR_NOW),
  history: {
    answer: historyAnswer({
      start: HOUR_END - 40 * 86_400,
      end: HOUR_END,
      switchAt: HOUR_END - 12 * 3600,
      early: { living: 16, bedroom: 26 },
      late: { living: 26, bedroom: 16 },
      outdoor: 5,
    }),
    shares: { living: 0.9, bedroom: 0 },
  },
};

const CONFIG: RoomCanvasCardConfig = { type: 'custom:roomcanvas-card' };

/** The card's width in the demo's sections view at 1280 × 800, and on a 390 px phone. */
const WIDTHS = { desktop: 500, phone: 374 } as const;

type Container = 'sections' | 'masonry';

/**
 * Mounts a card in a container like Home Assistant's: `sections`, a grid cell of
 * `rows × 56 px + (rows − 1) × 8 px` with the rows from `getGridOptions()` under the config's
 * `grid_options` (clamped to `min_rows`, as Home Assistant does), sized again on `card-updated`;
 * `masonry`, a column the card's own height. Waits for the first frame.
 */
async function mountIn(
  container: Container,
  id: string,
  width: number,
  config: RoomCanvasCardConfig & { grid_options?: { rows?: number } },
): Promise<void> {
  await page.evaluate(
    ({ container, id, width, config, spec }) => {
      const cards = document.getElementById('cards');
      if (cards === null) throw new Error('test page without #cards');
      const slot = document.createElement('div');
      slot.id = `${id}-slot`;
      slot.style.width = `${width}px`;
      slot.style.marginBottom = '16px';
      const card = document.createElement('roomcanvas-card');
      card.id = id;
      window.renders[id] = 0;
      card.addEventListener('roomcanvas-rendered', () => {
        window.renders[id] = (window.renders[id] ?? 0) + 1;
      });
      if (container === 'sections') {
        slot.style.setProperty('--row-height', '56px');
        slot.style.setProperty('--row-gap', '8px');
        card.layout = 'grid';
        const size = (): void => {
          const options = { ...card.getGridOptions(), ...config.grid_options };
          const rows = Math.max(options.rows, options.min_rows);
          slot.style.height = `${rows * 56 + (rows - 1) * 8}px`;
          slot.dataset.rows = String(rows);
          slot.dataset.updates = String(Number(slot.dataset.updates ?? '0') + 1);
        };
        // Home Assistant's grid section listens on the card's wrapper; the event bubbles there.
        slot.addEventListener('card-updated', (event) => {
          event.stopPropagation();
          size();
        });
        card.setConfig(config);
        size();
        slot.dataset.updates = '0';
      } else {
        card.setConfig(config);
      }
      card.hass = window.makeHass(spec);
      slot.append(card);
      cards.append(slot);
    },
    { container, id, width, config, spec: SPEC },
  );
  await page.waitForFunction(
    (id) => {
      const card = document.getElementById(id) as RoomCanvasCard | null;
      return card?.sceneForTesting !== undefined && (window.renders[id] ?? 0) > 0;
    },
    id,
    { timeout: 30_000 },
  );
}

interface Box {
  left: number;
  top: number;
  right: number;
  bottom: number;
}

interface Layout {
  card: Box;
  canvas: number;
  cardHeight: number;
  /** The bar's controls and texts, each with its box and whether its content overflows it. */
  parts: { name: string; box: Box; overflows: boolean }[];
  /** The box of the shown time's text itself. */
  shownTime: Box | null;
  shownTimeText: string;
  /** Whether the bar or one of its rows overflows sideways. */
  barOverflows: boolean;
  /** The main legend's text. */
  legend: string;
}

/** Where the card, its canvas and the bar's parts are on the page. */
function layoutOf(id: string): Promise<Layout> {
  return page.evaluate((id) => {
    const host = document.getElementById(id);
    const root = host?.shadowRoot;
    const frame = root?.querySelector('ha-card');
    const canvas = root?.querySelector('canvas');
    if (!root || !frame || !canvas) throw new Error('no card');
    const boxOf = (r: DOMRect) => ({ left: r.left, top: r.top, right: r.right, bottom: r.bottom });
    const bar = root.querySelector('roomcanvas-time-bar:not([overlay])');
    const parts: Layout['parts'] = [];
    let barOverflows = false;
    let shownTime: Box | null = null;
    let shownTimeText = '';
    const barRoot = bar?.shadowRoot;
    if (bar && barRoot) {
      barOverflows = bar.scrollWidth > bar.clientWidth;
      for (const row of barRoot.querySelectorAll<HTMLElement>('.row')) {
        if (row.scrollWidth > row.clientWidth) barOverflows = true;
      }
      const selector = 'button, select, input, label, .shown-time, .note, .error';
      for (const el of barRoot.querySelectorAll<HTMLElement>(selector)) {
        const inline = getComputedStyle(el).display === 'inline';
        parts.push({
          name: `${el.tagName.toLowerCase()}.${el.className}`,
          box: boxOf(el.getBoundingClientRect()),
          overflows:
            !inline && (el.scrollWidth > el.clientWidth || el.scrollHeight > el.clientHeight),
        });
      }
      const time = barRoot.querySelector('.shown-time');
      if (time) {
        const range = document.createRange();
        range.selectNodeContents(time);
        shownTime = boxOf(range.getBoundingClientRect());
        shownTimeText = time.textContent.trim();
      }
    }
    return {
      card: boxOf(frame.getBoundingClientRect()),
      canvas: canvas.getBoundingClientRect().height,
      cardHeight: frame.getBoundingClientRect().height,
      parts,
      shownTime,
      shownTimeText,
      barOverflows,
      legend: root.querySelector('.legend')?.textContent.replace(/\s+/g, ' ').trim() ?? '',
    };
  }, id);
}

/** Whether `inner` lies inside `outer` (within half a pixel). */
function inside(inner: Box, outer: Box): boolean {
  return (
    inner.left >= outer.left - 0.5 &&
    inner.top >= outer.top - 0.5 &&
    inner.right <= outer.right + 0.5 &&
    inner.bottom <= outer.bottom + 0.5
  );
}

/** Checks that every part of the bar lies inside the card, unclipped, the shown time whole. */
function expectBarInside(layout: Layout): void {
  expect(layout.parts.length).toBeGreaterThan(10);
  for (const part of layout.parts) {
    expect(inside(part.box, layout.card), `${part.name} inside the card`).toBe(true);
    expect(part.overflows, `${part.name} not clipped`).toBe(false);
  }
  expect(layout.barOverflows).toBe(false);
  expect(layout.shownTime).not.toBeNull();
  if (layout.shownTime !== null) expect(inside(layout.shownTime, layout.card)).toBe(true);
  // A date and a time of day, nothing cut off.
  expect(layout.shownTimeText).toMatch(/\d{4}.*\d{1,2}:\d{2}/);
}

async function shoot(id: string, name: string): Promise<void> {
  const path = join(ARTIFACTS_DIR, `${name}.png`);
  await page.locator(`#${id}-slot`).screenshot({ path });
  await copyFile(path, join('/tmp', `roomcanvas-${name}.png`)).catch(() => undefined);
}

function slotOf(id: string): Promise<{ rows: number; updates: number; size: number }> {
  return page.evaluate((id) => {
    const slot = document.getElementById(`${id}-slot`);
    const card = document.getElementById(id) as RoomCanvasCard | null;
    return {
      rows: Number(slot?.dataset.rows ?? '0'),
      updates: Number(slot?.dataset.updates ?? '0'),
      size: card?.getCardSize() ?? 0,
    };
  }, id);
}

beforeAll(async () => {
  server = await startServer();
  browser = await launchChromium();
  page = await openCardPage(browser, server, errors, {
    viewport: { width: 1280, height: 1600 },
    before: (newPage) => pinClock(newPage, TIME_BAR_NOW),
  });
  await mkdir(ARTIFACTS_DIR, { recursive: true });
});

afterAll(async () => {
  await browser.close();
  await server.close();
});

describe('opening History', { timeout: 90_000 }, () => {
  for (const [size, width] of Object.entries(WIDTHS)) {
    for (const container of ['sections', 'masonry'] as const) {
      it(`keeps the view's height in a ${container} card (${size}, ${width} px)`, async () => {
        const id = `${container}-${size}`;
        await mountIn(container, id, width, CONFIG);
        await page.locator(`#${id}`).scrollIntoViewIfNeeded();
        const live = await layoutOf(id);
        const liveSlot = await slotOf(id);
        expect(live.canvas).toBeGreaterThan(190);

        await clickInBar(page, id, 'button.history');
        await settle(page);
        const history = await layoutOf(id);
        expect(Math.abs(history.canvas - live.canvas)).toBeLessThanOrEqual(2);
        expect(history.cardHeight).toBeGreaterThan(live.cardHeight + 90);
        expectBarInside(history);
        const grown = await slotOf(id);
        if (container === 'sections') {
          expect(liveSlot.rows).toBe(6);
          expect(grown.rows).toBeGreaterThan(6);
          expect(grown.updates).toBeGreaterThan(liveSlot.updates);
        } else {
          expect(grown.size).toBeGreaterThan(liveSlot.size);
        }
        await shoot(id, `history-${container}-${size}`);

        // The threshold view's row with its legend, then a custom range's row.
        await clickInBar(page, id, 'input.threshold-toggle');
        await settle(page);
        const threshold = await layoutOf(id);
        expect(Math.abs(threshold.canvas - live.canvas)).toBeLessThanOrEqual(2);
        expectBarInside(threshold);
        // The main legend shows the threshold view's shares instead of the scale.
        expect(threshold.legend).toContain('Share of the time');
        await shoot(id, `history-threshold-${container}-${size}`);
        await page.locator(`#${id} roomcanvas-time-bar select.range`).selectOption('custom');
        await settle(page);
        const custom = await layoutOf(id);
        expect(Math.abs(custom.canvas - live.canvas)).toBeLessThanOrEqual(2);
        expectBarInside(custom);
        expect(custom.parts.some((p) => p.name.includes('input.start'))).toBe(true);

        // Back to live: the card is its live size again.
        await clickInBar(page, id, 'button.live');
        await settle(page);
        const back = await layoutOf(id);
        expect(Math.abs(back.canvas - live.canvas)).toBeLessThanOrEqual(2);
        expect(Math.abs(back.cardHeight - live.cardHeight)).toBeLessThanOrEqual(2);
        expect(await slotOf(id)).toMatchObject(
          container === 'sections' ? { rows: 6 } : { size: liveSlot.size },
        );
        await page.evaluate((id) => document.getElementById(`${id}-slot`)?.remove(), id);
      });
    }
  }

  it('grows a sections card from the rows set in the layout editor', async () => {
    const id = 'sized';
    await mountIn('sections', id, WIDTHS.phone, { ...CONFIG, grid_options: { rows: 8 } });
    await page.locator(`#${id}`).scrollIntoViewIfNeeded();
    const live = await layoutOf(id);
    expect((await slotOf(id)).rows).toBe(8);
    await clickInBar(page, id, 'button.history');
    await settle(page);
    const history = await layoutOf(id);
    expect(Math.abs(history.canvas - live.canvas)).toBeLessThanOrEqual(2);
    expect((await slotOf(id)).rows).toBeGreaterThan(8);
    expectBarInside(history);
    await clickInBar(page, id, 'button.live');
    await settle(page);
    expect((await slotOf(id)).rows).toBe(8);
    await page.evaluate((id) => document.getElementById(`${id}-slot`)?.remove(), id);
  });

  it('raised no errors in the page', () => {
    expect(errors).toEqual([]);
  });
});
