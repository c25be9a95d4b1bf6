/**
 * Fetching a home: the `roomcanvas/home` websocket answer, then the model and structure files
 * with the user's authentication, reporting progress in bytes; and the list of homes
 * (`roomcanvas/homes`). Lives in the first chunk (no three.js); parsing happens in the scene's
 * lazy chunk.
 */
import {
  HomeChoiceError,
  checkHomeAnswer,
  checkHomesAnswer,
  describeWebSocketError,
  type HomeAnswer,
  type HomeChoice,
} from './home.js';
import type { HomeAssistant } from './types.js';

export interface FetchedHome {
  home: HomeAnswer;
  model: ArrayBuffer;
  structure: ArrayBuffer;
  /** The distance atlas images by file name (only when asked for). */
  distanceImages: Record<string, ArrayBuffer>;
}

/** Loaded bytes and expected total bytes of the files being fetched. */
export type ProgressListener = (loaded: number, total: number) => void;

/** Anything that sends a websocket command and answers: `hass`, or a part of it. */
export interface WebSocketCaller {
  callWS(message: { type: string } & Record<string, unknown>): Promise<unknown>;
}

/** Files already fetched, by URL (URLs carry a content hash, so they never change). */
const fileCache = new Map<string, ArrayBuffer>();
const CACHE_LIMIT = 4;

/** The homes the integration has loaded (entry id and title), in its order. */
export async function requestHomes(hass: WebSocketCaller): Promise<HomeChoice[]> {
  return checkHomesAnswer(await hass.callWS({ type: 'roomcanvas/homes' }));
}

/**
 * Asks the integration for the home; errors become sentences for the card's message line. With
 * several homes and no `entry` it throws a `HomeChoiceError` listing them (or, when the list
 * cannot be had, the sentence).
 */
export async function requestHome(
  hass: HomeAssistant,
  entry: string | undefined,
): Promise<HomeAnswer> {
  let answer: unknown;
  try {
    answer = await hass.callWS(
      entry === undefined
        ? { type: 'roomcanvas/home' }
        : { type: 'roomcanvas/home', entry_id: entry },
    );
  } catch (error) {
    const message = describeWebSocketError(error, entry, hass);
    const code = (error as { code?: unknown } | null)?.code;
    if (code === 'ambiguous_entry') {
      const homes = await requestHomes(hass).catch(() => []);
      if (homes.length > 1) throw new HomeChoiceError(homes, message);
    }
    throw new Error(message, { cause: error });
  }
  return checkHomeAnswer(answer);
}

async function fetchFile(
  hass: HomeAssistant,
  name: string,
  url: string,
  onBytes: (bytes: number) => void,
): Promise<ArrayBuffer> {
  const cached = fileCache.get(url);
  if (cached !== undefined) {
    onBytes(cached.byteLength);
    return cached;
  }
  let response: Response;
  try {
    response = await hass.fetchWithAuth(url);
  } catch (error) {
    throw new Error(
      `${name} could not be fetched (${error instanceof Error ? error.message : String(error)}).`,
      { cause: error },
    );
  }
  if (!response.ok) {
    throw new Error(`${name} could not be fetched (HTTP ${response.status}).`);
  }
  let buffer: ArrayBuffer;
  if (response.body === null) {
    buffer = await response.arrayBuffer();
    onBytes(buffer.byteLength);
  } else {
    const reader = response.body.getReader();
    const chunks: Uint8Array[] = [];
    let size = 0;
    for (;;) {
      const { done, value } = await reader.read();
      if (done) break;
      chunks.push(value);
      size += value.byteLength;
      onBytes(value.byteLength);
    }
    const bytes = new Uint8Array(size);
    let offset = 0;
    for (const chunk of chunks) {
      bytes.set(chunk, offset);
      offset += chunk.byteLength;
    }
    buffer = bytes.buffer;
  }
  if (fileCache.size >= CACHE_LIMIT) fileCache.clear();
  fileCache.set(url, buffer);
  return buffer;
}

/**
 * Fetches the files the scene needs (the model, the structure and, for surfaces mode, the
 * distance atlas images), reporting progress against the bundle's file sizes.
 */
export async function fetchHomeFiles(
  hass: HomeAssistant,
  home: HomeAnswer,
  onProgress: ProgressListener,
  distanceImages: readonly string[] = [],
): Promise<FetchedHome> {
  const names = ['model.glb', 'structure.gltf', ...distanceImages];
  const total = names.reduce((sum, name) => sum + (home.bundle.files[name]?.size ?? 0), 0);
  let loaded = 0;
  onProgress(0, total);
  const onBytes = (bytes: number): void => {
    loaded += bytes;
    onProgress(Math.min(loaded, total), total);
  };
  const buffers = await Promise.all(
    names.map((name) => {
      const url = home.files[name];
      if (url === undefined) throw new Error(`the home has no ${name}.`);
      return fetchFile(hass, name, url, onBytes);
    }),
  );
  const [model, structure, ...images] = buffers;
  if (model === undefined || structure === undefined) throw new Error('the home has no model.');
  const byName: Record<string, ArrayBuffer> = {};
  distanceImages.forEach((name, i) => {
    const buffer = images[i];
    if (buffer !== undefined) byName[name] = buffer;
  });
  return { home, model, structure, distanceImages: byName };
}
