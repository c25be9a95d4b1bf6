/**
 * GLSL of the threshold view in surfaces mode, injected after the surfaces colour
 * (`home-surface.ts`): per fragment, the share of the range's time steps at which the value
 * interpolated there was above (or below) the threshold, from a neutral colour (never) to a
 * strong one (always). The distances are fetched once per fragment; then a loop runs over the
 * time steps, whose source values are rows of a small float texture.
 *
 * Uniforms:
 *   sampler2D thresholdSteps   RGBA32F, width 1 + 2 × SOURCE_TEXTURES, one row per time step:
 *                              texel 0 = (step length in seconds, 0, 0, 0); texel 1 + 2g = the
 *                              mask of source group g (1: has a value), texel 2 + 2g = its values
 *   vec4  thresholdParams      x = threshold, y = 1 for "below", z = number of steps, w = 1 on
 *   vec3  thresholdNone, thresholdFull  linear colours at a share of 0 and of 1
 */
export const MAX_THRESHOLD_STEPS = 128;

export const THRESHOLD_HEAD = /* glsl */ `
#ifdef SURFACE_IDW
#define MAX_THRESHOLD_STEPS ${MAX_THRESHOLD_STEPS}
uniform highp sampler2D thresholdSteps;
uniform vec4 thresholdParams;
uniform vec3 thresholdNone;
uniform vec3 thresholdFull;
#endif
`;

const GROUPS = [1, 2, 3, 4];

/** The IDW weights of one group's distances, without the mask. */
const weightsOf = (name: string, atlas: string): string => /* glsl */ `
  vec4 ${name} = max(texture(${atlas}, thresholdUvw), vec4(0.01));
  #ifdef IDW_SQUARE
  ${name} = 1.0 / (${name} * ${name});
  #else
  ${name} = pow(${name}, vec4(-idwPower));
  #endif`;

export const THRESHOLD_COLOUR = /* glsl */ `
#ifdef SURFACE_IDW
if (thresholdParams.w > 0.5 && vRoomIndex > -0.5) {
  vec3 thresholdPoint = vCutWorld + normalize(vCutNormal) * surfaceOffset;
  vec3 thresholdUvw = (thresholdPoint - atlasOrigin) / atlasExtent;
  ${weightsOf('tw0', 'distanceAtlas0')}
  ${GROUPS.map(
    (g) => `#if SOURCE_TEXTURES > ${g}
  ${weightsOf(`tw${g}`, `distanceAtlas${g}`)}
  #endif`,
  ).join('\n  ')}
  float timeOver = 0.0;
  float timeKnown = 0.0;
  int stepCount = int(thresholdParams.z + 0.5);
  for (int s = 0; s < MAX_THRESHOLD_STEPS; s++) {
    if (s >= stepCount) break;
    vec4 w = tw0 * texelFetch(thresholdSteps, ivec2(1, s), 0);
    float weightSum = dot(w, vec4(1.0));
    float valueSum = dot(w, texelFetch(thresholdSteps, ivec2(2, s), 0));
    ${GROUPS.map(
      (g) => `#if SOURCE_TEXTURES > ${g}
    w = tw${g} * texelFetch(thresholdSteps, ivec2(${1 + 2 * g}, s), 0);
    weightSum += dot(w, vec4(1.0));
    valueSum += dot(w, texelFetch(thresholdSteps, ivec2(${2 + 2 * g}, s), 0));
    #endif`,
    ).join('\n    ')}
    if (weightSum > 0.0) {
      float stepLength = texelFetch(thresholdSteps, ivec2(0, s), 0).x;
      float value = valueSum / weightSum;
      bool over = thresholdParams.y > 0.5 ? value < thresholdParams.x : value > thresholdParams.x;
      timeKnown += stepLength;
      if (over) timeOver += stepLength;
    }
  }
  diffuseColor.rgb = timeKnown > 0.0
    ? mix(thresholdNone, thresholdFull, timeOver / timeKnown)
    : noValueColour;
  if (int(vRoomIndex + 0.5) == highlightRoom) diffuseColor.rgb = mix(diffuseColor.rgb, vec3(1.0), 0.35);
}
#endif
`;
