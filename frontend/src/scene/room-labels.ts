/**
 * The rooms' labels: compact chips (the room's name over its value, on a translucent backdrop in
 * the theme's colours), each drawn on a canvas into a sprite of constant size on screen, and a
 * thin leader line for a chip that does not sit on its room. They are laid out when the view
 * comes to rest or what they say changes (see label-placement.ts), never while the view moves:
 * then they ride along with the home, drawn in the same pass at no extra cost.
 */
import {
  BufferAttribute,
  BufferGeometry,
  CanvasTexture,
  LineBasicMaterial,
  LineSegments,
  Matrix4,
  type Object3D,
  Points,
  PointsMaterial,
  Sprite,
  SpriteMaterial,
} from 'three';

import type { Bundle, Vec3 } from '../home.js';
import {
  type ChipRequest,
  chipFitsRoom,
  chipOrder,
  floorAnchors,
  layoutChips,
} from '../chip-layout.js';
import {
  type ChosenPlace,
  type LabelPlace,
  rankLabelPlaces,
  type VisibilityTest,
} from '../label-placement.js';
import {
  type ScreenBox,
  type ScreenPoint,
  nearestPointOf,
  screenArea,
} from '../screen-geometry.js';
import type { CameraRig } from './camera-rig.js';
import { chipPicture, dotTexture, type LabelColours } from './chip-pictures.js';
import type { DepthPass, DepthSnapshot } from './depth-pass.js';
import { polygonArea } from './geometry.js';
import type { LabelLayout, RoomDisplay } from './scene-types.js';

/** Leader lines and the dot at their room's end. */
const LEADER_OPACITY = 0.8;
const DOT_PX = 5;
/** Chips keep this far inside the canvas (px). */
const EDGE_MARGIN_PX = 2;
/** How far around a floor anchor must be seen too (m), so a leader never ends at an edge. */
const ANCHOR_CLEARANCE_M = 0.25;
/** Floor anchors kept per room for the layout, and label places kept. */
const ANCHORS_KEPT = 3;
const PLACES_KEPT = 3;
/** Rays cast per room to confirm its floor anchors (the depth read back has passed them). */
const MAX_RAYS_PER_ROOM = 8;

interface RoomLabel {
  sprite: Sprite;
  texture: CanvasTexture;
  text: string;
  /** CSS pixel size of the chip. */
  width: number;
  height: number;
}

/** What the labels need of a room: its floor outline and the points a leader may end at. */
interface LabelRoom {
  outdoor: boolean;
  area: number;
  outline: Vec3[];
  anchors: Vec3[];
}

/** A chip as laid out: its box, its place or its leader (both ends on the home, bundle axes). */
interface ChipState extends LabelLayout {
  leader3d: [Vec3, Vec3] | null;
}

/** The label's colours: its background and its text. */
export class RoomLabels {
  private readonly labels = new Map<string, RoomLabel>();
  /** Each room's value as a number, for the chips' order (null: none). */
  private readonly readings = new Map<string, number | null>();
  private readonly rooms = new Map<string, LabelRoom>();
  /** The view the labels were laid out for; identity: lay out on the next still frame. */
  private readonly lastView = new Matrix4();
  /** Each room's label place in the current layout (as read from the structure). */
  private readonly currentPlaces = new Map<string, LabelPlace>();
  private chips: ChipState[] = [];
  /** The room whose chip is not drawn for now (the value bubble shows that room). */
  private hiddenRoom: string | null = null;
  private readonly leaders: LineSegments<BufferGeometry, LineBasicMaterial>;
  private readonly dots: Points<BufferGeometry, PointsMaterial>;
  private readonly dotTexture: CanvasTexture | undefined;
  /** Boxes on the canvas the chips keep clear of (the controls over the view). */
  obstacles: () => readonly ScreenBox[] = () => [];
  /** The order of the current layout's rooms (joined). */
  private laidOutOrder = '';
  /** Bumped at every layout, so the value bubble can follow. */
  revision = 0;

  constructor(
    /** Where the sprites go (the three.js scene). */
    private readonly parent: Object3D,
    private readonly colours: LabelColours,
    /** Every label place the structure offers. */
    readonly places: readonly LabelPlace[],
    bundle: Bundle,
  ) {
    for (const room of bundle.rooms) {
      const level = bundle.levels.find((l) => l.id === room.level);
      const floor = (level?.elevation ?? 0) + 0.02;
      this.rooms.set(room.id, {
        outdoor: room.outdoor,
        area: polygonArea(room.polygon),
        outline: room.polygon.map(([x, y]): Vec3 => [x, floor, -y + 0]),
        anchors: floorAnchors(room.polygon, floor),
      });
    }
    const capacity = bundle.rooms.length;
    const lineGeometry = new BufferGeometry();
    lineGeometry.setAttribute('position', new BufferAttribute(new Float32Array(capacity * 6), 3));
    this.leaders = new LineSegments(
      lineGeometry,
      new LineBasicMaterial({
        transparent: true,
        opacity: LEADER_OPACITY,
        depthTest: false,
        depthWrite: false,
      }),
    );
    const dotGeometry = new BufferGeometry();
    dotGeometry.setAttribute('position', new BufferAttribute(new Float32Array(capacity * 3), 3));
    this.dotTexture = dotTexture();
    this.dots = new Points(
      dotGeometry,
      new PointsMaterial({
        // In CSS px: three.js scales a point's size by the renderer's pixel ratio.
        size: DOT_PX,
        sizeAttenuation: false,
        transparent: true,
        depthTest: false,
        depthWrite: false,
        ...(this.dotTexture === undefined ? {} : { map: this.dotTexture }),
      }),
    );
    for (const [object, name] of [
      [this.leaders, 'label-leaders'],
      [this.dots, 'label-anchors'],
    ] as const) {
      object.name = name;
      object.renderOrder = 9;
      object.frustumCulled = false;
      object.visible = false;
      parent.add(object);
    }
  }

  /** The chips of the current layout: their places or leaders, their boxes. */
  get laidOut(): LabelLayout[] {
    return this.chips.map(({ room, place, box, anchor, leader }) => ({
      room,
      place,
      box,
      anchor,
      leader,
    }));
  }

  /** The chips drawn now: those of the current layout but the one hidden for the bubble. */
  get shown(): LabelLayout[] {
    return this.laidOut.filter((c) => c.room !== this.hiddenRoom);
  }

  /** Lays the labels out again on the next still frame (the view or its size changed). */
  invalidate(): void {
    this.lastView.identity();
  }

  /** Draws every label anew on its next update (the theme's colours changed). */
  redrawAll(): void {
    for (const label of this.labels.values()) label.text = '';
  }

  /**
   * Leaves a room's chip out of the picture for now (the value bubble speaks for that room), or
   * shows them all again (null). The layout stays. Returns whether a render is due.
   */
  hide(room: string | null): boolean {
    if (room === this.hiddenRoom) return false;
    this.hiddenRoom = room;
    this.applyVisibility();
    return true;
  }

  /** Draws a room's label anew when its text changed. Returns whether it did. */
  update(room: string, display: RoomDisplay): boolean {
    const reading = display.reading ?? null;
    if (this.readings.get(room) !== reading) {
      this.readings.set(room, reading);
      // The chips' order follows the values: a new order is laid out anew.
      if (this.order().join() !== this.laidOutOrder) this.invalidate();
    }
    const text = `${display.name}\n${display.value}\n${display.colour?.join(',') ?? ''}`;
    const existing = this.labels.get(room);
    if (existing?.text === text) return false;
    const drawn = chipPicture(display, this.colours);
    if (drawn === undefined) return false;
    const { texture, width, height } = drawn;
    if (existing === undefined) {
      const material = new SpriteMaterial({
        map: texture,
        depthTest: false,
        depthWrite: false,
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

  /**
   * Lays the chips out for the current view, once per view (and after a change of what they
   * say): every room's usable label places ranked, the rooms in order of importance, each
   * chip on its room or displaced with a leader (see `layoutChips`), sprites sized in CSS px.
   */
  place(rig: CameraRig, depthPass: DepthPass | undefined, rayTest?: VisibilityTest): void {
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
    const order = this.order();
    this.laidOutOrder = order.join();
    const onCanvas = (p: Vec3): ScreenPoint => {
      const { x, y } = rig.toCanvas(p);
      return { x, y };
    };
    const requests: ChipRequest[] = [];
    const candidates = new Map<string, { places: ChosenPlace[]; anchors: Vec3[] }>();
    for (const room of order) {
      const label = this.labels.get(room);
      const info = this.rooms.get(room);
      if (label === undefined || info === undefined) continue;
      const roomArea = screenArea(info.outline.map(onCanvas));
      // A chip on a place, or led to it, refers to the place's centre: that must be seen too
      // (the ray is the final word: the depth read back is coarse and may miss a thin wall).
      const ranks = (ranked.get(room) ?? [])
        .filter((c) => depth?.sees(c.centre) ?? true)
        .slice(0, PLACES_KEPT)
        .filter((c) => rayTest?.(c.centre) ?? true);
      const places = chipFitsRoom(label.width, label.height, roomArea) ? ranks : [];
      const anchors = this.seenAnchors(info, rig, depth, rayTest);
      // A room none of whose floor is seen is led to from its best seen place, if it has one.
      const best = ranks[0];
      if (anchors.length === 0 && best !== undefined) anchors.push(best.centre);
      candidates.set(room, { places, anchors });
      requests.push({
        room,
        width: label.width,
        height: label.height,
        places: places.map((c) => onCanvas(c.centre)),
        anchors: anchors.map(onCanvas),
      });
    }
    const chips = layoutChips(requests, {
      bounds: {
        left: EDGE_MARGIN_PX,
        top: EDGE_MARGIN_PX,
        right: width - EDGE_MARGIN_PX,
        bottom: height - EDGE_MARGIN_PX,
      },
      obstacles: this.obstacles(),
    });
    this.currentPlaces.clear();
    this.chips = [];
    const perPixel = rig.spriteScalePerPixel();
    for (const label of this.labels.values()) label.sprite.visible = false;
    for (const chip of chips) {
      const label = this.labels.get(chip.room);
      const options = candidates.get(chip.room);
      const request = requests.find((r) => r.room === chip.room);
      if (label === undefined || options === undefined || request === undefined) continue;
      // On whole pixels, so the chip's texels meet the screen's and its text stays sharp.
      const box = snapped(chip.box);
      const centre: ScreenPoint = { x: (box.left + box.right) / 2, y: (box.top + box.bottom) / 2 };
      const place = chip.place === null ? undefined : options.places[chip.place];
      const from = chip.leader?.from;
      const anchor =
        place?.centre ?? options.anchors[from === undefined ? -1 : request.anchors.indexOf(from)];
      if (anchor === undefined) continue;
      // The chip (and its leader's end) at the depth of the point it refers to: so they ride
      // along with the home while the view moves, until the next layout.
      const depthAt = rig.toNdc(anchor)[2];
      const position = rig.atCanvas(centre.x, centre.y, depthAt);
      if (place !== undefined) this.currentPlaces.set(chip.room, place.source);
      const leader =
        chip.leader === null
          ? null
          : { from: chip.leader.from, to: nearestPointOf(box, chip.leader.from) };
      this.chips.push({
        room: chip.room,
        place: place?.place ?? null,
        box,
        anchor,
        leader,
        leader3d:
          leader === null ? null : [anchor, rig.atCanvas(leader.to.x, leader.to.y, depthAt)],
      });
      label.sprite.position.set(...position);
      label.sprite.scale.set(label.width * perPixel, label.height * perPixel, 1);
    }
    this.revision += 1;
    this.applyVisibility();
  }

  /** The rooms in the order their chips are laid out (see `chipOrder`). */
  private order(): string[] {
    return chipOrder(
      [...this.labels.keys()].map((room) => ({
        room,
        reading: this.readings.get(room) ?? null,
        outdoor: this.rooms.get(room)?.outdoor ?? false,
        area: this.rooms.get(room)?.area ?? 0,
      })),
    );
  }

  /** A room's floor anchors that are in view and seen, with some floor round them. */
  private seenAnchors(
    info: LabelRoom,
    rig: CameraRig,
    depth: DepthSnapshot | undefined,
    rayTest: VisibilityTest | undefined,
  ): Vec3[] {
    const seen: Vec3[] = [];
    const c = ANCHOR_CLEARANCE_M;
    let rays = 0;
    for (const p of info.anchors) {
      if (!rig.toCanvas(p).visible) continue;
      const around: Vec3[] = [p, [p[0] - c, p[1], p[2]], [p[0] + c, p[1], p[2]]];
      around.push([p[0], p[1], p[2] - c], [p[0], p[1], p[2] + c]);
      if (depth !== undefined && !around.every((q) => depth.sees(q, 0.05))) continue;
      if (rayTest !== undefined) {
        if (rays >= MAX_RAYS_PER_ROOM) break;
        rays += 1;
        if (!rayTest(p)) continue;
      }
      seen.push(p);
      if (seen.length >= ANCHORS_KEPT) break;
    }
    return seen;
  }

  /** Shows the laid out chips but the hidden room's, and the leaders of the shown ones. */
  private applyVisibility(): void {
    for (const label of this.labels.values()) label.sprite.visible = false;
    const lines = this.leaders.geometry.getAttribute('position') as BufferAttribute;
    const dots = this.dots.geometry.getAttribute('position') as BufferAttribute;
    let count = 0;
    for (const chip of this.chips) {
      if (chip.room === this.hiddenRoom) continue;
      const label = this.labels.get(chip.room);
      if (label !== undefined) label.sprite.visible = true;
      if (chip.leader3d === null || count >= dots.count) continue;
      const [from, to] = chip.leader3d;
      lines.setXYZ(count * 2, ...from);
      lines.setXYZ(count * 2 + 1, ...to);
      dots.setXYZ(count, ...from);
      count += 1;
    }
    lines.needsUpdate = true;
    dots.needsUpdate = true;
    this.leaders.geometry.setDrawRange(0, count * 2);
    this.dots.geometry.setDrawRange(0, count);
    this.leaders.material.color.copy(this.colours.foreground);
    this.dots.material.color.copy(this.colours.foreground);
    this.leaders.visible = count > 0;
    this.dots.visible = count > 0;
  }

  dispose(): void {
    for (const label of this.labels.values()) {
      this.parent.remove(label.sprite);
      label.texture.dispose();
      label.sprite.material.dispose();
    }
    this.labels.clear();
    for (const object of [this.leaders, this.dots]) {
      this.parent.remove(object);
      object.geometry.dispose();
      object.material.dispose();
    }
    this.dotTexture?.dispose();
  }
}

/** A box moved to whole pixels (its size kept). */
function snapped(box: ScreenBox): ScreenBox {
  const dx = Math.round(box.left) - box.left;
  const dy = Math.round(box.top) - box.top;
  return { left: box.left + dx, right: box.right + dx, top: box.top + dy, bottom: box.bottom + dy };
}
