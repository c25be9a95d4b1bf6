/**
 * The pictures of the room chips and of the dots at their leaders' room ends: canvas textures
 * drawn at the device's pixel ratio, in the theme's colours.
 */
import { CanvasTexture, type Color, LinearFilter, SRGBColorSpace } from 'three';

import type { RoomDisplay } from './scene-types.js';

/** The theme's colours the chips are drawn in. */
export interface LabelColours {
  readonly backdrop: Color;
  readonly foreground: Color;
}

const FONT_FAMILY = 'Roboto, "Noto Sans", "Segoe UI", system-ui, sans-serif';

/** Chip type sizes and spacing in CSS pixels. */
const NAME_PX = 11;
const VALUE_PX = 12;
const PAD_X = 5;
const PAD_TOP = 3;
const LINE_GAP = 1;
const PAD_BOTTOM = 3;
const SWATCH_PX = 7;
/** The chip's backdrop opacity: the model shows through, the text stays readable on any colour. */
const BACKDROP_ALPHA = 0.74;

/** A chip's picture: the name above, the colour swatch and the value below. */
export function chipPicture(
  display: RoomDisplay,
  colours: LabelColours,
): { texture: CanvasTexture; width: number; height: number } | undefined {
  const ratio = pixelRatio();
  const canvas = document.createElement('canvas');
  const context = canvas.getContext('2d');
  if (context === null) return undefined;
  const nameFont = `500 ${NAME_PX}px ${FONT_FAMILY}`;
  const valueFont = `600 ${VALUE_PX}px ${FONT_FAMILY}`;
  context.font = nameFont;
  const nameWidth = context.measureText(display.name).width;
  context.font = valueFont;
  const valueWidth = context.measureText(display.value).width;
  const swatch = display.colour === null ? 0 : SWATCH_PX + 4;
  const width = Math.ceil(Math.max(nameWidth, valueWidth + swatch) + PAD_X * 2);
  const valueTop = PAD_TOP + NAME_PX + 1 + LINE_GAP;
  const height = Math.ceil(valueTop + VALUE_PX + 1 + PAD_BOTTOM);
  canvas.width = Math.ceil(width * ratio);
  canvas.height = Math.ceil(height * ratio);
  context.scale(ratio, ratio);
  const foreground = `#${colours.foreground.getHexString(SRGBColorSpace)}`;
  const backdrop = `#${colours.backdrop.getHexString(SRGBColorSpace)}`;
  context.fillStyle = `${backdrop}${alphaHex(BACKDROP_ALPHA)}`;
  context.strokeStyle = `${foreground}3a`;
  context.lineWidth = 1;
  context.beginPath();
  context.roundRect(0.5, 0.5, width - 1, height - 1, 5);
  context.fill();
  context.stroke();
  // A halo of the backdrop's colour round the letters keeps them readable where the chip's
  // translucent backdrop lets a strong colour through.
  context.textBaseline = 'top';
  context.lineJoin = 'round';
  context.lineWidth = 2.5;
  context.strokeStyle = `${backdrop}b0`;
  context.fillStyle = foreground;
  const text = (line: string, font: string, x: number, y: number): void => {
    context.font = font;
    context.strokeText(line, x, y);
    context.fillText(line, x, y);
  };
  text(display.name, nameFont, PAD_X, PAD_TOP);
  text(display.value, valueFont, PAD_X + swatch, valueTop);
  if (display.colour !== null) {
    const [r, g, b] = display.colour.map((c) => Math.round(c * 255));
    context.fillStyle = `rgb(${r ?? 0}, ${g ?? 0}, ${b ?? 0})`;
    context.beginPath();
    context.arc(PAD_X + SWATCH_PX / 2, valueTop + VALUE_PX / 2, SWATCH_PX / 2, 0, Math.PI * 2);
    context.fill();
    context.lineWidth = 1;
    context.strokeStyle = `${foreground}66`;
    context.stroke();
  }
  const texture = new CanvasTexture(canvas);
  texture.colorSpace = SRGBColorSpace;
  texture.minFilter = LinearFilter;
  texture.generateMipmaps = false;
  return { texture, width, height };
}

/** The pixel ratio the chips are drawn at (the device's, within 1..3). */
function pixelRatio(): number {
  return Math.max(1, Math.min(3, window.devicePixelRatio));
}

/** Two hex digits of an opacity in 0..1. */
function alphaHex(alpha: number): string {
  return Math.round(alpha * 255)
    .toString(16)
    .padStart(2, '0');
}

/** A round dot, white on transparent (tinted by its material), for the leaders' room ends. */
export function dotTexture(): CanvasTexture | undefined {
  const canvas = document.createElement('canvas');
  canvas.width = 32;
  canvas.height = 32;
  const context = canvas.getContext('2d');
  if (context === null) return undefined;
  context.fillStyle = '#fff';
  context.beginPath();
  context.arc(16, 16, 14, 0, Math.PI * 2);
  context.fill();
  const texture = new CanvasTexture(canvas);
  texture.colorSpace = SRGBColorSpace;
  return texture;
}
