/**
 * The camera and how it moves: the initial 3/4 view that fits the home, orbit controls, flights
 * to stored views, the depth range, and the mapping between the home and the canvas.
 */
import { Box3, type Fog, PerspectiveCamera, Vector2, Vector3 } from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

import type { Vec3 } from '../home.js';
import { CameraFlight, type CameraPose } from './camera-flight.js';
import { canvasToNdc, depthRange, ndcToCanvas } from './geometry.js';

/** Camera elevation above the horizon and azimuth from the plan's bottom edge, in degrees. */
const VIEW_ELEVATION_DEG = 50;
const VIEW_AZIMUTH_DEG = 28;
/** How long the camera takes to fly to a stored view (ms). */
const VIEW_FLIGHT_MS = 650;
/** The share of the canvas's half width and half height the framed home may fill. */
const FRAME_FILL = 0.97;
/** Where the fog starts and where it hides all, behind the orbit centre, in home radii. */
const FOG_NEAR = 0.9;
const FOG_FAR = 3.7;

/**
 * The distance from `centre` along `direction` (unit, towards the camera) at which a camera
 * looking at `centre` sees all of `box`: each corner within `fill` of the half extents of a view
 * `tanHalfFov` high (tangent of half the vertical field of view) and `aspect` wide. Exact for the
 * perspective (a corner nearer the camera needs more room), so a wide and a tall canvas are both
 * filled. Pure.
 */
export function fitDistance(
  box: Box3,
  centre: Vector3,
  direction: Vector3,
  tanHalfFov: number,
  aspect: number,
  fill = FRAME_FILL,
): number {
  const forward = direction.clone().negate();
  const right = new Vector3().crossVectors(forward, new Vector3(0, 1, 0)).normalize();
  const up = new Vector3().crossVectors(right, forward);
  const tanY = tanHalfFov * fill;
  const tanX = tanHalfFov * aspect * fill;
  let distance = 0;
  const q = new Vector3();
  for (const x of [box.min.x, box.max.x]) {
    for (const y of [box.min.y, box.max.y]) {
      for (const z of [box.min.z, box.max.z]) {
        q.set(x, y, z).sub(centre);
        // A corner `along` nearer the camera than the centre is seen at depth distance - along.
        const along = q.dot(direction);
        const need = Math.max(Math.abs(q.dot(right)) / tanX, Math.abs(q.dot(up)) / tanY);
        distance = Math.max(distance, along + need);
      }
    }
  }
  return distance;
}

export class CameraRig {
  readonly camera = new PerspectiveCamera(35, 1, 0.1, 400);
  /** The home's centre and radius (m), from `frame`. */
  readonly centre = new Vector3();
  radius = 10;
  /** The box the initial view fits (the home as drawn). */
  private readonly framedBox = new Box3();
  /**
   * Whether the view is the initial framing, untouched: a new canvas size frames it again
   * (the canvas's final size is known only after the scene is built).
   */
  private framed = false;
  private controlsOf: OrbitControls | undefined;
  /** A camera move under way to a stored view (stepped once per frame drawn). */
  private flight: CameraFlight | undefined;
  private width = 1;
  private height = 1;

  /** The orbit controls, once enabled. */
  get controls(): OrbitControls | undefined {
    return this.controlsOf;
  }

  /** The point the camera orbits. */
  get target(): Vector3 {
    return this.controlsOf?.target ?? this.centre;
  }

  /** The canvas size in CSS pixels. */
  get size(): { width: number; height: number } {
    return { width: this.width, height: this.height };
  }

  /**
   * Places the fog that fades the ground into the backdrop beyond the home: it starts a little
   * behind the home as the camera sees it (the camera's distance from the orbit centre plus most
   * of the home's radius) wherever the camera is, so a far camera (a tall, narrow card) sees the
   * home clear.
   */
  placeFog(fog: Fog): void {
    const distance = this.camera.position.distanceTo(this.target);
    fog.near = distance + this.radius * FOG_NEAR;
    fog.far = distance + this.radius * FOG_FAR;
  }

  /** Fits the view to a box (the home as drawn) and goes to the initial view. */
  frame(box: Box3): void {
    this.framedBox.copy(box);
    box.getCenter(this.centre);
    this.radius = Math.max(1, box.getSize(new Vector3()).length() / 2);
    this.resetView();
  }

  /** Back to the initial view: a 3/4 view from above that fits the home to the canvas. */
  resetView(): void {
    this.flight = undefined;
    this.framed = true;
    const elevation = (VIEW_ELEVATION_DEG * Math.PI) / 180;
    const azimuth = (VIEW_AZIMUTH_DEG * Math.PI) / 180;
    const direction = new Vector3(
      Math.sin(azimuth) * Math.cos(elevation),
      Math.sin(elevation),
      Math.cos(azimuth) * Math.cos(elevation),
    );
    const camera = this.camera;
    const tanHalfFov = Math.tan((camera.fov * Math.PI) / 360);
    const box = this.framedBox.isEmpty()
      ? new Box3().setFromCenterAndSize(
          this.centre,
          new Vector3(1, 1, 1).multiplyScalar(this.radius),
        )
      : this.framedBox;
    const distance = Math.max(
      fitDistance(box, this.centre, direction, tanHalfFov, camera.aspect),
      this.radius * 0.5,
    );
    camera.position.copy(this.centre).addScaledVector(direction, distance);
    this.setDepthRange(distance);
    camera.lookAt(this.centre);
    this.controlsOf?.target.copy(this.centre);
    this.controlsOf?.update();
  }

  /** The camera's position and the point it looks at (the orbit centre), in bundle axes. */
  get pose(): CameraPose {
    const target = this.target;
    const p = this.camera.position;
    return { position: [p.x, p.y, p.z], target: [target.x, target.y, target.z] };
  }

  /** Moves the camera to a pose: at once, or in a short flight stepped by `step()`. */
  setView(pose: CameraPose, animate: boolean): void {
    this.flight = undefined;
    this.framed = false;
    if (!animate) {
      this.applyPose(new Vector3(...pose.position), new Vector3(...pose.target));
      return;
    }
    this.flight = new CameraFlight(this.pose, pose, VIEW_FLIGHT_MS);
  }

  /**
   * Orbit, pan and zoom with mouse and touch on `canvas`; `onChange` whenever the view moved.
   * Damping runs on the frames the owner draws (see `step`).
   */
  enableControls(canvas: HTMLCanvasElement, onChange: () => void): void {
    const controls = new OrbitControls(this.camera, canvas);
    controls.target.copy(this.centre);
    controls.enableDamping = true;
    controls.dampingFactor = 0.18;
    controls.maxPolarAngle = Math.PI * 0.49;
    controls.minDistance = 2;
    controls.maxDistance = this.radius * 6;
    controls.addEventListener('change', onChange);
    // Grabbing the view stops a flight to a stored view where it is.
    controls.addEventListener('start', () => {
      this.flight = undefined;
      this.framed = false;
    });
    controls.update();
    this.controlsOf = controls;
  }

  /** Advances the flight and the controls' damping; returns whether the view is moving. */
  step(): boolean {
    const flying = this.stepFlight();
    return (this.controlsOf?.update() ?? false) || flying;
  }

  /** Sets the canvas size in CSS pixels. */
  resize(width: number, height: number): void {
    this.width = width;
    this.height = height;
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
    if (this.framed) this.resetView();
  }

  /** A point (bundle axes) in normalised device coordinates. */
  toNdc(point: Vec3): Vec3 {
    const p = new Vector3(...point).project(this.camera);
    return [p.x, p.y, p.z];
  }

  /** Where a point (bundle axes) appears on the canvas (CSS px), and whether it is in view. */
  toCanvas(point: Vec3): { x: number; y: number; visible: boolean } {
    const [x, y, z] = this.toNdc(point);
    return {
      ...ndcToCanvas(x, y, this.width, this.height),
      visible: Math.abs(x) <= 1 && Math.abs(y) <= 1 && Math.abs(z) <= 1,
    };
  }

  /** The point (bundle axes) seen at a canvas point (CSS px) at a depth given in NDC (-1..1). */
  atCanvas(x: number, y: number, ndcDepth: number): Vec3 {
    const ndc = canvasToNdc(x, y, this.width, this.height);
    const p = new Vector3(ndc.x, ndc.y, ndcDepth).unproject(this.camera);
    return [p.x, p.y, p.z];
  }

  /** A canvas point (CSS px) in normalised device coordinates, for a raycaster. */
  ndcAt(x: number, y: number): Vector2 {
    const ndc = canvasToNdc(x, y, this.width, this.height);
    return new Vector2(ndc.x, ndc.y);
  }

  /** The scale of a sprite that is not attenuated (sizeAttenuation off) per CSS pixel. */
  spriteScalePerPixel(): number {
    return 2 / (this.height * this.camera.projectionMatrix.elements[5]);
  }

  dispose(): void {
    this.controlsOf?.dispose();
    this.controlsOf = undefined;
    this.flight = undefined;
  }

  private applyPose(position: Vector3, target: Vector3): void {
    this.camera.position.copy(position);
    this.setDepthRange(position.distanceTo(this.centre));
    this.camera.lookAt(target);
    this.controlsOf?.target.copy(target);
  }

  /** Near and far planes for a camera `distance` from the home's centre. */
  private setDepthRange(distance: number): void {
    const { near, far } = depthRange(distance, this.radius);
    this.camera.near = near;
    this.camera.far = far;
    this.camera.updateProjectionMatrix();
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
}
