/**
 * Generated from preprocess/src/roomcanvas_preprocess/schemas/bundle.schema.json by
 * scripts/generate-types.mjs (npm run generate:types): do not edit.
 */
/* eslint-disable */

export type Sha256 = string;
/**
 * @minItems 3
 * @maxItems 3
 */
export type Vec3 = [number, number, number];
export type Id = string;
export type AxisVoxels = number;
export type PositiveInteger = number;

/**
 * Index of a RoomCanvas bundle. Positions are glTF axes in metres: X = plan x, Y = height above the ground, Z = -plan y. Polygons are plan (x, y) metres. See docs/bundle-format.md.
 */
export interface Bundle {
  format: 'roomcanvas-bundle';
  version: 1;
  generator: BundleGenerator;
  name: string;
  source_plan_sha256: Sha256;
  coordinates: BundleCoordinates;
  location: BundleLocation;
  context: BundleContext;
  levels: BundleLevel[];
  rooms: BundleRoom[];
  groups: BundleGroup[];
  openings: BundleOpening[];
  sensors: BundleSensor[];
  files: {
    [k: string]: BundleFile;
  };
  statistics: BundleStatistics;
  /**
   * The distance atlases (docs/distance-atlases.md): one geodesic distance field per sensor and the field 'outside' from the openings to outside, on one voxel grid; null for a geometry-only build. Every image is listed in 'files'.
   */
  distance_volumes: null | DistanceAtlas;
}
export interface BundleGenerator {
  name: string;
  version: string;
}
export interface BundleCoordinates {
  units: 'm';
  up: '+Y';
  plan_x: '+X';
  plan_y: '-Z';
  ground: number;
  north_angle_deg: number;
  north: Vec3;
}
export interface BundleLocation {
  latitude: number;
  longitude: number;
  elevation?: number;
}
export interface BundleContext {
  storeys_below: number;
}
export interface BundleLevel {
  id: Id;
  name: string;
  elevation: number;
  height: number;
  slab_thickness: number;
}
export interface BundleRoom {
  id: Id;
  name: string;
  level: Id;
  outdoor: boolean;
  group: string | null;
  ha_area: string | null;
  area_m2: number;
  volume_m3: number;
  polygon: [number, number][];
}
export interface BundleGroup {
  id: Id;
  rooms: Id[];
}
export interface BundleOpening {
  id: Id;
  type: 'door' | 'window' | 'passage';
  /**
   * @minItems 2
   * @maxItems 2
   */
  rooms: [Id | null, Id | null];
  level: Id;
  center: Vec3;
  width: number;
  height: number;
  sill: number;
  normal: Vec3;
  /**
   * Thermal transmittance U (W/m²K) of a window or door between an indoor room and outside; absent on other openings.
   */
  u_value?: number;
}
export interface BundleSensor {
  sensor: Id;
  name: string;
  level: Id;
  room?: Id;
  quantities: ('temperature' | 'humidity' | 'pressure' | 'contact')[];
  outdoor: boolean;
  opening?: Id;
  position: Vec3;
}
export interface BundleFile {
  size: number;
  sha256: Sha256;
}
export interface BundleStatistics {
  model_triangles: number;
  model_vertices: number;
  model_primitives?: number;
  model_triangles_by_kind?: {
    [k: string]: number;
  };
  structure_triangles: number;
  label_places?: number;
  [k: string]: unknown;
}
export interface DistanceAtlas {
  format: 'roomcanvas-distance-atlas';
  version: 1;
  unit_m: number;
  unreachable: 65535;
  encoding: 'lorenzo-mean-2bit' | 'x-delta-u16';
  mask?: AtlasPlane;
  stream_width?: number;
  grid: AtlasGrid;
  tiles: AtlasTiles;
  images: AtlasImage[];
  fields: {
    [k: string]: AtlasField;
  };
}
export interface AtlasPlane {
  image: string;
  channel: number;
}
export interface AtlasGrid {
  origin: Vec3;
  voxel_size: number;
  /**
   * @minItems 3
   * @maxItems 3
   */
  dims: [AxisVoxels, AxisVoxels, AxisVoxels];
  axis_order: 'zyx';
}
export interface AtlasTiles {
  slice_axis: 'z';
  tile_width: AxisVoxels;
  tile_height: AxisVoxels;
  columns: AxisVoxels;
  rows: AxisVoxels;
  width: PositiveInteger;
  height: PositiveInteger;
}
export interface AtlasImage {
  file: string;
  channels: 1 | 3;
}
export interface AtlasField {
  hi?: AtlasPlane;
  lo?: AtlasPlane;
  data?: Stream;
  position: null | Vec3;
}
export interface Stream {
  image: string;
  bytes: number;
}
