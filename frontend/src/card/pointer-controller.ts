/**
 * The pointer on the card's canvas: hovering lights a room up, a tap (a press that moves less
 * than a few pixels; more is a drag of the view) opens the room's more-info dialog, or in
 * surfaces mode the value bubble at the tapped point. The bubble opens on a side of the point
 * where it leaves its room's chip free (else that chip is hidden while it shows), and closes on
 * Escape and on a press outside the card. A Lit controller: the host renders `bubble` and is
 * updated when it changes.
 */
import type { ReactiveController, ReactiveControllerHost } from 'lit';

import { placeBubble, type PointBubble } from '../point-value.js';
import type { HomeScene } from '../scene/home-scene.js';

/** A press that moves less than this (CSS px) is a tap, not a drag. */
const TAP_SLOP_PX = 6;

/** The parts of the scene the pointer reads. */
export type PointerScene = Pick<
  HomeScene,
  | 'canvas'
  | 'roomAt'
  | 'surfacePointAt'
  | 'surfaceValue'
  | 'setHighlight'
  | 'labelLayout'
  | 'hideLabel'
>;

export interface PointerTarget {
  scene(): PointerScene | undefined;
  /** Whether a tap reads the value at the point (surfaces mode) instead of opening the room. */
  readsPoints(): boolean;
  /** The entity of a room's value of the shown quantity, for its more-info dialog. */
  entityOf(room: string): string | undefined;
  roomName(room: string): string;
  /** A value as the labels show it; undefined while there is no scale. */
  format(value: number | null): string | undefined;
  requestRender(): void;
}

export class PointerController implements ReactiveController {
  /** Surfaces mode: the value bubble at the last tapped point. */
  bubble: PointBubble | undefined;
  private canvas: HTMLCanvasElement | undefined;
  private pointerDown: { x: number; y: number; id: number } | undefined;
  private hoverPoint: { x: number; y: number } | null = null;
  private hoverRequest: number | undefined;

  constructor(
    private readonly host: ReactiveControllerHost & HTMLElement,
    private readonly target: PointerTarget,
  ) {
    host.addController(this);
  }

  hostConnected(): void {
    document.addEventListener('keydown', this.onKeyDown);
    document.addEventListener('pointerdown', this.onDocumentPointerDown);
  }

  hostDisconnected(): void {
    document.removeEventListener('keydown', this.onKeyDown);
    document.removeEventListener('pointerdown', this.onDocumentPointerDown);
  }

  /** Listens to the pointer on a new scene's canvas. */
  attach(canvas: HTMLCanvasElement): void {
    this.detach();
    this.canvas = canvas;
    canvas.addEventListener('pointerdown', this.onPointerDown);
    canvas.addEventListener('pointerup', this.onPointerUp);
    canvas.addEventListener('pointermove', this.onPointerMove);
    canvas.addEventListener('pointerleave', this.onPointerLeave);
  }

  /** Stops listening (the scene is torn down) and forgets the bubble. */
  detach(): void {
    const canvas = this.canvas;
    if (canvas !== undefined) {
      canvas.removeEventListener('pointerdown', this.onPointerDown);
      canvas.removeEventListener('pointerup', this.onPointerUp);
      canvas.removeEventListener('pointermove', this.onPointerMove);
      canvas.removeEventListener('pointerleave', this.onPointerLeave);
    }
    this.canvas = undefined;
    if (this.hoverRequest !== undefined) cancelAnimationFrame(this.hoverRequest);
    this.hoverRequest = undefined;
    this.pointerDown = undefined;
    this.setBubble(undefined);
  }

  readonly closeBubble = (): void => {
    this.setBubble(undefined);
  };

  /** The bubble's value from the scene's current values (after a tap and on every update). */
  refreshBubble(): void {
    const bubble = this.bubble;
    const scene = this.target.scene();
    if (bubble === undefined || scene === undefined) return;
    const text = this.target.format(scene.surfaceValue(bubble.samplePoint));
    if (text !== undefined && text !== bubble.value) this.setBubble({ ...bubble, value: text });
  }

  /** Opens the room's more-info dialog from the bubble's Details button. */
  readonly showDetails = (): void => {
    const entityId = this.bubble?.entityId;
    if (entityId !== undefined) this.moreInfo(entityId);
  };

  /** Places the open bubble anew (the chips were laid out again). */
  placeBubble(): void {
    const bubble = this.bubble;
    if (bubble !== undefined) this.setBubble({ ...bubble });
  }

  private setBubble(bubble: PointBubble | undefined): void {
    if (bubble === this.bubble) return;
    const scene = this.target.scene();
    this.bubble = bubble === undefined || scene === undefined ? bubble : placed(bubble, scene);
    // The chip of the bubble's room is hidden only while no side of the point leaves it free.
    const hidden = this.bubble?.placement?.hidesChip === true ? this.bubble.room : null;
    if (scene?.hideLabel(hidden) === true) this.target.requestRender();
    this.host.requestUpdate();
  }

  private moreInfo(entityId: string): void {
    this.host.dispatchEvent(
      new CustomEvent('hass-more-info', { detail: { entityId }, bubbles: true, composed: true }),
    );
  }

  /** Opens the value bubble at a canvas point, or closes it when no surface is there. */
  private openBubble(scene: PointerScene, x: number, y: number): void {
    const point = scene.surfacePointAt(x, y);
    if (point === null) {
      this.closeBubble();
      return;
    }
    this.setBubble({
      x,
      y,
      point: point.point,
      samplePoint: point.samplePoint,
      room: point.room,
      roomName: this.target.roomName(point.room),
      value: '',
      entityId: this.target.entityOf(point.room),
    });
    this.refreshBubble();
  }

  private readonly onPointerDown = (event: PointerEvent): void => {
    this.pointerDown = { x: event.clientX, y: event.clientY, id: event.pointerId };
  };

  private readonly onPointerUp = (event: PointerEvent): void => {
    const down = this.pointerDown;
    this.pointerDown = undefined;
    if (down?.id !== event.pointerId) return;
    if (Math.hypot(event.clientX - down.x, event.clientY - down.y) > TAP_SLOP_PX) return;
    const scene = this.target.scene();
    if (scene === undefined) return;
    const rect = scene.canvas.getBoundingClientRect();
    const x = event.clientX - rect.left;
    const y = event.clientY - rect.top;
    if (this.target.readsPoints()) {
      // Surfaces mode: a tap reads the interpolated value there; the bubble leads to the room.
      this.openBubble(scene, x, y);
      return;
    }
    const room = scene.roomAt(x, y);
    const entityId = room === null ? undefined : this.target.entityOf(room);
    if (entityId !== undefined) this.moreInfo(entityId);
  };

  private readonly onPointerMove = (event: PointerEvent): void => {
    if (event.pointerType !== 'mouse' || event.buttons !== 0) return;
    const rect = (event.currentTarget as HTMLElement).getBoundingClientRect();
    this.hoverPoint = { x: event.clientX - rect.left, y: event.clientY - rect.top };
    this.hoverRequest ??= requestAnimationFrame(() => {
      this.hoverRequest = undefined;
      this.updateHover();
    });
  };

  private readonly onPointerLeave = (): void => {
    this.hoverPoint = null;
    this.updateHover();
  };

  private updateHover(): void {
    const scene = this.target.scene();
    if (scene === undefined) return;
    const point = this.hoverPoint;
    const room = point === null ? null : scene.roomAt(point.x, point.y);
    if (scene.setHighlight(room)) this.target.requestRender();
    scene.canvas.style.cursor = room === null ? '' : 'pointer';
  }

  private readonly onKeyDown = (event: KeyboardEvent): void => {
    if (event.key === 'Escape') this.closeBubble();
  };

  /** A press anywhere outside the card closes the bubble. */
  private readonly onDocumentPointerDown = (event: PointerEvent): void => {
    if (this.bubble !== undefined && !event.composedPath().includes(this.host)) this.closeBubble();
  };
}

/** The bubble on the side of its point that covers its room's chip least (see `placeBubble`). */
function placed(bubble: PointBubble, scene: PointerScene): PointBubble {
  const chips = scene.labelLayout();
  const own = chips.find((chip) => chip.room === bubble.room)?.box;
  const others = chips.filter((chip) => chip.room !== bubble.room).map((chip) => chip.box);
  const stage = { width: scene.canvas.clientWidth, height: scene.canvas.clientHeight };
  return { ...bubble, placement: placeBubble(bubble, stage, own, others) };
}
