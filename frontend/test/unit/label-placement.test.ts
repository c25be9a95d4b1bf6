import { describe, expect, it } from 'vitest';

import type { Vec3 } from '../../src/home.js';
import {
  HYSTERESIS,
  chooseLabelPlaces,
  placeScore,
  placeSeen,
  rankLabelPlaces,
  evaluatePlace,
  turned,
  type LabelPlace,
} from '../../src/label-placement.js';

/** A camera at `eye` looking down -Z with a simple perspective (x/-z, y/-z), as NDC. */
function lookingDownZ(eye: Vec3, scale = 0.2): (p: Vec3) => Vec3 {
  return (p) => {
    const depth = eye[2] - p[2];
    return [(p[0] - eye[0]) / depth / scale, (p[1] - eye[1]) / depth / scale, 0.5];
  };
}

/** A wall place in the plane z = 0 facing +Z, reading along +X. */
const wall = (room: string, x: number, length: number): LabelPlace => ({
  room,
  placement: 'wall',
  origin: [x, 0, 0],
  direction: [1, 0, 0],
  up: [0, 1, 0],
  forward: [0, 0, 1],
  maxLength: length,
  height: 0.3,
});

describe('label placement', () => {
  const eye: Vec3 = [0, 0.5, 10];
  const project = lookingDownZ(eye);

  it('keeps a place facing the camera and anchors it at its centre', () => {
    const chosen = evaluatePlace(wall('a', -1, 2), eye, project);
    expect(chosen?.centre).toEqual([0, 0.15, 0]);
  });

  it('drops a place whose front faces away', () => {
    const back: LabelPlace = { ...wall('a', -1, 2), forward: [0, 0, -1] };
    expect(evaluatePlace(back, eye, project)).toBeNull();
  });

  it('drops a wall place that would read right to left, but turns a floor place', () => {
    const mirrored: LabelPlace = { ...wall('a', 1, 2), direction: [-1, 0, 0], forward: [0, 0, 1] };
    expect(evaluatePlace(mirrored, eye, project)).toBeNull();
    const floor: LabelPlace = { ...mirrored, placement: 'floor' };
    const chosen = evaluatePlace(floor, eye, project);
    expect(chosen?.place.direction).toEqual([1, 0, 0]);
    expect(chosen?.place.origin).toEqual([-1, 0.3, 0]);
  });

  it('turning twice gives the place back', () => {
    const place = wall('a', 0.5, 3);
    expect(turned(turned(place))).toEqual(place);
  });

  it('drops a place outside the view', () => {
    expect(evaluatePlace(wall('a', 40, 2), eye, project)).toBeNull();
  });

  it('prefers the larger place on screen, then the nearer', () => {
    const places = [
      wall('a', -0.5, 1),
      wall('a', -1, 2),
      wall('b', -1, 1),
      { ...wall('b', -1, 1), origin: [-1, 0, -5] as Vec3 },
    ];
    const chosen = chooseLabelPlaces(places, eye, project);
    expect(chosen.get('a')?.place.maxLength).toBe(2);
    expect(chosen.get('b')?.place.origin).toEqual([-1, 0, 0]);
  });
});

describe('label layout', () => {
  const eye: Vec3 = [0, 0.5, 10];
  const project = lookingDownZ(eye);

  it('ranks a room’s places best first', () => {
    const ranked = rankLabelPlaces([wall('a', -0.5, 1), wall('a', -1, 2)], eye, project);
    expect(ranked.get('a')?.map((c) => c.place.maxLength)).toEqual([2, 1]);
  });
});

describe('label ordering, visibility and hysteresis', () => {
  const eye: Vec3 = [0, 0.5, 10];
  const project = lookingDownZ(eye);

  it('scores larger, more frontal and nearer places higher', () => {
    expect(placeScore(2, 1, 5)).toBeGreaterThan(placeScore(1, 1, 5));
    expect(placeScore(1, 1, 5)).toBeGreaterThan(placeScore(1, 0.3, 5));
    expect(placeScore(1, 1, 5)).toBeGreaterThan(placeScore(1, 1, 8));
  });

  it('prefers a place seen squarely over an equally large one seen at a slant', () => {
    // Both about as large on screen; the slanted one faces the camera at about 45 degrees.
    const square = wall('a', -1, 1);
    const slanted: LabelPlace = {
      ...wall('a', 1, 1.42),
      direction: [Math.SQRT1_2, 0, -Math.SQRT1_2],
      forward: [Math.SQRT1_2, 0, Math.SQRT1_2],
    };
    const ranked = rankLabelPlaces([slanted, square], eye, project);
    expect(ranked.get('a')?.[0]?.source).toBe(square);
  });

  it('drops places the model hides', () => {
    const hidden = wall('a', -1, 2);
    const seen = wall('a', 1, 0.5);
    // A wall in front of everything left of x = 0.
    const sees = (p: Vec3): boolean => p[0] > 0;
    expect(placeSeen(hidden, sees)).toBe(false);
    expect(placeSeen(seen, sees)).toBe(true);
    const ranked = rankLabelPlaces([hidden, seen], eye, project, { sees });
    expect(ranked.get('a')?.map((c) => c.source)).toEqual([seen]);
    // A place mostly seen (4 of its 5 test points) is kept.
    const half = wall('a', -0.3, 2);
    expect(placeSeen(half, (p) => p[0] > -0.2)).toBe(true);
  });

  it('keeps the current place unless another is clearly better', () => {
    const current = wall('a', -1, 1);
    const slightlyBetter = wall('a', 0.2, 1.15);
    const muchBetter = wall('a', -1.5, 3);
    const keep = rankLabelPlaces([current, slightlyBetter], eye, project, {
      current: new Map([['a', current]]),
    });
    expect(keep.get('a')?.[0]?.source).toBe(current);
    // Without a current place, the better one is first.
    expect(rankLabelPlaces([current, slightlyBetter], eye, project).get('a')?.[0]?.source).toBe(
      slightlyBetter,
    );
    const change = rankLabelPlaces([current, muchBetter], eye, project, {
      current: new Map([['a', current]]),
    });
    expect(change.get('a')?.[0]?.source).toBe(muchBetter);
    const scores = change.get('a')?.map((c) => c.score) ?? [];
    expect((scores[0] ?? 0) / (scores[1] ?? 1)).toBeGreaterThan(HYSTERESIS);
  });

  it('lets a room leave its current place once that place fails a filter', () => {
    const current = wall('a', -1, 1);
    const other = wall('a', 1, 0.5);
    const ranked = rankLabelPlaces([current, other], eye, project, {
      current: new Map([['a', current]]),
      sees: (p) => p[0] > 0,
    });
    expect(ranked.get('a')?.map((c) => c.source)).toEqual([other]);
  });
});
