/**
 * The single-file build (vite.single.config.ts) has no file beside it for a
 * worker to load: there a model file is read on the page itself.
 */
export { readModelFile as readModelFileOffPage } from './read';
