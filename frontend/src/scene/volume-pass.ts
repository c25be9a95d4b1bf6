/**
 * The volume view: the rooms' air, coloured by the interpolated field and made opaque by a
 * transfer function, ray marched and composited over the drawn model; and the slice view, a
 * horizontal plane through every room coloured by the same field.
 *
 * Progressive refinement. Rendering is on demand, so the pass keeps state between frames:
 * - while the view moves (or on the first frame of a new view) it marches a fast image: a quarter
 *   of the resolution, FAST_STEPS samples per ray, no jitter, shown at once;
 * - once the view holds still it marches REFINE_FRAMES frames at half resolution with
 *   REFINE_STEPS jittered samples each (a new hash seed per frame), adds them up in a half-float
 *   target and shows their mean; after the last one it marches no more (`prepare` returns false,
 *   so the card asks for no further frames) until the view, the values or the size change.
 *
 * Depth: the opaque model's depth is drawn at full resolution (`DepthPass`, with the picture's
 * cuts) and reduced to the march's resolution keeping the nearest depth of each footprint; rays
 * stop there, so no fog is drawn in front of a wall that hides it, not even at a reduced pixel
 * that the wall's edge only crosses. The composite upsamples the march by depth against the
 * full-resolution depth, so fog never spills over an edge of the picture (onto the background
 * beyond the home's outline or onto a wall top beside the air).
 */
import {
  BackSide,
  Box3,
  BoxGeometry,
  BufferAttribute,
  BufferGeometry,
  type PerspectiveCamera,
  CustomBlending,
  Data3DTexture,
  DoubleSide,
  HalfFloatType,
  LinearFilter,
  Matrix4,
  Mesh,
  NoBlending,
  OneFactor,
  OneMinusSrcAlphaFactor,
  RedFormat,
  Scene,
  ShaderMaterial,
  ShapeUtils,
  UnsignedByteType,
  Vector2,
  Vector3,
  Vector4,
  WebGLRenderTarget,
  type WebGLRenderer,
  AddEquation,
  type IUniform,
} from 'three';

import type { DistanceAtlasSpec } from '../distance-atlas.js';
import type { Bundle } from '../home.js';
import { DepthPass } from './depth-pass.js';
import {
  COMPOSITE_FRAGMENT,
  COMPOSITE_VERTEX,
  DEPTH_REDUCE_FRAGMENT,
  MARCH_FRAGMENT,
  MARCH_VERTEX,
  MAX_STEPS,
  SLICE_FRAGMENT,
  SLICE_VERTEX,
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

type Uniforms = Record<string, IUniform>;

function pointInPolygon(x: number, y: number, polygon: readonly (readonly [number, number])[]) {
  let inside = false;
  for (let i = 0, j = polygon.length - 1; i < polygon.length; j = i, i += 1) {
    const [xi, yi] = polygon[i] ?? [0, 0];
    const [xj, yj] = polygon[j] ?? [0, 0];
    if (yi > y !== yj > y && x < ((xj - xi) * (y - yi)) / (yj - yi) + xi) inside = !inside;
  }
  return inside;
}

/** The top of a level's shown air: its ceiling, or the wall cut where the walls are cut lower. */
export function airTop(level: { elevation: number; height: number }, wallHeight: number): number {
  return level.elevation + Math.min(level.height, wallHeight);
}

/**
 * 1 for the atlas voxels whose centre lies in a room's boundary volume (its outline from the
 * floor to the ceiling, or to the wall cut when the walls are cut lower: the air above the cut
 * is cut away with the walls), 0 elsewhere: walls, slabs and the outdoors get no fog.
 */
export function roomMask(
  bundle: Bundle,
  spec: DistanceAtlasSpec,
  wallHeight = Infinity,
): Uint8Array {
  const [nx, ny, nz] = spec.grid.dims;
  const [ox, oy, oz] = spec.grid.origin;
  const step = spec.grid.voxel_size;
  const mask = new Uint8Array(nx * ny * nz);
  for (const room of bundle.rooms) {
    const level = bundle.levels.find((l) => l.id === room.level);
    if (level === undefined) continue;
    const xs = room.polygon.map((p) => p[0]);
    const ys = room.polygon.map((p) => p[1]);
    const i0 = Math.max(0, Math.floor((Math.min(...xs) - ox) / step));
    const i1 = Math.min(nx - 1, Math.ceil((Math.max(...xs) - ox) / step));
    // Plan y is -Z.
    const k0 = Math.max(0, Math.floor((-Math.max(...ys) - oz) / step));
    const k1 = Math.min(nz - 1, Math.ceil((-Math.min(...ys) - oz) / step));
    const j0 = Math.max(0, Math.floor((level.elevation - oy) / step));
    const top = airTop(level, wallHeight);
    const j1 = Math.min(ny - 1, Math.ceil((top - oy) / step));
    for (let k = k0; k <= k1; k += 1) {
      const planY = -(oz + (k + 0.5) * step);
      for (let i = i0; i <= i1; i += 1) {
        if (!pointInPolygon(ox + (i + 0.5) * step, planY, room.polygon)) continue;
        for (let j = j0; j <= j1; j += 1) {
          const y = oy + (j + 0.5) * step;
          if (y > level.elevation && y < top) {
            mask[(k * ny + j) * nx + i] = 255;
          }
        }
      }
    }
  }
  return mask;
}

/** Defines of a material that reads the baked value volume (as the surfaces shader). */
function fieldDefines(): Record<string, string> {
  return { SURFACE_IDW: '' };
}

export class VolumePass {
  /** The box (back faces) that blends the volume over the frame; the scene draws it. */
  readonly composite: Mesh;

  private readonly marchScene = new Scene();
  private readonly march: ShaderMaterial;
  private readonly boxGeometry: BoxGeometry;
  private readonly compositeMaterial: ShaderMaterial;
  private readonly mask: Data3DTexture;
  private readonly depth: DepthPass;
  private readonly reduceScene = new Scene();
  private readonly reduceMaterial: ShaderMaterial;
  private readonly fastTarget: WebGLRenderTarget;
  private readonly fastDepth: WebGLRenderTarget;
  private readonly fullTarget: WebGLRenderTarget;
  private readonly fullDepth: WebGLRenderTarget;
  /** The opaque model's depth at the drawing buffer's resolution. */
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
    this.fastTarget = this.makeTarget(1, 1);
    this.fullTarget = this.makeTarget(1, 1);
    this.fastDepth = DepthPass.makeTarget(1, 1);
    this.fullDepth = DepthPass.makeTarget(1, 1);
    this.pictureDepth = DepthPass.makeTarget(1, 1);
    // The march's box ends at the highest level's shown air.
    const box = options.box.clone();
    const tops = options.bundle.levels.map((level) => airTop(level, options.wallHeight));
    if (tops.length > 0) box.max.y = Math.min(box.max.y, Math.max(...tops));
    this.march = new ShaderMaterial({
      name: 'volume-march',
      vertexShader: MARCH_VERTEX,
      fragmentShader: MARCH_FRAGMENT,
      defines: fieldDefines(),
      uniforms: {
        ...field,
        opaqueDepth: { value: null },
        targetSize: { value: new Vector2(1, 1) },
        cameraNear: { value: 0.1 },
        cameraFar: { value: 100 },
        boxMin: { value: box.min.clone() },
        boxMax: { value: box.max.clone() },
        roomMask: { value: this.mask },
        stepCount: { value: FAST_STEPS },
        frameSeed: { value: -1 },
        // Extremes at an opacity of 0.35 per metre until the card sets its own.
        volumeTransfer: { value: new Vector4(0, 0, 0.43, 0.2) },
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
    const boxMesh = new Mesh(geometry, this.march);
    boxMesh.frustumCulled = false;
    this.marchScene.add(boxMesh);
    this.reduceMaterial = new ShaderMaterial({
      name: 'volume-depth-reduce',
      vertexShader: COMPOSITE_VERTEX,
      fragmentShader: DEPTH_REDUCE_FRAGMENT,
      uniforms: {
        fullDepth: { value: this.pictureDepth.texture },
        fullSize: { value: new Vector2(1, 1) },
        footprint: { value: 1 },
      },
      side: BackSide,
      depthTest: false,
      depthWrite: false,
    });
    const reduceQuad = new Mesh(this.boxGeometry, this.reduceMaterial);
    reduceQuad.frustumCulled = false;
    this.reduceScene.add(reduceQuad);
    this.compositeMaterial = new ShaderMaterial({
      name: 'volume-composite',
      vertexShader: COMPOSITE_VERTEX,
      fragmentShader: COMPOSITE_FRAGMENT,
      uniforms: {
        volumeImage: { value: null },
        lowDepth: { value: null },
        fullDepth: { value: this.pictureDepth.texture },
        lowSize: { value: new Vector2(1, 1) },
        fullSize: { value: new Vector2(1, 1) },
        frameWeight: { value: 1 },
        cameraNear: { value: 0.1 },
        cameraFar: { value: 100 },
      },
      transparent: true,
      side: BackSide,
      depthTest: false,
      depthWrite: false,
      blending: CustomBlending,
      blendEquation: AddEquation,
      blendSrc: OneFactor,
      blendDst: OneMinusSrcAlphaFactor,
    });
    this.composite = new Mesh(this.boxGeometry, this.compositeMaterial);
    this.composite.name = 'volume-composite';
    this.composite.frustumCulled = false;
    // After the opaque model and the glass, before the labels.
    this.composite.renderOrder = 5;
    this.composite.visible = false;
  }

  private makeTarget(width: number, height: number): WebGLRenderTarget {
    return new WebGLRenderTarget(width, height, {
      type: HalfFloatType,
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

  /** Values, scale or transfer changed: the image is refined from scratch. */
  restart(): void {
    this.frames = 0;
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
    const rw = Math.max(1, Math.round(w * REFINE_SCALE));
    const rh = Math.max(1, Math.round(h * REFINE_SCALE));
    this.fullTarget.setSize(rw, rh);
    this.fullDepth.setSize(rw, rh);
    this.pictureDepth.setSize(w, h);
    (this.compositeMaterial.uniforms.fullSize?.value as Vector2 | undefined)?.set(w, h);
    this.lastView.identity();
    this.frames = 0;
  }

  get progress(): VolumeProgress {
    return { frames: this.frames, converged: this.frames >= REFINE_FRAMES, fast: this.fast };
  }

  /**
   * Marches what this frame needs before the scene is drawn (the composite quad is part of the
   * scene). `moving`: the controls are still moving the view. Returns whether another frame is
   * wanted to refine the image.
   */
  prepare(camera: PerspectiveCamera, moving: boolean): boolean {
    camera.updateMatrixWorld();
    this.viewNow.multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse);
    const viewChanged = !this.viewNow.equals(this.lastView);
    this.composite.visible = true;
    const cu = this.compositeMaterial.uniforms;
    if (cu.cameraNear !== undefined) cu.cameraNear.value = camera.near;
    if (cu.cameraFar !== undefined) cu.cameraFar.value = camera.far;
    if (viewChanged || moving) {
      this.lastView.copy(this.viewNow);
      this.frames = 0;
      this.fast = true;
      this.drawDepth(camera, this.fastDepth);
      this.marchInto(camera, this.fastTarget, this.fastDepth, FAST_STEPS, -1, false);
      this.show(this.fastTarget, this.fastDepth, 1);
      return true;
    }
    this.fast = false;
    if (this.frames >= REFINE_FRAMES) {
      this.show(this.fullTarget, this.fullDepth, 1 / this.frames);
      return false;
    }
    if (this.frames === 0) this.drawDepth(camera, this.fullDepth);
    this.marchInto(
      camera,
      this.fullTarget,
      this.fullDepth,
      REFINE_STEPS,
      this.frames,
      this.frames > 0,
    );
    this.frames += 1;
    this.show(this.fullTarget, this.fullDepth, 1 / this.frames);
    return this.frames < REFINE_FRAMES;
  }

  private show(target: WebGLRenderTarget, depth: WebGLRenderTarget, weight: number): void {
    const u = this.compositeMaterial.uniforms;
    if (u.volumeImage !== undefined) u.volumeImage.value = target.texture;
    if (u.lowDepth !== undefined) u.lowDepth.value = depth.texture;
    (u.lowSize?.value as Vector2 | undefined)?.set(target.width, target.height);
    if (u.frameWeight !== undefined) u.frameWeight.value = weight;
  }

  /**
   * The opaque model's depth at full resolution (for the composite), and reduced into `low` to
   * the nearest depth of each of its pixels' footprints (for the march).
   */
  private drawDepth(camera: PerspectiveCamera, low: WebGLRenderTarget): void {
    this.depth.render(camera, this.pictureDepth);
    const u = this.reduceMaterial.uniforms;
    (u.fullSize?.value as Vector2 | undefined)?.set(
      this.pictureDepth.width,
      this.pictureDepth.height,
    );
    if (u.footprint !== undefined) {
      u.footprint.value = Math.min(4, Math.ceil(this.pictureDepth.width / low.width));
    }
    const renderer = this.renderer;
    const previous = renderer.getRenderTarget();
    const autoClear = renderer.autoClear;
    renderer.autoClear = false;
    renderer.setRenderTarget(low);
    renderer.render(this.reduceScene, camera);
    renderer.setRenderTarget(previous);
    renderer.autoClear = autoClear;
  }

  /** One march into `target`; `add` sums onto what it holds, otherwise it is cleared first. */
  private marchInto(
    camera: PerspectiveCamera,
    target: WebGLRenderTarget,
    depth: WebGLRenderTarget,
    steps: number,
    seed: number,
    add: boolean,
  ): void {
    const renderer = this.renderer;
    const u = this.march.uniforms;
    const set = (name: string, value: unknown): void => {
      const uniform = u[name];
      if (uniform !== undefined) uniform.value = value;
    };
    set('opaqueDepth', depth.texture);
    (u.targetSize?.value as Vector2 | undefined)?.set(target.width, target.height);
    set('cameraNear', camera.near);
    set('cameraFar', camera.far);
    set('stepCount', Math.min(MAX_STEPS, steps));
    set('frameSeed', seed);
    this.march.blending = add ? CustomBlending : NoBlending;
    this.march.blendEquation = AddEquation;
    this.march.blendSrc = OneFactor;
    this.march.blendDst = OneFactor;
    this.march.transparent = add;
    const shadowUpdate = renderer.shadowMap.needsUpdate;
    const shadowEnabled = renderer.shadowMap.enabled;
    renderer.shadowMap.enabled = false;
    const previous = renderer.getRenderTarget();
    // The target is cleared here (to transparent black) or not at all: refinement frames add up.
    const autoClear = renderer.autoClear;
    renderer.autoClear = false;
    renderer.setRenderTarget(target);
    if (!add) {
      const alpha = renderer.getClearAlpha();
      renderer.setClearAlpha(0);
      renderer.clear(true, false, false);
      renderer.setClearAlpha(alpha);
    }
    renderer.render(this.marchScene, camera);
    renderer.setRenderTarget(previous);
    renderer.autoClear = autoClear;
    renderer.shadowMap.enabled = shadowEnabled;
    renderer.shadowMap.needsUpdate = shadowUpdate;
  }

  dispose(): void {
    this.march.dispose();
    this.compositeMaterial.dispose();
    this.boxGeometry.dispose();
    this.marchScene.clear();
    this.mask.dispose();
    this.fastTarget.dispose();
    this.fullTarget.dispose();
    this.fastDepth.dispose();
    this.fullDepth.dispose();
    this.pictureDepth.dispose();
    this.reduceMaterial.dispose();
    this.reduceScene.clear();
  }
}

/**
 * The slice view's plane: every room's outline at `sliceHeight` above its level's floor (kept
 * below its ceiling), coloured by the field. The height is a uniform: moving the slice costs
 * one frame.
 */
export function buildSlice(bundle: Bundle, field: Uniforms, sliceHeight: number): Mesh {
  const positions: number[] = [];
  const spans: number[] = [];
  for (const room of bundle.rooms) {
    const level = bundle.levels.find((l) => l.id === room.level);
    if (level === undefined) continue;
    const contour = room.polygon.map(([x, y]) => new Vector2(x, y));
    for (const triangle of ShapeUtils.triangulateShape(contour, [])) {
      for (const index of triangle) {
        const p = contour[index] ?? new Vector2();
        positions.push(p.x, 0, -p.y);
        spans.push(level.elevation, level.height);
      }
    }
  }
  const geometry = new BufferGeometry();
  geometry.setAttribute('position', new BufferAttribute(new Float32Array(positions), 3));
  geometry.setAttribute('levelSpan', new BufferAttribute(new Float32Array(spans), 2));
  const material = new ShaderMaterial({
    name: 'slice',
    vertexShader: SLICE_VERTEX,
    fragmentShader: SLICE_FRAGMENT,
    defines: fieldDefines(),
    uniforms: { ...field, sliceHeight: { value: sliceHeight } },
    // Plan outlines may wind either way; the plane is seen from above and below.
    side: DoubleSide,
  });
  const mesh = new Mesh(geometry, material);
  mesh.name = 'slice';
  mesh.frustumCulled = false;
  return mesh;
}
