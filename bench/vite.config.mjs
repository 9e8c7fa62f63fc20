import { defineConfig } from 'vite';
import { fileURLToPath } from 'node:url';
import { threeFromSource } from '../vite.config.ts';

// Builds the bare three.js baseline page into bench/dist, with three.js built as the page builds it (from its source
// modules): the two pages differ in what they load, not in how it is bundled.
export default defineConfig({
  ...threeFromSource,
  root: fileURLToPath(new URL('./baseline', import.meta.url)),
  base: './',
  logLevel: 'warn',
  build: { outDir: fileURLToPath(new URL('./dist', import.meta.url)), emptyOutDir: true, target: 'es2022' },
});
