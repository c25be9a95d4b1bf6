/**
 * The card's time options: validation and defaults (pure, used by `validateConfig`).
 */
import { RANGE_PRESETS, type RangePreset, DEFAULT_RANGE } from './timeline.js';

/** Playback speeds the bar offers, in steps (aggregation intervals) per second. */
export const SPEEDS = [0.5, 1, 2, 4, 8, 16] as const;
export const DEFAULT_SPEED = 2;
export const SPEED_RANGE = [0.1, 60] as const;
export const THRESHOLD_DIRECTIONS = ['above', 'below'] as const;
export type ThresholdDirection = (typeof THRESHOLD_DIRECTIONS)[number];

/** The time options as written in the YAML. */
export interface TimeConfig {
  /** Show the time bar (live/history, slider, playback); default true. */
  time_bar?: boolean;
  /** The range history mode starts with. */
  history_range?: RangePreset;
  /** Playback speed in steps per second. */
  speed?: number;
  /**
   * The value of interest (user unit): the threshold view starts on at it in history mode (where
   * it was above or below it over the range), and the volume view's `threshold` transfer shows
   * the air above it.
   */
  threshold?: number;
  threshold_direction?: ThresholdDirection;
}

export interface ResolvedTimeConfig {
  time_bar: boolean;
  history_range: RangePreset;
  speed: number;
  threshold: number | undefined;
  threshold_direction: ThresholdDirection;
}

export const TIME_KEYS: readonly string[] = [
  'time_bar',
  'history_range',
  'speed',
  'threshold',
  'threshold_direction',
];

const quote = (values: readonly string[]): string => values.map((v) => `'${v}'`).join(', ');

/** Checks the time options of a config; throws a message naming the key and what it accepts. */
export function validateTimeConfig(config: Record<string, unknown>): ResolvedTimeConfig {
  const timeBar = config.time_bar;
  if (timeBar !== undefined && typeof timeBar !== 'boolean') {
    throw new Error(
      `RoomCanvas card: 'time_bar' must be true or false (got ${JSON.stringify(timeBar)}).`,
    );
  }
  const range = config.history_range;
  const preset = RANGE_PRESETS.find((p) => p === range);
  if (range !== undefined && preset === undefined) {
    throw new Error(
      `RoomCanvas card: 'history_range' must be one of ${quote(RANGE_PRESETS)} (got ${JSON.stringify(range)}).`,
    );
  }
  const speed = config.speed;
  if (
    speed !== undefined &&
    (typeof speed !== 'number' ||
      !Number.isFinite(speed) ||
      speed < SPEED_RANGE[0] ||
      speed > SPEED_RANGE[1])
  ) {
    throw new Error(
      `RoomCanvas card: 'speed' must be a number of steps per second between ${SPEED_RANGE[0]} and ${SPEED_RANGE[1]} (got ${JSON.stringify(speed)}).`,
    );
  }
  const threshold = config.threshold;
  if (threshold !== undefined && (typeof threshold !== 'number' || !Number.isFinite(threshold))) {
    throw new Error(
      `RoomCanvas card: 'threshold' must be a number (got ${JSON.stringify(threshold)}).`,
    );
  }
  const direction = config.threshold_direction;
  const matched = THRESHOLD_DIRECTIONS.find((d) => d === direction);
  if (direction !== undefined && matched === undefined) {
    throw new Error(
      `RoomCanvas card: 'threshold_direction' must be one of ${quote(THRESHOLD_DIRECTIONS)} (got ${JSON.stringify(direction)}).`,
    );
  }
  return {
    time_bar: timeBar ?? true,
    history_range: preset ?? DEFAULT_RANGE,
    speed: speed ?? DEFAULT_SPEED,
    threshold: threshold,
    threshold_direction: matched ?? 'above',
  };
}
