/**
 * The time bar's model: live or history, the range, interval and aggregate, the shown time,
 * playback, the threshold view, and the history fetched for them. The card owns one; the bar
 * reads it and calls its methods; the card asks it for the values at the shown time.
 *
 * Playback runs on `requestAnimationFrame` only while playing and while the host may draw (on
 * screen, page visible); otherwise nothing runs. A Lit controller: playback pauses when the
 * element it is added to leaves the page.
 */
import type { ReactiveController } from 'lit';

import { defaultBarThreshold } from '../colour-scale.js';
import { localize } from '../localize/localize.js';
import type { HomeAssistant } from '../types.js';
import { SeriesCache, describeSeriesError, type SeriesQuery } from './series-client.js';
import {
  STEP_SECONDS,
  chunkIndexAt,
  chunksOf,
  defaultResolution,
  historyValuesAt,
  mergeSeries,
  presetRange,
  stepsOf,
  type Aggregate,
  type HistoryValues,
  type RangePreset,
  type Resolution,
  type SeriesAnswer,
  type SeriesPoints,
  type SeriesRoles,
  type TimeRange,
} from './timeline.js';
import type { ResolvedTimeConfig } from './time-config.js';

export type TimeMode = 'live' | 'history';

export interface TimeHost {
  /** The shown time or the history changed: the scene's values are due again. */
  timeChanged(): void;
  /** The bar's state changed (loading, errors, controls). */
  stateChanged(): void;
  /** Whether frames may be drawn now (the card is on screen and the page visible). */
  canAnimate(): boolean;
}

export interface ThresholdState {
  enabled: boolean;
  value: number;
  below: boolean;
}

/** Prefetch the next chunk once playback is this far into the current one. */
const PREFETCH_AT = 0.5;

/** What the controller needs of `hass`: `callWS`, and the language of its error messages. */
export type TimeHass = Pick<HomeAssistant, 'callWS'> &
  Partial<Pick<HomeAssistant, 'language' | 'locale'>>;

export class TimeController implements ReactiveController {
  mode: TimeMode = 'live';
  preset: RangePreset | 'custom' = '24h';
  range: TimeRange = { start: 0, end: 1 };
  resolution: Resolution = 'hour';
  /** The interval follows the range until the user picks one. */
  autoResolution = true;
  aggregate: Aggregate = 'mean';
  /** The shown time in history mode (epoch seconds). */
  time = 0;
  playing = false;
  /** Steps (aggregation intervals) per second of playback. */
  speed = 2;
  loop = true;
  threshold: ThresholdState = { enabled: false, value: 24, below: false };
  /** Whether the threshold's value came from the config or the user (not from the default). */
  private thresholdSet = false;
  error: string | null = null;

  /** Buckets of every entity fetched so far for the current range. */
  series: Record<string, SeriesPoints | undefined> = {};
  roles: SeriesRoles | undefined;
  /** Bucket starts of all series: the steps of the range. */
  steps: number[] = [];
  /** Threshold view: per room, the share above (or below) the threshold over the range. */
  shares: Readonly<Record<string, number | null | undefined>> | undefined;

  private hass: TimeHass | undefined;
  private entry: string | undefined;
  private quantity = 'temperature';
  private readonly cache = new SeriesCache();
  private chunks: TimeRange[] = [];
  private readonly loaded = new Map<number, SeriesAnswer>();
  private readonly pending = new Set<number>();
  /** Bumped whenever the question changes, so answers to an older one are dropped. */
  private generation = 0;
  private frame: number | undefined;
  private lastFrameMs: number | undefined;
  private readonly now: () => number;
  private configThreshold: string | undefined;

  constructor(
    private readonly host: TimeHost,
    now: () => number = Date.now,
  ) {
    this.now = now;
  }

  hostConnected(): void {
    // Playback resumes with `wake()` once the host may draw again.
  }

  hostDisconnected(): void {
    this.pause();
  }

  get loading(): boolean {
    return this.pending.size > 0;
  }

  /** Whether a chunk request is in flight or cached (for the tests). */
  get requestsCached(): number {
    return this.cache.size;
  }

  /** Takes the config's time options (on every `setConfig`). */
  configure(config: ResolvedTimeConfig): void {
    this.speed = config.speed;
    if (this.mode === 'live') this.preset = config.history_range;
    // The config's threshold applies when it changes (the bar may change it in between).
    const key = `${config.threshold ?? ''}|${config.threshold_direction}`;
    if (key !== this.configThreshold) {
      this.configThreshold = key;
      this.thresholdSet = config.threshold !== undefined;
      this.threshold = {
        enabled: config.threshold !== undefined,
        value: config.threshold ?? this.threshold.value,
        below: config.threshold_direction === 'below',
      };
      if (this.mode === 'history') this.reload();
    }
    if (!config.time_bar && this.mode === 'history') this.setMode('live');
  }

  /**
   * Takes `hass` (for `callWS` and the language), the home's entry id, the shown quantity and
   * the unit it is shown in: without a configured threshold, the bar's starts at a value of that
   * quantity in that unit (`defaultBarThreshold`) until the user moves it.
   */
  setContext(hass: TimeHass, entry: string, quantity: string, unit?: string): void {
    this.hass = hass;
    const changed = entry !== this.entry || quantity !== this.quantity;
    this.entry = entry;
    this.quantity = quantity;
    let thresholdChanged = false;
    if (unit !== undefined && !this.thresholdSet) {
      const value = defaultBarThreshold(quantity, unit);
      thresholdChanged = value !== this.threshold.value;
      this.threshold = { ...this.threshold, value };
    }
    if ((changed || (thresholdChanged && this.threshold.enabled)) && this.mode === 'history') {
      this.reload();
    }
  }

  /** The values at the shown time (history mode with data), else undefined. */
  values(): HistoryValues | undefined {
    if (this.mode !== 'history' || this.roles === undefined) return undefined;
    return historyValuesAt(this.series, this.roles, this.quantity, this.time);
  }

  /** The moment the scene shows (ms): now in live mode, the shown time in history mode. */
  shownTimeMs(): number {
    return this.mode === 'history' ? this.time * 1000 : this.now();
  }

  setMode(mode: TimeMode): void {
    if (mode === this.mode) return;
    this.pause();
    this.mode = mode;
    if (mode === 'history') {
      if (this.preset !== 'custom') this.range = presetRange(this.preset, this.now() / 1000);
      this.time = this.latestTime();
      this.reload();
    } else {
      this.generation += 1;
      this.pending.clear();
      this.error = null;
    }
    this.host.timeChanged();
    this.host.stateChanged();
  }

  setPreset(preset: RangePreset | 'custom'): void {
    this.preset = preset;
    if (preset !== 'custom') {
      this.setRange(presetRange(preset, this.now() / 1000));
    } else {
      this.host.stateChanged();
    }
  }

  /** A new range (custom or preset): the shown time moves into it, the history is fetched. */
  setRange(range: TimeRange): void {
    if (!(range.end > range.start)) {
      this.error = localize(this.hass, 'card.time.error.range_order');
      this.host.stateChanged();
      return;
    }
    this.range = { ...range };
    this.time = Math.min(Math.max(this.time, range.start), this.latestTime());
    this.reload();
    this.host.timeChanged();
    this.host.stateChanged();
  }

  setResolution(resolution: Resolution | 'auto'): void {
    this.autoResolution = resolution === 'auto';
    if (resolution !== 'auto') this.resolution = resolution;
    this.reload();
    this.host.timeChanged();
    this.host.stateChanged();
  }

  setAggregate(aggregate: Aggregate): void {
    this.aggregate = aggregate;
    this.reload();
    this.host.timeChanged();
    this.host.stateChanged();
  }

  setThreshold(threshold: Partial<ThresholdState>): void {
    if (threshold.value !== undefined) this.thresholdSet = true;
    this.threshold = { ...this.threshold, ...threshold };
    this.reload();
    this.host.timeChanged();
    this.host.stateChanged();
  }

  setSpeed(speed: number): void {
    this.speed = speed;
    this.host.stateChanged();
  }

  setLoop(loop: boolean): void {
    this.loop = loop;
    this.host.stateChanged();
  }

  /** Moves the shown time (the slider). */
  setTime(t: number): void {
    this.time = Math.min(Math.max(t, this.range.start), this.range.end);
    this.ensureData();
    this.host.timeChanged();
    this.host.stateChanged();
  }

  play(): void {
    if (this.mode !== 'history' || this.playing) return;
    if (this.time >= this.latestTime() - 1) this.time = this.range.start;
    this.playing = true;
    this.lastFrameMs = undefined;
    this.wake();
    this.host.stateChanged();
  }

  pause(): void {
    if (!this.playing) return;
    this.playing = false;
    if (this.frame !== undefined) cancelAnimationFrame(this.frame);
    this.frame = undefined;
    this.host.stateChanged();
  }

  /** Resumes a paused animation loop when the host may draw again. */
  wake(): void {
    if (!this.playing || this.frame !== undefined || !this.host.canAnimate()) return;
    this.lastFrameMs = undefined;
    this.frame = requestAnimationFrame(this.tick);
  }

  /** Stops everything (the card left the page). */
  dispose(): void {
    this.pause();
    this.generation += 1;
    this.pending.clear();
  }

  private readonly tick = (nowMs: number): void => {
    this.frame = undefined;
    if (!this.playing) return;
    const dt =
      this.lastFrameMs === undefined ? 0 : Math.min(0.25, (nowMs - this.lastFrameMs) / 1000);
    this.lastFrameMs = nowMs;
    let t = this.time + dt * this.speed * STEP_SECONDS[this.resolution];
    const last = this.latestTime();
    if (t >= last) {
      if (this.loop) t = this.range.start;
      else {
        t = last;
        this.time = t;
        this.pause();
        this.host.timeChanged();
        return;
      }
    }
    this.time = t;
    this.ensureData();
    this.host.timeChanged();
    this.host.stateChanged();
    // Off screen or hidden: the loop stops until `wake()`.
    if (this.host.canAnimate()) this.frame = requestAnimationFrame(this.tick);
  };

  /** The latest time with history: the range's end, or now when the range reaches the future. */
  private latestTime(): number {
    return Math.min(this.range.end, this.now() / 1000 - 60);
  }

  private reload(): void {
    this.generation += 1;
    this.loaded.clear();
    this.pending.clear();
    this.series = {};
    this.roles = undefined;
    this.steps = [];
    this.shares = undefined;
    this.error = null;
    if (this.autoResolution) this.resolution = defaultResolution(this.range);
    // The threshold view needs the whole range at once (and its shares come with it).
    this.chunks = this.threshold.enabled
      ? [{ ...this.range }]
      : chunksOf(this.range, this.resolution);
    this.ensureData();
  }

  /** Fetches the chunk at the shown time, and the next one ahead while playing. */
  private ensureData(): void {
    if (this.mode !== 'history' || this.chunks.length === 0) return;
    const index = chunkIndexAt(this.chunks, this.time);
    const wanted = [index];
    const chunk = this.chunks[index];
    if (this.playing && chunk !== undefined) {
      const fraction = (this.time - chunk.start) / (chunk.end - chunk.start);
      if (fraction >= PREFETCH_AT) {
        const next = index + 1 < this.chunks.length ? index + 1 : this.loop ? 0 : -1;
        if (next >= 0) wanted.push(next);
      }
    }
    for (const i of wanted) this.fetchChunk(i);
  }

  private query(range: TimeRange): SeriesQuery | undefined {
    if (this.entry === undefined) return undefined;
    return {
      entry: this.entry,
      quantity: this.quantity,
      range,
      resolution: this.resolution,
      aggregate: this.aggregate,
      ...(this.threshold.enabled
        ? { threshold: { value: this.threshold.value, below: this.threshold.below } }
        : {}),
    };
  }

  private fetchChunk(index: number): void {
    const hass = this.hass;
    const range = this.chunks[index];
    if (hass === undefined || range === undefined) return;
    if (this.loaded.has(index) || this.pending.has(index)) return;
    const query = this.query(range);
    if (query === undefined) return;
    const generation = this.generation;
    this.pending.add(index);
    this.cache.fetch(hass, query).then(
      (answer) => {
        if (generation !== this.generation) return;
        this.pending.delete(index);
        this.loaded.set(index, answer);
        this.series = mergeSeries([...this.loaded.values()]);
        this.roles = answer.entities;
        this.steps = stepsOf(this.series);
        if (answer.shares !== undefined) this.shares = answer.shares;
        this.host.timeChanged();
        this.host.stateChanged();
      },
      (error: unknown) => {
        if (generation !== this.generation) return;
        this.pending.delete(index);
        this.error = describeSeriesError(error, this.hass);
        this.host.stateChanged();
      },
    );
    this.host.stateChanged();
  }
}
