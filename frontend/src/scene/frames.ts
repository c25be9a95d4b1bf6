/**
 * How the scene's frames are drawn: antialiased once the view holds still (still-frame.ts), at
 * reduced resolution while it moves (reduced-frame.ts), or straight to the canvas (`plain`: the
 * volume view, whose march has a fast image of its own, and playback). The first frame at rest,
 * and the first in colour, come reduced first: on a software renderer the first frames through
 * a pipeline cost most, and fewer pixels show the home sooner; the still frame follows in the
 * next animation frame.
 */
import type { Camera, Scene, WebGLRenderer } from 'three';

import { markFirstColouredFrame } from './first-frame.js';
import { ReducedFrame } from './reduced-frame.js';
import { StillFrame } from './still-frame.js';

/** How a frame is drawn: antialiased once still, reduced while moving, or plain. */
export type FrameKind = 'still' | 'reduced' | 'plain';

/** How a frame was drawn: its kind, its size (device pixels) and samples per pixel, and whether
 * the moving frames' pipeline was warmed after it (see reduced-frame.ts). */
export interface DrawnFrame {
  kind: FrameKind;
  width: number;
  height: number;
  samples: number;
  warmed: boolean;
}

/** What decides how the next frame is drawn. */
export interface FrameState {
  /** The view holds still, the volume view has converged, and antialiasing is wanted. */
  still: boolean;
  /** The camera moves. */
  moving: boolean;
  /** The volume view draws its own fast image while moving (no reduced frames then). */
  ownFastImage: boolean;
  /** Values in the scale's colours were handed over (see first-frame.ts). */
  coloured: boolean;
}

export class Frames {
  /** Draws the antialiased frame once the view holds still. */
  private readonly still: StillFrame;
  /** Draws the frames of a moving view at reduced resolution. */
  private readonly reduced: ReducedFrame;
  private lastKind: FrameKind = 'plain';
  private lastWarmed = false;
  private lastAntialiased = false;
  /** Whether the next frame at rest is drawn at reduced resolution first. */
  private preview = true;

  /** `prepare` runs before every frame (the ground shadow's bake when due). */
  constructor(
    private readonly renderer: WebGLRenderer,
    private readonly prepare: () => void,
  ) {
    this.still = new StillFrame(renderer);
    this.reduced = new ReducedFrame(renderer);
  }

  /** The next frame at rest comes at reduced resolution first (the home's first colours). */
  previewNext(): void {
    this.preview = true;
  }

  /** Draws the next frame; returns whether one more is due (the still one after a preview). */
  next(scene: Scene, camera: Camera, state: FrameState): boolean {
    const preview = state.still && this.preview && !state.ownFastImage;
    if (preview) this.preview = false;
    const kind: FrameKind = preview
      ? 'reduced'
      : state.still
        ? 'still'
        : state.moving && !state.ownFastImage
          ? 'reduced'
          : 'plain';
    this.draw(scene, camera, kind);
    this.lastAntialiased = kind === 'still';
    if (state.coloured) markFirstColouredFrame();
    return preview;
  }

  /** Draws the scene the given way. */
  draw(scene: Scene, camera: Camera, kind: FrameKind): void {
    this.prepare();
    if (kind === 'reduced') {
      this.reduced.draw(scene, camera);
    } else {
      this.reduced.restore();
      if (kind === 'still') {
        this.still.draw(scene, camera);
        this.reduced.warm(scene, camera);
      } else this.renderer.render(scene, camera);
    }
    this.lastKind = kind;
    this.lastWarmed = kind === 'still';
  }

  /** Whether the last frame `next()` drew was the antialiased still frame. */
  get antialiased(): boolean {
    return this.lastAntialiased;
  }

  /** How the last frame was drawn. */
  get lastFrame(): DrawnFrame {
    const kind = this.lastKind;
    const warmed = this.lastWarmed;
    if (kind === 'reduced') return { kind, ...this.reduced.lastSize, samples: 0, warmed };
    const canvas = this.renderer.domElement;
    const samples = kind === 'still' ? this.still.sampleCount : 0;
    return { kind, width: canvas.width, height: canvas.height, samples, warmed };
  }

  dispose(): void {
    this.still.dispose();
    this.reduced.dispose();
  }
}
