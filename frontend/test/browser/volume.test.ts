/**
 * The volume and slice views and the label placement in headless Chromium, with the example
 * home: pixels read back from canvas screenshots (and, for the first frame of the volume view,
 * from the canvas right after it was drawn).
 *
 * Over 500 lines: the views share one browser, one loaded home and the pixel helpers.
 */
import { mkdir } from 'node:fs/promises';
import { join } from 'node:path';

import type { Browser, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';

import type { Vec3 } from '../../src/home.js';
import type { RoomCanvasCard } from '../../src/card/roomcanvas-card.js';
import type { RoomCanvasCardConfig } from '../../src/config/card-config.js';
import type { LabelLayout } from '../../src/scene/scene-types.js';
import { EXAMPLE_BUNDLE, exampleAnswer, exampleStates, type FakeHassSpec } from './fake-home.js';
import {
  canvasPicture as readCanvas,
  drawnFrame,
  framesDrawnOver,
  openCardPage,
  pixelAt,
  waitForRest,
  warmth,
  type Picture,
} from './page-helpers.js';
import {
  ARTIFACTS_DIR,
  launchChromium,
  startServer,
  type TestServer,
  pinDaytime,
} from './harness.js';

declare global {
  interface Window {
    renders: Record<string, number>;
    /** The first frame each card drew, read from its canvas right after it was drawn. */
    firstFrames: Record<string, Uint8ClampedArray>;
  }
}

const CONFIG: RoomCanvasCardConfig = { type: 'custom:roomcanvas-card', sensors: false };
/** Software WebGL refines the volume image in a few seconds; give each test room for it. */
const SLOW = 120_000;

/** The bedroom air's mean warmth in the first volume test, compared after the values swap. */
let bedroomWarmth = 0;
let server: TestServer;
let browser: Browser;
let page: Page;
const pageErrors: string[] = [];

function spec(temperatures: Record<string, number>): FakeHassSpec {
  return { answer: exampleAnswer(), states: exampleStates(temperatures) };
}

async function mountCard(id: string, config: RoomCanvasCardConfig, hass: FakeHassSpec) {
  await page.evaluate(
    ({ id, config, hass }) => {
      const slot = Object.assign(document.createElement('div'), { className: 'slot' });
      slot.style.height = '480px';
      const card = document.createElement('roomcanvas-card');
      card.id = id;
      window.renders[id] = 0;
      card.addEventListener('roomcanvas-rendered', () => {
        window.renders[id] = (window.renders[id] ?? 0) + 1;
        if (window.firstFrames[id] !== undefined) return;
        // Right after drawing, the canvas still holds the frame: copy it.
        const canvas = card.shadowRoot?.querySelector('canvas');
        if (!canvas) return;
        const copy = new OffscreenCanvas(canvas.width, canvas.height);
        const context = copy.getContext('2d');
        context?.drawImage(canvas, 0, 0);
        const data = context?.getImageData(0, 0, canvas.width, canvas.height).data;
        if (data) window.firstFrames[id] = data;
      });
      card.setConfig(config);
      card.hass = window.makeHass(hass);
      slot.append(card);
      document.getElementById('cards')?.append(slot);
    },
    { id, config, hass },
  );
  // Cards draw only while on screen.
  await page.locator(`#${id}`).scrollIntoViewIfNeeded();
  await page.waitForFunction(
    (id) =>
      (document.getElementById(id) as RoomCanvasCard | null)?.sceneForTesting !== undefined &&
      (window.renders[id] ?? 0) > 0,
    id,
    { timeout: 60_000 },
  );
  await page.locator(`#${id}`).scrollIntoViewIfNeeded();
}

/** Gives a card new values and waits until it has taken them (its refinement restarts then). */
async function setHass(id: string, hass: FakeHassSpec): Promise<void> {
  await page.evaluate(
    async ({ id, hass }) => {
      const card = document.getElementById(id) as RoomCanvasCard | null;
      if (card === null) throw new Error(`no card ${id}`);
      card.hass = window.makeHass(hass);
      await card.updateComplete;
    },
    { id, hass },
  );
}

async function removeCard(id: string): Promise<void> {
  await page.evaluate((id) => document.getElementById(id)?.parentElement?.remove(), id);
}

/** Waits until the volume image of a card is converged and no frame follows for a while. */
async function waitConverged(id: string): Promise<void> {
  await page.waitForFunction(
    (id) =>
      (document.getElementById(id) as RoomCanvasCard | null)?.sceneForTesting?.volumeProgress
        ?.converged === true,
    id,
    { timeout: 60_000 },
  );
}

type Rgb = [number, number, number];

/**
 * The RGBA bytes of the first frame a card drew (empty before it drew one), handed over as
 * base64: an array of numbers that long takes seconds to hand over.
 */
async function firstFrame(id: string): Promise<Uint8Array> {
  const base64 = await page.evaluate((id) => {
    const data = window.firstFrames[id] ?? new Uint8ClampedArray();
    let text = '';
    for (let i = 0; i < data.length; i += 0x8000) {
      text += String.fromCharCode(...data.subarray(i, i + 0x8000));
    }
    return btoa(text);
  }, id);
  return Buffer.from(base64, 'base64');
}

/** The card's canvas as pixels (page-helpers' reader), saved as an artifact when named. */
function canvasPicture(id: string, file?: string): Promise<Picture> {
  return readCanvas(page, id, file === undefined ? undefined : join(ARTIFACTS_DIR, file));
}

const mean = (values: number[]): number => values.reduce((a, b) => a + b, 0) / values.length;
const difference = (a: Rgb, b: Rgb): number =>
  Math.max(Math.abs(a[0] - b[0]), Math.abs(a[1] - b[1]), Math.abs(a[2] - b[2]));

/** Projects points (bundle axes) to canvas CSS pixels through a card's test hook. */
function project(
  id: string,
  points: Vec3[],
): Promise<{ x: number; y: number; visible: boolean }[]> {
  return page.evaluate(
    ({ id, points }) => {
      const hook = (document.getElementById(id) as RoomCanvasCard | null)?.sceneForTesting;
      if (hook === undefined) throw new Error('no scene');
      return points.map((p) => hook.project(p));
    },
    { id, points },
  );
}

/** Points in a room's air at a height above its floor (9.45 m), on a grid inside its outline. */
function airPoints(x0: number, x1: number, y0: number, y1: number, height: number): Vec3[] {
  const points: Vec3[] = [];
  for (let x = x0; x <= x1 + 1e-9; x += 0.4) {
    for (let y = y0; y <= y1 + 1e-9; y += 0.4) points.push([x, 9.45 + height, -y]);
  }
  return points;
}

beforeAll(async () => {
  server = await startServer();
  browser = await launchChromium();
  page = await openCardPage(browser, server, pageErrors, {
    viewport: { width: 800, height: 700 },
    before: async (newPage) => {
      await pinDaytime(newPage);
      await newPage.addInitScript(() => {
        window.firstFrames = {};
      });
    },
  });
  await mkdir(ARTIFACTS_DIR, { recursive: true });
});

afterAll(async () => {
  await browser.close();
  await server.close();
});

describe('volume view', { timeout: SLOW }, () => {
  it('shows the hot room’s air warm and the cold room’s cold, converges and then stops', async () => {
    await mountCard(
      'volume',
      { ...CONFIG, mode: 'volume', labels: false, opacity: 0.85 },
      spec({ bedroom: 26, living: 16 }),
    );
    await waitConverged('volume');
    const converged = await canvasPicture('volume', 'card-volume.png');
    // Air below the cut walls (1.4 m: the air above the cut is cut away with them), away from
    // the walls.
    const bedroom = await project('volume', airPoints(0.6, 3.4, 0.6, 3.8, 0.7));
    const living = await project('volume', airPoints(4.6, 11.8, 0.6, 2.6, 0.7));
    const warm = (points: { x: number; y: number }[]): number =>
      mean(points.map((p) => warmth(pixelAt(converged, p))));
    bedroomWarmth = warm(bedroom);
    expect(bedroomWarmth).toBeGreaterThan(10);
    expect(warm(living)).toBeLessThan(-10);
    expect(bedroomWarmth - warm(living)).toBeGreaterThan(40);

    // The first frame was the fast image; the converged one differs from it.
    const first = await firstFrame('volume');
    expect(first.length).toBe(converged.data.length);
    let differing = 0;
    for (let i = 0; i < first.length; i += 4) {
      const d = Math.max(
        Math.abs((first[i] ?? 0) - (converged.data[i] ?? 0)),
        Math.abs((first[i + 1] ?? 0) - (converged.data[i + 1] ?? 0)),
        Math.abs((first[i + 2] ?? 0) - (converged.data[i + 2] ?? 0)),
      );
      if (d > 3) differing += 1;
    }
    expect(differing).toBeGreaterThan(first.length / 4 / 100);

    // Converged: no more frames without a reason.
    const progress = await page.evaluate(
      () =>
        (document.getElementById('volume') as RoomCanvasCard | null)?.sceneForTesting
          ?.volumeProgress,
    );
    expect(progress).toMatchObject({ converged: true, fast: false });
    const renders = await page.evaluate(() => window.renders.volume ?? 0);
    expect(await framesDrawnOver(page, 'volume')).toBe(0);
    // The fast frame, then the refinement frames, then nothing.
    expect(renders).toBeLessThanOrEqual((progress?.frames ?? 0) + 3);
  });

  it('restarts the refinement when a value changes', async () => {
    const before = await page.evaluate(() => window.renders.volume ?? 0);
    await setHass('volume', spec({ bedroom: 16, living: 26 }));
    await page.waitForFunction((before) => (window.renders.volume ?? 0) > before + 2, before, {
      timeout: 30_000,
    });
    await waitConverged('volume');
    const picture = await canvasPicture('volume');
    const bedroom = await project('volume', airPoints(0.6, 3.4, 0.6, 3.8, 0.7));
    const now = mean(bedroom.map((p) => warmth(pixelAt(picture, p))));
    expect(now).toBeLessThan(0);
    expect(now).toBeLessThan(bedroomWarmth - 25);
  });

  it('draws no fog in front of a wall that hides the room behind it', async () => {
    // The same view without fog, to compare with: every value at comfort, where the `extremes`
    // transfer function makes the air clear (the same card otherwise, so the same camera).
    await mountCard(
      'novolume',
      { ...CONFIG, mode: 'volume', labels: false, opacity: 0.85 },
      spec({ bedroom: 21, living: 21 }),
    );
    await waitConverged('novolume');
    await page.locator('#volume').scrollIntoViewIfNeeded();
    // Taken: the refinement starts again, and converges with the new values.
    await setHass('volume', spec({ bedroom: 26, living: 16 }));
    await waitConverged('volume');
    const fog = await canvasPicture('volume');
    await page.locator('#novolume').scrollIntoViewIfNeeded();
    const plain = await canvasPicture('novolume');
    // The outside of the bedroom's south wall (plan y = 0, facing the camera), below the cut:
    // the bedroom's hot air lies right behind it.
    const wallPoints: Vec3[] = [];
    for (let x = 0.5; x <= 3.5; x += 0.25) {
      for (const h of [0.35, 0.6, 0.85]) wallPoints.push([x, 9.45 + h, 0.2]);
    }
    const screen = await project('volume', wallPoints);
    const onFacade = await page.evaluate(
      (points) => {
        const hook = (document.getElementById('volume') as RoomCanvasCard | null)?.sceneForTesting;
        return points.map((p) => hook?.surfaceAt(p.x, p.y)?.kind ?? null);
      },
      screen.map(({ x, y }) => ({ x, y })),
    );
    const facade = screen.filter((_, i) => ['facade', 'wall'].includes(onFacade[i] ?? ''));
    expect(facade.length).toBeGreaterThan(10);
    for (const point of facade) {
      expect(difference(pixelAt(fog, point), pixelAt(plain, point))).toBeLessThan(12);
    }
    // So does the fast image drawn while the view moves: the first frame of each card (the same
    // view, the same values as now).
    const firstPicture = async (id: string): Promise<Picture> => ({
      width: fog.width,
      height: fog.height,
      data: await firstFrame(id),
    });
    const fastFog = await firstPicture('volume');
    const fastPlain = await firstPicture('novolume');
    expect(fastFog.data.length).toBe(fog.data.length);
    for (const point of facade) {
      expect(difference(pixelAt(fastFog, point), pixelAt(fastPlain, point))).toBeLessThan(12);
    }
    const fastAir = await project('volume', airPoints(0.4, 1.6, 0.4, 1.6, 0.7));
    const fastTinted = fastAir.filter(
      (p) => difference(pixelAt(fastFog, p), pixelAt(fastPlain, p)) > 25,
    );
    expect(fastTinted.length).toBeGreaterThan(fastAir.length * 0.6);
    // While the hot air right behind that wall, near the hot sensor, is clearly tinted where
    // nothing hides it.
    const air = await project('volume', airPoints(0.4, 1.6, 0.4, 1.6, 0.7));
    const tinted = air.filter((p) => difference(pixelAt(fog, p), pixelAt(plain, p)) > 25);
    expect(tinted.length).toBeGreaterThan(air.length * 0.6);
    // No fog spills over the home's outline: wherever the two pictures differ by a tint (more
    // than the few levels anti-aliased edges may differ by; every second pixel), the first
    // surface under the pixel is part of the home, never the ground, the context block or the
    // background beyond the outline.
    const changed: { x: number; y: number }[] = [];
    for (let y = 0; y < plain.height; y += 2) {
      for (let x = 0; x < plain.width; x += 2) {
        if (difference(pixelAt(fog, { x, y }), pixelAt(plain, { x, y })) > 6) {
          changed.push({ x, y });
        }
      }
    }
    expect(changed.length).toBeGreaterThan(1000);
    const outside = await page.evaluate((points) => {
      const hook = (document.getElementById('volume') as RoomCanvasCard | null)?.sceneForTesting;
      return points.filter((p) => {
        const kind = hook?.surfaceAt(p.x, p.y)?.kind ?? null;
        return kind === null || kind === 'ground' || kind === 'context';
      });
    }, changed);
    expect(outside, JSON.stringify(outside.slice(0, 10))).toEqual([]);
    await removeCard('novolume');
    await removeCard('volume');
  });

  it('draws no fog of the next room over a room’s own walls, moving or still', async () => {
    // Uniform haze, every room warm (red): the rooms' walls just below the cut have hardly any
    // air in front of them (the air ends at the cut), but a whole room behind them. They must
    // look as they do with the haze almost gone, in the fast image and converged.
    const config: RoomCanvasCardConfig = {
      ...CONFIG,
      mode: 'volume',
      labels: false,
      transfer: 'fog',
    };
    const warm = spec(Object.fromEntries(EXAMPLE_BUNDLE.rooms.map((room) => [room.id, 26])));
    await mountCard('clear', { ...config, opacity: 0.02 }, warm);
    await waitConverged('clear');
    const clear = await canvasPicture('clear');
    // The still frame is antialiased, the fast image (drawn while moving) is not: each is
    // compared with the clear view drawn the same way.
    const clearMoving = await drawnFrame(page, 'clear', false);
    await removeCard('clear');
    await mountCard('haze', { ...config, opacity: 0.6 }, warm);
    await waitConverged('haze');
    const still = await canvasPicture('haze', 'card-volume-haze.png');
    const fast: Picture = {
      width: still.width,
      height: still.height,
      data: await firstFrame('haze'),
    };
    // Every second pixel over the home whose first surface is a room's wall within 6 cm below
    // the cut (1.4 m above the floor at 9.45 m).
    const corners = await project('haze', [
      ...airPoints(0, 12.4, 0, 8.6, 0),
      ...airPoints(0, 12.4, 0, 8.6, 1.4),
    ]);
    const xs = corners.map((p) => p.x);
    const ys = corners.map((p) => p.y);
    const walls = await page.evaluate(
      ({ x0, x1, y0, y1 }) => {
        const hook = (document.getElementById('haze') as RoomCanvasCard | null)?.sceneForTesting;
        const found: { x: number; y: number }[] = [];
        for (let y = y0; y <= y1; y += 2) {
          for (let x = x0; x <= x1; x += 2) {
            const hit = hook?.surfaceAt(x, y);
            if (hit?.kind !== 'wall' || hit.room === null) continue;
            const below = 9.45 + 1.4 - hit.point[1];
            if (below > 0.01 && below < 0.06) found.push({ x, y });
          }
        }
        return found;
      },
      {
        x0: Math.round(Math.min(...xs)),
        x1: Math.round(Math.max(...xs)),
        y0: Math.round(Math.min(...ys)),
        y1: Math.round(Math.max(...ys)),
      },
    );
    expect(walls.length).toBeGreaterThan(30);
    const fogged = (picture: Picture, reference: Picture): { x: number; y: number }[] =>
      walls.filter((p) => difference(pixelAt(picture, p), pixelAt(reference, p)) >= 16);
    expect(fogged(still, clear), 'converged').toEqual([]);
    expect(fogged(fast, clearMoving), 'fast image').toEqual([]);
    // While the haze is plain to see over the floors.
    const living = await project('haze', airPoints(4.6, 11.8, 0.6, 2.6, 0));
    const tinted = living.filter((p) => difference(pixelAt(still, p), pixelAt(clear, p)) > 25);
    expect(tinted.length).toBeGreaterThan(living.length * 0.6);
    await removeCard('haze');
  });
});

describe('slice view', { timeout: SLOW }, () => {
  it('colours a plane through the rooms and moves it with the slider', async () => {
    await mountCard(
      'slice',
      { ...CONFIG, mode: 'slice', labels: false, slice_height: 0.6 },
      spec({ bedroom: 26, living: 16 }),
    );
    const low = await canvasPicture('slice', 'card-slice.png');
    const bedroomLow = await project('slice', airPoints(1, 3, 1, 3.4, 0.6));
    const livingLow = await project('slice', airPoints(5, 11, 1, 2.4, 0.6));
    expect(mean(bedroomLow.map((p) => warmth(pixelAt(low, p))))).toBeGreaterThan(25);
    expect(mean(livingLow.map((p) => warmth(pixelAt(low, p))))).toBeLessThan(-25);

    const renders = await page.evaluate(() => window.renders.slice ?? 0);
    await page.evaluate(() => {
      const input = document
        .getElementById('slice')
        ?.shadowRoot?.querySelector<HTMLInputElement>('.slice input');
      if (!input) throw new Error('no slice slider');
      input.value = '2.2';
      input.dispatchEvent(new Event('input'));
    });
    await page.waitForFunction((n) => (window.renders.slice ?? 0) > n, renders);
    const high = await canvasPicture('slice');
    // The plane is now above the cut walls: its bedroom part is seen where the plane at 2.2 m
    // projects, and the text says the new height.
    const bedroomHigh = await project('slice', airPoints(1, 3, 1, 3.4, 2.2));
    expect(mean(bedroomHigh.map((p) => warmth(pixelAt(high, p))))).toBeGreaterThan(25);
    const moved = bedroomHigh.filter((p, i) => {
      const before = bedroomLow[i];
      return before !== undefined && Math.hypot(p.x - before.x, p.y - before.y) > 8;
    });
    expect(moved.length).toBe(bedroomHigh.length);
    const text = await page.evaluate(
      () => document.getElementById('slice')?.shadowRoot?.querySelector('.slice')?.textContent,
    );
    expect(text).toContain('2.20 m');
    await removeCard('slice');
  });
});

describe('label placement', { timeout: SLOW }, () => {
  const layout = (id: string): Promise<LabelLayout[]> =>
    page.evaluate(
      (id) =>
        (document.getElementById(id) as RoomCanvasCard | null)?.sceneForTesting?.labelLayout() ??
        [],
      id,
    );

  /**
   * No chip is shown whose anchor (its place's centre, or its leader's end on the floor) the
   * model hides: the first surface on the way is not nearer.
   */
  async function expectAnchorsSeen(id: string): Promise<void> {
    const seen = await page.evaluate((id) => {
      const hook = (document.getElementById(id) as RoomCanvasCard | null)?.sceneForTesting;
      if (hook === undefined) return [];
      const eye = hook.cameraPosition;
      return hook.labelLayout().map((l) => {
        const centre = l.anchor;
        const screen = hook.project(centre);
        const hit = hook.surfaceAt(screen.x, screen.y);
        const distance = Math.hypot(centre[0] - eye[0], centre[1] - eye[1], centre[2] - eye[2]);
        return { room: l.room, distance, hit: hit?.distance ?? Infinity, kind: hit?.kind };
      });
    }, id);
    expect(seen.length).toBeGreaterThan(0);
    for (const { room, distance, hit, kind } of seen) {
      expect(hit, `${room} behind ${String(kind)}`).toBeGreaterThan(distance - 0.15);
    }
  }

  it('lays out one label per room without overlaps, none hidden by a wall', async () => {
    await mountCard('labels', { ...CONFIG, mode: 'rooms' }, spec({ bedroom: 24, living: 19 }));
    await canvasPicture('labels', 'card-label-layout.png');
    const labels = await layout('labels');
    expect(labels.map((l) => l.room).sort()).toEqual(EXAMPLE_BUNDLE.rooms.map((r) => r.id).sort());
    for (const [i, a] of labels.entries()) {
      for (const b of labels.slice(i + 1)) {
        const overlap =
          a.box.left < b.box.right &&
          b.box.left < a.box.right &&
          a.box.top < b.box.bottom &&
          b.box.top < a.box.bottom;
        expect(overlap, `${a.room} and ${b.room}`).toBe(false);
      }
    }
    await expectAnchorsSeen('labels');
  });

  it('moves a label to a place that faces the camera after the view turns', async () => {
    const before = await layout('labels');
    const renders = await page.evaluate(() => window.renders.labels ?? 0);
    await page.evaluate(() => {
      (document.getElementById('labels') as RoomCanvasCard | null)?.sceneForTesting?.orbit(180);
    });
    await page.waitForFunction((n) => (window.renders.labels ?? 0) > n, renders);
    // The labels move once the turn has come to rest.
    await waitForRest(page, 'labels');
    const after = await layout('labels');
    const eye = await page.evaluate(() => {
      const hook = (document.getElementById('labels') as RoomCanvasCard | null)?.sceneForTesting;
      return hook?.cameraPosition;
    });
    if (eye === undefined) throw new Error('no camera position');
    // Every label shown on a place faces the camera from where it is now.
    for (const label of after) {
      const p = label.place;
      if (p === null) continue;
      const toEye = [0, 1, 2].map((k) => (eye[k] ?? 0) - (p.origin[k] ?? 0));
      const length = Math.hypot(...toEye);
      const facing = toEye.reduce((s, v, k) => s + v * (p.forward[k] ?? 0), 0) / length;
      expect(facing, label.room).toBeGreaterThan(0.2);
    }
    await expectAnchorsSeen('labels');
    // And labels have moved to other places or points of their rooms.
    const changed = after.filter((a) => {
      const old = before.find((b) => b.room === a.room);
      return old !== undefined && old.anchor.join() !== a.anchor.join();
    });
    expect(changed.length).toBeGreaterThan(0);
    await page.screenshot({ path: join(ARTIFACTS_DIR, 'card-labels-turned.png') });
  });

  it('shows no label of a room the facade hides, though its places face the camera', async () => {
    // From the street south of the home at eye height below the wall cut (the floor is at
    // 9.45 m, the cut 1.4 m above it): the places of the rooms behind the living room and the
    // bedroom lie in the view and face the camera, but walls stand between. (The living room and
    // the bedroom have windows to the street: what is seen through glass counts as seen.)
    await mountCard(
      'low',
      {
        ...CONFIG,
        mode: 'rooms',
        views: [{ name: 'Street', position: [6.2, 10.2, 9], target: [6.2, 10.4, -4.3] }],
        view: 'Street',
      },
      spec({ bedroom: 24, living: 19 }),
    );
    await waitForRest(page, 'low');
    await canvasPicture('low', 'card-labels-hidden.png');
    const shown = await layout('low');
    const inside = ['hall', 'kitchen', 'bathroom', 'wc', 'guest-room'];
    // The places exist and face the camera: without the depth filter they would be chosen.
    const candidates = await page.evaluate((inside) => {
      const hook = (document.getElementById('low') as RoomCanvasCard | null)?.sceneForTesting;
      if (hook === undefined) return 0;
      const eye = hook.cameraPosition;
      return hook.labelPlaces().filter((p) => {
        if (!inside.includes(p.room)) return false;
        const toEye = [0, 1, 2].map((k) => (eye[k] ?? 0) - (p.origin[k] ?? 0));
        const facing = toEye.reduce((s, v, k) => s + v * (p.forward[k] ?? 0), 0);
        return facing > 0 && hook.project(p.origin).visible;
      }).length;
    }, inside);
    expect(candidates).toBeGreaterThan(3);
    expect(shown.filter((l) => inside.includes(l.room)).map((l) => l.room)).toEqual([]);
    if (shown.length > 0) await expectAnchorsSeen('low');
    await removeCard('low');
  });

  it('raised no errors in the page', () => {
    expect(pageErrors).toEqual([]);
  });
});
