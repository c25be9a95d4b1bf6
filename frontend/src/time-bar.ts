/**
 * The time bar under the card's view: live or history; in history the range, the aggregation
 * interval and aggregate, a slider over the range, play/pause with speed and looping, the shown
 * time, and the threshold view. It holds no state of its own: it shows a `TimeController` and
 * calls its methods. Themed with Home Assistant's CSS variables; wraps onto a narrow phone.
 */
import { LitElement, css, html, nothing, type TemplateResult } from 'lit';
import { property } from 'lit/decorators.js';

import { LocalizeController } from './localize/localize-controller.js';
import type { TimeController } from './time/time-controller.js';
import { SPEEDS } from './time/time-config.js';
import {
  AGGREGATES,
  RANGE_PRESETS,
  RESOLUTIONS,
  STEP_SECONDS,
  type Aggregate,
  type RangePreset,
  type Resolution,
} from './time/timeline.js';
import { formatShownTime, fromWallTime, toWallTime } from './time/zoned-time.js';
import type { HomeAssistant } from './types.js';

export class RoomCanvasTimeBar extends LitElement {
  @property({ attribute: false }) controller: TimeController | undefined;
  @property({ attribute: false }) hass: HomeAssistant | undefined;
  /** Changes whenever the controller's state does, so the bar renders again. */
  @property({ type: Number }) revision = 0;
  /** The unit values are shown in (for the threshold field). */
  @property() unit = '';

  /** The bar's texts in the user's language. */
  private readonly strings = new LocalizeController(this, () => this.hass);

  private timeZone(): string {
    const browser = Intl.DateTimeFormat().resolvedOptions().timeZone;
    // The user's profile may ask for the browser's zone instead of the server's.
    if (this.hass?.locale?.time_zone === 'local') return browser;
    return this.hass?.config.time_zone ?? browser;
  }

  protected override render(): TemplateResult | typeof nothing {
    const c = this.controller;
    if (c === undefined) return nothing;
    const locale = this.hass?.locale ?? { language: this.hass?.language ?? 'en' };
    const zone = this.timeZone();
    const history = c.mode === 'history';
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
          history
            ? html`
                <select
                  class="range"
                  aria-label=${t('card.time.range')}
                  @change=${(e: Event) => {
                    c.setPreset((e.target as HTMLSelectElement).value as RangePreset | 'custom');
                  }}
                >
                  ${[...RANGE_PRESETS, 'custom' as const].map(
                    (p) =>
                      html`<option value=${p} ?selected=${p === c.preset}>
                        ${p === 'custom' ? t('card.time.custom') : t(`choice.history_range.${p}`)}
                      </option>`,
                  )}
                </select>
                <select
                  class="resolution"
                  aria-label=${t('card.time.interval')}
                  @change=${(e: Event) => {
                    c.setResolution((e.target as HTMLSelectElement).value as Resolution | 'auto');
                  }}
                >
                  <option value="auto" ?selected=${c.autoResolution}>
                    ${t(`card.time.auto.${c.resolution}`)}
                  </option>
                  ${RESOLUTIONS.map(
                    (r) =>
                      html`<option value=${r} ?selected=${!c.autoResolution && r === c.resolution}>
                        ${t(`card.time.resolution.${r}`)}
                      </option>`,
                  )}
                </select>
                <select
                  class="aggregate"
                  aria-label=${t('card.time.aggregate')}
                  @change=${(e: Event) => {
                    c.setAggregate((e.target as HTMLSelectElement).value as Aggregate);
                  }}
                >
                  ${AGGREGATES.map(
                    (a) =>
                      html`<option value=${a} ?selected=${a === c.aggregate}>
                        ${t(`card.time.aggregates.${a}`)}
                      </option>`,
                  )}
                </select>
              `
            : html`<span class="time live-time">${shown}</span>`
        }
      </div>
      ${history && c.preset === 'custom' ? this.renderCustomRange(c, zone) : nothing}
      ${history ? this.renderPlayback(c, shown) : nothing}
      ${history ? this.renderThreshold(c) : nothing}
      ${history && c.error !== null ? html`<p class="error" role="status">${c.error}</p>` : nothing}
    `;
  }

  private renderCustomRange(c: TimeController, zone: string): TemplateResult {
    const apply = (): void => {
      const root = this.renderRoot;
      const start = root.querySelector<HTMLInputElement>('input.start')?.value ?? '';
      const end = root.querySelector<HTMLInputElement>('input.end')?.value ?? '';
      const s = fromWallTime(start, zone);
      const e = fromWallTime(end, zone);
      if (s !== null && e !== null) c.setRange({ start: s, end: e });
    };
    const t = this.strings.t;
    return html`<div class="row custom">
      <label
        >${t('card.time.from')}
        <input
          class="start"
          type="datetime-local"
          .value=${toWallTime(c.range.start, zone)}
          @change=${apply}
      /></label>
      <label
        >${t('card.time.to')}
        <input
          class="end"
          type="datetime-local"
          .value=${toWallTime(c.range.end, zone)}
          @change=${apply}
      /></label>
    </div>`;
  }

  private renderPlayback(c: TimeController, shown: string): TemplateResult {
    const playing = c.playing;
    const t = this.strings.t;
    const play = playing ? t('card.time.pause') : t('card.time.play');
    return html`<div class="row playback">
        <button
          type="button"
          class="play"
          aria-label=${play}
          title=${play}
          @click=${() => {
            if (playing) c.pause();
            else c.play();
          }}
        >
          <svg viewBox="0 0 24 24" aria-hidden="true">
            <path
              d=${playing ? 'M6 5h4v14H6zm8 0h4v14h-4z' : 'M8 5v14l11-7z'}
              fill="currentColor"
            />
          </svg>
        </button>
        <input
          class="slider"
          type="range"
          aria-label=${t('card.time.shown_time')}
          min=${c.range.start}
          max=${c.range.end}
          step=${STEP_SECONDS[c.resolution] >= 86_400 ? 3600 : 300}
          .value=${String(c.time)}
          @input=${(e: Event) => {
            c.setTime(Number((e.target as HTMLInputElement).value));
          }}
        />
        <select
          class="speed"
          aria-label=${t('card.time.speed')}
          @change=${(e: Event) => {
            c.setSpeed(Number((e.target as HTMLSelectElement).value));
          }}
        >
          ${[...new Set([...SPEEDS, c.speed])]
            .sort((a, b) => a - b)
            .map((s) => html`<option value=${s} ?selected=${s === c.speed}>${s}×</option>`)}
        </select>
        <label class="loop" title=${t('card.time.loop')}
          ><input
            type="checkbox"
            .checked=${c.loop}
            @change=${(e: Event) => {
              c.setLoop((e.target as HTMLInputElement).checked);
            }}
          />${t('card.time.loop')}</label
        >
      </div>
      <div class="row">
        <span class="time shown-time" aria-live="off">${shown}</span>
        ${
          // Beside the shown time, so the bar keeps its height while a chunk loads.
          c.error === null && c.loading
            ? html`<span class="note" role="status">${t('card.time.loading')}</span>`
            : nothing
        }
      </div>`;
  }

  private renderThreshold(c: TimeController): TemplateResult {
    const threshold = c.threshold;
    const t = this.strings.t;
    return html`<div class="row threshold">
      <label
        ><input
          class="threshold-toggle"
          type="checkbox"
          .checked=${threshold.enabled}
          @change=${(e: Event) => {
            c.setThreshold({ enabled: (e.target as HTMLInputElement).checked });
          }}
        />${t('card.time.threshold_toggle')}</label
      >
      <select
        class="direction"
        aria-label=${t('card.time.direction')}
        @change=${(e: Event) => {
          c.setThreshold({ below: (e.target as HTMLSelectElement).value === 'below' });
        }}
      >
        <option value="above" ?selected=${!threshold.below}>${t('card.time.above')}</option>
        <option value="below" ?selected=${threshold.below}>${t('card.time.below')}</option>
      </select>
      <input
        class="threshold-value"
        type="number"
        step="0.5"
        aria-label=${t('card.time.threshold')}
        .value=${String(threshold.value)}
        @change=${(e: Event) => {
          const value = Number((e.target as HTMLInputElement).value);
          if (Number.isFinite(value)) c.setThreshold({ value });
        }}
      />
      <span>${this.unit}</span>
    </div>`;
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
    select,
    input[type='number'],
    input[type='datetime-local'] {
      box-sizing: border-box;
      font: inherit;
      height: 32px;
      max-width: 100%;
      color: var(--primary-text-color, #212121);
      background: var(--card-background-color, var(--ha-card-background, #fff));
      border: 1px solid var(--divider-color, rgba(0, 0, 0, 0.12));
      border-radius: 4px;
    }
    input[type='number'] {
      width: 4.5em;
    }
    .play {
      width: 36px;
      height: 36px;
      padding: 6px;
      border: none;
      border-radius: 50%;
      color: var(--text-primary-color, #fff);
      background: var(--primary-color, #03a9f4);
      cursor: pointer;
      flex: none;
    }
    .play svg {
      width: 24px;
      height: 24px;
      display: block;
    }
    .slider {
      flex: 1 1 140px;
      min-width: 120px;
      accent-color: var(--primary-color, #03a9f4);
    }
    .time {
      font-variant-numeric: tabular-nums;
      color: var(--secondary-text-color, #727272);
    }
    .shown-time {
      color: var(--primary-text-color, #212121);
      font-weight: 500;
      line-height: 20px;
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
    label {
      display: inline-flex;
      align-items: center;
      gap: 4px;
    }
    .error {
      margin: 4px 0 0;
    }
    .error {
      color: var(--error-color, #db4437);
    }
    .note {
      color: var(--secondary-text-color, #727272);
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
