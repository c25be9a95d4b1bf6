/**
 * Fetching a home's history with `roomcanvas/series`, and a cache of the answers keyed by what
 * was asked (entry, quantity, range, interval, aggregate, threshold), so scrubbing back and
 * forth and replaying a range never asks twice.
 */
import { localizer, type LanguageSource } from '../localize/localize.js';
import type { HomeAssistant } from '../types.js';
import type { Aggregate, Resolution, SeriesAnswer, TimeRange } from './timeline.js';

/** The threshold view's question: the share of each room above (or below) a value. */
export interface ThresholdQuery {
  value: number;
  below: boolean;
}

export interface SeriesQuery {
  entry: string;
  quantity: string;
  range: TimeRange;
  resolution: Resolution;
  aggregate: Aggregate;
  threshold?: ThresholdQuery;
}

/** The websocket message of a query (times as ISO 8601 in UTC). */
export function seriesMessage(query: SeriesQuery): { type: string } & Record<string, unknown> {
  const message: { type: string } & Record<string, unknown> = {
    type: 'roomcanvas/series',
    entry_id: query.entry,
    start: new Date(query.range.start * 1000).toISOString(),
    end: new Date(query.range.end * 1000).toISOString(),
    resolution: query.resolution,
    aggregate: query.aggregate,
    quantities: [query.quantity],
  };
  if (query.threshold !== undefined) {
    message.threshold = {
      value: query.threshold.value,
      quantity: query.quantity,
      direction: query.threshold.below ? 'below' : 'above',
    };
  }
  return message;
}

export function queryKey(query: SeriesQuery): string {
  return JSON.stringify([
    query.entry,
    query.quantity,
    query.range.start,
    query.range.end,
    query.resolution,
    query.aggregate,
    query.threshold?.value ?? null,
    query.threshold?.below ?? null,
  ]);
}

/** A history error as a sentence for the time bar, in the language of `language`. */
export function describeSeriesError(error: unknown, language?: LanguageSource): string {
  const code = (error as { code?: unknown } | null)?.code;
  const message = (error as { message?: unknown } | null)?.message;
  const t = localizer(language);
  switch (code) {
    case 'too_many_points':
      return t('card.time.error.too_many_points');
    case 'recorder_not_loaded':
      return t('card.time.error.no_recorder');
    case 'unknown_command':
      return t('card.time.error.no_history');
    case 'invalid_request':
      return t('card.time.error.refused', {
        message: typeof message === 'string' ? message : t('card.time.error.refused_invalid'),
      });
    case 'not_found':
    case 'no_entry':
      return t('card.time.error.not_found');
    default:
      break;
  }
  if (typeof message === 'string' && message !== '')
    return t('card.time.error.failed_because', { message });
  if (error instanceof Error)
    return t('card.time.error.failed_because', { message: error.message });
  return t('card.time.error.failed');
}

/** A small least-recently-used cache of series answers (their promises, so requests are shared). */
export class SeriesCache {
  private readonly entries = new Map<string, Promise<SeriesAnswer>>();

  constructor(private readonly capacity = 48) {}

  get size(): number {
    return this.entries.size;
  }

  has(query: SeriesQuery): boolean {
    return this.entries.has(queryKey(query));
  }

  /** The answer of a query: from the cache, or asked once. A failed request is not kept. */
  fetch(hass: Pick<HomeAssistant, 'callWS'>, query: SeriesQuery): Promise<SeriesAnswer> {
    const key = queryKey(query);
    const cached = this.entries.get(key);
    if (cached !== undefined) {
      // Most recently used last.
      this.entries.delete(key);
      this.entries.set(key, cached);
      return cached;
    }
    const request = hass.callWS<SeriesAnswer>(seriesMessage(query));
    this.entries.set(key, request);
    request.catch(() => {
      if (this.entries.get(key) === request) this.entries.delete(key);
    });
    while (this.entries.size > this.capacity) {
      const oldest = this.entries.keys().next().value;
      if (oldest === undefined) break;
      this.entries.delete(oldest);
    }
    return request;
  }

  clear(): void {
    this.entries.clear();
  }
}
