/**
 * The time bar of the card: live, a small overlay in the view's corner with Live and History and
 * the clock; in history, a bar under the view. The history part (range, interval, aggregate,
 * slider, playback, threshold view) and its model come in a lazy chunk (time/history-bar.ts)
 * that the card loads when History is first opened and hands over as `view`. The bar holds no
 * state of its own: it shows the card's time model and calls its methods. Themed with Home
 * Assistant's CSS variables; wraps onto a narrow phone.
 */
import { LitElement, adoptStyles, css, html, nothing, type TemplateResult } from 'lit';
import { property } from 'lit/decorators.js';

import { LocalizeController } from './localize/localize-controller.js';
import type * as HistoryBar from './time/history-bar.js';
import type { ShownTime } from './time/live-time.js';
import { formatShownTime } from './time/zoned-time.js';
import type { HomeAssistant } from './types.js';

/** The time bar's lazy chunk: the history part and its model. */
export type HistoryView = typeof HistoryBar;

export class RoomCanvasTimeBar extends LitElement {
  @property({ attribute: false }) controller: ShownTime | undefined;
  /** The history part, once loaded. */
  @property({ attribute: false }) view: HistoryView | undefined;
  @property({ attribute: false }) hass: HomeAssistant | undefined;
  /** Changes whenever the controller's state does, so the bar renders again. */
  @property({ type: Number }) revision = 0;
  /** The unit values are shown in (for the threshold field). */
  @property() unit = '';

  /** The bar's texts in the user's language. */
  private readonly strings = new LocalizeController(this, () => this.hass);
  /** The history part whose styles were added to the bar's. */
  private styledView: HistoryView | undefined;

  private timeZone(): string {
    const browser = Intl.DateTimeFormat().resolvedOptions().timeZone;
    // The user's profile may ask for the browser's zone instead of the server's.
    if (this.hass?.locale?.time_zone === 'local') return browser;
    return this.hass?.config.time_zone ?? browser;
  }

  protected override willUpdate(): void {
    const view = this.view;
    if (view === undefined || view === this.styledView) return;
    this.styledView = view;
    adoptStyles(this.renderRoot as ShadowRoot, [
      ...RoomCanvasTimeBar.elementStyles,
      view.historyBarStyles,
    ]);
  }

  protected override render(): TemplateResult | typeof nothing {
    const c = this.controller;
    if (c === undefined) return nothing;
    const locale = this.hass?.locale ?? { language: this.hass?.language ?? 'en' };
    const zone = this.timeZone();
    const view = this.view;
    // The history model, in history mode (it comes with the history part).
    const model =
      c.mode === 'history' && view !== undefined && c instanceof view.TimeController
        ? c
        : undefined;
    const history = model !== undefined;
    const shown = formatShownTime(c.shownTimeMs() / 1000, locale, zone, false, !history);
    const t = this.strings.t;
    return html`
      <div class="row">
        <div class="modes" role="group" aria-label=${t('card.time.modes')}>
          <button
            type="button"
            class="mode live"
            aria-pressed=${!history}
            @click=${() => {
              c.setMode('live');
            }}
          >
            ${t('card.time.live')}
          </button>
          <button
            type="button"
            class="mode history"
            aria-pressed=${history}
            @click=${() => {
              c.setMode('history');
            }}
          >
            ${t('card.time.history')}
          </button>
        </div>
        ${
          model !== undefined && view !== undefined
            ? view.renderHistoryChoices(model, t)
            : html`<span class="time live-time">${shown}</span>`
        }
      </div>
      ${
        model !== undefined && view !== undefined
          ? view.renderHistoryRows(this, model, shown, zone, t)
          : nothing
      }
    `;
  }

  static override styles = css`
    :host {
      display: block;
      padding: 4px 12px 8px;
      font-size: 0.8125rem;
      color: var(--primary-text-color, #212121);
    }
    /* History: a bar as wide as the card; its rows wrap and compact on a narrow card. */
    :host(:not([overlay])) {
      container-type: inline-size;
    }
    /* Live: a small chip in the view's top left corner, taking no height from the view. */
    :host([overlay]) {
      position: absolute;
      top: 8px;
      left: 8px;
      padding: 0 8px 0 0;
      border-radius: 18px;
      background: var(--ha-card-background, var(--card-background-color, #fff));
      opacity: 0.92;
      box-shadow: 0 1px 3px rgba(0, 0, 0, 0.2);
    }
    :host([overlay]) .row {
      margin-top: 0;
      flex-wrap: nowrap;
    }
    :host([overlay]) .modes {
      border: none;
    }
    .row {
      display: flex;
      flex-wrap: wrap;
      align-items: center;
      gap: 6px 8px;
      margin-top: 4px;
    }
    .modes {
      display: inline-flex;
      border: 1px solid var(--divider-color, rgba(0, 0, 0, 0.12));
      border-radius: 16px;
      overflow: hidden;
    }
    .mode {
      border: none;
      padding: 4px 12px;
      min-height: 32px;
      font: inherit;
      color: var(--primary-text-color, #212121);
      background: transparent;
      cursor: pointer;
    }
    .mode[aria-pressed='true'] {
      color: var(--text-primary-color, #fff);
      background: var(--primary-color, #03a9f4);
    }
    .time {
      font-variant-numeric: tabular-nums;
      color: var(--secondary-text-color, #727272);
    }
    /* A phone: smaller gaps and mode buttons, so the range's row fits in one line. */
    @container (max-width: 420px) {
      .row {
        gap: 6px 4px;
      }
      .mode {
        padding: 4px 8px;
      }
    }
  `;
}

declare global {
  interface HTMLElementTagNameMap {
    'roomcanvas-time-bar': RoomCanvasTimeBar;
  }
}

if (customElements.get('roomcanvas-time-bar') === undefined) {
  customElements.define('roomcanvas-time-bar', RoomCanvasTimeBar);
}
