/**
 * Where the room chips go on the canvas: the order of importance of the rooms, each chip on its
 * room or displaced with a leader line to its floor, none overlapping, and the floor points a
 * leader may end at. Pure functions on plain numbers, no three.js.
 */
import type { Vec3 } from './home.js';
import { pointInPolygon, type Polygon } from './scene/geometry.js';
import {
  boxAround,
  boxContains as contains,
  boxInside as inside,
  boxesOverlap,
  nearestPointOf,
  segmentCrossesBox,
  segmentsCross,
  type ScreenBox,
  type ScreenPoint,
} from './screen-geometry.js';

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

/** How many times the layout is tried again with the rooms left without a chip put first. */
const LAYOUT_TRIES = 4;

/**
 * Lays the chips out, most important first (`requests` in that order): each sits centred on
 * its first place that lies in the bounds, is clear of the chips already placed and of the
 * obstacles, and covers no other room's anchor; failing that it is displaced to the free spot
 * nearest to one of its room's anchors (rings of candidates around it, each costing its
 * leader's length plus penalties for covering another room's anchor or place, crossing a
 * leader or crossing a chip) with a leader line to that anchor. No chip takes the last free
 * anchor of a room still to come while it has a spot of its own elsewhere. Should a room with
 * anchors in view still be left without a chip, the layout is tried again with the rooms left
 * out first; the layout that labels the most rooms wins (the first, of equals). Only a room
 * with no seen anchor or no free spot in any of the tries gets no chip.
 * No two chips overlap, and none covers another room's anchor or the end of a leader.
 */
export function layoutChips(
  requests: readonly ChipRequest[],
  options: ChipLayoutOptions,
): PlacedChip[] {
  let order = [...requests];
  let best = layoutInOrder(order, options);
  let last = best;
  for (let tries = 1; tries < LAYOUT_TRIES && best.length < requests.length; tries += 1) {
    const laidOut = new Set(last.map((chip) => chip.room));
    const left = order.filter((r) => !laidOut.has(r.room));
    // Nothing to gain where the rooms left out have nothing to lead to.
    if (!left.some((r) => r.anchors.length > 0 || r.places.length > 0)) break;
    order = [...left, ...order.filter((r) => laidOut.has(r.room))];
    last = layoutInOrder(order, options);
    if (last.length > best.length) best = last;
  }
  return best;
}

/** One layout, the rooms in the order given (see `layoutChips`). */
function layoutInOrder(requests: readonly ChipRequest[], options: ChipLayoutOptions): PlacedChip[] {
  const { bounds } = options;
  const gap = options.gap ?? CHIP_GAP_PX;
  const obstacles = options.obstacles ?? [];
  const placed: PlacedChip[] = [];
  const covered = (a: ScreenPoint): boolean => placed.some((p) => contains(p.box, a, gap));
  const freeAnchors = (request: ChipRequest): ScreenPoint[] =>
    request.anchors.filter((a) => contains(bounds, a) && !covered(a));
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
    // The rooms still to come that have a free anchor now, each with those anchors.
    const later = requests
      .slice(index + 1)
      .map(freeAnchors)
      .filter((free) => free.length > 0);
    /** Whether a box would cover every free anchor left to a room still to come. */
    const starves = (box: ScreenBox): boolean =>
      later.some((free) => free.every((a) => contains(box, a, gap)));
    const onPlace = (i: number, spare: boolean, kind: boolean): PlacedChip | undefined => {
      const centre = request.places[i];
      if (centre === undefined) return undefined;
      const box = boxAround(centre, width, height);
      if (taken(box) || (kind && starves(box))) return undefined;
      if (spare && others.some((p) => contains(box, p, gap))) return undefined;
      return { room: request.room, box, place: i, leader: null };
    };
    const anywhere = (kind: boolean): PlacedChip | undefined => {
      // On a place that leaves the other rooms' points free, else on any free place.
      for (const spare of [true, false]) {
        for (let i = 0; i < request.places.length; i += 1) {
          const chip = onPlace(i, spare, kind);
          if (chip !== undefined) return chip;
        }
      }
      // Displaced: led to the first of the room's free anchors with a free spot near it.
      for (const anchor of freeAnchors(request)) {
        const chip = displace(request, anchor, others, kind ? starves : undefined);
        if (chip !== undefined) return chip;
      }
      return undefined;
    };
    // Kind to the rooms still to come first; failing that, any free spot.
    const chip = anywhere(true) ?? anywhere(false);
    if (chip !== undefined) placed.push(chip);
  }
  return placed;

  function displace(
    request: ChipRequest,
    anchor: ScreenPoint,
    others: readonly ScreenPoint[],
    avoid: ((box: ScreenBox) => boolean) | undefined,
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
        // Not worth a look when it cannot beat the best found.
        if (best !== undefined && cost >= best.cost) continue;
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
        if (best !== undefined && cost >= best.cost) continue;
        if (avoid?.(box) === true) continue;
        best = { cost, box, to };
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
