/**
 * A short camera move from one pose to another: the target glides in a straight line, the camera
 * swings around it (distance, height angle and bearing eased separately, the short way round), so
 * it does not cut through the home. Eased in and out; the scene steps it once per frame it draws.
 */
import { Spherical, Vector3 } from 'three';

import type { Vec3 } from '../home.js';

export interface CameraPose {
  position: Vec3;
  target: Vec3;
}

/** Cubic ease in and out on [0, 1]. */
export function easeInOut(t: number): number {
  const x = Math.min(Math.max(t, 0), 1);
  return x < 0.5 ? 4 * x * x * x : 1 - (-2 * x + 2) ** 3 / 2;
}

export class CameraFlight {
  private readonly fromTarget: Vector3;
  private readonly toTarget: Vector3;
  private readonly from = new Spherical();
  private readonly to = new Spherical();
  private startTime: number | undefined;

  constructor(
    from: CameraPose,
    to: CameraPose,
    private readonly durationMs: number,
  ) {
    this.fromTarget = new Vector3(...from.target);
    this.toTarget = new Vector3(...to.target);
    this.from.setFromVector3(new Vector3(...from.position).sub(this.fromTarget));
    this.to.setFromVector3(new Vector3(...to.position).sub(this.toTarget));
    // The short way round.
    let turn = this.to.theta - this.from.theta;
    while (turn > Math.PI) turn -= 2 * Math.PI;
    while (turn < -Math.PI) turn += 2 * Math.PI;
    this.to.theta = this.from.theta + turn;
  }

  /**
   * The pose at time `now` (ms; the first call starts the clock) written into `position` and
   * `target`. Returns whether the flight is over.
   */
  step(now: number, position: Vector3, target: Vector3): boolean {
    this.startTime ??= now;
    const t = this.durationMs <= 0 ? 1 : (now - this.startTime) / this.durationMs;
    const k = easeInOut(t);
    target.lerpVectors(this.fromTarget, this.toTarget, k);
    const spherical = new Spherical(
      this.from.radius + (this.to.radius - this.from.radius) * k,
      this.from.phi + (this.to.phi - this.from.phi) * k,
      this.from.theta + (this.to.theta - this.from.theta) * k,
    );
    position.setFromSpherical(spherical).add(target);
    return t >= 1;
  }
}
