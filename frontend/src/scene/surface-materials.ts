/**
 * The model's materials: three.js Lambert, basic and depth materials whose shaders get the
 * home's own code injected (room colours, the level cut, the interpolated surfaces, the volume
 * view blended over them). The shader code lives in `shaders/`; this module wires it in.
 */
import {
  Color,
  DoubleSide,
  FrontSide,
  type Material,
  MeshBasicMaterial,
  MeshDepthMaterial,
  MeshLambertMaterial,
  type MeshStandardMaterial,
  RGBADepthPacking,
  SRGBColorSpace,
  Vector4,
  type WebGLProgramParametersWithUniforms,
} from 'three';

import type { Rgb } from '../colour-scale.js';
import type { CeilingMode } from '../const.js';
import { CUT_KINDS, type LevelCutUniforms } from './level-cuts.js';
import {
  FRAGMENT_COLOUR,
  FRAGMENT_CUT,
  FRAGMENT_HEAD,
  MAX_ROOMS,
  VERTEX_BODY,
  VERTEX_HEAD,
} from './shaders/home-surface.js';
import { useRotatedShadowTaps } from './shaders/shadow.js';
import { paintCutFaces } from './theme.js';
import { COMPOSITE_BODY, COMPOSITE_HEAD } from './shaders/volume.js';
import type { VolumeCompositeUniforms } from './volume-pass.js';

/** Kinds whose surfaces take their room's colour in `rooms` mode. */
export const COLOURED_KINDS: ReadonlySet<string> = new Set(['wall', 'floor', 'ceiling']);
/** Surface colours of the model (sRGB), chosen for a calm, light home; others keep glTF's. */
const KIND_COLOURS: Readonly<Record<string, number>> = {
  wall: 0xf2f1ee,
  ceiling: 0xf4f4f2,
  frame: 0xfafafa,
  door: 0xe9e6e0,
  facade: 0xf5f4f1,
  railing: 0xc3c6cb,
};

/**
 * The baked occlusion in the vertex colours (three's `color_fragment`); on the floors bent
 * towards white: o' = 1 - (1 - o)³. The floors' large triangles stretch the occlusion of one
 * corner across the room, which shows as faint diagonal seams; bending keeps the dark contact
 * at the walls' feet and flattens the faint middle values the seams are made of.
 */
const VERTEX_OCCLUSION = /* glsl */ `
#if defined( FLOOR_OCCLUSION ) && defined( USE_COLOR )
vec3 occlusionLeft = 1.0 - vColor.rgb;
diffuseColor.rgb *= 1.0 - occlusionLeft * occlusionLeft * occlusionLeft;
#else
#include <color_fragment>
#endif
`;

/** Uniforms every injected shader reads: room colours, the hovered room, the level cut. */
type SharedUniforms = LevelCutUniforms & {
  roomColours: { value: Vector4[] };
  highlightRoom: { value: number };
};

/** Uniforms as three.js shaders take them. */
type Uniforms = Record<string, { value: unknown }>;

/** What decides a surface material's shader: the ceiling mode and the field view. */
export interface MaterialOptions {
  ceiling: CeilingMode;
  field?: 'surfaces' | 'volume' | 'slice';
  /** Whether distance atlases are loaded (the field can be drawn at all). */
  hasField: boolean;
}

function injectSurfaceShader(
  shader: WebGLProgramParametersWithUniforms,
  uniforms: SharedUniforms,
  colourPass: boolean,
): void {
  Object.assign(shader.uniforms, uniforms);
  shader.vertexShader = shader.vertexShader
    .replace('#include <common>', `#include <common>\n${VERTEX_HEAD}`)
    .replace('#include <project_vertex>', `#include <project_vertex>\n${VERTEX_BODY}`);
  shader.fragmentShader = shader.fragmentShader
    .replace('#include <common>', `#include <common>\n${FRAGMENT_HEAD}`)
    .replace(
      '#include <clipping_planes_fragment>',
      `#include <clipping_planes_fragment>\n${FRAGMENT_CUT}`,
    );
  if (colourPass) {
    shader.fragmentShader = useRotatedShadowTaps(shader.fragmentShader).replace(
      '#include <color_fragment>',
      `${FRAGMENT_COLOUR}\n${VERTEX_OCCLUSION}`,
    );
  }
}

/** Makes the model's materials, keeps them for `dispose`, and owns their room uniforms. */
export class SurfaceMaterials {
  private readonly uniforms: SharedUniforms;
  private readonly materials: Material[] = [];

  constructor(
    cuts: LevelCutUniforms,
    /** The interpolated surfaces' uniforms (value volume, scale), see field-textures.ts. */
    private readonly field: Uniforms,
    /** The volume view's image, as the model's materials blend it over themselves. */
    private readonly composite: VolumeCompositeUniforms,
  ) {
    this.uniforms = {
      ...cuts,
      roomColours: { value: Array.from({ length: MAX_ROOMS }, () => new Vector4(0, 0, 0, 0)) },
      highlightRoom: { value: -1 },
    };
  }

  /** A surface of the home, by its kind, from the glTF's material (its colour and opacity). */
  surface(
    kind: string,
    source: Material | undefined,
    options: MaterialOptions,
  ): MeshLambertMaterial {
    const standard = source as Partial<MeshStandardMaterial> | undefined;
    const material = new MeshLambertMaterial({
      vertexColors: kind !== 'wall_top',
      side: FrontSide,
    });
    material.name = kind;
    material.color.set(standard?.color ?? 0xffffff);
    const preset = KIND_COLOURS[kind];
    if (preset !== undefined) material.color.setHex(preset, SRGBColorSpace);
    // The cut faces: their occlusion was baked where they met the slab above, before they were
    // lowered to the cut, so they go without it; the theme paints them (theme.ts).
    if (kind === 'wall_top') paintCutFaces(material, new Color(0xffffff));
    const defines: Record<string, string> = {};

    if (COLOURED_KINDS.has(kind)) defines.ROOM_COLOURS = '';
    if (CUT_KINDS.has(kind)) defines.WALL_CUT = '';
    if (kind === 'wall_top') defines.OPENING_HOLES = '';
    if (
      COLOURED_KINDS.has(kind) &&
      options.hasField &&
      (options.field ?? 'surfaces') === 'surfaces'
    ) {
      defines.SURFACE_IDW = '';
    }
    // The air lies inside the rooms' walls, floors and ceilings: only they can show it.
    const bounds = COLOURED_KINDS.has(kind) && !(kind === 'ceiling' && options.ceiling === 'faded');
    if (bounds && options.hasField && options.field === 'volume') defines.VOLUME_COMPOSITE = '';
    material.defines = defines;
    if (kind === 'window') {
      material.transparent = true;
      material.opacity = Math.min(0.35, standard?.opacity ?? 0.25);
      material.depthWrite = false;
    }
    if (kind === 'ceiling' && options.ceiling === 'faded') {
      material.transparent = true;
      material.opacity = 0.14;
      material.depthWrite = false;
      material.side = DoubleSide;
    }
    material.onBeforeCompile = (shader) => {
      injectSurfaceShader(shader, this.uniforms, true);
      if (defines.SURFACE_IDW !== undefined) Object.assign(shader.uniforms, this.field);
      if (defines.VOLUME_COMPOSITE !== undefined) {
        Object.assign(shader.uniforms, this.composite);
        shader.fragmentShader = shader.fragmentShader
          .replace('#include <common>', `#include <common>\n${COMPOSITE_HEAD}`)
          .replace(
            '#include <dithering_fragment>',
            `#include <dithering_fragment>\n${COMPOSITE_BODY}`,
          );
      }
    };
    return this.keep(material);
  }

  /** The ground: unlit, its baked occlusion in the vertex colours. */
  ground(): MeshBasicMaterial {
    const material = new MeshBasicMaterial({ vertexColors: true });
    material.name = 'ground';
    return this.keep(material);
  }

  /** The shadow map's material for a kind: cut like the surface itself. */
  depth(kind: string): MeshDepthMaterial {
    const material = new MeshDepthMaterial({ depthPacking: RGBADepthPacking });
    material.defines = CUT_KINDS.has(kind) ? { WALL_CUT: '' } : {};
    material.onBeforeCompile = (shader) => {
      injectSurfaceShader(shader, this.uniforms, false);
    };
    return this.keep(material);
  }

  /** A plain lit material (the sensor markers). */
  plain(): MeshLambertMaterial {
    return this.keep(new MeshLambertMaterial());
  }

  /** A room slot's colour (null: the model's own). Returns whether it changed. */
  setRoomColour(slot: number, rgb: Rgb | null): boolean {
    const target = this.uniforms.roomColours.value[slot];
    if (target === undefined) return false;
    const next = new Vector4(0, 0, 0, 0);
    if (rgb !== null) {
      const colour = new Color().setRGB(...rgb, SRGBColorSpace);
      next.set(colour.r, colour.g, colour.b, 1);
    }
    if (next.equals(target)) return false;
    target.copy(next);
    return true;
  }

  /** Lights up a room slot (-1: none). Returns whether it changed. */
  setHighlight(slot: number): boolean {
    if (slot === this.uniforms.highlightRoom.value) return false;
    this.uniforms.highlightRoom.value = slot;
    return true;
  }

  dispose(): void {
    for (const material of this.materials) material.dispose();
    this.materials.length = 0;
  }

  private keep<M extends Material>(material: M): M {
    this.materials.push(material);
    return material;
  }
}
