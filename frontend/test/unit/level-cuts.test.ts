import { BufferAttribute, BufferGeometry } from 'three';
import { describe, expect, it } from 'vitest';

import type { Bundle } from '../../src/home.js';
import type { LabelPlace } from '../../src/label-placement.js';
import {
  BASE_DEPTH,
  baseHeight,
  isCutAway,
  keepOccludedGround,
  levelCutUniforms,
  lowerWallLabels,
  lowerWallTops,
  raiseToBase,
  setLevelCuts,
} from '../../src/scene/level-cuts.js';

/** Two levels of 2.6 m, a window crossing a 1.4 m cut and a door below it. */
const bundle = {
  levels: [
    { id: 'upper', name: 'Upper', elevation: 3, height: 2.6, slab_thickness: 0.4 },
    { id: 'ground', name: 'Ground', elevation: 0, height: 2.6, slab_thickness: 0.3 },
  ],
  rooms: [{ id: 'living', name: 'Living', level: 'ground', polygon: [] }],
  openings: [
    {
      id: 'w1',
      type: 'window',
      level: 'ground',
      center: [1, 1.5, -2],
      width: 1.2,
      height: 1.2,
      sill: 0.9,
      normal: [0, 0, 1],
    },
    {
      id: 'd1',
      type: 'door',
      level: 'ground',
      center: [3, 0.6, -2],
      width: 0.9,
      height: 1.2,
      sill: 0,
      normal: [1, 0, 0],
    },
  ],
} as unknown as Bundle;

describe('setLevelCuts', () => {
  it('cuts each level from the wall height to just below the next floor, levels in order', () => {
    const u = levelCutUniforms();
    setLevelCuts(u, bundle, 1.4);
    expect(u.levelCount.value).toBe(2);
    expect(u.levelCut.value.slice(0, 2)).toEqual([1.4, 4.4]);
    expect(u.levelTop.value[0]).toBeCloseTo(2.999);
    expect(u.levelTop.value[1]).toBe(1e9);
  });

  it('leaves a gap in the wall tops only for openings crossing the cut', () => {
    const u = levelCutUniforms();
    setLevelCuts(u, bundle, 1.4);
    expect(u.openingCount.value).toBe(1);
    const axes = u.openingAxes.value[0];
    expect([axes?.x, axes?.y, axes?.z, axes?.w]).toEqual([1, -2, -1, 0]);
    expect(u.openingSize.value[0]?.x).toBeCloseTo(0.6);
    expect(u.openingSize.value[0]?.z).toBeCloseTo(1.4);
  });
});

describe('isCutAway', () => {
  it('is true inside a level’s band only', () => {
    const u = levelCutUniforms();
    setLevelCuts(u, bundle, 1.4);
    expect(isCutAway(u, 1.0)).toBe(false);
    expect(isCutAway(u, 2.0)).toBe(true);
    expect(isCutAway(u, 3.2)).toBe(false);
    expect(isCutAway(u, 5.0)).toBe(true);
  });
});

describe('lowerWallTops', () => {
  it('moves vertices at ceiling height down to the cut, others stay', () => {
    const geometry = new BufferGeometry();
    geometry.setAttribute(
      'position',
      new BufferAttribute(new Float32Array([0, 2.6, 0, 1, 1.0, 0, 0, 5.6, 0]), 3),
    );
    lowerWallTops(geometry, bundle.levels, 1.4);
    const y = geometry.getAttribute('position');
    expect(y.getY(0)).toBeCloseTo(1.4);
    expect(y.getY(1)).toBeCloseTo(1.0);
    expect(y.getY(2)).toBeCloseTo(4.4);
  });
});

describe('lowerWallLabels', () => {
  it('puts a wall place that reaches over the cut just below it', () => {
    const place: LabelPlace = {
      room: 'living',
      placement: 'wall',
      origin: [0, 2.0, 0],
      direction: [1, 0, 0],
      up: [0, 1, 0],
      forward: [0, 0, 1],
      maxLength: 2,
      height: 0.3,
    };
    const floor: LabelPlace = { ...place, placement: 'floor', origin: [0, 0.01, 0] };
    const places = [place, floor];
    lowerWallLabels(places, bundle, 1.4);
    expect(places[0]?.origin[1]).toBeCloseTo(1.4 - 0.06 - 0.3);
    expect(places[1]).toBe(floor);
  });
});

describe('the base', () => {
  it('cuts the storeys below a home high up to a plinth, and never digs below the ground', () => {
    const high = [
      { id: 'third', name: 'Third', elevation: 9.45, height: 2.75, slab_thickness: 0.3 },
    ];
    expect(baseHeight(high)).toBeCloseTo(9.45 - BASE_DEPTH);
    expect(baseHeight(bundle.levels)).toBe(0);
    expect(baseHeight([])).toBe(0);
  });

  it('raises what lies below the base up to it and leaves the rest', () => {
    const geometry = new BufferGeometry();
    // A block from the ground to 9.45 m and the ground itself.
    geometry.setAttribute(
      'position',
      new BufferAttribute(new Float32Array([0, 0, 0, 1, 9.45, 0, 1, 0, 1, -5, 0, -5]), 3),
    );
    raiseToBase(geometry, 8.95);
    const position = geometry.getAttribute('position');
    [8.95, 9.45, 8.95, 8.95].forEach((y, i) => {
      expect(position.getY(i)).toBeCloseTo(y, 5);
    });
    expect(position.getX(3)).toBe(-5);
    expect(geometry.boundingBox?.min.y).toBeCloseTo(8.95);
    // A home on the ground keeps its ground.
    raiseToBase(geometry, 0);
    expect(position.getY(0)).toBeCloseTo(8.95, 5);
  });
});

describe('keepOccludedGround', () => {
  it('leaves out the ground triangles without occlusion and keeps those touching it', () => {
    const geometry = new BufferGeometry();
    geometry.setAttribute('position', new BufferAttribute(new Float32Array(5 * 3), 3));
    // Vertex 4 lies in the base's occlusion; the others are white.
    geometry.setAttribute(
      'color',
      new BufferAttribute(new Float32Array([1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0.6, 0.6, 0.6]), 3),
    );
    geometry.setIndex([0, 1, 2, 1, 2, 3, 2, 3, 4]);
    keepOccludedGround(geometry);
    expect(Array.from(geometry.index?.array ?? [])).toEqual([2, 3, 4]);
  });
});
