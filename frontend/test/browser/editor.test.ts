/**
 * The built card's visual editor in headless Chromium, in a stand-in `<ha-form>` that keeps Home
 * Assistant's contract (fake-ha-form.ts): an empty config shows every option's effective value
 * (switches on where the default is on, selects and number fields at their defaults), edits
 * write only what differs from the defaults, and `entry` is a choice of the homes by title. And
 * the card itself with two homes and no `entry`: it names both and says where to choose.
 */
import { mkdir } from 'node:fs/promises';
import { join } from 'node:path';

import type { Browser, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';

import type { RoomCanvasCard } from '../../src/card/roomcanvas-card.js';
import { exampleAnswer, exampleStates, type FakeHassSpec } from './fake-home.js';
import { installFakeHaForm } from './fake-ha-form.js';
import {
  ARTIFACTS_DIR,
  launchChromium,
  pinDaytime,
  startServer,
  type TestServer,
} from './harness.js';
import { addCard, openCardPage } from './page-helpers.js';

declare global {
  interface Window {
    /** The configs the editor fired, in order. */
    editorConfigs: unknown[];
  }
}

const TYPE = 'custom:roomcanvas-card';
const FLAT = { entry_id: 'example', title: 'Our flat' };
const CABIN = { entry_id: 'e-cabin', title: 'Cabin in the woods' };

let server: TestServer;
let browser: Browser;
let page: Page;
const pageErrors: string[] = [];

beforeAll(async () => {
  server = await startServer();
  browser = await launchChromium();
  page = await openCardPage(browser, server, pageErrors, {
    viewport: { width: 800, height: 900 },
    before: async (newPage) => {
      await pinDaytime(newPage);
      await newPage.addInitScript(installFakeHaForm);
    },
  });
});

afterAll(async () => {
  await browser.close();
  await server.close();
});

function spec(homes: NonNullable<FakeHassSpec['homes']>): FakeHassSpec {
  return { answer: exampleAnswer(), states: exampleStates({}), homes };
}

/** Opens the editor as Home Assistant does (getConfigElement, hass, setConfig, in the page). */
async function openEditor(config: Record<string, unknown>, hassSpec: FakeHassSpec): Promise<void> {
  await page.evaluate(
    async ({ config, hassSpec }) => {
      document.getElementById('editor')?.remove();
      window.editorConfigs = [];
      const Card = customElements.get('roomcanvas-card') as typeof RoomCanvasCard | undefined;
      if (Card === undefined) throw new Error('not defined');
      const editor = (await Card.getConfigElement()) as HTMLElement & {
        hass: unknown;
        setConfig(config: unknown): void;
      };
      editor.id = 'editor';
      editor.hass = window.makeHass(hassSpec);
      editor.setConfig(config);
      editor.addEventListener('config-changed', (event) => {
        window.editorConfigs.push((event as CustomEvent<{ config: unknown }>).detail.config);
      });
      document.body.append(editor);
    },
    { config, hassSpec },
  );
}

/** What each control of the editor shows, by option: checked, a select's value or a text. */
function shown(): Promise<Record<string, unknown>> {
  return page.evaluate(() => {
    const values: Record<string, unknown> = {};
    for (const control of document.querySelectorAll<HTMLInputElement | HTMLSelectElement>(
      '#editor ha-form [name]',
    )) {
      values[control.name] =
        control instanceof HTMLInputElement && control.type === 'checkbox'
          ? control.checked
          : control.value;
    }
    return values;
  });
}

/** The options of the editor's `entry` select: value and the text shown. */
function entryOptions(): Promise<[string, string][]> {
  return page.evaluate(() =>
    [...document.querySelectorAll<HTMLOptionElement>('#editor select[name="entry"] option')].map(
      (option) => [option.value, option.text] as [string, string],
    ),
  );
}

async function lastConfig(count: number): Promise<unknown> {
  await expect.poll(() => page.evaluate(() => window.editorConfigs.length)).toBe(count);
  return page.evaluate(() => window.editorConfigs.at(-1));
}

describe('the visual editor', () => {
  it('shows the effective value of every option of an empty config', async () => {
    await openEditor({ type: TYPE }, spec([FLAT]));
    // Once the integration listed the homes, the only one is shown as chosen.
    await expect.poll(entryOptions).toEqual([
      ['', ''],
      ['example', 'Our flat'],
    ]);
    expect(await shown()).toEqual({
      title: '',
      entry: 'example',
      mode: 'rooms',
      quantity: 'temperature',
      scale: 'diverging',
      discrete: false,
      // The scale's ends follow the indoor values unless set: empty, "automatic".
      min: '',
      max: '',
      comfort: '21',
      steps: '9',
      wall_height: '1.4',
      ceiling: 'hidden',
      labels: true,
      sensors: true,
      transfer: 'extremes',
      opacity: '0.8',
      slice_height: '1.1',
      time_bar: true,
      history_range: '24h',
      speed: '2',
      threshold: '',
      threshold_direction: 'above',
    });
    const read = await page.evaluate(() => {
      const labelOf = (name: string): string =>
        document.querySelector(`#editor [name="${name}"]`)?.closest('label')?.textContent ?? '';
      const mode = document.querySelector<HTMLSelectElement>('#editor select[name="mode"]');
      // Every number field holds a value the browser's step and range checks accept.
      const invalid = [
        ...document.querySelectorAll<HTMLInputElement>('#editor input[type="number"]'),
      ].filter((input) => !input.validity.valid);
      return {
        labels: labelOf('labels'),
        mode: mode?.selectedOptions[0]?.text,
        invalid: invalid.map((input) => input.name),
      };
    });
    expect(read).toEqual({ labels: 'Room labels', mode: 'Room means', invalid: [] });
    // Opening the editor writes nothing.
    expect(await page.evaluate(() => window.editorConfigs)).toEqual([]);
  });

  it('writes only what differs from the defaults', async () => {
    await openEditor({ type: TYPE }, spec([FLAT]));
    await expect.poll(entryOptions).toHaveLength(2);
    const labels = page.locator('#editor input[name="labels"]');
    await labels.uncheck();
    expect(await lastConfig(1)).toEqual({ type: TYPE, labels: false });
    await labels.check();
    expect(await lastConfig(2)).toEqual({ type: TYPE });
    await page.locator('#editor select[name="quantity"]').selectOption('humidity');
    expect(await lastConfig(3)).toEqual({ type: TYPE, quantity: 'humidity' });
    // The scale's shown comfort follows the quantity; it is not written.
    expect(await shown()).toMatchObject({ quantity: 'humidity', comfort: '50', min: '' });
    await page.locator('#editor input[name="wall_height"]').fill('2.5');
    expect(await lastConfig(4)).toEqual({ type: TYPE, quantity: 'humidity', wall_height: 2.5 });
    expect(await shown()).toMatchObject({ labels: true, wall_height: '2.5' });
  });

  it('offers the homes by title when there are several', async () => {
    await openEditor({ type: TYPE }, spec([FLAT, CABIN]));
    await expect.poll(entryOptions).toEqual([
      ['', ''],
      ['example', 'Our flat'],
      ['e-cabin', 'Cabin in the woods'],
    ]);
    // None is chosen yet: the card cannot know which to show.
    expect((await shown()).entry).toBe('');
    await page.locator('#editor select[name="entry"]').selectOption({ label: CABIN.title });
    expect(await lastConfig(1)).toEqual({ type: TYPE, entry: 'e-cabin' });
    expect((await shown()).entry).toBe('e-cabin');
  });
});

describe('a card without entry and two homes', () => {
  it('names both homes and says where to choose, then shows the chosen one', async () => {
    const hassSpec = spec([FLAT, CABIN]);
    await addCard(page, 'two-homes', { type: TYPE }, hassSpec);
    const notice = page.locator('#two-homes .choose-home');
    await expect.poll(() => notice.count()).toBe(1);
    const text = (await notice.textContent())?.replace(/\s+/g, ' ') ?? '';
    expect(text).toContain('There are 2 RoomCanvas homes');
    expect(text).toContain('Our flat');
    expect(text).toContain('Cabin in the woods');
    expect(text).toContain('entry: e-cabin');
    expect(text).toContain("card's editor");
    const look = await page.evaluate(() => {
      const card = document.getElementById('two-homes');
      const box = card?.shadowRoot?.querySelector('.choose-home');
      const style = box === null || box === undefined ? undefined : getComputedStyle(box);
      return {
        role: box?.getAttribute('role'),
        fontSize: style?.fontSize,
        // No red line of text under the view besides it.
        message: card?.shadowRoot?.querySelector('.message') !== null,
        canvas: card?.shadowRoot?.querySelector('canvas') !== null,
      };
    });
    expect(look).toEqual({ role: 'alert', fontSize: '16px', message: false, canvas: false });
    await mkdir(ARTIFACTS_DIR, { recursive: true });
    await page
      .locator('#two-homes')
      .screenshot({ path: join(ARTIFACTS_DIR, 'card-choose-home.png') });

    // The editor's choice, as Home Assistant hands it to the card: the home loads.
    await page.evaluate(() => {
      (document.getElementById('two-homes') as RoomCanvasCard | null)?.setConfig({
        type: 'custom:roomcanvas-card',
        entry: 'example',
      });
    });
    await page.waitForFunction(
      () => (document.getElementById('two-homes') as RoomCanvasCard | null)?.sceneForTesting,
      undefined,
      { timeout: 30_000 },
    );
    expect(await notice.count()).toBe(0);
  });

  it('raised no errors in the page', () => {
    expect(pageErrors).toEqual([]);
  });
});
