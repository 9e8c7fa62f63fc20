/**
 * A model file is read in a worker (src/render/modelFileWorker.ts): parsing
 * up to 100 MB and fitting up to 2 million triangles takes seconds, and the
 * page stays interactive meanwhile. Where no worker can start, it is read on
 * the page, as in the single-file build (aliased to modelFileHere.ts).
 */
import { readModelFile, type ReadResult } from './modelFile';
import { useCorners } from './modelCorners';
import type { WorkerAnswer } from './modelFileWorker';

export function readModelFileOffPage(file: File): Promise<ReadResult> {
  let worker: Worker;
  try {
    worker = new Worker(new URL('./modelFileWorker.ts', import.meta.url), { type: 'module' });
  } catch {
    return readModelFile(file);
  }
  return new Promise((resolve) => {
    worker.addEventListener('message', (e: MessageEvent<WorkerAnswer>) => {
      worker.terminate(); // one worker per file: the loader's memory goes with it
      const { corners, ...result } = e.data;
      if (result.ok && corners) useCorners(result.fitted.model, corners);
      resolve(result);
    });
    // The worker could not start, or died (out of memory, say): read on the page instead.
    worker.addEventListener('error', (e) => {
      e.preventDefault();
      worker.terminate();
      void readModelFile(file).then(resolve);
    });
    worker.postMessage(file);
  });
}
