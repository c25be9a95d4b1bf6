/**
 * The card's first coloured frame as a User Timing mark, `roomcanvas-first-coloured-frame`:
 * the first frame a scene draws after it got a room or a surface in a colour of the scale
 * (never in plain mode). It shows in the browser's performance tools and is what the dashboard
 * benchmark (`benchmarks/felt_speed.py`) reads: its `startTime` counts from the page's
 * navigation. Marked once per page, by the first card that gets there. The steps before it are
 * marked by the scene's loader (`card/scene-loader.ts`).
 */
import type { SceneValues } from './scene-types.js';

export const FIRST_COLOURED_FRAME = 'roomcanvas-first-coloured-frame';

/** Whether values handed to the scene colour something with the scale. */
export function coloured(values: SceneValues | undefined): boolean {
  if (values === undefined) return false;
  if (Object.values(values.rooms).some((room) => room.colour !== null)) return true;
  return Object.values(values.surfaces?.sources ?? {}).some((value) => value !== null);
}

let marked = false;

/** Marks the page's first coloured frame, once; returns whether this call did. */
export function markFirstColouredFrame(): boolean {
  if (marked) return false;
  marked = true;
  if (typeof performance === 'undefined' || typeof performance.mark !== 'function') return false;
  if (performance.getEntriesByName(FIRST_COLOURED_FRAME, 'mark').length > 0) return false;
  performance.mark(FIRST_COLOURED_FRAME);
  return true;
}
