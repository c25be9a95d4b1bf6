/**
 * The `roomcanvas-card` element: its config, its life in the page and its template (title, view
 * controls, legend, status). The 3D view is a `HomeScene` the element owns, loaded lazily
 * (scene-loader.ts) and drawn on demand (render-scheduler.ts), only while the card is on screen;
 * what it draws comes from scene-values.ts.
 */
import { LitElement, html, nothing, type PropertyValues, type TemplateResult } from 'lit';
import { property, query, state } from 'lit/decorators.js';

import { resolveScale, type ScaleSpec } from '../colour-scale.js';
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
import { SunTracker } from '../sun-tracker.js';
import '../time-bar.js';
import { TimeController } from '../time/time-controller.js';
import type { GridOptions, HomeAssistant } from '../types.js';
import { supportsWebGL2 } from '../webgl.js';
import { cardElementStyles } from './card-styles.js';
import { hassChangeMatters, valuesShownIn } from './hass-gate.js';
import { renderLegend } from './legend.js';
import { LiveController } from './live-controller.js';
import { registerPicker } from './picker-entry.js';
import { PointerController } from './pointer-controller.js';
import { RenderScheduler } from './render-scheduler.js';
import {
  homeKeyOf,
  loadScene,
  sceneKeyOf,
  volumeSettings,
  type LoadedScene,
} from './scene-loader.js';
import { sceneUpdate, sceneValues, shownRoomValues } from './scene-values.js';
import { renderResetButton, renderSliceControl } from './stage-controls.js';
import { isFieldMode, renderStatus, type FieldMode, type SceneStatus } from './status.js';
import { ViewsController } from './views-controller.js';

export class RoomCanvasCard extends LitElement {
  @property({ attribute: false }) hass: HomeAssistant | undefined;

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

  private readonly requestRender = (): void => {
    this.renderScheduler.request();
  };

  private readonly renderScheduler: RenderScheduler = new RenderScheduler(this, {
    ready: () => this.scene !== undefined && this.sceneStatus.kind !== 'context-lost',
    // While the history plays, every frame is a moving one (drawn without antialiasing).
    draw: (): boolean => this.scene?.render(!this.time.playing) ?? false,
    shown: () => {
      this.time.wake();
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
      const unit = this.scaleSpec()?.unit;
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

  /** Live or history, the shown time and playback, the history fetched (see time/). */
  private readonly time: TimeController = new TimeController({
    timeChanged: () => {
      this.pushValues();
      this.updateSun();
    },
    stateChanged: () => {
      this.timeRevision += 1;
      // Playback draws its frames the cheap way; once it stops, the still frame follows.
      if (!this.time.playing && this.scene?.antialiased === false) this.requestRender();
    },
    canAnimate: () => this.renderScheduler.canDraw(),
  });
  /** Moves the sun with the shown time, at the home's location. */
  private readonly sunTracker = new SunTracker();

  constructor() {
    super();
    this.addController(this.time);
  }

  /** Called by Home Assistant with the card's YAML; throws to show an error card instead. */
  setConfig(config: RoomCanvasCardConfig): void {
    this.config = validateConfig(config);
    this.time.configure(this.config);
  }

  /** Height in masonry dashboards, in units of about 50 px. */
  getCardSize(): number {
    return 6;
  }

  /** Size in sections dashboards (12 columns make the full section width). */
  getGridOptions(): GridOptions {
    return { columns: 12, rows: 6, min_columns: 6, min_rows: 4 };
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
    this.sunTracker.stop();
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

  protected override updated(changed: PropertyValues<this>): void {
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
      this.time.setContext(this.hass, this.home.entry_id, this.config.quantity);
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

  /** The field mode that shows the room means instead, its bundle lacking the atlases. */
  private fieldFallback(): FieldMode | undefined {
    const mode = this.config?.mode;
    return mode !== undefined && isFieldMode(mode) && !this.surfacesShown ? mode : undefined;
  }

  private readonly onSliceHeight = (height: number): void => {
    this.sliceHeight = height;
    if (this.scene?.setSliceHeight(height)) this.requestRender();
  };

  private scaleSpec(): { spec: ScaleSpec; unit: string } | undefined {
    if (this.config === undefined || this.hass === undefined) return undefined;
    const unit = unitOf(this.config.quantity, this.hass);
    return { spec: resolveScale(this.config, this.config.quantity, unit), unit };
  }

  /** The time bar: live, a small overlay in the view's corner; in history, a bar under it. */
  private renderTimeBar(overlay: boolean): TemplateResult | typeof nothing {
    if (this.config?.time_bar !== true || this.sceneStatus.kind !== 'ready') return nothing;
    return html`<roomcanvas-time-bar
      ?overlay=${overlay}
      .controller=${this.time}
      .hass=${this.hass}
      .revision=${this.timeRevision}
      .unit=${this.scaleSpec()?.unit ?? ''}
    ></roomcanvas-time-bar>`;
  }

  private renderLegend(): TemplateResult | typeof nothing {
    const config = this.config;
    const home = this.home;
    const scale = this.scaleSpec();
    if (config === undefined || home === undefined || scale === undefined) return nothing;
    if (config.mode === 'plain' || this.sceneStatus.kind !== 'ready') return nothing;
    const live = this.live.values;
    const values = Object.values(shownRoomValues(home, config.quantity, live, this.time));
    return renderLegend(
      config.quantity,
      scale,
      values,
      this.hass?.language ?? 'en',
      this.strings.t,
    );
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
      const message = error instanceof Error ? error.message : String(error);
      this.sceneStatus = { kind: 'failed', message };
      return;
    }
    if (loaded === undefined) return;
    const { scene, home } = loaded;
    this.home = home;
    this.surfacesShown = loaded.surfaces;
    this.scene = scene;
    this.stage?.prepend(scene.canvas);
    this.pointer.attach(scene.canvas);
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
    this.sunTracker.stop();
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
    if (scene === undefined || location === undefined) return;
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
