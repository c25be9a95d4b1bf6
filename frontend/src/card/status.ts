/**
 * The card's status and message area under the view: loading progress, what is wrong (no
 * WebGL2, a failed load, a lost context), and the note when a field mode falls back to the
 * room means; and, in the view itself, the homes to choose from when the card names none.
 */
import { css, html, nothing, type TemplateResult } from 'lit';

import type { Mode } from '../const.js';
import { HomeChoiceError, type HomeChoice } from '../home.js';
import type { Translate } from '../localize/localize.js';

/** Where the 3D view is in its life. */
export type SceneStatus =
  | { kind: 'idle' }
  | { kind: 'loading'; loaded: number; total: number }
  | { kind: 'ready' }
  | { kind: 'context-lost' }
  | { kind: 'no-webgl2' }
  | { kind: 'failed'; message: string }
  /** Several homes and no `entry`: the card cannot know which to show. */
  | { kind: 'choose-home'; homes: readonly HomeChoice[] };

/** What the card says when its home could not be loaded. */
export function failureStatus(error: unknown): SceneStatus {
  if (error instanceof HomeChoiceError) return { kind: 'choose-home', homes: error.homes };
  return { kind: 'failed', message: error instanceof Error ? error.message : String(error) };
}

/** The modes that show the interpolated field (and need the distance atlases). */
export type FieldMode = 'surfaces' | 'volume' | 'slice';
export const FIELD_MODES: ReadonlySet<Mode> = new Set<FieldMode>(['surfaces', 'volume', 'slice']);

export function isFieldMode(mode: Mode): mode is FieldMode {
  return FIELD_MODES.has(mode);
}

/**
 * What the card says about its view; `fallback`: the field mode that shows the room means
 * instead, the home's bundle lacking the distance volumes; `t`: the texts in the user's language.
 */
export function renderStatus(
  status: SceneStatus,
  fallback: FieldMode | undefined,
  t: Translate,
): TemplateResult | typeof nothing {
  switch (status.kind) {
    case 'no-webgl2':
      return html`<p class="message" role="alert">${t('card.status.no_webgl2')}</p>`;
    case 'failed':
      return html`<p class="message" role="alert">
        ${t('card.status.failed', { message: status.message })}
      </p>`;
    case 'context-lost':
      return html`<p class="status">${t('card.status.context_lost')}</p>`;
    case 'choose-home':
      // Shown in the view (renderHomeChoice).
      return nothing;
    case 'idle':
      return html`<p class="status">${t('card.status.starting')}</p>`;
    case 'loading': {
      const fraction = status.total > 0 ? status.loaded / status.total : 0;
      return html`<div
          class="progress"
          role="progressbar"
          aria-valuemin="0"
          aria-valuemax="100"
          aria-valuenow=${Math.round(fraction * 100)}
        >
          <div class="progress-bar" style="width: ${(fraction * 100).toFixed(1)}%"></div>
        </div>
        <p class="status">${t('card.status.loading', { percent: Math.round(fraction * 100) })}</p>`;
    }
    case 'ready':
      if (fallback === undefined) return nothing;
      return html`<p class="status">${t(`card.status.fallback.${fallback}`)}</p>`;
  }
}

/**
 * In the view, when the card names no home and there are several: the homes' titles (and the
 * id each would be in the YAML) and where to choose one.
 */
export function renderHomeChoice(
  status: SceneStatus,
  t: Translate,
): TemplateResult | typeof nothing {
  if (status.kind !== 'choose-home') return nothing;
  return html`<div class="choose-home" role="alert">
    <p>${t('card.status.choose_home.title', { count: status.homes.length })}</p>
    <ul>
      ${status.homes.map(
        (home) => html`<li>${home.title} <code>entry: ${home.entry_id}</code></li>`,
      )}
    </ul>
    <p>${t('card.status.choose_home.how')}</p>
  </div>`;
}

export const statusStyles = css`
  .choose-home {
    position: absolute;
    inset: 0;
    overflow: auto;
    padding: 16px 20px;
    font-size: 1rem;
    line-height: 1.5;
  }
  .choose-home p,
  .choose-home ul {
    margin: 0 0 8px;
  }
  .choose-home code {
    font-size: 0.8125rem;
    color: var(--secondary-text-color, #727272);
  }
  .progress {
    height: 3px;
    margin: 8px 16px 0;
    background: var(--divider-color, rgba(0, 0, 0, 0.12));
    border-radius: 2px;
    overflow: hidden;
  }
  .progress-bar {
    height: 100%;
    background: var(--primary-color, #03a9f4);
    transition: width 0.2s;
  }
  .status,
  .message {
    margin: 0;
    padding: 8px 16px 12px;
    font-size: 0.875rem;
  }
  .status {
    color: var(--secondary-text-color, #727272);
  }
  .message {
    color: var(--error-color, #db4437);
  }
`;
