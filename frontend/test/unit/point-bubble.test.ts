import { describe, expect, it } from 'vitest';

import type { ScreenBox } from '../../src/screen-geometry.js';
import {
  BUBBLE_HEIGHT_PX,
  BUBBLE_WIDTH_PX,
  bubbleBox,
  placeBubble,
} from '../../src/point-value.js';

const STAGE = { width: 360, height: 320 };
const overlap = (a: ScreenBox, b: ScreenBox): boolean =>
  a.left < b.right && b.left < a.right && a.top < b.bottom && b.top < a.bottom;

describe('value bubble placement', () => {
  const point = { x: 180, y: 160 };

  it('opens above the point when nothing is in the way', () => {
    const placement = placeBubble(point, STAGE, undefined, []);
    expect(placement).toEqual({ side: 'above', left: 180, top: 160, hidesChip: false });
    const { box } = bubbleBox(point, 'above', STAGE);
    expect(box.bottom).toBeLessThan(point.y);
    expect(box.right - box.left).toBe(BUBBLE_WIDTH_PX);
    expect(box.bottom - box.top).toBe(BUBBLE_HEIGHT_PX);
  });

  it('opens on another side when above would cover its room’s chip', () => {
    const chipAbove: ScreenBox = { left: 150, top: 110, right: 210, bottom: 140 };
    const below = placeBubble(point, STAGE, chipAbove, []);
    expect(below.side).toBe('below');
    expect(overlap(bubbleBox(point, below.side, STAGE).box, chipAbove)).toBe(false);
    // Near the bottom edge, with its room's chip above the point: to the right of it.
    const low = { x: 180, y: 300 };
    const chip: ScreenBox = { left: 150, top: 240, right: 190, bottom: 270 };
    const right = placeBubble(low, STAGE, chip, []);
    expect(right.side).toBe('right');
    expect(right.hidesChip).toBe(false);
    const box = bubbleBox(low, right.side, STAGE).box;
    expect(overlap(box, chip)).toBe(false);
    expect(box.bottom).toBeLessThanOrEqual(STAGE.height);
  });

  it('prefers a side that covers fewer other chips', () => {
    const others: ScreenBox[] = [{ left: 150, top: 100, right: 210, bottom: 130 }];
    expect(placeBubble(point, STAGE, undefined, others).side).toBe('below');
  });

  it('keeps inside the stage near its edges', () => {
    const top = placeBubble({ x: 10, y: 20 }, STAGE, undefined, []);
    expect(top.side).not.toBe('above');
    const { box } = bubbleBox({ x: 10, y: 20 }, top.side, STAGE);
    expect(box.left).toBeGreaterThanOrEqual(0);
    expect(box.top).toBeGreaterThanOrEqual(0);
    expect(box.right).toBeLessThanOrEqual(STAGE.width);
  });

  it('hides its room’s chip when every side would cover it', () => {
    // A chip round the point on every side (a room whose chip sits right there).
    const around: ScreenBox = { left: 0, top: 0, right: STAGE.width, bottom: STAGE.height };
    expect(placeBubble(point, STAGE, around, []).hidesChip).toBe(true);
  });
});
