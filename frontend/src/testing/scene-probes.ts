/**
 * What the browser tests and the render benchmark read of a live scene: positions on screen,
 * surfaces under canvas points, timed frames and GPU bookkeeping. The card itself never needs
 * these; they take the scene as first argument and read its parts.
 *
 * Besides types only the scene's plain geometry is imported (the scene's own parts do the
 * work), so this module never pulls three.js or the scene's code into a bundle of its own.
 */
import type { Vec3 } from '../home.js';
import type { LabelPlace } from '../label-placement.js';
import { pointInPolygon } from '../scene/geometry.js';
import type { FrameKind } from '../scene/frames.js';
import type { HomeScene, LabelLayout } from '../scene/home-scene.js';
import type { VolumeProgress } from '../scene/volume-pass.js';

/** Live GPU objects: geometries, textures and shader programs. */
export interface GpuMemory {
  geometries: number;
  textures: number;
  programs: number;
}

/** The drawn sun: unit vector towards it (bundle axes), light intensity, elevation (°). */
export interface SunState {
  towardsSun: Vec3;
  intensity: number;
  elevation: number;
}

/** Where a point (bundle axes) appears on the canvas, in CSS pixels from its top left. */
export function project(scene: HomeScene, point: Vec3): { x: number; y: number; visible: boolean } {
  return scene.rig.toCanvas(point);
}

/**
 * Points on a room's floor that the camera sees directly (not behind a remaining wall, inside
 * the view), on a grid `step` metres apart, at least `inset` metres from the room's outline.
 */
export function visibleFloorPoints(
  scene: HomeScene,
  room: string,
  step = 0.35,
  inset = 0.4,
): Vec3[] {
  const bundle = scene.model?.bundle;
  const picking = scene.picking;
  const info = bundle?.rooms.find((r) => r.id === room);
  const level = bundle?.levels.find((l) => l.id === info?.level);
  if (picking === undefined || info === undefined || level === undefined) return [];
  const xs = info.polygon.map((p) => p[0]);
  const ys = info.polygon.map((p) => p[1]);
  const points: Vec3[] = [];
  for (let x = Math.min(...xs) + inset; x <= Math.max(...xs) - inset; x += step) {
    for (let y = Math.min(...ys) + inset; y <= Math.max(...ys) - inset; y += step) {
      const around = [
        [x - inset, y],
        [x + inset, y],
        [x, y - inset],
        [x, y + inset],
        [x, y],
      ] as const;
      if (!around.every(([px, py]) => pointInPolygon(px, py, info.polygon))) continue;
      const point: Vec3 = [x, level.elevation + 0.001, -y];
      const screen = scene.rig.toCanvas(point);
      if (!screen.visible) continue;
      // Seen when the rays through the point's pixel and the pixels around it all end on the
      // floor right there: points at the edge of something in front are left out.
      const seen = [
        [0, 0],
        [-1.5, 0],
        [1.5, 0],
        [0, -1.5],
        [0, 1.5],
      ].every(([dx, dy]) => {
        const hit = picking.surfaceHitAt(screen.x + (dx ?? 0), screen.y + (dy ?? 0));
        return (
          hit?.object.name === 'floor' &&
          Math.abs(hit.point.y - point[1]) < 0.01 &&
          hit.point.distanceTo({ x: point[0], y: point[1], z: point[2] }) < 0.15
        );
      });
      if (seen) points.push(point);
    }
  }
  return points;
}

/** The kind and room of the first drawn surface under a canvas point (CSS px), or null. */
export function surfaceAt(
  scene: HomeScene,
  x: number,
  y: number,
): { kind: string; room: string | null; distance: number; point: Vec3 } | null {
  const picking = scene.picking;
  const hit = picking?.surfaceHitAt(x, y);
  if (picking === undefined || hit === undefined) return null;
  return {
    kind: hit.object.name,
    room: picking.roomOfHit(hit),
    distance: hit.distance,
    point: [hit.point.x, hit.point.y, hit.point.z],
  };
}

/** Draw calls and triangles of the last frame. */
export function frameInfo(scene: HomeScene): { calls: number; triangles: number } {
  const { render } = scene.renderer.info;
  return { calls: render.calls, triangles: render.triangles };
}

/** Live GPU objects, from three.js's own bookkeeping. */
export function memory(scene: HomeScene): GpuMemory {
  const info = scene.renderer.info;
  return {
    geometries: info.memory.geometries,
    textures: info.memory.textures,
    programs: info.programs?.length ?? 0,
  };
}

/** The sun as the scene draws it: the unit vector towards it, the light's intensity, elevation. */
export function sunState(scene: HomeScene): SunState {
  const d = scene.sun.towardsSun;
  return {
    towardsSun: [d.x, d.y, d.z],
    intensity: scene.sun.light.intensity,
    elevation: scene.sun.position.elevation,
  };
}

/** Volume view: how far the image is refined (undefined in other modes). */
export function volumeProgress(scene: HomeScene): VolumeProgress | undefined {
  return scene.volumePass?.progress;
}

/** The labels of the current layout, their places and their boxes on the canvas. */
export function labelLayout(scene: HomeScene): LabelLayout[] {
  return scene.labels?.shown ?? [];
}

/** Every label place the structure offers (wall places lowered below the cut). */
export function labelPlaces(scene: HomeScene): readonly LabelPlace[] {
  return scene.labels?.places ?? [];
}

/** Where the camera is (bundle axes). */
export function cameraPosition(scene: HomeScene): Vec3 {
  const p = scene.rig.camera.position;
  return [p.x, p.y, p.z];
}

/** Turns the view round the vertical axis through its target. Returns whether a render is due. */
export function orbit(scene: HomeScene, degrees: number): boolean {
  const { camera, target } = scene.rig;
  const offset = camera.position.clone().sub(target);
  offset.applyAxisAngle(camera.up.clone().set(0, 1, 0), (degrees * Math.PI) / 180);
  camera.position.copy(target).add(offset);
  camera.lookAt(target);
  scene.rig.controls?.update();
  return true;
}

/** A frame kind, or a flag for the antialiased still frame (true) or a plain one (false). */
function frameKind(kind: FrameKind | boolean): FrameKind {
  if (kind === true) return 'still';
  return kind === false ? 'plain' : kind;
}

/** Draws a frame and waits for the GPU to finish it (a one-pixel read). */
function finishedFrame(scene: HomeScene, draw: () => void): void {
  const gl = scene.renderer.getContext();
  draw();
  gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
}

/**
 * Draws `count` frames back to back, each finished on the GPU, and returns their durations in
 * milliseconds: the frames drawn while the view moves, or with `antialias` the still frame. For
 * the benchmark.
 */
export function timeFrames(
  scene: HomeScene,
  count: number,
  kind: FrameKind | boolean = false,
): number[] {
  const times: number[] = [];
  for (let i = 0; i < count; i += 1) {
    const start = performance.now();
    finishedFrame(scene, () => {
      scene.draw(frameKind(kind));
    });
    times.push(performance.now() - start);
  }
  return times;
}

/**
 * Benchmark: frames of a view that turns by `degrees` per frame (as while dragging), each
 * finished on the GPU, in milliseconds; then the time from a still view to the converged
 * volume image (every refinement frame drawn and finished).
 */
export function timeMotion(
  scene: HomeScene,
  count: number,
  degrees = 0.5,
): { moving: number[]; convergeMs: number; frames: number } {
  const camera = scene.rig.camera;
  const frame = (): boolean => {
    let more = false;
    finishedFrame(scene, () => {
      more = scene.volumePass?.prepare(camera, false) ?? false;
      scene.renderer.render(scene.scene, camera);
    });
    return more;
  };
  const moving: number[] = [];
  for (let i = 0; i < count; i += 1) {
    orbit(scene, degrees);
    const start = performance.now();
    frame();
    moving.push(performance.now() - start);
  }
  const start = performance.now();
  let frames = 0;
  while (frame() && frames < 100) frames += 1;
  return { moving, convergeMs: performance.now() - start, frames: frames + 1 };
}

/**
 * Draws a frame, antialiased (the still frame) or not (a moving frame), and reads it back from
 * the canvas at once: its size in device pixels and its RGBA bytes, rows from the top, as
 * base64 (a long array of numbers takes seconds to hand over from a page).
 */
export function readFrame(
  scene: HomeScene,
  kind: FrameKind | boolean,
): { width: number; height: number; rgba: string } {
  const gl = scene.renderer.getContext();
  scene.draw(frameKind(kind));
  const width = gl.drawingBufferWidth;
  const height = gl.drawingBufferHeight;
  const bottomUp = new Uint8Array(width * height * 4);
  gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, bottomUp);
  const rows = new Uint8Array(bottomUp.length);
  const stride = width * 4;
  for (let y = 0; y < height; y += 1) {
    rows.set(bottomUp.subarray((height - 1 - y) * stride, (height - y) * stride), y * stride);
  }
  let text = '';
  for (let i = 0; i < rows.length; i += 0x8000) {
    text += String.fromCharCode(...rows.subarray(i, i + 0x8000));
  }
  return { width, height, rgba: btoa(text) };
}
