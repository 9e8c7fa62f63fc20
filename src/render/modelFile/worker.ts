/**
 * The worker that reads a model file (src/render/modelFile/thread.ts): the
 * page posts the File, the worker answers with `readModelFile`'s result and
 * the model's corners for the GPU, their arrays transferred, not copied.
 */
import { readModelFile, type ReadResult } from './read';
import { cornersOf, type Corners } from '../modelCorners';

/** What the worker answers: the result, and for a model the corners the GPU draws (src/render/modelCorners.ts). */
export type WorkerAnswer = ReadResult & { corners?: Corners };

// (A dedicated worker's postMessage takes the transfer list as a Worker's does.)
const answer = (r: WorkerAnswer, transfer: Transferable[] = []) => (self as unknown as Worker).postMessage(r, transfer);

addEventListener('message', (e: MessageEvent<File>) => {
  const file = e.data;
  readModelFile(file).then(
    (r) => {
      if (!r.ok) return answer(r);
      const m = r.fitted.model,
        corners = cornersOf(m);
      const arrays = [
        m.vertices,
        m.triangles,
        m.triangleColors,
        corners.position,
        corners.faceColor,
        ...(corners.uv ? [corners.uv] : []),
      ];
      answer(
        { ...r, corners },
        arrays.map((a) => a.buffer),
      );
    },
    // readModelFile says what is wrong instead of throwing; this is for what it did not foresee (memory, say).
    (err: unknown) =>
      answer({
        ok: false,
        message: `“${file.name}” could not be read (${err instanceof Error ? err.message : String(err)}).`,
      }),
  );
});
