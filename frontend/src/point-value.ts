/**
 * The bubble that shows the interpolated value at a tapped surface point (surfaces mode): the
 * value in the user's unit, the room's name and a button for the room mean's more-info dialog.
 * The element keeps one `PointBubble` in its state and renders it with `renderPointBubble`.
 */
import { css, html, type TemplateResult } from 'lit';

import type { Vec3 } from './home.js';
import type { ScreenBox } from './screen-geometry.js';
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
  /** Where the bubble opens round the point (see `placeBubble`); unset: above it. */
  placement?: BubblePlacement;
}

/** The side of the point the bubble opens on, and the point its box is anchored at (CSS px). */
export interface BubblePlacement {
  side: BubbleSide;
  left: number;
  top: number;
  /** Whether no side keeps the bubble off its room's chip, so that chip is hidden meanwhile. */
  hidesChip: boolean;
}

export type BubbleSide = 'above' | 'below' | 'right' | 'left';

/** The bubble's size as laid out (at most; CSS px) and its distance from the point. */
export const BUBBLE_WIDTH_PX = 150;
export const BUBBLE_HEIGHT_PX = 96;
const BUBBLE_OFFSET_PX = 12;
/** The sides tried, in order of preference. */
const SIDES: readonly BubbleSide[] = ['above', 'below', 'right', 'left'];

/** The bubble's box for a side: its anchor point (as the styles translate it) and its box. */
export function bubbleBox(
  point: { x: number; y: number },
  side: BubbleSide,
  stage: { width: number; height: number },
): { left: number; top: number; box: ScreenBox } {
  const w = BUBBLE_WIDTH_PX;
  const h = BUBBLE_HEIGHT_PX;
  const gap = BUBBLE_OFFSET_PX;
  const clamp = (v: number, half: number, size: number): number =>
    Math.min(Math.max(v, half), Math.max(half, size - half));
  if (side === 'above' || side === 'below') {
    const left = clamp(point.x, w / 2, stage.width);
    const top = side === 'above' ? point.y - gap - h : point.y + gap;
    return {
      left,
      top: point.y,
      box: { left: left - w / 2, right: left + w / 2, top, bottom: top + h },
    };
  }
  const top = clamp(point.y, h / 2, stage.height);
  const left = side === 'right' ? point.x + gap : point.x - gap - w;
  return {
    left: point.x,
    top,
    box: { left, right: left + w, top: top - h / 2, bottom: top + h / 2 },
  };
}

const overlap = (a: ScreenBox, b: ScreenBox): boolean =>
  a.left < b.right && b.left < a.right && a.top < b.bottom && b.top < a.bottom;

/**
 * Where the bubble opens: on the first side (above, below, right, left) where it fits in the
 * stage and does not cover the chip of its own room, covering as few other chips as may be;
 * when every side covers that chip, on the side that fits best, with that chip hidden while the
 * bubble shows.
 */
export function placeBubble(
  point: { x: number; y: number },
  stage: { width: number; height: number },
  ownChip: ScreenBox | undefined,
  otherChips: readonly ScreenBox[],
): BubblePlacement {
  const options = SIDES.map((side, order) => {
    const { left, top, box } = bubbleBox(point, side, stage);
    const fits =
      box.left >= 0 && box.top >= 0 && box.right <= stage.width && box.bottom <= stage.height;
    const coversOwn = ownChip !== undefined && overlap(box, ownChip);
    const covered = otherChips.filter((chip) => overlap(box, chip)).length;
    return { side, left, top, order, fits, coversOwn, covered };
  });
  const rank = (o: (typeof options)[number]): number =>
    (o.coversOwn ? 1000 : 0) + (o.fits ? 0 : 100) + o.covered * 10 + o.order;
  const best = options.reduce((a, b) => (rank(b) < rank(a) ? b : a));
  return { side: best.side, left: best.left, top: best.top, hidesChip: best.coversOwn };
}

export function renderPointBubble(
  bubble: PointBubble,
  stageWidth: number,
  onDetails: () => void,
  onClose: () => void,
  t: Translate,
): TemplateResult {
  const placement =
    bubble.placement ??
    (() => {
      const { left, top } = bubbleBox(bubble, 'above', { width: stageWidth, height: Infinity });
      return { side: 'above', left, top, hidesChip: false } satisfies BubblePlacement;
    })();
  return html`<div
      class="point-marker"
      style="left: ${bubble.x.toFixed(1)}px; top: ${bubble.y.toFixed(1)}px"
    ></div>
    <div
      class="point-bubble ${placement.side}"
      role="dialog"
      aria-label=${t('card.bubble.label')}
      style="left: ${placement.left.toFixed(1)}px; top: ${placement.top.toFixed(1)}px"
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
    box-sizing: border-box;
    box-shadow: 0 2px 8px rgba(0, 0, 0, 0.3);
    font-size: 0.8125rem;
    line-height: 1.3;
    text-align: center;
    transform: translate(-50%, calc(-100% - 12px));
  }
  .point-bubble.below {
    transform: translate(-50%, 12px);
  }
  .point-bubble.right {
    transform: translate(12px, -50%);
  }
  .point-bubble.left {
    transform: translate(calc(-100% - 12px), -50%);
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
