/**
 * When the card draws: one frame on demand, in the next animation frame (or at once), and only
 * while the card is on screen in a visible page and its WebGL context is there; a frame asked
 * for meanwhile waits until it can be drawn. Also follows the stage's size (a resized canvas is
 * drawn again at once). A Lit controller: it follows the page's visibility while its host is
 * connected.
 */
import type { ReactiveController, ReactiveControllerHost } from 'lit';

export interface RenderTarget {
  /** Whether there is something to draw (a scene) and it may be drawn (a live context). */
  ready(): boolean;
  /** Draws one frame; true while the view is still settling (another frame is due). */
  draw(): boolean;
  /** The card came on screen or its page became visible (animations may resume). */
  shown(): void;
  /** The stage has a new size (CSS px); true when the canvas changed with it. */
  resized(width: number, height: number): boolean;
  /** The browser took the WebGL context away. */
  lost(): void;
  /** The browser gave it back; true when there is a scene to draw again. */
  restored(): boolean;
}

export class RenderScheduler implements ReactiveController {
  private onScreen = false;
  private pending = false;
  private frameRequest: number | undefined;
  private intersectionObserver: IntersectionObserver | undefined;
  private resizeObserver: ResizeObserver | undefined;
  private canvas: HTMLCanvasElement | undefined;

  constructor(
    private readonly host: ReactiveControllerHost & HTMLElement,
    private readonly target: RenderTarget,
  ) {
    host.addController(this);
  }

  hostConnected(): void {
    document.addEventListener('visibilitychange', this.onVisibilityChange);
  }

  hostDisconnected(): void {
    document.removeEventListener('visibilitychange', this.onVisibilityChange);
  }

  /** Whether frames may be drawn now: on screen, in a visible page. */
  canDraw(): boolean {
    return this.onScreen && document.visibilityState === 'visible';
  }

  /** Draws a scene's canvas in `stage`: watches its size, whether it is on screen, its context. */
  observe(stage: HTMLElement, canvas: HTMLCanvasElement): void {
    this.reset();
    this.canvas = canvas;
    canvas.addEventListener('webglcontextlost', this.onContextLost);
    canvas.addEventListener('webglcontextrestored', this.onContextRestored);
    this.resizeObserver = new ResizeObserver(() => {
      // Resizing clears the canvas; drawing right away (resize observers run before paint)
      // avoids showing one empty frame.
      if (this.target.resized(stage.clientWidth, stage.clientHeight)) this.request(true);
    });
    this.resizeObserver.observe(stage);
    this.intersectionObserver = new IntersectionObserver((entries) => {
      this.onScreen = entries.some((entry) => entry.isIntersecting);
      if (!this.onScreen) return;
      this.target.shown();
      if (this.pending) this.request();
    });
    this.intersectionObserver.observe(stage);
  }

  /**
   * Asks for one frame: in the next animation frame, or at once when `now` is set. Frames for a
   * card that is off screen or in a hidden tab wait until it shows again.
   */
  request(now = false): void {
    this.pending = true;
    if (!this.canDraw() || !this.target.ready()) return;
    if (now) {
      this.drawFrame();
      return;
    }
    this.frameRequest ??= requestAnimationFrame(() => {
      this.frameRequest = undefined;
      this.drawFrame();
    });
  }

  /** Forgets the stage, the canvas and any frame asked for (the scene is torn down). */
  reset(): void {
    this.canvas?.removeEventListener('webglcontextlost', this.onContextLost);
    this.canvas?.removeEventListener('webglcontextrestored', this.onContextRestored);
    this.canvas = undefined;
    this.resizeObserver?.disconnect();
    this.resizeObserver = undefined;
    this.intersectionObserver?.disconnect();
    this.intersectionObserver = undefined;
    if (this.frameRequest !== undefined) cancelAnimationFrame(this.frameRequest);
    this.frameRequest = undefined;
    this.pending = false;
    this.onScreen = false;
  }

  private drawFrame(): void {
    if (!this.pending || !this.target.ready()) return;
    this.pending = false;
    const settling = this.target.draw();
    this.host.dispatchEvent(new Event('roomcanvas-rendered'));
    // Orbit damping: keep drawing until the view comes to rest, then stop.
    if (settling) this.request();
  }

  private readonly onContextLost = (event: Event): void => {
    event.preventDefault();
    this.target.lost();
  };

  private readonly onContextRestored = (): void => {
    if (this.target.restored()) this.request();
  };

  private readonly onVisibilityChange = (): void => {
    if (document.visibilityState !== 'visible') return;
    this.target.shown();
    if (this.pending) this.request();
  };
}
