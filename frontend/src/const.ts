/** Names and fixed values shared by the card's modules. */

export const CARD_TYPE = 'roomcanvas-card';
export const CARD_NAME = 'RoomCanvas';
export const CARD_DESCRIPTION = 'Your home in 3D, coloured by its temperature or humidity.';
export const DOCUMENTATION_URL = 'https://github.com/roomcanvas/roomcanvas#readme';

/** How the home is coloured: one colour per room, a field over the surfaces, through the rooms'
 * air (volume) or on a horizontal slice, or not at all. */
export const MODES = ['rooms', 'surfaces', 'volume', 'slice', 'plain'] as const;
export type Mode = (typeof MODES)[number];

/** The climate quantity the colours show. */
export const QUANTITIES = ['temperature', 'humidity'] as const;
export type Quantity = (typeof QUANTITIES)[number];

export const DEFAULT_MODE: Mode = 'rooms';
export const DEFAULT_QUANTITY: Quantity = 'temperature';

/** Colour scales: blue-white-red around the comfort value, viridis-like, and a colour-blind-safe
 * purple-white-orange. */
export const SCALES = ['diverging', 'sequential', 'colorblind'] as const;
export type ScaleName = (typeof SCALES)[number];

/** What is drawn where the ceilings are: nothing, a faint veil, or the ceilings as modelled. */
export const CEILINGS = ['hidden', 'faded', 'shown'] as const;
export type CeilingMode = (typeof CEILINGS)[number];

export const DEFAULT_SCALE: ScaleName = 'diverging';
export const DEFAULT_CEILING: CeilingMode = 'hidden';
/** Height above each level's floor at which walls are cut open, in metres. */
export const DEFAULT_WALL_HEIGHT_M = 1.4;
export const WALL_HEIGHT_RANGE_M = [0.3, 6] as const;
export const DEFAULT_STEPS = 9;
export const STEPS_RANGE = [2, 20] as const;
