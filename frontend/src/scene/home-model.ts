/**
 * The home's geometry as the scene draws it: the glTF model merged into one mesh per kind (each
 * vertex tagged with its room's slot), the rooms' volumes and the label places of the structure.
 */
import {
  BufferAttribute,
  type BufferGeometry,
  Box3,
  Group,
  type Material,
  Mesh,
  type Object3D,
} from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { mergeGeometries } from 'three/addons/utils/BufferGeometryUtils.js';

import type { Bundle, Vec3 } from '../home.js';
import type { LabelPlace } from '../label-placement.js';
import { roomOfSlot } from './geometry.js';
import {
  baseHeight,
  keepOccludedGround,
  lowerWallLabels,
  lowerWallTops,
  raiseToBase,
} from './level-cuts.js';
import { MAX_ROOMS } from './shaders/home-surface.js';
import type { SceneOptions } from './scene-types.js';
import type { MaterialOptions, SurfaceMaterials } from './surface-materials.js';

export function isMesh(object: Object3D): object is Mesh {
  return (object as Partial<Mesh>).isMesh === true;
}

export function materialsOf(object: Object3D): Material[] {
  const material = (object as { material?: Material | Material[] }).material;
  if (material === undefined) return [];
  return Array.isArray(material) ? material : [material];
}

/** Frees the geometries and materials of an object tree. */
export function disposeObjectTree(root: Object3D): void {
  root.traverse((object) => {
    if (isMesh(object)) object.geometry.dispose();
    for (const material of materialsOf(object)) material.dispose();
  });
}

/** Parses the bundle's model and structure files (glTF binary). */
export async function parseHomeFiles(
  model: ArrayBuffer,
  structure: ArrayBuffer,
): Promise<{ model: Object3D; structure: Object3D }> {
  const loader = new GLTFLoader();
  const [modelGltf, structureGltf] = await Promise.all([
    loader.parseAsync(model, ''),
    loader.parseAsync(structure, ''),
  ]).catch((error: unknown) => {
    throw new Error(
      `the home's model files are damaged (${error instanceof Error ? error.message : String(error)}).`,
    );
  });
  return { model: modelGltf.scene, structure: structureGltf.scene };
}

function toIndexed(geometry: BufferGeometry): BufferGeometry {
  if (geometry.index !== null) return geometry;
  const count = geometry.getAttribute('position').count;
  geometry.setIndex(Array.from({ length: count }, (_, i) => i));
  return geometry;
}

export class HomeModel {
  /** The merged meshes, one per kind (in the scene). */
  readonly group = new Group();
  readonly meshesByKind = new Map<string, Mesh>();
  /** Each room's slot in the shaders' colour table, in bundle order. */
  readonly roomSlots = new Map<string, number>();
  /** The rooms' air volumes (not drawn; for framing, picking and the volume view's box). */
  readonly roomVolumes: Mesh[] = [];
  /** Every label place the structure offers (wall places lowered below the cut). */
  readonly labelPlaces: LabelPlace[] = [];
  /** Where the drawn model ends below (the plinth's foot and the ground; see `baseHeight`). */
  readonly base: number;

  constructor(readonly bundle: Bundle) {
    this.base = baseHeight(bundle.levels);
    bundle.rooms.slice(0, MAX_ROOMS).forEach((room, index) => this.roomSlots.set(room.id, index));
  }

  /** Merges the model into one mesh per kind, each vertex tagged with its room's slot. */
  buildMeshes(
    model: Object3D,
    materials: SurfaceMaterials,
    options: SceneOptions,
    materialOptions: MaterialOptions,
  ): void {
    model.updateMatrixWorld(true);
    const parts = new Map<
      string,
      { geometries: BufferGeometry[]; material: Material | undefined }
    >();
    model.traverse((object) => {
      if (!isMesh(object)) return;
      const { kind, room } = object.userData as { kind?: string; room?: string };
      if (kind === undefined) return;
      const geometry = object.geometry.clone();
      geometry.applyMatrix4(object.matrixWorld);
      for (const name of Object.keys(geometry.attributes)) {
        if (!['position', 'normal', 'color'].includes(name)) geometry.deleteAttribute(name);
      }
      const count = geometry.getAttribute('position').count;
      if (!geometry.hasAttribute('color')) {
        geometry.setAttribute('color', new BufferAttribute(new Float32Array(count * 3).fill(1), 3));
      }
      const slot = room === undefined ? -1 : (this.roomSlots.get(room) ?? -1);
      geometry.setAttribute(
        'roomIndex',
        new BufferAttribute(new Float32Array(count).fill(slot), 1),
      );
      const entry = parts.get(kind) ?? { geometries: [], material: materialsOf(object)[0] };
      entry.geometries.push(geometry);
      parts.set(kind, entry);
    });
    for (const [kind, { geometries, material }] of parts) {
      if (kind === 'ceiling' && options.ceiling === 'hidden') {
        for (const geometry of geometries) geometry.dispose();
        continue;
      }
      // mergeGeometries returns null when the parts' attributes do not match.
      const merged = mergeGeometries(geometries.map(toIndexed)) as BufferGeometry | null;
      for (const geometry of geometries) geometry.dispose();
      if (merged === null) continue;
      if (kind === 'wall_top') lowerWallTops(merged, this.bundle.levels, options.wallHeight);
      raiseToBase(merged, this.base);
      if (kind === 'ground') keepOccludedGround(merged);
      const mesh = new Mesh(
        merged,
        kind === 'ground' ? materials.ground() : materials.surface(kind, material, materialOptions),
      );
      mesh.name = kind;
      mesh.userData = { kind };
      const casts = kind !== 'window' && kind !== 'ground' && kind !== 'ceiling';
      mesh.castShadow = casts;
      // The ground is unlit (its baked occlusion is its shading); the shadow catcher adds the
      // home's shadow where it falls. Shading the whole ground per pixel costs most of a frame.
      // The facade and the context block face away from what could shade them (their own
      // shading comes from the light's angle), so they skip the shadow lookups too.
      mesh.receiveShadow = !['window', 'ground', 'facade', 'context'].includes(kind);
      if (casts) mesh.customDepthMaterial = materials.depth(kind);
      // Glass after everything opaque; the large ground and context block after the home, so the
      // depth test rejects their hidden pixels before they are shaded (cheap on weak GPUs).
      if (kind === 'window') mesh.renderOrder = 2;
      else if (kind === 'ground' || kind === 'context') mesh.renderOrder = 1;
      this.meshesByKind.set(kind, mesh);
      this.group.add(mesh);
    }
  }

  /** Reads the rooms' volumes and the label places from the structure file, then frees it. */
  readStructure(structure: Object3D, wallHeight: number): void {
    structure.updateMatrixWorld(true);
    const volumes: Mesh[] = [];
    structure.traverse((object) => {
      const extras = object.userData as Record<string, unknown>;
      if (extras.kind === 'room' && isMesh(object)) {
        volumes.push(object);
      } else if (extras.kind === 'label') {
        const place = extras as unknown as {
          room: string;
          placement: LabelPlace['placement'];
          origin: Vec3;
          direction: Vec3;
          up: Vec3;
          forward: Vec3;
          max_length: number;
          height: number;
        };
        this.labelPlaces.push({
          room: place.room,
          placement: place.placement,
          origin: place.origin,
          direction: place.direction,
          up: place.up,
          forward: place.forward,
          maxLength: place.max_length,
          height: place.height,
        });
      }
    });
    for (const volume of volumes) {
      const mesh = new Mesh(volume.geometry.clone());
      mesh.applyMatrix4(volume.matrixWorld);
      mesh.userData = { room: (volume.userData as { room: string }).room };
      mesh.updateMatrixWorld(true);
      this.roomVolumes.push(mesh);
    }
    disposeObjectTree(structure);
    lowerWallLabels(this.labelPlaces, this.bundle, wallHeight);
  }

  /** The box of the rooms' volumes (empty without rooms). */
  roomsBox(): Box3 {
    const box = new Box3();
    for (const volume of this.roomVolumes) box.expandByObject(volume);
    return box;
  }

  /**
   * The box of the home as the initial view shows it: every drawn part but the ground, up to the
   * highest cut when the ceilings are hidden (`cutTop`).
   */
  shownBox(cutTop: number | undefined): Box3 {
    const box = this.castersBox();
    if (!box.isEmpty() && cutTop !== undefined)
      box.max.y = Math.max(box.min.y, Math.min(box.max.y, cutTop));
    return box;
  }

  /** The box of everything that casts a shadow on the ground (all but the ground). */
  castersBox(): Box3 {
    const box = new Box3();
    for (const [kind, mesh] of this.meshesByKind) if (kind !== 'ground') box.expandByObject(mesh);
    return box;
  }

  /** The room whose slot is `slot`, or null. */
  roomOfSlot(slot: number): string | null {
    return roomOfSlot(this.roomSlots, slot);
  }

  dispose(): void {
    for (const mesh of this.meshesByKind.values()) mesh.geometry.dispose();
    for (const volume of this.roomVolumes) volume.geometry.dispose();
    this.group.clear();
  }
}
