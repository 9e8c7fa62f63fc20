/**
 * Picking on large models: a bounding volume hierarchy over the model's
 * triangles (three-mesh-bvh), built in a worker so that the page never waits
 * for it, over a copy of the model's arrays (the worker takes the arrays it
 * is given). Until it is ready, or where workers cannot run (a page opened
 * from a file), the views pick with one loop over every vertex.
 *
 * A query visits only the boxes of the hierarchy whose projection onto the
 * view comes within the pick radius of the pointer, and tests the vertices
 * of their triangles: the same answer as the loop (the nearest vertex on the
 * screen within the radius), in a small part of the time.
 */
import { BufferAttribute, BufferGeometry, type Box3 } from 'three';
import type { MeshBVH } from 'three-mesh-bvh';
import type { Model } from '../core/models/models';
import { PICK_INDEX_MIN_TRIANGLES, type ScreenProjector } from './pickIndexLoad';

interface Entry {
  bvh: MeshBVH | null;
  /** The index array as the hierarchy ordered it: triangle k is vertices index[3k..3k+2]. */
  index: ArrayLike<number> | null;
}
const built = new WeakMap<Model, Entry>();

/** The hierarchy of a large model, or null while it is being built (the first call starts it) or for a small one. */
export function pickIndexOf(model: Model): Entry | null {
  if (model.points || model.triangles.length / 3 <= PICK_INDEX_MIN_TRIANGLES) return null;
  const have = built.get(model);
  if (have) return have.bvh ? have : null;
  const entry: Entry = { bvh: null, index: null };
  built.set(model, entry);
  void build(model).then(
    (r) => {
      Object.assign(entry, r);
      performance.mark('pick-index', { detail: { model: model.id, triangles: model.triangles.length / 3 } });
    },
    () => {}, // no worker here (a page opened from a file, a strict host): the loop picks
  );
  return null;
}

/** Elements converted per task: about 15 ms of work on the slowest machine we measure on. */
const COPY_SLICE = 1 << 20;

/** A 32-bit copy of the vertices (the worker takes its arrays), converted a slice per task: 6 million vertices take 300 ms. */
async function float32Copy(source: Float64Array): Promise<Float32Array> {
  const out = new Float32Array(source.length);
  for (let a = 0; a < source.length; a += COPY_SLICE) {
    out.set(source.subarray(a, a + COPY_SLICE), a);
    await new Promise((resolve) => setTimeout(resolve, 0));
  }
  return out;
}

async function build(model: Model): Promise<Entry> {
  const { GenerateMeshBVHWorker } = await import('three-mesh-bvh/src/workers/GenerateMeshBVHWorker.js');
  const g = new BufferGeometry();
  g.setAttribute('position', new BufferAttribute(await float32Copy(model.vertices), 3));
  g.setIndex(new BufferAttribute(model.triangles.slice(), 1));
  const worker = new GenerateMeshBVHWorker();
  try {
    const bvh = await worker.generate(g, { targetLeafSize: 16 });
    return { bvh, index: g.index!.array };
  } finally {
    worker.dispose();
  }
}

/**
 * The vertex nearest to (x, y) within `radius` pixels, searched through the
 * hierarchy, or null. A box whose corners do not all project (one is behind
 * the eye) is searched.
 */
export function pickThroughIndex(
  entry: Entry,
  vertices: Float64Array,
  project: ScreenProjector,
  x: number,
  y: number,
  radius: number,
): number | null {
  const { bvh, index } = entry;
  if (!bvh || !index) return null;
  const at = { x: 0, y: 0 };
  let best: number | null = null;
  let bestD = radius * radius;
  bvh.shapecast({
    intersectsBounds(box: Box3) {
      let x0 = Infinity,
        x1 = -Infinity,
        y0 = Infinity,
        y1 = -Infinity;
      for (let c = 0; c < 8; c++) {
        if (!project(c & 1 ? box.max.x : box.min.x, c & 2 ? box.max.y : box.min.y, c & 4 ? box.max.z : box.min.z, at))
          return 1; // INTERSECTED: search it
        x0 = Math.min(x0, at.x);
        x1 = Math.max(x1, at.x);
        y0 = Math.min(y0, at.y);
        y1 = Math.max(y1, at.y);
      }
      const r = Math.sqrt(bestD);
      return x0 - r <= x && x <= x1 + r && y0 - r <= y && y <= y1 + r ? 1 : 0; // NOT_INTERSECTED: skip it
    },
    intersectsTriangle(_tri: unknown, k: number) {
      for (let j = 0; j < 3; j++) {
        const v = index[3 * k + j]!;
        if (!project(vertices[3 * v]!, vertices[3 * v + 1]!, vertices[3 * v + 2]!, at)) continue;
        const d = (at.x - x) ** 2 + (at.y - y) ** 2;
        if (d < bestD || (d === bestD && best !== null && v < best)) {
          bestD = d;
          best = v;
        }
      }
      return false;
    },
  });
  return best;
}
