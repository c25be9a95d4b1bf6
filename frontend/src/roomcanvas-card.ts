/**
 * The `roomcanvas-card` element. Lit renders the card's chrome (title, progress, legend, messages,
 * the reset button); the 3D view is a `HomeScene` the element owns, loaded lazily and drawn on
 * demand, only while the card is on screen.
 */
import { LitElement, css, html, nothing, type PropertyValues, type TemplateResult } from 'lit';
import { property, query, state } from 'lit/decorators.js';

import {
  RAMPS,
  colourFor,
  isDiverging,
  legendFor,
  resolveScale,
  sampleRamp,
  type Rgb,
  type ScaleSpec,
} from './colour-scale.js';
import { CARD_DESCRIPTION, CARD_NAME, CARD_TYPE, DOCUMENTATION_URL } from './const.js';
import { fetchHomeFiles, requestHome } from './home-loader.js';
import { formatValue, isReadableAtlas, unitOf, type HomeAnswer, type Vec3 } from './home.js';
import {
  LiveClient,
  OPEN_SHARE,
  liveBoundaries,
  liveRoomValues,
  liveSensorValues,
  roomBoundary,
  type LiveConnection,
  type LiveValues,
  type RoomBoundary,
} from './live.js';
import {
  stubConfig,
  validateConfig,
  type ResolvedCardConfig,
  type RoomCanvasCardConfig,
} from './config/card-config.js';
import { configElement } from './config/load-editor.js';
import { renderViewBar, renderYamlPanel, viewBarStyles } from './camera-view-bar.js';
import { ViewStore, viewYaml, type CameraView } from './camera-views.js';
import type { LabelPlace } from './label-placement.js';
import { pointBubbleStyles, renderPointBubble, type PointBubble } from './point-value.js';
import { defineElementOnce, registerCustomCard } from './register.js';
import type {
  HomeScene,
  LabelLayout,
  RoomDisplay,
  SceneTheme,
  SceneValues,
} from './scene/home-scene.js';
import type { VolumeProgress, VolumeSettings } from './scene/volume-pass.js';
import { SLICE_HEIGHT_RANGE_M, defaultThreshold, transferUniform } from './transfer-function.js';
import type { GridOptions, HomeAssistant } from './types.js';
import { supportsWebGL2 } from './webgl.js';
import './time-bar.js';
import { TimeController } from './time/time-controller.js';
import {
  SHARE_ABOVE,
  SHARE_BELOW,
  SHARE_NONE,
  formatShare,
  shareColour,
  sourceSteps,
} from './time/threshold.js';
import { SunTracker } from './sun-tracker.js';
import * as probes from './testing/scene-probes.js';

/** Where the 3D view is in its life. */
type SceneStatus =
  | { kind: 'idle' }
  | { kind: 'loading'; loaded: number; total: number }
  | { kind: 'ready' }
  | { kind: 'context-lost' }
  | { kind: 'no-webgl2' }
  | { kind: 'failed'; message: string };

/** Colour of a room without a value in `rooms` mode (sRGB). */
const NO_VALUE_GREY: Rgb = [0.74, 0.74, 0.74];
/** Sensor markers in `plain` mode. */
const PLAIN_MARKER: Rgb = [0.96, 0.96, 0.96];
/** A press that moves less than this (CSS px) is a tap, not a drag. */
const TAP_SLOP_PX = 6;

/** What the tests read through `sceneForTesting`: positions on screen and GPU bookkeeping. */
export interface SceneTestHook {
  project(point: Vec3): { x: number; y: number; visible: boolean };
  visibleFloorPoints(room: string): Vec3[];
  readonly memory: { geometries: number; textures: number; programs: number };
  readonly frameInfo: { calls: number; triangles: number };
  readonly values: SceneValues | undefined;
  /** The drawn sun: unit vector towards it (bundle axes), light intensity, elevation (°). */
  readonly sun: { towardsSun: Vec3; intensity: number; elevation: number };
  timeFrames(count: number): number[];
  /** Volume view: refinement progress. */
  readonly volumeProgress: VolumeProgress | undefined;
  /** The labels shown, their places and boxes (CSS px). */
  labelLayout(): LabelLayout[];
  /** Every label place of the structure, shown or not. */
  labelPlaces(): readonly LabelPlace[];
  readonly cameraPosition: Vec3;
  /** Turns the view round the vertical axis and draws it. */
  orbit(degrees: number): void;
  /** The first surface under a canvas point (CSS px): its kind, room, distance and point. */
  surfaceAt(
    x: number,
    y: number,
  ): { kind: string; room: string | null; distance: number; point: Vec3 } | null;
  timeMotion(count: number): { moving: number[]; convergeMs: number; frames: number };
  /** Surfaces mode: the interpolated value at a point (bundle axes), as the bubble shows it. */
  valueAt(point: Vec3): number | null;
  /** The values the integration pushed last. */
  readonly live: LiveValues | undefined;
}

export class RoomCanvasCard extends LitElement {
  @property({ attribute: false }) hass: HomeAssistant | undefined;

  @state() private config: ResolvedCardConfig | undefined;
  @state() private sceneStatus: SceneStatus = { kind: 'idle' };
  @state() private home: HomeAnswer | undefined;
  /** What the integration pushes: every value the card draws (see live.ts). */
  @state() private live: LiveValues | undefined;
  private liveConnection: LiveConnection | undefined;
  /** The entry whose values are subscribed to (set as soon as the home is known). */
  private liveEntry: string | undefined;
  private readonly liveClient = new LiveClient(
    (values, afterReload) => {
      this.live = values;
      if (afterReload) void this.reloadIfHomeChanged();
    },
    (error) => {
      console.warn('RoomCanvas: the live values could not be subscribed to', error);
    },
  );
  /** The slice height set with the card's slider (m); undefined: the config's. */
  @state() private sliceHeight: number | undefined;
  /** Bumped when the time bar's state changes, so it renders again. */
  @state() private timeRevision = 0;
  /** Surfaces mode: the value bubble at the last tapped point. */
  @state() private bubble: PointBubble | undefined;
  /** Views saved in this browser for the shown entry, a short notice, and YAML to copy by hand. */
  @state() private savedViews: CameraView[] = [];
  @state() private viewNotice: string | undefined;
  @state() private viewYamlText: string | undefined;
  private viewStore: ViewStore | undefined;

  @query('.stage') private stage!: HTMLDivElement | null;

  private scene: HomeScene | undefined;
  /** Bumped whenever the scene is torn down, so a load that finishes late knows it is stale. */
  private sceneGeneration = 0;
  /** The config keys the scene is built from; a change of any of them rebuilds it. */
  private sceneKey = '';
  private sceneValues: SceneValues | undefined;
  /** The theme colours last handed to the scene. */
  private themeKey = '';
  /** Whether the scene colours surfaces by interpolation (surfaces mode with atlases). */
  private surfacesShown = false;

  private onScreen = false;
  private renderPending = false;
  private frameRequest: number | undefined;
  private intersectionObserver: IntersectionObserver | undefined;
  private resizeObserver: ResizeObserver | undefined;
  private pointerDown: { x: number; y: number; id: number } | undefined;
  private hoverPoint: { x: number; y: number } | null = null;
  private hoverRequest: number | undefined;

  /** Live or history, the shown time and playback, the history fetched (see time/). */
  private readonly time = new TimeController({
    timeChanged: () => {
      this.pushValues();
      this.updateSun();
    },
    stateChanged: () => {
      this.timeRevision += 1;
    },
    canAnimate: () => this.canDraw(),
  });
  /** Moves the sun with the shown time, at the home's location. */
  private readonly sunTracker = new SunTracker();

  /** Called by Home Assistant with the card's YAML; throws to show an error card instead. */
  setConfig(config: RoomCanvasCardConfig): void {
    this.config = validateConfig(config);
    this.time.configure(this.config);
  }

  /** The time bar's model (for the browser tests). */
  get timeForTesting(): TimeController {
    return this.time;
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

  /** Screen positions and GPU counters of the live scene, for the browser tests. */
  get sceneForTesting(): SceneTestHook | undefined {
    const scene = this.scene;
    if (scene === undefined) return undefined;
    const values = this.sceneValues;
    const live = this.live;
    return {
      project: (point) => probes.project(scene, point),
      visibleFloorPoints: (room) => probes.visibleFloorPoints(scene, room),
      get memory() {
        return probes.memory(scene);
      },
      get frameInfo() {
        return probes.frameInfo(scene);
      },
      values,
      get sun() {
        return probes.sunState(scene);
      },
      timeFrames: (count) => probes.timeFrames(scene, count),
      get volumeProgress() {
        return probes.volumeProgress(scene);
      },
      labelLayout: () => probes.labelLayout(scene),
      labelPlaces: () => probes.labelPlaces(scene),
      get cameraPosition() {
        return probes.cameraPosition(scene);
      },
      orbit: (degrees) => {
        if (probes.orbit(scene, degrees)) this.requestRender();
      },
      surfaceAt: (x, y) => probes.surfaceAt(scene, x, y),
      timeMotion: (count) => probes.timeMotion(scene, count),
      valueAt: (point) => scene.surfaceValue(point),
      get live() {
        return live;
      },
    };
  }

  override connectedCallback(): void {
    super.connectedCallback();
    document.addEventListener('visibilitychange', this.onVisibilityChange);
    document.addEventListener('keydown', this.onKeyDown);
    document.addEventListener('pointerdown', this.onDocumentPointerDown);
    // Back in the page after a disconnect: the next update starts a new scene.
    if (this.sceneStatus.kind === 'idle') this.requestUpdate();
  }

  override disconnectedCallback(): void {
    super.disconnectedCallback();
    document.removeEventListener('visibilitychange', this.onVisibilityChange);
    this.time.pause();
    this.sunTracker.stop();
    document.removeEventListener('keydown', this.onKeyDown);
    document.removeEventListener('pointerdown', this.onDocumentPointerDown);
    this.teardownScene();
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
    if (this.liveEntry !== undefined && this.hass.connection !== this.liveConnection)
      this.subscribeLive();
    const previousHass = changed.get('hass');
    if (changed.has('hass') && previousHass?.themes !== this.hass.themes) this.applyTheme();
    const keys = changed as Map<string, unknown>;
    // The values come from the integration (`live`); a new `hass` (every state change in the
    // home) matters only for the language and the unit the values are shown in.
    const shownIn = (h: HomeAssistant | undefined): string =>
      h === undefined ? '' : `${h.language} ${h.config.unit_system.temperature}`;
    if (
      keys.has('live') ||
      keys.has('config') ||
      (changed.has('hass') && shownIn(this.hass) !== shownIn(previousHass))
    )
      this.pushValues();
  }

  protected override render(): TemplateResult {
    const config = this.config;
    const ready = this.sceneStatus.kind === 'ready';
    return html`
      <ha-card>
        ${config?.title ? html`<h1 class="title">${config.title}</h1>` : nothing}
        <div class="stage">
          ${
            ready
              ? html`<button
                  class="reset"
                  type="button"
                  title="Reset view"
                  aria-label="Reset view"
                  @click=${this.onResetView}
                >
                  <svg viewBox="0 0 24 24" aria-hidden="true">
                    <path
                      d="M12 5V1L7 6l5 5V7a6 6 0 1 1-6 6H4a8 8 0 1 0 8-8z"
                      fill="currentColor"
                    />
                  </svg>
                </button>`
              : nothing
          }
          ${ready && config?.mode === 'slice' && this.surfacesShown ? this.renderSliceControl() : nothing}
          ${this.time.mode === 'live' ? this.renderTimeBar(true) : nothing}
          ${
            ready
              ? renderViewBar(
                  config?.views ?? [],
                  this.savedViews,
                  this.viewNotice,
                  this.viewHandlers,
                )
              : nothing
          }
          ${
            ready && this.viewYamlText !== undefined
              ? renderYamlPanel(this.viewYamlText, () => {
                  this.viewYamlText = undefined;
                })
              : nothing
          }
          ${
            ready && this.bubble !== undefined
              ? renderPointBubble(
                  this.bubble,
                  this.stage?.clientWidth ?? 0,
                  this.onBubbleDetails,
                  this.closeBubble,
                )
              : nothing
          }
        </div>
        ${this.renderLegend()} ${this.time.mode === 'live' ? nothing : this.renderTimeBar(false)}
        ${this.renderStatus()}
      </ha-card>
    `;
  }

  /** The slice view's height slider (m above each floor). */
  private renderSliceControl(): TemplateResult {
    const height = this.sliceHeight ?? this.config?.slice_height ?? 1.1;
    return html`<label class="slice" title="Height of the slice above the floor">
      <input
        type="range"
        min=${SLICE_HEIGHT_RANGE_M[0]}
        max=${SLICE_HEIGHT_RANGE_M[1]}
        step="0.05"
        .value=${String(height)}
        aria-label="Slice height"
        @input=${this.onSliceInput}
      />
      <span>${height.toFixed(2)} m</span>
    </label>`;
  }

  private readonly onSliceInput = (event: Event): void => {
    const value = Number((event.target as HTMLInputElement).value);
    if (!Number.isFinite(value)) return;
    this.sliceHeight = value;
    if (this.scene?.setSliceHeight(value)) this.requestRender();
  };

  /** The volume view's transfer function in the user's unit, or undefined in other modes. */
  private volumeSettings(): VolumeSettings | undefined {
    const config = this.config;
    const scale = this.scaleSpec();
    if (config?.mode !== 'volume' || scale === undefined) return undefined;
    const { min, comfort, max } = scale.spec;
    return {
      transfer: transferUniform({
        transfer: config.transfer,
        min,
        comfort,
        max,
        threshold: config.threshold ?? defaultThreshold(comfort, max),
        opacity: config.opacity,
      }),
    };
  }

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

  /** Each room's value at the shown time: live as the integration pushes it, or the history. */
  private shownRoomValues(home: HomeAnswer): Record<string, number | null> {
    const history = this.time.values();
    if (history !== undefined) return history.rooms;
    if (this.time.mode === 'history' || this.config === undefined) return {};
    return liveRoomValues(this.live, home.bundle.rooms, this.config.quantity);
  }

  private renderLegend(): TemplateResult | typeof nothing {
    const config = this.config;
    const home = this.home;
    const scale = this.scaleSpec();
    if (config === undefined || home === undefined || scale === undefined) return nothing;
    if (config.mode === 'plain' || this.sceneStatus.kind !== 'ready') return nothing;
    const values = Object.values(this.shownRoomValues(home));
    const legend = legendFor(scale.spec, values);
    const language = this.hass?.language ?? 'en';
    const digits = scale.unit === '%' ? 0 : Number.isInteger(legend.ticks[1]?.value ?? 0) ? 0 : 1;
    const format = new Intl.NumberFormat(language, { maximumFractionDigits: digits });
    const quantityName = config.quantity === 'humidity' ? 'Humidity' : 'Temperature';
    return html`<div class="legend" aria-label="${quantityName} colour scale">
      <span class="legend-title">${quantityName} (${scale.unit})</span>
      ${
        legend.below === null
          ? nothing
          : html`<span class="out below" title="Below the scale"
              >◀ ${formatValue(legend.below, scale.unit, language)}</span
            >`
      }
      <div class="legend-scale">
        <div class="legend-bar" style="background: linear-gradient(${legend.gradient})"></div>
        <div class="legend-ticks">
          ${legend.ticks.map(
            (tick) =>
              html`<span style="left: ${(tick.position * 100).toFixed(2)}%"
                >${format.format(tick.value)}</span
              >`,
          )}
        </div>
      </div>
      ${
        legend.above === null
          ? nothing
          : html`<span class="out above" title="Above the scale"
              >${formatValue(legend.above, scale.unit, language)} ▶</span
            >`
      }
    </div>`;
  }

  private renderStatus(): TemplateResult | typeof nothing {
    const status = this.sceneStatus;
    switch (status.kind) {
      case 'no-webgl2':
        return html`<p class="message" role="alert">
          This browser cannot show the 3D view: WebGL2 is not available. Turn on hardware
          acceleration, or open the dashboard in a current browser.
        </p>`;
      case 'failed':
        return html`<p class="message" role="alert">
          The 3D view could not start: ${status.message}
        </p>`;
      case 'context-lost':
        return html`<p class="status">
          The graphics context was lost; waiting for the browser to restore it…
        </p>`;
      case 'idle':
        return html`<p class="status">Loading the 3D view…</p>`;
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
          <p class="status">Loading the home… ${Math.round(fraction * 100)} %</p>`;
      }
      case 'ready':
        if (this.config !== undefined && FIELD_MODES.has(this.config.mode) && !this.surfacesShown) {
          return html`<p class="status">
            ${this.config.mode === 'surfaces' ? 'Colouring the surfaces' : `The ${this.config.mode} view`}
            needs the home's distance volumes, which its bundle does not have yet; showing the room
            means.
          </p>`;
        }
        return nothing;
    }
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
    let scene: HomeScene | undefined;
    try {
      // A separate chunk: three.js is fetched only when a card actually shows a scene, and in
      // parallel with the home's files.
      const sceneModule = import('./scene/home-scene.js');
      const home = await requestHome(hass, config.entry);
      if (generation !== this.sceneGeneration) return;
      // The values come while the files load: the first frame is coloured.
      this.liveEntry = home.entry_id;
      this.subscribeLive();
      const atlas = home.bundle.distance_volumes;
      const surfaces = FIELD_MODES.has(config.mode) && isReadableAtlas(atlas) ? atlas : undefined;
      const files = await fetchHomeFiles(
        hass,
        home,
        (loaded, total) => {
          // Other files may still stream in after one failed: never overwrite the failure.
          if (generation === this.sceneGeneration && this.sceneStatus.kind === 'loading') {
            this.sceneStatus = { kind: 'loading', loaded, total };
          }
        },
        surfaces?.images.map((image) => image.file) ?? [],
      );
      this.surfacesShown = surfaces !== undefined;
      const { HomeScene } = await sceneModule;
      if (generation !== this.sceneGeneration) return;
      scene = new HomeScene();
      await scene.load(
        {
          bundle: home.bundle,
          model: files.model,
          structure: files.structure,
          ...(surfaces === undefined
            ? {}
            : {
                distances: {
                  spec: surfaces,
                  images: files.distanceImages,
                  power: home.idw_power,
                  rule: home.boundaries.rule,
                },
              }),
        },
        {
          wallHeight: config.wall_height,
          ceiling: config.ceiling,
          labels: config.labels,
          sensors: config.sensors,
          field: fieldOf(config),
          sliceHeight: this.sliceHeight ?? config.slice_height,
          ...volumeOption(this.volumeSettings()),
        },
      );
      if (generation !== this.sceneGeneration) {
        scene.dispose();
        return;
      }
      this.home = home;
    } catch (error) {
      scene?.dispose();
      if (generation !== this.sceneGeneration) return;
      this.sceneStatus = {
        kind: 'failed',
        message: error instanceof Error ? error.message : String(error),
      };
      return;
    }
    this.scene = scene;
    this.stage?.prepend(scene.canvas);
    scene.canvas.addEventListener('webglcontextlost', this.onContextLost);
    scene.canvas.addEventListener('webglcontextrestored', this.onContextRestored);
    scene.canvas.addEventListener('pointerdown', this.onPointerDown);
    scene.canvas.addEventListener('pointerup', this.onPointerUp);
    scene.canvas.addEventListener('pointermove', this.onPointerMove);
    scene.canvas.addEventListener('pointerleave', this.onPointerLeave);
    scene.onAsyncChange = () => {
      this.requestRender();
    };
    scene.enableControls(() => {
      // The bubble points at a place on the screen: moving the camera closes it.
      this.closeBubble();
      this.requestRender();
    });
    this.viewStore = new ViewStore(browserStorage(), this.home.entry_id);
    this.savedViews = this.viewStore.list();
    const initial = config.views.find((view) => view.name === config.view);
    if (initial !== undefined) scene.setView(initial, false);
    this.observeStage();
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
    const key = (home: HomeAnswer): string =>
      JSON.stringify([home.files, home.boundaries, home.idw_power]);
    try {
      const home = await requestHome(hass, this.config?.entry);
      if (this.home === shown && key(home) !== key(shown)) {
        this.teardownScene();
        this.requestUpdate();
      }
    } catch {
      // The home is not back yet: the next values after a reload ask again.
    }
  }

  /** Subscribes to the shown home's live values on the current connection. */
  private subscribeLive(): void {
    const connection = this.hass?.connection;
    const entry = this.liveEntry;
    this.liveConnection = connection;
    if (connection === undefined || entry === undefined) return;
    this.liveClient.start(connection, entry);
  }

  /** Frees the scene and its GPU resources; the next update starts a new one. */
  private teardownScene(): void {
    this.sceneGeneration += 1;
    this.intersectionObserver?.disconnect();
    this.resizeObserver?.disconnect();
    this.intersectionObserver = undefined;
    this.resizeObserver = undefined;
    if (this.frameRequest !== undefined) cancelAnimationFrame(this.frameRequest);
    if (this.hoverRequest !== undefined) cancelAnimationFrame(this.hoverRequest);
    this.frameRequest = undefined;
    this.hoverRequest = undefined;
    this.renderPending = false;
    this.onScreen = false;
    const scene = this.scene;
    if (scene !== undefined) {
      const canvas = scene.canvas;
      canvas.removeEventListener('webglcontextlost', this.onContextLost);
      canvas.removeEventListener('webglcontextrestored', this.onContextRestored);
      canvas.removeEventListener('pointerdown', this.onPointerDown);
      canvas.removeEventListener('pointerup', this.onPointerUp);
      canvas.removeEventListener('pointermove', this.onPointerMove);
      canvas.removeEventListener('pointerleave', this.onPointerLeave);
      canvas.remove();
      scene.dispose();
      this.scene = undefined;
    }
    this.sceneValues = undefined;
    this.sunTracker.stop();
    this.surfacesShown = false;
    this.bubble = undefined;
    this.viewYamlText = undefined;
    this.themeKey = '';
    this.home = undefined;
    this.liveClient.stop();
    this.liveEntry = undefined;
    this.liveConnection = undefined;
    this.live = undefined;
    this.sceneStatus = { kind: 'idle' };
  }

  /** Computes what the scene shows from `hass` and hands over what changed. */
  private pushValues(): void {
    const scene = this.scene;
    const home = this.home;
    const config = this.config;
    const hass = this.hass;
    const scale = this.scaleSpec();
    if (scene === undefined || home === undefined || config === undefined || hass === undefined)
      return;
    if (scale === undefined) return;
    const values = this.shownRoomValues(home);
    const history = this.time.values();
    const historyMode = this.time.mode === 'history';
    const threshold = historyMode && this.time.threshold.enabled ? this.time.threshold : undefined;
    const shares = threshold === undefined ? undefined : (this.time.shares ?? {});
    const coloured = config.mode !== 'plain';
    // In surfaces mode the shader colours the rooms; the room colours stay off.
    const roomColours = coloured && !this.surfacesShown;
    const rooms: Record<string, RoomDisplay> = {};
    for (const room of home.bundle.rooms) {
      const value = values[room.id] ?? null;
      const colour =
        value === null ? NO_VALUE_GREY : coloured ? colourFor(scale.spec, value) : null;
      rooms[room.id] = {
        name: room.name,
        value: formatValue(value, scale.unit, hass.language),
        colour: roomColours || (this.surfacesShown && value !== null) ? colour : null,
      };
      if (shares !== undefined && threshold !== undefined) {
        // The threshold view: each room's share of the range above (or below) the value.
        const share = shares[room.id];
        rooms[room.id] = {
          name: room.name,
          value: formatShare(
            share,
            formatValue(threshold.value, scale.unit, hass.language),
            threshold.below,
            hass.language,
          ),
          colour:
            share === null || share === undefined
              ? NO_VALUE_GREY
              : shareColour(share, threshold.below),
        };
      }
    }
    const sensors: Record<string, Rgb | null> = {};
    const readings: Record<string, number | null> = historyMode
      ? Object.fromEntries(
          home.bundle.sensors.map((s) => [s.sensor, history?.sensors[s.sensor] ?? null]),
        )
      : liveSensorValues(this.live, home.bundle.sensors, config.quantity);
    for (const [id, value] of Object.entries(readings)) {
      sensors[id] = value === null ? null : coloured ? colourFor(scale.spec, value) : PLAIN_MARKER;
    }
    const next: SceneValues = { rooms, sensors };
    if (this.surfacesShown) {
      // The threshold view over the surfaces: the shader counts the steps above the value.
      const roles = this.time.roles;
      next.threshold =
        threshold === undefined || roles === undefined
          ? null
          : {
              value: threshold.value,
              below: threshold.below,
              steps: sourceSteps(
                this.time.series,
                roles,
                config.quantity,
                this.time.steps,
                this.time.range.end,
              ).map((step) => {
                // The openings by the same rule as live.
                const outdoor = step.sources.outside ?? null;
                const boundaries: Record<string, RoomBoundary | null> = {};
                for (const room of home.bundle.rooms) {
                  boundaries[room.id] = roomBoundary(
                    home.boundaries,
                    room,
                    config.quantity,
                    step.rooms[room.id] ?? null,
                    outdoor,
                    (step.windows[room.id] ?? 0) >= OPEN_SHARE,
                  );
                }
                return { ...step, boundaries, outdoor };
              }),
              none: SHARE_NONE,
              full: threshold.below ? SHARE_BELOW : SHARE_ABOVE,
            };
    }
    if (this.surfacesShown && shares === undefined) {
      const sources: Record<string, number | null> = { ...readings };
      // What each room's openings to outside add: pushed live; in history by the same rule
      // from the room's, its window sensor's and the outdoor value.
      let boundaries: Record<string, RoomBoundary | null>;
      let outdoor: number | null;
      if (historyMode) {
        outdoor = history?.outdoor ?? null;
        boundaries = {};
        for (const room of home.bundle.rooms) {
          boundaries[room.id] = roomBoundary(
            home.boundaries,
            room,
            config.quantity,
            history?.rooms[room.id] ?? null,
            outdoor,
            (history?.windows[room.id] ?? 0) >= OPEN_SHARE,
          );
        }
      } else {
        outdoor = this.live?.outdoor[config.quantity]?.value ?? null;
        boundaries = liveBoundaries(this.live, home.bundle.rooms, config.quantity);
      }
      const ramp = Array.from({ length: 256 }, (_, i) =>
        sampleRamp(RAMPS[scale.spec.scale], i / 255),
      );
      next.surfaces = {
        sources,
        boundaries,
        outdoor,
        scale: scale.spec,
        diverging: isDiverging(scale.spec.scale),
        ramp,
        power: home.idw_power,
      };
    }
    let settingsChanged = false;
    const volume = this.volumeSettings();
    if (volume !== undefined && scene.setVolumeSettings(volume)) settingsChanged = true;
    if (scene.setSliceHeight(this.sliceHeight ?? config.slice_height)) settingsChanged = true;
    if (settingsChanged) this.requestRender();
    const previous = this.sceneValues;
    this.sceneValues = next;
    // Only rooms whose display changed go to the scene.
    const changedRooms: Record<string, RoomDisplay> = {};
    for (const [id, display] of Object.entries(rooms)) {
      const before = previous?.rooms[id];
      if (
        before?.value !== display.value ||
        before.name !== display.name ||
        before.colour?.join() !== display.colour?.join()
      ) {
        changedRooms[id] = display;
      }
    }
    const update: SceneValues =
      next.surfaces === undefined
        ? { rooms: changedRooms, sensors }
        : { rooms: changedRooms, sensors, surfaces: next.surfaces };
    if (next.threshold !== undefined) update.threshold = next.threshold;
    if (scene.update(update)) this.requestRender();
    this.refreshBubble();
  }

  private observeStage(): void {
    const stage = this.stage;
    if (stage === null) return;
    this.resizeObserver = new ResizeObserver(() => {
      // Resizing clears the canvas; drawing right away (resize observers run before paint)
      // avoids showing one empty frame.
      if (this.scene?.resize(stage.clientWidth, stage.clientHeight)) {
        // The bubble points at a place on the old picture.
        this.closeBubble();
        this.requestRender(true);
      }
    });
    this.resizeObserver.observe(stage);
    this.intersectionObserver = new IntersectionObserver((entries) => {
      this.onScreen = entries.some((entry) => entry.isIntersecting);
      if (this.onScreen) this.time.wake();
      if (this.onScreen && this.renderPending) this.requestRender();
    });
    this.intersectionObserver.observe(stage);
  }

  private readonly onVisibilityChange = (): void => {
    if (document.visibilityState === 'visible') this.time.wake();
    if (document.visibilityState === 'visible' && this.renderPending) this.requestRender();
  };

  private readonly onContextLost = (event: Event): void => {
    event.preventDefault();
    if (this.sceneStatus.kind === 'ready') this.sceneStatus = { kind: 'context-lost' };
  };

  private readonly onContextRestored = (): void => {
    if (this.sceneStatus.kind !== 'context-lost') return;
    this.sceneStatus = { kind: 'ready' };
    this.scene?.contextRestored();
    this.requestRender();
  };

  private readonly onResetView = (): void => {
    this.closeBubble();
    // Back to the card's initial view: the configured `view`, else the framing of the home.
    const initial = this.config?.views.find((view) => view.name === this.config?.view);
    const due =
      initial === undefined ? this.scene?.resetView() : this.scene?.setView(initial, true);
    if (due === true) this.requestRender();
  };

  private readonly viewHandlers = {
    select: (view: CameraView): void => {
      this.closeBubble();
      if (this.scene?.setView(view, true)) this.requestRender();
    },
    save: (): void => {
      const pose = this.scene?.cameraPose;
      if (pose === undefined || this.viewStore === undefined) return;
      const taken = this.config?.views.map((view) => view.name) ?? [];
      const view = this.viewStore.save(pose.position, pose.target, taken);
      this.savedViews = this.viewStore.list();
      this.showViewNotice(
        view === undefined ? 'This browser cannot keep views' : `Saved ${view.name}`,
      );
    },
    copy: (view: CameraView): void => {
      const yaml = viewYaml(view);
      const clipboard = (navigator as Partial<Navigator>).clipboard;
      if (clipboard === undefined) {
        this.viewYamlText = yaml;
        return;
      }
      clipboard.writeText(yaml).then(
        () => {
          this.showViewNotice(`Copied ${view.name} as YAML`);
        },
        () => {
          this.viewYamlText = yaml;
        },
      );
    },
    remove: (view: CameraView): void => {
      this.viewStore?.remove(view.name);
      this.savedViews = this.viewStore?.list() ?? [];
    },
  };

  private viewNoticeTimer: number | undefined;

  private showViewNotice(text: string): void {
    this.viewNotice = text;
    clearTimeout(this.viewNoticeTimer);
    this.viewNoticeTimer = window.setTimeout(() => {
      this.viewNotice = undefined;
    }, 2500);
  }

  private readonly onPointerDown = (event: PointerEvent): void => {
    this.pointerDown = { x: event.clientX, y: event.clientY, id: event.pointerId };
  };

  private readonly onPointerUp = (event: PointerEvent): void => {
    const down = this.pointerDown;
    this.pointerDown = undefined;
    if (down?.id !== event.pointerId) return;
    if (Math.hypot(event.clientX - down.x, event.clientY - down.y) > TAP_SLOP_PX) return;
    const scene = this.scene;
    const quantity = this.config?.quantity;
    if (scene === undefined || quantity === undefined) return;
    const rect = scene.canvas.getBoundingClientRect();
    const x = event.clientX - rect.left;
    const y = event.clientY - rect.top;
    if (this.surfacesShown) {
      // Surfaces mode: a tap reads the interpolated value there; the bubble leads to the room.
      this.openBubble(x, y);
      return;
    }
    const room = scene.roomAt(x, y);
    if (room === null) return;
    const entityId = this.home?.rooms[room]?.[quantity];
    if (entityId === undefined) return;
    this.dispatchEvent(
      new CustomEvent('hass-more-info', { detail: { entityId }, bubbles: true, composed: true }),
    );
  };

  /** Opens the value bubble at a canvas point, or closes it when no surface is there. */
  private openBubble(x: number, y: number): void {
    const point = this.scene?.surfacePointAt(x, y) ?? null;
    if (point === null) {
      this.closeBubble();
      return;
    }
    const quantity = this.config?.quantity ?? 'temperature';
    this.bubble = {
      x,
      y,
      point: point.point,
      samplePoint: point.samplePoint,
      room: point.room,
      roomName: this.home?.bundle.rooms.find((r) => r.id === point.room)?.name ?? point.room,
      value: '',
      entityId: this.home?.rooms[point.room]?.[quantity],
    };
    this.refreshBubble();
  }

  /** The bubble's value from the scene's current values (after a tap and on every update). */
  private refreshBubble(): void {
    const bubble = this.bubble;
    const scale = this.scaleSpec();
    if (bubble === undefined || this.scene === undefined || scale === undefined) return;
    const value = this.scene.surfaceValue(bubble.samplePoint);
    const text = formatValue(value, scale.unit, this.hass?.language ?? 'en');
    if (text !== bubble.value) this.bubble = { ...bubble, value: text };
  }

  private readonly closeBubble = (): void => {
    if (this.bubble !== undefined) this.bubble = undefined;
  };

  private readonly onBubbleDetails = (): void => {
    const entityId = this.bubble?.entityId;
    if (entityId === undefined) return;
    this.dispatchEvent(
      new CustomEvent('hass-more-info', { detail: { entityId }, bubbles: true, composed: true }),
    );
  };

  private readonly onKeyDown = (event: KeyboardEvent): void => {
    if (event.key === 'Escape') this.closeBubble();
  };

  /** A press anywhere outside the card closes the bubble. */
  private readonly onDocumentPointerDown = (event: PointerEvent): void => {
    if (this.bubble !== undefined && !event.composedPath().includes(this)) this.closeBubble();
  };

  private readonly onPointerMove = (event: PointerEvent): void => {
    if (event.pointerType !== 'mouse' || event.buttons !== 0) return;
    const rect = (event.currentTarget as HTMLElement).getBoundingClientRect();
    this.hoverPoint = { x: event.clientX - rect.left, y: event.clientY - rect.top };
    this.hoverRequest ??= requestAnimationFrame(() => {
      this.hoverRequest = undefined;
      this.updateHover();
    });
  };

  private readonly onPointerLeave = (): void => {
    this.hoverPoint = null;
    this.updateHover();
  };

  private updateHover(): void {
    const scene = this.scene;
    if (scene === undefined) return;
    const point = this.hoverPoint;
    const room = point === null ? null : scene.roomAt(point.x, point.y);
    if (scene.setHighlight(room)) this.requestRender();
    scene.canvas.style.cursor = room === null ? '' : 'pointer';
  }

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

  /**
   * Asks for one frame: in the next animation frame, or at once when `now` is set. Frames for a
   * card that is off screen or in a hidden tab wait until it shows again.
   */
  /** Whether frames may be drawn now: on screen, in a visible page. */
  private canDraw(): boolean {
    return this.onScreen && document.visibilityState === 'visible';
  }

  /** Puts the sun where it stands at the shown time (live: now; checked once a minute). */
  private updateSun(): void {
    const scene = this.scene;
    const location = this.home?.bundle.location;
    if (scene === undefined || location === undefined) return;
    if (this.sunTracker.update(scene, location, this.time.shownTimeMs())) this.requestRender();
  }

  private requestRender(now = false): void {
    this.renderPending = true;
    if (!this.onScreen || document.visibilityState !== 'visible') return;
    if (this.sceneStatus.kind === 'context-lost') return;
    if (now) {
      this.drawFrame();
      return;
    }
    this.frameRequest ??= requestAnimationFrame(() => {
      this.frameRequest = undefined;
      this.drawFrame();
    });
  }

  private drawFrame(): void {
    if (this.scene === undefined || !this.renderPending) return;
    this.renderPending = false;
    const settling = this.scene.render();
    this.dispatchEvent(new Event('roomcanvas-rendered'));
    // Orbit damping: keep drawing until the view comes to rest, then stop.
    if (settling) this.requestRender();
  }

  static override styles = css`
    ${pointBubbleStyles}
    ${viewBarStyles}
    /* The live chip holds the top left corner; the view chips line up under it. */
    roomcanvas-time-bar[overlay] ~ .views {
      top: 48px;
    }
    :host {
      display: block;
      height: 100%;
    }
    ha-card {
      display: flex;
      flex-direction: column;
      box-sizing: border-box;
      height: 100%;
      overflow: hidden;
      color: var(--primary-text-color, #212121);
      background: var(--ha-card-background, var(--card-background-color, #fff));
      border-radius: var(--ha-card-border-radius, 12px);
      border: var(--ha-card-border-width, 1px) solid var(--ha-card-border-color, #e0e0e0);
    }
    .title {
      margin: 0;
      padding: 12px 16px 0;
      font-size: var(--ha-card-header-font-size, 1.25rem);
      font-weight: 400;
      line-height: 1.4;
    }
    .stage {
      position: relative;
      flex: 1 1 auto;
      min-height: 200px;
      /* The scene reads these two colours back (resolved by the browser) for its backdrop. */
      background-color: var(--ha-card-background, var(--card-background-color, #fff));
      color: var(--primary-text-color, #212121);
    }
    .stage canvas {
      position: absolute;
      inset: 0;
      width: 100%;
      height: 100%;
      display: block;
      touch-action: none;
    }
    .reset,
    .save-view {
      position: absolute;
      top: 8px;
      right: 8px;
      width: 36px;
      height: 36px;
      padding: 6px;
      border: none;
      border-radius: 50%;
      color: var(--primary-text-color, #212121);
      background: var(--ha-card-background, var(--card-background-color, #fff));
      opacity: 0.85;
      box-shadow: 0 1px 3px rgba(0, 0, 0, 0.2);
      cursor: pointer;
    }
    .slice {
      position: absolute;
      left: 8px;
      bottom: 8px;
      display: flex;
      align-items: center;
      gap: 6px;
      padding: 2px 8px;
      border-radius: 14px;
      font-size: 0.75rem;
      color: var(--primary-text-color, #212121);
      background: var(--ha-card-background, var(--card-background-color, #fff));
      opacity: 0.9;
      box-shadow: 0 1px 3px rgba(0, 0, 0, 0.2);
    }
    .slice input {
      width: 110px;
    }
    .reset svg {
      width: 24px;
      height: 24px;
      display: block;
    }
    .legend {
      display: flex;
      align-items: center;
      gap: 8px;
      padding: 8px 16px 4px;
      font-size: 0.75rem;
      color: var(--secondary-text-color, #727272);
    }
    .legend-title {
      white-space: nowrap;
      color: var(--primary-text-color, #212121);
    }
    .legend-scale {
      position: relative;
      flex: 1 1 auto;
      min-width: 120px;
      padding-bottom: 16px;
    }
    .legend-bar {
      height: 10px;
      border-radius: 2px;
    }
    .legend-ticks span {
      position: absolute;
      top: 12px;
      transform: translateX(-50%);
      white-space: nowrap;
    }
    .out {
      white-space: nowrap;
      font-weight: 600;
      color: var(--primary-text-color, #212121);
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
}

/** The page's localStorage, or none where the browser refuses it (sandboxed frames). */
function browserStorage(): Storage | undefined {
  try {
    return window.localStorage;
  } catch {
    return undefined;
  }
}

/** The parts of the config the scene is built from (the rest only recolours it). */
function sceneKeyOf(config: ResolvedCardConfig): string {
  return JSON.stringify([
    fieldOf(config),
    config.entry,
    config.wall_height,
    config.ceiling,
    config.labels,
    config.sensors,
  ]);
}

/** Modes that show the interpolated field (and need the distance atlases). */
const FIELD_MODES: ReadonlySet<string> = new Set(['surfaces', 'volume', 'slice']);

/** Which view of the field the scene builds. */
function fieldOf(config: ResolvedCardConfig): 'surfaces' | 'volume' | 'slice' {
  return config.mode === 'volume' || config.mode === 'slice' ? config.mode : 'surfaces';
}

function volumeOption(settings: VolumeSettings | undefined): { volume?: VolumeSettings } {
  return settings === undefined ? {} : { volume: settings };
}

declare global {
  interface HTMLElementTagNameMap {
    'roomcanvas-card': RoomCanvasCard;
  }
}

void defineElementOnce(CARD_TYPE, RoomCanvasCard);
registerCustomCard({
  type: CARD_TYPE,
  name: CARD_NAME,
  description: CARD_DESCRIPTION,
  preview: true,
  documentationURL: DOCUMENTATION_URL,
});
