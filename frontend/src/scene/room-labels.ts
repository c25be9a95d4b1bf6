/**
 * The rooms' labels: each drawn on a canvas (name, value, colour swatch) into a sprite, and laid
 * out once the view holds still on the structure's label places (see label-placement.ts).
 */
import {
  CanvasTexture,
  type Color,
  LinearFilter,
  Matrix4,
  type Object3D,
  SRGBColorSpace,
  Sprite,
  SpriteMaterial,
} from 'three';

import type { Vec3 } from '../home.js';
import {
  layoutLabels,
  rankLabelPlaces,
  type LabelPlace,
  type ScreenBox,
} from '../label-placement.js';
import type { CameraRig } from './camera-rig.js';
import type { DepthPass } from './depth-pass.js';
import type { LabelLayout, RoomDisplay } from './scene-types.js';

/** Label sizes in CSS pixels. */
const LABEL_NAME_PX = 13;
const LABEL_VALUE_PX = 15;

interface RoomLabel {
  sprite: Sprite;
  texture: CanvasTexture;
  text: string;
  /** CSS pixel size of the label. */
  width: number;
  height: number;
}

/** The label's colours: its background and its text. */
export interface LabelColours {
  readonly backdrop: Color;
  readonly foreground: Color;
}

export class RoomLabels {
  private readonly labels = new Map<string, RoomLabel>();
  /** The view the labels were laid out for; identity: lay out on the next still frame. */
  private readonly lastView = new Matrix4();
  /** Each room's label place in the current layout (as read from the structure). */
  private readonly currentPlaces = new Map<string, LabelPlace>();
  private boxes: LabelLayout[] = [];

  constructor(
    /** Where the sprites go (the three.js scene). */
    private readonly parent: Object3D,
    private readonly colours: LabelColours,
    /** Every label place the structure offers. */
    readonly places: readonly LabelPlace[],
    /** Floor area per room (m²): larger rooms' labels get the first pick. */
    private readonly roomAreas: ReadonlyMap<string, number>,
  ) {}

  /** The labels of the current layout (shown ones), their places and their boxes on the canvas. */
  get shown(): LabelLayout[] {
    return this.boxes.filter((l) => this.labels.get(l.room)?.sprite.visible === true);
  }

  /** Lays the labels out again on the next still frame (the view or its size changed). */
  invalidate(): void {
    this.lastView.identity();
  }

  /** Draws every label anew on its next update (the theme's colours changed). */
  redrawAll(): void {
    for (const label of this.labels.values()) label.text = '';
  }

  /** Draws a room's label anew when its text changed. Returns whether it did. */
  update(room: string, display: RoomDisplay): boolean {
    const text = `${display.name}\n${display.value}\n${display.colour?.join(',') ?? ''}`;
    const existing = this.labels.get(room);
    if (existing?.text === text) return false;
    const drawn = this.draw(display);
    if (drawn === undefined) return false;
    const { texture, width, height } = drawn;
    if (existing === undefined) {
      const material = new SpriteMaterial({
        map: texture,
        depthTest: false,
        sizeAttenuation: false,
      });
      const sprite = new Sprite(material);
      sprite.renderOrder = 10;
      sprite.visible = false;
      sprite.name = `label.${room}`;
      this.parent.add(sprite);
      this.labels.set(room, { sprite, texture, text, width, height });
    } else {
      existing.texture.dispose();
      existing.sprite.material.map = texture;
      existing.sprite.material.needsUpdate = true;
      Object.assign(existing, { texture, text, width, height });
    }
    this.invalidate(); // force placement on the next frame
    return true;
  }

  /** A label's picture: name above, swatch and value below, on the theme's background. */
  private draw(
    display: RoomDisplay,
  ): { texture: CanvasTexture; width: number; height: number } | undefined {
    const pixelRatio = Math.max(1, Math.min(3, window.devicePixelRatio));
    const canvas = document.createElement('canvas');
    const context = canvas.getContext('2d');
    if (context === null) return undefined;
    const nameFont = `500 ${LABEL_NAME_PX}px Roboto, "Segoe UI", system-ui, sans-serif`;
    const valueFont = `600 ${LABEL_VALUE_PX}px Roboto, "Segoe UI", system-ui, sans-serif`;
    context.font = nameFont;
    const nameWidth = context.measureText(display.name).width;
    context.font = valueFont;
    const valueWidth = context.measureText(display.value).width;
    const swatch = display.colour === null ? 0 : 14;
    const padX = 8;
    const width = Math.ceil(Math.max(nameWidth, valueWidth + swatch) + padX * 2);
    const height = LABEL_NAME_PX + LABEL_VALUE_PX + 14;
    canvas.width = width * pixelRatio;
    canvas.height = height * pixelRatio;
    context.scale(pixelRatio, pixelRatio);
    const foreground = `#${this.colours.foreground.getHexString(SRGBColorSpace)}`;
    context.fillStyle = `#${this.colours.backdrop.getHexString(SRGBColorSpace)}e0`;
    context.beginPath();
    context.roundRect(0.5, 0.5, width - 1, height - 1, 6);
    context.fill();
    context.fillStyle = foreground;
    context.textBaseline = 'top';
    context.font = nameFont;
    context.fillText(display.name, padX, 5);
    context.font = valueFont;
    context.fillText(display.value, padX + swatch, 6 + LABEL_NAME_PX);
    if (display.colour !== null) {
      const [r, g, b] = display.colour.map((c) => Math.round(c * 255));
      context.fillStyle = `rgb(${r ?? 0}, ${g ?? 0}, ${b ?? 0})`;
      context.beginPath();
      context.arc(padX + 4.5, 6 + LABEL_NAME_PX + LABEL_VALUE_PX / 2, 4.5, 0, Math.PI * 2);
      context.fill();
      context.strokeStyle = `${foreground}55`;
      context.stroke();
    }
    const texture = new CanvasTexture(canvas);
    texture.colorSpace = SRGBColorSpace;
    texture.minFilter = LinearFilter;
    texture.generateMipmaps = false;
    return { texture, width, height };
  }

  /** Chooses the label places for the current view and sizes the sprites in CSS pixels. */
  place(rig: CameraRig, depthPass: DepthPass | undefined): void {
    if (this.labels.size === 0) return;
    const camera = rig.camera;
    camera.updateMatrixWorld();
    const view = camera.matrixWorldInverse.clone().premultiply(camera.projectionMatrix);
    if (view.equals(this.lastView)) return;
    this.lastView.copy(view);
    const project = (p: Vec3): Vec3 => rig.toNdc(p);
    const eye: Vec3 = [camera.position.x, camera.position.y, camera.position.z];
    const { width, height } = rig.size;
    // Places the model hides are dropped: the depth of the drawn model, read back small.
    const depth = depthPass?.snapshot(camera, width / 3, height / 3);
    const ranked = rankLabelPlaces(this.places, eye, project, {
      ...(depth === undefined ? {} : { sees: (p: Vec3) => depth.sees(p) }),
      current: this.currentPlaces,
    });
    // Larger rooms first: their labels are laid out first and keep their best places.
    const order = [...this.labels.keys()].sort(
      (a, b) => (this.roomAreas.get(b) ?? 0) - (this.roomAreas.get(a) ?? 0),
    );
    const boxOf = (room: string, place: { centre: Vec3 }): ScreenBox => {
      const { x: cx, y: cy } = rig.toCanvas(place.centre);
      const label = this.labels.get(room);
      const halfWidth = (label?.width ?? 0) / 2 + 2;
      const halfHeight = (label?.height ?? 0) / 2 + 2;
      return {
        left: cx - halfWidth,
        right: cx + halfWidth,
        top: cy - halfHeight,
        bottom: cy + halfHeight,
      };
    };
    const chosen = layoutLabels(ranked, order, boxOf);
    this.currentPlaces.clear();
    this.boxes = [];
    for (const [room, place] of chosen) {
      this.currentPlaces.set(room, place.source);
      this.boxes.push({ room, place: place.place, box: boxOf(room, place) });
    }
    const perPixel = rig.spriteScalePerPixel();
    for (const [room, label] of this.labels) {
      const place = chosen.get(room);
      label.sprite.visible = place !== undefined;
      if (place === undefined) continue;
      label.sprite.position.set(...place.centre);
      label.sprite.scale.set(label.width * perPixel, label.height * perPixel, 1);
    }
  }

  dispose(): void {
    for (const label of this.labels.values()) {
      this.parent.remove(label.sprite);
      label.texture.dispose();
      label.sprite.material.dispose();
    }
    this.labels.clear();
  }
}
