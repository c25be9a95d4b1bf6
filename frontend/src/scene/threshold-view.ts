/**
 * The threshold view's GPU side in surfaces mode: the time steps' source values as a float
 * texture and the uniforms of `shaders/threshold.ts`.
 */
import {
  Color,
  DataTexture,
  FloatType,
  NearestFilter,
  RGBAFormat,
  SRGBColorSpace,
  Vector4,
  type WebGLProgramParametersWithUniforms,
} from 'three';

import type { Rgb } from '../colour-scale.js';
import { MAX_THRESHOLD_STEPS, THRESHOLD_COLOUR, THRESHOLD_HEAD } from './shaders/threshold.js';
import { MAX_SOURCE_TEXTURES } from './shaders/home-surface.js';

/** The range's time steps: each step's length (s) and each distance source's value (null: none). */
export interface ThresholdSteps {
  value: number;
  below: boolean;
  steps: readonly { length: number; sources: Readonly<Record<string, number | null>> }[];
  /** Colours at a share of 0 and of 1 (sRGB). */
  none: Rgb;
  full: Rgb;
}

const WIDTH = 1 + 2 * MAX_SOURCE_TEXTURES;

export class ThresholdView {
  readonly uniforms = {
    thresholdSteps: { value: null as DataTexture | null },
    thresholdParams: { value: new Vector4(0, 0, 0, 0) },
    thresholdNone: { value: new Color() },
    thresholdFull: { value: new Color() },
  };
  private key = '';

  /** Adds the threshold GLSL to a surfaces material's shader. */
  inject(shader: WebGLProgramParametersWithUniforms): void {
    Object.assign(shader.uniforms, this.uniforms);
    shader.fragmentShader = shader.fragmentShader
      .replace('#include <common>', `#include <common>\n${THRESHOLD_HEAD}`)
      .replace('#include <color_fragment>', `${THRESHOLD_COLOUR}\n#include <color_fragment>`);
  }

  /**
   * Shows the shares over these steps (null: the view is off). `sourceIds` are the distance
   * sources in texture order. Returns whether a render is due.
   */
  set(threshold: ThresholdSteps | null, sourceIds: readonly string[]): boolean {
    const params = this.uniforms.thresholdParams.value;
    if (threshold === null) {
      if (params.w === 0) return false;
      params.w = 0;
      this.key = '';
      return true;
    }
    const steps = sample(threshold.steps, MAX_THRESHOLD_STEPS);
    const key = JSON.stringify([
      threshold.value,
      threshold.below,
      steps,
      threshold.none,
      threshold.full,
      sourceIds,
    ]);
    if (key === this.key) return false;
    this.key = key;
    const rows = Math.max(1, steps.length);
    const data = new Float32Array(WIDTH * rows * 4);
    steps.forEach((step, row) => {
      const base = row * WIDTH * 4;
      data[base] = step.length;
      sourceIds.forEach((id, index) => {
        const value = step.sources[id] ?? null;
        const group = Math.floor(index / 4);
        const channel = index % 4;
        if (group >= MAX_SOURCE_TEXTURES) return;
        data[base + (1 + 2 * group) * 4 + channel] = value === null ? 0 : 1;
        data[base + (2 + 2 * group) * 4 + channel] = value ?? 0;
      });
    });
    this.uniforms.thresholdSteps.value?.dispose();
    const texture = new DataTexture(data, WIDTH, rows, RGBAFormat, FloatType);
    texture.minFilter = NearestFilter;
    texture.magFilter = NearestFilter;
    texture.needsUpdate = true;
    this.uniforms.thresholdSteps.value = texture;
    params.set(threshold.value, threshold.below ? 1 : 0, steps.length, 1);
    this.uniforms.thresholdNone.value.setRGB(...threshold.none, SRGBColorSpace);
    this.uniforms.thresholdFull.value.setRGB(...threshold.full, SRGBColorSpace);
    return true;
  }

  dispose(): void {
    this.uniforms.thresholdSteps.value?.dispose();
    this.uniforms.thresholdSteps.value = null;
  }
}

/**
 * At most `limit` steps, evenly spread over the given ones, each standing for the time of the
 * steps it replaces (so the shares stay time-weighted).
 */
export function sample<T extends { length: number }>(steps: readonly T[], limit: number): T[] {
  if (steps.length <= limit) return [...steps];
  const out: T[] = [];
  for (let i = 0; i < limit; i += 1) {
    const from = Math.floor((i * steps.length) / limit);
    const to = Math.floor(((i + 1) * steps.length) / limit);
    const picked = steps[Math.floor((from + to) / 2)];
    if (picked === undefined) continue;
    let length = 0;
    for (let j = from; j < to; j += 1) length += steps[j]?.length ?? 0;
    out.push({ ...picked, length });
  }
  return out;
}
