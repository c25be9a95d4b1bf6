import { Group, Mesh, PlaneGeometry } from 'three';
import { describe, expect, it } from 'vitest';

import type { Bundle } from '../../src/home.js';
import { CameraRig } from '../../src/scene/camera-rig.js';
import { fieldUniforms } from '../../src/scene/field-textures.js';
import { HomeModel } from '../../src/scene/home-model.js';
import { levelCutUniforms, setLevelCuts } from '../../src/scene/level-cuts.js';
import { Picking } from '../../src/scene/picking.js';
import { SurfaceMaterials } from '../../src/scene/surface-materials.js';
import { compositeUniforms } from '../../src/scene/volume-pass.js';

const bundle = {
  levels: [{ id: 'ground', name: 'Ground', elevation: 0, height: 2.6, slab_thickness: 0.3 }],
  rooms: [
    {
      id: 'living',
      name: 'Living',
      level: 'ground',
      polygon: [
        [-2, -2],
        [2, -2],
        [2, 2],
        [-2, 2],
      ],
    },
  ],
  openings: [],
  sensors: [],
} as unknown as Bundle;

/** A horizontal 4 × 4 m square of `kind` at `height`, in the living room. */
function square(kind: string, height: number): Mesh {
  const mesh = new Mesh(new PlaneGeometry(4, 4));
  mesh.rotation.x = -Math.PI / 2;
  mesh.position.y = height;
  mesh.userData = { kind, room: 'living' };
  return mesh;
}

/** A home of the given squares, cut at 1.4 m, seen straight from above on a 100 × 100 canvas. */
function picking(parts: Mesh[]): Picking {
  const cuts = levelCutUniforms();
  setLevelCuts(cuts, bundle, 1.4);
  const materials = new SurfaceMaterials(cuts, fieldUniforms(), compositeUniforms());
  const model = new HomeModel(bundle);
  const gltf = new Group();
  gltf.add(...parts);
  const options = { wallHeight: 1.4, ceiling: 'hidden', labels: true, sensors: true } as const;
  model.buildMeshes(gltf, materials, options, { ceiling: 'hidden', hasField: false });
  const rig = new CameraRig();
  rig.resize(100, 100);
  rig.setView({ position: [0, 10, 0.001], target: [0, 0, 0] }, false);
  rig.camera.updateMatrixWorld();
  return new Picking(model, rig, cuts, 'hidden');
}

describe('Picking', () => {
  it('finds the floor and its room under the canvas centre', () => {
    const pick = picking([square('floor', 0)]);
    const hit = pick.surfaceHitAt(50, 50);
    expect(hit?.object.name).toBe('floor');
    expect(hit?.point.y).toBeCloseTo(0);
    expect(pick.roomAt(50, 50)).toBe('living');
  });

  it('looks through a wall above the cut, not through one below it', () => {
    expect(picking([square('floor', 0), square('wall', 2)]).surfaceHitAt(50, 50)?.object.name).toBe(
      'floor',
    );
    expect(picking([square('floor', 0), square('wall', 1)]).surfaceHitAt(50, 50)?.object.name).toBe(
      'wall',
    );
  });

  it('samples a surface point off the surface along its normal', () => {
    const point = picking([square('floor', 0)]).surfacePointAt(50, 50, 0.1);
    expect(point?.room).toBe('living');
    expect(point?.point[1]).toBeCloseTo(0);
    expect(point?.samplePoint[1]).toBeCloseTo(0.1);
  });

  it('finds nothing off the home', () => {
    const pick = picking([square('floor', 0)]);
    expect(pick.surfaceHitAt(1, 1)).toBeUndefined();
    expect(pick.roomAt(1, 1)).toBeNull();
  });
});
