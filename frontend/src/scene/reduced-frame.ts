/**
 * Frames at reduced resolution while the view moves. Software WebGL (and a weak phone GPU)
 * spends a frame's time mostly on its pixels, so while the camera moves (a drag, the controls'
 * damping, a flight to a view) the card draws the scene into a smaller target, at most
 * MOVING_PIXELS pixels, and stretches it over the canvas with linear filtering; once the view
 * holds still the full-resolution still frame follows (still-frame.ts). The target takes the
 * canvas's encoding and the still frame's multisampling: its frames are antialiased too, and
 * they draw with the very pipeline the still frame does. A software renderer (SwiftShader)
 * compiles its pixel routines anew for every kind of target it first draws into, for every
 * program: a target of its own kind would freeze the first frame of the first drag for half a
 * second and more.
 */
import { type Camera, LinearFilter, type Scene, type WebGLRenderer } from 'three';

import { CanvasCopy, type CanvasEncodedTarget, canvasEncodedTarget } from './still-frame.js';

/** The largest number of pixels a moving frame draws (about 560 × 360). */
export const MOVING_PIXELS = 200_000;
/** The smallest share of the canvas's width (and height) a moving frame draws. */
export const MIN_MOVING_SCALE = 0.35;
/** Above this share a frame is drawn straight to the canvas (the copy would cost more). */
const FULL_SCALE = 0.85;

/** The share of the canvas's width and height a moving frame is drawn at (1: full size). */
export function movingScale(width: number, height: number, budget = MOVING_PIXELS): number {
  const pixels = width * height;
  if (pixels <= 0) return 1;
  const scale = Math.max(MIN_MOVING_SCALE, Math.min(1, Math.sqrt(budget / pixels)));
  return scale > FULL_SCALE ? 1 : scale;
}

export class ReducedFrame {
  private target: CanvasEncodedTarget | undefined;
  private readonly copy: CanvasCopy;
  /** The size of the last frame drawn (device pixels): the canvas's, or the reduced target's. */
  lastSize: { width: number; height: number } = { width: 0, height: 0 };

  constructor(
    private readonly renderer: WebGLRenderer,
    /** Samples per pixel: the still frame's (see the module's comment). */
    private readonly samples: number,
  ) {
    this.copy = new CanvasCopy(renderer);
  }

  /** Draws `scene` at reduced resolution over the canvas (straight to it when small enough). */
  draw(scene: Scene, camera: Camera): void {
    const renderer = this.renderer;
    const width = renderer.domElement.width;
    const height = renderer.domElement.height;
    const scale = movingScale(width, height);
    if (scale >= 1) {
      renderer.render(scene, camera);
      this.lastSize = { width, height };
      return;
    }
    const w = Math.max(1, Math.floor(width * scale));
    const h = Math.max(1, Math.floor(height * scale));
    let target = this.target;
    if (target === undefined) {
      target = canvasEncodedTarget(w, h, this.samples, LinearFilter);
      this.target = target;
    } else if (target.width !== w || target.height !== h) {
      target.setSize(w, h);
    }
    this.copy.drawThrough(target, scene, camera);
    this.lastSize = { width: w, height: h };
  }

  dispose(): void {
    this.target?.dispose();
    this.target = undefined;
    this.copy.dispose();
  }
}
