/**
 * The card's time model: live only (live-time.ts) until History is first opened, then the
 * history model from the time bar's lazy chunk (its history part and time-controller.ts). A
 * failed load of that chunk is tried again the next time History is opened.
 */
import type { ReactiveElement } from 'lit';

import type { ResolvedCardConfig } from '../config/card-config.js';
import type { HomeAnswer } from '../home.js';
import type { HistoryView } from '../time-bar.js';
import { LiveTime, type ShownTime } from '../time/live-time.js';
import type { TimeController, TimeHost } from '../time/time-controller.js';
import type { HomeAssistant } from '../types.js';

/** What the history model is told of the card when it is created. */
export interface TimeContext {
  config: ResolvedCardConfig | undefined;
  hass: HomeAssistant | undefined;
  home: HomeAnswer | undefined;
  unit: string | undefined;
}

export class CardTime {
  /** Live or history, the shown time and playback, the history fetched (see time/); lazy. */
  history: TimeController | undefined;
  /** The time bar's lazy chunk, once loaded: its history part and the history model. */
  view: HistoryView | undefined;
  /** Live only, until History is first opened and its chunk loaded. */
  private readonly liveTime = new LiveTime(() => {
    void this.openHistory();
  });
  private load: Promise<HistoryView> | undefined;

  constructor(
    private readonly host: ReactiveElement,
    private readonly timeHost: TimeHost,
    private readonly context: () => TimeContext,
  ) {}

  /** The time model: the history model once loaded, else live. */
  get time(): ShownTime {
    return this.history ?? this.liveTime;
  }

  /**
   * Opens History: loads the time bar's lazy chunk the first time (its history part and the
   * history model), then turns the model to history mode.
   */
  async openHistory(): Promise<void> {
    const history = this.history ?? (await this.loadHistory());
    // The config may have turned the bar off while the chunk loaded.
    if (history !== undefined && this.context().config?.time_bar === true) {
      history.setMode('history');
    }
  }

  /** The history model from the time bar's lazy chunk; a failed load is tried again later. */
  private async loadHistory(): Promise<TimeController | undefined> {
    this.load ??= import('../time/history-bar.js');
    let view: HistoryView;
    try {
      view = await this.load;
    } catch {
      this.load = undefined;
      return undefined;
    }
    // Clicked twice while it loaded: one model.
    if (this.history !== undefined) return this.history;
    const history = new view.TimeController(this.timeHost);
    this.host.addController(history);
    const { config, hass, home, unit } = this.context();
    if (config !== undefined) history.configure(config);
    if (hass !== undefined && home !== undefined && config !== undefined) {
      history.setContext(hass, home.entry_id, config.quantity, unit);
    }
    this.history = history;
    this.view = view;
    this.host.requestUpdate();
    return history;
  }
}
