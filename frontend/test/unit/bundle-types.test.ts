/**
 * The card's bundle types (src/generated/bundle.ts) are generated from the bundle's JSON Schema:
 * regenerated here in memory, they must equal the committed file.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { TYPES_FILE, generateBundleTypes } from '../../scripts/generate-types.mjs';

describe('generated bundle types', () => {
  it('are those of the bundle JSON Schema (npm run generate:types rewrites them)', async () => {
    const committed = readFileSync(TYPES_FILE, 'utf8');
    expect(await generateBundleTypes(), 'stale: run npm run generate:types').toBe(committed);
  }, 30_000);
});
