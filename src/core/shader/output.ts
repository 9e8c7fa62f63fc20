/** What the student's vertex shader gave: held against what the matrices give, and laid out for drawing. */
import { clipCoordinates } from '../volume/clipMesh';
import type { Mat4 } from '../math/mat4';
import { vertexOf, type Model } from '../models/models';
import { traceWithClip, type Pipeline, type Trace } from '../pipeline/pipeline';

/**
 * How many vertices' gl_Position (x y z w each in `clip`) is not `want` within
 * `tolerance` in every coordinate (a coordinate that is not a number is off).
 */
export function verticesOff(clip: ArrayLike<number>, want: ArrayLike<number>, tolerance: number): number {
  let off = 0;
  for (let i = 0; i < want.length; i += 4)
    for (let k = 0; k < 4; k++)
      if (!(Math.abs(clip[i + k]! - want[i + k]!) <= tolerance)) {
        off++;
        break;
      }
  return off;
}

/** The largest magnitude of the coordinates (0 for none). */
export const largest = (xs: ArrayLike<number>): number => {
  let m = 0;
  for (let i = 0; i < xs.length; i++) m = Math.max(m, Math.abs(xs[i]!));
  return m;
};

/**
 * Whether the shader's gl_Position is P · V · M · (p, 1) at every vertex,
 * within `tolerance` relative to the largest clip coordinate: a shader
 * written another way that does the same (the regrouped product) is the
 * matrices' picture; any other is the shader's own.
 */
export function sameAsMatrices(clip: ArrayLike<number>, model: Model, clipFromObject: Mat4, tolerance = 1e-5): boolean {
  const want = clipCoordinates(model, clipFromObject);
  return verticesOff(clip, want, tolerance * Math.max(largest(want), 1e-30)) === 0;
}

/**
 * gl_Position (x y z w per vertex) laid out as the drawn geometry's vertices
 * are, into `out`: per vertex, or per triangle corner (`perCorner`: corner k
 * is vertex triangles[k]). A vertex whose gl_Position is not a number (NaN,
 * ±∞) gets (0, 0, 0, 0): w = 0 is behind the eye, so it is never drawn, and
 * no NaN reaches the GPU.
 */
export function drawnClip(clip: Float32Array, model: Model, perCorner: boolean, out: Float32Array): void {
  const count = out.length / 4;
  out.fill(0);
  for (let k = 0; k < count; k++) {
    const v = 4 * (perCorner ? model.triangles[k]! : k);
    const x = clip[v]!,
      y = clip[v + 1]!,
      z = clip[v + 2]!,
      w = clip[v + 3]!;
    if (!(Number.isFinite(x) && Number.isFinite(y) && Number.isFinite(z) && Number.isFinite(w))) continue;
    out[4 * k] = x;
    out[4 * k + 1] = y;
    out[4 * k + 2] = z;
    out[4 * k + 3] = w;
  }
}

/**
 * The eight corners of the box about the given clip coordinates (x y z w per
 * vertex) in x, y, z, each with the w of the vertex nearest the eye that is
 * in front of it: a box to frame, not a point of the model.
 */
export function clipBox(clip: Float32Array): [number, number, number, number][] {
  const lo = [Infinity, Infinity, Infinity],
    hi = [-Infinity, -Infinity, -Infinity];
  let w = Infinity;
  for (let i = 0; i < clip.length; i += 4) {
    if (!(clip[i + 3]! > 0)) continue;
    for (let k = 0; k < 3; k++) {
      const v = clip[i + k]!;
      if (!Number.isFinite(v)) continue;
      lo[k] = Math.min(lo[k]!, v);
      hi[k] = Math.max(hi[k]!, v);
    }
    w = Math.min(w, clip[i + 3]!);
  }
  if (!Number.isFinite(w) || !(lo[0]! <= hi[0]!)) return [];
  return [0, 1, 2, 3, 4, 5, 6, 7].map((b) => [
    b & 1 ? hi[0]! : lo[0]!,
    b & 2 ? hi[1]! : lo[1]!,
    b & 4 ? hi[2]! : lo[2]!,
    w,
  ]);
}

/**
 * Where a view shows each vertex (xyz after xyz; NaN where it shows none),
 * its trace taken from the given gl_Position: for picking a vertex in the
 * views after the shader.
 */
export function shownAt(
  clip: Float32Array,
  pipeline: Pipeline,
  model: Model,
  pointOf: (t: Trace) => readonly [number, number, number] | null,
): Float64Array {
  const n = clip.length / 4;
  const out = new Float64Array(3 * n).fill(Number.NaN);
  for (let i = 0; i < n; i++) {
    const at = pointOf(traceWithClip(pipeline, vertexOf(model, i), clip.subarray(4 * i, 4 * i + 4)));
    if (at) out.set(at, 3 * i);
  }
  return out;
}
