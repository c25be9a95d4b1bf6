import { describe, expect, it } from 'vitest';

import {
  MIN_MOVING_SCALE,
  MOVING_PIXELS,
  movingBudget,
  movingScale,
} from '../../src/scene/reduced-frame.js';

describe('the size of a moving frame', () => {
  it('keeps a canvas of up to the budget (and a little over) at full size', () => {
    expect(movingScale(400, 300)).toBe(1);
    expect(movingScale(500, 400)).toBe(1);
    // 0.85 of the width and height or more: drawn straight, the copy would cost more.
    expect(movingScale(520, 420)).toBe(1);
  });

  it('draws a larger canvas at the budget, in its own shape', () => {
    for (const [width, height] of [
      [744, 672],
      [1560, 960],
      [1216, 700],
    ] as const) {
      const scale = movingScale(width, height);
      expect(scale).toBeLessThan(1);
      expect(width * scale * (height * scale)).toBeCloseTo(MOVING_PIXELS, -2);
    }
  });

  it('never goes below its smallest share, nor fails on an empty canvas', () => {
    expect(movingScale(4000, 3000)).toBe(MIN_MOVING_SCALE);
    expect(movingScale(0, 0)).toBe(1);
  });

  it('halves the budget on a dense screen, never below half', () => {
    expect(movingBudget(1)).toBe(MOVING_PIXELS);
    expect(movingBudget(0.5)).toBe(MOVING_PIXELS);
    expect(movingBudget(1.5)).toBeCloseTo(MOVING_PIXELS / 1.5);
    expect(movingBudget(2)).toBe(MOVING_PIXELS / 2);
    expect(movingBudget(3)).toBe(MOVING_PIXELS / 2);
  });
});
