/**
 * The card's 3D view: a plain class that owns a three.js renderer, its canvas and everything on
 * the GPU. The element decides when to render; this class never runs a loop of its own. Each
 * concern is a part of its own (model, materials, field, labels, markers, camera, sun, picking);
 * this facade builds them, hands the element's calls on and draws.
 *
 * This module (and three.js with it) is loaded with a dynamic import, so it lands in a lazy chunk
 * and the card's first chunk stays small. Units are metres, bundle axes = three.js axes (Y up).
 */
import {
  Fog,
  type Mesh,
  type MeshBasicMaterial,
  type MeshLambertMaterial,
  PCFShadowMap,
  Scene,
  type ShaderMaterial,
  Vector2,
  WebGLRenderer,
} from 'three';

import type { DistanceAtlasSpec } from '../distance-atlas.js';
import type { Vec3 } from '../home.js';
import type { ScreenBox } from '../screen-geometry.js';
import type { SunPosition } from '../sun.js';
import type { CameraPose } from './camera-flight.js';
import { CameraRig } from './camera-rig.js';
import { DepthPass } from './depth-pass.js';
import { FieldTextures, fieldUniforms } from './field-textures.js';
import { HomeModel, disposeObjectTree, parseHomeFiles } from './home-model.js';
import { levelCutUniforms, setLevelCuts } from './level-cuts.js';
import { Picking } from './picking.js';
import { RoomLabels } from './room-labels.js';
import type {
  HomeAssets,
  LabelLayout,
  SceneOptions,
  SceneTheme,
  SceneValues,
  SurfacePoint,
} from './scene-types.js';
import { SensorMarkers } from './sensor-markers.js';
import { coloured } from './first-frame.js';
import { type DrawnFrame, Frames, type FrameKind } from './frames.js';
import { SunRig } from './sun-rig.js';
import { SurfaceMaterials } from './surface-materials.js';
import { SceneColours } from './theme.js';
import { buildSlice } from './slice-view.js';
import { compositeUniforms, VolumePass, type VolumeSettings } from './volume-pass.js';

export type {
  HomeAssets,
  LabelLayout,
  RoomDisplay,
  SceneOptions,
  SceneTheme,
  SceneValues,
  SurfacePoint,
  ThresholdSteps,
} from './scene-types.js';

export class HomeScene {
  /** The canvas the scene draws on; the element places it in its shadow DOM. */
  readonly canvas: HTMLCanvasElement;
  readonly renderer: WebGLRenderer;
  readonly scene = new Scene();
  readonly rig = new CameraRig();
  readonly sun: SunRig;
  /** Draws the frames: antialiased at rest, reduced while moving (see frames.ts). */
  private readonly frames: Frames;
  private readonly colours = new SceneColours();
  private readonly cuts = levelCutUniforms();
  private readonly fieldUniforms = fieldUniforms();
  /** The volume view's image, as the model's materials blend it over themselves. */
  private readonly compositeUniforms = compositeUniforms();
  private readonly materials = new SurfaceMaterials(
    this.cuts,
    this.fieldUniforms,
    this.compositeUniforms,
  );
  /** The parts built by `load` from the home's files. */
  private modelOf: HomeModel | undefined;
  private fields: FieldTextures | undefined;
  private labelsOf: RoomLabels | undefined;
  private pickingOf: Picking | undefined;
  private markers: SensorMarkers | undefined;
  private depthPass: DepthPass | undefined;
  private volume: VolumePass | undefined;
  private slice: Mesh | undefined;
  /** Where the controls over the view lie, for the labels to keep clear of. */
  private obstacles: () => readonly ScreenBox[] = () => [];
  /**
   * Called when the scene has changed by itself (a bake finished in the background), so the
   * owner draws a frame.
   */
  onAsyncChange: (() => void) | undefined;
  private options: SceneOptions = {
    wallHeight: 1.4,
    ceiling: 'hidden',
    labels: true,
    sensors: true,
  };
  private disposed = false;
  /** Whether values in the scale's colours were handed over (see first-frame.ts). */
  private showsColour = false;

  constructor() {
    this.canvas = document.createElement('canvas');
    // Keep the drawing buffer default (not preserved): frames are drawn on demand and handed to
    // the compositor, which is the cheapest path on weak GPUs.
    this.renderer = new WebGLRenderer({ canvas: this.canvas, antialias: false });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
    this.renderer.shadowMap.enabled = true;
    this.renderer.shadowMap.type = PCFShadowMap;
    // The home does not move: its shadow map is drawn when something changes, not every frame.
    this.renderer.shadowMap.autoUpdate = false;
    this.scene.background = this.colours.backdrop;
    this.scene.fog = new Fog(this.colours.backdrop, 40, 90);
    this.sun = new SunRig(this.scene);
    this.frames = new Frames(this.renderer, () => {
      this.sun.ground?.prepare(this.renderer, this.scene);
    });
    this.setTheme({ background: 'rgb(255, 255, 255)', foreground: 'rgb(33, 33, 33)' });
  }

  /** The home's meshes, rooms and label places (after `load`). */
  get model(): HomeModel | undefined {
    return this.modelOf;
  }

  /** The rooms' labels (after `load`). */
  get labels(): RoomLabels | undefined {
    return this.labelsOf;
  }

  /** What lies under canvas points (after `load`). */
  get picking(): Picking | undefined {
    return this.pickingOf;
  }

  /** The volume view's pass (undefined in other modes). */
  get volumePass(): VolumePass | undefined {
    return this.volume;
  }

  /** Reads the home's model and structure and builds the scene from them. */
  async load(assets: HomeAssets, options: SceneOptions): Promise<void> {
    this.assertAlive();
    this.options = options;
    const { model, structure } = await parseHomeFiles(assets.model, assets.structure);
    if (this.disposed) return;
    const bundle = assets.bundle;
    if (assets.distances !== undefined) {
      const fields = await FieldTextures.load(assets.distances, bundle, this.fieldUniforms, () => {
        this.volume?.restart();
        this.onAsyncChange?.();
      });
      // The element may have disposed the scene while the atlases were decoded.
      // eslint-disable-next-line @typescript-eslint/no-unnecessary-condition
      if (this.disposed) {
        fields.dispose();
        return;
      }
      this.fields = fields;
    }
    const home = new HomeModel(bundle);
    this.modelOf = home;
    setLevelCuts(this.cuts, bundle, options.wallHeight);
    home.buildMeshes(model, this.materials, options, {
      ceiling: options.ceiling,
      ...(options.field === undefined ? {} : { field: options.field }),
      hasField: this.fields !== undefined,
    });
    this.scene.add(home.group);
    this.paintModel();
    home.readStructure(structure, options.wallHeight);
    disposeObjectTree(model);
    this.labelsOf = new RoomLabels(this.scene, this.colours, home.labelPlaces, bundle);
    this.labelsOf.obstacles = this.obstacles;
    if (options.sensors && bundle.sensors.length > 0) {
      this.markers = new SensorMarkers(bundle.sensors, this.materials.plain(), this.scene);
    }
    this.pickingOf = new Picking(home, this.rig, this.cuts, options.ceiling);
    this.frameHome(home);
    this.sun.place(bundle, this.rig.centre, this.rig.radius, home.castersBox(), home.base);
    this.renderer.shadowMap.needsUpdate = true;
    this.depthPass = new DepthPass(this.renderer, home.group);
    if (assets.distances !== undefined) this.buildFieldViews(home, assets.distances.spec);
  }

  /** The volume view's pass or the slice view's plane, when the options ask for one. */
  private buildFieldViews(home: HomeModel, spec: DistanceAtlasSpec): void {
    const field = this.fieldUniforms as unknown as Record<string, { value: unknown }>;
    if (this.options.field === 'volume' && this.depthPass !== undefined) {
      this.volume = new VolumePass(this.renderer, this.depthPass, field, this.compositeUniforms, {
        bundle: home.bundle,
        spec,
        box: home.roomsBox(),
        wallHeight: this.options.wallHeight,
      });
      if (this.options.volume !== undefined) this.volume.setSettings(this.options.volume);
    } else if (this.options.field === 'slice') {
      this.slice = buildSlice(home.bundle, field, this.options.sliceHeight ?? 1.1);
      this.scene.add(this.slice);
    }
  }

  /** Puts the camera at a 3/4 view from above that fits the home as drawn. */
  private frameHome(home: HomeModel): void {
    const cuts = this.cuts;
    const highestCut =
      this.options.ceiling === 'hidden' && cuts.levelCount.value > 0
        ? Math.max(...cuts.levelCut.value.slice(0, cuts.levelCount.value))
        : undefined;
    let box = home.shownBox(highestCut);
    if (box.isEmpty()) box = home.roomsBox();
    if (box.isEmpty()) box.setFromObject(home.group);
    this.rig.frame(box);
    this.placeFog();
  }

  /** The fog fades the ground into the backdrop beyond the home (see `CameraRig.placeFog`). */
  private placeFog(): void {
    const fog = this.scene.fog as Fog | null;
    if (fog !== null) this.rig.placeFog(fog);
  }

  /** Back to the initial view. Returns whether a render is due. */
  resetView(): boolean {
    this.assertAlive();
    this.rig.resetView();
    return true;
  }

  /** The camera's position and the point it looks at (the orbit centre), in bundle axes. */
  get cameraPose(): CameraPose {
    return this.rig.pose;
  }

  /**
   * Moves the camera to a pose: at once, or in a short flight drawn on the following frames
   * (`render()` asks for frames until it lands). Returns whether a render is due.
   */
  setView(pose: CameraPose, animate: boolean): boolean {
    this.assertAlive();
    this.rig.setView(pose, animate);
    return true;
  }

  /**
   * Moves the sun (compass azimuth, elevation in degrees): the light's direction, its shadow map
   * (drawn again), and the sky's light and the backdrop by the elevation. Returns whether a
   * render is due.
   */
  setSun(position: SunPosition): boolean {
    this.assertAlive();
    this.sun.position = position;
    const home = this.modelOf;
    if (home !== undefined) {
      this.sun.place(home.bundle, this.rig.centre, this.rig.radius, home.castersBox(), home.base);
    }
    this.applySky();
    this.renderer.shadowMap.needsUpdate = true;
    return true;
  }

  /** Sunlight, sky light and backdrop for the sun's elevation, over the theme's background. */
  private applySky(): void {
    this.colours.setNight(this.sun.applySky());
    (this.scene.fog as Fog | null)?.color.copy(this.colours.backdrop);
    // The ground is the backdrop's colour: it darkens with it.
    this.paintModel();
  }

  /**
   * Orbit, pan and zoom with mouse and touch. `onChange` is called whenever the view moved; the
   * element then asks for a frame (there is no loop: damping runs on the frames it requests).
   */
  enableControls(onChange: () => void): void {
    this.assertAlive();
    this.rig.enableControls(this.canvas, onChange);
  }

  /** Takes the room colours and labels and the sensor colours. Returns whether a render is due. */
  update(values: SceneValues): boolean {
    this.assertAlive();
    if (!this.showsColour && coloured(values)) {
      this.showsColour = true;
      this.frames.previewNext();
    }
    let changed = false;
    // The volume and slice views draw the model in its own colours; the field is the colour.
    const fieldView = this.options.field === 'volume' || this.options.field === 'slice';
    for (const [room, display] of Object.entries(values.rooms)) {
      const slot = this.modelOf?.roomSlots.get(room);
      if (slot === undefined) continue;
      if (this.materials.setRoomColour(slot, fieldView ? null : display.colour)) changed = true;
      if (this.options.labels && this.labelsOf?.update(room, display) === true) changed = true;
    }
    const fields = this.fields;
    // The threshold view first: turning it off hands the colour scale back to the values.
    if (values.threshold !== undefined && fields?.showShares(values.threshold) === true) {
      changed = true;
      this.volume?.restart();
    }
    if (values.surfaces !== undefined && fields?.updateSurfaces(values.surfaces) === true) {
      changed = true;
      this.volume?.restart();
    }
    if (this.markers?.update(values.sensors) === true) changed = true;
    return changed;
  }

  /** Slice view: moves the plane (m above each floor). Returns whether a render is due. */
  setSliceHeight(height: number): boolean {
    const uniform = (this.slice?.material as ShaderMaterial | undefined)?.uniforms.sliceHeight;
    if (uniform === undefined || uniform.value === height) return false;
    uniform.value = height;
    return true;
  }

  /** Volume view: a new transfer function. Returns whether a render is due. */
  setVolumeSettings(settings: VolumeSettings): boolean {
    return this.volume?.setSettings(settings) ?? false;
  }

  /** The rooms' chips as laid out in the current view, hidden ones too (none before). */
  labelLayout(): LabelLayout[] {
    return this.labelsOf?.laidOut ?? [];
  }

  /**
   * Leaves a room's chip out for now (the value bubble speaks for it), or shows every chip again
   * (null). Returns whether a render is due.
   */
  hideLabel(room: string | null): boolean {
    return this.labelsOf?.hide(room) ?? false;
  }

  /** Tells the labels where the controls over the view lie (boxes in CSS px), to keep clear. */
  set labelObstacles(obstacles: () => readonly ScreenBox[]) {
    this.obstacles = obstacles;
    if (this.labelsOf !== undefined) this.labelsOf.obstacles = obstacles;
  }

  /** Bumped whenever the labels are laid out anew. */
  get labelRevision(): number {
    return this.labelsOf?.revision ?? 0;
  }

  /** Lights up a room (hover); null for none. Returns whether a render is due. */
  setHighlight(room: string | null): boolean {
    const slot = room === null ? -1 : (this.modelOf?.roomSlots.get(room) ?? -1);
    return this.materials.setHighlight(slot);
  }

  /**
   * In surfaces mode, the interpolated surface under a point of the canvas (CSS pixels): the
   * wall, floor or ceiling point the ray meets first, its room, and where the shader samples the
   * value volume for it (0.75 voxel along the surface normal). Null off such surfaces.
   */
  surfacePointAt(x: number, y: number): SurfacePoint | null {
    const fields = this.fields;
    if (fields === undefined) return null;
    return this.pickingOf?.surfacePointAt(x, y, fields.surfaceOffset) ?? null;
  }

  /** The interpolated value the shader shows at a sample point, null where it draws grey. */
  surfaceValue(samplePoint: Vec3): number | null {
    return this.fields?.valueAt(samplePoint) ?? null;
  }

  /**
   * The room under a point of the canvas (CSS pixels from its top left), or null: the room of
   * the first surface the ray meets that the cut left standing, or else the first room volume.
   */
  roomAt(x: number, y: number): string | null {
    return this.pickingOf?.roomAt(x, y) ?? null;
  }

  /** Follows the dashboard theme. Returns whether a render is due. */
  setTheme(theme: SceneTheme): boolean {
    this.assertAlive();
    this.colours.setTheme(theme);
    // The backdrop is the theme's background under the sky; fog and ground keep copies of its
    // colour.
    this.applySky();
    // Labels carry the theme's colours: redraw them.
    this.labelsOf?.redrawAll();
    return true;
  }

  /** The ground, the context block and the cut faces in the theme's colours. */
  private paintModel(): void {
    const meshes = this.modelOf?.meshesByKind;
    this.colours.paint(
      meshes?.get('ground')?.material as MeshBasicMaterial | undefined,
      meshes?.get('context')?.material as MeshLambertMaterial | undefined,
      meshes?.get('wall_top')?.material as MeshLambertMaterial | undefined,
    );
    this.renderer.shadowMap.needsUpdate = true;
  }

  /** Sets the drawing size in CSS pixels. Returns whether a render is due. */
  resize(width: number, height: number): boolean {
    this.assertAlive();
    if (width <= 0 || height <= 0) return false;
    this.renderer.setSize(width, height, false);
    this.rig.resize(width, height);
    this.labelsOf?.invalidate();
    const buffer = this.renderer.getDrawingBufferSize(new Vector2());
    this.volume?.resize(buffer.x, buffer.y);
    return true;
  }

  /**
   * Draws one frame. Returns whether another frame is wanted (the view is still settling). The
   * last frame, once the view holds still (and the volume view has converged), is drawn
   * antialiased; the frames before it are drawn the cheap way, and so is every frame while
   * `antialias` is off (the owner animates the scene itself: playback).
   */
  render(antialias = true): boolean {
    this.assertAlive();
    const moving = this.rig.step();
    this.placeFog();
    // The volume view marches before the frame; it wants more frames until it has converged.
    const refining = this.volume?.prepare(this.rig.camera, moving) ?? false;
    // Labels move to new places once the view holds still, not while it moves.
    if (!moving) this.labelsOf?.place(this.rig, this.depthPass, this.seenByRay);
    const more = this.frames.next(this.scene, this.rig.camera, {
      still: antialias && !moving && !refining,
      moving,
      ownFastImage: this.volume !== undefined,
      coloured: this.showsColour,
    });
    return more || moving || refining;
  }

  /** Whether the last frame `render()` drew was the antialiased still frame. */
  get antialiased(): boolean {
    return this.frames.antialiased;
  }

  /** The labels' final check of the points they refer to (see `Picking.sees`). */
  private readonly seenByRay = (p: Vec3): boolean =>
    this.pickingOf?.sees(p) ?? this.rig.toCanvas(p).visible;

  /** Draws the scene the given way (see frames.ts); first bakes the ground shadow when due. */
  draw(kind: FrameKind = 'plain'): void {
    this.frames.draw(this.scene, this.rig.camera, kind);
  }

  /** How the last frame was drawn, and at what size (device pixels). */
  get lastFrame(): DrawnFrame {
    return this.frames.lastFrame;
  }

  /** After the browser restored a lost context: three.js re-uploads everything; redo shadows. */
  contextRestored(): void {
    this.renderer.shadowMap.needsUpdate = true;
    this.labelsOf?.invalidate();
    this.volume?.restart();
  }

  /** Frees every GPU resource and the WebGL context. The scene cannot be used afterwards. */
  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    this.rig.dispose();
    this.labelsOf?.dispose();
    this.markers?.dispose();
    // Whatever else hangs in the scene, such as the slice plane.
    disposeObjectTree(this.scene);
    this.materials.dispose();
    this.modelOf?.dispose();
    this.fields?.dispose();
    this.volume?.dispose();
    this.depthPass?.dispose();
    this.sun.dispose();
    this.frames.dispose();
    this.scene.clear();
    this.renderer.dispose();
    // Release the context now rather than at garbage collection: pages get only a few.
    this.renderer.forceContextLoss();
  }

  private assertAlive(): void {
    if (this.disposed) throw new Error('HomeScene: used after dispose()');
  }
}
