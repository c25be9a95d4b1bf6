/**
 * Frames at reduced resolution while the view moves. Software WebGL (and a weak phone GPU)
 * spends a frame's time mostly on its pixels, so while the camera moves (a drag, the controls'
 * damping, a flight to a view) the card draws the scene at most `movingBudget` pixels: the canvas's
 * drawing buffer itself shrinks (its CSS size stays; the browser stretches it, with filtering,
 * when it composites the page), so neither the drawing, the canvas's hand-over to the compositor
 * nor anything else pays for the full size. Once the view holds still the drawing buffer gets its
 * full size back and the full-resolution still frame follows (still-frame.ts).
 *
 * The scene is drawn into a target of the canvas's encoding without multisampling, then copied
 * to the canvas: multisampling would cost a moving frame about as much as its fewer pixels save.
 * A software renderer (SwiftShader) compiles its pixel routines anew for every kind of target it
 * first draws into, for every program, which froze the first frame of the first drag for half a
 * second and more; so every still frame is followed by a draw of the scene into a tiny target of
 * the moving frames' kind (`warm`), which compiles what a moving frame will need while the view
 * rests.
 */
import { type Camera, NearestFilter, type Scene, Vector2, type WebGLRenderer } from 'three';

import { CanvasCopy, type CanvasEncodedTarget, canvasEncodedTarget } from './still-frame.js';

/** The largest number of pixels a moving frame draws on a screen of device scale 1 (about 560 × 360). */
export const MOVING_PIXELS = 200_000;

/**
 * The pixels a moving frame may draw at a device scale: MOVING_PIXELS at scale 1, half of it at
 * scale 2 and over (a phone's). On a dense screen the browser's compositor already moves four
 * times the pixels for the page around the card; on software WebGL the two share one budget.
 * Measured on the phone profile (390 × 844 at scale 2, surfaces mode): 14.4 frames/s with the
 * full budget, 22.7 with half.
 */
export function movingBudget(pixelRatio: number): number {
  return MOVING_PIXELS / Math.min(2, Math.max(1, pixelRatio));
}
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

/** Edge (pixels) of the target `warm` draws into: the routines compile, hardly a pixel is drawn. */
const WARM_SIZE = 4;

export class ReducedFrame {
  private target: CanvasEncodedTarget | undefined;
  private warmTarget: CanvasEncodedTarget | undefined;
  private readonly copy: CanvasCopy;
  /** The renderer's own pixel ratio (the full size), restored once the view rests. */
  private readonly fullRatio: number;
  /** The size of the last frame drawn (device pixels): the canvas's, or the reduced target's. */
  lastSize: { width: number; height: number } = { width: 0, height: 0 };

  constructor(private readonly renderer: WebGLRenderer) {
    this.copy = new CanvasCopy(renderer);
    this.fullRatio = renderer.getPixelRatio();
  }

  /** Draws `scene` at reduced resolution (straight at full size when small enough). */
  draw(scene: Scene, camera: Camera): void {
    const renderer = this.renderer;
    const css = renderer.getSize(new Vector2());
    const scale = movingScale(
      Math.floor(css.x * this.fullRatio),
      Math.floor(css.y * this.fullRatio),
      movingBudget(this.fullRatio),
    );
    if (scale >= 1) {
      this.restore();
      renderer.render(scene, camera);
      this.lastSize = { width: renderer.domElement.width, height: renderer.domElement.height };
      return;
    }
    // Floors of the scaled size: never over the budget.
    const ratio = this.fullRatio * scale;
    if (renderer.getPixelRatio() !== ratio) renderer.setPixelRatio(ratio);
    const width = Math.max(1, renderer.domElement.width);
    const height = Math.max(1, renderer.domElement.height);
    let target = this.target;
    if (target === undefined) {
      target = canvasEncodedTarget(width, height, 0, NearestFilter);
      this.target = target;
    } else if (target.width !== width || target.height !== height) {
      target.setSize(width, height);
    }
    this.copy.drawThrough(target, scene, camera);
    this.lastSize = { width, height };
  }

  /**
   * Draws `scene` into a tiny target of the moving frames' kind and nowhere else: whatever a
   * moving frame of this scene needs compiled is compiled now (see the module's comment).
   */
  warm(scene: Scene, camera: Camera): void {
    const renderer = this.renderer;
    this.warmTarget ??= canvasEncodedTarget(WARM_SIZE, WARM_SIZE, 0, NearestFilter);
    const previous = renderer.getRenderTarget();
    renderer.setRenderTarget(this.warmTarget);
    renderer.render(scene, camera);
    renderer.setRenderTarget(previous);
  }

  /** Gives the canvas its full size back (before a full-size frame). */
  restore(): void {
    if (this.renderer.getPixelRatio() !== this.fullRatio) {
      this.renderer.setPixelRatio(this.fullRatio);
    }
  }

  dispose(): void {
    this.target?.dispose();
    this.target = undefined;
    this.warmTarget?.dispose();
    this.warmTarget = undefined;
    this.copy.dispose();
  }
}
