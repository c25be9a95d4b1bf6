/**
 * The time bar in headless Chromium with a fake history: history mode shows the values at the
 * shown time (scrubbing recolours the rooms), playback advances the shown time and fetches the
 * next chunk ahead, gaps grey the rooms, errors become a sentence, the threshold view marks the
 * rooms that were above the threshold, and the sun follows the shown time.
 */
import { mkdir } from 'node:fs/promises';
import { join } from 'node:path';

import type { Browser, Page } from 'playwright-core';
import { afterAll, afterEach, beforeAll, describe, expect, it } from 'vitest';

import type { RoomCanvasCard } from '../../src/card/roomcanvas-card.js';
import type { RoomCanvasCardConfig } from '../../src/config/card-config.js';
import { sunPosition } from '../../src/sun.js';
import {
  EXAMPLE_BUNDLE,
  exampleAnswer,
  exampleStates,
  historyAnswer,
  type FakeHassSpec,
} from './fake-home.js';
import {
  ARTIFACTS_DIR,
  TIME_BAR_NOW,
  launchChromium,
  pinClock,
  startServer,
  type TestServer,
} from './harness.js';
import {
  canvasPicture,
  chroma,
  clickInBar,
  floorShare,
  framesDrawnOver,
  mountCard,
  openCardPage,
  renderCount,
  settle,
  slideTo,
  timeBarText,
  warmth,
} from './page-helpers.js';

let server: TestServer;
let browser: Browser;
let page: Page;
const errors: string[] = [];
/** Every URL the page asked for. */
const requested: string[] = [];

const CONFIG: RoomCanvasCardConfig = {
  type: 'custom:roomcanvas-card',
  labels: false,
  sensors: false,
};
/** The page's clock stands still at this moment (s): the 24 hours shown end at the next full hour. */
const NOW = Math.floor(TIME_BAR_NOW.getTime() / 1000);
const HOUR_END = Math.ceil(NOW / 3600) * 3600;
/** The last 24 hours: the living room cold in the first half, hot in the second; the bedroom the other way. */
const SWITCH_AT = HOUR_END - 12 * 3600;
const HISTORY = historyAnswer({
  start: HOUR_END - 40 * 86_400,
  end: HOUR_END,
  switchAt: SWITCH_AT,
  early: { living: 16, bedroom: 26 },
  late: { living: 26, bedroom: 16 },
  outdoor: 5,
  gapFrom: HOUR_END - 18 * 3600,
  gapTo: HOUR_END - 16 * 3600,
});

function spec(extra: Partial<FakeHassSpec> = {}): FakeHassSpec {
  return {
    answer: exampleAnswer(),
    states: exampleStates({ living: 21, bedroom: 21 }, 45, TIME_BAR_NOW),
    history: { answer: HISTORY, shares: { living: 0.9, bedroom: 0 } },
    ...extra,
  };
}

type Controller = NonNullable<RoomCanvasCard['timeForTesting']>;

/** Reads something of a card's time controller. */
function controller<T>(id: string, read: (c: Controller) => T): Promise<T> {
  return page.evaluate(
    ({ id, body }) => {
      const card = document.getElementById(id) as RoomCanvasCard | null;
      if (card === null) throw new Error('no card');
      const time = card.timeForTesting;
      if (time === undefined) throw new Error('History was not opened');
      // eslint-disable-next-line @typescript-eslint/no-implied-eval
      return (new Function('c', `return (${body})(c)`) as (c: Controller) => T)(time);
    },
    { id, body: read.toString() },
  );
}

function seriesCalls(): Promise<Record<string, unknown>[]> {
  return page.evaluate(() =>
    (window.wsCalls as Record<string, unknown>[]).filter((m) => m.type === 'roomcanvas/series'),
  );
}

/** The text of a card's legend, spaces closed. */
function legendText(id: string): Promise<string> {
  return page.evaluate(
    (id) =>
      (
        document.getElementById(id)?.shadowRoot?.querySelector('.legend')?.textContent ?? ''
      ).replace(/\s+/g, ' '),
    id,
  );
}

const cold = (p: [number, number, number]): boolean => warmth(p) < -25;
const hot = (p: [number, number, number]): boolean => warmth(p) > 25;

beforeAll(async () => {
  server = await startServer();
  browser = await launchChromium();
  page = await openCardPage(browser, server, errors, {
    before: (newPage) => {
      newPage.on('request', (request) => requested.push(request.url()));
      return pinClock(newPage, TIME_BAR_NOW);
    },
  });
  await mkdir(ARTIFACTS_DIR, { recursive: true });
});

// A test that fails while playing must not leave the next ones a moving shown time.
afterEach(async () => {
  await page.evaluate(() => {
    for (const card of document.querySelectorAll('roomcanvas-card')) {
      card.timeForTesting?.pause();
    }
  });
});

afterAll(async () => {
  await browser.close();
  await server.close();
});

describe('the time bar', { timeout: 60_000 }, () => {
  it('starts live and shows the live values', async () => {
    await mountCard(page, 'rooms', CONFIG, spec());
    expect(await timeBarText(page, 'rooms')).toContain('Live');
    expect(await seriesCalls()).toEqual([]);
    const text = await timeBarText(page, 'rooms');
    // The current time in Home Assistant's time zone, in English.
    expect(text).toMatch(/\d{2}:\d{2}/);
  });

  it('loads the history part of the bar only when History is first opened', async () => {
    const historyChunkFetched = (): boolean =>
      requested.some((url) => /\/chunks\/history-bar-[^/]*\.js$/.test(new URL(url).pathname));
    // The card drew its first frame, and the bar shows Live and History: the chunk is not there.
    await expect.poll(() => timeBarText(page, 'rooms')).toContain('History');
    expect(historyChunkFetched()).toBe(false);
    const modelLoaded = (): Promise<boolean> =>
      page.evaluate(
        () =>
          (document.getElementById('rooms') as RoomCanvasCard | null)?.timeForTesting !== undefined,
      );
    expect(await modelLoaded()).toBe(false);
    // Opening History fetches it, and the bar opens below the view with the history's controls.
    await clickInBar(page, 'rooms', 'button.history');
    await expect.poll(historyChunkFetched).toBe(true);
    await expect
      .poll(() =>
        page.evaluate(() => {
          const root = document.getElementById('rooms')?.shadowRoot;
          const bar = root?.querySelector('roomcanvas-time-bar:not([overlay])');
          return bar?.shadowRoot?.querySelector('input.slider') !== null && bar !== null;
        }),
      )
      .toBe(true);
    expect(await controller('rooms', (c) => c.mode)).toBe('history');
    await expect.poll(async () => (await seriesCalls()).length).toBeGreaterThan(0);
    // Back to live: the model stays, the overlay shows the clock again.
    await clickInBar(page, 'rooms', 'button.live');
    expect(await controller('rooms', (c) => c.mode)).toBe('live');
    await expect.poll(() => timeBarText(page, 'rooms')).toMatch(/\d{2}:\d{2}/);
  });

  it('switches to history and scrubbing recolours the rooms', async () => {
    await clickInBar(page, 'rooms', 'button.history');
    await expect.poll(async () => (await seriesCalls()).length).toBeGreaterThan(0);
    const [call] = await seriesCalls();
    expect(call).toMatchObject({
      type: 'roomcanvas/series',
      entry_id: 'example',
      resolution: 'hour',
      aggregate: 'mean',
      quantities: ['temperature'],
    });
    expect(Date.parse(String(call?.end)) / 1000).toBe(HOUR_END);
    // The shown time starts at the latest history: the living room is hot, the bedroom cold.
    await expect.poll(() => floorShare(page, 'rooms', 'living', hot)).toBeGreaterThan(0.95);
    expect(await floorShare(page, 'rooms', 'bedroom', cold)).toBeGreaterThan(0.95);

    await slideTo(page, 'rooms', HOUR_END - 20 * 3600);
    await expect.poll(() => floorShare(page, 'rooms', 'living', cold)).toBeGreaterThan(0.95);
    expect(await floorShare(page, 'rooms', 'bedroom', hot)).toBeGreaterThan(0.95);
    await canvasPicture(page, 'rooms', join(ARTIFACTS_DIR, 'card-history.png'));
    // The legend's range spans the indoor values of the whole range shown.
    const legend = await legendText('rooms');
    expect(legend).toContain('Temperature');
    expect(legend).toContain('auto 16–26 °C');
  });

  it('interpolates between steps and shows the shown time', async () => {
    // Half way between the middles of the last cold hour and the first hot one.
    await slideTo(page, 'rooms', SWITCH_AT);
    const values = await page.evaluate(() => {
      const card = document.getElementById('rooms') as RoomCanvasCard | null;
      return card?.timeForTesting?.values()?.rooms;
    });
    expect(values?.living).toBeCloseTo(21, 5);
    expect(values?.bedroom).toBeCloseTo(21, 5);
    // Every room at 21 °C now, but the range stays the whole history's: no colours jump.
    expect(await legendText('rooms')).toContain('auto 16–26 °C');
    const expected = new Intl.DateTimeFormat('en', {
      timeZone: 'Europe/Berlin',
      hour: '2-digit',
      minute: '2-digit',
    }).format(new Date(SWITCH_AT * 1000));
    expect(await timeBarText(page, 'rooms')).toContain(expected);
  });

  it('masks the rooms without a value at the shown time', async () => {
    await slideTo(page, 'rooms', HOUR_END - 17 * 3600);
    await expect
      .poll(() => floorShare(page, 'rooms', 'living', (p) => chroma(p) < 12))
      .toBeGreaterThan(0.95);
  });

  it('plays: the shown time advances on animation frames, and stops on pause', async () => {
    await slideTo(page, 'rooms', HOUR_END - 23 * 3600);
    const before = await controller('rooms', (c) => c.time);
    const rendersBefore = await renderCount(page, 'rooms');
    const started = performance.now();
    await clickInBar(page, 'rooms', 'button.play');
    // Frames are drawn as the shown time advances (however slowly this machine draws them).
    await expect
      .poll(async () => {
        const advanced = (await controller('rooms', (c) => c.time)) - before;
        return advanced > 1800 && (await renderCount(page, 'rooms')) > rendersBefore + 5;
      })
      .toBe(true);
    const during = await controller('rooms', (c) => ({ time: c.time, playing: c.playing }));
    expect(during.playing).toBe(true);
    // Two steps (hours) per second by default: 7.2 s of shown time per millisecond, at most.
    expect(during.time - before).toBeLessThanOrEqual(7.2 * (performance.now() - started) + 3600);
    await clickInBar(page, 'rooms', 'button.play');
    const paused = await controller('rooms', (c) => c.time);
    await settle(page);
    // Paused: no frames are drawn (playing, every animation frame would draw one) and the shown
    // time stands still.
    expect(await framesDrawnOver(page, 'rooms')).toBe(0);
    expect(await controller('rooms', (c) => c.time)).toBe(paused);
  });

  it('fetches a long range in chunks and the next chunk ahead while playing', async () => {
    await page.locator('#rooms roomcanvas-time-bar select.range').selectOption('30d');
    await expect.poll(async () => controller('rooms', (c) => c.loading)).toBe(false);
    const calls = (await seriesCalls()).filter((m) => {
      const span = Date.parse(String(m.end)) - Date.parse(String(m.start));
      return span <= 7 * 86_400_000 && Date.parse(String(m.end)) / 1000 <= HOUR_END;
    });
    const before = (await seriesCalls()).length;
    expect(calls.length).toBeGreaterThan(0);
    // The chunk a little before a chunk boundary: playing crosses into the next one.
    const boundary = Math.ceil((HOUR_END - 20 * 86_400) / (7 * 86_400)) * 7 * 86_400;
    await slideTo(page, 'rooms', boundary - 2 * 86_400);
    await expect.poll(async () => (await seriesCalls()).length).toBe(before + 1);
    // One step (hour) per second, at most a quarter of one per frame: playback needs 48 s, and
    // 192 frames at least, to get to the boundary.
    await page.locator('#rooms roomcanvas-time-bar select.speed').selectOption('1');
    await clickInBar(page, 'rooms', 'button.play');
    // The next chunk is asked for before playback gets there.
    await expect
      .poll(async () =>
        (await seriesCalls()).some((m) => Date.parse(String(m.start)) / 1000 === boundary),
      )
      .toBe(true);
    const shown = await controller('rooms', (c) => c.time);
    expect(shown).toBeLessThan(boundary);
    await clickInBar(page, 'rooms', 'button.play');
    // Scrubbing back into a chunk already fetched asks nothing new.
    const count = (await seriesCalls()).length;
    await slideTo(page, 'rooms', boundary - 2 * 86_400);
    await settle(page);
    expect((await seriesCalls()).length).toBe(count);
    await page.locator('#rooms roomcanvas-time-bar select.range').selectOption('24h');
  });

  it('shows the threshold view: the rooms above the threshold for most of the range', async () => {
    await page.locator('#rooms roomcanvas-time-bar input.threshold-value').fill('24');
    await page.locator('#rooms roomcanvas-time-bar input.threshold-value').dispatchEvent('change');
    await page.locator('#rooms roomcanvas-time-bar input.threshold-toggle').check();
    await expect
      .poll(async () => (await seriesCalls()).some((m) => m.threshold !== undefined))
      .toBe(true);
    const call = (await seriesCalls()).find((m) => m.threshold !== undefined);
    expect(call?.threshold).toEqual({ value: 24, quantity: 'temperature', direction: 'above' });
    const red = (p: [number, number, number]): boolean => p[0] - p[2] > 40 && p[0] - p[1] > 40;
    await expect.poll(() => floorShare(page, 'rooms', 'living', red)).toBeGreaterThan(0.95);
    // The bedroom was never above: its floor keeps the neutral colour.
    expect(await floorShare(page, 'rooms', 'bedroom', (p) => chroma(p) < 20)).toBeGreaterThan(0.95);
    await canvasPicture(page, 'rooms', join(ARTIFACTS_DIR, 'card-threshold.png'));
    // The legend says what the colours are now: shares of the time, not temperatures.
    const legend = await legendText('rooms');
    expect(legend).toContain('Share of the time above 24.0 °C');
    expect(legend).toContain('0–100 %');
    expect(legend).not.toContain('Temperature');
    await page
      .locator('#rooms')
      .screenshot({ path: join(ARTIFACTS_DIR, 'card-legend-threshold.png') });
    await page.locator('#rooms roomcanvas-time-bar input.threshold-toggle').uncheck();
    await expect.poll(() => legendText('rooms')).toContain('Temperature (°C)');
  });

  it('shows the threshold view over the surfaces: the share of time above, per fragment', async () => {
    const history = historyAnswer({
      start: HOUR_END - 2 * 86_400,
      end: HOUR_END,
      switchAt: SWITCH_AT,
      // The bedroom above 21.5 °C for the second half of the day only, the living room never;
      // the other rooms and outside at 21 °C.
      early: { living: 16, bedroom: 16 },
      late: { living: 16, bedroom: 30 },
      outdoor: 21,
    });
    await mountCard(
      page,
      'surfaces',
      { ...CONFIG, mode: 'surfaces', threshold: 21.5 },
      spec({ history: { answer: history, shares: { bedroom: 0.5, living: 0 } } }),
    );
    await page.locator('#surfaces').scrollIntoViewIfNeeded();
    await clickInBar(page, 'surfaces', 'button.history');
    // The share is over the whole range; the shown time only moves the sun: show the day's noon.
    const location = EXAMPLE_BUNDLE.location;
    if (location === undefined) throw new Error('the example bundle has no location');
    let noon = HOUR_END - 86_400;
    for (let t = noon; t < HOUR_END - 60; t += 600) {
      const elevation = (s: number) =>
        sunPosition(s, location.latitude, location.longitude).elevation;
      if (elevation(t) > elevation(noon)) noon = t;
    }
    await slideTo(page, 'surfaces', noon);
    const reddish = (p: [number, number, number]): boolean => p[0] - p[2] > 30 && p[0] - p[1] > 25;
    await expect.poll(() => floorShare(page, 'surfaces', 'bedroom', reddish)).toBeGreaterThan(0.6);
    expect(await floorShare(page, 'surfaces', 'living', (p) => chroma(p) < 20)).toBeGreaterThan(
      0.9,
    );
    await canvasPicture(page, 'surfaces', join(ARTIFACTS_DIR, 'card-threshold-surfaces.png'));
    // Half of the time, not all of it: paler than the full colour of the time below 21.5 °C.
    await page.locator('#surfaces roomcanvas-time-bar select.direction').selectOption('below');
    const blue = (p: [number, number, number]): boolean => p[2] - p[0] > 60;
    await expect.poll(() => floorShare(page, 'surfaces', 'living', blue)).toBeGreaterThan(0.9);
    const saturation = async (room: string): Promise<number> => {
      const values: number[] = [];
      await floorShare(page, 'surfaces', room, (p) => {
        values.push(p[2] - p[0]);
        return true;
      });
      return values.reduce((a, b) => a + b, 0) / values.length;
    };
    expect(await saturation('bedroom')).toBeLessThan((await saturation('living')) - 30);
    await page.evaluate(() => document.getElementById('surfaces')?.parentElement?.remove());
  });

  it('moves the sun with the shown time, and turns it off at night', async () => {
    const location = EXAMPLE_BUNDLE.location;
    if (location === undefined) throw new Error('the example bundle has no location');
    const sunAt = async (t: number): Promise<{ towardsSun: number[]; intensity: number }> => {
      await slideTo(page, 'rooms', t);
      await settle(page);
      return page.evaluate(() => {
        const hook = (document.getElementById('rooms') as RoomCanvasCard | null)?.sceneForTesting;
        if (hook === undefined) throw new Error('no scene');
        return { towardsSun: [...hook.sun.towardsSun], intensity: hook.sun.intensity };
      });
    };
    // Moments of the last 24 hours, whatever the season and the hour of the run: the highest sun
    // of the full hours, another clearly up at least 2 hours from it, and the lowest (every day
    // of the year at the home's latitude has both; the light fades out between 4° and -0.5°).
    const elevation = (t: number): number =>
      sunPosition(t, location.latitude, location.longitude).elevation;
    const hours = Array.from({ length: 23 }, (_, i) => HOUR_END - (i + 1) * 3600);
    const byElevation = [...hours].sort((a, b) => elevation(b) - elevation(a));
    const highest = byElevation[0] ?? NaN;
    const lowest = byElevation[byElevation.length - 1] ?? NaN;
    const otherDay = byElevation.find((t) => elevation(t) > 4 && Math.abs(t - highest) >= 7200);
    if (otherDay === undefined) throw new Error('no second daytime hour in the last 24 hours');
    expect(elevation(highest)).toBeGreaterThan(4);
    expect(elevation(lowest)).toBeLessThan(-0.5);
    const suns = [];
    for (const t of [highest, lowest, otherDay]) suns.push({ t, ...(await sunAt(t)) });
    const [north] = [EXAMPLE_BUNDLE.coordinates.north];
    const n = Math.hypot(north[0], north[2]);
    for (const sun of suns) {
      const expected = sunPosition(sun.t, location.latitude, location.longitude);
      if (expected.elevation < 0) {
        expect(sun.intensity).toBe(0);
        continue;
      }
      expect(sun.intensity).toBeGreaterThan(0);
      // The light's compass direction: north turned clockwise by the sun's azimuth.
      const [x, , z] = sun.towardsSun;
      const northness = ((x ?? 0) * north[0] + (z ?? 0) * north[2]) / n;
      const eastness = ((x ?? 0) * -north[2] + (z ?? 0) * north[0]) / n;
      const azimuth = ((Math.atan2(eastness, northness) * 180) / Math.PI + 360) % 360;
      expect(Math.abs(((azimuth - expected.azimuth + 540) % 360) - 180)).toBeLessThan(1);
      const elevation = (Math.asin(sun.towardsSun[1] ?? 0) * 180) / Math.PI;
      expect(elevation).toBeCloseTo(Math.max(1, expected.elevation), 0);
    }
    const directions = new Set(suns.map((s) => s.towardsSun.map((c) => c.toFixed(2)).join()));
    expect(directions.size).toBeGreaterThan(1);
  });

  it('says what went wrong with the history and keeps the view', async () => {
    await mountCard(
      page,
      'failing',
      CONFIG,
      spec({
        history: {
          answer: HISTORY,
          error: { code: 'too_many_points', message: 'The request would give up to 20000 points' },
        },
      }),
      { height: 560 },
    );
    await page.locator('#failing').scrollIntoViewIfNeeded();
    await clickInBar(page, 'failing', 'button.history');
    await expect
      .poll(() => timeBarText(page, 'failing'))
      .toContain('too many points at this interval');
    expect(await page.locator('#failing canvas').count()).toBe(1);
    await clickInBar(page, 'failing', 'button.live');
    await page.evaluate(() => document.getElementById('failing')?.parentElement?.remove());
  });

  it('fits a phone: the bar wraps within 390 px', async () => {
    await mountCard(page, 'phone', CONFIG, spec(), { height: 640, width: 358 });
    await page.locator('#phone').scrollIntoViewIfNeeded();
    await clickInBar(page, 'phone', 'button.history');
    await settle(page);
    const overflow = await page.evaluate(() => {
      const bar = document
        .getElementById('phone')
        ?.shadowRoot?.querySelector('roomcanvas-time-bar');
      if (bar === null || bar === undefined) throw new Error('no bar');
      const box = bar.getBoundingClientRect();
      const inner = [...(bar.shadowRoot?.querySelectorAll('*') ?? [])].map((e) =>
        e.getBoundingClientRect(),
      );
      return { width: box.width, right: Math.max(...inner.map((r) => r.right)) - box.left };
    });
    await page
      .locator('#phone')
      .screenshot({ path: join(ARTIFACTS_DIR, 'card-time-bar-phone.png') });
    expect(overflow.width).toBeLessThanOrEqual(358);
    expect(overflow.right).toBeLessThanOrEqual(overflow.width + 0.5);
    await page.evaluate(() => document.getElementById('phone')?.parentElement?.remove());
  });

  it('has no time bar with time_bar: false', async () => {
    await mountCard(page, 'nobar', { ...CONFIG, time_bar: false }, spec(), { height: 400 });
    expect(
      await page.evaluate(
        () =>
          document.getElementById('nobar')?.shadowRoot?.querySelector('roomcanvas-time-bar') ??
          null,
      ),
    ).toBeNull();
  });

  it('raised no errors in the page', () => {
    expect(errors).toEqual([]);
  });
});
