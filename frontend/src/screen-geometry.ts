/**
 * Boxes, points and segments on the canvas, in CSS pixels from its top left: what the label
 * layout measures with. Pure functions, no three.js.
 */

/** A label's box on screen, in pixels. */
export interface ScreenBox {
  left: number;
  top: number;
  right: number;
  bottom: number;
}

/** A point on the canvas, in CSS pixels from its top left. */
export interface ScreenPoint {
  x: number;
  y: number;
}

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

/** Whether a point lies in a box, or within `margin` of it. */
export function boxContains(box: ScreenBox, p: ScreenPoint, margin = 0): boolean {
  return (
    p.x >= box.left - margin &&
    p.x <= box.right + margin &&
    p.y >= box.top - margin &&
    p.y <= box.bottom + margin
  );
}

/** Whether a box lies wholly within `bounds`. */
export function boxInside(box: ScreenBox, bounds: ScreenBox): boolean {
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
