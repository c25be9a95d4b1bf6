/**
 * The level cuts: above `wallHeight` over each level's floor the walls (and what sits in them)
 * are cut away, so the camera sees into the rooms. The shaders cut by the uniforms made here;
 * the CPU side (picking, wall tops, label places) follows the same bands.
 */
import { Vector2, Vector4, type BufferGeometry } from 'three';

import type { Bundle, BundleLevel } from '../home.js';
import type { LabelPlace } from '../label-placement.js';
import { MAX_LEVELS, MAX_OPENINGS } from './shaders/home-surface.js';

/** Kinds cut away above the wall height. */
export const CUT_KINDS: ReadonlySet<string> = new Set([
  'wall',
  'frame',
  'window',
  'door',
  'facade',
  'railing',
]);

/** The cut's shader uniforms: each level's cut band and the openings crossing the cut. */
export interface LevelCutUniforms {
  levelCount: { value: number };
  levelCut: { value: number[] };
  levelTop: { value: number[] };
  openingCount: { value: number };
  openingAxes: { value: Vector4[] };
  openingSize: { value: Vector4[] };
}

export function levelCutUniforms(): LevelCutUniforms {
  return {
    levelCount: { value: 0 },
    levelCut: { value: new Array<number>(MAX_LEVELS).fill(0) },
    levelTop: { value: new Array<number>(MAX_LEVELS).fill(0) },
    openingCount: { value: 0 },
    openingAxes: { value: Array.from({ length: MAX_OPENINGS }, () => new Vector4()) },
    openingSize: { value: Array.from({ length: MAX_OPENINGS }, () => new Vector4()) },
  };
}

/** Fills the cut bands of the bundle's levels and the gaps of the openings crossing the cut. */
export function setLevelCuts(u: LevelCutUniforms, bundle: Bundle, wallHeight: number): void {
  const levels = [...bundle.levels].sort((a, b) => a.elevation - b.elevation).slice(0, MAX_LEVELS);
  u.levelCount.value = levels.length;
  levels.forEach((level, i) => {
    const next = levels[i + 1];
    u.levelCut.value[i] = level.elevation + Math.min(wallHeight, level.height + 1);
    u.levelTop.value[i] = next === undefined ? 1e9 : next.elevation - 1e-3;
  });
  // Openings crossing the cut leave a gap in the lowered wall tops.
  let count = 0;
  for (const opening of bundle.openings) {
    const level = bundle.levels.find((l) => l.id === opening.level);
    if (level === undefined || count >= MAX_OPENINGS) continue;
    if (!(opening.sill < wallHeight && opening.sill + opening.height > wallHeight)) continue;
    const tangent = new Vector2(-opening.normal[2], opening.normal[0]).normalize();
    u.openingAxes.value[count]?.set(opening.center[0], opening.center[2], tangent.x, tangent.y);
    u.openingSize.value[count]?.set(opening.width / 2, 0.45, level.elevation + wallHeight, 0);
    count += 1;
  }
  u.openingCount.value = count;
}

/** Whether a height (world Y) lies in a level's cut band. */
export function isCutAway(u: LevelCutUniforms, y: number): boolean {
  for (let i = 0; i < u.levelCount.value; i += 1) {
    if (y > (u.levelCut.value[i] ?? 0) && y < (u.levelTop.value[i] ?? 0)) return true;
  }
  return false;
}

/** Moves the wall tops from ceiling height down to the cut, where they cap the cut walls. */
export function lowerWallTops(
  geometry: BufferGeometry,
  levels: readonly BundleLevel[],
  wallHeight: number,
): void {
  const position = geometry.getAttribute('position');
  for (let i = 0; i < position.count; i += 1) {
    const y = position.getY(i);
    for (const level of levels) {
      const ceiling = level.elevation + level.height;
      if (Math.abs(y - ceiling) < 0.03 && wallHeight < level.height) {
        position.setY(i, level.elevation + wallHeight);
        break;
      }
    }
  }
  position.needsUpdate = true;
  geometry.computeBoundingBox();
  geometry.computeBoundingSphere();
}

/**
 * How far below the lowest floor the base is drawn (m): the storeys below a home high up in its
 * building (the context block) are cut down to a plinth this deep, with the ground under it, so
 * that the home, not the building under it, fills the card.
 */
export const BASE_DEPTH = 0.5;

/** The height the base is cut at: BASE_DEPTH below the lowest floor, never below the ground. */
export function baseHeight(levels: readonly BundleLevel[]): number {
  if (levels.length === 0) return 0;
  const lowest = Math.min(...levels.map((level) => level.elevation));
  return Math.max(0, lowest - BASE_DEPTH);
}

/**
 * Raises every vertex below `base` to it: the context block becomes a plinth and the ground
 * comes up under it (their baked occlusion, the block's contact shadow, comes along).
 */
export function raiseToBase(geometry: BufferGeometry, base: number): void {
  if (base <= 0) return;
  const position = geometry.getAttribute('position');
  for (let i = 0; i < position.count; i += 1) {
    if (position.getY(i) < base) position.setY(i, base);
  }
  position.needsUpdate = true;
  geometry.computeBoundingBox();
  geometry.computeBoundingSphere();
}

/**
 * Leaves out the triangles of the ground whose corners have no baked occlusion (vertex colour
 * white): the ground is drawn in the backdrop's colour, so they look like the backdrop behind
 * them and only cost pixels. What stays is the occlusion round the base. Indexed geometry.
 */
export function keepOccludedGround(geometry: BufferGeometry, white = 0.999): void {
  const index = geometry.index;
  const colour = geometry.getAttribute('color');
  if (index === null) return;
  const kept: number[] = [];
  for (let i = 0; i + 2 < index.count; i += 3) {
    const corners = [index.getX(i), index.getX(i + 1), index.getX(i + 2)];
    if (corners.some((v) => Math.min(colour.getX(v), colour.getY(v), colour.getZ(v)) < white)) {
      kept.push(...corners);
    }
  }
  geometry.setIndex(kept);
  geometry.computeBoundingBox();
  geometry.computeBoundingSphere();
}

/** Wall label places sit high on the walls; with the walls cut they move just below the cut. */
export function lowerWallLabels(places: LabelPlace[], bundle: Bundle, wallHeight: number): void {
  for (const [index, place] of places.entries()) {
    if (place.placement !== 'wall') continue;
    const room = bundle.rooms.find((r) => r.id === place.room);
    const level = bundle.levels.find((l) => l.id === room?.level);
    if (level === undefined) continue;
    const top = level.elevation + Math.min(wallHeight, level.height) - 0.06;
    if (place.origin[1] + place.height <= top) continue;
    places[index] = { ...place, origin: [place.origin[0], top - place.height, place.origin[2]] };
  }
}
