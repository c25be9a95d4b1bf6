/**
 * How the sky lights the home at a sun elevation: the sun's light (none below the horizon), the
 * hemisphere light's strength and colours, and how far the backdrop darkens towards night. Night
 * stays light enough to read the home and its colours. Pure.
 */

export interface SkyLight {
  /** Directional light intensity (0: the sun is down). */
  sun: number;
  /** Warmth of the sunlight, 0 (white, high sun) .. 1 (low sun, orange). */
  sunWarmth: number;
  /** Hemisphere light intensity. */
  hemisphere: number;
  /** 0 = day (the theme's backdrop), 1 = night (the backdrop darkened towards night blue). */
  night: number;
}

const smoothstep = (a: number, b: number, x: number): number => {
  const t = Math.min(1, Math.max(0, (x - a) / (b - a)));
  return t * t * (3 - 2 * t);
};

/** The light at a sun elevation (degrees above the horizon). */
export function skyLight(elevationDeg: number): SkyLight {
  // Day from a few degrees above the horizon, night below civil twilight (-6°).
  const day = smoothstep(-6, 6, elevationDeg);
  const sunUp = smoothstep(-0.5, 4, elevationDeg);
  return {
    sun: 2.1 * sunUp * (0.55 + 0.45 * smoothstep(4, 30, elevationDeg)),
    sunWarmth: 1 - smoothstep(2, 20, elevationDeg),
    // The home stays readable at night: the sky light keeps most of its strength (and stays
    // white, so the data colours keep their hue).
    hemisphere: 1.35 + 0.2 * day,
    night: 1 - day,
  };
}

/** Sunlight colour at a warmth (sRGB 0..1): white to a low sun's faint gold (faint, so the data
 * colours keep their hue). */
export function sunColour(warmth: number): [number, number, number] {
  return [1, 1 - 0.05 * warmth, 1 - 0.12 * warmth];
}

/** The night sky's tint (sRGB), mixed into the backdrop. */
export const NIGHT_SKY: [number, number, number] = [0.16, 0.2, 0.32];
/** How much of the night tint goes into the backdrop at full night. */
export const NIGHT_BACKDROP_MIX = 0.45;
