/**
 * The worker that reads a model file (src/render/modelFileThread.ts): the
 * page posts the File, the worker answers with `readModelFile`'s result, the
 * model's arrays transferred, not copied.
 */
import { readModelFile, type ReadResult } from './modelFile';

// (A dedicated worker's postMessage takes the transfer list as a Worker's does.)
const answer = (r: ReadResult, transfer: Transferable[] = []) => (self as unknown as Worker).postMessage(r, transfer);

addEventListener('message', (e: MessageEvent<File>) => {
  const file = e.data;
  readModelFile(file).then(
    (r) => answer(r, r.ok ? [r.fitted.model.vertices.buffer, r.fitted.model.triangles.buffer, r.fitted.model.triangleColors.buffer] : []),
    // readModelFile says what is wrong instead of throwing; this is for what it did not foresee (memory, say).
    (err: unknown) => answer({ ok: false, message: `“${file.name}” could not be read (${err instanceof Error ? err.message : String(err)}).` }),
  );
});
