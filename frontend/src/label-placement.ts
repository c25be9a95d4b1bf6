/**
 * Which of a room's label places to use for the current view (the paper's filter-then-sort):
 * keep the places whose front faces the camera, whose text reads left to right on screen (floor
 * places may be turned half round to get there), that lie inside the view and that the model
 * does not hide (a visibility test the caller supplies, from the rendered depth); then order
 * them by a score of their size on screen, viewing angle and distance. A room keeps its current
 * place unless another is clearly better (hysteresis), so labels do not jump between views.
 * Pure functions on plain vectors, no three.js.
 */
import type { Vec3 } from './home.js';

/** A label rectangle from structure.gltf (bundle axes, unit vectors, metres). */
export interface LabelPlace {
  room: string;
  placement: 'floor' | 'wall' | 'plan';
  origin: Vec3;
  direction: Vec3;
  up: Vec3;
  forward: Vec3;
  maxLength: number;
  height: number;
}

/** Maps a point in bundle axes to normalised device coordinates (x, y, z in -1..1 when seen). */
export type Projector = (point: Vec3) => Vec3;

export interface ChosenPlace {
  place: LabelPlace;
  /** The rectangle's centre, where the label is anchored. */
  centre: Vec3;
  /** Area of the rectangle on screen, in NDC units (2 × 2 is the whole view). */
  screenArea: number;
  distance: number;
  /** Cosine between the place's front and the direction to the camera. */
  facing: number;
  /** The ordering score: larger is better (see `placeScore`). */
  score: number;
  /** The place as read from the structure (before any half turn): identifies it across views. */
  source: LabelPlace;
}

/** Tells whether a point (bundle axes) is seen, not hidden by the model. */
export type VisibilityTest = (point: Vec3) => boolean;

/**
 * The ordering score of a usable place: its area on screen, weighted by how squarely it faces
 * the camera and, lightly, by its distance (nearer wins among equals):
 * `area · (0.5 + 0.5 · facing) / (1 + 0.02 · distance)`.
 */
export function placeScore(screenArea: number, facing: number, distance: number): number {
  return (screenArea * (0.5 + 0.5 * facing)) / (1 + 0.02 * distance);
}

/** A room's current place is kept while the best other one scores less than this many times it. */
export const HYSTERESIS = 1.3;

/** Fraction of a place's test points (centre and four inset corners) that must be seen. */
export const MIN_SEEN_FRACTION = 0.6;

const add = (a: Vec3, b: Vec3, s = 1): Vec3 => [a[0] + b[0] * s, a[1] + b[1] * s, a[2] + b[2] * s];
const sub = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const dot = (a: Vec3, b: Vec3): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const length = (a: Vec3): number => Math.sqrt(dot(a, a));
// `+ 0` turns -0 into 0, so turned vectors compare equal to written ones.
const negate = (a: Vec3): Vec3 => [-a[0] + 0, -a[1] + 0, -a[2] + 0];

/** Smallest cosine between a place's front and the direction to the camera that still reads. */
export const MIN_FACING_COSINE = 0.2;

/** The same rectangle turned half round in its plane (only for places lying on a floor). */
export function turned(place: LabelPlace): LabelPlace {
  const far = add(add(place.origin, place.direction, place.maxLength), place.up, place.height);
  return {
    ...place,
    origin: far,
    direction: negate(place.direction),
    up: negate(place.up),
  };
}

function corners(place: LabelPlace): Vec3[] {
  const right = add(place.origin, place.direction, place.maxLength);
  return [
    place.origin,
    right,
    add(right, place.up, place.height),
    add(place.origin, place.up, place.height),
  ];
}

function insideView(ndc: Vec3): boolean {
  return Math.abs(ndc[0]) <= 1 && Math.abs(ndc[1]) <= 1 && ndc[2] >= -1 && ndc[2] <= 1;
}

/**
 * The place as seen from `eye`, or null when it fails a filter. Returns the place itself or,
 * for floor places read upside down, the place turned half round.
 */
export function evaluatePlace(
  place: LabelPlace,
  eye: Vec3,
  project: Projector,
): ChosenPlace | null {
  const centre = add(
    add(place.origin, place.direction, place.maxLength / 2),
    place.up,
    place.height / 2,
  );
  const toEye = sub(eye, centre);
  const distance = length(toEye);
  if (distance === 0) return null;
  const facing = dot(place.forward, toEye) / distance;
  if (facing < MIN_FACING_COSINE) return null;
  let candidate = place;
  let screen = corners(candidate).map(project);
  const [a, b] = [screen[0], screen[1]];
  if (a === undefined || b === undefined) return null;
  if (b[0] - a[0] <= 0) {
    if (place.placement !== 'floor') return null;
    candidate = turned(place);
    screen = corners(candidate).map(project);
  }
  if (!screen.every(insideView)) return null;
  // Shoelace area of the projected quadrilateral.
  let area = 0;
  for (let i = 0; i < screen.length; i += 1) {
    const p = screen[i] ?? [0, 0, 0];
    const q = screen[(i + 1) % screen.length] ?? [0, 0, 0];
    area += p[0] * q[1] - q[0] * p[1];
  }
  const screenArea = Math.abs(area) / 2;
  return {
    place: candidate,
    centre,
    screenArea,
    distance,
    facing,
    score: placeScore(screenArea, facing, distance),
    source: place,
  };
}

/** The points of a place tested for visibility: its centre and its corners moved 20 % inwards. */
export function visibilityPoints(place: LabelPlace): Vec3[] {
  const at = (a: number, b: number): Vec3 =>
    add(add(place.origin, place.direction, place.maxLength * a), place.up, place.height * b);
  return [at(0.5, 0.5), at(0.2, 0.2), at(0.8, 0.2), at(0.8, 0.8), at(0.2, 0.8)];
}

/** Whether enough of a place is seen (MIN_SEEN_FRACTION of its test points). */
export function placeSeen(place: LabelPlace, sees: VisibilityTest): boolean {
  const points = visibilityPoints(place);
  return points.filter(sees).length >= MIN_SEEN_FRACTION * points.length;
}

/** Whether candidate `a` is better than `b`: a higher score (ties: nearer). */
function better(a: ChosenPlace, b: ChosenPlace): boolean {
  if (Math.abs(a.score - b.score) > b.score * 1e-4) return a.score > b.score;
  return a.distance < b.distance;
}

export interface RankOptions {
  /** Drops places the model hides. */
  sees?: VisibilityTest;
  /** Each room's current place (as `source`): kept first unless another is clearly better. */
  current?: ReadonlyMap<string, LabelPlace>;
  hysteresis?: number;
}

/** For each room, its usable places in this view, best first (rooms with none are left out). */
export function rankLabelPlaces(
  places: readonly LabelPlace[],
  eye: Vec3,
  project: Projector,
  options: RankOptions = {},
): Map<string, ChosenPlace[]> {
  const ranked = new Map<string, ChosenPlace[]>();
  const sees = options.sees;
  for (const place of places) {
    const candidate = evaluatePlace(place, eye, project);
    if (candidate === null) continue;
    if (sees !== undefined && !placeSeen(candidate.place, sees)) continue;
    const list = ranked.get(place.room) ?? [];
    list.push(candidate);
    ranked.set(place.room, list);
  }
  for (const list of ranked.values())
    list.sort((a, b) => (better(a, b) ? -1 : better(b, a) ? 1 : 0));
  if (options.current !== undefined) {
    keepCurrent(ranked, options.current, options.hysteresis ?? HYSTERESIS);
  }
  return ranked;
}

/**
 * Hysteresis: moves each room's current place to the front of its list while it is still usable
 * and the best place does not score `factor` times as much.
 */
export function keepCurrent(
  ranked: Map<string, ChosenPlace[]>,
  current: ReadonlyMap<string, LabelPlace>,
  factor: number,
): void {
  for (const [room, list] of ranked) {
    const place = current.get(room);
    const index = list.findIndex((c) => c.source === place);
    const best = list[0];
    const kept = list[index];
    if (index <= 0 || best === undefined || kept === undefined) continue;
    if (best.score < kept.score * factor) {
      list.splice(index, 1);
      list.unshift(kept);
    }
  }
}

/** For each room, its best place in this view (rooms with no usable place are left out). */
export function chooseLabelPlaces(
  places: readonly LabelPlace[],
  eye: Vec3,
  project: Projector,
  options: RankOptions = {},
): Map<string, ChosenPlace> {
  const chosen = new Map<string, ChosenPlace>();
  for (const [room, list] of rankLabelPlaces(places, eye, project, options)) {
    const best = list[0];
    if (best !== undefined) chosen.set(room, best);
  }
  return chosen;
}
