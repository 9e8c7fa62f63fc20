/**
 * The single-file build (vite.single.config.ts) has no files beside it for
 * a worker to load, and a page opened from file:// may not start one: there
 * the views pick with the loop over every vertex (src/render/pickIndex.ts).
 */
export class GenerateMeshBVHWorker {
  generate(): Promise<never> {
    return Promise.reject(new Error('no worker in the single-file build'));
  }
  dispose(): void {}
}
