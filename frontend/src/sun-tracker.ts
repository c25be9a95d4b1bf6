/**
 * Keeps the scene's sun where the sun stands at the shown time and the home's location: asked on
 * every change of the shown time, and once a minute in live mode; the scene is told (and a frame
 * and a new shadow map are due) only when the sun moved visibly.
 */
import { sunPosition, type SunPosition } from './sun.js';

/** Smaller moves than this (degrees) are not drawn: about a minute of the sun's way. */
export const SUN_STEP_DEG = 0.2;
const LIVE_INTERVAL_MS = 60_000;

export interface SunTarget {
  setSun(position: SunPosition): boolean;
}

export class SunTracker {
  private last: SunPosition | undefined;
  private interval: ReturnType<typeof setInterval> | undefined;

  /** Calls `onTick` once a minute until `stop()`. */
  start(onTick: () => void): void {
    this.stop();
    this.last = undefined;
    this.interval = setInterval(onTick, LIVE_INTERVAL_MS);
  }

  stop(): void {
    if (this.interval !== undefined) clearInterval(this.interval);
    this.interval = undefined;
    this.last = undefined;
  }

  /** Moves the scene's sun to its place at `timeMs`; returns whether a frame is due. */
  update(
    target: SunTarget,
    location: { latitude: number; longitude: number },
    timeMs: number,
  ): boolean {
    const next = sunPosition(timeMs / 1000, location.latitude, location.longitude);
    const last = this.last;
    if (last !== undefined) {
      const dAzimuth =
        (((next.azimuth - last.azimuth + 540) % 360) - 180) *
        Math.cos((next.elevation * Math.PI) / 180);
      if (Math.hypot(next.elevation - last.elevation, dAzimuth) < SUN_STEP_DEG) return false;
    }
    this.last = next;
    return target.setSun(next);
  }
}
