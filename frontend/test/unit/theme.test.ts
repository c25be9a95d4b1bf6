import { Color } from 'three';
import { describe, expect, it } from 'vitest';

import { SceneColours } from '../../src/scene/theme.js';

const THEME = { background: 'rgb(255, 255, 255)', foreground: 'rgb(33, 33, 33)' };

describe('SceneColours', () => {
  it('takes the theme’s background as the backdrop by day', () => {
    const colours = new SceneColours();
    colours.setTheme(THEME);
    expect(colours.backdrop.getHexString()).toBe('ffffff');
    expect(colours.foreground.equals(new Color().setStyle(THEME.foreground))).toBe(true);
  });

  it('darkens the backdrop towards the night sky, and keeps the night over a new theme', () => {
    const colours = new SceneColours();
    colours.setTheme(THEME);
    colours.setNight(1);
    const night = colours.backdrop.clone();
    expect(night.b).toBeGreaterThan(night.r);
    expect(night.r).toBeLessThan(1);
    colours.setTheme(THEME);
    expect(colours.backdrop.equals(night)).toBe(true);
    colours.setNight(0);
    expect(colours.backdrop.getHexString()).toBe('ffffff');
  });

  it('paints the ground and the context block between backdrop and foreground', () => {
    const colours = new SceneColours();
    colours.setTheme(THEME);
    const ground = { color: new Color() };
    const context = { color: new Color() };
    colours.paint(ground, context);
    const luminance = (c: Color): number => c.r + c.g + c.b;
    expect(luminance(ground.color)).toBeLessThan(3);
    expect(luminance(context.color)).toBeLessThan(3);
    expect(luminance(ground.color)).toBeGreaterThan(luminance(context.color));
    colours.paint(undefined, undefined);
  });
});
