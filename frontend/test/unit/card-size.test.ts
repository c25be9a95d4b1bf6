import { describe, expect, it } from 'vitest';

import {
  CARD_SIZE,
  GRID_OPTIONS,
  cardSize,
  configuredRows,
  gridOptions,
  gridRowsOf,
  rowsFor,
} from '../../src/card/card-size.js';

/** The height of a card spanning `rows` rows of a sections grid (56 px rows, 8 px gaps). */
const spanned = (rows: number): number => rows * 56 + (rows - 1) * 8;

describe('the card size', () => {
  it('asks for its live size without a bar below the view', () => {
    expect(cardSize(0)).toBe(CARD_SIZE);
    expect(gridOptions(0, undefined)).toEqual(GRID_OPTIONS);
    expect(gridOptions(0, 9)).toEqual(GRID_OPTIONS);
  });

  it('adds the rows that hold the extra height, and no more', () => {
    for (const px of [1, 63, 64, 65, 150, 192, 193, 260]) {
      const rows = rowsFor(px);
      // The card grown by `rows` is at least `px` taller; one row fewer would not be.
      expect(spanned(6 + rows) - spanned(6)).toBeGreaterThanOrEqual(px);
      expect(spanned(6 + rows - 1) - spanned(6)).toBeLessThan(px);
    }
    expect(rowsFor(0)).toBe(0);
    expect(rowsFor(-5)).toBe(0);
    expect(rowsFor(Number.NaN)).toBe(0);
  });

  it('follows a themed row height and gap', () => {
    expect(rowsFor(150, { rowHeight: 40, rowGap: 10 })).toBe(3);
    expect(rowsFor(150, { rowHeight: 70, rowGap: 5 })).toBe(2);
  });

  it('grows a sections card by the bar, raising the rows set in the layout editor too', () => {
    const grown = gridOptions(150, undefined);
    expect(grown.rows).toBe(GRID_OPTIONS.rows + 3);
    expect(grown.min_rows).toBe(GRID_OPTIONS.rows + 3);
    expect(grown.columns).toBe(GRID_OPTIONS.columns);
    expect(grown.min_columns).toBe(GRID_OPTIONS.min_columns);
    // Home Assistant puts the config's rows over the card's and clamps them to min_rows.
    const fromEditor = gridOptions(150, 8);
    expect(Math.max(8, fromEditor.min_rows)).toBe(11);
    // Rows below the card's minimum are shown at the minimum, and grow from there.
    expect(gridOptions(150, 2).min_rows).toBe(GRID_OPTIONS.min_rows + 3);
  });

  it('grows a masonry card by the bar in units of 50 px', () => {
    expect(cardSize(1)).toBe(CARD_SIZE + 1);
    expect(cardSize(50)).toBe(CARD_SIZE + 1);
    expect(cardSize(151)).toBe(CARD_SIZE + 4);
  });

  it('reads the rows a dashboard config sets', () => {
    expect(configuredRows({ type: 'x', grid_options: { rows: 8, columns: 6 } })).toBe(8);
    expect(configuredRows({ layout_options: { grid_rows: 5 } })).toBe(5);
    expect(configuredRows({ grid_options: { rows: 'auto' } })).toBeUndefined();
    expect(configuredRows({ grid_options: { columns: 6 } })).toBeUndefined();
    expect(configuredRows({ grid_options: { rows: 0 } })).toBeUndefined();
    expect(configuredRows({ type: 'x' })).toBeUndefined();
    expect(configuredRows({ grid_options: null })).toBeUndefined();
  });

  it("reads the grid's row height and gap from its custom properties", () => {
    const style = (values: Record<string, string>) => ({
      getPropertyValue: (name: string) => values[name] ?? '',
    });
    expect(gridRowsOf(style({ '--row-height': ' 40px', '--row-gap': '12px' }))).toEqual({
      rowHeight: 40,
      rowGap: 12,
    });
    // Unset, or not in px: Home Assistant's defaults.
    expect(gridRowsOf(style({}))).toEqual({ rowHeight: 56, rowGap: 8 });
    expect(gridRowsOf(style({ '--row-height': '3rem', '--row-gap': 'var(--x)' }))).toEqual({
      rowHeight: 56,
      rowGap: 8,
    });
  });
});
