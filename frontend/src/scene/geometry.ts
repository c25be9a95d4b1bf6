/**
 * Plain geometry the scene's parts share: plan polygons, canvas and device coordinates, room
 * slots and the camera's depth range. No three.js here, so the tests and the card may use it.
 */

/** A plan polygon: (x, y) points in metres, bundle plan axes. */
export type Polygon = readonly (readonly [number, number])[];

/** Whether a plan point lies inside a polygon (even-odd rule). */
export function pointInPolygon(x: number, y: number, polygon: Polygon): boolean {
  let inside = false;
  for (let i = 0, j = polygon.length - 1; i < polygon.length; j = i, i += 1) {
    const [xi, yi] = polygon[i] ?? [0, 0];
    const [xj, yj] = polygon[j] ?? [0, 0];
    if (yi > y !== yj > y && x < ((xj - xi) * (y - yi)) / (yj - yi) + xi) inside = !inside;
  }
  return inside;
}

/** Area of a plan polygon (m²). */
export function polygonArea(polygon: Polygon): number {
  let twice = 0;
  for (let i = 0; i < polygon.length; i += 1) {
    const [x0, y0] = polygon[i] ?? [0, 0];
    const [x1, y1] = polygon[(i + 1) % polygon.length] ?? [0, 0];
    twice += x0 * y1 - x1 * y0;
  }
  return Math.abs(twice) / 2;
}

/** A canvas point (CSS px from its top left) in normalised device coordinates (-1..1, y up). */
export function canvasToNdc(
  x: number,
  y: number,
  width: number,
  height: number,
): { x: number; y: number } {
  return { x: (x / width) * 2 - 1, y: 1 - (y / height) * 2 };
}

/** A point in normalised device coordinates on the canvas, in CSS px from its top left. */
export function ndcToCanvas(
  x: number,
  y: number,
  width: number,
  height: number,
): { x: number; y: number } {
  return { x: ((x + 1) / 2) * width, y: ((1 - y) / 2) * height };
}

/** The room whose slot in the shaders' colour table is `slot`, or null (-1: no room). */
export function roomOfSlot(slots: ReadonlyMap<string, number>, slot: number): string | null {
  for (const [room, roomSlot] of slots) if (roomSlot === slot) return room;
  return null;
}

/**
 * The camera's near and far planes at `distance` from the home's centre, for a home of
 * `radius`: near as far out as keeps the whole home in front, far beyond the far ground.
 */
export function depthRange(distance: number, radius: number): { near: number; far: number } {
  return { near: Math.max(0.05, distance - radius * 4), far: distance + radius * 8 };
}
