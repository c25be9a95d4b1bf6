/**
 * The time options' fixed values: playback speeds and the threshold view's sides. The options
 * themselves (defaults, ranges, validation) are rows of the card's option table (`config/`).
 */
export type { ResolvedTimeConfig } from '../config/card-config.js';

/** Playback speeds the bar offers, in steps (aggregation intervals) per second. */
export const SPEEDS = [0.5, 1, 2, 4, 8, 16] as const;
/** The speeds the configuration accepts. */
export const SPEED_RANGE = [0.1, 60] as const;
export const THRESHOLD_DIRECTIONS = ['above', 'below'] as const;
export type ThresholdDirection = (typeof THRESHOLD_DIRECTIONS)[number];
