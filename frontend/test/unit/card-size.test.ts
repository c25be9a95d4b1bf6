import { describe, expect, it } from 'vitest';

import {
  CARD_SIZE,
  GRID_OPTIONS,
  cardSize,
  configuredRows,
  extraHeight,
  gridOptions,
  pxOf,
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
    expect(configuredRows(null)).toBeUndefined();
  });

  it('reads lengths in px from custom properties', () => {
    expect(pxOf('56px')).toBe(56);
    expect(pxOf(' 7.5px ')).toBe(7.5);
    expect(pxOf('')).toBeUndefined();
    expect(pxOf('3rem')).toBeUndefined();
    expect(pxOf('var(--x)')).toBeUndefined();
  });

  it('needs what the parts under the view add to the live card', () => {
    // Live: a 336 px view and a 38 px legend in a 374 px card; history adds a 150 px bar.
    expect(extraHeight(374, 336, 38 + 150)).toBe(150);
    expect(extraHeight(374, 336, 38)).toBe(0);
    expect(extraHeight(374, 336, 20)).toBe(0);
    expect(extraHeight(374, 336, 38 + 150.4)).toBe(151);
  });
});
