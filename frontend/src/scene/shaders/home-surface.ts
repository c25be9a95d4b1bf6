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
 * Surfaces mode (define SURFACE_IDW):
 *   sampler3D valueVolume         RG16F, the baked IDW value (value-volume.ts): r = (value -
 *                                 valueReference) · covered, g = covered; texel (i, j, k) = voxel
 *                                 [k][j][i] of the bundle's distance grid
 *   float valueReference          the value the r channel is relative to
 *   vec3  atlasOrigin, atlasExtent  grid minimum corner and size (m), for texture coordinates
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
 * openings free), SURFACE_IDW (walls, floors, ceilings take the interpolated value's colour).
 */
import { COVERED_MIN } from '../../value-volume.js';

export const MAX_ROOMS = 64;
export const MAX_LEVELS = 8;
export const MAX_OPENINGS = 48;

/** How far (in voxels) along its normal a surface point is sampled; tapping uses the same. */
export const SURFACE_OFFSET_VOXELS = 0.75;
const COVERED = COVERED_MIN.toFixed(6);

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
uniform sampler3D valueVolume;
uniform float valueReference;
uniform vec3 atlasOrigin;
uniform vec3 atlasExtent;
uniform float surfaceOffset;
uniform sampler2D scaleRamp;
uniform vec4 scaleParams;
uniform vec2 scaleFlags;
uniform vec3 noValueColour;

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
  vec2 baked = texture(valueVolume, (samplePoint - atlasOrigin) / atlasExtent).rg;
  float t = rampPosition(valueReference + baked.r / max(baked.g, ${COVERED}));
  vec3 rampColour = texture(scaleRamp, vec2((t * 255.0 + 0.5) / 256.0, 0.5)).rgb;
  vec3 surfaceColour = baked.g > ${COVERED} ? rampColour : noValueColour;
  diffuseColor.rgb = surfaceColour;
  if (int(vRoomIndex + 0.5) == highlightRoom) diffuseColor.rgb = mix(diffuseColor.rgb, vec3(1.0), 0.35);
}
#endif
`;
