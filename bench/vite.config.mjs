import { defineConfig } from 'vite';
import { fileURLToPath } from 'node:url';

// Builds the bare three.js baseline page into bench/dist.
export default defineConfig({
  root: fileURLToPath(new URL('./baseline', import.meta.url)),
  base: './',
  logLevel: 'warn',
  build: { outDir: fileURLToPath(new URL('./dist', import.meta.url)), emptyOutDir: true, target: 'es2022' },
});
