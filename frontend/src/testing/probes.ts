/**
 * The test hook of the card, for the browser tests, the render benchmark and the end-to-end
 * tests: loaded into a page (built alone by `npm run build:probes`), it waits until the card is
 * defined and gives its prototype `sceneForTesting` (the live scene's screen positions, values
 * and GPU counters, through the probes of scene-probes.ts) and `timeForTesting` (the time bar's
 * history model, once loaded). The production card has neither; this module only imports types of the card, so it
 * never defines the card again.
 */
import type { RoomCanvasCard } from '../card/roomcanvas-card.js';
import { CARD_TYPE } from '../const.js';
import type { Vec3 } from '../home.js';
import type { LabelPlace } from '../label-placement.js';
import type { LiveValues } from '../live.js';
import type { PointBubble } from '../point-value.js';
import type { DrawnFrame, FrameKind } from '../scene/frames.js';
import type { HomeScene, LabelLayout, SceneValues } from '../scene/home-scene.js';
import type { VolumeProgress } from '../scene/volume-pass.js';
import type { TimeController } from '../time/time-controller.js';
import * as probes from './scene-probes.js';

/** What the tests read through `sceneForTesting`: positions on screen and GPU bookkeeping. */
export interface SceneTestHook {
  project(point: Vec3): { x: number; y: number; visible: boolean };
  visibleFloorPoints(room: string): Vec3[];
  readonly memory: { geometries: number; textures: number; programs: number };
  readonly frameInfo: { calls: number; triangles: number };
  readonly values: SceneValues | undefined;
  /** The drawn sun: unit vector towards it (bundle axes), light intensity, elevation (°). */
  readonly sun: { towardsSun: Vec3; intensity: number; elevation: number };
  /** Frame times (ms): moving frames, or with `antialias` still frames. */
  timeFrames(count: number, kind?: FrameKind | boolean): number[];
  /** Whether the last frame the card drew was the antialiased still frame. */
  readonly antialiased: boolean;
  /** Draws a frame (antialiased or not) and reads it back: device pixels, RGBA rows, base64. */
  readFrame(kind: FrameKind | boolean): { width: number; height: number; rgba: string };
  /** How the card drew its last frame (still, reduced while moving, plain) and at what size. */
  readonly lastFrame: DrawnFrame;
  /** Volume view: refinement progress. */
  readonly volumeProgress: VolumeProgress | undefined;
  /** The labels shown, their places and boxes (CSS px). */
  labelLayout(): LabelLayout[];
  /** Every label place of the structure, shown or not. */
  labelPlaces(): readonly LabelPlace[];
  readonly cameraPosition: Vec3;
  /** Turns the view round the vertical axis and draws it. */
  orbit(degrees: number): void;
  /** The first surface under a canvas point (CSS px): its kind, room, distance and point. */
  surfaceAt(
    x: number,
    y: number,
  ): { kind: string; room: string | null; distance: number; point: Vec3 } | null;
  timeMotion(count: number): { moving: number[]; convergeMs: number; frames: number };
  /** Surfaces mode: the interpolated value at a point (bundle axes), as the bubble shows it. */
  valueAt(point: Vec3): number | null;
  /** The values the integration pushed last. */
  readonly live: LiveValues | undefined;
  /** Surfaces mode: the value bubble open now (its text, room and sample point). */
  readonly bubble: PointBubble | undefined;
}

declare module '../card/roomcanvas-card.js' {
  interface RoomCanvasCard {
    /** Screen positions and GPU counters of the live scene; undefined until it is ready. */
    readonly sceneForTesting: SceneTestHook | undefined;
    /** The time bar's history model; undefined until History was first opened. */
    readonly timeForTesting: TimeController | undefined;
  }
}

/** The card's private parts the hook reads (TypeScript's `private` is gone at run time). */
interface CardInternals {
  scene: HomeScene | undefined;
  feed: { readonly values: SceneValues | undefined } | undefined;
  live: { values: LiveValues | undefined };
  renderScheduler: { request(now?: boolean): void };
  pointer: { bubble: PointBubble | undefined };
  history: TimeController | undefined;
}

function internals(card: RoomCanvasCard): CardInternals {
  return card as unknown as CardInternals;
}

/** The hook over a card's scene as it is now; undefined while there is none. */
export function sceneHook(card: RoomCanvasCard): SceneTestHook | undefined {
  const parts = internals(card);
  const scene = parts.scene;
  if (scene === undefined) return undefined;
  const values = parts.feed?.values;
  const live = parts.live.values;
  return {
    project: (point) => probes.project(scene, point),
    visibleFloorPoints: (room) => probes.visibleFloorPoints(scene, room),
    get memory() {
      return probes.memory(scene);
    },
    get frameInfo() {
      return probes.frameInfo(scene);
    },
    values,
    get sun() {
      return probes.sunState(scene);
    },
    timeFrames: (count, kind) => probes.timeFrames(scene, count, kind),
    get antialiased() {
      return scene.antialiased;
    },
    readFrame: (kind) => probes.readFrame(scene, kind),
    get lastFrame() {
      return scene.lastFrame;
    },
    get volumeProgress() {
      return probes.volumeProgress(scene);
    },
    labelLayout: () => probes.labelLayout(scene),
    labelPlaces: () => probes.labelPlaces(scene),
    get cameraPosition() {
      return probes.cameraPosition(scene);
    },
    orbit: (degrees) => {
      if (probes.orbit(scene, degrees)) parts.renderScheduler.request();
    },
    surfaceAt: (x, y) => probes.surfaceAt(scene, x, y),
    timeMotion: (count) => probes.timeMotion(scene, count),
    valueAt: (point) => scene.surfaceValue(point),
    get live() {
      return live;
    },
    get bubble() {
      return parts.pointer.bubble;
    },
  };
}

/** Gives the card's class the hook (once). */
export function installOn(card: CustomElementConstructor): void {
  const prototype = card.prototype as object;
  if (Object.prototype.hasOwnProperty.call(prototype, 'sceneForTesting')) return;
  Object.defineProperties(prototype, {
    sceneForTesting: {
      configurable: true,
      get(this: RoomCanvasCard) {
        return sceneHook(this);
      },
    },
    timeForTesting: {
      configurable: true,
      get(this: RoomCanvasCard) {
        return internals(this).history;
      },
    },
  });
}

/** Installs the hook once the card is defined, in the registry now and in a later one. */
function installWhenDefined(): void {
  void customElements.whenDefined(CARD_TYPE).then(installOn);
  // Home Assistant 2026.8 and later may swap in a scoped registry while it boots (register.ts).
  void customElements.whenDefined('home-assistant').then(() => {
    const card = customElements.get(CARD_TYPE);
    if (card !== undefined) installOn(card);
    else void customElements.whenDefined(CARD_TYPE).then(installOn);
  });
}

if (typeof customElements !== 'undefined') installWhenDefined();
