import { fileURLToPath } from 'node:url';

import { defineConfig } from 'vite';

/**
 * The card's test hook alone (src/testing/probes.ts), as one classic script that tests load into
 * a page next to the production card: `dist-testing/roomcanvas-probes.js`. It patches the card
 * the production bundle defines, so it is kept apart from the card's build output. Not minified:
 * it is read by tests only.
 */
export default defineConfig({
  build: {
    outDir: fileURLToPath(new URL('dist-testing', import.meta.url)),
    emptyOutDir: true,
    target: 'es2022',
    minify: false,
    sourcemap: false,
    reportCompressedSize: false,
    copyPublicDir: false,
    lib: {
      entry: fileURLToPath(new URL('src/testing/probes.ts', import.meta.url)),
      formats: ['iife'],
      name: 'RoomCanvasProbes',
      fileName: () => 'roomcanvas-probes.js',
    },
  },
});
