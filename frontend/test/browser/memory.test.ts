/**
 * Mounting and unmounting the card 50 times leaves no GPU objects and no JS heap behind. A file
 * of its own, so it runs alongside the other browser tests.
 */
import type { Browser, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';

import { exampleAnswer, exampleStates, type FakeHassSpec } from './fake-home.js';
import { launchChromium, pinDaytime, startServer, type TestServer } from './harness.js';
import { openCardPage } from './page-helpers.js';

let server: TestServer;
let browser: Browser;
let page: Page;
const pageErrors: string[] = [];

beforeAll(async () => {
  server = await startServer();
  browser = await launchChromium();
  page = await openCardPage(browser, server, pageErrors, {
    viewport: { width: 800, height: 700 },
    before: pinDaytime,
  });
});

afterAll(async () => {
  await browser.close();
  await server.close();
});

/** Mounts a card, waits for its first frame, reads its GPU counters and removes it. */
function cycle(spec: FakeHassSpec): Promise<{ geometries: number; textures: number }> {
  return page.evaluate(
    (spec) =>
      new Promise<{ geometries: number; textures: number }>((resolve) => {
        const cards = document.getElementById('cards');
        const slot = Object.assign(document.createElement('div'), { className: 'slot' });
        const card = document.createElement('roomcanvas-card');
        card.addEventListener('roomcanvas-rendered', () => {
          const memory = card.sceneForTesting?.memory;
          slot.remove();
          resolve({ geometries: memory?.geometries ?? -1, textures: memory?.textures ?? -1 });
        });
        card.setConfig({ type: 'custom:roomcanvas-card' });
        card.hass = window.makeHass(spec);
        slot.append(card);
        cards?.append(slot);
      }),
    spec,
  );
}

describe('roomcanvas-card memory', () => {
  it('does not grow GPU objects or the JS heap over 50 mounts and unmounts', async () => {
    const cdp = await page.context().newCDPSession(page);
    const spec: FakeHassSpec = { answer: exampleAnswer(), states: exampleStates({ living: 24 }) };
    const heap = async (): Promise<number> => {
      await cdp.send('HeapProfiler.collectGarbage');
      return (await cdp.send('Runtime.getHeapUsage')).usedSize;
    };
    const first = await cycle(spec);
    await cycle(spec);
    const heapBefore = await heap();
    const counts: { geometries: number; textures: number }[] = [];
    for (let i = 0; i < 48; i += 1) counts.push(await cycle(spec));
    const heapAfter = await heap();
    expect(first.geometries).toBeGreaterThan(5);
    expect(first.textures).toBeGreaterThan(5);
    for (const count of counts) expect(count).toEqual(first);
    // Allow for JIT and caches settling; one leaked scene (model, labels) is megabytes.
    expect(heapAfter - heapBefore).toBeLessThan(1_500_000);
    expect(await page.evaluate(() => document.querySelectorAll('roomcanvas-card').length)).toBe(0);
    expect(pageErrors).toEqual([]);
    // A limit for a hang, not a speed: 50 loads in software WebGL take one and a half minutes on
    // an idle machine, several on a busy one.
  }, 600_000);
});
