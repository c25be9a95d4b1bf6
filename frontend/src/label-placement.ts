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
import { pointInPolygon, type Polygon } from './scene/geometry.js';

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

/** A label's box on screen, in pixels. */
export interface ScreenBox {
  left: number;
  top: number;
  right: number;
  bottom: number;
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

/** A point on the canvas, in CSS pixels from its top left. */
export interface ScreenPoint {
  x: number;
  y: number;
}

/** One room's chip as the layout sees it. */
export interface ChipRequest {
  room: string;
  /** The chip's size in CSS pixels. */
  width: number;
  height: number;
  /**
   * Where the chip may sit right on its room, best first: the centres on screen of the room's
   * usable label places that are large enough on screen to carry the chip.
   */
  places: readonly ScreenPoint[];
  /**
   * Points of the room a displaced chip's leader line may end at, best first (seen points of
   * its floor); none: the chip sits on a place or is not shown.
   */
  anchors: readonly ScreenPoint[];
}

/** A chip as laid out. */
export interface PlacedChip {
  room: string;
  box: ScreenBox;
  /** The index in the request's `places` of the place the chip sits on; null: displaced. */
  place: number | null;
  /** A displaced chip's leader line: from the room's anchor to the nearest point of the chip. */
  leader: { from: ScreenPoint; to: ScreenPoint } | null;
}

export interface ChipLayoutOptions {
  /** Where chips may lie (the canvas less a margin). */
  bounds: ScreenBox;
  /** Boxes no chip may cover (the buttons over the view). */
  obstacles?: readonly ScreenBox[];
  /** Free space kept between two chips (px). */
  gap?: number;
}

/** Space kept between chips, and between a displaced chip and the point it leads to (px). */
export const CHIP_GAP_PX = 3;
/** A chip sits on its room only while it covers at most this share of the room on screen. */
export const MAX_ROOM_COVER = 0.45;
/** Directions tried around a room's anchor for a displaced chip, and the step between rings. */
const CHIP_DIRECTIONS = 16;
const RING_STEP_PX = 6;
/** What a displaced chip's position costs besides its leader's length (px). */
const COVERS_ROOM_COST = 60;
const CROSSES_LEADER_COST = 45;
const CROSSES_CHIP_COST = 80;

/** The box of a chip of `width` × `height` centred at a point. */
export function boxAround(centre: ScreenPoint, width: number, height: number): ScreenBox {
  return {
    left: centre.x - width / 2,
    right: centre.x + width / 2,
    top: centre.y - height / 2,
    bottom: centre.y + height / 2,
  };
}

/** Whether two boxes overlap (touching edges do not), `gap` apart at least otherwise. */
export function boxesOverlap(a: ScreenBox, b: ScreenBox, gap = 0): boolean {
  return (
    a.left < b.right + gap &&
    b.left < a.right + gap &&
    a.top < b.bottom + gap &&
    b.top < a.bottom + gap
  );
}

function contains(box: ScreenBox, p: ScreenPoint, margin = 0): boolean {
  return (
    p.x >= box.left - margin &&
    p.x <= box.right + margin &&
    p.y >= box.top - margin &&
    p.y <= box.bottom + margin
  );
}

function inside(box: ScreenBox, bounds: ScreenBox): boolean {
  return (
    box.left >= bounds.left &&
    box.right <= bounds.right &&
    box.top >= bounds.top &&
    box.bottom <= bounds.bottom
  );
}

/** The point of a box nearest to `p` (`p` itself when inside). */
export function nearestPointOf(box: ScreenBox, p: ScreenPoint): ScreenPoint {
  return {
    x: Math.min(Math.max(p.x, box.left), box.right),
    y: Math.min(Math.max(p.y, box.top), box.bottom),
  };
}

const cross = (o: ScreenPoint, a: ScreenPoint, b: ScreenPoint): number =>
  (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);

/** Whether segments ab and cd cross (touching at an end does not count). */
export function segmentsCross(
  a: ScreenPoint,
  b: ScreenPoint,
  c: ScreenPoint,
  d: ScreenPoint,
): boolean {
  const d1 = cross(c, d, a);
  const d2 = cross(c, d, b);
  const d3 = cross(a, b, c);
  const d4 = cross(a, b, d);
  return d1 * d2 < 0 && d3 * d4 < 0;
}

/** Whether segment ab passes through the inside of a box. */
export function segmentCrossesBox(a: ScreenPoint, b: ScreenPoint, box: ScreenBox): boolean {
  // Liang–Barsky clipping against the box, shrunk by a hair so grazing an edge does not count.
  const e = 0.5;
  const dx = b.x - a.x;
  const dy = b.y - a.y;
  let t0 = 0;
  let t1 = 1;
  const sides: [number, number][] = [
    [-dx, a.x - (box.left + e)],
    [dx, box.right - e - a.x],
    [-dy, a.y - (box.top + e)],
    [dy, box.bottom - e - a.y],
  ];
  for (const [p, q] of sides) {
    if (p === 0) {
      if (q < 0) return false;
      continue;
    }
    const t = q / p;
    if (p < 0) t0 = Math.max(t0, t);
    else t1 = Math.min(t1, t);
    if (t0 > t1) return false;
  }
  return true;
}

/** The median of some numbers (undefined for none). */
export function median(values: readonly number[]): number | undefined {
  const sorted = [...values].sort((a, b) => a - b);
  const n = sorted.length;
  if (n === 0) return undefined;
  const high = sorted[Math.floor(n / 2)] ?? 0;
  return n % 2 === 1 ? high : ((sorted[n / 2 - 1] ?? 0) + high) / 2;
}

/** What the chips' order is decided on, per room. */
export interface RoomStanding {
  room: string;
  /** The value the chip shows, as a number; null: none. */
  reading: number | null;
  outdoor: boolean;
  /** Floor area (m²), deciding between rooms equally far from the median. */
  area: number;
}

/**
 * The order in which rooms get their chips, most important first: the rooms whose values lie
 * furthest from the median of the indoor rooms' values (of all rooms' when no indoor room has
 * one), then larger rooms first; rooms without a value come last. Space taken is never given
 * back, so when it runs out the rooms at the end of this order are the ones left without a chip.
 */
export function chipOrder(rooms: readonly RoomStanding[]): string[] {
  const readings = (list: readonly RoomStanding[]): number[] =>
    list.flatMap((r) => (r.reading === null ? [] : [r.reading]));
  const centre = median(readings(rooms.filter((r) => !r.outdoor))) ?? median(readings(rooms)) ?? 0;
  const spread = (r: RoomStanding): number =>
    r.reading === null ? -1 : Math.abs(r.reading - centre);
  return [...rooms]
    .sort(
      (a, b) =>
        spread(b) - spread(a) ||
        b.area - a.area ||
        (a.room < b.room ? -1 : a.room > b.room ? 1 : 0),
    )
    .map((r) => r.room);
}

/**
 * Lays the chips out, most important first (`requests` in that order): each sits centred on
 * its first place that lies in the bounds, is clear of the chips already placed and of the
 * obstacles, and covers no other room's anchor; failing that it is displaced to the free spot
 * nearest to its room's anchor (rings of candidates around it, each costing its leader's length
 * plus penalties for covering another room's anchor or place, crossing a leader or crossing a
 * chip) with a leader line to that anchor; a room with no free spot left gets no chip.
 * No two chips overlap, and none covers another room's anchor or the end of a leader.
 */
export function layoutChips(
  requests: readonly ChipRequest[],
  options: ChipLayoutOptions,
): PlacedChip[] {
  const { bounds } = options;
  const gap = options.gap ?? CHIP_GAP_PX;
  const obstacles = options.obstacles ?? [];
  const placed: PlacedChip[] = [];
  const taken = (box: ScreenBox): boolean =>
    !inside(box, bounds) ||
    obstacles.some((o) => boxesOverlap(box, o)) ||
    placed.some(
      (p) =>
        boxesOverlap(box, p.box, gap) || (p.leader !== null && contains(box, p.leader.from, gap)),
    );
  for (const [index, request] of requests.entries()) {
    const { width, height } = request;
    // Points of the other rooms a chip should leave free: their anchors and first places.
    const others = requests.flatMap((other, i) =>
      i === index ? [] : [...other.anchors.slice(0, 1), ...other.places.slice(0, 1)],
    );
    const onPlace = (i: number, spare: boolean): PlacedChip | undefined => {
      const centre = request.places[i];
      if (centre === undefined) return undefined;
      const box = boxAround(centre, width, height);
      if (taken(box) || (spare && others.some((p) => contains(box, p, gap)))) return undefined;
      return { room: request.room, box, place: i, leader: null };
    };
    let chip: PlacedChip | undefined;
    // On a place that leaves the other rooms' points free, else on any free place.
    for (const spare of [true, false]) {
      for (let i = 0; chip === undefined && i < request.places.length; i += 1) {
        chip = onPlace(i, spare);
      }
    }
    // Displaced: led to the first of the room's anchors no chip covers.
    const anchor = request.anchors.find(
      (a) => !placed.some((p) => contains(p.box, a, gap)) && contains(bounds, a),
    );
    if (chip === undefined && anchor !== undefined) chip = displace(request, anchor, others);
    if (chip !== undefined) placed.push(chip);
  }
  return placed;

  function displace(
    request: ChipRequest,
    anchor: ScreenPoint,
    others: readonly ScreenPoint[],
  ): PlacedChip | undefined {
    const { width, height } = request;
    const halfDiagonal = Math.hypot(width, height) / 2;
    const reach = Math.hypot(bounds.right - bounds.left, bounds.bottom - bounds.top);
    let best: { cost: number; box: ScreenBox; to: ScreenPoint } | undefined;
    for (let ring = Math.min(width, height) / 2 + gap; ring <= reach; ring += RING_STEP_PX) {
      // Beyond here no leader is shorter than the best cost found.
      if (best !== undefined && ring - halfDiagonal > best.cost) break;
      for (let k = 0; k < CHIP_DIRECTIONS; k += 1) {
        const angle = (2 * Math.PI * k) / CHIP_DIRECTIONS;
        const centre = {
          x: anchor.x + ring * Math.cos(angle),
          y: anchor.y + ring * Math.sin(angle),
        };
        const box = boxAround(centre, width, height);
        if (contains(box, anchor, gap) || taken(box)) continue;
        const to = nearestPointOf(box, anchor);
        let cost = Math.hypot(to.x - anchor.x, to.y - anchor.y);
        for (const point of others) if (contains(box, point, gap)) cost += COVERS_ROOM_COST;
        for (const other of placed) {
          if (
            other.leader !== null &&
            segmentsCross(anchor, to, other.leader.from, other.leader.to)
          )
            cost += CROSSES_LEADER_COST;
          if (other.leader !== null && segmentCrossesBox(other.leader.from, other.leader.to, box))
            cost += CROSSES_LEADER_COST;
          if (segmentCrossesBox(anchor, to, other.box)) cost += CROSSES_CHIP_COST;
        }
        if (best === undefined || cost < best.cost) best = { cost, box, to };
      }
    }
    if (best === undefined) return undefined;
    return {
      room: request.room,
      box: best.box,
      place: null,
      leader: { from: anchor, to: best.to },
    };
  }
}

/** The area of a polygon on screen (px², any winding). */
export function screenArea(points: readonly ScreenPoint[]): number {
  let twice = 0;
  for (let i = 0; i < points.length; i += 1) {
    const p = points[i] ?? { x: 0, y: 0 };
    const q = points[(i + 1) % points.length] ?? { x: 0, y: 0 };
    twice += p.x * q.y - q.x * p.y;
  }
  return Math.abs(twice) / 2;
}

/** Whether a chip of `width` × `height` may sit on a room that covers `roomArea` px² on screen. */
export function chipFitsRoom(width: number, height: number, roomArea: number): boolean {
  return width * height <= MAX_ROOM_COVER * roomArea;
}

/**
 * Points of a room's floor a leader line may end at: a grid `step` metres apart, each point at
 * least `inset` metres inside the outline (on the floor at `elevation`, bundle axes), the ones
 * nearest the middle of the room first. Rooms too narrow for the inset get their middle point.
 */
export function floorAnchors(
  polygon: Polygon,
  elevation: number,
  step = 0.4,
  inset = 0.35,
): Vec3[] {
  const xs = polygon.map((p) => p[0]);
  const ys = polygon.map((p) => p[1]);
  const [x0, x1, y0, y1] = [Math.min(...xs), Math.max(...xs), Math.min(...ys), Math.max(...ys)];
  const points: [number, number][] = [];
  for (let x = x0 + inset; x <= x1 - inset + 1e-9; x += step) {
    for (let y = y0 + inset; y <= y1 - inset + 1e-9; y += step) {
      const around: [number, number][] = [
        [x, y],
        [x - inset, y],
        [x + inset, y],
        [x, y - inset],
        [x, y + inset],
      ];
      if (around.every(([px, py]) => pointInPolygon(px, py, polygon))) points.push([x, y]);
    }
  }
  if (points.length === 0) points.push([(x0 + x1) / 2, (y0 + y1) / 2]);
  const mx = points.reduce((s, p) => s + p[0], 0) / points.length;
  const my = points.reduce((s, p) => s + p[1], 0) / points.length;
  const away = (p: [number, number]): number => Math.hypot(p[0] - mx, p[1] - my);
  points.sort((a, b) => away(a) - away(b));
  // Plan (x, y) to bundle axes: X = x, Y up, Z = -y.
  return points.map(([x, y]): Vec3 => [x, elevation, -y + 0]);
}
