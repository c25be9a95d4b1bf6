/**
 * What lies under a point of the canvas: the first surface the wall cut left standing, its room,
 * and (surfaces mode) where the shader samples the value for it.
 */
import { type Intersection, type Mesh, Raycaster, Vector3 } from 'three';

import type { CeilingMode } from '../const.js';
import type { Vec3 } from '../home.js';
import type { CameraRig } from './camera-rig.js';
import type { HomeModel } from './home-model.js';
import { CUT_KINDS, isCutAway, type LevelCutUniforms } from './level-cuts.js';
import type { SurfacePoint } from './scene-types.js';
import { COLOURED_KINDS } from './surface-materials.js';

export class Picking {
  private readonly raycaster = new Raycaster();

  constructor(
    private readonly model: HomeModel,
    private readonly rig: CameraRig,
    private readonly cuts: LevelCutUniforms,
    private readonly ceiling: CeilingMode,
  ) {}

  /**
   * Whether a point (bundle axes) is in view and the first drawn surface at its pixel lies no
   * nearer than it (within 0.1 m): the labels' final check of the points they refer to.
   */
  sees(p: Vec3): boolean {
    const { x, y, visible } = this.rig.toCanvas(p);
    if (!visible) return false;
    const hit = this.surfaceHitAt(x, y);
    if (hit === undefined) return true;
    return hit.distance >= this.rig.camera.position.distanceTo(new Vector3(...p)) - 0.1;
  }

  /** The first hit on a drawn, opaque surface below the wall cut under a canvas point (CSS px). */
  surfaceHitAt(x: number, y: number): Intersection<Mesh> | undefined {
    this.raycaster.setFromCamera(this.rig.ndcAt(x, y), this.rig.camera);
    const targets = [...this.model.meshesByKind.values()].filter(
      (mesh) => mesh.name !== 'window' && !(mesh.name === 'ceiling' && this.ceiling !== 'shown'),
    );
    return this.raycaster
      .intersectObjects<Mesh>(targets, false)
      .find((h) => !(CUT_KINDS.has(h.object.name) && isCutAway(this.cuts, h.point.y)));
  }

  /** The room of a surface hit (its vertices' room slot), or null. */
  roomOfHit(hit: Intersection<Mesh>): string | null {
    const index = hit.object.geometry.getAttribute('roomIndex');
    const slot = hit.face === null || hit.face === undefined ? -1 : index.getX(hit.face.a);
    return this.model.roomOfSlot(slot);
  }

  /**
   * The room under a canvas point (CSS px), or null: the room of the first surface the ray
   * meets that the cut left standing, or else the first room volume.
   */
  roomAt(x: number, y: number): string | null {
    const hit = this.surfaceHitAt(x, y);
    if (hit !== undefined) return this.roomOfHit(hit);
    const volume = this.raycaster.intersectObjects(this.model.roomVolumes, false)[0];
    return volume === undefined ? null : (volume.object.userData as { room: string }).room;
  }

  /**
   * The wall, floor or ceiling point under a canvas point (CSS px) the ray meets first, its room,
   * and the point `offset` metres along its normal where the shader samples the value volume.
   */
  surfacePointAt(x: number, y: number, offset: number): SurfacePoint | null {
    const hit = this.surfaceHitAt(x, y);
    if (hit === undefined || !COLOURED_KINDS.has(hit.object.name)) return null;
    const room = this.roomOfHit(hit);
    if (room === null || hit.face == null) return null;
    const normal = (hit.normal ?? hit.face.normal).clone().normalize();
    const sample = hit.point.clone().addScaledVector(normal, offset);
    return {
      room,
      point: [hit.point.x, hit.point.y, hit.point.z],
      samplePoint: [sample.x, sample.y, sample.z],
    };
  }
}
