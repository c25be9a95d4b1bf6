/**
 * The card's 3D view: a plain class that owns a three.js renderer, its canvas and everything on
 * the GPU. The element decides when to render; this class never runs a loop of its own.
 *
 * This module (and three.js with it) is loaded with a dynamic import, so it lands in a lazy chunk
 * and the card's first chunk stays small.
 *
 * Until the home bundle format exists the scene holds only a neutral stage: a ground disc with a
 * one-metre grid that fades into the card's background. Units are metres, three.js axes (Y up).
 */
import {
  CircleGeometry,
  Color,
  DirectionalLight,
  Fog,
  GridHelper,
  HemisphereLight,
  type Material,
  Mesh,
  MeshLambertMaterial,
  type Object3D,
  PerspectiveCamera,
  Scene,
  WebGLRenderer,
} from 'three';

/** Colours taken from the dashboard theme, as CSS colour strings the browser has resolved. */
export interface SceneTheme {
  /** The card's background; the backdrop and the far ground fade into it. */
  background: string;
  /** The theme's text colour; the ground and the grid are tinted towards it. */
  foreground: string;
}

/** Latest value per room id, in the unit of the quantity the card shows (null: no reading). */
export type RoomValues = Readonly<Record<string, number | null>>;

/** Radius of the ground disc and extent of the grid, in metres. */
const STAGE_RADIUS_M = 12;
/** How strongly the ground and the grid lines are tinted towards the foreground colour (0..1). */
const GROUND_TINT = 0.06;
const GRID_TINT = 0.22;

function isMesh(object: Object3D): object is Mesh {
  return (object as Partial<Mesh>).isMesh === true;
}

function materialsOf(object: Object3D): Material[] {
  const material = (object as { material?: Material | Material[] }).material;
  if (material === undefined) return [];
  return Array.isArray(material) ? material : [material];
}

export class HomeScene {
  /** The canvas the scene draws on; the element places it in its shadow DOM. */
  readonly canvas: HTMLCanvasElement;

  private readonly renderer: WebGLRenderer;
  private readonly scene = new Scene();
  private readonly camera = new PerspectiveCamera(40, 1, 0.1, 200);
  private readonly backdrop = new Color();
  private readonly groundMaterial = new MeshLambertMaterial();
  private grid: GridHelper | undefined;
  private values: RoomValues = {};
  private disposed = false;

  constructor() {
    this.canvas = document.createElement('canvas');
    // Keep the drawing buffer default (not preserved): frames are drawn on demand and handed to
    // the compositor, which is the cheapest path on weak GPUs.
    this.renderer = new WebGLRenderer({ canvas: this.canvas, antialias: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
    this.scene.background = this.backdrop;
    this.scene.fog = new Fog(this.backdrop, STAGE_RADIUS_M * 0.9, STAGE_RADIUS_M * 2.2);
    this.camera.position.set(9, 7, 11);
    this.camera.lookAt(0, 0, 0);
  }

  /**
   * Builds the stage. The home itself (its bundle) is loaded here once the bundle format is
   * defined; until then the stage is all there is.
   */
  load(): Promise<void> {
    this.assertAlive();
    const ground = new Mesh(new CircleGeometry(STAGE_RADIUS_M, 96), this.groundMaterial);
    ground.rotation.x = -Math.PI / 2;
    ground.name = 'ground';
    this.scene.add(ground);

    this.scene.add(new HemisphereLight(0xffffff, 0x808080, 2.2));
    const sun = new DirectionalLight(0xffffff, 1.2);
    sun.position.set(5, 10, 7);
    this.scene.add(sun);

    this.setTheme({ background: 'rgb(255, 255, 255)', foreground: 'rgb(33, 33, 33)' });
    return Promise.resolve();
  }

  /** Takes the latest room values. Returns whether the picture changed (a render is due). */
  update(values: RoomValues): boolean {
    this.assertAlive();
    this.values = values;
    // No room surfaces exist before a home is loaded, so nothing changes colour yet.
    return false;
  }

  /** The room values last passed to `update`. */
  get roomValues(): RoomValues {
    return this.values;
  }

  /** Follows the dashboard theme. Returns whether a render is due. */
  setTheme(theme: SceneTheme): boolean {
    this.assertAlive();
    const background = new Color().setStyle(theme.background);
    const foreground = new Color().setStyle(theme.foreground);
    this.backdrop.copy(background);
    this.groundMaterial.color.copy(background).lerp(foreground, GROUND_TINT);

    // GridHelper bakes its colours into vertex colours: replace it rather than recolour it.
    if (this.grid !== undefined) {
      this.scene.remove(this.grid);
      this.grid.dispose();
    }
    const gridColour = background.clone().lerp(foreground, GRID_TINT);
    this.grid = new GridHelper(STAGE_RADIUS_M * 2, STAGE_RADIUS_M * 2, gridColour, gridColour);
    this.grid.position.y = 0.002; // just above the ground, so the lines do not flicker into it
    this.scene.add(this.grid);
    return true;
  }

  /** Sets the drawing size in CSS pixels. Returns whether a render is due. */
  resize(width: number, height: number): boolean {
    this.assertAlive();
    if (width <= 0 || height <= 0) return false;
    this.renderer.setSize(width, height, false);
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
    return true;
  }

  /** Draws one frame. */
  render(): void {
    this.assertAlive();
    this.renderer.render(this.scene, this.camera);
  }

  /** Frees every GPU resource and the WebGL context. The scene cannot be used afterwards. */
  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    this.scene.traverse((object) => {
      if (isMesh(object)) object.geometry.dispose();
      for (const material of materialsOf(object)) material.dispose();
    });
    this.grid?.dispose();
    this.scene.clear();
    this.renderer.dispose();
    // Release the context now rather than at garbage collection: pages get only a few.
    this.renderer.forceContextLoss();
  }

  private assertAlive(): void {
    if (this.disposed) throw new Error('HomeScene: used after dispose()');
  }
}
