import { describe, expect, it } from 'vitest';

import {
  canvasToNdc,
  depthRange,
  ndcToCanvas,
  pointInPolygon,
  polygonArea,
  roomOfSlot,
} from '../../src/scene/geometry.js';

/** An L-shaped room: a 4 × 4 square without its top right 2 × 2 quarter. */
const L_SHAPE = [
  [0, 0],
  [4, 0],
  [4, 2],
  [2, 2],
  [2, 4],
  [0, 4],
] as const;

describe('pointInPolygon', () => {
  it('tells points inside a concave outline from points outside it', () => {
    expect(pointInPolygon(1, 1, L_SHAPE)).toBe(true);
    expect(pointInPolygon(3, 1, L_SHAPE)).toBe(true);
    expect(pointInPolygon(1, 3, L_SHAPE)).toBe(true);
    expect(pointInPolygon(3, 3, L_SHAPE)).toBe(false);
    expect(pointInPolygon(-0.1, 1, L_SHAPE)).toBe(false);
    expect(pointInPolygon(1, 4.1, L_SHAPE)).toBe(false);
  });

  it('does not depend on the outline’s direction', () => {
    const reversed = [...L_SHAPE].reverse();
    for (const [x, y] of [
      [1, 1],
      [3, 3],
      [3.5, 1.5],
    ] as const) {
      expect(pointInPolygon(x, y, reversed)).toBe(pointInPolygon(x, y, L_SHAPE));
    }
  });

  it('finds nothing inside fewer than three points', () => {
    expect(pointInPolygon(0, 0, [])).toBe(false);
    expect(
      pointInPolygon(0.5, 0, [
        [0, 0],
        [1, 0],
      ]),
    ).toBe(false);
  });
});

describe('polygonArea', () => {
  it('is the area whichever way round the outline runs', () => {
    expect(polygonArea(L_SHAPE)).toBeCloseTo(12);
    expect(polygonArea([...L_SHAPE].reverse())).toBeCloseTo(12);
    expect(polygonArea([])).toBe(0);
  });
});

describe('canvas and device coordinates', () => {
  it('maps the canvas corners and centre to the device square, y up', () => {
    expect(canvasToNdc(0, 0, 400, 200)).toEqual({ x: -1, y: 1 });
    expect(canvasToNdc(400, 200, 400, 200)).toEqual({ x: 1, y: -1 });
    expect(canvasToNdc(200, 100, 400, 200)).toEqual({ x: 0, y: 0 });
  });

  it('maps back to the same canvas point', () => {
    for (const [x, y] of [
      [0, 0],
      [123.5, 77.25],
      [400, 200],
    ] as const) {
      const ndc = canvasToNdc(x, y, 400, 200);
      const back = ndcToCanvas(ndc.x, ndc.y, 400, 200);
      expect(back.x).toBeCloseTo(x);
      expect(back.y).toBeCloseTo(y);
    }
  });
});

describe('roomOfSlot', () => {
  const slots = new Map([
    ['living', 0],
    ['bedroom', 1],
  ]);

  it('finds the room of a slot, null for none', () => {
    expect(roomOfSlot(slots, 1)).toBe('bedroom');
    expect(roomOfSlot(slots, 0)).toBe('living');
    expect(roomOfSlot(slots, -1)).toBeNull();
    expect(roomOfSlot(slots, 7)).toBeNull();
  });
});

describe('depthRange', () => {
  it('keeps the whole home and the far ground between the planes', () => {
    const { near, far } = depthRange(30, 5);
    expect(near).toBe(10);
    expect(far).toBe(70);
  });

  it('never lets the near plane reach the camera', () => {
    expect(depthRange(3, 5).near).toBe(0.05);
  });
});
