import { beforeEach, describe, expect, it, vi } from 'vitest';

import type { SceneValues } from '../../src/scene/scene-types.js';

type FirstFrame = typeof import('../../src/scene/first-frame.js');

/** A fresh copy of the module: its "marked once" state starts anew. */
async function load(): Promise<FirstFrame> {
  vi.resetModules();
  return import('../../src/scene/first-frame.js');
}

const room = (colour: [number, number, number] | null) => ({ colour, name: 'Living', value: '' });
const grey: SceneValues = { rooms: { living: room(null) }, sensors: {} };
const colouredRooms: SceneValues = { rooms: { living: room([0.9, 0.2, 0.1]) }, sensors: {} };

describe('the first coloured frame', () => {
  beforeEach(() => {
    performance.clearMarks();
  });

  it('is a frame with a room or a surface in a colour of the scale', async () => {
    const { coloured } = await load();
    expect(coloured(undefined)).toBe(false);
    expect(coloured(grey)).toBe(false);
    expect(coloured(colouredRooms)).toBe(true);
    const surfaces = (value: number | null): SceneValues =>
      ({ ...grey, surfaces: { sources: { s1: value } } }) as unknown as SceneValues;
    expect(coloured(surfaces(null))).toBe(false);
    expect(coloured(surfaces(21.5))).toBe(true);
  });

  it('is marked once per page', async () => {
    const { markFirstColouredFrame, FIRST_COLOURED_FRAME } = await load();
    expect(performance.getEntriesByName(FIRST_COLOURED_FRAME)).toHaveLength(0);
    expect(markFirstColouredFrame()).toBe(true);
    const marks = performance.getEntriesByName(FIRST_COLOURED_FRAME, 'mark');
    expect(marks).toHaveLength(1);
    expect(markFirstColouredFrame()).toBe(false);
    expect(performance.getEntriesByName(FIRST_COLOURED_FRAME, 'mark')).toHaveLength(1);
  });

  it('leaves a mark another card made first', async () => {
    const { markFirstColouredFrame, FIRST_COLOURED_FRAME } = await load();
    performance.mark(FIRST_COLOURED_FRAME);
    expect(markFirstColouredFrame()).toBe(false);
    expect(performance.getEntriesByName(FIRST_COLOURED_FRAME, 'mark')).toHaveLength(1);
  });
});
