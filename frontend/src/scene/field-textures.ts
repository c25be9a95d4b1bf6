/**
 * The interpolated field on the GPU: the distance atlases decoded into the sources' distances
 * (CPU), the value volume baked from the sources' values (see value-volume.ts), the threshold
 * view's share volume baked in slices between tasks, and the colour ramp the shaders read.
 */
import {
  Color,
  Data3DTexture,
  DataTexture,
  HalfFloatType,
  LinearFilter,
  NearestFilter,
  RGBAFormat,
  RGFormat,
  SRGBColorSpace,
  type Texture,
  Vector2,
  Vector3,
  Vector4,
} from 'three';

import type { Rgb } from '../colour-scale.js';
import { OUTSIDE_FIELD, decodeField, imageSize } from '../distance-atlas.js';
import type { Bundle, Vec3 } from '../home.js';
import type { RoomBoundary } from '../live.js';
import { regionSources, roomRegions } from '../regions.js';
import { ShareBake, pickShareSteps } from '../share-volume.js';
import {
  ValueBaker,
  distanceSet,
  sampleValueVolume,
  type DistanceSet,
  type RegionTable,
} from '../value-volume.js';
import { SURFACE_OFFSET_VOXELS } from './shaders/home-surface.js';
import type { HomeAssets, SceneValues, ThresholdSteps } from './scene-types.js';

/** Surfaces where no source has a value (sRGB). */
const NO_VALUE_GREY: Rgb = [0.74, 0.74, 0.74];
/** Decoding distance fields yields to the page after this long (ms). */
const DECODE_SLICE_MS = 30;

/** Voxels of the threshold view's share bake per task (a few tens of ms on a slow CPU). */
const SHARE_SLICE_VOXELS = 20_000;

/** The field's shader uniforms: the value volume, where it lies, and the colour scale. */
export function fieldUniforms() {
  return {
    valueVolume: { value: null as Texture | null },
    valueReference: { value: 0 },
    atlasOrigin: { value: new Vector3() },
    atlasExtent: { value: new Vector3(1, 1, 1) },
    surfaceOffset: { value: 0.075 },
    scaleRamp: { value: null as Texture | null },
    scaleParams: { value: new Vector4(16, 21, 26, 9) },
    scaleFlags: { value: new Vector2(1, 0) },
    noValueColour: { value: new Color().setRGB(...NO_VALUE_GREY, SRGBColorSpace) },
  };
}

export type FieldUniforms = ReturnType<typeof fieldUniforms>;

/**
 * A value (or share) volume as the shaders read it: RG half floats over the atlas grid, texel
 * (i, j, k) = voxel [k][j][i], filtered trilinearly.
 */
function valueVolumeTexture(texels: Uint16Array, [nx, ny, nz]: Vec3): Data3DTexture {
  const texture = new Data3DTexture(texels, nx, ny, nz);
  texture.format = RGFormat;
  texture.type = HalfFloatType;
  texture.minFilter = LinearFilter;
  texture.magFilter = LinearFilter;
  texture.unpackAlignment = 1;
  texture.needsUpdate = true;
  return texture;
}

/**
 * The byte planes of a PNG, decoded by the browser exactly: no premultiplication, no colour
 * conversion (the atlases have no alpha and no colour chunks). One plane per RGB channel.
 */
async function decodeImagePlanes(
  buffer: ArrayBuffer,
  width: number,
  height: number,
): Promise<Uint8Array[]> {
  const bitmap = await createImageBitmap(new Blob([buffer], { type: 'image/png' }), {
    premultiplyAlpha: 'none',
    colorSpaceConversion: 'none',
  });
  if (bitmap.width !== width || bitmap.height !== height) {
    bitmap.close();
    throw new Error('a distance atlas image has the wrong size.');
  }
  const canvas = new OffscreenCanvas(width, height);
  const context = canvas.getContext('2d', { willReadFrequently: true });
  if (context === null) throw new Error('no 2D canvas to read the distance atlases.');
  context.drawImage(bitmap, 0, 0);
  bitmap.close();
  const { data } = context.getImageData(0, 0, width, height, { colorSpace: 'srgb' });
  return [0, 1, 2].map((channel) => {
    const plane = new Uint8Array(width * height);
    for (let p = 0; p < plane.length; p += 1) plane[p] = data[p * 4 + channel] ?? 0;
    return plane;
  });
}

type Distances = NonNullable<HomeAssets['distances']>;

export class FieldTextures {
  /** Whether the sources' values have been handed over once (before, the volume is empty). */
  private hasSourceValues = false;
  private scaleKey = '';
  /** The IDW power of the shown values (from the answer). */
  private idwPower: number;
  /** The baked value volume's texture, and the threshold view's share volume while it is on. */
  private readonly valueTexture: Data3DTexture;
  private shareTexture: Data3DTexture | undefined;
  private shareKey = '';
  /** Whether the shares, not the values, are on screen. */
  private sharesShown = false;
  /** The share bake under way (sliced over tasks), and the timer of its next slice. */
  private shareBake: ShareBake | undefined;
  private shareTimer: ReturnType<typeof setTimeout> | undefined;
  /** Region of every voxel (0: no room, 1 + i: the bundle's room i) and how openings enter. */
  private readonly voxelRegions: Uint8Array;
  private readonly fieldRule: 'boundary' | 'outdoor';
  private readonly otherRoomGain: number;
  /** The last region table handed to the baker, and its gains as a key. */
  private regionTable: RegionTable | undefined;
  private regionKey = '';
  private disposed = false;

  /**
   * Decodes the distance atlases and keeps every source's distances on the CPU (interleaved
   * uint16, see value-volume.ts); the shader reads one RG half-float 3D texture of the baked
   * value, filled by `updateSurfaces` whenever the sources' values change.
   */
  static async load(
    distances: Distances,
    bundle: Bundle,
    uniforms: FieldUniforms,
    onAsyncBake: () => void,
  ): Promise<FieldTextures> {
    const { spec, images } = distances;
    const planes = new Map<string, Uint8Array[]>();
    for (const image of spec.images) {
      const buffer = images[image.file];
      if (buffer === undefined) throw new Error(`the distance atlas ${image.file} is missing.`);
      planes.set(image.file, await decodeImagePlanes(buffer, ...imageSize(spec, image.file)));
    }
    const plane = (ref: { image: string; channel: number }): Uint8Array => {
      const p = planes.get(ref.image)?.[ref.channel];
      if (p === undefined)
        throw new Error(`the distance atlas ${ref.image} has no channel ${ref.channel}.`);
      return p;
    };
    const ids = Object.keys(spec.fields).filter((id) => id !== OUTSIDE_FIELD);
    if (OUTSIDE_FIELD in spec.fields) ids.push(OUTSIDE_FIELD);
    // Each field takes a few milliseconds on a phone: yield to the page every ~30 ms, so that
    // decoding them all is no long task.
    const fields: Uint16Array[] = [];
    let since = performance.now();
    for (const id of ids) {
      fields.push(decodeField(spec, id, plane));
      if (performance.now() - since > DECODE_SLICE_MS) {
        await new Promise((resolve) => setTimeout(resolve, 0));
        since = performance.now();
      }
    }
    return new FieldTextures(distances, bundle, ids, fields, uniforms, onAsyncBake);
  }

  private readonly distanceSet: DistanceSet;
  private readonly valueBaker: ValueBaker;

  private constructor(
    distances: Distances,
    private readonly bundle: Bundle,
    /** Distance sources in texture order (sensor ids, then the outside field). */
    private readonly sourceIds: readonly string[],
    fields: Parameters<typeof distanceSet>[2],
    private readonly uniforms: FieldUniforms,
    /** Called when a share bake finished in a later task (the owner draws a frame). */
    private readonly onAsyncBake: () => void,
  ) {
    const { spec } = distances;
    this.distanceSet = distanceSet(spec, [...sourceIds], fields);
    this.fieldRule = distances.rule ?? 'boundary';
    this.otherRoomGain = distances.otherRoomGain ?? 1;
    this.voxelRegions = roomRegions(spec.grid, bundle.rooms, bundle.levels);
    const [nx, ny, nz] = spec.grid.dims;
    this.valueBaker = new ValueBaker(this.distanceSet, distances.power);
    this.valueTexture = valueVolumeTexture(this.valueBaker.volume.texels, [nx, ny, nz]);
    this.idwPower = distances.power;
    const u = uniforms;
    u.valueVolume.value = this.valueTexture;
    u.atlasOrigin.value.set(...spec.grid.origin);
    u.atlasExtent.value.set(nx, ny, nz).multiplyScalar(spec.grid.voxel_size);
    u.surfaceOffset.value = spec.grid.voxel_size * SURFACE_OFFSET_VOXELS;
  }

  /** How far from a surface the shader samples its value (m, along the normal). */
  get surfaceOffset(): number {
    return this.uniforms.surfaceOffset.value;
  }

  /** Hands the sources' values and the colour scale to the surfaces shader. */
  updateSurfaces(surfaces: NonNullable<SceneValues['surfaces']>): boolean {
    const u = this.uniforms;
    let changed = false;
    const values = this.sourceIds.map((id) => surfaces.sources[id] ?? null);
    const baker = this.valueBaker;
    this.idwPower = surfaces.power;
    const regions = this.regionsFor(surfaces.boundaries ?? {}, surfaces.outdoor ?? null);
    if (
      baker.update(values, surfaces.power, regions.table, regions.values) ||
      !this.hasSourceValues
    ) {
      this.hasSourceValues = true;
      this.valueTexture.needsUpdate = true;
      // While the threshold view shows its shares, the values wait in their own texture.
      if (!this.sharesShown) {
        u.valueReference.value = baker.volume.reference;
        changed = true;
      }
    }
    if (this.sharesShown) return changed;
    const scale = surfaces.scale;
    const scaleKey = JSON.stringify([scale, surfaces.diverging, surfaces.ramp.length]);
    if (scaleKey !== this.scaleKey) {
      this.scaleKey = scaleKey;
      u.scaleParams.value.set(scale.min, scale.comfort, scale.max, scale.steps);
      u.scaleFlags.value.set(surfaces.diverging ? 1 : 0, scale.discrete ? 1 : 0);
      this.setRamp((t) => surfaces.ramp[Math.round(t * (surfaces.ramp.length - 1))] ?? [0, 0, 0]);
      changed = true;
    }
    return changed;
  }

  /** The interpolated value the shader shows at a sample point, null where it draws grey. */
  valueAt(samplePoint: Vec3): number | null {
    if (!this.hasSourceValues) return null;
    return sampleValueVolume(this.distanceSet, this.valueBaker.volume, samplePoint);
  }

  /**
   * Which sources reach each region and how strongly, and the outside field's value per region
   * (`regionSources`); the table object stays the same while the gains do, so the baker bakes
   * in full only when they change.
   */
  private regionsFor(
    boundaries: Readonly<Record<string, RoomBoundary | null>>,
    outdoor: number | null,
  ): { table: RegionTable; values: (number | null)[] } {
    const bundle = this.bundle;
    const { count, gains, values, boundary } = regionSources(
      bundle.rooms,
      bundle.sensors,
      this.sourceIds,
      OUTSIDE_FIELD,
      this.fieldRule,
      boundaries,
      outdoor,
      this.otherRoomGain,
    );
    const key = gains.join();
    if (key !== this.regionKey || this.regionTable === undefined) {
      this.regionKey = key;
      this.regionTable = { regions: this.voxelRegions, count, gains, boundary };
    }
    return { table: this.regionTable, values };
  }

  /** The shaders' 256 × 1 colour ramp: `colourAt(t)` for t from 0 to 1 (sRGB). */
  private setRamp(colourAt: (t: number) => Rgb): void {
    const u = this.uniforms;
    const texels = new Uint8Array(256 * 4);
    for (let i = 0; i < 256; i += 1) {
      const [r, g, b] = colourAt(i / 255);
      texels.set([Math.round(r * 255), Math.round(g * 255), Math.round(b * 255), 255], i * 4);
    }
    u.scaleRamp.value?.dispose();
    const texture = new DataTexture(texels, 256, 1, RGBAFormat);
    texture.colorSpace = SRGBColorSpace;
    // 256 steps are finer than the eye sees on a ramp: the nearest texel is one fetch where
    // filtering a 256 × 1 texture reads four.
    texture.minFilter = NearestFilter;
    texture.magFilter = NearestFilter;
    texture.needsUpdate = true;
    u.scaleRamp.value = texture;
  }

  /**
   * The threshold view (null: off): bakes, per voxel, the share of the range's time the
   * interpolated value was above (or below) the threshold into a volume of its own, and shows
   * it in place of the values, on a ramp from `none` (share 0) to `full` (share 1). Off, the
   * values' volume and scale come back. Returns whether a render is due.
   */
  showShares(threshold: ThresholdSteps | null): boolean {
    const u = this.uniforms;
    if (threshold === null) {
      if (this.shareKey === '') return false;
      this.shareKey = '';
      this.stopShareBake();
      if (!this.sharesShown) return false;
      this.sharesShown = false;
      u.valueVolume.value = this.valueTexture;
      u.valueReference.value = this.valueBaker.volume.reference;
      // The next values bring their scale back.
      this.scaleKey = '';
      return true;
    }
    const ids = this.sourceIds;
    let table: RegionTable | undefined;
    const steps = pickShareSteps(threshold.steps).map((step) => {
      const regions = this.regionsFor(step.boundaries ?? {}, step.outdoor ?? null);
      // Every step's rooms weigh their openings the same (windows count as closed in history).
      table ??= regions.table;
      return {
        length: step.length,
        values: ids.map((id) => step.sources[id] ?? null),
        boundaryValues: regions.values,
      };
    });
    const key = JSON.stringify([
      threshold.value,
      threshold.below,
      threshold.none,
      threshold.full,
      steps,
      this.idwPower,
    ]);
    if (key === this.shareKey) return false;
    this.shareKey = key;
    // The bake takes voxels × steps × sources multiply-adds (about a second for a week of hours
    // in the example home on a slow CPU): it runs in slices between tasks, so the page stays
    // responsive, and the shares replace what is shown when it is done.
    if (this.shareTimer !== undefined) clearTimeout(this.shareTimer);
    const bake = new ShareBake(
      this.distanceSet,
      steps,
      threshold.value,
      threshold.below,
      this.idwPower,
      undefined,
      table,
    );
    this.shareBake = bake;
    let applied = false;
    let synchronous = true;
    const slice = (): void => {
      this.shareTimer = undefined;
      if (this.disposed || this.shareBake !== bake) return;
      if (!bake.run(SHARE_SLICE_VOXELS)) {
        this.shareTimer = setTimeout(slice, 0);
        return;
      }
      this.shareBake = undefined;
      if (this.shareKey !== key) return;
      this.applyShares(bake.texels, threshold);
      applied = true;
      // A bake that ends in a later task asks for the frame itself.
      if (!synchronous) this.onAsyncBake();
    };
    slice();
    synchronous = false;
    return applied;
  }

  /** Shows baked shares: their texture in place of the values', on the share ramp. */
  private applyShares(texels: Uint16Array, threshold: ThresholdSteps): void {
    const u = this.uniforms;
    const [nx, ny, nz] = this.distanceSet.dims;
    this.shareTexture?.dispose();
    const texture = valueVolumeTexture(texels, [nx, ny, nz]);
    this.shareTexture = texture;
    this.sharesShown = true;
    u.valueVolume.value = texture;
    u.valueReference.value = 0;
    // Shares 0..1 on a plain sequential ramp.
    u.scaleParams.value.set(0, 0.5, 1, 9);
    u.scaleFlags.value.set(0, 0);
    const { none, full } = threshold;
    this.setRamp((t) => [
      none[0] + (full[0] - none[0]) * t,
      none[1] + (full[1] - none[1]) * t,
      none[2] + (full[2] - none[2]) * t,
    ]);
  }

  private stopShareBake(): void {
    this.shareBake = undefined;
    if (this.shareTimer !== undefined) clearTimeout(this.shareTimer);
    this.shareTimer = undefined;
  }

  dispose(): void {
    this.disposed = true;
    this.stopShareBake();
    this.valueTexture.dispose();
    this.shareTexture?.dispose();
    this.uniforms.scaleRamp.value?.dispose();
  }
}
