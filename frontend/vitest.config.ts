import { defineConfig } from 'vitest/config';

/**
 * Two projects: `unit` runs the card's pure modules in Node; `browser` loads the built card in
 * headless Chromium (driven from Node through playwright-core, so no browser download).
 */
export default defineConfig({
  test: {
    projects: [
      {
        test: {
          name: 'unit',
          include: ['test/unit/**/*.test.ts'],
          environment: 'node',
        },
      },
      {
        test: {
          name: 'browser',
          include: ['test/browser/**/*.test.ts'],
          environment: 'node',
          // One Chromium for the whole file; its start-up and software WebGL are slow-ish.
          testTimeout: 30_000,
          hookTimeout: 30_000,
          // Loading a home in software WebGL takes a few seconds on a busy machine.
          expect: { poll: { timeout: 10_000 } },
        },
      },
    ],
  },
});
