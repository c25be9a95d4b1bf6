/** The slice view: a horizontal plane through every room, coloured by the interpolated field. */
import {
  BufferAttribute,
  BufferGeometry,
  DoubleSide,
  Mesh,
  ShaderMaterial,
  ShapeUtils,
  Vector2,
} from 'three';

import type { Bundle } from '../home.js';
import { SLICE_FRAGMENT, SLICE_VERTEX } from './shaders/volume.js';
import { fieldDefines, type Uniforms } from './volume-pass.js';

/**
 * The slice view's plane: every room's outline at `sliceHeight` above its level's floor (kept
 * below its ceiling), coloured by the field. The height is a uniform: moving the slice costs
 * one frame.
 */
export function buildSlice(bundle: Bundle, field: Uniforms, sliceHeight: number): Mesh {
  const positions: number[] = [];
  const spans: number[] = [];
  for (const room of bundle.rooms) {
    const level = bundle.levels.find((l) => l.id === room.level);
    if (level === undefined) continue;
    const contour = room.polygon.map(([x, y]) => new Vector2(x, y));
    for (const triangle of ShapeUtils.triangulateShape(contour, [])) {
      for (const index of triangle) {
        const p = contour[index] ?? new Vector2();
        positions.push(p.x, 0, -p.y);
        spans.push(level.elevation, level.height);
      }
    }
  }
  const geometry = new BufferGeometry();
  geometry.setAttribute('position', new BufferAttribute(new Float32Array(positions), 3));
  geometry.setAttribute('levelSpan', new BufferAttribute(new Float32Array(spans), 2));
  const material = new ShaderMaterial({
    name: 'slice',
    vertexShader: SLICE_VERTEX,
    fragmentShader: SLICE_FRAGMENT,
    defines: fieldDefines(),
    uniforms: { ...field, sliceHeight: { value: sliceHeight } },
    // Plan outlines may wind either way; the plane is seen from above and below.
    side: DoubleSide,
  });
  const mesh = new Mesh(geometry, material);
  mesh.name = 'slice';
  mesh.frustumCulled = false;
  return mesh;
}
