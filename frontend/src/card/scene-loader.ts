/**
 * Builds a card's 3D view: asks the integration for the home, fetches its files (and the distance
 * atlases when the mode shows the field) with progress, and loads them into a new `HomeScene`
 * from the scene's lazy chunk. Also the parts of the config the scene is built from.
 */
import type { ScaleSpec } from '../colour-scale.js';
import type { ResolvedCardConfig } from '../config/card-config.js';
import { fetchHomeFiles, requestHome } from '../home-loader.js';
import { isReadableAtlas, type HomeAnswer } from '../home.js';
import type { HomeScene } from '../scene/home-scene.js';
import type { VolumeSettings } from '../scene/volume-pass.js';
import { defaultThreshold, transferUniform } from '../transfer-function.js';
import type { HomeAssistant } from '../types.js';
import { FIELD_MODES } from './status.js';

export interface LoadedScene {
  home: HomeAnswer;
  scene: HomeScene;
  /** Whether the scene colours surfaces by interpolation (a field mode with atlases). */
  surfaces: boolean;
}

export interface LoadHooks {
  /** The home is known; its files are still to come. */
  home(home: HomeAnswer): void;
  progress(loaded: number, total: number): void;
  /** Whether the load is still wanted (the card was not torn down meanwhile). */
  current(): boolean;
}

/** The scene's lazy chunk (scene-chunk.ts). */
export type SceneChunk = typeof import('./scene-chunk.js');

/**
 * Loads the home of `config` into a new scene; undefined when the load is no longer wanted.
 * `settings` gives the scene's slice height and volume settings once the scene's chunk is in
 * (the colour scale and the card's values come with it, see scene-feed.ts).
 * Throws a readable error when it fails.
 */
export async function loadScene(
  hass: HomeAssistant,
  config: ResolvedCardConfig,
  settings: (chunk: SceneChunk) => { sliceHeight: number; volume: VolumeSettings | undefined },
  hooks: LoadHooks,
): Promise<LoadedScene | undefined> {
  let scene: HomeScene | undefined;
  try {
    // A separate chunk: three.js is fetched only when a card actually shows a scene, and in
    // parallel with the home's files. The steps are marked for the browser's performance tools
    // (User Timing), up to the first coloured frame (scene/first-frame.ts).
    const sceneModule = import('./scene-chunk.js');
    const home = await requestHome(hass, config.entry);
    performance.mark('roomcanvas-home-answered');
    if (!hooks.current()) return undefined;
    hooks.home(home);
    const atlas = home.bundle.distance_volumes;
    const surfaces = FIELD_MODES.has(config.mode) && isReadableAtlas(atlas) ? atlas : undefined;
    const files = await fetchHomeFiles(
      hass,
      home,
      (loaded, total) => {
        hooks.progress(loaded, total);
      },
      surfaces?.images.map((image) => image.file) ?? [],
    );
    performance.mark('roomcanvas-files-fetched');
    const chunk = await sceneModule;
    if (!hooks.current()) return undefined;
    const { sliceHeight, volume } = settings(chunk);
    scene = new chunk.HomeScene();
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
                otherRoomGain: home.boundaries.other_room_gain,
              },
            }),
      },
      {
        wallHeight: config.wall_height,
        ceiling: config.ceiling,
        labels: config.labels,
        sensors: config.sensors,
        field: fieldOf(config),
        sliceHeight,
        ...(volume === undefined ? {} : { volume }),
      },
    );
    performance.mark('roomcanvas-scene-built');
    if (!hooks.current()) {
      scene.dispose();
      return undefined;
    }
    return { home, scene, surfaces: surfaces !== undefined };
  } catch (error) {
    scene?.dispose();
    throw error;
  }
}

/** The volume view's transfer function in the user's unit, or undefined in other modes. */
export function volumeSettings(
  config: ResolvedCardConfig,
  scale: ScaleSpec | undefined,
): VolumeSettings | undefined {
  if (config.mode !== 'volume' || scale === undefined) return undefined;
  const { min, comfort, max } = scale;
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

/** The parts of the config the scene is built from (the rest only recolours it). */
export function sceneKeyOf(config: ResolvedCardConfig): string {
  return JSON.stringify([
    fieldOf(config),
    config.entry,
    config.wall_height,
    config.ceiling,
    config.labels,
    config.sensors,
  ]);
}

/** Which view of the field the scene builds. */
function fieldOf(config: ResolvedCardConfig): 'surfaces' | 'volume' | 'slice' {
  return config.mode === 'volume' || config.mode === 'slice' ? config.mode : 'surfaces';
}

/** The key of what the scene is built from in a home: its files, window rule and IDW power. */
export function homeKeyOf(home: HomeAnswer): string {
  return JSON.stringify([home.files, home.boundaries, home.idw_power]);
}

/**
 * After the entry reloaded: whether what the scene of `shown` is built from changed (the
 * bundle's files, the window rule, the weighting power). False while the home is not back yet:
 * the next values after a reload ask again.
 */
export async function homeChanged(
  hass: HomeAssistant,
  entry: string | undefined,
  shown: HomeAnswer,
): Promise<boolean> {
  try {
    return homeKeyOf(await requestHome(hass, entry)) !== homeKeyOf(shown);
  } catch {
    return false;
  }
}
