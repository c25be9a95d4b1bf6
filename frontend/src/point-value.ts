/**
 * The bubble that shows the interpolated value at a tapped surface point (surfaces mode): the
 * value in the user's unit, the room's name and a button for the room mean's more-info dialog.
 * The element keeps one `PointBubble` in its state and renders it with `renderPointBubble`.
 */
import { css, html, type TemplateResult } from 'lit';

import type { Vec3 } from './home.js';
import type { Translate } from './localize/localize.js';

export interface PointBubble {
  /** Where the bubble points: CSS pixels from the stage's top left. */
  x: number;
  y: number;
  /** The tapped point (bundle axes) and where the value is sampled for it. */
  point: Vec3;
  samplePoint: Vec3;
  room: string;
  roomName: string;
  /** The formatted value (e.g. `21.4 °C`), or a dash without one. */
  value: string;
  /** The room's mean entity for the Details button, if it has one. */
  entityId: string | undefined;
}

/** Half the bubble's width budget: it is kept this far from the stage's left and right edges. */
const EDGE_PX = 80;
/** Below this distance from the top the bubble opens below the point instead of above it. */
const TOP_ROOM_PX = 96;

export function renderPointBubble(
  bubble: PointBubble,
  stageWidth: number,
  onDetails: () => void,
  onClose: () => void,
  t: Translate,
): TemplateResult {
  const below = bubble.y < TOP_ROOM_PX;
  const left = Math.min(Math.max(bubble.x, EDGE_PX), Math.max(EDGE_PX, stageWidth - EDGE_PX));
  return html`<div
      class="point-marker"
      style="left: ${bubble.x.toFixed(1)}px; top: ${bubble.y.toFixed(1)}px"
    ></div>
    <div
      class="point-bubble ${below ? 'below' : 'above'}"
      role="dialog"
      aria-label=${t('card.bubble.label')}
      style="left: ${left.toFixed(1)}px; top: ${bubble.y.toFixed(1)}px"
      @pointerdown=${(event: Event) => {
        event.stopPropagation();
      }}
    >
      <div class="point-value">${bubble.value}</div>
      <div class="point-room">${bubble.roomName}</div>
      <div class="point-actions">
        ${
          bubble.entityId === undefined
            ? null
            : html`<button type="button" class="point-details" @click=${onDetails}>
                ${t('card.bubble.details')}
              </button>`
        }
        <button
          type="button"
          class="point-close"
          aria-label=${t('card.bubble.close')}
          @click=${onClose}
        >
          ×
        </button>
      </div>
    </div>`;
}

export const pointBubbleStyles = css`
  .point-marker {
    position: absolute;
    width: 10px;
    height: 10px;
    margin: -6px 0 0 -6px;
    border-radius: 50%;
    border: 2px solid var(--primary-text-color, #212121);
    background: var(--ha-card-background, var(--card-background-color, #fff));
    pointer-events: none;
  }
  .point-bubble {
    position: absolute;
    z-index: 1;
    min-width: 96px;
    max-width: 150px;
    padding: 8px 10px 6px;
    border-radius: 8px;
    border: 1px solid var(--divider-color, rgba(0, 0, 0, 0.12));
    color: var(--primary-text-color, #212121);
    background: var(--ha-card-background, var(--card-background-color, #fff));
    box-shadow: 0 2px 8px rgba(0, 0, 0, 0.3);
    font-size: 0.8125rem;
    line-height: 1.3;
    text-align: center;
    transform: translate(-50%, calc(-100% - 12px));
  }
  .point-bubble.below {
    transform: translate(-50%, 12px);
  }
  .point-value {
    font-size: 1.125rem;
    font-weight: 600;
  }
  .point-room {
    color: var(--secondary-text-color, #727272);
  }
  .point-actions {
    display: flex;
    justify-content: center;
    gap: 4px;
    margin-top: 4px;
  }
  .point-actions button {
    min-height: 32px;
    padding: 0 10px;
    border: none;
    border-radius: 16px;
    font: inherit;
    color: var(--primary-color, #03a9f4);
    background: transparent;
    cursor: pointer;
  }
  .point-actions button:hover,
  .point-actions button:focus-visible {
    background: var(--secondary-background-color, rgba(127, 127, 127, 0.15));
  }
  .point-actions .point-close {
    min-width: 32px;
    padding: 0;
    font-size: 1.125rem;
    color: var(--secondary-text-color, #727272);
  }
`;
