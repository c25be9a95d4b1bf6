/**
 * How the card makes room for the history bar under its view: the view keeps the height it had
 * live, and the card asks for what the bar takes on top (rows of a sections grid, or a larger
 * masonry size). A Lit controller: it stops watching the bar when the card leaves the page.
 */
import type { ReactiveController, ReactiveElement } from 'lit';

import type { RoomCanvasCardConfig } from '../config/card-config.js';
import type { GridOptions } from '../types.js';
import { cardSize, configuredRows, gridOptions, gridRowsOf } from './card-size.js';

/** The heights (px) of the card and its view in live mode, kept while the bar is open below. */
interface LiveHeights {
  card: number;
  stage: number;
}

/** What the controller needs of the card. */
export interface HistoryFitHost extends ReactiveElement {
  /** Where Home Assistant shows the card: `grid` in a sections view. */
  readonly layout: string | undefined;
}

/** The card's frame (`ha-card`) and its view (`.stage`), when rendered. */
export interface CardParts {
  frame: HTMLElement | null;
  stage: HTMLElement | null;
}

export class HistoryFit implements ReactiveController {
  /** The live heights while the time bar is open in history mode (the view keeps its height). */
  private liveHeights: LiveHeights | undefined;
  /** The height (px) the card needs on top of its live size: the history bar's, or 0. */
  private extraHeight = 0;
  /** The rows last asked of a sections grid, to tell it only when they change. */
  private askedRows = gridOptions(0, undefined).rows;
  /** The rows the dashboard's config gives the card (`grid_options.rows`), if any. */
  private configuredRows: number | undefined;
  /** The history bar, whose height is watched (it wraps anew with a new row or width). */
  private watchedBar: Element | null = null;
  private readonly barObserver = new ResizeObserver(() => {
    this.fit();
  });

  constructor(
    private readonly host: HistoryFitHost,
    private readonly parts: () => CardParts,
  ) {
    host.addController(this);
  }

  hostDisconnected(): void {
    this.barObserver.disconnect();
    this.watchedBar = null;
  }

  /** The card's new YAML: the rows it gives the card. */
  configure(config: RoomCanvasCardConfig): void {
    this.configuredRows = configuredRows(config);
  }

  /** Height in masonry dashboards, in units of about 50 px (more with the history bar open). */
  cardSize(): number {
    return cardSize(this.extraHeight);
  }

  /** Size in sections dashboards; with the history bar open, rows are added for its height. */
  gridOptions(): GridOptions {
    return gridOptions(
      this.extraHeight,
      this.configuredRows,
      gridRowsOf(getComputedStyle(this.host)),
    );
  }

  /** Before an update: opening the bar below the view, the view keeps the height it has now. */
  keepLiveHeights(barBelow: boolean): void {
    if (!barBelow) this.liveHeights = undefined;
    else if (this.liveHeights === undefined) {
      const { frame, stage } = this.parts();
      const stageHeight = stage?.clientHeight ?? 0;
      const cardHeight = frame?.clientHeight ?? 0;
      if (stageHeight > 0 && cardHeight > 0) {
        this.liveHeights = { card: cardHeight, stage: stageHeight };
      }
    }
  }

  /**
   * Measures what the card needs on top of its live height with the history bar open and, in a
   * sections grid, asks for the rows when they change: Home Assistant's sections read
   * `getGridOptions()` again on a `card-updated` event. Masonry columns just grow with the card
   * (that event would make the masonry view rebuild its columns, moving the card and so losing
   * its 3D view), and they read `getCardSize()` when they are laid out again.
   */
  fit(): void {
    const { frame, stage } = this.parts();
    const live = this.liveHeights;
    if (frame === null || stage === null) return;
    stage.classList.toggle('kept', live !== undefined);
    stage.style.height = live === undefined ? '' : `${String(live.stage)}px`;
    const bar = frame.querySelector(':scope > roomcanvas-time-bar');
    if (bar !== this.watchedBar) {
      if (this.watchedBar !== null) this.barObserver.unobserve(this.watchedBar);
      if (bar !== null) this.barObserver.observe(bar);
      this.watchedBar = bar;
    }
    // What the parts under the view take now, on top of what they took in live mode.
    let extra = 0;
    if (live !== undefined) {
      extra = live.stage - live.card;
      for (const part of frame.children) {
        if (part === stage || !(part instanceof HTMLElement)) continue;
        const style = getComputedStyle(part);
        extra += part.offsetHeight + parseFloat(style.marginTop) + parseFloat(style.marginBottom);
      }
      extra = Math.max(0, Math.ceil(extra));
    }
    if (extra === this.extraHeight) return;
    this.extraHeight = extra;
    const { rows } = this.gridOptions();
    if (rows === this.askedRows) return;
    this.askedRows = rows;
    if (this.host.layout === 'grid') {
      this.host.dispatchEvent(new Event('card-updated', { bubbles: true, composed: true }));
    }
  }
}
