/**
 * The `roomcanvas-card` element: its config, its life in the page and its template (title, view
 * controls, legend, status). The 3D view is a `HomeScene` the element owns, loaded lazily
 * (scene-loader.ts) and drawn on demand (render-scheduler.ts), only while the card is on screen;
 * what it draws comes from scene-feed.ts. Room for the history bar: history-fit.ts; the time
 * model, live then history: card-time.ts.
 */
import { LitElement, html, nothing, type PropertyValues, type TemplateResult } from 'lit';
import { property, query, state } from 'lit/decorators.js';

import {
  stubConfig,
  validateConfig,
  type ResolvedCardConfig,
  type RoomCanvasCardConfig,
} from '../config/card-config.js';
import { configElement } from '../config/load-editor.js';
import { CARD_TYPE } from '../const.js';
import { LocalizeController } from '../localize/localize-controller.js';
import { formatValue, unitOf, type HomeAnswer } from '../home.js';
import { renderPointBubble } from '../point-value.js';
import { defineElementOnce } from '../register.js';
import type { HomeScene } from '../scene/home-scene.js';
import '../time-bar.js';
import type { ShownTime } from '../time/live-time.js';
import type { TimeController, TimeHost } from '../time/time-controller.js';
import type { GridOptions, HomeAssistant } from '../types.js';
import { supportsWebGL2 } from '../webgl.js';
import { cardElementStyles } from './card-styles.js';
import { hassChangeMatters, valuesShownIn } from './hass-gate.js';
import { CardTime } from './card-time.js';
import { HistoryFit } from './history-fit.js';
import { LiveController } from './live-controller.js';
import { registerPicker } from './picker-entry.js';
import { PointerController } from './pointer-controller.js';
import { RenderScheduler } from './render-scheduler.js';
import {
  homeChanged,
  loadScene,
  sceneKeyOf,
  volumeSettings,
  type LoadedScene,
} from './scene-loader.js';
import type { FeedSource, SceneFeed } from './scene-feed.js';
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

  /** Room for the history bar under the view. */
  private readonly historyFit = new HistoryFit(this, () => ({
    frame: this.frame,
    stage: this.stage,
  }));

  private scene: HomeScene | undefined;
  /** Bumped whenever the scene is torn down, so a load that finishes late knows it is stale. */
  private sceneGeneration = 0;
  /** The config keys the scene is built from; a change of any of them rebuilds it. */
  private sceneKey = '';
  /** Whether the scene colours surfaces by interpolation (surfaces mode with atlases). */
  private surfacesShown = false;
  /** The values, scale and theme handed to the scene, and the legend (in the scene's chunk). */
  private feed: SceneFeed | undefined;
  private readonly feedSource: FeedSource = {
    scene: () => this.scene,
    home: () => this.home,
    config: () => this.config,
    hass: () => this.hass,
    live: () => this.live.values,
    time: () => this.time,
    surfaces: () => this.surfacesShown,
    sliceHeight: () => this.sliceHeight,
    stage: () => this.stage,
    requestRender: () => {
      this.requestRender();
    },
    changed: () => {
      this.pointer.refreshBubble();
    },
  };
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
      this.feed?.push();
      this.feed?.updateSun();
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
  /** The time model: live, then history once opened (its chunk loaded then). */
  private readonly times = new CardTime(this, this.timeHost, () => ({
    config: this.config,
    hass: this.hass,
    home: this.home,
    unit: this.unit(),
  }));

  /** The time model: the history model once loaded, else live. */
  private get time(): ShownTime {
    return this.times.time;
  }

  /** The history model, once History was opened. */
  private get history(): TimeController | undefined {
    return this.times.history;
  }

  /** Called by Home Assistant with the card's YAML; throws to show an error card instead. */
  setConfig(config: RoomCanvasCardConfig): void {
    this.config = validateConfig(config);
    this.historyFit.configure(config);
    this.history?.configure(this.config);
  }

  /** Height in masonry dashboards, in units of about 50 px (more with the history bar open). */
  getCardSize(): number {
    return this.historyFit.cardSize();
  }

  /**
   * Size in sections dashboards (12 columns make the full section width); with the history bar
   * open, rows are added for its height, so the view keeps its height.
   */
  getGridOptions(): GridOptions {
    return this.historyFit.gridOptions();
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
    this.historyFit.keepLiveHeights(this.barBelow());
  }

  protected override updated(changed: PropertyValues<this>): void {
    this.historyFit.fit();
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
    if (changed.has('hass') && previousHass?.themes !== this.hass.themes) this.feed?.applyTheme();
    const keys = changed as Map<string, unknown>;
    // The values come from the integration (`live`); a new `hass` matters for them only when
    // they are shown in another language or unit.
    const shownAnew =
      changed.has('hass') && valuesShownIn(this.hass) !== valuesShownIn(previousHass);
    if (keys.has('live') || keys.has('config') || shownAnew) this.feed?.push();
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
        ${ready ? (this.feed?.legend(t) ?? nothing) : nothing}
        ${this.time.mode === 'live' ? nothing : this.renderTimeBar(false)}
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

  /** The time bar: live, a small overlay in the view's corner; in history, a bar under it. */
  private renderTimeBar(overlay: boolean): TemplateResult | typeof nothing {
    if (this.config?.time_bar !== true || this.sceneStatus.kind !== 'ready') return nothing;
    return html`<roomcanvas-time-bar
      ?overlay=${overlay}
      .controller=${this.time}
      .view=${this.times.view}
      .hass=${this.hass}
      .revision=${this.timeRevision}
      .unit=${this.unit() ?? ''}
    ></roomcanvas-time-bar>`;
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
        (chunk) => {
          this.feed ??= new chunk.SceneFeed(this.feedSource);
          const volume = volumeSettings(config, this.feed.scaleSpec()?.spec);
          return { sliceHeight: this.sliceHeight ?? config.slice_height, volume };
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
    this.feed?.reset();
    this.feed?.applyTheme();
    this.feed?.push();
    this.feed?.startSun(() => {
      // The bar's clock.
      this.timeRevision += 1;
    });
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
    if ((await homeChanged(hass, this.config?.entry, shown)) && this.home === shown) {
      this.teardownScene();
      this.requestUpdate();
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
    this.feed?.reset();
    this.surfacesShown = false;
    this.home = undefined;
    this.live.stop();
    this.sceneStatus = { kind: 'idle' };
  }

  private readonly onResetView = (): void => {
    this.pointer.closeBubble();
    // Back to the card's initial view: the configured `view`, else the framing of the home.
    const initial = this.config?.views.find((view) => view.name === this.config?.view);
    const due =
      initial === undefined ? this.scene?.resetView() : this.scene?.setView(initial, true);
    if (due === true) this.requestRender();
  };

  static override styles = cardElementStyles;
}

declare global {
  interface HTMLElementTagNameMap {
    'roomcanvas-card': RoomCanvasCard;
  }
}

void defineElementOnce(CARD_TYPE, RoomCanvasCard);
registerPicker();
