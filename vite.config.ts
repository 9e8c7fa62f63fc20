import { fileURLToPath } from 'node:url';
import MagicString from 'magic-string';
import { defineConfig, type Plugin } from 'vitest/config';

/**
 * three.js from its source modules, not its one-file build: the build is one module, which the bundler places
 * whole in one chunk, so that what only later chunks use of it (the gizmo's geometries, the orbit controls' math,
 * the wide lines' buffers, the raycaster) came with the first frame. From its modules, each class goes to the
 * chunks that use it (bench: JS before the first frame).
 */
const THREE_FROM_SOURCE = {
  find: /^three$/,
  replacement: fileURLToPath(new URL('./node_modules/three/src/Three.js', import.meta.url)),
};

/**
 * What three.js's own build does to its shader chunks (utils/build/rollup.config.js, `glsl()`): the GLSL
 * without its comments and blank lines. The source modules carry them; the build does not.
 */
const threeGlsl: Plugin = {
  name: 'three-glsl',
  transform(code, id) {
    if (!/[\\/]three[\\/]src[\\/].*\.glsl\.js$/.test(id)) return;
    const out = new MagicString(code);
    out.replace(/\/\* glsl \*\/`(.*?)`/gs, (_match, glsl: string) =>
      JSON.stringify(
        glsl
          .trim()
          .replace(/\r/g, '')
          .replace(/[ \t]*\/\/.*\n/g, '')
          .replace(/[ \t]*\/\*[\s\S]*?\*\//g, '')
          .replace(/\n{2,}/g, '\n'),
      ),
    );
    return { code: out.toString(), map: out.generateMap({ hires: true }) };
  },
};

/** three.js as the page is built with it; the bench's bare page is built so too (bench/vite.config.mjs). */
export const threeFromSource = { plugins: [threeGlsl], resolve: { alias: [THREE_FROM_SOURCE] } };

// A relative base makes the static build work under any path (and from file://
// for the single-file build that comes later).
/** Modules that only chunks loaded after the first frame share: kept out of the first frame's shared chunk. */
const AFTER_FIRST_FRAME =
  /[\\/]src[\\/](api[\\/]pipelineApi|state[\\/](session|url|documentSchema|displayPatch)|core[\\/](shader[\\/](output|messages|presets)|pipeline[\\/]stepReadings|parts[\\/](presets|tree)))\.ts$/;
/** What the join page shares with the app (the code's field): a chunk of its own, so that the page loads nothing else. */
const JOIN_PAGE = /[\\/]src[\\/]ui[\\/]classroom[\\/](joinByCode|classServer)\.ts$/;

export default defineConfig({
  base: './',
  ...threeFromSource,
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
      // The page's modules, and the app's modules that several chunks share, in one chunk: the first frame loads
      // them all anyway, and fewer, larger chunks compress smaller (bench: JS before the first frame). three.js's
      // modules go where they are used: those of the first frame to it, the rest with the chunks that use them.
      output: {
        codeSplitting: {
          groups: [
            { name: 'app', test: /[\\/]src[\\/]main\.ts$/, priority: 1 },
            {
              name: 'app',
              // (Not the API, the link's reader, the schemas, nor what a running shader needs: only chunks after the first frame
              // share them.)
              test: (id: string) =>
                ((/[\\/]src[\\/]/.test(id) && !/node_modules/.test(id)) ||
                  /signals-core|gl-matrix|CSS2DRenderer/.test(id)) &&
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
    // The document's schema, which the page loads right after its first frame, is there from the start.
    setupFiles: ['tests/unit/setup.ts'],
  },
});
