/**
 * The card's first coloured frame as a User Timing mark, `roomcanvas-first-coloured-frame`:
 * the first frame drawn with at least one room or surface in a colour of the scale (never in
 * plain mode). It shows in the browser's performance tools and is what the dashboard
 * benchmark (`benchmarks/felt_speed.py`) reads: its `startTime` counts from the page's
 * navigation. Marked once per page, by the first card that gets there.
 */
import type { SceneValues } from '../scene/scene-types.js';

export const FIRST_COLOURED_FRAME = 'roomcanvas-first-coloured-frame';

/** Whether a frame drawn with these values shows the scale's colours somewhere. */
export function coloured(values: SceneValues | undefined): boolean {
  if (values === undefined) return false;
  if (Object.values(values.rooms).some((room) => room.colour !== null)) return true;
  return Object.values(values.surfaces?.sources ?? {}).some((value) => value !== null);
}

/** Marks the page's first coloured frame, once; returns whether this frame was it. */
export function markFirstColouredFrame(values: SceneValues | undefined): boolean {
  if (marked || !coloured(values)) return false;
  marked = true;
  if (typeof performance === 'undefined' || typeof performance.mark !== 'function') return false;
  if (performance.getEntriesByName(FIRST_COLOURED_FRAME, 'mark').length > 0) return false;
  performance.mark(FIRST_COLOURED_FRAME);
  return true;
}

let marked = false;
