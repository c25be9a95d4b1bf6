/**
 * three.js's PCF shadow lookup with the same five Vogel-disk taps, rotated by the same per-pixel
 * angle, but computed with one `cos`/`sin` pair per fragment instead of one per tap: the tap
 * offsets are constants, turned by a 2 × 2 rotation. The picture is the same; transcendental
 * functions are expensive on CPU renderers and weak GPUs.
 */
import { ShaderChunk } from 'three';

const GOLDEN_ANGLE = 2.399963229728653;
const TAPS = 5;

/** The Vogel-disk tap `i` of `TAPS` at angle 0, as three's `vogelDiskSample` computes it. */
function tap(i: number): [number, number] {
  const r = Math.sqrt((i + 0.5) / TAPS);
  const theta = i * GOLDEN_ANGLE;
  return [Math.cos(theta) * r, Math.sin(theta) * r];
}

const ROTATED_TAPS = /* glsl */ `vec2 rotation = vec2( cos( phi ), sin( phi ) );
				mat2 turn = mat2( rotation.x, rotation.y, -rotation.y, rotation.x );
				shadow = (
${Array.from({ length: TAPS }, (_, i) => {
  const [x, y] = tap(i);
  return `					texture( shadowMap, vec3( shadowCoord.xy + turn * vec2( ${x.toFixed(9)}, ${y.toFixed(9)} ) * radius, shadowCoord.z ) )`;
}).join(' +\n')}
				) * 0.2;`;

const ORIGINAL_START =
  'shadow = (\n\t\t\t\t\ttexture( shadowMap, vec3( shadowCoord.xy + vogelDiskSample( 0, 5, phi )';
const ORIGINAL_END = ') * 0.2;';

/**
 * `shadowmap_pars_fragment` with the rotated taps; three's own chunk when its PCF block is not
 * the expected one (another three.js version), so shadows never break.
 */
export const SHADOW_PARS_FRAGMENT: string = (() => {
  const chunk = ShaderChunk.shadowmap_pars_fragment;
  const start = chunk.indexOf(ORIGINAL_START);
  const end = start < 0 ? -1 : chunk.indexOf(ORIGINAL_END, start);
  if (start < 0 || end < 0) return chunk;
  return chunk.slice(0, start) + ROTATED_TAPS + chunk.slice(end + ORIGINAL_END.length);
})();

/** Puts the rotated-tap shadow lookup into a material's fragment shader (in `onBeforeCompile`). */
export function useRotatedShadowTaps(fragmentShader: string): string {
  return fragmentShader.replace('#include <shadowmap_pars_fragment>', SHADOW_PARS_FRAGMENT);
}
