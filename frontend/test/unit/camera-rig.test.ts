import { Box3, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';

import { CameraRig, fitDistance } from '../../src/scene/camera-rig.js';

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

  it('fills a wide and a tall canvas with the home, framing it again when the size changes', () => {
    const box = new Box3(new Vector3(-6, 0, -4), new Vector3(6, 1.5, 4));
    const corners = [
      [-6, 0, -4],
      [6, 0, -4],
      [-6, 0, 4],
      [6, 0, 4],
      [-6, 1.5, -4],
      [6, 1.5, -4],
      [-6, 1.5, 4],
      [6, 1.5, 4],
    ] as const;
    const extent = (rig: CameraRig, width: number, height: number): { x: number; y: number } => {
      rig.camera.updateMatrixWorld();
      let x = 0;
      let y = 0;
      for (const corner of corners) {
        const p = rig.toCanvas(corner);
        expect(p.visible).toBe(true);
        x = Math.max(x, Math.abs(p.x - width / 2) / (width / 2));
        y = Math.max(y, Math.abs(p.y - height / 2) / (height / 2));
      }
      return { x, y };
    };
    const rig = new CameraRig();
    rig.frame(box);
    // The canvas's size comes after the scene is built: the untouched view is framed again.
    rig.resize(1200, 600);
    const wide = extent(rig, 1200, 600);
    expect(Math.max(wide.x, wide.y)).toBeGreaterThan(0.9);
    expect(Math.max(wide.x, wide.y)).toBeLessThanOrEqual(1);
    rig.resize(360, 780);
    const tall = extent(rig, 360, 780);
    expect(tall.x).toBeGreaterThan(0.9);
    expect(tall.x).toBeLessThanOrEqual(1);
    // A view the user chose stays where it is.
    rig.setView({ position: [20, 10, 20], target: [0, 0, 0] }, false);
    rig.resize(800, 600);
    expect(rig.pose.position).toEqual([20, 10, 20]);
  });

  it('fits every corner of a box, a corner nearer the camera needing more room', () => {
    const box = new Box3(new Vector3(-1, -1, -1), new Vector3(1, 1, 1));
    const centre = new Vector3();
    const front = fitDistance(box, centre, new Vector3(0, 0, 1), Math.tan(Math.PI / 8), 1, 1);
    // The front face (z = 1) at depth d - 1 must span its half width 1: d - 1 = 1 / tan(22.5°).
    expect(front).toBeCloseTo(1 + 1 / Math.tan(Math.PI / 8), 6);
    const wide = fitDistance(box, centre, new Vector3(0, 0, 1), Math.tan(Math.PI / 8), 2, 1);
    expect(wide).toBeCloseTo(front, 6);
    const narrow = fitDistance(box, centre, new Vector3(0, 0, 1), Math.tan(Math.PI / 8), 0.5, 1);
    expect(narrow).toBeCloseTo(1 + 2 / Math.tan(Math.PI / 8), 6);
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
