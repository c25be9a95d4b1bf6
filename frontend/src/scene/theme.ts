/**
 * The scene's colours from the dashboard theme: the backdrop (the theme's background, darkened
 * towards the night sky after sunset), the foreground, the ground and context block that blend
 * the two, and the cut faces (white in light themes, a light grey in dark ones).
 */
import { Color, SRGBColorSpace } from 'three';

import type { SceneTheme } from './scene-types.js';
import { NIGHT_BACKDROP_MIX, NIGHT_SKY } from './sky.js';

/**
 * The cut faces (the wall tops at the cut) are drawn light, like the cut of a paper model: lit
 * by a part of their colour and glowing with the rest, so they stay light whatever the sun does
 * (at night too) and never turn into heavy dark bands.
 */
export const CUT_FACE_LIT = 0.55;
export const CUT_FACE_GLOW = 0.5;
/** The cut faces' colour (sRGB) in light and in dark themes. */
const CUT_FACE_LIGHT = 0xffffff;
const CUT_FACE_DARK = 0xc4c7cc;

/** Paints a cut face's material: `colour` split into its lit part and its glow. */
export function paintCutFaces(material: { color: Color; emissive: Color }, colour: Color): void {
  material.color.copy(colour).multiplyScalar(CUT_FACE_LIT);
  material.emissive.copy(colour).multiplyScalar(CUT_FACE_GLOW);
}

/** Whether a colour is dark (relative luminance below one half, as the eye sorts themes). */
export function isDark(colour: Color): boolean {
  // Three's colours are linear: 0.214 is an sRGB value of one half.
  return 0.2126 * colour.r + 0.7152 * colour.g + 0.0722 * colour.b < 0.214;
}

export class SceneColours {
  /** The backdrop as drawn: the theme's background under the sky (the fog keeps a copy). */
  readonly backdrop = new Color();
  readonly foreground = new Color();
  /** The cut faces' colour: white over a light theme, a light grey over a dark one. */
  readonly cutFace = new Color();
  /** The theme's background, before the night sky darkens it into `backdrop`. */
  private readonly themeBackdrop = new Color();
  private night = 0;

  setTheme(theme: SceneTheme): void {
    this.themeBackdrop.setStyle(theme.background);
    this.foreground.setStyle(theme.foreground);
    this.cutFace.setHex(
      isDark(this.themeBackdrop) ? CUT_FACE_DARK : CUT_FACE_LIGHT,
      SRGBColorSpace,
    );
    this.setNight(this.night);
  }

  /** How far it is night (0: day, 1: night), which darkens the backdrop. */
  setNight(night: number): void {
    this.night = night;
    const sky = new Color().setRGB(...NIGHT_SKY, SRGBColorSpace);
    this.backdrop.copy(this.themeBackdrop).lerp(sky, night * NIGHT_BACKDROP_MIX);
  }

  /**
   * The ground: the backdrop itself (only its baked occlusion and the home's shadow show on it,
   * so its edge never does); the context block: the backdrop with a little of the foreground,
   * lightened; the cut faces in their colour.
   */
  paint(
    ground: { color: Color } | undefined,
    context: { color: Color } | undefined,
    cutFaces?: { color: Color; emissive: Color },
  ): void {
    ground?.color.copy(this.backdrop);
    context?.color.copy(this.backdrop).lerp(this.foreground, 0.1).lerp(new Color(0xffffff), 0.35);
    if (cutFaces !== undefined) paintCutFaces(cutFaces, this.cutFace);
  }
}
