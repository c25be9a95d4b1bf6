/**
 * The time model the card starts with: live, until History is first opened. The history model
 * (time-controller.ts) comes in the time bar's lazy chunk with the bar's history part; this
 * stand-in answers what the card and the bar read of it in live mode, and asks the card to load
 * that chunk when History is chosen.
 */
import type { TimeController, TimeMode } from './time-controller.js';

/** What the card and the bar read of the time model in either mode. */
export type ShownTime = Pick<
  TimeController,
  | 'mode'
  | 'threshold'
  | 'shares'
  | 'roles'
  | 'series'
  | 'steps'
  | 'range'
  | 'values'
  | 'shownTimeMs'
  | 'setMode'
>;

export class LiveTime implements ShownTime {
  readonly mode: TimeMode = 'live';
  readonly threshold = { enabled: false, value: 0, below: false };
  readonly shares = undefined;
  readonly roles = undefined;
  readonly series = {};
  readonly steps = [];
  readonly range = { start: 0, end: 1 };

  constructor(
    /** Loads the history model and opens History with it. */
    private readonly openHistory: () => void,
    private readonly now: () => number = Date.now,
  ) {}

  values(): undefined {
    return undefined;
  }

  shownTimeMs(): number {
    return this.now();
  }

  setMode(mode: TimeMode): void {
    if (mode === 'history') this.openHistory();
  }
}
