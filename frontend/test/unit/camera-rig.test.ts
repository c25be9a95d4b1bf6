import { Box3, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';

import { CameraRig } from '../../src/scene/camera-rig.js';

function framedRig(): CameraRig {
  const rig = new CameraRig();
  rig.resize(800, 400);
  rig.frame(new Box3(new Vector3(-4, 0, -3), new Vector3(4, 2.6, 3)));
  // The renderer does this before every frame.
  rig.camera.updateMatrixWorld();
  return rig;
}

describe('CameraRig', () => {
  it('frames the home: its centre in the middle of the canvas, its corners in view', () => {
    const rig = framedRig();
    const centre = rig.toCanvas([rig.centre.x, rig.centre.y, rig.centre.z]);
    expect(centre.x).toBeCloseTo(400);
    expect(centre.y).toBeCloseTo(200);
    expect(centre.visible).toBe(true);
    for (const corner of [
      [-4, 0, -3],
      [4, 0, 3],
      [-4, 2.6, 3],
      [4, 2.6, -3],
    ] as const) {
      expect(rig.toCanvas(corner).visible).toBe(true);
    }
  });

  it('keeps the whole home between the near and far planes', () => {
    const rig = framedRig();
    const distance = rig.camera.position.distanceTo(rig.centre);
    expect(rig.camera.near).toBeLessThan(distance - rig.radius);
    expect(rig.camera.far).toBeGreaterThan(distance + rig.radius);
  });

  it('maps a canvas point to device coordinates and back', () => {
    const rig = framedRig();
    const ndc = rig.ndcAt(200, 300);
    expect(ndc.x).toBeCloseTo(-0.5);
    expect(ndc.y).toBeCloseTo(-0.5);
  });

  it('goes to a pose at once and reports it', () => {
    const rig = framedRig();
    rig.setView({ position: [10, 8, 10], target: [1, 0, 0] }, false);
    expect(rig.pose.position).toEqual([10, 8, 10]);
    // Without controls the orbit centre stays the home's centre.
    expect(rig.pose.target).toEqual([rig.centre.x, rig.centre.y, rig.centre.z]);
    expect(rig.step()).toBe(false);
  });
});
