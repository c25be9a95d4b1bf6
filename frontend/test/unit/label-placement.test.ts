import { describe, expect, it } from 'vitest';

import type { Vec3 } from '../../src/home.js';
import {
  chooseLabelPlaces,
  layoutLabels,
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

  it('gives an overlapping room its next place, or none', () => {
    const ranked = rankLabelPlaces(
      [wall('big', -1, 2), wall('small', -1, 1.9), wall('small', 1, 0.9), wall('tiny', -1, 1.8)],
      eye,
      project,
    );
    // Boxes from the centre's x (in NDC), one unit wide.
    const chosen = layoutLabels(ranked, ['big', 'small', 'tiny'], (_room, place) => ({
      left: place.centre[0] - 0.5,
      right: place.centre[0] + 0.5,
      top: 0,
      bottom: 1,
    }));
    expect(chosen.get('big')?.place.origin).toEqual([-1, 0, 0]);
    expect(chosen.get('small')?.place.origin).toEqual([1, 0, 0]);
    expect(chosen.has('tiny')).toBe(false);
  });
});
