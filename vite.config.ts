import { fileURLToPath } from 'node:url';
import MagicString from 'magic-string';
import type { OutputBundle, OutputChunk } from 'rolldown';
import type { HtmlTagDescriptor } from 'vite';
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
/** The chunks loaded right after the first frame that the panels wait for (src/main.ts). */
const AFTER_FIRST_FRAME_ENTRIES = /[\\/]src[\\/](afterFirstFrame|state[\\/](documentSchema|partsSupport))\.ts$/;
/**
 * The chunk of what comes right after the first frame (src/afterFirstFrame.ts) and the two that the panels wait for
 * besides (the document's schema, the scenes of parts' code), the chunks they import that the first frame has not,
 * and their styles, as preloads in an inert <template id="after-first-frame"> of index.html.
 * On a slow network the page makes them live once it has its opening scene (src/ui/later.ts,
 * preloadOnSlowNetwork): they come over the otherwise idle network while the first frame is built and drawn.
 * (Links in the page's head would be fetched as the page is parsed, beside the first frame's script.)
 */
const preloadAfterFirstFrame: Plugin = {
  name: 'preload-after-first-frame',
  apply: 'build',
  transformIndexHtml: {
    order: 'post',
    handler(_html, ctx) {
      const bundle = ctx.bundle as OutputBundle | undefined;
      if (!bundle || ctx.path !== '/index.html') return;
      const chunks = Object.values(bundle).filter((c): c is OutputChunk => c.type === 'chunk');
      const byName = new Map(chunks.map((c) => [c.fileName, c]));
      /** The chunks `from` import, they included. */
      const closure = (from: OutputChunk[]) => {
        const seen = new Set<string>();
        const visit = (c: OutputChunk | undefined) => {
          if (!c || seen.has(c.fileName)) return;
          seen.add(c.fileName);
          for (const f of c.imports) visit(byName.get(f));
        };
        for (const c of from) visit(c);
        return seen;
      };
      const first = closure(chunks.filter((c) => c.isEntry && c.facadeModuleId === ctx.filename));
      const later = [...closure(chunks.filter((c) => AFTER_FIRST_FRAME_ENTRIES.test(c.facadeModuleId ?? '')))].filter(
        (f) => !first.has(f),
      );
      // (Their styles too, which the import waits for: preloaded as Vite's loader asks for them, crossorigin.)
      const styles = later.flatMap((f) => [...(byName.get(f)?.viteMetadata?.importedCss ?? [])]);
      const links: HtmlTagDescriptor[] = [
        ...later.map((f): Record<string, string> => ({ rel: 'modulepreload', href: `./${f}` })),
        ...styles.map((f) => ({ rel: 'preload', as: 'style', href: `./${f}` })),
      ].map((attrs) => ({ tag: 'link', attrs: { ...attrs, crossorigin: true, 'data-after-first-frame': true } }));
      if (links.length === 0) return; // (the single file: no chunks)
      return [{ tag: 'template', attrs: { id: 'after-first-frame' }, children: links, injectTo: 'body' }];
    },
  },
};

/** What the join page shares with the app (the code's field): a chunk of its own, so that the page loads nothing else. */
const JOIN_PAGE = /[\\/]src[\\/]ui[\\/]classroom[\\/](joinByCode|classServer)\.ts$/;

export default defineConfig({
  base: './',
  ...threeFromSource,
  plugins: [...threeFromSource.plugins, preloadAfterFirstFrame],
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
