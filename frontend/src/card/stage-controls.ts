/** The buttons over the view: the reset button, and the slice view's height slider. */
import { css, html, type TemplateResult } from 'lit';

import type { ScreenBox } from '../screen-geometry.js';
import type { Translate } from '../localize/localize.js';
import { SLICE_HEIGHT_RANGE_M } from '../transfer-function.js';

/** The reset button's icon. */
const RESET_ICON = 'M12 5V1L7 6l5 5V7a6 6 0 1 1-6 6H4a8 8 0 1 0 8-8z';

export function renderResetButton(onClick: () => void, t: Translate): TemplateResult {
  return html`<button
    class="reset"
    type="button"
    title=${t('card.stage.reset')}
    aria-label=${t('card.stage.reset')}
    @click=${onClick}
  >
    <svg viewBox="0 0 24 24" aria-hidden="true">
      <path d=${RESET_ICON} fill="currentColor" />
    </svg>
  </button>`;
}

/** The slice view's height slider (m above each floor); `onInput` takes a new height. */
export function renderSliceControl(
  height: number,
  onInput: (height: number) => void,
  t: Translate,
): TemplateResult {
  return html`<label class="slice" title=${t('card.stage.slice_title')}>
    <input
      type="range"
      min=${SLICE_HEIGHT_RANGE_M[0]}
      max=${SLICE_HEIGHT_RANGE_M[1]}
      step="0.05"
      .value=${String(height)}
      aria-label=${t('card.stage.slice')}
      @input=${(event: Event) => {
        const value = Number((event.target as HTMLInputElement).value);
        if (Number.isFinite(value)) onInput(value);
      }}
    />
    <span>${height.toFixed(2)} m</span>
  </label>`;
}

/**
 * The boxes of the controls over the view (CSS px from the stage's top left), for the room
 * chips to keep clear of: every child of the stage but the canvas and the value bubble, and of
 * the view bar (which spans the top edge) its chips. Only reads the layout.
 */
export function controlBoxes(stage: HTMLElement): ScreenBox[] {
  const origin = stage.getBoundingClientRect();
  const elements = [...stage.children].flatMap((child) => {
    if (child instanceof HTMLCanvasElement) return [];
    if (child.matches('.point-bubble, .point-marker')) return [];
    return child.matches('.views') ? [...child.children] : [child];
  });
  return elements.flatMap((element) => {
    const r = element.getBoundingClientRect();
    if (r.width === 0 || r.height === 0) return [];
    return [
      {
        left: r.left - origin.left,
        top: r.top - origin.top,
        right: r.right - origin.left,
        bottom: r.bottom - origin.top,
      },
    ];
  });
}

export const stageControlStyles = css`
  .reset,
  .save-view {
    position: absolute;
    top: 8px;
    right: 8px;
    width: 36px;
    height: 36px;
    padding: 6px;
    border: none;
    border-radius: 50%;
    color: var(--primary-text-color, #212121);
    background: var(--ha-card-background, var(--card-background-color, #fff));
    opacity: 0.85;
    box-shadow: 0 1px 3px rgba(0, 0, 0, 0.2);
    cursor: pointer;
  }
  .slice {
    position: absolute;
    left: 8px;
    bottom: 8px;
    display: flex;
    align-items: center;
    gap: 6px;
    padding: 2px 8px;
    border-radius: 14px;
    font-size: 0.75rem;
    color: var(--primary-text-color, #212121);
    background: var(--ha-card-background, var(--card-background-color, #fff));
    opacity: 0.9;
    box-shadow: 0 1px 3px rgba(0, 0, 0, 0.2);
  }
  .slice input {
    width: 110px;
  }
  .reset svg {
    width: 24px;
    height: 24px;
    display: block;
  }
`;
