/**
 * The card's 3D view: a plain class that owns a three.js renderer, its canvas and everything on
 * the GPU. The element decides when to render; this class never runs a loop of its own.
 *
 * This module (and three.js with it) is loaded with a dynamic import, so it lands in a lazy chunk
 * and the card's first chunk stays small. Units are metres, bundle axes = three.js axes (Y up).
 */
import {
  BufferAttribute,
  type Intersection,
  type BufferGeometry,
  CanvasTexture,
  Data3DTexture,
  DataTexture,
  HalfFloatType,
  RGBAFormat,
  RGFormat,
  type Texture,
  Color,
  DirectionalLight,
  DoubleSide,
  Fog,
  FrontSide,
  Group,
  HemisphereLight,
  InstancedMesh,
  LinearFilter,
  NearestFilter,
  type Material,
  Matrix4,
  Mesh,
  MeshBasicMaterial,
  MeshDepthMaterial,
  MeshLambertMaterial,
  type MeshStandardMaterial,
  type Object3D,
  PCFShadowMap,
  PerspectiveCamera,
  Raycaster,
  RGBADepthPacking,
  Scene,
  SphereGeometry,
  Sprite,
  SpriteMaterial,
  SRGBColorSpace,
  type ShaderMaterial,
  Vector2,
  Vector3,
  Vector4,
  WebGLRenderer,
  type WebGLProgramParametersWithUniforms,
  Box3,
} from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { mergeGeometries } from 'three/addons/utils/BufferGeometryUtils.js';

import type { Rgb, ScaleSpec } from '../colour-scale.js';
import { OUTSIDE_FIELD, decodeField, type DistanceAtlasSpec } from '../distance-atlas.js';
import {
  ShareBake,
  ValueBaker,
  distanceSet,
  pickShareSteps,
  sampleValueVolume,
  type DistanceSet,
  type RegionTable,
} from '../value-volume.js';
import type { CeilingMode } from '../const.js';
import type { Bundle, Vec3 } from '../home.js';
import type { RoomBoundary } from '../live.js';
import { regionSources, roomRegions } from '../regions.js';
import {
  layoutLabels,
  rankLabelPlaces,
  type LabelPlace,
  type ScreenBox,
} from '../label-placement.js';
import { DepthPass } from './depth-pass.js';
import { COMPOSITE_BODY, COMPOSITE_HEAD } from './shaders/volume.js';
import {
  buildSlice,
  compositeUniforms,
  VolumePass,
  type VolumeSettings,
} from './volume-pass.js';
import {
  FRAGMENT_COLOUR,
  FRAGMENT_CUT,
  FRAGMENT_HEAD,
  MAX_LEVELS,
  MAX_OPENINGS,
  MAX_ROOMS,
  SURFACE_OFFSET_VOXELS,
  VERTEX_BODY,
  VERTEX_HEAD,
} from './shaders/home-surface.js';
import type { SunPosition } from '../sun.js';
import { NIGHT_BACKDROP_MIX, NIGHT_SKY, skyLight, sunColour } from './sky.js';
import { useRotatedShadowTaps } from './shaders/shadow.js';
import { GroundShadow } from './ground-shadow.js';
import { CameraFlight, type CameraPose } from './camera-flight.js';
import { canvasToNdc, depthRange, polygonArea, roomOfSlot } from './geometry.js';

/** Colours taken from the dashboard theme, as CSS colour strings the browser has resolved. */
export interface SceneTheme {
  /** The card's background; the backdrop and the far ground fade into it. */
  background: string;
  /** The theme's text colour; the ground, the context block and the labels follow it. */
  foreground: string;
}

/** The bundle's files as the element fetched them. */
export interface HomeAssets {
  bundle: Bundle;
  model: ArrayBuffer;
  structure: ArrayBuffer;
  /** For surfaces mode: the distance atlas section, its PNG files by name, and the IDW power. */
  distances?: {
    spec: DistanceAtlasSpec;
    images: Readonly<Record<string, ArrayBuffer>>;
    power: number;
    /** How openings to outside enter the field: as boundaries (default) or the paper's rule. */
    rule?: 'boundary' | 'outdoor';
  };
}

export interface SceneOptions {
  /** Height above each level's floor at which walls are cut open (m). */
  wallHeight: number;
  ceiling: CeilingMode;
  labels: boolean;
  sensors: boolean;
  /** What the distance field colours: the surfaces (default), the rooms' air, or a slice. */
  field?: 'surfaces' | 'volume' | 'slice';
  /** Volume view: the transfer function. */
  volume?: VolumeSettings;
  /** Slice view: height above each level's floor (m). */
  sliceHeight?: number;
}

/** A label as laid out in the current view (for tests): its place and its box in CSS pixels. */
export interface LabelLayout {
  room: string;
  place: LabelPlace;
  box: ScreenBox;
}

/** A point of an interpolated surface (bundle axes) and where its value is sampled. */
export interface SurfacePoint {
  room: string;
  point: Vec3;
  samplePoint: Vec3;
}

/** How one room is shown: its colour (null: the model's own colours) and its label's lines. */
export interface RoomDisplay {
  colour: Rgb | null;
  name: string;
  value: string;
}

/** What the scene shows of the live values. Sensors: colour of the marker, null = greyed. */
export interface SceneValues {
  rooms: Readonly<Record<string, RoomDisplay>>;
  sensors: Readonly<Record<string, Rgb | null>>;
  /** Surfaces mode: each distance source's current value (null: none) and the colour scale. */
  surfaces?: {
    /** Each bundle sensor's value (null: none). */
    sources: Readonly<Record<string, number | null>>;
    /** Per room what its openings to outside add (null: nothing), at the outside field. */
    boundaries?: Readonly<Record<string, RoomBoundary | null>>;
    /** The outdoor value (the outside field's value off every room under the paper's rule). */
    outdoor?: number | null;
    scale: ScaleSpec;
    /** Whether the scale puts `comfort` at its middle. */
    diverging: boolean;
    /** The scale's colours from its low end to its high end, evenly spaced (sRGB). */
    ramp: readonly Rgb[];
    power: number;
  };
  /** Surfaces mode's threshold view over the range's steps; null: off; undefined: unchanged. */
  threshold?: ThresholdSteps | null;
}

/** The threshold view: the range's time steps, each step's length (s) and sources' values. */
export interface ThresholdSteps {
  value: number;
  below: boolean;
  steps: readonly {
    length: number;
    sources: Readonly<Record<string, number | null>>;
    boundaries?: Readonly<Record<string, RoomBoundary | null>>;
    outdoor?: number | null;
  }[];
  /** Colours at a share of 0 and of 1 (sRGB). */
  none: Rgb;
  full: Rgb;
}

/** Kinds whose surfaces take their room's colour in `rooms` mode. */
const COLOURED_KINDS = new Set(['wall', 'floor', 'ceiling']);
/** Kinds cut away above the wall height. */
const CUT_KINDS = new Set(['wall', 'frame', 'window', 'door', 'facade', 'railing']);
/** Surface colours of the model (sRGB), chosen for a calm, light home; others keep glTF's. */
const KIND_COLOURS: Readonly<Record<string, number>> = {
  wall: 0xf2f1ee,
  ceiling: 0xf4f4f2,
  frame: 0xfafafa,
  door: 0xe9e6e0,
  facade: 0xf5f4f1,
  wall_top: 0x8d8f94,
  railing: 0x6b6f76,
};
const SENSOR_GREY: Rgb = [0.62, 0.62, 0.62];
/** Surfaces where no source has a value (sRGB). */
const NO_VALUE_GREY: Rgb = [0.74, 0.74, 0.74];
/** Camera elevation above the horizon and azimuth from the plan's bottom edge, in degrees. */
const VIEW_ELEVATION_DEG = 50;
const VIEW_AZIMUTH_DEG = 28;
/** The fixed sun until the time of day drives it: compass azimuth and elevation (degrees). */
const SUN_AZIMUTH_DEG = 205;
const SUN_ELEVATION_DEG = 48;
/** Small enough for phones; the map is drawn once per change, not per frame. */
const SHADOW_MAP_SIZE = 1024;
/** Voxels of the threshold view's share bake per task (a few tens of ms on a slow CPU). */
const SHARE_SLICE_VOXELS = 20_000;
/** How long the camera takes to fly to a stored view (ms). */
const VIEW_FLIGHT_MS = 650;
/** Label sizes in CSS pixels. */
const LABEL_NAME_PX = 13;
const LABEL_VALUE_PX = 15;

interface SharedUniforms {
  roomColours: { value: Vector4[] };
  highlightRoom: { value: number };
  levelCount: { value: number };
  levelCut: { value: number[] };
  levelTop: { value: number[] };
  openingCount: { value: number };
  openingAxes: { value: Vector4[] };
  openingSize: { value: Vector4[] };
}

interface RoomLabel {
  sprite: Sprite;
  texture: CanvasTexture;
  text: string;
  /** CSS pixel size of the label. */
  width: number;
  height: number;
}

function isMesh(object: Object3D): object is Mesh {
  return (object as Partial<Mesh>).isMesh === true;
}

function materialsOf(object: Object3D): Material[] {
  const material = (object as { material?: Material | Material[] }).material;
  if (material === undefined) return [];
  return Array.isArray(material) ? material : [material];
}

function injectSurfaceShader(
  shader: WebGLProgramParametersWithUniforms,
  uniforms: SharedUniforms,
  colourPass: boolean,
): void {
  Object.assign(shader.uniforms, uniforms);
  shader.vertexShader = shader.vertexShader
    .replace('#include <common>', `#include <common>\n${VERTEX_HEAD}`)
    .replace('#include <project_vertex>', `#include <project_vertex>\n${VERTEX_BODY}`);
  shader.fragmentShader = shader.fragmentShader
    .replace('#include <common>', `#include <common>\n${FRAGMENT_HEAD}`)
    .replace(
      '#include <clipping_planes_fragment>',
      `#include <clipping_planes_fragment>\n${FRAGMENT_CUT}`,
    );
  if (colourPass) {
    shader.fragmentShader = useRotatedShadowTaps(shader.fragmentShader).replace(
      '#include <color_fragment>',
      `${FRAGMENT_COLOUR}\n#include <color_fragment>`,
    );
  }
}

/**
 * A value (or share) volume as the shaders read it: RG half floats over the atlas grid, texel
 * (i, j, k) = voxel [k][j][i], filtered trilinearly.
 */
function valueVolumeTexture(texels: Uint16Array, [nx, ny, nz]: Vec3): Data3DTexture {
  const texture = new Data3DTexture(texels, nx, ny, nz);
  texture.format = RGFormat;
  texture.type = HalfFloatType;
  texture.minFilter = LinearFilter;
  texture.magFilter = LinearFilter;
  texture.unpackAlignment = 1;
  texture.needsUpdate = true;
  return texture;
}

export class HomeScene {
  /** The canvas the scene draws on; the element places it in its shadow DOM. */
  readonly canvas: HTMLCanvasElement;

  /** The renderer, the three.js scene and the camera (read by the test probes too). */
  readonly renderer: WebGLRenderer;
  readonly scene = new Scene();
  readonly camera = new PerspectiveCamera(35, 1, 0.1, 400);
  private readonly raycaster = new Raycaster();
  private readonly backdrop = new Color();
  /** The theme's background, before the night sky darkens it into `backdrop`. */
  private readonly themeBackdrop = new Color();
  /** Where the sun stands (set by the element from the shown time; a fixed default before). */
  private sunAt: SunPosition = { azimuth: SUN_AZIMUTH_DEG, elevation: SUN_ELEVATION_DEG };
  /** The unit vector towards the sun (bundle axes). */
  readonly towardsSun = new Vector3(0, 1, 0);
  private readonly foreground = new Color();
  private readonly home = new Group();
  readonly sun = new DirectionalLight(0xffffff, 2.1);
  private readonly sky = new HemisphereLight(0xffffff, 0xb9b4ab, 1.55);
  private readonly uniforms: SharedUniforms = {
    roomColours: { value: Array.from({ length: MAX_ROOMS }, () => new Vector4(0, 0, 0, 0)) },
    highlightRoom: { value: -1 },
    levelCount: { value: 0 },
    levelCut: { value: new Array<number>(MAX_LEVELS).fill(0) },
    levelTop: { value: new Array<number>(MAX_LEVELS).fill(0) },
    openingCount: { value: 0 },
    openingAxes: { value: Array.from({ length: MAX_OPENINGS }, () => new Vector4()) },
    openingSize: { value: Array.from({ length: MAX_OPENINGS }, () => new Vector4()) },
  };
  private readonly surfaceUniforms = {
    valueVolume: { value: null as Texture | null },
    valueReference: { value: 0 },
    atlasOrigin: { value: new Vector3() },
    atlasExtent: { value: new Vector3(1, 1, 1) },
    surfaceOffset: { value: 0.075 },
    scaleRamp: { value: null as Texture | null },
    scaleParams: { value: new Vector4(16, 21, 26, 9) },
    scaleFlags: { value: new Vector2(1, 0) },
    noValueColour: { value: new Color().setRGB(...NO_VALUE_GREY, SRGBColorSpace) },
  };
  /** The volume view's image, as the model's materials blend it over themselves. */
  private readonly compositeUniforms = compositeUniforms();
  /** Distance sources in texture order (sensor ids, then the outside field). */
  private sourceIds: string[] = [];
  private readonly distanceTextures: Texture[] = [];
  /** Surfaces mode: the sources' distances (CPU) and the baked value volume (see value-volume.ts). */
  private distanceSet: DistanceSet | undefined;
  private valueBaker: ValueBaker | undefined;
  /** Whether the sources' values have been handed over once (before, the volume is empty). */
  private hasSourceValues = false;
  private scaleKey = '';
  /** The IDW power of the shown values (from the answer). */
  private idwPower = 2;
  /** The baked value volume's texture, and the threshold view's share volume while it is on. */
  private valueTexture: Data3DTexture | undefined;
  private shareTexture: Data3DTexture | undefined;
  private shareKey = '';
  /** Whether the shares, not the values, are on screen. */
  private sharesShown = false;
  /** The share bake under way (sliced over tasks), and the timer of its next slice. */
  private shareBake: ShareBake | undefined;
  private shareTimer: ReturnType<typeof setTimeout> | undefined;
  /**
   * Called when the scene has changed by itself (a bake finished in the background), so the
   * owner draws a frame.
   */
  onAsyncChange: (() => void) | undefined;
  private readonly materials: Material[] = [];
  private groundShadow: GroundShadow | undefined;
  private readonly meshesByKind = new Map<string, Mesh>();
  /** Each room's slot in the shaders' colour table. */
  readonly roomSlots = new Map<string, number>();
  /** Floor area per room (m²), to give larger rooms' labels the first pick. */
  private readonly roomAreas = new Map<string, number>();
  private readonly roomVolumes: Mesh[] = [];
  /** Every label place the structure offers (wall places lowered below the cut). */
  readonly labelPlaces: LabelPlace[] = [];
  private readonly labels = new Map<string, RoomLabel>();
  private readonly sensorIds: string[] = [];
  private sensorMarkers: InstancedMesh | undefined;
  private bundle: Bundle | undefined;
  /** Region of every voxel (0: no room, 1 + i: the bundle's room i) and how openings enter. */
  private voxelRegions: Uint8Array | undefined;
  private fieldRule: 'boundary' | 'outdoor' = 'boundary';
  /** The last region table handed to the baker, and its gains as a key. */
  private regionTable: RegionTable | undefined;
  private regionKey = '';
  private options: SceneOptions = {
    wallHeight: 1.4,
    ceiling: 'hidden',
    labels: true,
    sensors: true,
  };
  private controls: OrbitControls | undefined;
  /** A camera move under way to a stored view (stepped once per frame drawn). */
  private flight: CameraFlight | undefined;
  private readonly homeCentre = new Vector3();
  private homeRadius = 10;
  private readonly lastLabelView = new Matrix4();
  /** Each room's label place in the current layout (as read from the structure). */
  private readonly currentPlaces = new Map<string, LabelPlace>();
  private labelBoxes: LabelLayout[] = [];
  private depthPass: DepthPass | undefined;
  private volume: VolumePass | undefined;
  private slice: Mesh | undefined;
  private cssHeight = 1;
  private cssWidth = 1;
  private disposed = false;

  /** Where the sun stands (compass azimuth, elevation in degrees). */
  get sunPosition(): SunPosition {
    return this.sunAt;
  }

  /** The bundle the scene was built from. */
  get homeBundle(): Bundle | undefined {
    return this.bundle;
  }

  /** The volume view's pass (undefined in other modes). */
  get volumePass(): VolumePass | undefined {
    return this.volume;
  }

  /** The point the camera orbits. */
  get orbitTarget(): Vector3 {
    return this.controls?.target ?? this.homeCentre;
  }

  /** The orbit controls, once enabled. */
  get orbitControls(): OrbitControls | undefined {
    return this.controls;
  }

  /** The drawing size in CSS pixels. */
  get viewSize(): { width: number; height: number } {
    return { width: this.cssWidth, height: this.cssHeight };
  }

  /** The labels of the current layout (shown ones), their places and their boxes on the canvas. */
  get shownLabels(): LabelLayout[] {
    return this.labelBoxes.filter((l) => this.labels.get(l.room)?.sprite.visible === true);
  }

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
    this.scene.background = this.backdrop;
    this.scene.fog = new Fog(this.backdrop, 40, 90);
    this.scene.add(this.home, this.sky, this.sun, this.sun.target);
    this.sun.castShadow = true;
    this.sun.shadow.mapSize.set(SHADOW_MAP_SIZE, SHADOW_MAP_SIZE);
    this.sun.shadow.radius = 3;
    this.sun.shadow.bias = -0.0004;
    this.sun.shadow.normalBias = 0.02;
    this.setTheme({ background: 'rgb(255, 255, 255)', foreground: 'rgb(33, 33, 33)' });
  }

  /** Reads the home's model and structure and builds the scene from them. */
  async load(assets: HomeAssets, options: SceneOptions): Promise<void> {
    this.assertAlive();
    this.bundle = assets.bundle;
    this.options = options;
    const loader = new GLTFLoader();
    const [model, structure] = await Promise.all([
      loader.parseAsync(assets.model, ''),
      loader.parseAsync(assets.structure, ''),
    ]).catch((error: unknown) => {
      throw new Error(
        `the home's model files are damaged (${error instanceof Error ? error.message : String(error)}).`,
      );
    });
    if (this.disposed) return;
    if (assets.distances !== undefined) {
      await this.loadDistances(assets.distances);
      // The element may have disposed the scene while the atlases were decoded.
      // eslint-disable-next-line @typescript-eslint/no-unnecessary-condition
      if (this.disposed) return;
    }
    this.assignRoomSlots(assets.bundle);
    this.setLevelCuts(assets.bundle, options.wallHeight);
    this.buildModel(model.scene, assets.bundle, options);
    this.readStructure(structure.scene);
    disposeObjectTree(model.scene);
    if (options.sensors) this.buildSensorMarkers(assets.bundle);
    this.frameHome();
    this.placeSun(assets.bundle);
    this.renderer.shadowMap.needsUpdate = true;
    this.depthPass = new DepthPass(this.renderer, this.home);
    if (assets.distances !== undefined) this.buildFieldViews(assets.bundle, assets.distances.spec);
  }

  /** The volume view's pass or the slice view's plane, when the options ask for one. */
  private buildFieldViews(bundle: Bundle, spec: DistanceAtlasSpec): void {
    const field = this.surfaceUniforms as unknown as Record<string, { value: unknown }>;
    if (this.options.field === 'volume' && this.depthPass !== undefined) {
      const box = new Box3();
      for (const volume of this.roomVolumes) box.expandByObject(volume);
      this.volume = new VolumePass(this.renderer, this.depthPass, field, this.compositeUniforms, {
        bundle,
        spec,
        box,
        wallHeight: this.options.wallHeight,
      });
      if (this.options.volume !== undefined) this.volume.setSettings(this.options.volume);
    } else if (this.options.field === 'slice') {
      this.slice = buildSlice(bundle, field, this.options.sliceHeight ?? 1.1);
      this.scene.add(this.slice);
    }
  }

  /**
   * Decodes the distance atlases and keeps every source's distances on the CPU (interleaved
   * uint16, see value-volume.ts); the shader reads one RG half-float 3D texture of the baked
   * value, filled by `updateSurfaces` whenever the sources' values change.
   */
  private async loadDistances(distances: NonNullable<HomeAssets['distances']>): Promise<void> {
    const { spec, images } = distances;
    const planes = new Map<string, Uint8Array[]>();
    for (const image of spec.images) {
      const buffer = images[image.file];
      if (buffer === undefined) throw new Error(`the distance atlas ${image.file} is missing.`);
      planes.set(image.file, await decodeImagePlanes(buffer, spec.tiles.width, spec.tiles.height));
    }
    const plane = (ref: { image: string; channel: number }): Uint8Array => {
      const p = planes.get(ref.image)?.[ref.channel];
      if (p === undefined)
        throw new Error(`the distance atlas ${ref.image} has no channel ${ref.channel}.`);
      return p;
    };
    const ids = Object.keys(spec.fields).filter((id) => id !== OUTSIDE_FIELD);
    if (OUTSIDE_FIELD in spec.fields) ids.push(OUTSIDE_FIELD);
    const fields = ids.map((id) => {
      const field = spec.fields[id];
      if (field === undefined) throw new Error(`the distance atlas has no field ${id}.`);
      return decodeField(plane(field.hi), plane(field.lo), spec);
    });
    this.sourceIds = ids;
    this.distanceSet = distanceSet(spec, ids, fields);
    this.fieldRule = distances.rule ?? 'boundary';
    if (this.bundle !== undefined) {
      this.voxelRegions = roomRegions(spec.grid, this.bundle.rooms, this.bundle.levels);
    }
    const [nx, ny, nz] = spec.grid.dims;
    this.valueBaker = new ValueBaker(this.distanceSet, distances.power);
    const texture = valueVolumeTexture(this.valueBaker.volume.texels, [nx, ny, nz]);
    this.distanceTextures.push(texture);
    this.valueTexture = texture;
    this.idwPower = distances.power;
    const u = this.surfaceUniforms;
    u.valueVolume.value = texture;
    u.atlasOrigin.value.set(...spec.grid.origin);
    u.atlasExtent.value.set(nx, ny, nz).multiplyScalar(spec.grid.voxel_size);
    u.surfaceOffset.value = spec.grid.voxel_size * SURFACE_OFFSET_VOXELS;
  }

  /** Room slots in the shader's colour table, in bundle order. */
  private assignRoomSlots(bundle: Bundle): void {
    bundle.rooms.slice(0, MAX_ROOMS).forEach((room, index) => this.roomSlots.set(room.id, index));
    for (const room of bundle.rooms) this.roomAreas.set(room.id, polygonArea(room.polygon));
  }

  private setLevelCuts(bundle: Bundle, wallHeight: number): void {
    const levels = [...bundle.levels]
      .sort((a, b) => a.elevation - b.elevation)
      .slice(0, MAX_LEVELS);
    this.uniforms.levelCount.value = levels.length;
    levels.forEach((level, i) => {
      const next = levels[i + 1];
      this.uniforms.levelCut.value[i] = level.elevation + Math.min(wallHeight, level.height + 1);
      this.uniforms.levelTop.value[i] = next === undefined ? 1e9 : next.elevation - 1e-3;
    });
    // Openings crossing the cut leave a gap in the lowered wall tops.
    let count = 0;
    for (const opening of bundle.openings) {
      const level = bundle.levels.find((l) => l.id === opening.level);
      if (level === undefined || count >= MAX_OPENINGS) continue;
      if (!(opening.sill < wallHeight && opening.sill + opening.height > wallHeight)) continue;
      const tangent = new Vector2(-opening.normal[2], opening.normal[0]).normalize();
      this.uniforms.openingAxes.value[count]?.set(
        opening.center[0],
        opening.center[2],
        tangent.x,
        tangent.y,
      );
      this.uniforms.openingSize.value[count]?.set(
        opening.width / 2,
        0.45,
        level.elevation + wallHeight,
        0,
      );
      count += 1;
    }
    this.uniforms.openingCount.value = count;
  }

  private makeMaterial(
    kind: string,
    source: Material | undefined,
    options: SceneOptions,
  ): MeshLambertMaterial {
    const standard = source as Partial<MeshStandardMaterial> | undefined;
    const material = new MeshLambertMaterial({ vertexColors: true, side: FrontSide });
    material.name = kind;
    material.color.set(standard?.color ?? 0xffffff);
    const preset = KIND_COLOURS[kind];
    if (preset !== undefined) material.color.setHex(preset, SRGBColorSpace);
    const defines: Record<string, string> = {};
    if (COLOURED_KINDS.has(kind)) defines.ROOM_COLOURS = '';
    if (CUT_KINDS.has(kind)) defines.WALL_CUT = '';
    if (kind === 'wall_top') defines.OPENING_HOLES = '';
    if (
      COLOURED_KINDS.has(kind) &&
      this.distanceTextures.length > 0 &&
      (options.field ?? 'surfaces') === 'surfaces'
    ) {
      defines.SURFACE_IDW = '';
    }
    // The air lies inside the rooms' walls, floors and ceilings: only they can show it.
    const bounds = COLOURED_KINDS.has(kind) && !(kind === 'ceiling' && options.ceiling === 'faded');
    if (bounds && this.distanceTextures.length > 0 && options.field === 'volume') {
      defines.VOLUME_COMPOSITE = '';
    }
    material.defines = defines;
    if (kind === 'window') {
      material.transparent = true;
      material.opacity = Math.min(0.35, standard?.opacity ?? 0.25);
      material.depthWrite = false;
    }
    if (kind === 'ceiling' && options.ceiling === 'faded') {
      material.transparent = true;
      material.opacity = 0.14;
      material.depthWrite = false;
      material.side = DoubleSide;
    }
    material.onBeforeCompile = (shader) => {
      injectSurfaceShader(shader, this.uniforms, true);
      if (defines.SURFACE_IDW !== undefined) {
        Object.assign(shader.uniforms, this.surfaceUniforms);
      }
      if (defines.VOLUME_COMPOSITE !== undefined) {
        Object.assign(shader.uniforms, this.compositeUniforms);
        shader.fragmentShader = shader.fragmentShader
          .replace('#include <common>', `#include <common>\n${COMPOSITE_HEAD}`)
          .replace(
            '#include <dithering_fragment>',
            `#include <dithering_fragment>\n${COMPOSITE_BODY}`,
          );
      }
    };
    this.materials.push(material);
    return material;
  }

  private makeGroundMaterial(): MeshBasicMaterial {
    const material = new MeshBasicMaterial({ vertexColors: true });
    material.name = 'ground';
    this.materials.push(material);
    return material;
  }

  /**
   * A shadow-only plane on the ground, just large enough for the home's shadow: the home's
   * bounding box cast along the sun's direction onto the ground.
   */
  private buildShadowCatcher(towardsSun: Vector3): void {
    const box = new Box3();
    for (const [kind, mesh] of this.meshesByKind) if (kind !== 'ground') box.expandByObject(mesh);
    if (this.groundShadow !== undefined) {
      this.scene.remove(this.groundShadow.mesh);
      this.groundShadow.dispose();
      this.groundShadow = undefined;
    }
    if (box.isEmpty() || towardsSun.y <= 0.02) return;
    let minX = Infinity;
    let maxX = -Infinity;
    let minZ = Infinity;
    let maxZ = -Infinity;
    for (const x of [box.min.x, box.max.x]) {
      for (const y of [box.min.y, box.max.y]) {
        for (const z of [box.min.z, box.max.z]) {
          // A low sun's shadow is longer than the shadow map reaches: capped at 4 × the height.
          const along = y / Math.max(towardsSun.y, 0.25);
          for (const [px, pz] of [
            [x, z],
            [x - towardsSun.x * along, z - towardsSun.z * along],
          ] as const) {
            minX = Math.min(minX, px);
            maxX = Math.max(maxX, px);
            minZ = Math.min(minZ, pz);
            maxZ = Math.max(maxZ, pz);
          }
        }
      }
    }
    const margin = 1;
    const shadowCamera = this.sun.shadow.camera;
    const texel = (shadowCamera.right - shadowCamera.left) / SHADOW_MAP_SIZE;
    this.groundShadow = new GroundShadow(
      { minX: minX - margin, maxX: maxX + margin, minZ: minZ - margin, maxZ: maxZ + margin },
      texel,
      this.sun,
    );
    this.scene.add(this.groundShadow.mesh);
  }

  private makeDepthMaterial(kind: string): MeshDepthMaterial {
    const material = new MeshDepthMaterial({ depthPacking: RGBADepthPacking });
    material.defines = CUT_KINDS.has(kind) ? { WALL_CUT: '' } : {};
    material.onBeforeCompile = (shader) => {
      injectSurfaceShader(shader, this.uniforms, false);
    };
    this.materials.push(material);
    return material;
  }

  /** Merges the model into one mesh per kind, each vertex tagged with its room's slot. */
  private buildModel(model: Object3D, bundle: Bundle, options: SceneOptions): void {
    model.updateMatrixWorld(true);
    const parts = new Map<
      string,
      { geometries: BufferGeometry[]; material: Material | undefined }
    >();
    model.traverse((object) => {
      if (!isMesh(object)) return;
      const { kind, room } = object.userData as { kind?: string; room?: string };
      if (kind === undefined) return;
      const geometry = object.geometry.clone();
      geometry.applyMatrix4(object.matrixWorld);
      for (const name of Object.keys(geometry.attributes)) {
        if (!['position', 'normal', 'color'].includes(name)) geometry.deleteAttribute(name);
      }
      if (!geometry.hasAttribute('color')) {
        const count = geometry.getAttribute('position').count;
        geometry.setAttribute('color', new BufferAttribute(new Float32Array(count * 3).fill(1), 3));
      }
      const slot = room === undefined ? -1 : (this.roomSlots.get(room) ?? -1);
      const count = geometry.getAttribute('position').count;
      geometry.setAttribute(
        'roomIndex',
        new BufferAttribute(new Float32Array(count).fill(slot), 1),
      );
      const entry = parts.get(kind) ?? { geometries: [], material: materialsOf(object)[0] };
      entry.geometries.push(geometry);
      parts.set(kind, entry);
    });
    for (const [kind, { geometries, material }] of parts) {
      if (kind === 'ceiling' && options.ceiling === 'hidden') {
        for (const geometry of geometries) geometry.dispose();
        continue;
      }
      // mergeGeometries returns null when the parts' attributes do not match.
      const merged = mergeGeometries(geometries.map(toIndexed)) as BufferGeometry | null;
      for (const geometry of geometries) geometry.dispose();
      if (merged === null) continue;
      if (kind === 'wall_top') lowerWallTops(merged, bundle, options.wallHeight);
      const mesh = new Mesh(
        merged,
        kind === 'ground' ? this.makeGroundMaterial() : this.makeMaterial(kind, material, options),
      );
      mesh.name = kind;
      mesh.userData = { kind };
      const casts = kind !== 'window' && kind !== 'ground' && kind !== 'ceiling';
      mesh.castShadow = casts;
      // The ground is unlit (its baked occlusion is its shading); the shadow catcher adds the
      // home's shadow where it falls. Shading the whole ground per pixel costs most of a frame.
      // The facade and the context block face away from what could shade them (their own
      // shading comes from the light's angle), so they skip the shadow lookups too.
      mesh.receiveShadow = !['window', 'ground', 'facade', 'context'].includes(kind);
      if (casts) mesh.customDepthMaterial = this.makeDepthMaterial(kind);
      // Glass after everything opaque; the large ground and context block after the home, so the
      // depth test rejects their hidden pixels before they are shaded (cheap on weak GPUs).
      if (kind === 'window') mesh.renderOrder = 2;
      else if (kind === 'ground' || kind === 'context') mesh.renderOrder = 1;
      this.meshesByKind.set(kind, mesh);
      this.home.add(mesh);
    }
    this.applyThemeToModel();
  }

  private readStructure(structure: Object3D): void {
    structure.updateMatrixWorld(true);
    const volumes: Mesh[] = [];
    structure.traverse((object) => {
      const extras = object.userData as Record<string, unknown>;
      if (extras.kind === 'room' && isMesh(object)) {
        volumes.push(object);
      } else if (extras.kind === 'label') {
        const place = extras as unknown as {
          room: string;
          placement: LabelPlace['placement'];
          origin: Vec3;
          direction: Vec3;
          up: Vec3;
          forward: Vec3;
          max_length: number;
          height: number;
        };
        this.labelPlaces.push({
          room: place.room,
          placement: place.placement,
          origin: place.origin,
          direction: place.direction,
          up: place.up,
          forward: place.forward,
          maxLength: place.max_length,
          height: place.height,
        });
      }
    });
    for (const volume of volumes) {
      const mesh = new Mesh(volume.geometry.clone());
      mesh.applyMatrix4(volume.matrixWorld);
      mesh.userData = { room: (volume.userData as { room: string }).room };
      mesh.updateMatrixWorld(true);
      this.roomVolumes.push(mesh);
    }
    disposeObjectTree(structure);
    this.lowerWallLabels();
  }

  /** Wall label places sit high on the walls; with the walls cut they move just below the cut. */
  private lowerWallLabels(): void {
    const bundle = this.bundle;
    if (bundle === undefined) return;
    for (const [index, place] of this.labelPlaces.entries()) {
      if (place.placement !== 'wall') continue;
      const room = bundle.rooms.find((r) => r.id === place.room);
      const level = bundle.levels.find((l) => l.id === room?.level);
      if (level === undefined) continue;
      const top = level.elevation + Math.min(this.options.wallHeight, level.height) - 0.06;
      if (place.origin[1] + place.height <= top) continue;
      this.labelPlaces[index] = {
        ...place,
        origin: [place.origin[0], top - place.height, place.origin[2]],
      };
    }
  }

  private buildSensorMarkers(bundle: Bundle): void {
    const sensors = bundle.sensors;
    if (sensors.length === 0) return;
    const material = new MeshLambertMaterial();
    this.materials.push(material);
    const markers = new InstancedMesh(new SphereGeometry(0.12, 16, 10), material, sensors.length);
    const matrix = new Matrix4();
    sensors.forEach((sensor, i) => {
      matrix.makeTranslation(sensor.position[0], sensor.position[1], sensor.position[2]);
      markers.setMatrixAt(i, matrix);
      markers.setColorAt(i, new Color().setRGB(...SENSOR_GREY, SRGBColorSpace));
      this.sensorIds.push(sensor.sensor);
    });
    markers.name = 'sensors';
    markers.castShadow = false;
    this.sensorMarkers = markers;
    this.scene.add(markers);
  }

  /** Puts the camera at a 3/4 view from above that fits the home (its room volumes). */
  private frameHome(): void {
    const box = new Box3();
    for (const volume of this.roomVolumes) box.expandByObject(volume);
    if (box.isEmpty()) box.setFromObject(this.home);
    box.getCenter(this.homeCentre);
    this.homeRadius = Math.max(1, box.getSize(new Vector3()).length() / 2);
    this.scene.fog = new Fog(this.backdrop, this.homeRadius * 3.2, this.homeRadius * 6);
    this.resetView();
  }

  /** Back to the initial view. Returns whether a render is due. */
  resetView(): boolean {
    this.assertAlive();
    this.flight = undefined;
    const elevation = (VIEW_ELEVATION_DEG * Math.PI) / 180;
    const azimuth = (VIEW_AZIMUTH_DEG * Math.PI) / 180;
    const direction = new Vector3(
      Math.sin(azimuth) * Math.cos(elevation),
      Math.sin(elevation),
      Math.cos(azimuth) * Math.cos(elevation),
    );
    const halfFov = (this.camera.fov * Math.PI) / 360;
    const fit = Math.min(Math.tan(halfFov), Math.tan(halfFov) * this.camera.aspect);
    const distance = (this.homeRadius * 0.92) / Math.sin(Math.atan(fit));
    this.camera.position.copy(this.homeCentre).addScaledVector(direction, distance);
    const { near, far } = depthRange(distance, this.homeRadius);
    this.camera.near = near;
    this.camera.far = far;
    this.camera.updateProjectionMatrix();
    this.camera.lookAt(this.homeCentre);
    this.controls?.target.copy(this.homeCentre);
    this.controls?.update();
    return true;
  }

  /** The camera's position and the point it looks at (the orbit centre), in bundle axes. */
  get cameraPose(): CameraPose {
    const target = this.controls?.target ?? this.homeCentre;
    const p = this.camera.position;
    return { position: [p.x, p.y, p.z], target: [target.x, target.y, target.z] };
  }

  /**
   * Moves the camera to a pose: at once, or in a short flight drawn on the following frames
   * (`render()` asks for frames until it lands). Returns whether a render is due.
   */
  setView(pose: CameraPose, animate: boolean): boolean {
    this.assertAlive();
    this.flight = undefined;
    if (!animate) {
      this.applyPose(new Vector3(...pose.position), new Vector3(...pose.target));
      return true;
    }
    this.flight = new CameraFlight(this.cameraPose, pose, VIEW_FLIGHT_MS);
    return true;
  }

  private applyPose(position: Vector3, target: Vector3): void {
    this.camera.position.copy(position);
    const distance = position.distanceTo(this.homeCentre);
    const { near, far } = depthRange(distance, this.homeRadius);
    this.camera.near = near;
    this.camera.far = far;
    this.camera.updateProjectionMatrix();
    this.camera.lookAt(target);
    this.controls?.target.copy(target);
  }

  /** Advances the flight, if any; returns whether it goes on after this frame. */
  private stepFlight(): boolean {
    const flight = this.flight;
    if (flight === undefined) return false;
    const position = new Vector3();
    const target = new Vector3();
    const done = flight.step(performance.now(), position, target);
    this.applyPose(position, target);
    if (done) this.flight = undefined;
    return !done;
  }

  private placeSun(bundle: Bundle): void {
    const north = new Vector3(...bundle.coordinates.north).setY(0).normalize();
    const east = new Vector3(-north.z, 0, north.x);
    const azimuth = (this.sunAt.azimuth * Math.PI) / 180;
    // Below the horizon the light is off (see applySky); its direction stays just above it.
    const elevation = (Math.max(1, this.sunAt.elevation) * Math.PI) / 180;
    const towardsSun = north
      .multiplyScalar(Math.cos(azimuth))
      .addScaledVector(east, Math.sin(azimuth))
      .multiplyScalar(Math.cos(elevation))
      .setY(Math.sin(elevation))
      .normalize();
    const r = this.homeRadius;
    this.sun.position.copy(this.homeCentre).addScaledVector(towardsSun, r * 3);
    this.sun.target.position.copy(this.homeCentre);
    this.sun.target.updateMatrixWorld();
    this.towardsSun.copy(towardsSun);
    const camera = this.sun.shadow.camera;
    camera.left = -r * 1.3;
    camera.right = r * 1.3;
    camera.top = r * 1.3;
    camera.bottom = -r * 1.3;
    camera.near = r * 0.5;
    camera.far = r * 6;
    camera.updateProjectionMatrix();
    this.buildShadowCatcher(towardsSun);
    if (this.groundShadow !== undefined) this.groundShadow.mesh.visible = this.sunAt.elevation > 0;
  }

  /**
   * Moves the sun (compass azimuth, elevation in degrees): the light's direction, its shadow map
   * (drawn again), and the sky's light and the backdrop by the elevation. Returns whether a
   * render is due.
   */
  setSun(position: SunPosition): boolean {
    this.assertAlive();
    this.sunAt = { ...position };
    if (this.bundle !== undefined) this.placeSun(this.bundle);
    this.applySky();
    this.renderer.shadowMap.needsUpdate = true;
    return true;
  }

  /** Sunlight, sky light and backdrop for the sun's elevation, over the theme's background. */
  private applySky(): void {
    const light = skyLight(this.sunAt.elevation);
    this.sun.intensity = light.sun;
    this.sun.color.setRGB(...sunColour(light.sunWarmth), SRGBColorSpace);
    this.sky.intensity = light.hemisphere;
    const night = new Color().setRGB(...NIGHT_SKY, SRGBColorSpace);
    this.backdrop.copy(this.themeBackdrop).lerp(night, light.night * NIGHT_BACKDROP_MIX);
    (this.scene.fog as Fog | null)?.color.copy(this.backdrop);
  }

  /**
   * Orbit, pan and zoom with mouse and touch. `onChange` is called whenever the view moved; the
   * element then asks for a frame (there is no loop: damping runs on the frames it requests).
   */
  enableControls(onChange: () => void): void {
    this.assertAlive();
    const controls = new OrbitControls(this.camera, this.canvas);
    controls.target.copy(this.homeCentre);
    controls.enableDamping = true;
    controls.dampingFactor = 0.18;
    controls.maxPolarAngle = Math.PI * 0.49;
    controls.minDistance = 2;
    controls.maxDistance = this.homeRadius * 6;
    controls.addEventListener('change', onChange);
    // Grabbing the view stops a flight to a stored view where it is.
    controls.addEventListener('start', () => {
      this.flight = undefined;
    });
    controls.update();
    this.controls = controls;
  }

  /** Takes the room colours and labels and the sensor colours. Returns whether a render is due. */
  update(values: SceneValues): boolean {
    this.assertAlive();
    let changed = false;
    const colour = new Color();
    for (const [room, display] of Object.entries(values.rooms)) {
      const slot = this.roomSlots.get(room);
      if (slot === undefined) continue;
      const target = this.uniforms.roomColours.value[slot];
      if (target === undefined) continue;
      const next = new Vector4(0, 0, 0, 0);
      // The volume and slice views draw the model in its own colours; the field is the colour.
      const fieldView = this.options.field === 'volume' || this.options.field === 'slice';
      if (display.colour !== null && !fieldView) {
        colour.setRGB(...display.colour, SRGBColorSpace);
        next.set(colour.r, colour.g, colour.b, 1);
      }
      if (!next.equals(target)) {
        target.copy(next);
        changed = true;
      }
      if (this.options.labels && this.updateLabel(room, display)) changed = true;
    }
    // The threshold view first: turning it off hands the colour scale back to the values.
    if (values.threshold !== undefined && this.valueBaker !== undefined) {
      if (this.showShares(values.threshold)) {
        changed = true;
        this.volume?.restart();
      }
    }
    if (values.surfaces !== undefined && this.distanceTextures.length > 0) {
      if (this.updateSurfaces(values.surfaces)) {
        changed = true;
        this.volume?.restart();
      }
    }
    if (this.sensorMarkers !== undefined) {
      let markersChanged = false;
      const current = new Color();
      const markers = this.sensorMarkers;
      for (const [i, id] of this.sensorIds.entries()) {
        const rgb = values.sensors[id] ?? SENSOR_GREY;
        colour.setRGB(...rgb, SRGBColorSpace);
        markers.getColorAt(i, current);
        if (!current.equals(colour)) {
          markers.setColorAt(i, colour);
          markersChanged = true;
        }
      }
      if (markersChanged && markers.instanceColor !== null) {
        markers.instanceColor.needsUpdate = true;
        changed = true;
      }
    }
    return changed;
  }

  /** Hands the sources' values and the colour scale to the surfaces shader. */
  private updateSurfaces(surfaces: NonNullable<SceneValues['surfaces']>): boolean {
    const u = this.surfaceUniforms;
    let changed = false;
    const values = this.sourceIds.map((id) => surfaces.sources[id] ?? null);
    const baker = this.valueBaker;
    this.idwPower = surfaces.power;
    const regions = this.regionsFor(surfaces.boundaries ?? {}, surfaces.outdoor ?? null);
    if (
      baker !== undefined &&
      (baker.update(values, surfaces.power, regions?.table, regions?.values) ||
        !this.hasSourceValues)
    ) {
      this.hasSourceValues = true;
      if (this.valueTexture !== undefined) this.valueTexture.needsUpdate = true;
      // While the threshold view shows its shares, the values wait in their own texture.
      if (!this.sharesShown) {
        u.valueReference.value = baker.volume.reference;
        changed = true;
      }
    }
    if (this.sharesShown) return changed;
    const scale = surfaces.scale;
    const scaleKey = JSON.stringify([scale, surfaces.diverging, surfaces.ramp.length]);
    if (scaleKey !== this.scaleKey) {
      this.scaleKey = scaleKey;
      u.scaleParams.value.set(scale.min, scale.comfort, scale.max, scale.steps);
      u.scaleFlags.value.set(surfaces.diverging ? 1 : 0, scale.discrete ? 1 : 0);
      this.setRamp((t) => surfaces.ramp[Math.round(t * (surfaces.ramp.length - 1))] ?? [0, 0, 0]);
      changed = true;
    }
    return changed;
  }

  /**
   * Which sources reach each region and how strongly, and the outside field's value per region
   * (`regionSources`); the table object stays the same while the gains do, so the baker bakes
   * in full only when they change. Undefined without regions.
   */
  private regionsFor(
    boundaries: Readonly<Record<string, RoomBoundary | null>>,
    outdoor: number | null,
  ): { table: RegionTable; values: (number | null)[] } | undefined {
    const regions = this.voxelRegions;
    const bundle = this.bundle;
    if (regions === undefined || bundle === undefined) return undefined;
    const { count, gains, values, boundary } = regionSources(
      bundle.rooms,
      bundle.sensors,
      this.sourceIds,
      OUTSIDE_FIELD,
      this.fieldRule,
      boundaries,
      outdoor,
    );
    const key = gains.join();
    if (key !== this.regionKey || this.regionTable === undefined) {
      this.regionKey = key;
      this.regionTable = { regions, count, gains, boundary };
    }
    return { table: this.regionTable, values };
  }

  /** The shaders' 256 × 1 colour ramp: `colourAt(t)` for t from 0 to 1 (sRGB). */
  private setRamp(colourAt: (t: number) => Rgb): void {
    const u = this.surfaceUniforms;
    const texels = new Uint8Array(256 * 4);
    for (let i = 0; i < 256; i += 1) {
      const [r, g, b] = colourAt(i / 255);
      texels.set([Math.round(r * 255), Math.round(g * 255), Math.round(b * 255), 255], i * 4);
    }
    u.scaleRamp.value?.dispose();
    const texture = new DataTexture(texels, 256, 1, RGBAFormat);
    texture.colorSpace = SRGBColorSpace;
    // 256 steps are finer than the eye sees on a ramp: the nearest texel is one fetch where
    // filtering a 256 × 1 texture reads four.
    texture.minFilter = NearestFilter;
    texture.magFilter = NearestFilter;
    texture.needsUpdate = true;
    u.scaleRamp.value = texture;
  }

  /**
   * The threshold view (null: off): bakes, per voxel, the share of the range's time the
   * interpolated value was above (or below) the threshold into a volume of its own, and shows
   * it in place of the values, on a ramp from `none` (share 0) to `full` (share 1). Off, the
   * values' volume and scale come back. Returns whether a render is due.
   */
  private showShares(threshold: ThresholdSteps | null): boolean {
    const u = this.surfaceUniforms;
    const set = this.distanceSet;
    const baker = this.valueBaker;
    if (set === undefined || baker === undefined) return false;
    if (threshold === null) {
      if (this.shareKey === '') return false;
      this.shareKey = '';
      this.shareBake = undefined;
      if (this.shareTimer !== undefined) clearTimeout(this.shareTimer);
      this.shareTimer = undefined;
      if (!this.sharesShown) return false;
      this.sharesShown = false;
      u.valueVolume.value = this.valueTexture ?? null;
      u.valueReference.value = baker.volume.reference;
      // The next values bring their scale back.
      this.scaleKey = '';
      return true;
    }
    const ids = this.sourceIds;
    let table: RegionTable | undefined;
    const steps = pickShareSteps(threshold.steps).map((step) => {
      const regions = this.regionsFor(step.boundaries ?? {}, step.outdoor ?? null);
      // Every step's rooms weigh their openings the same (windows count as closed in history).
      table ??= regions?.table;
      return {
        length: step.length,
        values: ids.map((id) => step.sources[id] ?? null),
        ...(regions === undefined ? {} : { boundaryValues: regions.values }),
      };
    });
    const key = JSON.stringify([
      threshold.value,
      threshold.below,
      threshold.none,
      threshold.full,
      steps,
      this.idwPower,
    ]);
    if (key === this.shareKey) return false;
    this.shareKey = key;
    // The bake takes voxels × steps × sources multiply-adds (about a second for a week of hours
    // in the example home on a slow CPU): it runs in slices between tasks, so the page stays
    // responsive, and the shares replace what is shown when it is done.
    if (this.shareTimer !== undefined) clearTimeout(this.shareTimer);
    const bake = new ShareBake(
      set,
      steps,
      threshold.value,
      threshold.below,
      this.idwPower,
      undefined,
      table,
    );
    this.shareBake = bake;
    let applied = false;
    let synchronous = true;
    const slice = (): void => {
      this.shareTimer = undefined;
      if (this.disposed || this.shareBake !== bake) return;
      if (!bake.run(SHARE_SLICE_VOXELS)) {
        this.shareTimer = setTimeout(slice, 0);
        return;
      }
      this.shareBake = undefined;
      if (this.shareKey !== key) return;
      this.applyShares(bake.texels, threshold);
      this.volume?.restart();
      applied = true;
      // A bake that ends in a later task asks for the frame itself.
      if (!synchronous) this.onAsyncChange?.();
    };
    slice();
    synchronous = false;
    return applied;
  }

  /** Shows baked shares: their texture in place of the values', on the share ramp. */
  private applyShares(texels: Uint16Array, threshold: ThresholdSteps): void {
    const u = this.surfaceUniforms;
    const set = this.distanceSet;
    if (set === undefined) return;
    const [nx, ny, nz] = set.dims;
    this.shareTexture?.dispose();
    const texture = valueVolumeTexture(texels, [nx, ny, nz]);
    this.shareTexture = texture;
    this.sharesShown = true;
    u.valueVolume.value = texture;
    u.valueReference.value = 0;
    // Shares 0..1 on a plain sequential ramp.
    u.scaleParams.value.set(0, 0.5, 1, 9);
    u.scaleFlags.value.set(0, 0);
    const { none, full } = threshold;
    this.setRamp((t) => [
      none[0] + (full[0] - none[0]) * t,
      none[1] + (full[1] - none[1]) * t,
      none[2] + (full[2] - none[2]) * t,
    ]);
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

  /** Draws a room's label anew when its text changed. */
  private updateLabel(room: string, display: RoomDisplay): boolean {
    const text = `${display.name}\n${display.value}\n${display.colour?.join(',') ?? ''}`;
    const existing = this.labels.get(room);
    if (existing?.text === text) return false;
    const pixelRatio = Math.max(1, Math.min(3, window.devicePixelRatio));
    const canvas = document.createElement('canvas');
    const context = canvas.getContext('2d');
    if (context === null) return false;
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
    context.fillStyle = `#${this.backdrop.getHexString(SRGBColorSpace)}e0`;
    context.beginPath();
    context.roundRect(0.5, 0.5, width - 1, height - 1, 6);
    context.fill();
    context.fillStyle = `#${this.foreground.getHexString(SRGBColorSpace)}`;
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
      context.strokeStyle = `#${this.foreground.getHexString(SRGBColorSpace)}55`;
      context.stroke();
    }
    const texture = new CanvasTexture(canvas);
    texture.colorSpace = SRGBColorSpace;
    texture.minFilter = LinearFilter;
    texture.generateMipmaps = false;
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
      this.scene.add(sprite);
      this.labels.set(room, { sprite, texture, text, width, height });
    } else {
      existing.texture.dispose();
      existing.sprite.material.map = texture;
      existing.sprite.material.needsUpdate = true;
      Object.assign(existing, { texture, text, width, height });
    }
    this.lastLabelView.identity(); // force placement on the next frame
    return true;
  }

  /** Chooses the label places for the current view and sizes the sprites in CSS pixels. */
  private placeLabels(): void {
    if (this.labels.size === 0) return;
    this.camera.updateMatrixWorld();
    const view = this.camera.matrixWorldInverse.clone().premultiply(this.camera.projectionMatrix);
    if (view.equals(this.lastLabelView)) return;
    this.lastLabelView.copy(view);
    const point = new Vector3();
    const project = (p: Vec3): Vec3 => {
      point.set(p[0], p[1], p[2]).project(this.camera);
      return [point.x, point.y, point.z];
    };
    const eye: Vec3 = [this.camera.position.x, this.camera.position.y, this.camera.position.z];
    // Places the model hides are dropped: the depth of the drawn model, read back small.
    const depth = this.depthPass?.snapshot(this.camera, this.cssWidth / 3, this.cssHeight / 3);
    const ranked = rankLabelPlaces(this.labelPlaces, eye, project, {
      ...(depth === undefined ? {} : { sees: (p: Vec3) => depth.sees(p) }),
      current: this.currentPlaces,
    });
    // Larger rooms first: their labels are laid out first and keep their best places.
    const order = [...this.labels.keys()].sort(
      (a, b) => (this.roomAreas.get(b) ?? 0) - (this.roomAreas.get(a) ?? 0),
    );
    const boxOf = (room: string, place: { centre: Vec3 }): ScreenBox => {
      const [x, y] = project(place.centre);
      const label = this.labels.get(room);
      const cx = ((x + 1) / 2) * this.cssWidth;
      const cy = ((1 - y) / 2) * this.cssHeight;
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
    this.labelBoxes = [];
    for (const [room, place] of chosen) {
      this.currentPlaces.set(room, place.source);
      this.labelBoxes.push({ room, place: place.place, box: boxOf(room, place) });
    }
    const perPixel = 2 / (this.cssHeight * this.camera.projectionMatrix.elements[5]);
    for (const [room, label] of this.labels) {
      const place = chosen.get(room);
      label.sprite.visible = place !== undefined;
      if (place === undefined) continue;
      label.sprite.position.set(...place.centre);
      label.sprite.scale.set(label.width * perPixel, label.height * perPixel, 1);
    }
  }

  /** Lights up a room (hover); null for none. Returns whether a render is due. */
  setHighlight(room: string | null): boolean {
    const slot = room === null ? -1 : (this.roomSlots.get(room) ?? -1);
    if (slot === this.uniforms.highlightRoom.value) return false;
    this.uniforms.highlightRoom.value = slot;
    return true;
  }

  /**
   * In surfaces mode, the interpolated surface under a point of the canvas (CSS pixels): the
   * wall, floor or ceiling point the ray meets first, its room, and where the shader samples the
   * value volume for it (0.75 voxel along the surface normal). Null off such surfaces.
   */
  surfacePointAt(x: number, y: number): SurfacePoint | null {
    const set = this.distanceSet;
    if (set === undefined) return null;
    const hit = this.surfaceHitAt(x, y);
    if (hit === undefined || !COLOURED_KINDS.has(hit.object.name)) return null;
    const room = this.roomOfHit(hit);
    if (room === null || hit.face == null) return null;
    const normal = (hit.normal ?? hit.face.normal).clone().normalize();
    const sample = hit.point
      .clone()
      .addScaledVector(normal, this.surfaceUniforms.surfaceOffset.value);
    return {
      room,
      point: [hit.point.x, hit.point.y, hit.point.z],
      samplePoint: [sample.x, sample.y, sample.z],
    };
  }

  /** The interpolated value the shader shows at a sample point, null where it draws grey. */
  surfaceValue(samplePoint: Vec3): number | null {
    const set = this.distanceSet;
    const baker = this.valueBaker;
    if (set === undefined || baker === undefined || !this.hasSourceValues) return null;
    return sampleValueVolume(set, baker.volume, samplePoint);
  }

  /**
   * The room under a point of the canvas (CSS pixels from its top left), or null: the room of
   * the first surface the ray meets that the cut left standing, or else the first room volume.
   */
  roomAt(x: number, y: number): string | null {
    const hit = this.surfaceHitAt(x, y);
    if (hit !== undefined) return this.roomOfHit(hit);
    const volume = this.raycaster.intersectObjects(this.roomVolumes, false)[0];
    return volume === undefined ? null : (volume.object.userData as { room: string }).room;
  }

  /**
   * The first hit on a drawn, opaque surface below the wall cut under a canvas point (CSS px);
   * the ray stays in `raycaster` for further casts.
   */
  surfaceHitAt(x: number, y: number): Intersection<Mesh> | undefined {
    const ndc = canvasToNdc(x, y, this.cssWidth, this.cssHeight);
    this.raycaster.setFromCamera(new Vector2(ndc.x, ndc.y), this.camera);
    return this.firstSurfaceHit(this.raycaster);
  }

  /** The room of a surface hit (its vertices' room slot), or null. */
  roomOfHit(hit: Intersection<Mesh>): string | null {
    const index = hit.object.geometry.getAttribute('roomIndex');
    const slot = hit.face === null || hit.face === undefined ? -1 : index.getX(hit.face.a);
    return roomOfSlot(this.roomSlots, slot);
  }

  /** The first hit on a drawn, opaque surface below the wall cut. */
  private firstSurfaceHit(raycaster: Raycaster): Intersection<Mesh> | undefined {
    const targets = [...this.meshesByKind.values()].filter(
      (mesh) =>
        mesh.name !== 'window' && !(mesh.name === 'ceiling' && this.options.ceiling !== 'shown'),
    );
    return raycaster
      .intersectObjects<Mesh>(targets, false)
      .find((h) => !(CUT_KINDS.has(h.object.name) && this.isCutAway(h.point.y)));
  }

  /** Whether a height (world Y) lies in a level's cut band. */
  private isCutAway(y: number): boolean {
    const { levelCount, levelCut, levelTop } = this.uniforms;
    for (let i = 0; i < levelCount.value; i += 1) {
      if (y > (levelCut.value[i] ?? 0) && y < (levelTop.value[i] ?? 0)) return true;
    }
    return false;
  }

  /** Follows the dashboard theme. Returns whether a render is due. */
  setTheme(theme: SceneTheme): boolean {
    this.assertAlive();
    this.themeBackdrop.setStyle(theme.background);
    this.foreground.setStyle(theme.foreground);
    // The backdrop is the theme's background under the sky; fog keeps a copy of its colour.
    this.applySky();
    this.applyThemeToModel();
    // Labels carry the theme's colours: redraw them.
    for (const label of this.labels.values()) label.text = '';
    return true;
  }

  private applyThemeToModel(): void {
    const ground = this.meshesByKind.get('ground')?.material as MeshBasicMaterial | undefined;
    ground?.color.copy(this.backdrop).lerp(this.foreground, 0.05);
    const context = this.meshesByKind.get('context')?.material as MeshLambertMaterial | undefined;
    context?.color.copy(this.backdrop).lerp(this.foreground, 0.1).lerp(new Color(0xffffff), 0.35);
    this.renderer.shadowMap.needsUpdate = true;
  }

  /** Sets the drawing size in CSS pixels. Returns whether a render is due. */
  resize(width: number, height: number): boolean {
    this.assertAlive();
    if (width <= 0 || height <= 0) return false;
    this.cssWidth = width;
    this.cssHeight = height;
    this.renderer.setSize(width, height, false);
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
    this.lastLabelView.identity();
    const buffer = this.renderer.getDrawingBufferSize(new Vector2());
    this.volume?.resize(buffer.x, buffer.y);
    return true;
  }

  /** Draws one frame. Returns whether another frame is wanted (the view is still settling). */
  render(): boolean {
    this.assertAlive();
    const flying = this.stepFlight();
    const moving = (this.controls?.update() ?? false) || flying;
    // The volume view marches before the frame; it wants more frames until it has converged.
    const refining = this.volume?.prepare(this.camera, moving) ?? false;
    // Labels move to new places once the view holds still, not while it moves.
    if (!moving) this.placeLabels();
    this.draw();
    return moving || refining;
  }

  /** Draws the scene; first bakes the ground shadow when the shadow map is due. */
  draw(): void {
    this.groundShadow?.prepare(this.renderer, this.scene);
    this.renderer.render(this.scene, this.camera);
  }

  /** After the browser restored a lost context: three.js re-uploads everything; redo shadows. */
  contextRestored(): void {
    this.renderer.shadowMap.needsUpdate = true;
    this.lastLabelView.identity();
    this.volume?.restart();
  }

  /** Frees every GPU resource and the WebGL context. The scene cannot be used afterwards. */
  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    this.controls?.dispose();
    for (const label of this.labels.values()) {
      label.texture.dispose();
      label.sprite.material.dispose();
    }
    this.labels.clear();
    this.sensorMarkers?.dispose();
    this.scene.traverse((object) => {
      if (isMesh(object)) object.geometry.dispose();
      for (const material of materialsOf(object)) material.dispose();
    });
    for (const material of this.materials) material.dispose();
    for (const volume of this.roomVolumes) volume.geometry.dispose();
    for (const texture of this.distanceTextures) texture.dispose();
    this.volume?.dispose();
    this.depthPass?.dispose();
    this.surfaceUniforms.scaleRamp.value?.dispose();
    this.shareTexture?.dispose();
    if (this.shareTimer !== undefined) clearTimeout(this.shareTimer);
    this.shareBake = undefined;
    this.groundShadow?.dispose();
    this.sun.shadow.dispose();
    this.scene.clear();
    this.renderer.dispose();
    // Release the context now rather than at garbage collection: pages get only a few.
    this.renderer.forceContextLoss();
  }

  private assertAlive(): void {
    if (this.disposed) throw new Error('HomeScene: used after dispose()');
  }
}

/**
 * The byte planes of a PNG, decoded by the browser exactly: no premultiplication, no colour
 * conversion (the atlases have no alpha and no colour chunks). One plane per RGB channel.
 */
async function decodeImagePlanes(
  buffer: ArrayBuffer,
  width: number,
  height: number,
): Promise<Uint8Array[]> {
  const bitmap = await createImageBitmap(new Blob([buffer], { type: 'image/png' }), {
    premultiplyAlpha: 'none',
    colorSpaceConversion: 'none',
  });
  if (bitmap.width !== width || bitmap.height !== height) {
    bitmap.close();
    throw new Error('a distance atlas image has the wrong size.');
  }
  const canvas = new OffscreenCanvas(width, height);
  const context = canvas.getContext('2d', { willReadFrequently: true });
  if (context === null) throw new Error('no 2D canvas to read the distance atlases.');
  context.drawImage(bitmap, 0, 0);
  bitmap.close();
  const { data } = context.getImageData(0, 0, width, height, { colorSpace: 'srgb' });
  return [0, 1, 2].map((channel) => {
    const plane = new Uint8Array(width * height);
    for (let p = 0; p < plane.length; p += 1) plane[p] = data[p * 4 + channel] ?? 0;
    return plane;
  });
}

function toIndexed(geometry: BufferGeometry): BufferGeometry {
  if (geometry.index !== null) return geometry;
  const count = geometry.getAttribute('position').count;
  geometry.setIndex(Array.from({ length: count }, (_, i) => i));
  return geometry;
}

/** Moves the wall tops from ceiling height down to the cut, where they cap the cut walls. */
function lowerWallTops(geometry: BufferGeometry, bundle: Bundle, wallHeight: number): void {
  const position = geometry.getAttribute('position');
  for (let i = 0; i < position.count; i += 1) {
    const y = position.getY(i);
    for (const level of bundle.levels) {
      const ceiling = level.elevation + level.height;
      if (Math.abs(y - ceiling) < 0.03 && wallHeight < level.height) {
        position.setY(i, level.elevation + wallHeight);
        break;
      }
    }
  }
  position.needsUpdate = true;
  geometry.computeBoundingBox();
  geometry.computeBoundingSphere();
}

function disposeObjectTree(root: Object3D): void {
  root.traverse((object) => {
    if (isMesh(object)) object.geometry.dispose();
    for (const material of materialsOf(object)) material.dispose();
  });
}
