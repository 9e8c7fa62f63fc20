/**
 * The corners of a flat-coloured model as the GPU draws it: one corner per
 * triangle corner, each with its triangle's colour (the faceColor attribute),
 * non-indexed. Plain arrays, no three.js: the file worker makes them for a
 * model it reads (src/render/modelFile/worker.ts), so that the page does not
 * spend half a second on the 6 million corners of 2 million triangles.
 */
import type { Model } from '../core/models/models';

export interface Corners {
  position: Float32Array;
  faceColor: Float32Array;
  uv?: Float32Array;
}

/** Corner k is vertex triangles[k], with the colour of triangle ⌊k / 3⌋. */
export function cornersOf(model: Model): Corners {
  const ready = made.get(model);
  if (ready) return ready;
  const tri = model.triangles,
    vert = model.vertices,
    face = model.triangleColors;
  const n = tri.length;
  const position = new Float32Array(n * 3);
  const faceColor = new Float32Array(n * 3);
  for (let k = 0; k < n; k++) {
    const v = 3 * tri[k]!,
      t = 3 * ((k / 3) | 0),
      o = 3 * k;
    position[o] = vert[v]!;
    position[o + 1] = vert[v + 1]!;
    position[o + 2] = vert[v + 2]!;
    faceColor[o] = face[t]!;
    faceColor[o + 1] = face[t + 1]!;
    faceColor[o + 2] = face[t + 2]!;
  }
  const uvs = model.uvs;
  if (!uvs) return { position, faceColor };
  const uv = new Float32Array(n * 2);
  for (let k = 0; k < n; k++) {
    uv[2 * k] = uvs[2 * tri[k]!]!;
    uv[2 * k + 1] = uvs[2 * tri[k]! + 1]!;
  }
  return { position, faceColor, uv };
}

const made = new WeakMap<Model, Corners>();

/** Corners made elsewhere (in the worker that read the model) for `cornersOf` to return. */
export function useCorners(model: Model, corners: Corners): void {
  made.set(model, corners);
}
