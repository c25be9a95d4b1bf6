/**
 * The `roomcanvas-card` element. Lit renders the card's chrome (title, status and messages); the
 * 3D view is a `HomeScene` the element owns, loaded lazily and drawn on demand, only while the
 * card is on screen.
 */
import { LitElement, css, html, nothing, type PropertyValues, type TemplateResult } from 'lit';
import { property, query, state } from 'lit/decorators.js';

import { CARD_DESCRIPTION, CARD_NAME, CARD_TYPE, DOCUMENTATION_URL } from './const.js';
import {
  stubConfig,
  validateConfig,
  type ResolvedCardConfig,
  type RoomCanvasCardConfig,
} from './roomcanvas-card-config.js';
import { defineElementOnce, registerCustomCard } from './register.js';
import type { HomeScene, SceneTheme } from './scene/home-scene.js';
import type { GridOptions, HomeAssistant } from './types.js';
import { supportsWebGL2 } from './webgl.js';

/** Where the 3D view is in its life. */
type SceneStatus =
  | { kind: 'idle' }
  | { kind: 'loading' }
  | { kind: 'ready' }
  | { kind: 'no-webgl2' }
  | { kind: 'failed'; message: string };

export class RoomCanvasCard extends LitElement {
  @property({ attribute: false }) hass: HomeAssistant | undefined;

  @state() private config: ResolvedCardConfig | undefined;
  @state() private sceneStatus: SceneStatus = { kind: 'idle' };

  @query('.stage') private stage!: HTMLDivElement | null;

  private scene: HomeScene | undefined;
  /** Bumped whenever the scene is torn down, so a load that finishes late knows it is stale. */
  private sceneGeneration = 0;

  private onScreen = false;
  private renderPending = false;
  private frameRequest: number | undefined;
  private intersectionObserver: IntersectionObserver | undefined;
  private resizeObserver: ResizeObserver | undefined;

  /** Called by Home Assistant with the card's YAML; throws to show an error card instead. */
  setConfig(config: RoomCanvasCardConfig): void {
    this.config = validateConfig(config);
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

  override connectedCallback(): void {
    super.connectedCallback();
    document.addEventListener('visibilitychange', this.onVisibilityChange);
    // Back in the page after a disconnect: the next update starts a new scene.
    if (this.sceneStatus.kind === 'idle') this.requestUpdate();
  }

  override disconnectedCallback(): void {
    super.disconnectedCallback();
    document.removeEventListener('visibilitychange', this.onVisibilityChange);
    this.teardownScene();
  }

  protected override updated(changed: PropertyValues<this>): void {
    if (this.config === undefined || !this.isConnected) return;
    if (this.sceneStatus.kind === 'idle') {
      void this.startScene();
      return;
    }
    const previousHass = changed.get('hass');
    if (changed.has('hass') && previousHass?.themes !== this.hass?.themes) this.applyTheme();
  }

  protected override render(): TemplateResult {
    const config = this.config;
    return html`
      <ha-card>
        ${config?.title ? html`<h1 class="title">${config.title}</h1>` : nothing}
        <div class="stage"></div>
        ${this.renderStatus()}
      </ha-card>
    `;
  }

  private renderStatus(): TemplateResult {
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
      case 'idle':
      case 'loading':
        return html`<p class="status">Loading the 3D view…</p>`;
      case 'ready': {
        const entry = this.config?.entry;
        return html`<p class="status">
          ${
            entry === undefined
              ? 'Waiting for the home…'
              : html`Waiting for the home of entry <code>${entry}</code>…`
          }
        </p>`;
      }
    }
  }

  private async startScene(): Promise<void> {
    if (!supportsWebGL2()) {
      this.sceneStatus = { kind: 'no-webgl2' };
      return;
    }
    this.sceneStatus = { kind: 'loading' };
    const generation = this.sceneGeneration;
    let scene: HomeScene | undefined;
    try {
      // A separate chunk: three.js is fetched only when a card actually shows a scene.
      const { HomeScene } = await import('./scene/home-scene.js');
      if (generation !== this.sceneGeneration) return;
      scene = new HomeScene();
      await scene.load();
    } catch (error) {
      scene?.dispose();
      if (generation !== this.sceneGeneration) return;
      this.sceneStatus = {
        kind: 'failed',
        message: error instanceof Error ? error.message : String(error),
      };
      return;
    }
    if (generation !== this.sceneGeneration) {
      scene.dispose();
      return;
    }
    this.scene = scene;
    this.stage?.append(scene.canvas);
    this.observeStage();
    this.applyTheme();
    this.sceneStatus = { kind: 'ready' };
  }

  /** Frees the scene and its GPU resources; the next update starts a new one. */
  private teardownScene(): void {
    this.sceneGeneration += 1;
    this.intersectionObserver?.disconnect();
    this.resizeObserver?.disconnect();
    this.intersectionObserver = undefined;
    this.resizeObserver = undefined;
    if (this.frameRequest !== undefined) cancelAnimationFrame(this.frameRequest);
    this.frameRequest = undefined;
    this.renderPending = false;
    this.onScreen = false;
    if (this.scene !== undefined) {
      this.scene.canvas.remove();
      this.scene.dispose();
      this.scene = undefined;
    }
    this.sceneStatus = { kind: 'idle' };
  }

  private observeStage(): void {
    const stage = this.stage;
    if (stage === null) return;
    this.resizeObserver = new ResizeObserver(() => {
      // Resizing clears the canvas; drawing right away (resize observers run before paint)
      // avoids showing one empty frame.
      if (this.scene?.resize(stage.clientWidth, stage.clientHeight)) this.requestRender(true);
    });
    this.resizeObserver.observe(stage);
    this.intersectionObserver = new IntersectionObserver((entries) => {
      this.onScreen = entries.some((entry) => entry.isIntersecting);
      if (this.onScreen && this.renderPending) this.requestRender();
    });
    this.intersectionObserver.observe(stage);
  }

  private readonly onVisibilityChange = (): void => {
    if (document.visibilityState === 'visible' && this.renderPending) this.requestRender();
  };

  /** Reads the theme's colours as the browser resolved them and hands them to the scene. */
  private applyTheme(): void {
    const stage = this.stage;
    if (this.scene === undefined || stage === null) return;
    const style = getComputedStyle(stage);
    const theme: SceneTheme = { background: style.backgroundColor, foreground: style.color };
    if (this.scene.setTheme(theme)) this.requestRender();
  }

  /**
   * Asks for one frame: in the next animation frame, or at once when `now` is set. Frames for a
   * card that is off screen or in a hidden tab wait until it shows again.
   */
  private requestRender(now = false): void {
    this.renderPending = true;
    if (!this.onScreen || document.visibilityState !== 'visible') return;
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
    this.scene.render();
    this.dispatchEvent(new Event('roomcanvas-rendered'));
  }

  static override styles = css`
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
