/**
 * GLSL of the volume view (ray marching through the rooms' air), its compositing over the
 * model, and the slice view. The field is the surfaces mode's: `FRAGMENT_HEAD` of
 * `home-surface.ts` with SURFACE_IDW defined supplies the baked value volume (`valueVolume`,
 * `valueReference`), `rampPosition` and the colour ramp, bound to the same uniform objects as the
 * surfaces. The slice reads it directly; for the march it is baked once per change of values,
 * scale or transfer function into the air volume (colour and opacity per voxel), so a sample
 * costs one fetch of an 8-bit texture whatever the number of sensors.
 *
 * March uniforms (besides three's camera uniforms):
 *   sampler2D stopDistance   where the rays stop: the opaque model's distance along the view
 *                            axis (STOP_CODEC), same size as the target the march draws into,
 *                            the nearest over each pixel's footprint of the model's depth
 *                            (DEPTH_REDUCE_FRAGMENT)
 *   vec3  boxMin, boxMax     the rooms' air (bounding box of the room volumes), world axes
 *   sampler3D airVolume      colour and transfer factor per voxel (AIR_BAKE_FRAGMENT)
 *   vec3  atlasOrigin, atlasExtent  the atlas grid's minimum corner and size (m)
 *   int   stepCount          samples per ray (at most MAX_STEPS)
 *   float frameSeed          varies the per-pixel jitter from frame to frame; < 0: no jitter
 *   vec4  volumeTransfer     x = preset (0 extremes, 1 fog, 2 threshold), y = threshold,
 *                            z = extinction per metre at full strength (for fog: already times
 *                            its factor), w = threshold softness
 *
 * The march writes premultiplied colour (sRGB-encoded, as the canvas takes it) and opacity into
 * an 8-bit target (refinement frames are kept as their running mean by constant-alpha blending);
 * the model's fragment shaders blend it over their colour where they lie no nearer than the
 * rays stopped (COMPOSITE_BODY). Every target is 8-bit RGBA: renderable everywhere, and
 * filtered much faster than half floats by software renderers.
 */
import { COVERED_MIN } from '../../value-volume.js';
import { FRAGMENT_HEAD } from './home-surface.js';

export const MAX_STEPS = 96;

/**
 * Distances along the view axis (m) in 8-bit channels, logarithmic between STOP_NEAR and
 * STOP_FAR: r is the coarse byte (filtered bilinearly by the composite: steps of about 4 %), r
 * and g together 16 bits (read exactly by the march).
 */
export const STOP_NEAR = 0.05;
export const STOP_FAR = 1000;
const STOP_CODEC = /* glsl */ `
const float STOP_LOG_NEAR = ${Math.log(STOP_NEAR).toFixed(6)};
const float STOP_LOG_SPAN = ${(Math.log(STOP_FAR) - Math.log(STOP_NEAR)).toFixed(6)};
vec4 encodeStop(float distance) {
  float t = clamp((log(max(distance, ${STOP_NEAR.toFixed(6)})) - STOP_LOG_NEAR) / STOP_LOG_SPAN, 0.0, 1.0);
  float q = floor(t * 65535.0 + 0.5);
  float hi = floor(q / 256.0);
  return vec4(hi / 255.0, (q - hi * 256.0) / 255.0, 0.0, 1.0);
}
float decodeStop(vec2 rg) {
  float q = floor(rg.r * 255.0 + 0.5) * 256.0 + floor(rg.g * 255.0 + 0.5);
  return exp(STOP_LOG_NEAR + q / 65535.0 * STOP_LOG_SPAN);
}
/** The coarse byte alone, as filtered (centred on its step). */
float decodeStopCoarse(float r) {
  return exp(STOP_LOG_NEAR + (r * 255.0 + 0.5) * 256.0 / 65535.0 * STOP_LOG_SPAN);
}
`;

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

/** As transfer-function.ts's transferFactor, from the `volumeTransfer` and `scaleParams` uniforms. */
const TRANSFER_FACTOR = /* glsl */ `
uniform vec4 volumeTransfer;
float transferFactor(float value) {
  if (volumeTransfer.x > 1.5) {
    return smoothstep(volumeTransfer.y - volumeTransfer.w * 0.5, volumeTransfer.y + volumeTransfer.w * 0.5, value);
  }
  if (volumeTransfer.x > 0.5) return 1.0;
  float side = value >= scaleParams.y ? scaleParams.z - scaleParams.y : scaleParams.y - scaleParams.x;
  return sqrt(min(1.0, abs(value - scaleParams.y) / max(side, 1e-6)));
}
`;

/** Draws a layer of a 3D target with one triangle pair covering it. */
export const AIR_BAKE_VERTEX = /* glsl */ `
${SHARED_VARYINGS}
void main() {
  vRoomIndex = -1.0;
  vCutWorld = vec3(0.0);
  vCutNormal = vec3(0.0, 1.0, 0.0);
  gl_Position = vec4(position.xy, 0.0, 1.0);
}
`;

/**
 * The air volume: per voxel of the atlas grid, the colour of its value and the transfer
 * function's factor, so that a march sample costs one fetch of an 8-bit texture. Texel (i, k)
 * of layer j is voxel (i, j, k) (the layers run along Y, the grid's shortest axis, so a bake is
 * few draws); sampled at uvw.xzy. rgb = the ramp colour (sRGB-encoded: the march composites
 * in the canvas's encoding) times a, a = the factor inside a room's air where some source
 * reaches, 0 elsewhere. Premultiplied, so trilinear filtering weighs each corner's colour by its
 * opacity and leaves out the corners outside the air.
 *
 * Uniforms: the field's (valueVolume, valueReference, scaleRamp, scaleParams, scaleFlags),
 * volumeTransfer, roomMask (R8, 1 in a room's air) and airLayer (j).
 */
export const AIR_BAKE_FRAGMENT = /* glsl */ `
${FRAGMENT_HEAD}
${FIELD_VALUE}
${TRANSFER_FACTOR}
uniform sampler3D roomMask;
uniform int airLayer;
void main() {
  ivec3 voxel = ivec3(int(gl_FragCoord.x), airLayer, int(gl_FragCoord.y));
  vec2 baked = texelFetch(valueVolume, voxel, 0).rg;
  float inside = texelFetch(roomMask, voxel, 0).r;
  if (inside < 0.5 || baked.g < 0.5) {
    gl_FragColor = vec4(0.0);
    return;
  }
  float value = valueReference + baked.r / baked.g;
  float factor = transferFactor(value);
  vec3 colour = sRGBTransferOETF(vec4(rampColour(value), 1.0)).rgb;
  gl_FragColor = vec4(colour * factor, factor);
}
`;

export const MARCH_FRAGMENT = /* glsl */ `
${STOP_CODEC}
#define MAX_STEPS ${MAX_STEPS}
precision highp sampler3D;
uniform sampler2D stopDistance;
uniform sampler3D airVolume;
uniform vec3 atlasOrigin;
uniform vec3 atlasExtent;
uniform vec3 boxMin;
uniform vec3 boxMax;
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
  vec3 forward = -vec3(viewMatrix[0][2], viewMatrix[1][2], viewMatrix[2][2]);
  float stop = decodeStop(texelFetch(stopDistance, ivec2(gl_FragCoord.xy), 0).rg);
  tFar = min(tFar, stop / max(dot(dir, forward), 1e-4));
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
    vec4 air = texture(airVolume, ((p - atlasOrigin) / atlasExtent).xzy);
    if (air.a <= 0.002) continue;
    float a = 1.0 - exp(-volumeTransfer.z * air.a * dt);
    colour += (1.0 - alpha) * a * (air.rgb / air.a);
    alpha += (1.0 - alpha) * a;
  }
  gl_FragColor = vec4(colour, alpha);
}
`;

/**
 * The depth reduction is drawn with the march's box (back faces), so it touches only the pixels
 * where the air can be; it addresses its target by pixel.
 */
export const REDUCE_VERTEX = /* glsl */ `
void main() {
  gl_Position = projectionMatrix * viewMatrix * modelMatrix * vec4(position, 1.0);
}
`;

/**
 * Where the rays of a reduced-resolution image stop: the nearest of the model's depths over the
 * pixel's footprint (`footprint` × `footprint` pixels of `fullDepth`, packed RGBA, `fullSize`
 * pixels; footprint 1 for a depth drawn at the image's own size), widened by `margin` pixels on
 * every side (at most 4 × 4 pixels in all), as the distance along the view axis (STOP_CODEC;
 * STOP_FAR where nothing is drawn). So no ray passes an edge that the picture draws: the fast
 * image, whose depth is drawn at its own size, takes the nearest of each pixel's neighbours,
 * so a pixel that a wall's edge only crosses stops at the wall too.
 */
export const DEPTH_REDUCE_FRAGMENT = /* glsl */ `
#include <packing>
${STOP_CODEC}
uniform sampler2D fullDepth;
uniform vec2 fullSize;
uniform int footprint;
uniform int margin;
uniform float cameraNear;
uniform float cameraFar;
void main() {
  vec2 corner = floor(gl_FragCoord.xy) * float(footprint) - float(margin);
  int span = footprint + 2 * margin;
  float nearest = 1.0;
  for (int y = 0; y < 4; y++) {
    if (y >= span) break;
    for (int x = 0; x < 4; x++) {
      if (x >= span) break;
      vec2 p = clamp(corner + vec2(float(x), float(y)) + 0.5, vec2(0.5), fullSize - 0.5);
      nearest = min(nearest, unpackRGBAToDepth(texture(fullDepth, p / fullSize)));
    }
  }
  float distance = nearest >= 0.99999 ? ${STOP_FAR.toFixed(1)} : -perspectiveDepthToViewZ(nearest, cameraNear, cameraFar);
  gl_FragColor = encodeStop(distance);
}
`;

/**
 * The volume image blended over the model by the model's own fragment shaders (define
 * VOLUME_COMPOSITE; appended to three's Lambert shader, whose `vViewPosition` gives the
 * fragment's distance along the view axis), so no full-screen pass is drawn. Premultiplied alpha
 * over the fragment's output colour.
 *
 * Uniforms (shared by every material, see `VolumeCompositeUniforms` of volume-pass.ts):
 *   sampler2D volumeImage   the march's image (premultiplied sRGB colour, opacity)
 *   sampler2D volumeStop    where its rays stopped (DEPTH_REDUCE_FRAGMENT), same size
 *   vec2  volumeFrame       the drawing buffer's size in pixels
 *   float volumeShown       1 to blend the image, 0 while there is none
 *
 * Both are filtered bilinearly (the stop distance by its coarse byte): two fetches per
 * fragment. Where the rays stopped beyond the fragment by more than a tolerance that grows with
 * the distance (a wall top or a wall's edge in front of the air the image shows there), the fog
 * fades out, gone at twice the tolerance: never fog from behind a surface drawn over it. The
 * tolerance is wider than the coarse byte's steps, so floors seen at a slant show no bands. The
 * background has no model fragment, so no fog spills past the home's outline.
 */
export const COMPOSITE_HEAD = /* glsl */ `
#ifdef VOLUME_COMPOSITE
uniform sampler2D volumeImage;
uniform sampler2D volumeStop;
uniform vec2 volumeFrame;
uniform float volumeShown;
${STOP_CODEC}
#endif
`;

export const COMPOSITE_BODY = /* glsl */ `
#ifdef VOLUME_COMPOSITE
if (volumeShown > 0.0) {
  vec2 frameUv = gl_FragCoord.xy / volumeFrame;
  vec4 fog = texture(volumeImage, frameUv);
  float z = vViewPosition.z;
  float beyond = decodeStopCoarse(texture(volumeStop, frameUv).r) - z;
  // Full fog up to the tolerance (above the coarse byte's steps of about 4 %), none at twice it.
  fog *= clamp(2.0 - beyond / (0.04 * z + 0.05), 0.0, 1.0);
  gl_FragColor.rgb = fog.rgb + gl_FragColor.rgb * (1.0 - fog.a);
}
#endif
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
