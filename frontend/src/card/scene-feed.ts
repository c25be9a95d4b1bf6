/**
 * What the card hands its scene and shows in its legend: the unit, the colour scale in force
 * (its range kept between updates, see range-keeper.ts), the values of the shown time in the
 * scene's form (scene-values.ts), passed on only where they changed, the theme's colours, and
 * the sun's place at the shown time (sun-tracker.ts). In the scene's chunk.
 */
import { nothing, type TemplateResult } from 'lit';

import { scaleSpecOf, type RangeKind } from '../colour-range.js';
import type { ScaleSpec } from '../colour-scale.js';
import type { ResolvedCardConfig } from '../config/card-config.js';
import { unitOf, type HomeAnswer } from '../home.js';
import type { LiveValues } from '../live.js';
import type { Translate } from '../localize/localize.js';
import type { HomeScene, SceneTheme, SceneValues } from '../scene/home-scene.js';
import { SunTracker } from '../sun-tracker.js';
import type { ShownTime } from '../time/live-time.js';
import type { HomeAssistant } from '../types.js';
import { renderLegend, renderShareLegend } from './legend.js';
import { RangeKeeper, indoorValues } from './range-keeper.js';
import { volumeSettings } from './scene-loader.js';
import { sceneUpdate, sceneValues, shownRoomValues } from './scene-values.js';

/** What the feed reads of the card, at the time it is asked. */
export interface FeedSource {
  scene(): HomeScene | undefined;
  home(): HomeAnswer | undefined;
  config(): ResolvedCardConfig | undefined;
  hass(): HomeAssistant | undefined;
  live(): LiveValues | undefined;
  time(): ShownTime;
  /** Whether the scene colours surfaces by interpolation (surfaces mode with atlases). */
  surfaces(): boolean;
  /** The slice height set with the card's slider (m); undefined: the config's. */
  sliceHeight(): number | undefined;
  /** The element whose resolved colours are the theme's. */
  stage(): HTMLElement | null;
  requestRender(): void;
  /** The values shown changed: the value bubble reads them again. */
  changed(): void;
}

/** The colour scale in force, with its unit and what decided its range. */
export interface ScaleInForce {
  spec: ScaleSpec;
  unit: string;
  kind: RangeKind;
}

export class SceneFeed {
  /** What the scene shows now. */
  private shown: SceneValues | undefined;
  /** The theme colours last handed to the scene. */
  private themeKey = '';
  /** The colour scale's range, kept between updates so it moves only when it must. */
  private readonly range = new RangeKeeper();
  /** Keeps the scene's sun at its place at the shown time. */
  private readonly sun = new SunTracker();

  constructor(private readonly source: FeedSource) {}

  /** What the scene shows now (undefined until handed over). */
  get values(): SceneValues | undefined {
    return this.shown;
  }

  /** A new scene, or none: everything is handed over anew, and the sun stops. */
  reset(): void {
    this.shown = undefined;
    this.themeKey = '';
    this.sun.stop();
  }

  /**
   * Puts the sun at its place, and again once a minute in live mode, calling `tick` then (the
   * time bar's clock moved), until `reset()`.
   */
  startSun(tick: () => void): void {
    this.sun.start(() => {
      if (this.source.time().mode !== 'live') return;
      this.updateSun();
      tick();
    });
    this.updateSun();
  }

  /** Puts the sun where it stands at the shown time (live: now) and the home's location. */
  updateSun(): void {
    const scene = this.source.scene();
    const location = this.source.home()?.bundle.location;
    if (scene === undefined || location === undefined) return;
    if (this.sun.update(scene, location, this.source.time().shownTimeMs())) {
      this.source.requestRender();
    }
  }

  /** The unit the values are shown in. */
  unit(): string | undefined {
    const config = this.source.config();
    const hass = this.source.hass();
    return config === undefined || hass === undefined ? undefined : unitOf(config.quantity, hass);
  }

  /** The colour scale in force: the config's, its range spanning the indoor values shown. */
  scaleSpec(): ScaleInForce | undefined {
    const config = this.source.config();
    const home = this.source.home();
    const unit = this.unit();
    if (config === undefined || unit === undefined) return undefined;
    const live = this.source.live();
    const values =
      home === undefined ? [] : indoorValues(home, config.quantity, live, this.source.time());
    const range = this.range.update(config, config.quantity, unit, values);
    return { spec: scaleSpecOf(config, range), unit, kind: range.kind };
  }

  /** Computes what the scene shows and hands over what changed. */
  push(): void {
    const scene = this.source.scene();
    const home = this.source.home();
    const config = this.source.config();
    const hass = this.source.hass();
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
      surfaces: this.source.surfaces(),
      live: this.source.live(),
      time: this.source.time(),
    });
    let settingsChanged = false;
    const volume = volumeSettings(config, scale.spec);
    if (volume !== undefined && scene.setVolumeSettings(volume)) settingsChanged = true;
    if (scene.setSliceHeight(this.source.sliceHeight() ?? config.slice_height)) {
      settingsChanged = true;
    }
    if (settingsChanged) this.source.requestRender();
    const update = sceneUpdate(this.shown, next);
    this.shown = next;
    if (scene.update(update)) this.source.requestRender();
    this.source.changed();
  }

  /** Reads the theme's colours as the browser resolved them and hands them to the scene. */
  applyTheme(): void {
    const scene = this.source.scene();
    const stage = this.source.stage();
    if (scene === undefined || stage === null) return;
    const style = getComputedStyle(stage);
    const theme: SceneTheme = { background: style.backgroundColor, foreground: style.color };
    const key = `${theme.background}|${theme.foreground}`;
    if (key === this.themeKey) return;
    this.themeKey = key;
    if (scene.setTheme(theme)) {
      // Labels are drawn in the theme's colours: hand them over again.
      this.shown = undefined;
      this.push();
      this.source.requestRender();
    }
  }

  /** The legend of the colouring in force (none in plain mode). */
  legend(t: Translate): TemplateResult | typeof nothing {
    const config = this.source.config();
    const home = this.source.home();
    const scale = this.scaleSpec();
    if (config === undefined || home === undefined || scale === undefined) return nothing;
    if (config.mode === 'plain') return nothing;
    const language = this.source.hass()?.language ?? 'en';
    const time = this.source.time();
    if (time.mode === 'history' && time.threshold.enabled) {
      // The threshold view colours shares of the time, not values.
      return renderShareLegend(time.threshold, scale.unit, language, t);
    }
    const live = this.source.live();
    const values = Object.values(shownRoomValues(home, config.quantity, live, time));
    return renderLegend(config.quantity, scale, values, language, t);
  }
}
