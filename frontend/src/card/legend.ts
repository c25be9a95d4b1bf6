/**
 * The legend under the view: the quantity and unit, the range in force (automatic or set), the
 * colour scale with its ticks, and the shown values beyond either end of it; in the threshold
 * view instead the share of the time above (or below) the threshold, 0–100 %.
 */
import { css, html, nothing, type TemplateResult } from 'lit';

import type { RangeKind } from '../colour-range.js';
import { cssColour, legendFor, type ScaleSpec } from '../colour-scale.js';
import type { Quantity } from '../const.js';
import { formatNumber, formatValue } from '../home.js';
import type { Translate } from '../localize/localize.js';
import { SHARE_ABOVE, SHARE_BELOW, SHARE_NONE } from '../time/threshold.js';

/** Fraction digits that write every value of `values` exactly at one place at most. */
function digitsOf(values: readonly number[]): number {
  return values.every((v) => Math.abs(v - Math.round(v)) < 1e-6) ? 0 : 1;
}

/** The bar with its ticks (positions 0..1 along it). */
function renderBar(
  gradient: string,
  ticks: readonly { label: string; position: number }[],
): TemplateResult {
  return html`<div class="legend-scale">
    <div class="legend-bar" style="background: linear-gradient(${gradient})"></div>
    <div class="legend-ticks">
      ${ticks.map(
        (tick) =>
          html`<span style="left: ${(tick.position * 100).toFixed(2)}%">${tick.label}</span>`,
      )}
    </div>
  </div>`;
}

/**
 * The legend of `scale` for the values shown, in `language` (numbers) with the texts `t`;
 * `kind` tells which of its ends the config sets.
 */
export function renderLegend(
  quantity: Quantity,
  scale: { spec: ScaleSpec; unit: string; kind: RangeKind },
  values: readonly (number | null)[],
  language: string,
  t: Translate,
): TemplateResult {
  const { spec, unit, kind } = scale;
  const legend = legendFor(spec, values);
  const tickDigits = digitsOf(legend.ticks.map((tick) => tick.value));
  const endDigits = digitsOf([spec.min, spec.max]);
  const quantityName = t(`choice.quantity.${quantity}`);
  const range = t(`card.legend.range.${kind}`, {
    min: formatNumber(spec.min, language, endDigits, endDigits),
    max: formatNumber(spec.max, language, endDigits, endDigits),
    unit,
  });
  return html`<div class="legend" aria-label=${t('card.legend.scale', { quantity: quantityName })}>
    <span class="legend-title"
      >${quantityName} (${unit})<span
        class="legend-range ${kind}"
        title=${t(kind === 'auto' ? 'card.legend.range_auto_title' : 'card.legend.range_set_title')}
        >${range}</span
      ></span
    >
    ${
      legend.below === null
        ? nothing
        : html`<span class="out below" title=${t('card.legend.below')}
            >◀ ${formatValue(legend.below, unit, language)}</span
          >`
    }
    ${renderBar(
      legend.gradient,
      legend.ticks.map((tick) => ({
        label: formatNumber(tick.value, language, tickDigits, tickDigits),
        position: tick.position,
      })),
    )}
    ${
      legend.above === null
        ? nothing
        : html`<span class="out above" title=${t('card.legend.above')}
            >${formatValue(legend.above, unit, language)} ▶</span
          >`
    }
  </div>`;
}

/** Ticks of the threshold view's legend: shares of the time in per cent. */
const SHARE_TICKS = [0, 25, 50, 75, 100];

/**
 * The threshold view's legend: the share of the time above (or `below`) the threshold `value`
 * (user unit), from the neutral grey at 0 % to red (above) or blue (below) at 100 %.
 */
export function renderShareLegend(
  threshold: { value: number; below: boolean },
  unit: string,
  language: string,
  t: Translate,
): TemplateResult {
  const end = threshold.below ? SHARE_BELOW : SHARE_ABOVE;
  const title = t(threshold.below ? 'card.legend.share_below' : 'card.legend.share_above', {
    value: formatValue(threshold.value, unit, language),
  });
  return html`<div class="legend share" aria-label=${title}>
    <span class="legend-title"
      >${title}<span class="legend-range">${t('card.legend.share_range')}</span></span
    >
    ${renderBar(
      `to right, ${cssColour(SHARE_NONE)} 0%, ${cssColour(end)} 100%`,
      SHARE_TICKS.map((percent) => ({
        label: formatNumber(percent, language, 0, 0),
        position: percent / 100,
      })),
    )}
  </div>`;
}

export const legendStyles = css`
  .legend {
    display: flex;
    align-items: center;
    gap: 8px;
    padding: 8px 16px 4px;
    font-size: 0.75rem;
    color: var(--secondary-text-color, #727272);
  }
  /* Two lines (the quantity, the range) no taller than the bar with its ticks. */
  .legend-title {
    display: flex;
    flex-direction: column;
    line-height: 13px;
    white-space: nowrap;
    color: var(--primary-text-color, #212121);
  }
  .legend-range {
    color: var(--secondary-text-color, #727272);
  }
  .legend-scale {
    position: relative;
    flex: 1 1 auto;
    min-width: 120px;
    padding-bottom: 16px;
  }
  .legend-bar {
    height: 10px;
    border-radius: 2px;
  }
  /* One line as tall as the room under the bar: an inherited taller line (Home Assistant's
     20px) would reach past the card's bottom edge. */
  .legend-ticks span {
    position: absolute;
    top: 12px;
    line-height: 14px;
    transform: translateX(-50%);
    white-space: nowrap;
  }
  .out {
    white-space: nowrap;
    font-weight: 600;
    color: var(--primary-text-color, #212121);
  }
`;
