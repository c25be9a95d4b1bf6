/**
 * The `roomcanvas-card` element: its config, its life in the page and its template (title, view
 * controls, legend, status). The 3D view is a `HomeScene` the element owns, loaded lazily
 * (scene-loader.ts) and drawn on demand (render-scheduler.ts), only while the card is on screen;
 * what it draws comes from scene-values.ts.
 */
import { LitElement, html, nothing, type PropertyValues, type TemplateResult } from 'lit';
import { property, query, state } from 'lit/decorators.js';

import { scaleSpecOf, type RangeKind } from '../colour-range.js';
import type { ScaleSpec } from '../colour-scale.js';
import {
  stubConfig,
  validateConfig,
  type ResolvedCardConfig,
  type RoomCanvasCardConfig,
} from '../config/card-config.js';
import { configElement } from '../config/load-editor.js';
import { CARD_TYPE } from '../const.js';
import { requestHome } from '../home-loader.js';
import { LocalizeController } from '../localize/localize-controller.js';
import { formatValue, unitOf, type HomeAnswer } from '../home.js';
import { renderPointBubble } from '../point-value.js';
import { defineElementOnce } from '../register.js';
import type { HomeScene, SceneTheme, SceneValues } from '../scene/home-scene.js';
import type { SunTracker } from '../sun-tracker.js';
import '../time-bar.js';
import type { HistoryView } from '../time-bar.js';
import { LiveTime, type ShownTime } from '../time/live-time.js';
import type { TimeController, TimeHost } from '../time/time-controller.js';
import type { GridOptions, HomeAssistant } from '../types.js';
import { supportsWebGL2 } from '../webgl.js';
import { cardSize, configuredRows, gridOptions, gridRowsOf } from './card-size.js';
import { cardElementStyles } from './card-styles.js';
import { hassChangeMatters, valuesShownIn } from './hass-gate.js';
import { renderLegend, renderShareLegend } from './legend.js';
import { LiveController } from './live-controller.js';
import { registerPicker } from './picker-entry.js';
import { PointerController } from './pointer-controller.js';
import { RangeKeeper, indoorValues } from './range-keeper.js';
import { RenderScheduler } from './render-scheduler.js';
import {
  homeKeyOf,
  loadScene,
  sceneKeyOf,
  volumeSettings,
  type LoadedScene,
} from './scene-loader.js';
import { sceneUpdate, sceneValues, shownRoomValues } from './scene-values.js';
import { controlBoxes, renderResetButton, renderSliceControl } from './stage-controls.js';
import {
  failureStatus,
  isFieldMode,
  renderHomeChoice,
  renderStatus,
  type FieldMode,
  type SceneStatus,
} from './status.js';
import { ViewsController } from './views-controller.js';

/** The heights (px) of the card and its view in live mode, kept while the bar is open below. */
interface LiveHeights {
  card: number;
  stage: number;
}

export class RoomCanvasCard extends LitElement {
  @property({ attribute: false }) hass: HomeAssistant | undefined;
  /** Where Home Assistant shows the card: `grid` in a sections view, `panel`; unset in masonry. */
  layout: string | undefined;

  @state() private config: ResolvedCardConfig | undefined;
  /** The card's texts in the user's language. */
  private readonly strings = new LocalizeController(this, () => this.hass);
  @state() private sceneStatus: SceneStatus = { kind: 'idle' };
  @state() private home: HomeAnswer | undefined;
  /** What the integration pushes: every value the card draws (see live.ts). */
  private readonly live = new LiveController(this, () => {
    void this.reloadIfHomeChanged();
  });
  /** The slice height set with the card's slider (m); undefined: the config's. */
  @state() private sliceHeight: number | undefined;
  /** Bumped when the time bar's state changes, so it renders again. */
  @state() private timeRevision = 0;

  @query('.stage') private stage!: HTMLDivElement | null;
  @query('ha-card') private frame!: HTMLElement | null;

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
    this.fitHistory();
  });

  private scene: HomeScene | undefined;
  /** Bumped whenever the scene is torn down, so a load that finishes late knows it is stale. */
  private sceneGeneration = 0;
  /** The config keys the scene is built from; a change of any of them rebuilds it. */
  private sceneKey = '';
  /** What the scene shows now. */
  private sceneValues: SceneValues | undefined;
  /** The theme colours last handed to the scene. */
  private themeKey = '';
  /** Whether the scene colours surfaces by interpolation (surfaces mode with atlases). */
  private surfacesShown = false;
  /** The colour scale's range, kept between updates so it moves only when it must. */
  private readonly colourRange = new RangeKeeper();
  /** The scene's label layout the bubble was last placed against. */
  private labelRevision = 0;

  private readonly requestRender = (): void => {
    this.renderScheduler.request();
  };

  private readonly renderScheduler: RenderScheduler = new RenderScheduler(this, {
    ready: () => this.scene !== undefined && this.sceneStatus.kind !== 'context-lost',
    draw: () => {
      const scene = this.scene;
      if (scene === undefined) return false;
      // While the history plays, every frame is a moving one (drawn without antialiasing).
      const more = scene.render(this.history?.playing !== true);
      // The chips were laid out anew (new values): the bubble keeps clear of its room's chip.
      if (scene.labelRevision !== this.labelRevision) {
        this.labelRevision = scene.labelRevision;
        this.pointer.placeBubble();
      }
      return more;
    },
    shown: () => {
      this.history?.wake();
    },
    resized: (width, height) => {
      if (this.scene?.resize(width, height) !== true) return false;
      // The bubble points at a place on the old picture.
      this.pointer.closeBubble();
      return true;
    },
    lost: () => {
      if (this.sceneStatus.kind === 'ready') this.sceneStatus = { kind: 'context-lost' };
    },
    restored: () => {
      if (this.sceneStatus.kind !== 'context-lost') return false;
      this.sceneStatus = { kind: 'ready' };
      this.scene?.contextRestored();
      return true;
    },
  });

  private readonly pointer = new PointerController(this, {
    scene: () => this.scene,
    readsPoints: () => this.surfacesShown,
    entityOf: (room) => {
      const quantity = this.config?.quantity;
      return quantity === undefined ? undefined : this.home?.rooms[room]?.[quantity];
    },
    roomName: (room) => this.home?.bundle.rooms.find((r) => r.id === room)?.name ?? room,
    format: (value) => {
      const unit = this.unit();
      return unit === undefined ? undefined : formatValue(value, unit, this.hass?.language ?? 'en');
    },
    requestRender: this.requestRender,
  });

  private readonly views = new ViewsController(this, {
    scene: () => this.scene,
    configured: () => this.config?.views ?? [],
    moving: this.pointer.closeBubble,
    requestRender: this.requestRender,
    t: this.strings.t,
  });

  /** What the time model tells the card. */
  private readonly timeHost: TimeHost = {
    timeChanged: () => {
      this.pushValues();
      this.updateSun();
    },
    stateChanged: () => {
      this.timeRevision += 1;
      // Playback draws its frames the cheap way; once it stops, the still frame follows.
      if (this.history?.playing !== true && this.scene?.antialiased === false) {
        this.requestRender();
      }
    },
    canAnimate: () => this.renderScheduler.canDraw(),
  };
  /** Live only, until History is first opened and its chunk loaded. */
  private readonly liveTime = new LiveTime(() => {
    void this.openHistory();
  });
  /** Live or history, the shown time and playback, the history fetched (see time/); lazy. */
  private history: TimeController | undefined;
  /** The time bar's lazy chunk: its history part and the history model. */
  @state() private historyView: HistoryView | undefined;
  private historyLoad: Promise<HistoryView> | undefined;
  /** Moves the sun with the shown time, at the home's location (comes with the scene). */
  private sunTracker: SunTracker | undefined;

  /** The time model: the history model once loaded, else live. */
  private get time(): ShownTime {
    return this.history ?? this.liveTime;
  }

  /** Called by Home Assistant with the card's YAML; throws to show an error card instead. */
  setConfig(config: RoomCanvasCardConfig): void {
    this.config = validateConfig(config);
    this.configuredRows = configuredRows(config);
    this.history?.configure(this.config);
  }

  /** Height in masonry dashboards, in units of about 50 px (more with the history bar open). */
  getCardSize(): number {
    return cardSize(this.extraHeight);
  }

  /**
   * Size in sections dashboards (12 columns make the full section width); with the history bar
   * open, rows are added for its height, so the view keeps its height.
   */
  getGridOptions(): GridOptions {
    return gridOptions(this.extraHeight, this.configuredRows, gridRowsOf(getComputedStyle(this)));
  }

  static getStubConfig(): RoomCanvasCardConfig {
    return stubConfig();
  }

  /** The visual editor, in its own lazy chunk. */
  static async getConfigElement(): Promise<HTMLElement> {
    return configElement();
  }

  override connectedCallback(): void {
    super.connectedCallback();
    // Back in the page after a disconnect: the next update starts a new scene.
    if (this.sceneStatus.kind === 'idle') this.requestUpdate();
  }

  override disconnectedCallback(): void {
    super.disconnectedCallback();
    this.barObserver.disconnect();
    this.watchedBar = null;
    this.sunTracker?.stop();
    this.teardownScene();
  }

  /**
   * A new `hass` comes with every state change in the home; the card draws what the integration
   * pushes, so it updates only when what it reads of `hass` changed (see hass-gate.ts).
   */
  protected override shouldUpdate(changed: PropertyValues<this>): boolean {
    if (changed.size !== 1 || !changed.has('hass')) return true;
    return hassChangeMatters(changed.get('hass'), this.hass);
  }

  protected override willUpdate(): void {
    // Opening the bar below the view: the view keeps the height it has now.
    if (!this.barBelow()) this.liveHeights = undefined;
    else if (this.liveHeights === undefined) {
      const stage = this.stage?.clientHeight ?? 0;
      const card = this.frame?.clientHeight ?? 0;
      if (stage > 0 && card > 0) this.liveHeights = { card, stage };
    }
  }

  protected override updated(changed: PropertyValues<this>): void {
    this.fitHistory();
    if (this.config === undefined || this.hass === undefined || !this.isConnected) return;
    const key = sceneKeyOf(this.config);
    if (this.sceneStatus.kind !== 'idle' && key !== this.sceneKey) {
      this.teardownScene();
    }
    if (this.sceneStatus.kind === 'idle') {
      this.sceneKey = key;
      void this.startScene();
      return;
    }
    if (this.home !== undefined) {
      this.history?.setContext(this.hass, this.home.entry_id, this.config.quantity, this.unit());
    }
    // Home Assistant keeps one connection; a new one (a new `hass` altogether) subscribes anew.
    this.live.follow(this.hass.connection);
    const previousHass = changed.get('hass');
    if (changed.has('hass') && previousHass?.themes !== this.hass.themes) this.applyTheme();
    const keys = changed as Map<string, unknown>;
    // The values come from the integration (`live`); a new `hass` matters for them only when
    // they are shown in another language or unit.
    const shownAnew =
      changed.has('hass') && valuesShownIn(this.hass) !== valuesShownIn(previousHass);
    if (keys.has('live') || keys.has('config') || shownAnew) this.pushValues();
  }

  protected override render(): TemplateResult {
    const config = this.config;
    const ready = this.sceneStatus.kind === 'ready';
    const bubble = this.pointer.bubble;
    const t = this.strings.t;
    return html`
      <ha-card>
        ${config?.title ? html`<h1 class="title">${config.title}</h1>` : nothing}
        <div class="stage">
          ${renderHomeChoice(this.sceneStatus, t)}
          ${ready ? renderResetButton(this.onResetView, t) : nothing}
          ${
            ready && config?.mode === 'slice' && this.surfacesShown
              ? renderSliceControl(this.sliceHeight ?? config.slice_height, this.onSliceHeight, t)
              : nothing
          }
          ${this.time.mode === 'live' ? this.renderTimeBar(true) : nothing}
          ${ready ? this.views.render() : nothing}
          ${
            ready && bubble !== undefined
              ? renderPointBubble(
                  bubble,
                  this.stage?.clientWidth ?? 0,
                  this.pointer.showDetails,
                  this.pointer.closeBubble,
                  t,
                )
              : nothing
          }
        </div>
        ${this.renderLegend()} ${this.time.mode === 'live' ? nothing : this.renderTimeBar(false)}
        ${renderStatus(this.sceneStatus, this.fieldFallback(), t)}
      </ha-card>
    `;
  }

  /** Whether the time bar is open under the view (history mode). */
  private barBelow(): boolean {
    return (
      this.config?.time_bar === true &&
      this.sceneStatus.kind === 'ready' &&
      this.time.mode === 'history'
    );
  }

  /**
   * Measures what the card needs on top of its live height with the history bar open and, in a
   * sections grid, asks for the rows when they change: Home Assistant's sections read
   * `getGridOptions()` again on a `card-updated` event. Masonry columns just grow with the card
   * (that event would make the masonry view rebuild its columns, moving the card and so losing
   * its 3D view), and they read `getCardSize()` when they are laid out again.
   */
  private fitHistory(): void {
    const { frame, stage, liveHeights: live } = this;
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
    const { rows } = this.getGridOptions();
    if (rows === this.askedRows) return;
    this.askedRows = rows;
    if (this.layout === 'grid') {
      this.dispatchEvent(new Event('card-updated', { bubbles: true, composed: true }));
    }
  }

  /** The field mode that shows the room means instead, its bundle lacking the atlases. */
  private fieldFallback(): FieldMode | undefined {
    const mode = this.config?.mode;
    return mode !== undefined && isFieldMode(mode) && !this.surfacesShown ? mode : undefined;
  }

  private readonly onSliceHeight = (height: number): void => {
    this.sliceHeight = height;
    if (this.scene?.setSliceHeight(height)) this.requestRender();
  };

  /** The unit the values are shown in. */
  private unit(): string | undefined {
    const { config, hass } = this;
    return config === undefined || hass === undefined ? undefined : unitOf(config.quantity, hass);
  }

  /** The colour scale in force: the config's, its range spanning the indoor values shown. */
  private scaleSpec(): { spec: ScaleSpec; unit: string; kind: RangeKind } | undefined {
    const { config, home } = this;
    const unit = this.unit();
    if (config === undefined || unit === undefined) return undefined;
    const values =
      home === undefined ? [] : indoorValues(home, config.quantity, this.live.values, this.time);
    const range = this.colourRange.update(config, config.quantity, unit, values);
    return { spec: scaleSpecOf(config, range), unit, kind: range.kind };
  }

  /** The time bar: live, a small overlay in the view's corner; in history, a bar under it. */
  private renderTimeBar(overlay: boolean): TemplateResult | typeof nothing {
    if (this.config?.time_bar !== true || this.sceneStatus.kind !== 'ready') return nothing;
    return html`<roomcanvas-time-bar
      ?overlay=${overlay}
      .controller=${this.time}
      .view=${this.historyView}
      .hass=${this.hass}
      .revision=${this.timeRevision}
      .unit=${this.unit() ?? ''}
    ></roomcanvas-time-bar>`;
  }

  /**
   * Opens History: loads the time bar's lazy chunk the first time (its history part and the
   * history model), then turns the model to history mode.
   */
  private async openHistory(): Promise<void> {
    const history = this.history ?? (await this.loadHistory());
    // The config may have turned the bar off while the chunk loaded.
    if (history !== undefined && this.config?.time_bar === true) history.setMode('history');
  }

  /** The history model from the time bar's lazy chunk; a failed load is tried again later. */
  private async loadHistory(): Promise<TimeController | undefined> {
    this.historyLoad ??= import('../time/history-bar.js');
    let view: HistoryView;
    try {
      view = await this.historyLoad;
    } catch {
      this.historyLoad = undefined;
      return undefined;
    }
    // Clicked twice while it loaded: one model.
    if (this.history !== undefined) return this.history;
    const history = new view.TimeController(this.timeHost);
    this.addController(history);
    if (this.config !== undefined) history.configure(this.config);
    const { hass, home, config } = this;
    if (hass !== undefined && home !== undefined && config !== undefined) {
      history.setContext(hass, home.entry_id, config.quantity, this.unit());
    }
    this.history = history;
    this.historyView = view;
    return history;
  }

  private renderLegend(): TemplateResult | typeof nothing {
    const config = this.config;
    const home = this.home;
    const scale = this.scaleSpec();
    if (config === undefined || home === undefined || scale === undefined) return nothing;
    if (config.mode === 'plain' || this.sceneStatus.kind !== 'ready') return nothing;
    const language = this.hass?.language ?? 'en';
    if (this.time.mode === 'history' && this.time.threshold.enabled) {
      // The threshold view colours shares of the time, not values.
      return renderShareLegend(this.time.threshold, scale.unit, language, this.strings.t);
    }
    const live = this.live.values;
    const values = Object.values(shownRoomValues(home, config.quantity, live, this.time));
    return renderLegend(config.quantity, scale, values, language, this.strings.t);
  }

  private async startScene(): Promise<void> {
    const hass = this.hass;
    const config = this.config;
    if (hass === undefined || config === undefined) return;
    if (!supportsWebGL2()) {
      this.sceneStatus = { kind: 'no-webgl2' };
      return;
    }
    this.sceneStatus = { kind: 'loading', loaded: 0, total: 0 };
    const generation = this.sceneGeneration;
    const current = (): boolean => generation === this.sceneGeneration;
    let loaded: LoadedScene | undefined;
    try {
      loaded = await loadScene(
        hass,
        config,
        {
          sliceHeight: this.sliceHeight ?? config.slice_height,
          volume: volumeSettings(config, this.scaleSpec()?.spec),
        },
        {
          current,
          home: (home) => {
            // The values come while the files load: the first frame is coloured.
            this.live.start(hass.connection, home.entry_id);
          },
          progress: (done, total) => {
            // Other files may still stream in after one failed: never overwrite the failure.
            if (current() && this.sceneStatus.kind === 'loading') {
              this.sceneStatus = { kind: 'loading', loaded: done, total };
            }
          },
        },
      );
    } catch (error) {
      if (!current()) return;
      this.sceneStatus = failureStatus(error);
      return;
    }
    if (loaded === undefined) return;
    const { scene, home } = loaded;
    this.home = home;
    this.surfacesShown = loaded.surfaces;
    this.scene = scene;
    this.stage?.prepend(scene.canvas);
    this.pointer.attach(scene.canvas);
    // The chips keep clear of the buttons over the view (read when they are laid out).
    scene.labelObstacles = () => (this.stage === null ? [] : controlBoxes(this.stage));
    scene.onAsyncChange = () => {
      this.requestRender();
    };
    scene.enableControls(() => {
      // The bubble points at a place on the screen: moving the camera closes it.
      this.pointer.closeBubble();
      this.requestRender();
    });
    this.views.open(home.entry_id);
    const initial = config.views.find((view) => view.name === config.view);
    if (initial !== undefined) scene.setView(initial, false);
    if (this.stage !== null) this.renderScheduler.observe(this.stage, scene.canvas);
    this.applyTheme();
    this.sceneValues = undefined;
    this.pushValues();
    this.sunTracker = loaded.sun;
    this.sunTracker.start(() => {
      if (this.time.mode !== 'live') return;
      this.updateSun();
      // The bar's clock.
      this.timeRevision += 1;
    });
    this.updateSun();
    this.sceneStatus = { kind: 'ready' };
  }

  /**
   * After the entry reloaded (new options, a rebuilt bundle): draws the home again when what the
   * scene is built from changed (the bundle's files, the window rule, the weighting power).
   */
  private async reloadIfHomeChanged(): Promise<void> {
    const hass = this.hass;
    const shown = this.home;
    if (hass === undefined || shown === undefined) return;
    try {
      const home = await requestHome(hass, this.config?.entry);
      if (this.home === shown && homeKeyOf(home) !== homeKeyOf(shown)) {
        this.teardownScene();
        this.requestUpdate();
      }
    } catch {
      // The home is not back yet: the next values after a reload ask again.
    }
  }

  /** Frees the scene and its GPU resources; the next update starts a new one. */
  private teardownScene(): void {
    this.sceneGeneration += 1;
    this.renderScheduler.reset();
    this.pointer.detach();
    this.views.close();
    const scene = this.scene;
    if (scene !== undefined) {
      scene.canvas.remove();
      scene.dispose();
      this.scene = undefined;
    }
    this.sceneValues = undefined;
    this.sunTracker?.stop();
    this.sunTracker = undefined;
    this.surfacesShown = false;
    this.themeKey = '';
    this.home = undefined;
    this.live.stop();
    this.sceneStatus = { kind: 'idle' };
  }

  /** Computes what the scene shows and hands over what changed. */
  private pushValues(): void {
    const { scene, home, config, hass } = this;
    const scale = this.scaleSpec();
    if (scene === undefined || home === undefined || config === undefined || hass === undefined)
      return;
    if (scale === undefined) return;
    const next = sceneValues({
      home,
      mode: config.mode,
      quantity: config.quantity,
      scale,
      language: hass.language,
      surfaces: this.surfacesShown,
      live: this.live.values,
      time: this.time,
    });
    let settingsChanged = false;
    const volume = volumeSettings(config, scale.spec);
    if (volume !== undefined && scene.setVolumeSettings(volume)) settingsChanged = true;
    if (scene.setSliceHeight(this.sliceHeight ?? config.slice_height)) settingsChanged = true;
    if (settingsChanged) this.requestRender();
    const update = sceneUpdate(this.sceneValues, next);
    this.sceneValues = next;
    if (scene.update(update)) this.requestRender();
    this.pointer.refreshBubble();
  }

  private readonly onResetView = (): void => {
    this.pointer.closeBubble();
    // Back to the card's initial view: the configured `view`, else the framing of the home.
    const initial = this.config?.views.find((view) => view.name === this.config?.view);
    const due =
      initial === undefined ? this.scene?.resetView() : this.scene?.setView(initial, true);
    if (due === true) this.requestRender();
  };

  /** Reads the theme's colours as the browser resolved them and hands them to the scene. */
  private applyTheme(): void {
    const stage = this.stage;
    if (this.scene === undefined || stage === null) return;
    const style = getComputedStyle(stage);
    const theme: SceneTheme = { background: style.backgroundColor, foreground: style.color };
    const key = `${theme.background}|${theme.foreground}`;
    if (key === this.themeKey) return;
    this.themeKey = key;
    if (this.scene.setTheme(theme)) {
      // Labels are drawn in the theme's colours: hand them over again.
      this.sceneValues = undefined;
      this.pushValues();
      this.requestRender();
    }
  }

  /** Puts the sun where it stands at the shown time (live: now; checked once a minute). */
  private updateSun(): void {
    const scene = this.scene;
    const location = this.home?.bundle.location;
    if (scene === undefined || location === undefined || this.sunTracker === undefined) return;
    if (this.sunTracker.update(scene, location, this.time.shownTimeMs())) {
      this.requestRender();
    }
  }

  static override styles = cardElementStyles;
}

declare global {
  interface HTMLElementTagNameMap {
    'roomcanvas-card': RoomCanvasCard;
  }
}

void defineElementOnce(CARD_TYPE, RoomCanvasCard);
registerPicker();
