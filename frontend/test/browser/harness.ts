/**
 * What the browser tests share: a small static server for the built card and a test page, and a
 * headless Chromium driven through playwright-core (the system's Chromium; nothing is downloaded).
 */
import { readFile } from 'node:fs/promises';
import { createServer, type Server, type ServerResponse } from 'node:http';
import type { AddressInfo } from 'node:net';
import { extname, join, normalize, sep } from 'node:path';
import { fileURLToPath } from 'node:url';

import type { Browser, Page } from 'playwright-core';

import { launchChromium as launch } from '../../scripts/chromium.mjs';

export const REPO_ROOT = fileURLToPath(new URL('../../../', import.meta.url));
/** The committed build output the tests load (kept equal to a fresh build by check:build). */
export const BUILD_DIR = join(REPO_ROOT, 'custom_components', 'roomcanvas', 'frontend');
/** The example home's bundle, served to the card as the integration would. */
export const EXAMPLE_DIR = join(REPO_ROOT, 'custom_components', 'roomcanvas', 'example');
/** URL path of the example bundle's files (the integration serves them under its API). */
export const BUNDLE_PATH = '/api/roomcanvas/bundle/example/';
/** Screenshots go here (ignored by git). */
export const ARTIFACTS_DIR = join(REPO_ROOT, 'artifacts', 'browser');

/** URL path the card is served under, like the integration's static path in Home Assistant. */
export const STATIC_PATH = '/roomcanvas_static/';
export const ENTRY_PATH = `${STATIC_PATH}roomcanvas-card.js`;

/**
 * A fixed daytime moment for tests that compare colours: the sun (which follows the clock) then
 * stands where it stood when the expectations were written, whatever the time of the run.
 */
export const DAYTIME = new Date('2026-03-20T11:00:00Z');

/** Fixes the page's `Date` (timers keep running) at `at`; call before the first `goto`. */
export function pinClock(page: Page, at: Date): Promise<void> {
  return page.clock.setFixedTime(at);
}

/** Fixes the page's `Date` at `DAYTIME`; call before the first `goto`. */
export function pinDaytime(page: Page): Promise<void> {
  return pinClock(page, DAYTIME);
}

/**
 * "Now" of the time bar's tests (their page's `Date` stays there): a fixed moment, or the one in
 * the environment variable `ROOMCANVAS_TEST_NOW` (an ISO time such as `2026-12-21T23:30:00Z`).
 * Those tests choose what they look at from the history around it and the sun at the shown
 * times, so they hold at any moment; the variable shows it for, say, a winter night, a summer
 * noon or a minute before the hour:
 *
 *     ROOMCANVAS_TEST_NOW=2026-06-21T10:59:00Z npx vitest run --project browser time
 */
export const TIME_BAR_NOW = testNow(process.env.ROOMCANVAS_TEST_NOW, '2026-03-20T10:40:00Z');

function testNow(variable: string | undefined, fallback: string): Date {
  const text = variable === undefined || variable === '' ? fallback : variable;
  const at = new Date(text);
  if (Number.isNaN(at.getTime())) throw new Error(`ROOMCANVAS_TEST_NOW is not a time: ${text}`);
  return at;
}

export function launchChromium(): Promise<Browser> {
  // playwright-core gives every launch a fresh, temporary user data directory.
  return launch();
}

/** The page the tests mount cards on: a Home Assistant-like layout, a card column 600 px wide. */
const TEST_PAGE = `<!doctype html>
<html lang="en">
  <head>
    <meta charset="utf-8" />
    <title>RoomCanvas card test page</title>
    <style>
      body { margin: 0; padding: 16px; background: #fafafa; font-family: sans-serif; }
      #cards { width: 600px; }
      .slot { height: 360px; margin-bottom: 16px; }
      .spacer { height: 3000px; }
    </style>
  </head>
  <body>
    <div id="cards"></div>
  </body>
</html>
`;

const CONTENT_TYPES: Record<string, string> = {
  '.js': 'text/javascript; charset=utf-8',
  '.html': 'text/html; charset=utf-8',
  '.json': 'application/json',
  '.glb': 'model/gltf-binary',
  '.gltf': 'model/gltf+json',
};

/** Serves a file below `root`, or answers 404 for anything outside it or missing. */
function serveFile(root: string, relativePath: string, response: ServerResponse): void {
  const file = normalize(join(root, relativePath));
  if (!file.startsWith(root + sep)) {
    response.writeHead(404).end();
    return;
  }
  readFile(file).then(
    (body) => {
      response.writeHead(200, {
        'content-type': CONTENT_TYPES[extname(file)] ?? 'application/octet-stream',
        'content-length': String(body.length),
        'cache-control': 'no-store',
      });
      response.end(body);
    },
    () => {
      response.writeHead(404).end();
    },
  );
}

export interface TestServer {
  origin: string;
  close(): Promise<void>;
}

/** Serves the test page at `/` and the build output under `STATIC_PATH`, on a free local port. */
export async function startServer(): Promise<TestServer> {
  const server: Server = createServer((request, response) => {
    const path = new URL(request.url ?? '/', 'http://localhost').pathname;
    if (path === '/favicon.ico') {
      response.writeHead(204).end();
      return;
    }
    if (path === '/') {
      response.writeHead(200, { 'content-type': CONTENT_TYPES['.html'] });
      response.end(TEST_PAGE);
      return;
    }
    if (path.startsWith(STATIC_PATH)) {
      serveFile(BUILD_DIR, path.slice(STATIC_PATH.length), response);
      return;
    }
    if (path.startsWith(BUNDLE_PATH)) {
      serveFile(EXAMPLE_DIR, path.slice(BUNDLE_PATH.length), response);
      return;
    }
    if (path === '/damaged/model.glb') {
      // Starts like a binary glTF, then nonsense.
      response.writeHead(200, { 'content-type': 'model/gltf-binary' });
      response.end(Buffer.concat([Buffer.from('glTF'), Buffer.alloc(60, 7)]));
      return;
    }
    response.writeHead(404).end();
  });
  await new Promise<void>((resolve) => server.listen(0, '127.0.0.1', resolve));
  const { port } = server.address() as AddressInfo;
  return {
    origin: `http://127.0.0.1:${port}`,
    close: () =>
      new Promise<void>((resolve, reject) => {
        server.close((error) => {
          if (error) reject(error);
          else resolve();
        });
        server.closeAllConnections();
      }),
  };
}
