/** Names and fixed values shared by the card's modules; the options' defaults and ranges are in
 * `config/options.ts`. */

export const CARD_TYPE = 'roomcanvas-card';
/** The card's name in the card picker: the product's name, the same in every language (its
 * description is the text `card.picker.description`). */
export const CARD_NAME = 'RoomCanvas';
export const DOCUMENTATION_URL = 'https://github.com/roomcanvas/roomcanvas#readme';

/** How the home is coloured: one colour per room, a field over the surfaces, through the rooms'
 * air (volume) or on a horizontal slice, or not at all. */
export const MODES = ['rooms', 'surfaces', 'volume', 'slice', 'plain'] as const;
export type Mode = (typeof MODES)[number];

/** The climate quantity the colours show. */
export const QUANTITIES = ['temperature', 'humidity'] as const;
export type Quantity = (typeof QUANTITIES)[number];

/** Colour scales: blue-white-red around the comfort value, viridis-like, and a colour-blind-safe
 * purple-white-orange. */
export const SCALES = ['diverging', 'sequential', 'colorblind'] as const;
export type ScaleName = (typeof SCALES)[number];

/** What is drawn where the ceilings are: nothing, a faint veil, or the ceilings as modelled. */
export const CEILINGS = ['hidden', 'faded', 'shown'] as const;
export type CeilingMode = (typeof CEILINGS)[number];
