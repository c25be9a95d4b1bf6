/** Names and fixed values shared by the card's modules. */

export const CARD_TYPE = 'roomcanvas-card';
export const CARD_NAME = 'RoomCanvas';
export const CARD_DESCRIPTION = 'Your home in 3D, coloured by its temperature or humidity.';
export const DOCUMENTATION_URL = 'https://github.com/roomcanvas/roomcanvas#readme';

/** How the home is coloured: one colour per room, a field over the surfaces, or not at all. */
export const MODES = ['rooms', 'surfaces', 'plain'] as const;
export type Mode = (typeof MODES)[number];

/** The climate quantity the colours show. */
export const QUANTITIES = ['temperature', 'humidity'] as const;
export type Quantity = (typeof QUANTITIES)[number];

export const DEFAULT_MODE: Mode = 'rooms';
export const DEFAULT_QUANTITY: Quantity = 'temperature';
