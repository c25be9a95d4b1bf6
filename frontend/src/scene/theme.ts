/**
 * The scene's colours from the dashboard theme: the backdrop (the theme's background, darkened
 * towards the night sky after sunset), the foreground, and the ground and context block that
 * blend the two.
 */
import { Color, SRGBColorSpace } from 'three';

import type { SceneTheme } from './scene-types.js';
import { NIGHT_BACKDROP_MIX, NIGHT_SKY } from './sky.js';

export class SceneColours {
  /** The backdrop as drawn: the theme's background under the sky (the fog keeps a copy). */
  readonly backdrop = new Color();
  readonly foreground = new Color();
  /** The theme's background, before the night sky darkens it into `backdrop`. */
  private readonly themeBackdrop = new Color();
  private night = 0;

  setTheme(theme: SceneTheme): void {
    this.themeBackdrop.setStyle(theme.background);
    this.foreground.setStyle(theme.foreground);
    this.setNight(this.night);
  }

  /** How far it is night (0: day, 1: night), which darkens the backdrop. */
  setNight(night: number): void {
    this.night = night;
    const sky = new Color().setRGB(...NIGHT_SKY, SRGBColorSpace);
    this.backdrop.copy(this.themeBackdrop).lerp(sky, night * NIGHT_BACKDROP_MIX);
  }

  /** The ground and the context block: the backdrop with a little of the foreground. */
  paint(ground: { color: Color } | undefined, context: { color: Color } | undefined): void {
    ground?.color.copy(this.backdrop).lerp(this.foreground, 0.05);
    context?.color.copy(this.backdrop).lerp(this.foreground, 0.1).lerp(new Color(0xffffff), 0.35);
  }
}
