import { describe, expect, it, vi } from 'vitest';

import {
  SeriesCache,
  describeSeriesError,
  queryKey,
  seriesMessage,
  type SeriesQuery,
} from '../../src/time/series-client.js';
import type { SeriesAnswer } from '../../src/time/timeline.js';

const QUERY: SeriesQuery = {
  entry: 'abc',
  quantity: 'temperature',
  range: { start: 1_765_000_000, end: 1_765_086_400 },
  resolution: 'hour',
  aggregate: 'mean',
};
const ANSWER: SeriesAnswer = { series: {}, entities: { sensors: {}, rooms: {}, outdoor: {} } };

describe('seriesMessage', () => {
  it('asks roomcanvas/series in UTC for one quantity', () => {
    expect(seriesMessage(QUERY)).toEqual({
      type: 'roomcanvas/series',
      entry_id: 'abc',
      start: '2025-12-06T05:46:40.000Z',
      end: '2025-12-07T05:46:40.000Z',
      resolution: 'hour',
      aggregate: 'mean',
      quantities: ['temperature'],
    });
    expect(seriesMessage({ ...QUERY, threshold: { value: 24, below: true } }).threshold).toEqual({
      value: 24,
      quantity: 'temperature',
      direction: 'below',
    });
  });
});

describe('SeriesCache', () => {
  it('asks once per range, interval, aggregate, quantity and threshold', async () => {
    const callWS = vi.fn(() => Promise.resolve(ANSWER));
    const cache = new SeriesCache();
    const hass = { callWS } as unknown as Parameters<SeriesCache['fetch']>[0];
    await cache.fetch(hass, QUERY);
    await cache.fetch(hass, { ...QUERY });
    expect(callWS).toHaveBeenCalledTimes(1);
    for (const other of [
      { ...QUERY, aggregate: 'max' as const },
      { ...QUERY, resolution: 'day' as const },
      { ...QUERY, quantity: 'humidity' },
      { ...QUERY, range: { start: QUERY.range.start, end: QUERY.range.end + 3600 } },
      { ...QUERY, threshold: { value: 24, below: false } },
      { ...QUERY, threshold: { value: 24, below: true } },
    ]) {
      expect(queryKey(other)).not.toBe(queryKey(QUERY));
      await cache.fetch(hass, other);
    }
    expect(callWS).toHaveBeenCalledTimes(7);
    expect(cache.size).toBe(7);
  });

  it('shares a request in flight and forgets a failed one', async () => {
    let fail = true;
    const callWS = vi.fn(() =>
      fail ? Promise.reject(new Error('offline')) : Promise.resolve(ANSWER),
    );
    const hass = { callWS } as unknown as Parameters<SeriesCache['fetch']>[0];
    const cache = new SeriesCache();
    const first = cache.fetch(hass, QUERY);
    const second = cache.fetch(hass, QUERY);
    expect(second).toBe(first);
    await expect(first).rejects.toThrow('offline');
    expect(cache.has(QUERY)).toBe(false);
    fail = false;
    await expect(cache.fetch(hass, QUERY)).resolves.toBe(ANSWER);
    expect(callWS).toHaveBeenCalledTimes(2);
  });

  it('keeps the most recently used answers up to its capacity', async () => {
    const callWS = vi.fn(() => Promise.resolve(ANSWER));
    const hass = { callWS } as unknown as Parameters<SeriesCache['fetch']>[0];
    const cache = new SeriesCache(2);
    const at = (start: number): SeriesQuery => ({ ...QUERY, range: { start, end: start + 1 } });
    await cache.fetch(hass, at(1));
    await cache.fetch(hass, at(2));
    await cache.fetch(hass, at(1)); // used again: now the newest
    await cache.fetch(hass, at(3)); // evicts 2
    expect(cache.has(at(1))).toBe(true);
    expect(cache.has(at(2))).toBe(false);
    expect(cache.has(at(3))).toBe(true);
  });
});

describe('describeSeriesError', () => {
  it.each([
    [{ code: 'too_many_points', message: 'x' }, 'too many points at this interval'],
    [{ code: 'recorder_not_loaded', message: 'x' }, "Home Assistant's recorder"],
    [{ code: 'unknown_command', message: 'x' }, 'update it'],
    [{ code: 'invalid_request', message: 'start: bad' }, 'refused (start: bad)'],
    [{ code: 'not_found', message: 'x' }, 'home was not found'],
    [{ code: 'other', message: 'Boom' }, 'could not be loaded (Boom)'],
    [new Error('down'), 'could not be loaded (down)'],
    [null, 'The history could not be loaded.'],
  ])('turns %o into a sentence', (error, phrase) => {
    expect(describeSeriesError(error)).toContain(phrase);
  });
});
