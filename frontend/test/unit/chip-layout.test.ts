import { describe, expect, it } from 'vitest';

import {
  MAX_ROOM_COVER,
  chipFitsRoom,
  chipOrder,
  floorAnchors,
  layoutChips,
  median,
  type ChipRequest,
  type PlacedChip,
} from '../../src/chip-layout.js';
import {
  boxAround,
  boxesOverlap,
  nearestPointOf,
  screenArea,
  segmentCrossesBox,
  segmentsCross,
  type ScreenBox,
  type ScreenPoint,
} from '../../src/screen-geometry.js';
import { pointInPolygon } from '../../src/scene/geometry.js';

const BOUNDS: ScreenBox = { left: 0, top: 0, right: 400, bottom: 300 };

function chip(room: string, places: ScreenPoint[], anchors: ScreenPoint[] = []): ChipRequest {
  return { room, width: 60, height: 30, places, anchors };
}

const byRoom = (chips: PlacedChip[], room: string): PlacedChip | undefined =>
  chips.find((c) => c.room === room);

function expectNoOverlaps(chips: PlacedChip[]): void {
  for (const [i, a] of chips.entries()) {
    for (const b of chips.slice(i + 1)) {
      expect(boxesOverlap(a.box, b.box), `${a.room} and ${b.room}`).toBe(false);
    }
  }
}

function onEdge(box: ScreenBox, p: ScreenPoint): boolean {
  const within =
    p.x >= box.left - 1e-9 &&
    p.x <= box.right + 1e-9 &&
    p.y >= box.top - 1e-9 &&
    p.y <= box.bottom + 1e-9;
  const edge = Math.min(
    Math.abs(p.x - box.left),
    Math.abs(p.x - box.right),
    Math.abs(p.y - box.top),
    Math.abs(p.y - box.bottom),
  );
  return within && edge < 1e-9;
}

describe('chip order', () => {
  it('puts the rooms furthest from the indoor median first, rooms without a value last', () => {
    const order = chipOrder([
      { room: 'living', reading: 21, outdoor: false, area: 30 },
      { room: 'hall', reading: 20.5, outdoor: false, area: 10 },
      { room: 'bath', reading: 25, outdoor: false, area: 5 },
      { room: 'wc', reading: 18, outdoor: false, area: 2 },
      { room: 'kitchen', reading: 22, outdoor: false, area: 14 },
      { room: 'guest', reading: null, outdoor: false, area: 12 },
      // Outdoors: far from the indoor median, but not part of it.
      { room: 'balcony', reading: 8, outdoor: true, area: 6 },
    ]);
    // Indoor median 21 (of 18, 20.5, 21, 22, 25): balcony 13 off, bath 4, wc 3, kitchen 1,
    // hall 0.5, living 0.
    expect(order).toEqual(['balcony', 'bath', 'wc', 'kitchen', 'hall', 'living', 'guest']);
  });

  it('orders rooms equally far from the median by floor area, larger first', () => {
    const order = chipOrder([
      { room: 'small', reading: 20, outdoor: false, area: 4 },
      { room: 'large', reading: 22, outdoor: false, area: 20 },
      { room: 'middle', reading: 21, outdoor: false, area: 9 },
    ]);
    expect(order).toEqual(['large', 'small', 'middle']);
  });

  it('takes the median of every room when no indoor room has a value', () => {
    const order = chipOrder([
      { room: 'a', reading: 10, outdoor: true, area: 1 },
      { room: 'b', reading: 12, outdoor: true, area: 1 },
      { room: 'c', reading: 20, outdoor: true, area: 1 },
      { room: 'd', reading: null, outdoor: false, area: 50 },
    ]);
    expect(order).toEqual(['c', 'a', 'b', 'd']);
  });

  it('computes medians of odd and even counts', () => {
    expect(median([3, 1, 2])).toBe(2);
    expect(median([4, 1, 3, 2])).toBe(2.5);
    expect(median([])).toBeUndefined();
  });
});

describe('chip layout', () => {
  it('sits a chip centred on its first place when that place is free', () => {
    const [placed] = layoutChips([chip('a', [{ x: 100, y: 100 }])], { bounds: BOUNDS });
    expect(placed).toEqual({
      room: 'a',
      box: { left: 70, right: 130, top: 85, bottom: 115 },
      place: 0,
      leader: null,
    });
  });

  it('gives a chip its next place when the first is taken by a more important one', () => {
    const chips = layoutChips(
      [
        chip('first', [{ x: 100, y: 100 }]),
        chip('second', [
          { x: 110, y: 105 },
          { x: 250, y: 200 },
        ]),
      ],
      { bounds: BOUNDS },
    );
    expect(byRoom(chips, 'first')?.place).toBe(0);
    expect(byRoom(chips, 'second')?.place).toBe(1);
  });

  it('displaces a chip without a free place next to its anchor, with a leader to it', () => {
    // Right by the big room's chip (170..230 × 135..165), which takes the place there.
    const anchor = { x: 240, y: 150 };
    const chips = layoutChips([chip('big', [{ x: 200, y: 150 }]), chip('small', [], [anchor])], {
      bounds: BOUNDS,
    });
    const small = byRoom(chips, 'small');
    expect(small?.place).toBeNull();
    expect(small?.leader?.from).toEqual(anchor);
    if (small?.leader == null) throw new Error('no leader');
    // The leader starts at the room's point outside the chip and ends on the chip's edge.
    expect(onEdge(small.box, small.leader.to)).toBe(true);
    expect(nearestPointOf(small.box, anchor)).toEqual(small.leader.to);
    // Near its room: the leader is short, but the chip leaves the room's point free.
    const length = Math.hypot(small.leader.to.x - anchor.x, small.leader.to.y - anchor.y);
    expect(length).toBeGreaterThan(0);
    expect(length).toBeLessThan(40);
    expectNoOverlaps(chips);
  });

  it('displaces a chip whose places are all outside the bounds or under an obstacle', () => {
    const obstacle: ScreenBox = { left: 300, top: 0, right: 400, bottom: 60 };
    const chips = layoutChips(
      [
        chip('edge', [{ x: 10, y: 150 }], [{ x: 40, y: 150 }]),
        chip('corner', [{ x: 350, y: 30 }], [{ x: 350, y: 70 }]),
      ],
      { bounds: BOUNDS, obstacles: [obstacle] },
    );
    for (const c of chips) {
      expect(c.place, c.room).toBeNull();
      expect(c.box.left).toBeGreaterThanOrEqual(0);
      expect(c.box.right).toBeLessThanOrEqual(400);
      expect(boxesOverlap(c.box, obstacle), c.room).toBe(false);
    }
    expect(chips).toHaveLength(2);
  });

  it('prefers a place that leaves other rooms’ points free', () => {
    // The first place covers the next room's anchor; the second is free.
    const chips = layoutChips(
      [
        chip('a', [
          { x: 100, y: 100 },
          { x: 300, y: 100 },
        ]),
        chip('b', [], [{ x: 110, y: 100 }]),
      ],
      { bounds: BOUNDS },
    );
    expect(byRoom(chips, 'a')?.place).toBe(1);
    expect(byRoom(chips, 'b')?.leader?.from).toEqual({ x: 110, y: 100 });
  });

  it('leads to the next anchor of a room when a chip covers the first', () => {
    const chips = layoutChips(
      [
        chip('a', [{ x: 100, y: 100 }]),
        chip(
          'b',
          [],
          [
            { x: 105, y: 100 },
            { x: 250, y: 220 },
          ],
        ),
      ],
      { bounds: BOUNDS },
    );
    expect(byRoom(chips, 'b')?.leader?.from).toEqual({ x: 250, y: 220 });
  });

  it('lays a crowd out without overlaps, inside the bounds, no chip over a leader’s end', () => {
    // Twelve small rooms close together in the middle of the view, none able to carry its chip.
    const requests = Array.from({ length: 12 }, (_, i) =>
      chip(`r${String(i)}`, [], [{ x: 170 + (i % 4) * 20, y: 130 + Math.floor(i / 4) * 20 }]),
    );
    const chips = layoutChips(requests, { bounds: BOUNDS });
    expect(chips).toHaveLength(12);
    expectNoOverlaps(chips);
    for (const c of chips) {
      expect(c.box.left >= 0 && c.box.top >= 0 && c.box.right <= 400 && c.box.bottom <= 300).toBe(
        true,
      );
      for (const other of chips) {
        if (other.leader === null) continue;
        const from = other.leader.from;
        const covers =
          from.x >= c.box.left &&
          from.x <= c.box.right &&
          from.y >= c.box.top &&
          from.y <= c.box.bottom;
        expect(covers, `${c.room} over the end of ${other.room}'s leader`).toBe(false);
      }
    }
  });

  it('keeps the most important rooms when space runs out, dropping the last ones', () => {
    // Nine rooms led to one point of a small view: it has room for a few chips round it only.
    const bounds: ScreenBox = { left: 0, top: 0, right: 190, bottom: 100 };
    const order = Array.from({ length: 9 }, (_, i) => `r${String(i)}`);
    const requests = order.map((room) => chip(room, [], [{ x: 95, y: 50 }]));
    const chips = layoutChips(requests, { bounds });
    expect(chips.length).toBeGreaterThan(2);
    expect(chips.length).toBeLessThan(9);
    expect(chips.map((c) => c.room)).toEqual(order.slice(0, chips.length));
    expectNoOverlaps(chips);
  });

  it('leaves a room still to come a free anchor, leading a chip away from it instead', () => {
    // The living room's only place would cover every seen point of the bedroom (a small room
    // behind it on screen, too small for a chip on it): the living room's chip is led to its
    // own floor, and the bedroom keeps a spot of its own.
    const living = chip('living', [{ x: 205, y: 150 }], [{ x: 205, y: 90 }]);
    const bedroom = chip(
      'bedroom',
      [],
      [
        { x: 195, y: 150 },
        { x: 215, y: 152 },
      ],
    );
    const chips = layoutChips([living, bedroom], { bounds: BOUNDS });
    expect(chips.map((c) => c.room).sort()).toEqual(['bedroom', 'living']);
    expectNoOverlaps(chips);
    expect(byRoom(chips, 'living')?.leader?.from).toEqual({ x: 205, y: 90 });
    const led = byRoom(chips, 'bedroom');
    expect(bedroom.anchors).toContainEqual(led?.leader?.from);
  });

  it('takes any free place when nothing kinder is left', () => {
    // The same living room without a floor of its own in view: it sits on its place, and the
    // bedroom, none of whose points is left, goes without.
    const living = chip('living', [{ x: 205, y: 150 }]);
    const bedroom = chip('bedroom', [], [{ x: 195, y: 150 }]);
    const chips = layoutChips([living, bedroom], { bounds: BOUNDS });
    expect(chips.map((c) => c.room)).toEqual(['living']);
    expect(byRoom(chips, 'living')?.place).toBe(0);
  });

  it('tries again with the rooms left out first when that labels more rooms', () => {
    // A cramped view: the first room's chip in the middle leaves no spot for the other two;
    // the other two first leave none for it. Two labelled rooms beat one.
    const bounds: ScreenBox = { left: 0, top: 0, right: 160, bottom: 80 };
    const requests = [
      chip('a', [{ x: 73, y: 37 }], [{ x: 18, y: 50 }]),
      chip('b', [], [{ x: 97, y: 74 }]),
      chip('c', [{ x: 94, y: 28 }], [{ x: 82, y: 57 }]),
    ];
    const chips = layoutChips(requests, { bounds });
    expect(chips.map((c) => c.room).sort()).toEqual(['b', 'c']);
    expectNoOverlaps(chips);
  });

  it('shows no chip for a room with neither a usable place nor an anchor', () => {
    expect(layoutChips([chip('hidden', [], [])], { bounds: BOUNDS })).toEqual([]);
  });
});

describe('chip geometry', () => {
  it('tells crossing segments from touching and parallel ones', () => {
    const p = (x: number, y: number): ScreenPoint => ({ x, y });
    expect(segmentsCross(p(0, 0), p(10, 10), p(0, 10), p(10, 0))).toBe(true);
    expect(segmentsCross(p(0, 0), p(10, 0), p(0, 5), p(10, 5))).toBe(false);
    expect(segmentsCross(p(0, 0), p(10, 0), p(10, 0), p(10, 10))).toBe(false);
  });

  it('tells a segment through a box from one that passes by or grazes it', () => {
    const box = boxAround({ x: 50, y: 50 }, 20, 20);
    expect(segmentCrossesBox({ x: 0, y: 50 }, { x: 100, y: 50 }, box)).toBe(true);
    expect(segmentCrossesBox({ x: 0, y: 0 }, { x: 100, y: 0 }, box)).toBe(false);
    expect(segmentCrossesBox({ x: 0, y: 40 }, { x: 100, y: 40 }, box)).toBe(false);
    expect(segmentCrossesBox({ x: 0, y: 50 }, { x: 30, y: 50 }, box)).toBe(false);
  });

  it('measures a room on screen and says when a chip may sit on it', () => {
    const square = [
      { x: 0, y: 0 },
      { x: 100, y: 0 },
      { x: 100, y: 50 },
      { x: 0, y: 50 },
    ];
    expect(screenArea(square)).toBe(5000);
    expect(screenArea([...square].reverse())).toBe(5000);
    expect(chipFitsRoom(50, 40, 5000)).toBe(2000 <= MAX_ROOM_COVER * 5000);
    expect(chipFitsRoom(60, 30, 2000)).toBe(false);
    expect(chipFitsRoom(40, 20, 5000)).toBe(true);
  });

  it('finds floor anchors inside the outline, middle first', () => {
    // An L: 4 × 4 m with the top right 2 × 2 m cut away.
    const polygon: [number, number][] = [
      [0, 0],
      [4, 0],
      [4, 2],
      [2, 2],
      [2, 4],
      [0, 4],
    ];
    const anchors = floorAnchors(polygon, 3, 0.4, 0.35);
    expect(anchors.length).toBeGreaterThan(10);
    for (const [x, y, z] of anchors) {
      expect(y).toBe(3);
      for (const [dx, dy] of [
        [0, 0],
        [0.35, 0],
        [-0.35, 0],
        [0, 0.35],
        [0, -0.35],
      ] as const) {
        expect(pointInPolygon(x + dx, -z + dy, polygon)).toBe(true);
      }
    }
    // The first lies nearer the middle of the floor than the last.
    const first = anchors[0] ?? [0, 0, 0];
    const last = anchors[anchors.length - 1] ?? [0, 0, 0];
    const toMiddle = (p: readonly number[]): number =>
      Math.hypot((p[0] ?? 0) - 1.5, -(p[2] ?? 0) - 1.5);
    expect(toMiddle(first)).toBeLessThan(toMiddle(last));
    // A room too narrow for the inset still has its middle.
    expect(
      floorAnchors(
        [
          [0, 0],
          [0.5, 0],
          [0.5, 3],
          [0, 3],
        ],
        0,
      ),
    ).toEqual([[0.25, 0, -1.5]]);
  });
});
