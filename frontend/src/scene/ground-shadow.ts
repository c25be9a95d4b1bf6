/**
 * The home's shadow on the ground, baked. A shadow-only plane (three's `ShadowMaterial`, five PCF
 * taps per pixel) costs a lot on weak GPUs because it covers much of the view. The shadow map
 * changes only when the scene does, so the plane's shadow is rendered once into a texture, from
 * straight above, whenever the shadow map is redrawn; every frame then draws the plane with one
 * texture fetch. The picture is the same: the same shadow lookup, at about one texel of the
 * shadow map per texel of the texture.
 */
import {
  Color,
  type DirectionalLight,
  LinearFilter,
  Mesh,
  MeshBasicMaterial,
  OrthographicCamera,
  PlaneGeometry,
  type Scene,
  ShadowMaterial,
  WebGLRenderTarget,
  type WebGLRenderer,
} from 'three';

import { useRotatedShadowTaps } from './shaders/shadow.js';

/** The layer the baking plane lives on: only the baking camera (and the sun) see it. */
const BAKE_LAYER = 7;
/** Opacity of the shadow where the sun is fully blocked. */
const SHADOW_OPACITY = 0.2;
/** Texture size limits (texels per side). */
const MIN_TEXELS = 64;
const MAX_TEXELS = 1024;
/** Just above the ground, below everything standing on it (m). */
const LIFT = 0.002;

export interface GroundRect {
  minX: number;
  maxX: number;
  minZ: number;
  maxZ: number;
}

export class GroundShadow {
  /** The plane drawn in every frame (the scene adds it). */
  readonly mesh: Mesh;
  /** The shadow-receiving plane drawn only while baking. */
  private readonly catcher: Mesh;
  private readonly target: WebGLRenderTarget;
  private readonly camera: OrthographicCamera;
  private readonly clearColour = new Color();

  /**
   * A plane over `rect` (world X and Z, m) on the ground at height `ground`, with a texture of
   * about `texel` metres per texel (the shadow map's resolution on the ground). The sun's shadow
   * camera is told to keep drawing the casters when the baking camera looks at the bake layer
   * only.
   */
  constructor(rect: GroundRect, texel: number, sun: DirectionalLight, ground = 0) {
    const height = ground + LIFT;
    const width = rect.maxX - rect.minX;
    const depth = rect.maxZ - rect.minZ;
    const geometry = new PlaneGeometry(width, depth);
    geometry.rotateX(-Math.PI / 2);
    geometry.translate((rect.minX + rect.maxX) / 2, height, (rect.minZ + rect.maxZ) / 2);
    const texels = (extent: number): number =>
      Math.min(MAX_TEXELS, Math.max(MIN_TEXELS, Math.ceil(extent / Math.max(texel, 1e-3))));
    this.target = new WebGLRenderTarget(texels(width), texels(depth), {
      minFilter: LinearFilter,
      magFilter: LinearFilter,
      depthBuffer: false,
      generateMipmaps: false,
    });
    const bakeMaterial = new ShadowMaterial({ opacity: SHADOW_OPACITY, depthWrite: false });
    bakeMaterial.fog = false;
    bakeMaterial.depthTest = false;
    bakeMaterial.onBeforeCompile = (shader) => {
      shader.fragmentShader = useRotatedShadowTaps(shader.fragmentShader);
    };
    this.catcher = new Mesh(geometry, bakeMaterial);
    this.catcher.name = 'shadow-catcher-bake';
    this.catcher.receiveShadow = true;
    this.catcher.layers.set(BAKE_LAYER);
    const material = new MeshBasicMaterial({
      color: 0x000000,
      map: this.target.texture,
      transparent: true,
      depthWrite: false,
    });
    this.mesh = new Mesh(geometry, material);
    this.mesh.name = 'shadow-catcher';
    this.mesh.add(this.catcher);
    // Straight down on the plane: texture u along +X, v along -Z, as the plane's own UVs.
    this.camera = new OrthographicCamera(-width / 2, width / 2, depth / 2, -depth / 2, 0.01, 10);
    this.camera.position.set((rect.minX + rect.maxX) / 2, height + 1, (rect.minZ + rect.maxZ) / 2);
    this.camera.up.set(0, 0, -1);
    this.camera.lookAt((rect.minX + rect.maxX) / 2, ground, (rect.minZ + rect.maxZ) / 2);
    this.camera.updateMatrixWorld();
    this.camera.layers.set(BAKE_LAYER);
    sun.layers.enable(BAKE_LAYER);
    // With a layer besides 0, the shadow pass draws the shadow camera's layers, not the viewer's.
    sun.shadow.camera.layers.enable(BAKE_LAYER);
  }

  /** Texture size in texels. */
  get size(): { width: number; height: number } {
    return { width: this.target.width, height: this.target.height };
  }

  /**
   * Bakes the plane's shadow when the shadow map is due to be redrawn (it is redrawn in the same
   * pass). Call before drawing a frame.
   */
  prepare(renderer: WebGLRenderer, scene: Scene): void {
    if (!renderer.shadowMap.needsUpdate) return;
    const background = scene.background;
    const previousTarget = renderer.getRenderTarget();
    renderer.getClearColor(this.clearColour);
    const previousAlpha = renderer.getClearAlpha();
    scene.background = null;
    renderer.setClearColor(0x000000, 0);
    renderer.setRenderTarget(this.target);
    renderer.render(scene, this.camera);
    renderer.setRenderTarget(previousTarget);
    renderer.setClearColor(this.clearColour, previousAlpha);
    scene.background = background;
  }

  dispose(): void {
    this.mesh.geometry.dispose();
    (this.mesh.material as MeshBasicMaterial).dispose();
    (this.catcher.material as ShadowMaterial).dispose();
    this.target.dispose();
  }
}
