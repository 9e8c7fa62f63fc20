import { fileURLToPath } from 'node:url';
import { defineConfig, mergeConfig } from 'vite';
import { viteSingleFile } from 'vite-plugin-singlefile';
import base from './vite.config.ts';

// `npm run build:single`: one self-contained HTML file (scripts, styles, KaTeX and its fonts inlined)
// that works from file:// with no network — for lecture halls and course pages.
export default mergeConfig(
  base,
  defineConfig({
    plugins: [viteSingleFile()],
    // No worker file beside the one file: large models pick with the loop (src/render/noBvhWorker.ts),
    // and model files are read on the page (src/render/modelFile/here.ts).
    resolve: {
      alias: [
        {
          find: 'three-mesh-bvh/src/workers/GenerateMeshBVHWorker.js',
          replacement: fileURLToPath(new URL('./src/render/noBvhWorker.ts', import.meta.url)),
        },
        {
          find: './render/modelFile/thread',
          replacement: fileURLToPath(new URL('./src/render/modelFile/here.ts', import.meta.url)),
        },
      ],
    },
    build: {
      outDir: 'dist-single',
      assetsInlineLimit: 100_000_000,
      chunkSizeWarningLimit: 3000,
      rolldownOptions: { input: 'index.html' },
    },
  }),
);
