/** What the card hands the 3D view and reads back from it: assets, options, values, theme. */
import type { Rgb, ScaleSpec } from '../colour-scale.js';
import type { CeilingMode } from '../const.js';
import type { DistanceAtlasSpec } from '../distance-atlas.js';
import type { Bundle, Vec3 } from '../home.js';
import type { LabelPlace } from '../label-placement.js';
import type { ScreenBox, ScreenPoint } from '../screen-geometry.js';
import type { RoomBoundary } from '../live.js';
import type { VolumeSettings } from './volume-pass.js';

/** Colours taken from the dashboard theme, as CSS colour strings the browser has resolved. */
export interface SceneTheme {
  /** The card's background; the backdrop and the far ground fade into it. */
  background: string;
  /** The theme's text colour; the ground, the context block and the labels follow it. */
  foreground: string;
}

/** The bundle's files as the element fetched them. */
export interface HomeAssets {
  bundle: Bundle;
  model: ArrayBuffer;
  structure: ArrayBuffer;
  /** For surfaces mode: the distance atlas section, its PNG files by name, and the IDW power. */
  distances?: {
    spec: DistanceAtlasSpec;
    images: Readonly<Record<string, ArrayBuffer>>;
    power: number;
    /** How openings to outside enter the field: as boundaries (default) or the paper's rule. */
    rule?: 'boundary' | 'outdoor';
    /** By the boundary rule, a sensor's weight in another room than its own (default 1). */
    otherRoomGain?: number;
  };
}

export interface SceneOptions {
  /** Height above each level's floor at which walls are cut open (m). */
  wallHeight: number;
  ceiling: CeilingMode;
  labels: boolean;
  sensors: boolean;
  /** What the distance field colours: the surfaces (default), the rooms' air, or a slice. */
  field?: 'surfaces' | 'volume' | 'slice';
  /** Volume view: the transfer function. */
  volume?: VolumeSettings;
  /** Slice view: height above each level's floor (m). */
  sliceHeight?: number;
}

/**
 * A room's chip as laid out in the current view: its box on the canvas (CSS px), and either the
 * label place it sits on or the leader line that leads from its room to it.
 */
export interface LabelLayout {
  room: string;
  /** The label place the chip sits on (its centre is the chip's); null: displaced. */
  place: LabelPlace | null;
  box: ScreenBox;
  /** The point of the room the chip refers to (bundle axes): its place's centre or a floor point. */
  anchor: Vec3;
  /** A displaced chip's leader line on the canvas, from the room's point to the chip's edge. */
  leader: { from: ScreenPoint; to: ScreenPoint } | null;
}

/** A point of an interpolated surface (bundle axes) and where its value is sampled. */
export interface SurfacePoint {
  room: string;
  point: Vec3;
  samplePoint: Vec3;
}

/** How one room is shown: its colour (null: the model's own colours) and its label's lines. */
export interface RoomDisplay {
  colour: Rgb | null;
  name: string;
  value: string;
  /**
   * The value the label shows, as a number (null or absent: none). The chips of the rooms whose
   * values lie furthest from the indoor median are laid out first.
   */
  reading?: number | null;
}

/** What the scene shows of the live values. Sensors: colour of the marker, null = greyed. */
export interface SceneValues {
  rooms: Readonly<Record<string, RoomDisplay>>;
  sensors: Readonly<Record<string, Rgb | null>>;
  /** Surfaces mode: each distance source's current value (null: none) and the colour scale. */
  surfaces?: {
    /** Each bundle sensor's value (null: none). */
    sources: Readonly<Record<string, number | null>>;
    /** Per room what its openings to outside add (null: nothing), at the outside field. */
    boundaries?: Readonly<Record<string, RoomBoundary | null>>;
    /** The outdoor value (the outside field's value off every room under the paper's rule). */
    outdoor?: number | null;
    scale: ScaleSpec;
    /** Whether the scale puts `comfort` at its middle. */
    diverging: boolean;
    /** The scale's colours from its low end to its high end, evenly spaced (sRGB). */
    ramp: readonly Rgb[];
    power: number;
  };
  /** Surfaces mode's threshold view over the range's steps; null: off; undefined: unchanged. */
  threshold?: ThresholdSteps | null;
}

/** The threshold view: the range's time steps, each step's length (s) and sources' values. */
export interface ThresholdSteps {
  value: number;
  below: boolean;
  steps: readonly {
    length: number;
    sources: Readonly<Record<string, number | null>>;
    boundaries?: Readonly<Record<string, RoomBoundary | null>>;
    outdoor?: number | null;
  }[];
  /** Colours at a share of 0 and of 1 (sRGB). */
  none: Rgb;
  full: Rgb;
}
