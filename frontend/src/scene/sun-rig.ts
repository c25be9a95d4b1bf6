/**
 * The sun and the sky: the directional light and its shadow map placed round the home from the
 * sun's compass position, the hemisphere light, and the ground shadow under the home.
 */
import {
  Box3,
  DirectionalLight,
  HemisphereLight,
  type Scene,
  SRGBColorSpace,
  Vector3,
} from 'three';

import type { Bundle } from '../home.js';
import type { SunPosition } from '../sun.js';
import { GroundShadow } from './ground-shadow.js';
import { skyLight, sunColour } from './sky.js';

/** The fixed sun until the time of day drives it: compass azimuth and elevation (degrees). */
const SUN_AZIMUTH_DEG = 205;
const SUN_ELEVATION_DEG = 48;
/** Small enough for phones; the map is drawn once per change, not per frame. */
const SHADOW_MAP_SIZE = 1024;
/** Room left round the casters in the shadow camera's view (m). */
const SHADOW_MARGIN = 0.5;

export class SunRig {
  readonly light = new DirectionalLight(0xffffff, 2.1);
  readonly sky = new HemisphereLight(0xffffff, 0xb9b4ab, 1.55);
  /** The unit vector towards the sun (bundle axes). */
  readonly towardsSun = new Vector3(0, 1, 0);
  /** Where the sun stands (set from the shown time; a fixed default before). */
  private at: SunPosition = { azimuth: SUN_AZIMUTH_DEG, elevation: SUN_ELEVATION_DEG };
  private groundShadow: GroundShadow | undefined;

  constructor(private readonly scene: Scene) {
    scene.add(this.sky, this.light, this.light.target);
    const light = this.light;
    light.castShadow = true;
    light.shadow.mapSize.set(SHADOW_MAP_SIZE, SHADOW_MAP_SIZE);
    light.shadow.radius = 3;
    light.shadow.bias = -0.0004;
    light.shadow.normalBias = 0.02;
  }

  /** Where the sun stands (compass azimuth, elevation in degrees). */
  get position(): SunPosition {
    return this.at;
  }

  set position(position: SunPosition) {
    this.at = { ...position };
  }

  /**
   * Sets the lights for the sun's elevation; returns how far it is night (0..1), which darkens
   * the backdrop.
   */
  applySky(): number {
    const light = skyLight(this.at.elevation);
    this.light.intensity = light.sun;
    this.light.color.setRGB(...sunColour(light.sunWarmth), SRGBColorSpace);
    this.sky.intensity = light.hemisphere;
    return light.night;
  }

  /**
   * Places the light round the home (centre, radius) from the sun's position and the bundle's
   * north, fits its shadow camera to `casters`, and lays the ground shadow under them on the
   * ground at height `ground`.
   */
  place(bundle: Bundle, centre: Vector3, radius: number, casters: Box3, ground = 0): void {
    const north = new Vector3(...bundle.coordinates.north).setY(0).normalize();
    const east = new Vector3(-north.z, 0, north.x);
    const azimuth = (this.at.azimuth * Math.PI) / 180;
    // Below the horizon the light is off (see applySky); its direction stays just above it.
    const elevation = (Math.max(1, this.at.elevation) * Math.PI) / 180;
    const towardsSun = north
      .multiplyScalar(Math.cos(azimuth))
      .addScaledVector(east, Math.sin(azimuth))
      .multiplyScalar(Math.cos(elevation))
      .setY(Math.sin(elevation))
      .normalize();
    const r = radius;
    this.light.position.copy(centre).addScaledVector(towardsSun, r * 3);
    this.light.target.position.copy(centre);
    this.light.target.updateMatrixWorld();
    this.towardsSun.copy(towardsSun);
    this.fitShadowCamera(casters, r);
    this.buildShadowCatcher(casters, towardsSun, ground);
    if (this.groundShadow !== undefined) this.groundShadow.mesh.visible = this.at.elevation > 0;
  }

  /**
   * Fits the shadow camera to the casters as the sun sees them (their box's corners in the
   * light's view, a little margin round them), so the map's texels are spent on the home alone:
   * finer shadows, no acne from coarse texels. Without casters, a box round the home's radius.
   */
  private fitShadowCamera(casters: Box3, radius: number): void {
    const camera = this.light.shadow.camera;
    // As three.js places the shadow camera before drawing the map.
    camera.position.copy(this.light.position);
    camera.lookAt(this.light.target.position);
    camera.updateMatrixWorld();
    const bounds = new Box3();
    if (!casters.isEmpty()) {
      const corner = new Vector3();
      for (const x of [casters.min.x, casters.max.x]) {
        for (const y of [casters.min.y, casters.max.y]) {
          for (const z of [casters.min.z, casters.max.z]) {
            bounds.expandByPoint(corner.set(x, y, z).applyMatrix4(camera.matrixWorldInverse));
          }
        }
      }
    } else {
      bounds.set(
        new Vector3(-radius, -radius, -radius * 4),
        new Vector3(radius, radius, -radius * 2),
      );
    }
    const margin = SHADOW_MARGIN;
    camera.left = bounds.min.x - margin;
    camera.right = bounds.max.x + margin;
    camera.bottom = bounds.min.y - margin;
    camera.top = bounds.max.y + margin;
    // The view looks down -Z: the nearest corner has the largest z.
    camera.near = Math.max(0.05, -bounds.max.z - margin);
    camera.far = -bounds.min.z + margin;
    camera.updateProjectionMatrix();
  }

  /** Draws the ground shadow when the shadow map is due (before the frame). */
  get ground(): GroundShadow | undefined {
    return this.groundShadow;
  }

  dispose(): void {
    this.removeGroundShadow();
    this.light.shadow.dispose();
  }

  /**
   * A shadow-only plane on the ground, just large enough for the home's shadow: the casters'
   * bounding box cast along the sun's direction onto the ground.
   */
  private buildShadowCatcher(box: Box3, towardsSun: Vector3, ground: number): void {
    this.removeGroundShadow();
    if (box.isEmpty() || towardsSun.y <= 0.02) return;
    let minX = Infinity;
    let maxX = -Infinity;
    let minZ = Infinity;
    let maxZ = -Infinity;
    for (const x of [box.min.x, box.max.x]) {
      for (const y of [box.min.y, box.max.y]) {
        for (const z of [box.min.z, box.max.z]) {
          // A low sun's shadow is longer than the shadow map reaches: capped at 4 × the height.
          const along = (y - ground) / Math.max(towardsSun.y, 0.25);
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
    const shadowCamera = this.light.shadow.camera;
    const texel =
      Math.max(shadowCamera.right - shadowCamera.left, shadowCamera.top - shadowCamera.bottom) /
      SHADOW_MAP_SIZE;
    this.groundShadow = new GroundShadow(
      { minX: minX - margin, maxX: maxX + margin, minZ: minZ - margin, maxZ: maxZ + margin },
      texel,
      this.light,
      ground,
    );
    this.scene.add(this.groundShadow.mesh);
  }

  private removeGroundShadow(): void {
    if (this.groundShadow === undefined) return;
    this.scene.remove(this.groundShadow.mesh);
    this.groundShadow.dispose();
    this.groundShadow = undefined;
  }
}
