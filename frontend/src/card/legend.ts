/**
 * The legend under the view: the quantity and unit, the colour scale with its ticks, and the
 * shown values beyond either end of it.
 */
import { css, html, nothing, type TemplateResult } from 'lit';

import { legendFor, type ScaleSpec } from '../colour-scale.js';
import type { Quantity } from '../const.js';
import { formatValue } from '../home.js';
import type { Translate } from '../localize/localize.js';

/** The legend of `scale` for the values shown, in `language` (numbers) with the texts `t`. */
export function renderLegend(
  quantity: Quantity,
  scale: { spec: ScaleSpec; unit: string },
  values: readonly (number | null)[],
  language: string,
  t: Translate,
): TemplateResult {
  const legend = legendFor(scale.spec, values);
  const digits = scale.unit === '%' ? 0 : Number.isInteger(legend.ticks[1]?.value ?? 0) ? 0 : 1;
  const format = new Intl.NumberFormat(language, { maximumFractionDigits: digits });
  const quantityName = t(`choice.quantity.${quantity}`);
  return html`<div class="legend" aria-label=${t('card.legend.scale', { quantity: quantityName })}>
    <span class="legend-title">${quantityName} (${scale.unit})</span>
    ${
      legend.below === null
        ? nothing
        : html`<span class="out below" title=${t('card.legend.below')}
            >◀ ${formatValue(legend.below, scale.unit, language)}</span
          >`
    }
    <div class="legend-scale">
      <div class="legend-bar" style="background: linear-gradient(${legend.gradient})"></div>
      <div class="legend-ticks">
        ${legend.ticks.map(
          (tick) =>
            html`<span style="left: ${(tick.position * 100).toFixed(2)}%"
              >${format.format(tick.value)}</span
            >`,
        )}
      </div>
    </div>
    ${
      legend.above === null
        ? nothing
        : html`<span class="out above" title=${t('card.legend.above')}
            >${formatValue(legend.above, scale.unit, language)} ▶</span
          >`
    }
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
  .legend-title {
    white-space: nowrap;
    color: var(--primary-text-color, #212121);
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
  .legend-ticks span {
    position: absolute;
    top: 12px;
    transform: translateX(-50%);
    white-space: nowrap;
  }
  .out {
    white-space: nowrap;
    font-weight: 600;
    color: var(--primary-text-color, #212121);
  }
`;
