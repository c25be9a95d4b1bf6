import { fileURLToPath } from 'node:url';

import { defineConfig, type Plugin } from 'vite';

import { COPIES, PRECOMPRESS_MIN_BYTES } from './scripts/precompress.mjs';

/** Third-party packages bundled into the card, with their copyright and licence. */
const BUNDLED_PACKAGES = [
  { name: 'lit', notice: 'Lit, Copyright 2017 Google LLC, BSD-3-Clause' },
  { name: '@lit/reactive-element', notice: 'Lit, Copyright 2017 Google LLC, BSD-3-Clause' },
  { name: 'lit-html', notice: 'Lit, Copyright 2017 Google LLC, BSD-3-Clause' },
  { name: 'lit-element', notice: 'Lit, Copyright 2017 Google LLC, BSD-3-Clause' },
  { name: 'three', notice: 'three.js, Copyright 2010-2026 Three.js Authors, MIT' },
];

function licenceBanner(moduleIds: readonly string[]): string {
  const notices = new Set<string>();
  for (const { name, notice } of BUNDLED_PACKAGES) {
    if (moduleIds.some((id) => id.includes(`/node_modules/${name}/`))) notices.add(notice);
  }
  return notices.size === 0 ? '' : `/*! Includes ${[...notices].join('; ')} */`;
}

/** Writes the compressed copies next to the build's JavaScript files (see precompress.mjs). */
function precompressed(): Plugin {
  return {
    name: 'roomcanvas-precompressed',
    apply: 'build',
    generateBundle(_options, bundle) {
      for (const file of Object.values(bundle)) {
        if (file.type !== 'chunk') continue;
        const body = Buffer.from(file.code);
        if (body.length < PRECOMPRESS_MIN_BYTES) continue;
        for (const { suffix, compress } of COPIES) {
          this.emitFile({
            type: 'asset',
            fileName: file.fileName + suffix,
            source: compress(body),
          });
        }
      }
    },
  };
}

/**
 * Library build of the card: one ES module entry with a fixed name (dashboards load it by URL)
 * and content-hashed lazy chunks next to it. Dynamic imports in the output are relative
 * (`import("./chunks/…")`), so chunks resolve against the entry module's own URL wherever
 * Home Assistant serves it from.
 */
export default defineConfig({
  plugins: [precompressed()],
  build: {
    outDir: fileURLToPath(new URL('../custom_components/roomcanvas/frontend', import.meta.url)),
    emptyOutDir: true,
    target: 'es2022',
    minify: true,
    sourcemap: false,
    reportCompressedSize: false,
    copyPublicDir: false,
    lib: {
      entry: fileURLToPath(new URL('src/card/roomcanvas-card.ts', import.meta.url)),
      formats: ['es'],
      fileName: () => 'roomcanvas-card.js',
    },
    rolldownOptions: {
      output: {
        chunkFileNames: 'chunks/[name]-[hash].js',
        // Every module the entry imports statically goes into one content-hashed chunk, and the
        // entry only re-exports it. Lazy chunks that share modules with it (Lit, the strings)
        // import that chunk, not the entry: dashboards load the entry with a version query
        // (`roomcanvas-card.js?v=…`), and an import of `../roomcanvas-card.js` without it would
        // be another module to the browser, fetched and run a second time. Without the group,
        // rolldown moves only the modules the chunks share into a common chunk of their own.
        codeSplitting: {
          groups: [{ name: 'roomcanvas-card', tags: ['$initial'] }],
        },
        // Vite keeps whitespace and annotations in ES library builds, for bundlers downstream.
        // These files go to browsers as they are: minify fully, and name the bundled
        // third-party code and its licence once per file instead of keeping scattered comments.
        minify: true,
        comments: false,
        postBanner: (chunk) => licenceBanner(chunk.moduleIds),
      },
    },
  },
});
