/**
 * GLSL of the volume view (ray marching through the rooms' air), its compositing over the
 * model, and the slice view. The field is the surfaces mode's: `FRAGMENT_HEAD` of
 * `home-surface.ts` with SURFACE_IDW defined supplies the baked value volume (`valueVolume`,
 * `valueReference`), `rampPosition` and the colour ramp, bound to the same uniform objects as the
 * surfaces, so a sample costs one texture fetch whatever the number of sensors.
 *
 * March uniforms (besides three's camera uniforms and the field's):
 *   sampler2D opaqueDepth    the opaque model's depth, packed RGBA, same size as the target
 *                            the march draws into: the nearest depth over each pixel's
 *                            footprint of the full-resolution depth (DEPTH_REDUCE_FRAGMENT)
 *   vec2  targetSize         that size in pixels
 *   float cameraNear, cameraFar
 *   vec3  boxMin, boxMax     the rooms' air (bounding box of the room volumes), world axes
 *   sampler3D roomMask       1 inside a room's boundary volume, 0 outside (atlas grid, R8)
 *   int   stepCount          samples per ray (at most MAX_STEPS)
 *   float frameSeed          varies the per-pixel jitter from frame to frame; < 0: no jitter
 *   vec4  volumeTransfer     x = preset (0 extremes, 1 fog, 2 threshold), y = threshold,
 *                            z = extinction per metre at full strength (for fog: already times
 *                            its factor), w = threshold softness
 *
 * The march writes premultiplied colour (linear) and opacity; the composite pass upsamples the
 * accumulated sum by depth, divides it by the number of frames and blends it over the frame
 * (premultiplied alpha).
 */
import { COVERED_MIN } from '../../value-volume.js';
import { FRAGMENT_HEAD } from './home-surface.js';

export const MAX_STEPS = 96;

/** The varyings FRAGMENT_HEAD declares, written so the programs link on every driver. */
const SHARED_VARYINGS = /* glsl */ `
varying float vRoomIndex;
varying vec3 vCutWorld;
varying vec3 vCutNormal;
`;

export const MARCH_VERTEX = /* glsl */ `
${SHARED_VARYINGS}
varying vec3 vWorld;
void main() {
  vec4 world = modelMatrix * vec4(position, 1.0);
  vWorld = world.xyz;
  vRoomIndex = -1.0;
  vCutWorld = world.xyz;
  vCutNormal = vec3(0.0, 1.0, 0.0);
  gl_Position = projectionMatrix * viewMatrix * world;
}
`;

/**
 * The interpolated value at a point (texture coordinates of the atlas), read from the baked value
 * volume as the surfaces read it; weightSum (the filtered coverage) 0: no value there.
 */
const FIELD_VALUE = /* glsl */ `
float fieldValue(vec3 uvw, out float weightSum) {
  vec2 baked = texture(valueVolume, uvw).rg;
  weightSum = baked.g > ${COVERED_MIN.toFixed(6)} ? baked.g : 0.0;
  return valueReference + baked.r / max(baked.g, ${COVERED_MIN.toFixed(6)});
}

vec3 rampColour(float value) {
  float t = rampPosition(value);
  return texture(scaleRamp, vec2((t * 255.0 + 0.5) / 256.0, 0.5)).rgb;
}
`;

export const MARCH_FRAGMENT = /* glsl */ `
${FRAGMENT_HEAD}
#include <packing>
${FIELD_VALUE}
#define MAX_STEPS ${MAX_STEPS}
uniform sampler2D opaqueDepth;
uniform vec2 targetSize;
uniform float cameraNear;
uniform float cameraFar;
uniform vec3 boxMin;
uniform vec3 boxMax;
uniform sampler3D roomMask;
uniform int stepCount;
uniform float frameSeed;
uniform vec4 volumeTransfer;
varying vec3 vWorld;

/** Hash without sine (Dave Hoskins), 0..1. */
float hash12(vec2 p) {
  vec3 p3 = fract(vec3(p.xyx) * 0.1031);
  p3 += dot(p3, p3.yzx + 33.33);
  return fract((p3.x + p3.y) * p3.z);
}

/** As transfer-function.ts's transferFactor. */
float transferFactor(float value) {
  if (volumeTransfer.x > 1.5) {
    return smoothstep(volumeTransfer.y - volumeTransfer.w * 0.5, volumeTransfer.y + volumeTransfer.w * 0.5, value);
  }
  if (volumeTransfer.x > 0.5) return 1.0;
  float side = value >= scaleParams.y ? scaleParams.z - scaleParams.y : scaleParams.y - scaleParams.x;
  return min(1.0, abs(value - scaleParams.y) / max(side, 1e-6));
}

void main() {
  vec3 dir = normalize(vWorld - cameraPosition);
  vec3 safe = sign(dir) * max(abs(dir), vec3(1e-6)) + vec3(equal(dir, vec3(0.0))) * 1e-6;
  vec3 inv = 1.0 / safe;
  vec3 ta = (boxMin - cameraPosition) * inv;
  vec3 tb = (boxMax - cameraPosition) * inv;
  vec3 tsmall = min(ta, tb);
  vec3 tbig = max(ta, tb);
  float tNear = max(max(tsmall.x, tsmall.y), max(tsmall.z, 0.0));
  float tFar = min(min(tbig.x, tbig.y), tbig.z);
  float depth = unpackRGBAToDepth(texture(opaqueDepth, gl_FragCoord.xy / targetSize));
  if (depth < 0.99999) {
    vec3 forward = -vec3(viewMatrix[0][2], viewMatrix[1][2], viewMatrix[2][2]);
    float viewZ = perspectiveDepthToViewZ(depth, cameraNear, cameraFar);
    tFar = min(tFar, -viewZ / max(dot(dir, forward), 1e-4));
  }
  if (tFar <= tNear) {
    gl_FragColor = vec4(0.0);
    return;
  }
  float dt = (tFar - tNear) / float(stepCount);
  float jitter = frameSeed < 0.0 ? 0.5 : hash12(gl_FragCoord.xy + vec2(frameSeed * 37.7, frameSeed * 11.3));
  vec3 colour = vec3(0.0);
  float alpha = 0.0;
  for (int i = 0; i < MAX_STEPS; i++) {
    if (i >= stepCount || alpha > 0.98) break;
    vec3 p = cameraPosition + dir * (tNear + (float(i) + jitter) * dt);
    vec3 uvw = (p - atlasOrigin) / atlasExtent;
    float inside = smoothstep(0.35, 0.65, texture(roomMask, uvw).r);
    if (inside <= 0.0) continue;
    float weightSum;
    float value = fieldValue(uvw, weightSum);
    if (weightSum <= 0.0) continue;
    float a = 1.0 - exp(-volumeTransfer.z * transferFactor(value) * inside * dt);
    colour += (1.0 - alpha) * a * rampColour(value);
    alpha += (1.0 - alpha) * a;
  }
  gl_FragColor = vec4(colour, alpha);
}
`;

/**
 * The depth reduction and the composite are drawn with the march's box (back faces), so they
 * touch only the pixels where the air can be; they address their targets by pixel.
 */
export const COMPOSITE_VERTEX = /* glsl */ `
void main() {
  gl_Position = projectionMatrix * viewMatrix * modelMatrix * vec4(position, 1.0);
}
`;

/**
 * The nearest depth over each reduced-resolution pixel's footprint of the full-resolution depth
 * (`fullDepth`, packed RGBA; `footprint` × `footprint` full pixels from `fullSize`): rays of the
 * reduced image stop at the nearest surface any of its full pixels shows, so none passes an
 * edge that the picture draws.
 */
export const DEPTH_REDUCE_FRAGMENT = /* glsl */ `
#include <packing>
uniform sampler2D fullDepth;
uniform vec2 fullSize;
uniform int footprint;
void main() {
  vec2 corner = floor(gl_FragCoord.xy) * float(footprint);
  float nearest = 1.0;
  for (int y = 0; y < 4; y++) {
    if (y >= footprint) break;
    for (int x = 0; x < 4; x++) {
      if (x >= footprint) break;
      vec2 p = min(corner + vec2(float(x), float(y)) + 0.5, fullSize - 0.5);
      nearest = min(nearest, unpackRGBAToDepth(texture(fullDepth, p / fullSize)));
    }
  }
  gl_FragColor = packDepthToRGBA(nearest);
}
`;

/**
 * Averages the accumulated frames and blends them over the frame (premultiplied alpha),
 * upsampled by depth: of the four reduced-resolution texels around a pixel, those whose depth
 * (the nearest over their footprint, as the rays stopped) matches the pixel's full-resolution
 * depth count with their bilinear weights; where none matches, the one of nearest depth. So fog
 * stays on the surfaces' side of every edge: none over the background beyond the outline and
 * none over a wall whose neighbours show air. Where the filtered image is clear all around, the
 * pixel is left at once (one fetch).
 */
export const COMPOSITE_FRAGMENT = /* glsl */ `
#include <packing>
uniform sampler2D volumeImage;
uniform sampler2D lowDepth;
uniform sampler2D fullDepth;
uniform vec2 lowSize;
uniform vec2 fullSize;
uniform float frameWeight;
uniform float cameraNear;
uniform float cameraFar;

float viewDistance(float depth) {
  return depth >= 0.99999 ? cameraFar : -perspectiveDepthToViewZ(depth, cameraNear, cameraFar);
}

void main() {
  vec2 vUv = gl_FragCoord.xy / fullSize;
  // Clear air all around (most of the picture): one filtered fetch and out.
  if (texture(volumeImage, vUv).a * frameWeight <= 0.002) discard;
  float z = viewDistance(unpackRGBAToDepth(texture(fullDepth, vUv)));
  float tolerance = 0.04 * z + 0.05;
  vec2 p = vUv * lowSize - 0.5;
  vec2 base = floor(p);
  vec2 f = p - base;
  vec4 sum = vec4(0.0);
  float weight = 0.0;
  vec4 nearestSample = vec4(0.0);
  float nearestGap = 1e9;
  for (int i = 0; i < 4; i++) {
    vec2 o = vec2(float(i - (i / 2) * 2), float(i / 2));
    vec2 uv = (clamp(base + o, vec2(0.0), lowSize - 1.0) + 0.5) / lowSize;
    vec4 s = texture(volumeImage, uv);
    float gap = abs(viewDistance(unpackRGBAToDepth(texture(lowDepth, uv))) - z);
    vec2 b = mix(1.0 - f, f, o);
    float w = b.x * b.y * max(0.0, 1.0 - gap / tolerance);
    sum += s * w;
    weight += w;
    if (gap < nearestGap) {
      nearestGap = gap;
      nearestSample = s;
    }
  }
  sum = (weight > 1e-4 ? sum / weight : nearestSample) * frameWeight;
  if (sum.a <= 0.002) discard;
  vec3 colour = sum.rgb / sum.a;
  gl_FragColor = vec4(linearToOutputTexel(vec4(colour, 1.0)).rgb * sum.a, sum.a);
}
`;

export const SLICE_VERTEX = /* glsl */ `
${SHARED_VARYINGS}
attribute vec2 levelSpan;
uniform float sliceHeight;
void main() {
  vec4 world = modelMatrix * vec4(position, 1.0);
  world.y = levelSpan.x + min(sliceHeight, levelSpan.y - 0.02);
  vRoomIndex = -1.0;
  vCutWorld = world.xyz;
  vCutNormal = vec3(0.0, 1.0, 0.0);
  gl_Position = projectionMatrix * viewMatrix * world;
}
`;

export const SLICE_FRAGMENT = /* glsl */ `
${FRAGMENT_HEAD}
${FIELD_VALUE}
void main() {
  float weightSum;
  float value = fieldValue((vCutWorld - atlasOrigin) / atlasExtent, weightSum);
  vec3 colour = weightSum > 0.0 ? rampColour(value) : noValueColour;
  gl_FragColor = linearToOutputTexel(vec4(colour, 1.0));
}
`;
