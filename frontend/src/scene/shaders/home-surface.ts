/**
 * GLSL injected into three.js's Lambert and depth shaders for the home's surfaces.
 *
 * Uniforms (shared by every material of a scene, see `SurfaceUniforms`):
 *   vec4  roomColours[MAX_ROOMS]  per room slot: rgb = colour (linear), a = how much it replaces
 *                                 the material colour (0 = model colour, 1 = room colour)
 *   int   highlightRoom           room slot drawn lighter (hover), -1 for none
 *   int   levelCount              number of levels in use
 *   float levelCut[MAX_LEVELS]    world Y above which a level's walls are cut away
 *   float levelTop[MAX_LEVELS]    world Y where the cut of that level ends (the next level's floor)
 *   int   openingCount            openings whose span crosses the cut
 *   vec4  openingAxes[MAX_OPENINGS]  xy = centre (world X, Z), zw = unit tangent along the wall
 *   vec4  openingSize[MAX_OPENINGS]  x = half width, y = half depth across the wall, z = cut Y
 *
 * Surfaces mode (define SURFACE_IDW, with SOURCE_TEXTURES = number of distance textures, 1..5):
 *   sampler3D distanceAtlas0..4   RGBA16F: geodesic distances (m) of four sources each; texel
 *                                 (i, j, k) = voxel [k][j][i] of the bundle's distance grid
 *   vec3  atlasOrigin, atlasExtent  grid minimum corner and size (m), for texture coordinates
 *   vec4  sourceValues[5]         each source's current value (same packing as the textures)
 *   vec4  sourceMask[5]           1 where the source has a current value, else 0
 *   float idwPower                IDW exponent
 *   float surfaceOffset           how far into its room a surface point is sampled (m), so the
 *                                 trilinear footprint stays on the room's side of a wall
 *   sampler2D scaleRamp           the colour ramp (256 × 1, sRGB), low end at u = 0
 *   vec4  scaleParams             min, comfort, max, steps (in the value's unit)
 *   vec2  scaleFlags              x = 1 for diverging scales, y = 1 for discrete ones
 *   vec3  noValueColour           linear colour where no source has a value
 *
 * Attributes: float roomIndex (room slot of the vertex, -1 for surfaces of no room).
 *
 * Defines: ROOM_COLOURS (walls, floors, ceilings take the room colour), WALL_CUT (fragments in a
 * level's cut band are discarded), OPENING_HOLES (wall tops lowered to the cut leave the
 * openings free), SURFACE_IDW (walls, floors, ceilings take the interpolated value's colour),
 * IDW_SQUARE (the IDW power is 2: weights are 1 / d², without `pow`).
 */
export const MAX_ROOMS = 64;
export const MAX_LEVELS = 8;
export const MAX_OPENINGS = 48;

export const MAX_SOURCE_TEXTURES = 5;

export const VERTEX_HEAD = /* glsl */ `
attribute float roomIndex;
varying float vRoomIndex;
varying vec3 vCutWorld;
#ifdef SURFACE_IDW
varying vec3 vCutNormal;
#endif
`;

export const VERTEX_BODY = /* glsl */ `
vRoomIndex = roomIndex;
vCutWorld = (modelMatrix * vec4(transformed, 1.0)).xyz;
#ifdef SURFACE_IDW
vCutNormal = mat3(modelMatrix) * objectNormal;
#endif
`;

export const FRAGMENT_HEAD = /* glsl */ `
#define MAX_ROOMS ${MAX_ROOMS}
#define MAX_LEVELS ${MAX_LEVELS}
#define MAX_OPENINGS ${MAX_OPENINGS}
uniform vec4 roomColours[MAX_ROOMS];
uniform int highlightRoom;
uniform int levelCount;
uniform float levelCut[MAX_LEVELS];
uniform float levelTop[MAX_LEVELS];
uniform int openingCount;
uniform vec4 openingAxes[MAX_OPENINGS];
uniform vec4 openingSize[MAX_OPENINGS];
varying float vRoomIndex;
varying vec3 vCutWorld;
#ifdef SURFACE_IDW
precision highp sampler3D;
varying vec3 vCutNormal;
uniform sampler3D distanceAtlas0;
#if SOURCE_TEXTURES > 1
uniform sampler3D distanceAtlas1;
#endif
#if SOURCE_TEXTURES > 2
uniform sampler3D distanceAtlas2;
#endif
#if SOURCE_TEXTURES > 3
uniform sampler3D distanceAtlas3;
#endif
#if SOURCE_TEXTURES > 4
uniform sampler3D distanceAtlas4;
#endif
uniform vec3 atlasOrigin;
uniform vec3 atlasExtent;
uniform vec4 sourceValues[${MAX_SOURCE_TEXTURES}];
uniform vec4 sourceMask[${MAX_SOURCE_TEXTURES}];
uniform float idwPower;
uniform float surfaceOffset;
uniform sampler2D scaleRamp;
uniform vec4 scaleParams;
uniform vec2 scaleFlags;
uniform vec3 noValueColour;

/** Adds four sources' IDW weights and weighted values from one texture fetch. */
void accumulateSources(vec4 distances, int group, inout float weightSum, inout float valueSum) {
  #ifdef IDW_SQUARE
  vec4 inverse = 1.0 / max(distances, vec4(0.01));
  vec4 weights = sourceMask[group] * inverse * inverse;
  #else
  vec4 weights = sourceMask[group] * pow(max(distances, vec4(0.01)), vec4(-idwPower));
  #endif
  weightSum += dot(weights, vec4(1.0));
  valueSum += dot(weights, sourceValues[group]);
}

/** The colour-scale's ramp position of a value (as colour-scale.ts's rampPosition). */
float rampPosition(float value) {
  float t;
  if (scaleFlags.x > 0.5) {
    t = value <= scaleParams.y
      ? 0.5 * (value - scaleParams.x) / (scaleParams.y - scaleParams.x)
      : 0.5 + 0.5 * (value - scaleParams.y) / (scaleParams.z - scaleParams.y);
  } else {
    t = (value - scaleParams.x) / (scaleParams.z - scaleParams.x);
  }
  t = clamp(t, 0.0, 1.0);
  if (scaleFlags.y > 0.5) t = (min(scaleParams.w - 1.0, floor(t * scaleParams.w)) + 0.5) / scaleParams.w;
  return t;
}
#endif
`;

/** Discards what the cut removes; runs first in `main()`. */
export const FRAGMENT_CUT = /* glsl */ `
#ifdef WALL_CUT
for (int i = 0; i < MAX_LEVELS; i++) {
  if (i >= levelCount) break;
  if (vCutWorld.y > levelCut[i] && vCutWorld.y < levelTop[i]) discard;
}
#endif
#ifdef OPENING_HOLES
for (int i = 0; i < MAX_OPENINGS; i++) {
  if (i >= openingCount) break;
  vec2 offset = vCutWorld.xz - openingAxes[i].xy;
  vec2 tangent = openingAxes[i].zw;
  float along = dot(offset, tangent);
  float across = dot(offset, vec2(-tangent.y, tangent.x));
  vec4 size = openingSize[i];
  if (abs(along) < size.x && abs(across) < size.y && abs(vCutWorld.y - size.z) < 0.05) discard;
}
#endif
`;

/** Replaces the material colour by the room colour; goes before three's `color_fragment`. */
export const FRAGMENT_COLOUR = /* glsl */ `
#ifdef ROOM_COLOURS
if (vRoomIndex > -0.5) {
  int roomSlot = int(vRoomIndex + 0.5);
  vec4 roomColour = roomColours[roomSlot];
  diffuseColor.rgb = mix(diffuseColor.rgb, roomColour.rgb, roomColour.a);
  if (roomSlot == highlightRoom) diffuseColor.rgb = mix(diffuseColor.rgb, vec3(1.0), 0.35);
}
#endif
#ifdef SURFACE_IDW
if (vRoomIndex > -0.5) {
  vec3 samplePoint = vCutWorld + normalize(vCutNormal) * surfaceOffset;
  vec3 uvw = (samplePoint - atlasOrigin) / atlasExtent;
  float weightSum = 0.0;
  float valueSum = 0.0;
  accumulateSources(texture(distanceAtlas0, uvw), 0, weightSum, valueSum);
  #if SOURCE_TEXTURES > 1
  accumulateSources(texture(distanceAtlas1, uvw), 1, weightSum, valueSum);
  #endif
  #if SOURCE_TEXTURES > 2
  accumulateSources(texture(distanceAtlas2, uvw), 2, weightSum, valueSum);
  #endif
  #if SOURCE_TEXTURES > 3
  accumulateSources(texture(distanceAtlas3, uvw), 3, weightSum, valueSum);
  #endif
  #if SOURCE_TEXTURES > 4
  accumulateSources(texture(distanceAtlas4, uvw), 4, weightSum, valueSum);
  #endif
  vec3 surfaceColour = noValueColour;
  if (weightSum > 0.0) {
    float t = rampPosition(valueSum / weightSum);
    surfaceColour = texture(scaleRamp, vec2((t * 255.0 + 0.5) / 256.0, 0.5)).rgb;
  }
  diffuseColor.rgb = surfaceColour;
  if (int(vRoomIndex + 0.5) == highlightRoom) diffuseColor.rgb = mix(diffuseColor.rgb, vec3(1.0), 0.35);
}
#endif
`;
