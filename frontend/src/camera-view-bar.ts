/**
 * The card's view chips: the config's `views` and the views saved in this browser (each with
 * buttons to copy its YAML and to delete it), and the save button under the reset button. The
 * element holds the state; this module only renders it.
 */
import { css, html, nothing, type TemplateResult } from 'lit';

import type { CameraView } from './camera-views.js';
import type { Translate } from './localize/localize.js';

export interface ViewBarHandlers {
  select: (view: CameraView) => void;
  save: () => void;
  copy: (view: CameraView) => void;
  remove: (view: CameraView) => void;
}

/** Material Design Icons `bookmark-plus-outline` (Apache-2.0). */
const SAVE_ICON =
  'M17,18V5H7V18L12,15.82L17,18M17,3A2,2 0 0,1 19,5V21L12,18L5,21V5C5,3.89 5.9,3 7,3H17M11,7H13V9H15V11H13V13H11V11H9V9H11V7Z';
/** Material Design Icons `content-copy` (Apache-2.0). */
const COPY_ICON =
  'M19,21H8V7H19M19,5H8A2,2 0 0,0 6,7V21A2,2 0 0,0 8,23H19A2,2 0 0,0 21,21V7A2,2 0 0,0 19,5M16,1H4A2,2 0 0,0 2,3V17H4V3H16V1Z';

const icon = (path: string): TemplateResult =>
  html`<svg viewBox="0 0 24 24" aria-hidden="true"><path d=${path} fill="currentColor" /></svg>`;

export function renderViewBar(
  configured: readonly CameraView[],
  saved: readonly CameraView[],
  notice: string | undefined,
  on: ViewBarHandlers,
  t: Translate,
): TemplateResult {
  const chips =
    configured.length + saved.length === 0
      ? nothing
      : html`<div class="views" role="toolbar" aria-label=${t('card.views.toolbar')}>
          ${configured.map(
            (view) =>
              html`<button
                type="button"
                class="view-chip"
                @click=${() => {
                  on.select(view);
                }}
              >
                ${view.name}
              </button>`,
          )}
          ${saved.map(
            (view) =>
              html`<span class="view-chip saved">
                <button
                  type="button"
                  class="view-name"
                  @click=${() => {
                    on.select(view);
                  }}
                >
                  ${view.name}
                </button>
                <button
                  type="button"
                  class="view-copy"
                  title=${t('card.views.copy_title')}
                  aria-label=${t('card.views.copy', { name: view.name })}
                  @click=${() => {
                    on.copy(view);
                  }}
                >
                  ${icon(COPY_ICON)}
                </button>
                <button
                  type="button"
                  class="view-delete"
                  title=${t('card.views.delete_title')}
                  aria-label=${t('card.views.delete', { name: view.name })}
                  @click=${() => {
                    on.remove(view);
                  }}
                >
                  ×
                </button>
              </span>`,
          )}
          ${notice === undefined ? nothing : html`<span class="view-notice">${notice}</span>`}
        </div>`;
  return html`${chips}
    <button
      class="save-view"
      type="button"
      title=${t('card.views.save')}
      aria-label=${t('card.views.save')}
      @click=${on.save}
    >
      ${icon(SAVE_ICON)}
    </button>`;
}

/** The YAML of a view for copying by hand, where the clipboard is not available. */
export function renderYamlPanel(yaml: string, onClose: () => void, t: Translate): TemplateResult {
  return html`<div class="view-yaml" role="dialog" aria-label=${t('card.views.yaml')}>
    <textarea readonly rows="3" .value=${yaml} @focus=${selectAll}></textarea>
    <button type="button" @click=${onClose}>${t('card.views.close')}</button>
  </div>`;
}

function selectAll(event: Event): void {
  (event.target as HTMLTextAreaElement).select();
}

export const viewBarStyles = css`
  .views {
    position: absolute;
    top: 8px;
    left: 8px;
    right: 52px;
    display: flex;
    gap: 6px;
    overflow-x: auto;
    scrollbar-width: none;
    pointer-events: none;
  }
  .view-chip,
  .view-notice {
    pointer-events: auto;
    flex: none;
  }
  .view-chip {
    display: inline-flex;
    align-items: center;
    min-height: 32px;
    padding: 0 12px;
    border: 1px solid var(--divider-color, rgba(0, 0, 0, 0.12));
    border-radius: 16px;
    font: inherit;
    font-size: 0.8125rem;
    color: var(--primary-text-color, #212121);
    background: var(--ha-card-background, var(--card-background-color, #fff));
    opacity: 0.92;
    cursor: pointer;
  }
  .view-chip.saved {
    padding: 0 2px 0 0;
    border-style: dashed;
    cursor: default;
  }
  .view-chip.saved button {
    min-height: 30px;
    border: none;
    font: inherit;
    color: inherit;
    background: transparent;
    cursor: pointer;
  }
  .view-name {
    padding: 0 6px 0 12px;
  }
  .view-copy,
  .view-delete {
    width: 28px;
    padding: 0;
    color: var(--secondary-text-color, #727272) !important;
  }
  .view-copy svg {
    width: 16px;
    height: 16px;
    display: block;
    margin: auto;
  }
  .view-notice {
    align-self: center;
    font-size: 0.75rem;
    color: var(--secondary-text-color, #727272);
    white-space: nowrap;
  }
  /* A round button like the card's reset button (whose rule, later in the card's styles, it
     shares), under it: the element in the selector outweighs that rule's top. */
  button.save-view {
    top: 52px;
  }
  .save-view svg {
    width: 22px;
    height: 22px;
    display: block;
    margin: auto;
  }
  .view-yaml {
    position: absolute;
    left: 8px;
    right: 8px;
    bottom: 8px;
    z-index: 2;
    display: flex;
    gap: 6px;
    padding: 6px;
    border-radius: 8px;
    color: var(--primary-text-color, #212121);
    background: var(--ha-card-background, var(--card-background-color, #fff));
    box-shadow: 0 2px 8px rgba(0, 0, 0, 0.3);
  }
  .view-yaml textarea {
    flex: 1 1 auto;
    font-family: monospace;
    font-size: 0.75rem;
    color: inherit;
    background: transparent;
    border: 1px solid var(--divider-color, rgba(0, 0, 0, 0.12));
    resize: none;
  }
  .view-yaml button {
    border: none;
    font: inherit;
    color: var(--primary-color, #03a9f4);
    background: transparent;
    cursor: pointer;
  }
`;
