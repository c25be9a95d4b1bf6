import { Color } from 'three';
import { describe, expect, it } from 'vitest';

import { CUT_FACE_GLOW, CUT_FACE_LIT, SceneColours, isDark } from '../../src/scene/theme.js';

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

  it('paints the ground as the backdrop and the context block towards the foreground', () => {
    const colours = new SceneColours();
    colours.setTheme(THEME);
    const ground = { color: new Color() };
    const context = { color: new Color() };
    colours.paint(ground, context);
    const luminance = (c: Color): number => c.r + c.g + c.b;
    // The ground's edge never shows against the backdrop.
    expect(ground.color.equals(colours.backdrop)).toBe(true);
    expect(luminance(context.color)).toBeLessThan(luminance(ground.color));
    expect(luminance(context.color)).toBeGreaterThan(2.5);
    colours.paint(undefined, undefined);
  });

  it('paints the cut faces white in a light theme and light grey in a dark one', () => {
    const cut = (background: string): { color: Color; emissive: Color } => {
      const colours = new SceneColours();
      colours.setTheme({ background, foreground: 'rgb(128, 128, 128)' });
      const faces = { color: new Color(), emissive: new Color() };
      colours.paint(undefined, undefined, faces);
      return faces;
    };
    const light = cut('rgb(250, 250, 250)');
    expect(light.color.r).toBeCloseTo(CUT_FACE_LIT);
    expect(light.emissive.r).toBeCloseTo(CUT_FACE_GLOW);
    const dark = cut('rgb(28, 28, 28)');
    // Lit and glowing, the light grey still ends well above the middle: light on dark.
    const shown = (faces: { color: Color; emissive: Color }): number =>
      faces.emissive.g + faces.color.g;
    expect(shown(dark)).toBeLessThan(shown(light));
    expect(shown(dark)).toBeGreaterThan(0.45);
  });

  it('tells dark colours from light ones', () => {
    expect(isDark(new Color().setStyle('rgb(17, 17, 17)'))).toBe(true);
    expect(isDark(new Color().setStyle('rgb(110, 110, 120)'))).toBe(true);
    expect(isDark(new Color().setStyle('rgb(200, 200, 200)'))).toBe(false);
    expect(isDark(new Color().setStyle('rgb(255, 255, 255)'))).toBe(false);
  });
});
