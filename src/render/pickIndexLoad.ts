/**
 * The picking hierarchy of a large model (pickIndex.ts, with three-mesh-bvh's
 * worker) is a chunk of its own: only a model of more than
 * PICK_INDEX_MIN_TRIANGLES triangles needs it, and the first frame never does.
 * Until it has come and built, the views pick with one loop over the vertices.
 */
import type { Model } from '../core/models/models';

/** Models with more triangles than this get a hierarchy; below, the loop takes well under a millisecond. */
export const PICK_INDEX_MIN_TRIANGLES = 20_000;

let pickIndex: typeof import('./pickIndex') | null = null;
let loading: Promise<unknown> | null = null;

/**
 * Projects an object-space point to the view's CSS pixels: writes them to
 * `out` and returns true, or returns false where the point is not shown
 * (behind the eye, w ≤ 0, or outside the observer's depth range).
 */
export type ScreenProjector = (x: number, y: number, z: number, out: { x: number; y: number }) => boolean;

/** A pick through the hierarchy, as pickNearest takes its arguments. */
export type IndexedPick = (
  vertices: Float64Array,
  project: ScreenProjector,
  x: number,
  y: number,
  radius: number,
) => number | null;

/**
 * The pick through the large model's hierarchy, or null while its chunk
 * comes or it is built (the first call starts both), and for a small model.
 */
export function indexedPick(model: Model): IndexedPick | null {
  if (model.points || model.triangles.length / 3 <= PICK_INDEX_MIN_TRIANGLES) return null;
  if (!pickIndex) {
    if (!loading)
      loading = import('./pickIndex').then((m) => {
        pickIndex = m;
        m.pickIndexOf(model);
      });
    return null;
  }
  const m = pickIndex;
  const entry = m.pickIndexOf(model);
  return entry ? (vertices, project, x, y, radius) => m.pickThroughIndex(entry, vertices, project, x, y, radius) : null;
}
