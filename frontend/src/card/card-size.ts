/**
 * The card's size as it asks Home Assistant for it: masonry size units (`getCardSize`) and rows
 * of a sections grid (`getGridOptions`). While the time bar is open in history mode, the card
 * asks for the bar's height on top of its live size, so the 3D view keeps its height: the card
 * grows instead of the view shrinking.
 */
import type { GridOptions } from '../types.js';

/** Masonry height in live mode, in Home Assistant's units of about 50 px. */
export const CARD_SIZE = 6;
/** The height of one masonry size unit (px). */
export const MASONRY_UNIT_PX = 50;
/** The card's size in a sections grid in live mode (12 columns make the section's width). */
export const GRID_OPTIONS: GridOptions = { columns: 12, rows: 6, min_columns: 6, min_rows: 4 };

/** A sections grid's row height and row gap (px): Home Assistant's defaults. */
export interface GridRows {
  rowHeight: number;
  rowGap: number;
}

export const DEFAULT_GRID_ROWS: GridRows = { rowHeight: 56, rowGap: 8 };

/** The rows that add at least `px` of height to a card in a sections grid (0 for none). */
export function rowsFor(px: number, grid: GridRows = DEFAULT_GRID_ROWS): number {
  if (!(px > 0)) return 0;
  // A card spanning n rows is n row heights and n - 1 gaps tall: each row more adds both.
  return Math.ceil(px / (grid.rowHeight + grid.rowGap));
}

/** The masonry size: the live size and the extra height (px) in units of 50 px. */
export function cardSize(extraPx: number): number {
  return CARD_SIZE + (extraPx > 0 ? Math.ceil(extraPx / MASONRY_UNIT_PX) : 0);
}

/**
 * The grid options for an extra height of `extraPx` on top of the live size. `configuredRows`
 * is the height the dashboard's config gives the card (`grid_options.rows`, set in the layout
 * editor), which takes precedence over the card's `rows`: so the card also raises `min_rows`,
 * which Home Assistant clamps the configured rows to.
 */
export function gridOptions(
  extraPx: number,
  configuredRows: number | undefined,
  grid: GridRows = DEFAULT_GRID_ROWS,
): GridOptions {
  const extra = rowsFor(extraPx, grid);
  if (extra === 0) return { ...GRID_OPTIONS };
  const live = Math.max(GRID_OPTIONS.min_rows, configuredRows ?? GRID_OPTIONS.rows);
  return { ...GRID_OPTIONS, rows: live + extra, min_rows: live + extra };
}

/**
 * The rows a card's dashboard config sets: `grid_options.rows`, or the older
 * `layout_options.grid_rows`; undefined when unset or `auto`.
 */
export function configuredRows(config: object): number | undefined {
  const { grid_options: grid, layout_options: layout } = config as {
    grid_options?: { rows?: unknown } | null;
    layout_options?: { grid_rows?: unknown } | null;
  };
  const rows = grid?.rows ?? layout?.grid_rows;
  return typeof rows === 'number' && rows > 0 ? rows : undefined;
}

/**
 * The row height and gap of the sections grid around the card, from the custom properties
 * Home Assistant's grid section sets (`--row-height`, `--row-gap`, in px); else the defaults.
 */
export function gridRowsOf(style: { getPropertyValue(name: string): string }): GridRows {
  const px = (name: string, fallback: number): number => {
    const value = style.getPropertyValue(name).trim();
    return value.endsWith('px') ? parseFloat(value) || fallback : fallback;
  };
  return {
    rowHeight: px('--row-height', DEFAULT_GRID_ROWS.rowHeight),
    rowGap: px('--row-gap', DEFAULT_GRID_ROWS.rowGap),
  };
}
