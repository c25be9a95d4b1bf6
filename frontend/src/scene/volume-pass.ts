/**
 * The volume view: the rooms' air, coloured by the interpolated field and made opaque by a
 * transfer function, ray marched and composited over the drawn model (the slice view's plane
 * is in slice-view.ts, the rooms' air mask in air-mask.ts).
 *
 * Progressive refinement. Rendering is on demand, so the pass keeps state between frames:
 * - while the view moves (or on the first frame of a new view) it marches a fast image: a quarter
 *   of the resolution, FAST_STEPS samples per ray, no jitter, shown at once;
 * - once the view holds still it marches REFINE_FRAMES frames at half resolution with
 *   REFINE_STEPS jittered samples each (a new hash seed per frame), keeping their running mean in
 *   an 8-bit target; after the last one it marches no more (`prepare` returns false,
 *   so the card asks for no further frames) until the view, the values or the size change.
 *
 * Depth: rays stop at the opaque model's depth (`DepthPass`, with the picture's cuts), so no fog
 * is drawn in front of a wall that hides it. For the refined image that depth is drawn at full
 * resolution and reduced to the march's keeping the nearest depth of each footprint, so not even
 * a reduced pixel that a wall's edge only crosses marches past the wall; the fast image draws the
 * depth at its own resolution (the march's cost while moving is mostly that of the passes, not
 * of the samples).
 *
 * Compositing: the model's own fragment shaders blend the image over their colour
 * (COMPOSITE_BODY, define VOLUME_COMPOSITE), upsampled by depth against the fragment's own
 * distance, so fog never spills over an edge of the picture (onto the background beyond the
 * home's outline, onto a wall top beside the air) and no full-screen pass is drawn. The sensor
 * markers are drawn over the air, so they stay in sight.
 */
import {
  BackSide,
  Box3,
  BoxGeometry,
  BufferGeometry,
  type Camera,
  type PerspectiveCamera,
  CustomBlending,
  Data3DTexture,
  LinearFilter,
  Matrix4,
  OrthographicCamera,
  PlaneGeometry,
  WebGL3DRenderTarget,
  Mesh,
  NoBlending,
  RedFormat,
  Scene,
  ShaderMaterial,
  UnsignedByteType,
  Vector2,
  Vector3,
  Vector4,
  WebGLRenderTarget,
  type WebGLRenderer,
  AddEquation,
  ConstantAlphaFactor,
  OneMinusConstantAlphaFactor,
  type IUniform,
  type Texture,
} from 'three';

import type { DistanceAtlasSpec } from '../distance-atlas.js';
import type { Bundle } from '../home.js';
import { DepthPass } from './depth-pass.js';
import { airTop, roomMask } from './air-mask.js';
import {
  AIR_BAKE_FRAGMENT,
  AIR_BAKE_VERTEX,
  DEPTH_REDUCE_FRAGMENT,
  MARCH_FRAGMENT,
  MARCH_VERTEX,
  MAX_STEPS,
  REDUCE_VERTEX,
} from './shaders/volume.js';

/** Samples per ray of the fast image, and its resolution relative to the drawing buffer. */
export const FAST_STEPS = 12;
export const FAST_SCALE = 0.25;
/**
 * Samples per ray of each refinement frame, their resolution (the fog varies slowly; the
 * composite upsamples it by depth), and the number of frames to a converged image.
 */
export const REFINE_STEPS = 24;
export const REFINE_SCALE = 0.5;
export const REFINE_FRAMES = 8;

/** The transfer function as the shader takes it (`transferUniform` of transfer-function.ts). */
export interface VolumeSettings {
  transfer: readonly [number, number, number, number];
}

/** Where the refinement stands: frames added up, and whether the image is final. */
export interface VolumeProgress {
  frames: number;
  converged: boolean;
  /** Whether the last frame was the fast image of a moving view. */
  fast: boolean;
}

export type Uniforms = Record<string, IUniform>;

/**
 * The parts of the model that can hide the rooms' air, and the only ones whose depth the rays
 * stop at: its shell. Frames, doors, railings, the ground and the storeys below are left out
 * (a ray passing a window frame only adds the air behind it, and those parts show no fog), which
 * saves a third of the depth pass's vertices.
 */
export const AIR_SHELL = new Set(['wall', 'wall_top', 'floor', 'ceiling', 'facade']);

/** What the model's materials read to blend the volume image over themselves (COMPOSITE_HEAD). */
export interface VolumeCompositeUniforms {
  volumeImage: { value: Texture | null };
  volumeStop: { value: Texture | null };
  volumeFrame: { value: Vector2 };
  volumeShown: { value: number };
}

/** The composite uniforms with nothing to show (weight 0) until a pass fills them. */
export function compositeUniforms(): VolumeCompositeUniforms {
  return {
    volumeImage: { value: null },
    volumeStop: { value: null },
    volumeFrame: { value: new Vector2(1, 1) },
    volumeShown: { value: 0 },
  };
}

/** Defines of a material that reads the baked value volume (as the surfaces shader). */
export function fieldDefines(): Record<string, string> {
  return { SURFACE_IDW: '' };
}

/** A scene of one pass: one mesh, never culled (its shader decides where it draws). */
function passScene(geometry: BufferGeometry, material: ShaderMaterial): Scene {
  const scene = new Scene();
  const mesh = new Mesh(geometry, material);
  mesh.frustumCulled = false;
  scene.add(mesh);
  return scene;
}

/** Sets a material's uniform when the material has it. */
function setUniform(material: ShaderMaterial, name: string, value: unknown): void {
  const uniform = material.uniforms[name];
  if (uniform !== undefined) uniform.value = value;
}

/**
 * Draws `scene` into `target` (into `layer` of a 3D target), or for each layer of `layers` after
 * `before(layer)`: no automatic clear (`clear` clears the colour to transparent black first) and
 * without the shadow map, whose pending update is kept for the frame. The renderer's target and
 * settings are restored.
 */
function drawPass(
  renderer: WebGLRenderer,
  target: WebGLRenderTarget,
  scene: Scene,
  camera: Camera,
  options: { clear?: boolean; layers?: number; before?: (layer: number) => void } = {},
): void {
  const previous = renderer.getRenderTarget();
  const autoClear = renderer.autoClear;
  const shadowUpdate = renderer.shadowMap.needsUpdate;
  const shadowEnabled = renderer.shadowMap.enabled;
  renderer.shadowMap.enabled = false;
  renderer.autoClear = false;
  for (let layer = 0; layer < (options.layers ?? 1); layer += 1) {
    options.before?.(layer);
    renderer.setRenderTarget(target, layer);
    if (options.clear === true) {
      const alpha = renderer.getClearAlpha();
      renderer.setClearAlpha(0);
      renderer.clear(true, false, false);
      renderer.setClearAlpha(alpha);
    }
    renderer.render(scene, camera);
  }
  renderer.setRenderTarget(previous);
  renderer.autoClear = autoClear;
  renderer.shadowMap.enabled = shadowEnabled;
  renderer.shadowMap.needsUpdate = shadowUpdate;
}

export class VolumePass {
  private readonly marchScene: Scene;
  private readonly march: ShaderMaterial;
  private readonly boxGeometry: BoxGeometry;
  private readonly mask: Data3DTexture;
  /** Colour and opacity factor per voxel (AIR_BAKE_FRAGMENT); re-baked when `airDirty`. */
  private readonly air: WebGL3DRenderTarget;
  private readonly bakeScene: Scene;
  private readonly bakeMaterial: ShaderMaterial;
  private readonly bakeCamera = new OrthographicCamera();
  private readonly bakeGeometry = new PlaneGeometry(2, 2);
  private airDirty = true;
  private readonly depth: DepthPass;
  private readonly reduceScene: Scene;
  private readonly reduceMaterial: ShaderMaterial;
  private readonly fastTarget: WebGLRenderTarget;
  /** The fast image's depth (packed) and where its rays stop (distances), at its resolution. */
  private readonly fastDepth: WebGLRenderTarget;
  private readonly fastStop: WebGLRenderTarget;
  private readonly fullTarget: WebGLRenderTarget;
  private readonly fullStop: WebGLRenderTarget;
  /** The opaque model's depth at the drawing buffer's resolution (for the refined image). */
  private readonly pictureDepth: WebGLRenderTarget;
  private readonly lastView = new Matrix4();
  private readonly viewNow = new Matrix4();
  private frames = 0;
  private fast = false;
  private width = 1;
  private height = 1;

  constructor(
    private readonly renderer: WebGLRenderer,
    depth: DepthPass,
    field: Uniforms,
    private readonly composite: VolumeCompositeUniforms,
    options: {
      bundle: Bundle;
      spec: DistanceAtlasSpec;
      box: Box3;
      /** The walls' cut above each floor (m); the air above it is not drawn. */
      wallHeight: number;
    },
  ) {
    this.depth = depth;
    const [nx, ny, nz] = options.spec.grid.dims;
    this.mask = new Data3DTexture(
      roomMask(options.bundle, options.spec, options.wallHeight),
      nx,
      ny,
      nz,
    );
    this.mask.format = RedFormat;
    this.mask.type = UnsignedByteType;
    this.mask.minFilter = LinearFilter;
    this.mask.magFilter = LinearFilter;
    this.mask.unpackAlignment = 1;
    this.mask.needsUpdate = true;
    // Layers along Y, the grid's shortest axis: texel (i, k) of layer j is voxel (i, j, k).
    this.air = new WebGL3DRenderTarget(nx, nz, ny, {
      type: UnsignedByteType,
      minFilter: LinearFilter,
      magFilter: LinearFilter,
      depthBuffer: false,
      generateMipmaps: false,
    });
    // Extremes at transfer-function.ts's default opacity of 0.8 per metre (-ln 0.2 = 1.61)
    // until the card sets its own (not imported: it would split that module into a chunk).
    const transfer = { value: new Vector4(0, 0, 1.61, 0.2) };
    this.bakeMaterial = new ShaderMaterial({
      name: 'volume-air-bake',
      vertexShader: AIR_BAKE_VERTEX,
      fragmentShader: AIR_BAKE_FRAGMENT,
      defines: fieldDefines(),
      uniforms: {
        ...field,
        roomMask: { value: this.mask },
        airLayer: { value: 0 },
        volumeTransfer: transfer,
      },
      depthTest: false,
      depthWrite: false,
    });
    this.bakeScene = passScene(this.bakeGeometry, this.bakeMaterial);
    this.fastTarget = this.makeTarget(1, 1);
    this.fullTarget = this.makeTarget(1, 1);
    this.fastDepth = DepthPass.makeTarget(1, 1);
    this.fastStop = this.makeTarget(1, 1);
    this.fullStop = this.makeTarget(1, 1);
    this.pictureDepth = DepthPass.makeTarget(1, 1);
    // The march's box ends at the highest level's shown air.
    const box = options.box.clone();
    const tops = options.bundle.levels.map((level) => airTop(level, options.wallHeight));
    if (tops.length > 0) box.max.y = Math.min(box.max.y, Math.max(...tops));
    this.march = new ShaderMaterial({
      name: 'volume-march',
      vertexShader: MARCH_VERTEX,
      fragmentShader: MARCH_FRAGMENT,
      uniforms: {
        atlasOrigin: field.atlasOrigin ?? { value: new Vector3() },
        atlasExtent: field.atlasExtent ?? { value: new Vector3(1, 1, 1) },
        stopDistance: { value: null },
        airVolume: { value: this.air.texture },
        boxMin: { value: box.min.clone() },
        boxMax: { value: box.max.clone() },
        stepCount: { value: FAST_STEPS },
        frameSeed: { value: -1 },
        volumeTransfer: transfer,
      },
      side: BackSide,
      depthTest: false,
      depthWrite: false,
    });
    const size = box.getSize(new Vector3());
    const geometry = new BoxGeometry(size.x, size.y, size.z);
    const centre = box.getCenter(new Vector3());
    geometry.translate(centre.x, centre.y, centre.z);
    this.boxGeometry = geometry;
    this.marchScene = passScene(geometry, this.march);
    this.reduceMaterial = new ShaderMaterial({
      name: 'volume-depth-reduce',
      vertexShader: REDUCE_VERTEX,
      fragmentShader: DEPTH_REDUCE_FRAGMENT,
      uniforms: {
        fullDepth: { value: null },
        fullSize: { value: new Vector2(1, 1) },
        footprint: { value: 1 },
        margin: { value: 0 },
        cameraNear: { value: 0.1 },
        cameraFar: { value: 100 },
      },
      side: BackSide,
      depthTest: false,
      depthWrite: false,
    });
    this.reduceScene = passScene(this.boxGeometry, this.reduceMaterial);
  }

  /** An 8-bit RGBA target, filtered: for images and for stop distances. */
  private makeTarget(width: number, height: number): WebGLRenderTarget {
    return new WebGLRenderTarget(width, height, {
      type: UnsignedByteType,
      minFilter: LinearFilter,
      magFilter: LinearFilter,
      depthBuffer: false,
      generateMipmaps: false,
    });
  }

  /** Takes the transfer function; restarts the refinement when it changed. */
  setSettings(settings: VolumeSettings): boolean {
    const next = new Vector4(...settings.transfer);
    const current = this.march.uniforms.volumeTransfer?.value as Vector4;
    if (current.equals(next)) return false;
    current.copy(next);
    this.restart();
    return true;
  }

  /** Values, scale or transfer changed: the air is baked again and the image refined afresh. */
  restart(): void {
    this.frames = 0;
    this.airDirty = true;
  }

  /** Bakes the air volume, one draw per layer. */
  private bakeAir(): void {
    drawPass(this.renderer, this.air, this.bakeScene, this.bakeCamera, {
      layers: this.air.depth,
      before: (layer) => {
        setUniform(this.bakeMaterial, 'airLayer', layer);
      },
    });
    this.airDirty = false;
  }

  /** The drawing buffer's size in device pixels. */
  resize(width: number, height: number): void {
    const w = Math.max(1, Math.round(width));
    const h = Math.max(1, Math.round(height));
    if (w === this.width && h === this.height) return;
    this.width = w;
    this.height = h;
    const fw = Math.max(1, Math.round(w * FAST_SCALE));
    const fh = Math.max(1, Math.round(h * FAST_SCALE));
    this.fastTarget.setSize(fw, fh);
    this.fastDepth.setSize(fw, fh);
    this.fastStop.setSize(fw, fh);
    const rw = Math.max(1, Math.round(w * REFINE_SCALE));
    const rh = Math.max(1, Math.round(h * REFINE_SCALE));
    this.fullTarget.setSize(rw, rh);
    this.fullStop.setSize(rw, rh);
    this.pictureDepth.setSize(w, h);
    this.composite.volumeFrame.value.set(w, h);
    this.lastView.identity();
    this.frames = 0;
  }

  get progress(): VolumeProgress {
    return { frames: this.frames, converged: this.frames >= REFINE_FRAMES, fast: this.fast };
  }

  /**
   * Marches what this frame needs before the scene is drawn (the model's materials blend the
   * image over themselves). `moving`: the controls are still moving the view. Returns whether another frame is
   * wanted to refine the image.
   */
  prepare(camera: PerspectiveCamera, moving: boolean): boolean {
    camera.updateMatrixWorld();
    this.viewNow.multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse);
    const viewChanged = !this.viewNow.equals(this.lastView);
    if (this.airDirty) this.bakeAir();
    if (viewChanged || moving) {
      this.lastView.copy(this.viewNow);
      this.frames = 0;
      this.fast = true;
      this.drawStops(camera, this.fastDepth, this.fastStop);
      this.marchInto(camera, this.fastTarget, this.fastStop, FAST_STEPS, -1, false);
      this.show(this.fastTarget, this.fastStop);
      return true;
    }
    this.fast = false;
    if (this.frames >= REFINE_FRAMES) {
      this.show(this.fullTarget, this.fullStop);
      return false;
    }
    if (this.frames === 0) this.drawStops(camera, this.pictureDepth, this.fullStop);
    this.marchInto(
      camera,
      this.fullTarget,
      this.fullStop,
      REFINE_STEPS,
      this.frames,
      this.frames > 0,
    );
    this.frames += 1;
    this.show(this.fullTarget, this.fullStop);
    return this.frames < REFINE_FRAMES;
  }

  private show(target: WebGLRenderTarget, stops: WebGLRenderTarget): void {
    const u = this.composite;
    u.volumeImage.value = target.texture;
    u.volumeStop.value = stops.texture;
    u.volumeShown.value = 1;
  }

  /**
   * The opaque model's depth drawn into `depth`, then where the rays of `stops` stop: the
   * nearest depth over each of its pixels' footprints, as a distance along the view axis.
   */
  private drawStops(
    camera: PerspectiveCamera,
    depth: WebGLRenderTarget,
    stops: WebGLRenderTarget,
  ): void {
    this.depth.render(camera, depth, AIR_SHELL);
    const reduce = this.reduceMaterial;
    setUniform(reduce, 'fullDepth', depth.texture);
    setUniform(reduce, 'fullSize', new Vector2(depth.width, depth.height));
    const footprint = Math.min(4, Math.ceil(depth.width / stops.width));
    setUniform(reduce, 'footprint', footprint);
    // A depth drawn at the image's own size: the nearest of each pixel and its neighbours.
    setUniform(reduce, 'margin', footprint === 1 ? 1 : 0);
    setUniform(reduce, 'cameraNear', camera.near);
    setUniform(reduce, 'cameraFar', camera.far);
    drawPass(this.renderer, stops, this.reduceScene, camera);
  }

  /**
   * One march into `target`; frame `seed` ≥ 1 of a refinement is blended into what it holds so
   * that it keeps the mean of the frames so far (weight 1 / (seed + 1)), otherwise the target is
   * cleared first.
   */
  private marchInto(
    camera: PerspectiveCamera,
    target: WebGLRenderTarget,
    stops: WebGLRenderTarget,
    steps: number,
    seed: number,
    add: boolean,
  ): void {
    setUniform(this.march, 'stopDistance', stops.texture);
    setUniform(this.march, 'stepCount', Math.min(MAX_STEPS, steps));
    setUniform(this.march, 'frameSeed', seed);
    this.march.blending = add ? CustomBlending : NoBlending;
    this.march.blendEquation = AddEquation;
    this.march.blendSrc = ConstantAlphaFactor;
    this.march.blendDst = OneMinusConstantAlphaFactor;
    this.march.blendAlpha = add ? 1 / (seed + 1) : 1;
    this.march.transparent = add;
    // Cleared here or not at all: refinement frames are blended into the mean so far.
    drawPass(this.renderer, target, this.marchScene, camera, { clear: !add });
  }

  dispose(): void {
    this.composite.volumeShown.value = 0;
    this.composite.volumeImage.value = null;
    this.composite.volumeStop.value = null;
    this.march.dispose();
    this.air.dispose();
    this.bakeMaterial.dispose();
    this.bakeGeometry.dispose();
    this.bakeScene.clear();
    this.boxGeometry.dispose();
    this.marchScene.clear();
    this.mask.dispose();
    this.fastTarget.dispose();
    this.fullTarget.dispose();
    this.fastDepth.dispose();
    this.fastStop.dispose();
    this.fullStop.dispose();
    this.pictureDepth.dispose();
    this.reduceMaterial.dispose();
    this.reduceScene.clear();
  }
}
