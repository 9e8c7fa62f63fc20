/**
 * A model file is read in a worker (src/render/modelFile/worker.ts): parsing
 * up to 100 MB and fitting up to 2 million triangles takes seconds, and the
 * page stays interactive meanwhile. Every browser the page runs in (it needs
 * the Popover API) starts module workers, so the page itself holds no loader:
 * the loaders' share of three.js would otherwise load before the first frame.
 * Only the single-file build, which has no file for a worker, reads on the
 * page (aliased to here.ts).
 */
import type { ReadResult } from './read';
import { useCorners } from '../modelCorners';
import type { WorkerAnswer } from './worker';

export function readModelFileOffPage(file: File): Promise<ReadResult> {
  let worker: Worker;
  try {
    worker = new Worker(new URL('./worker.ts', import.meta.url), { type: 'module' });
  } catch (e) {
    return Promise.resolve({
      ok: false,
      message: `${file.name} could not be read: this browser did not start the file reader (${e instanceof Error ? e.message : String(e)}).`,
    });
  }
  return new Promise((resolve) => {
    worker.addEventListener('message', (e: MessageEvent<WorkerAnswer>) => {
      worker.terminate(); // one worker per file: the loader's memory goes with it
      const { corners, ...result } = e.data;
      if (result.ok && corners) useCorners(result.fitted.model, corners);
      resolve(result);
    });
    // The worker could not start, or died (out of memory, say): said, and the current model stays.
    worker.addEventListener('error', (e) => {
      e.preventDefault();
      worker.terminate();
      resolve({
        ok: false,
        message: `${file.name} could not be read: the file reader stopped${e.message ? ` (${e.message})` : ''}; a smaller file may work.`,
      });
    });
    worker.postMessage(file);
  });
}
