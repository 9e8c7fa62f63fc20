import { defineConfig } from 'vitest/config';

// A relative base makes the static build work under any path (and from file://
// for the single-file build that comes later).
/** Modules that only chunks loaded after the first frame share: kept out of the first frame's shared chunk. */
const AFTER_FIRST_FRAME =
  /[\\/]src[\\/](api[\\/]pipelineApi|state[\\/]session|core[\\/](shader[\\/](output|messages|presets)|pipeline[\\/]stepReadings|parts[\\/](presets|tree)))\.ts$/;
/** What the join page shares with the app (the code's field): a chunk of its own, so that the page loads nothing else. */
const JOIN_PAGE = /[\\/]src[\\/]ui[\\/]classroom[\\/](joinByCode|classServer)\.ts$/;

export default defineConfig({
  base: './',
  build: {
    target: 'es2022',
    sourcemap: false,
    // Every browser the page supports preloads modules itself (Chromium, Firefox 115+, Safari 17+): no polyfill.
    modulePreload: { polyfill: false },
    // three.js is most of the bundle (see bench/results.json).
    chunkSizeWarningLimit: 800,
    // The app, the example deck that embeds it (examples/slides.html, reveal.js), and the page that joins a class by its code.
    rolldownOptions: {
      input: { main: 'index.html', slides: 'examples/slides.html', join: 'join/index.html' },
      // three.js's two modules in one chunk, and the app's modules that several chunks share in another: the
      // first frame loads them all anyway, and fewer, larger chunks compress smaller (bench: JS before the first frame).
      output: {
        codeSplitting: {
          groups: [
            { name: 'three', test: /node_modules[\\/]three[\\/]build[\\/]/, priority: 2 },
            { name: 'app', test: /[\\/]src[\\/]main\.ts$/, priority: 1 },
            {
              name: 'app',
              // (Not the API, the session's schema, nor what a running shader needs: only chunks after the first frame share them.)
              test: (id: string) =>
                /[\\/]src[\\/]|valibot|signals-core|gl-matrix|CSS2DRenderer/.test(id) &&
                !AFTER_FIRST_FRAME.test(id) &&
                !JOIN_PAGE.test(id),
              minShareCount: 2,
            },
          ],
        },
      },
    },
  },
  preview: { host: '127.0.0.1', port: 4173, strictPort: true },
  server: { host: '127.0.0.1' },
  test: {
    include: ['tests/unit/**/*.test.ts'],
    environment: 'node',
  },
});
