/**
 * Picking a vertex in a view by where it is drawn: each vertex through the
 * view's own map to CSS pixels of its element, the nearest to the pointer
 * within a radius. Large models search a hierarchy of boxes instead
 * (src/render/pickIndex.ts), with the same map. A chunk of its own, loaded
 * right after the first frame (spaceView.ts's `pickingLoaded`).
 */
import { Matrix4 } from 'three';
import { identity, type Mat4 } from '../../core/math/mat4';
import type { Model } from '../../core/models/models';
import type { Pipeline, Trace } from '../../core/pipeline/pipeline';
import { shaderEngine } from '../../state/shaderEngine';
import type { ScreenProjector } from '../pickIndexLoad';
import { indexedPick } from '../pickIndexLoad';

export { indexedPick };
import type { P3 } from '../primitives';

/**
 * How a view shows a model point: h = m · p, then q = h.xyz (`none`),
 * h.xyz / w (`w`, none where w ≤ 0), or h.xyz / (1 − s + s·w) (`morph`), then
 * `after` · q — the same as `pointOf(trace(p))`, without making a trace per vertex.
 */
export interface PickTransform {
  m: Mat4;
  divide: 'none' | 'w' | 'morph';
  s?: number;
  after?: Mat4;
}

/**
 * The map from a model point to CSS pixels of a `width` × `height` element:
 * the transform, then `observerFromSpace` (the observer's P · V · display),
 * then its viewport. False for a point the observer does not see. No allocation per call.
 */
export function screenProjector(
  t: PickTransform,
  observerFromSpace: Matrix4,
  width: number,
  height: number,
): ScreenProjector {
  if (t.after) observerFromSpace.multiply(new Matrix4().fromArray(t.after));
  const c = observerFromSpace.elements,
    m = t.m,
    s = t.s ?? 0,
    divide = t.divide;
  return (px, py, pz, out) => {
    let hx = m[0]! * px + m[4]! * py + m[8]! * pz + m[12]!;
    let hy = m[1]! * px + m[5]! * py + m[9]! * pz + m[13]!;
    let hz = m[2]! * px + m[6]! * py + m[10]! * pz + m[14]!;
    if (divide !== 'none') {
      const hw = m[3]! * px + m[7]! * py + m[11]! * pz + m[15]!;
      const den = divide === 'w' ? hw : 1 - s + s * hw;
      if (!(den > (divide === 'w' ? 0 : 1e-9))) return false;
      hx /= den;
      hy /= den;
      hz /= den;
    }
    const cw = c[3]! * hx + c[7]! * hy + c[11]! * hz + c[15]!;
    if (!(cw > 0)) return false;
    const zx = (c[2]! * hx + c[6]! * hy + c[10]! * hz + c[14]!) / cw;
    if (zx < -1 || zx > 1) return false;
    out.x = (((c[0]! * hx + c[4]! * hy + c[8]! * hz + c[12]!) / cw + 1) / 2) * width;
    out.y = ((1 - (c[1]! * hx + c[5]! * hy + c[9]! * hz + c[13]!) / cw) / 2) * height;
    return true;
  };
}

/** The vertex (of xyz triples) whose picture is nearest to (x, y), within `radius` pixels, or null: one loop over the array. */
export function pickNearest(
  vertices: ArrayLike<number>,
  project: ScreenProjector,
  x: number,
  y: number,
  radius: number,
): number | null {
  const at = { x: 0, y: 0 };
  let best: number | null = null;
  let bestD = radius * radius;
  for (let i = 0, n = vertices.length / 3; i < n; i++) {
    if (!project(vertices[3 * i]!, vertices[3 * i + 1]!, vertices[3 * i + 2]!, at)) continue;
    const d = (at.x - x) ** 2 + (at.y - y) ** 2;
    if (d < bestD) {
      bestD = d;
      best = i;
    }
  }
  return best;
}

/** What a view lends a pick (spaceView.ts): its scene, and its maps to the element's CSS pixels. */
export interface PickSource {
  ctx: {
    params: { part?: number };
    pipeline: Pipeline;
    model: Model;
    shaderClip: Float32Array | null;
  };
  /** The other parts the view draws (none in a scene of one part, or in the object view). */
  others: readonly { index: number; model: Model; pipeline: Pipeline; shaderClip: Float32Array | null }[];
  /** The map of a transform to CSS pixels (`screenProjector` with the view's observer). */
  projectorOf(t: PickTransform): ScreenProjector;
  /** How the view shows a model point of a part placed by `p`. */
  pickTransform(p: Pipeline): PickTransform;
  /** Whether the view shows clip space or a space after it, where the student's shader places the vertices. */
  showsClip: boolean;
  pointOf(t: Trace): P3 | null;
}

/**
 * The vertex nearest to (x, y) in a view (CSS pixels of its element), within
 * `radius` pixels, and its part, or null. Large models search a hierarchy of
 * boxes (pickIndex.ts); the others, and large ones until their hierarchy is
 * built, project every vertex in one loop over the typed array. In a scene
 * of parts, each part the view draws is searched, and the nearest hit wins.
 */
export function pickVertex(
  s: PickSource,
  x: number,
  y: number,
  radius: number,
): { part: number; vertex: number } | null {
  const { ctx } = s;
  const hits: { part: number; vertex: number; d: number }[] = [];
  const consider = (part: number, vertices: ArrayLike<number>, project: ScreenProjector, vertex: number | null) => {
    const at = { x: 0, y: 0 };
    if (vertex !== null && project(vertices[3 * vertex]!, vertices[3 * vertex + 1]!, vertices[3 * vertex + 2]!, at))
      hits.push({ part, vertex, d: Math.hypot(at.x - x, at.y - y) });
  };
  /** Search one part: where the student's shader put its vertices, or where the matrices do. */
  const search = (part: number, model: Model, pipeline: Pipeline, clip: Float32Array | null) => {
    // The student's shader placed the vertices from clip space on: each where the view shows its trace.
    const engine = shaderEngine();
    if (clip && engine && s.showsClip) {
      const shown = engine.shown(clip, pipeline, model, s.pointOf);
      const project = s.projectorOf({ m: identity(), divide: 'none' });
      consider(part, shown, project, pickNearest(shown, project, x, y, radius));
      return;
    }
    const project = s.projectorOf(s.pickTransform(pipeline));
    const fast = indexedPick(model);
    const vertices = model.vertices;
    consider(
      part,
      vertices,
      project,
      fast ? fast(vertices, project, x, y, radius) : pickNearest(vertices, project, x, y, radius),
    );
  };
  search(ctx.params.part ?? 0, ctx.model, ctx.pipeline, ctx.shaderClip);
  for (const o of s.others) search(o.index, o.model, o.pipeline, o.shaderClip);
  hits.sort((a, b) => a.d - b.d);
  return hits[0] ? { part: hits[0].part, vertex: hits[0].vertex } : null;
}
