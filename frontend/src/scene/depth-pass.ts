/**
 * The opaque model's depth, drawn on its own: the volume view stops its rays there, and the
 * label placement reads a small copy back to drop label places that something hides.
 *
 * Each opaque mesh is drawn as the picture draws it: with a depth material that takes the
 * picture material's shape defines (the wall cut, the openings left free in the lowered wall
 * tops, anything else that moves or discards fragments; not the colouring ones) and the same
 * shader injection as its shadow depth material, into a colour target as packed RGBA depth
 * (three's `packDepthToRGBA`), so the same target can be sampled by a shader and read back with
 * `readPixels`. Glass and faded ceilings are left out: they hide nothing.
 */
import {
  type Camera,
  Color,
  type Group,
  type Material,
  type Mesh,
  type Object3D,
  MeshDepthMaterial,
  NearestFilter,
  type PerspectiveCamera,
  RGBADepthPacking,
  UnsignedByteType,
  Vector3,
  WebGLRenderTarget,
  type WebGLRenderer,
} from 'three';

import type { Vec3 } from '../home.js';

function isMesh(object: Object3D): object is Mesh {
  return (object as Partial<Mesh>).isMesh === true;
}

/** Inverse of three's packDepthToRGBA (packing.glsl: UnpackFactors4), from bytes. */
export function unpackDepth(r: number, g: number, b: number, a: number): number {
  const down = 255 / 256;
  return (
    (r / 255) * down + ((g / 255) * down) / 256 + ((b / 255) * down) / 65536 + a / 255 / 16777216
  );
}

/** View-space Z (negative in front of the camera) of a window depth in 0..1. */
export function depthToViewZ(depth: number, near: number, far: number): number {
  return (near * far) / ((far - near) * depth - far);
}

/** A depth target's contents on the CPU, with the camera it was drawn from. */
export class DepthSnapshot {
  private readonly point = new Vector3();

  constructor(
    private readonly pixels: Uint8Array,
    private readonly width: number,
    private readonly height: number,
    private readonly camera: PerspectiveCamera,
  ) {}

  /**
   * Whether a point is seen: in the view and not behind the model's surface at its pixel by
   * more than `tolerance` metres along the view axis (points on a surface count as seen).
   */
  sees(p: Vec3, tolerance = 0.12): boolean {
    const camera = this.camera;
    const view = this.point.set(p[0], p[1], p[2]).applyMatrix4(camera.matrixWorldInverse);
    const viewZ = view.z;
    const ndc = this.point.applyMatrix4(camera.projectionMatrix);
    if (Math.abs(ndc.x) > 1 || Math.abs(ndc.y) > 1 || ndc.z < -1 || ndc.z > 1) return false;
    const x = Math.min(this.width - 1, Math.floor(((ndc.x + 1) / 2) * this.width));
    const y = Math.min(this.height - 1, Math.floor(((ndc.y + 1) / 2) * this.height));
    const i = (y * this.width + x) * 4;
    const depth = unpackDepth(
      this.pixels[i] ?? 255,
      this.pixels[i + 1] ?? 255,
      this.pixels[i + 2] ?? 255,
      this.pixels[i + 3] ?? 255,
    );
    if (depth >= 0.99999) return true;
    const surfaceZ = depthToViewZ(depth, camera.near, camera.far);
    return -viewZ <= -surfaceZ + tolerance + -surfaceZ * 0.004;
  }
}

/** Defines that colour a surface and change nothing of its shape. */
const COLOUR_DEFINES = new Set(['ROOM_COLOURS', 'SURFACE_IDW']);

export class DepthPass {
  private readonly plainDepth = new MeshDepthMaterial({ depthPacking: RGBADepthPacking });
  /** Per picture material, its depth material. */
  private readonly materials = new Map<Material, MeshDepthMaterial>();
  private probe: WebGLRenderTarget | undefined;

  constructor(
    private readonly renderer: WebGLRenderer,
    private readonly home: Group,
  ) {}

  /** A colour target for packed depth of the given size (nearest sampling: depths never blend). */
  static makeTarget(width: number, height: number): WebGLRenderTarget {
    const target = new WebGLRenderTarget(width, height, {
      type: UnsignedByteType,
      minFilter: NearestFilter,
      magFilter: NearestFilter,
      depthBuffer: true,
      generateMipmaps: false,
    });
    target.texture.name = 'opaque-depth';
    return target;
  }

  /**
   * Draws the opaque model's depth into `target` from `camera`; `only`: just the meshes of
   * these names (kinds).
   */
  render(camera: Camera, target: WebGLRenderTarget, only?: ReadonlySet<string>): void {
    const renderer = this.renderer;
    const swapped: { mesh: Mesh; material: Material | Material[]; visible: boolean }[] = [];
    for (const child of this.home.children) {
      if (!isMesh(child)) continue;
      const mesh = child;
      const material = mesh.material;
      swapped.push({ mesh, material, visible: mesh.visible });
      const transparent = Array.isArray(material) || material.transparent;
      if (mesh.name === 'window' || transparent || (only !== undefined && !only.has(mesh.name))) {
        mesh.visible = false;
        continue;
      }
      mesh.material = this.depthMaterial(mesh, material);
    }
    // Rendering a group without the lights would otherwise consume a pending shadow update.
    const shadowUpdate = renderer.shadowMap.needsUpdate;
    const shadowEnabled = renderer.shadowMap.enabled;
    renderer.shadowMap.enabled = false;
    const previousTarget = renderer.getRenderTarget();
    const clearColour = renderer.getClearColor(new Color());
    const clearAlpha = renderer.getClearAlpha();
    const autoClear = renderer.autoClear;
    renderer.autoClear = false;
    renderer.setRenderTarget(target);
    // White packs to the far plane: no surface.
    renderer.setClearColor(0xffffff, 1);
    renderer.clear(true, true, false);
    renderer.render(this.home, camera);
    renderer.setClearColor(clearColour, clearAlpha);
    renderer.autoClear = autoClear;
    renderer.setRenderTarget(previousTarget);
    renderer.shadowMap.enabled = shadowEnabled;
    renderer.shadowMap.needsUpdate = shadowUpdate;
    for (const { mesh, material, visible } of swapped) {
      mesh.material = material;
      mesh.visible = visible;
    }
  }

  /**
   * The depth material of a mesh drawn with `material`: its shape defines, and the shader
   * injection of the mesh's shadow depth material (or none: plain depth).
   */
  private depthMaterial(mesh: Mesh, material: Material): Material {
    const shadow = mesh.customDepthMaterial;
    if (shadow === undefined) return this.plainDepth;
    let depth = this.materials.get(material);
    if (depth === undefined) {
      depth = new MeshDepthMaterial({ depthPacking: RGBADepthPacking });
      depth.name = `${material.name}-depth`;
      const defines: Record<string, unknown> = {};
      const source = (material as Material & { defines?: Record<string, unknown> }).defines ?? {};
      for (const [name, value] of Object.entries(source)) {
        if (!COLOUR_DEFINES.has(name)) defines[name] = value;
      }
      depth.defines = defines;
      depth.side = material.side;
      depth.onBeforeCompile = shadow.onBeforeCompile.bind(shadow);
      depth.customProgramCacheKey = () => `roomcanvas-depth:${Object.keys(defines).sort().join()}`;
      this.materials.set(material, depth);
    }
    return depth;
  }

  /** Draws the depth into a small target and reads it back (for label visibility). */
  snapshot(camera: PerspectiveCamera, width: number, height: number): DepthSnapshot {
    const w = Math.max(16, Math.round(width));
    const h = Math.max(16, Math.round(height));
    if (this.probe?.width !== w || this.probe.height !== h) {
      this.probe?.dispose();
      this.probe = DepthPass.makeTarget(w, h);
    }
    this.render(camera, this.probe);
    const pixels = new Uint8Array(w * h * 4);
    this.renderer.readRenderTargetPixels(this.probe, 0, 0, w, h, pixels);
    // A copy of the camera: the snapshot answers for this view even after the camera moves.
    return new DepthSnapshot(pixels, w, h, camera.clone());
  }

  dispose(): void {
    this.plainDepth.dispose();
    for (const material of this.materials.values()) material.dispose();
    this.materials.clear();
    this.probe?.dispose();
    this.probe = undefined;
  }
}
