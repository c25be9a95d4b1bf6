/**
 * Writes the card's TypeScript types of bundle.json (src/generated/bundle.ts) from the bundle's
 * JSON Schema, the contract's source: `npm run generate:types`. A unit test regenerates them in
 * memory and fails when the committed file differs. Types only: nothing of it reaches the build.
 */
import { readFile, writeFile } from 'node:fs/promises';
import { fileURLToPath } from 'node:url';
import { compile } from 'json-schema-to-typescript';
/** @typedef {import('json-schema-to-typescript').JSONSchema} JSONSchema */
import * as prettier from 'prettier';

export const SCHEMA_FILE = fileURLToPath(
  new URL('../../preprocess/src/roomcanvas_preprocess/schemas/bundle.schema.json', import.meta.url),
);
export const TYPES_FILE = fileURLToPath(new URL('../src/generated/bundle.ts', import.meta.url));

/** Type names of the schema's parts (JSON pointer below the root -> interface name). */
const NAMES = {
  'properties/generator': 'BundleGenerator',
  'properties/coordinates': 'BundleCoordinates',
  'properties/location': 'BundleLocation',
  'properties/context': 'BundleContext',
  'properties/levels/items': 'BundleLevel',
  'properties/rooms/items': 'BundleRoom',
  'properties/groups/items': 'BundleGroup',
  'properties/openings/items': 'BundleOpening',
  'properties/sensors/items': 'BundleSensor',
  'properties/files/additionalProperties': 'BundleFile',
  'properties/statistics': 'BundleStatistics',
  '$defs/vec3': 'Vec3',
  '$defs/plane': 'AtlasPlane',
  '$defs/distance_atlas': 'DistanceAtlas',
  '$defs/distance_atlas/properties/grid': 'AtlasGrid',
  '$defs/distance_atlas/properties/tiles': 'AtlasTiles',
  '$defs/distance_atlas/properties/images/items': 'AtlasImage',
  '$defs/distance_atlas/properties/fields/additionalProperties': 'AtlasField',
};

const BANNER = `/**
 * Generated from preprocess/src/roomcanvas_preprocess/schemas/bundle.schema.json by
 * scripts/generate-types.mjs (npm run generate:types): do not edit.
 */
/* eslint-disable */`;

/**
 * The part of the schema at a JSON pointer below its root.
 *
 * @param {unknown} root
 * @param {string} pointer
 * @returns {Record<string, unknown>}
 */
function at(root, pointer) {
  let node = root;
  for (const part of pointer.split('/')) {
    node =
      typeof node === 'object' && node !== null
        ? /** @type {Record<string, unknown>} */ (node)[part]
        : undefined;
  }
  if (typeof node !== 'object' || node === null) throw new Error(`the schema has no ${pointer}`);
  return /** @type {Record<string, unknown>} */ (node);
}

/**
 * Arrays with a lower bound only ("at least one level") stay plain arrays (`T[]`, not
 * `[T, ...T[]]`); bounded ones (`vec3`, `rooms` of an opening) become tuples.
 *
 * @param {unknown} node
 */
function dropLowerBounds(node) {
  if (Array.isArray(node)) {
    node.forEach(dropLowerBounds);
  } else if (typeof node === 'object' && node !== null) {
    if ('minItems' in node && !('maxItems' in node)) delete node.minItems;
    Object.values(node).forEach(dropLowerBounds);
  }
}

/** The TypeScript source of src/generated/bundle.ts, formatted as the repository's files are. */
export async function generateBundleTypes() {
  const text = await readFile(SCHEMA_FILE, 'utf8');
  /** @type {unknown} */
  const parsed = JSON.parse(text);
  const schema = /** @type {Record<string, unknown>} */ (parsed);
  schema.title = 'Bundle';
  for (const [pointer, name] of Object.entries(NAMES)) at(schema, pointer).title = name;
  dropLowerBounds(schema);
  const source = await compile(/** @type {JSONSchema} */ (schema), 'Bundle', {
    bannerComment: BANNER,
    format: false,
    unreachableDefinitions: false,
  });
  const options = (await prettier.resolveConfig(TYPES_FILE)) ?? {};
  return prettier.format(source, { ...options, filepath: TYPES_FILE });
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  await writeFile(TYPES_FILE, await generateBundleTypes());
  console.log(`wrote ${TYPES_FILE}`);
}
