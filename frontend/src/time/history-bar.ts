/**
 * The time bar's history part, in its own lazy chunk with the model it shows: the range, the
 * aggregation interval and aggregate, a slider over the range, play/pause with speed and
 * looping, the shown time, and the threshold view. The card loads this chunk when History is
 * first opened; until then the bar (time-bar.ts) shows Live and History and the clock alone.
 */
import { css, html, nothing, type TemplateResult } from 'lit';

import type { Translate } from '../localize/localize.js';
import type { TimeController } from './time-controller.js';
import { SPEEDS } from './time-config.js';
import {
  AGGREGATES,
  RANGE_PRESETS,
  RESOLUTIONS,
  STEP_SECONDS,
  type Aggregate,
  type RangePreset,
  type Resolution,
} from './timeline.js';
import { fromWallTime, toWallTime } from './zoned-time.js';

export { TimeController } from './time-controller.js';

/** What the history part needs of the bar element. */
export interface HistoryBarHost {
  readonly renderRoot: HTMLElement | DocumentFragment;
  /** The unit values are shown in (for the threshold field). */
  readonly unit: string;
}

/** The controls beside Live and History: range, interval and aggregate. */
export function renderHistoryChoices(c: TimeController, t: Translate): TemplateResult {
  return html`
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
  `;
}

/** The rows under the first: the custom range, playback, the threshold view and any error. */
export function renderHistoryRows(
  bar: HistoryBarHost,
  c: TimeController,
  shown: string,
  zone: string,
  t: Translate,
): TemplateResult {
  return html`
    ${c.preset === 'custom' ? renderCustomRange(bar, c, zone, t) : nothing}
    ${renderPlayback(c, shown, t)} ${renderThreshold(bar, c, t)}
    ${c.error !== null ? html`<p class="error" role="status">${c.error}</p>` : nothing}
  `;
}

function renderCustomRange(
  bar: HistoryBarHost,
  c: TimeController,
  zone: string,
  t: Translate,
): TemplateResult {
  const apply = (): void => {
    const root = bar.renderRoot;
    const start = root.querySelector<HTMLInputElement>('input.start')?.value ?? '';
    const end = root.querySelector<HTMLInputElement>('input.end')?.value ?? '';
    const s = fromWallTime(start, zone);
    const e = fromWallTime(end, zone);
    if (s !== null && e !== null) c.setRange({ start: s, end: e });
  };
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

function renderPlayback(c: TimeController, shown: string, t: Translate): TemplateResult {
  const playing = c.playing;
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
          <path d=${playing ? 'M6 5h4v14H6zm8 0h4v14h-4z' : 'M8 5v14l11-7z'} fill="currentColor" />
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

function renderThreshold(bar: HistoryBarHost, c: TimeController, t: Translate): TemplateResult {
  const threshold = c.threshold;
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
    <span>${bar.unit}</span>
  </div>`;
}

/** The history part's styles, added to the bar's own when this chunk is loaded. */
export const historyBarStyles = css`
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
  .shown-time {
    color: var(--primary-text-color, #212121);
    font-weight: 500;
    line-height: 20px;
  }
  label {
    display: inline-flex;
    align-items: center;
    gap: 4px;
  }
  .error {
    margin: 4px 0 0;
    color: var(--error-color, #db4437);
  }
  .note {
    color: var(--secondary-text-color, #727272);
  }
`;
