/**
 * A model's picture in the window: each vertex's window (x, y) in pixels,
 * (x_w, y_w) = M_viewport · (P V M p ÷ w), null for a vertex behind the eye.
 * Practice compares pictures to tell two matrices apart (which matrix) and to
 * see whether a student's fix or set-up gives the one asked for.
 */
import { modelById, vertexCount, vertexOf, type ModelId } from './models';
import { computePipeline, trace, traceWithClip, type Pipeline, type PipelineParams } from '../pipeline/pipeline';

export type Picture = ([number, number] | null)[];

/** The picture of a model under a pipeline. */
export function pictureUnder(pl: Pipeline, model: ModelId): Picture {
  const m = modelById(model);
  return Array.from({ length: vertexCount(m) }, (_, i) => {
    const screen = trace(pl, vertexOf(m, i)).screen;
    return screen ? [screen[0], screen[1]] : null;
  });
}

/** The picture a vertex shader makes: each vertex's window (x, y) from the gl_Position it gave (x y z w per vertex). */
export function pictureOfClip(pl: Pipeline, model: ModelId, clip: ArrayLike<number>): Picture {
  const m = modelById(model);
  return Array.from({ length: vertexCount(m) }, (_, i) => {
    const at = [clip[4 * i]!, clip[4 * i + 1]!, clip[4 * i + 2]!, clip[4 * i + 3]!];
    const screen = traceWithClip(pl, vertexOf(m, i), at).screen;
    return screen && Number.isFinite(screen[0]) && Number.isFinite(screen[1]) ? [screen[0], screen[1]] : null;
  });
}

/** The picture of a model under parameters, or null when they make no pipeline (a singular matrix, say). */
export function pictureOf(params: PipelineParams, model: ModelId): Picture | null {
  const r = computePipeline(params);
  return r.ok ? pictureUnder(r.pipeline, model) : null;
}

/**
 * How far apart two pictures are: the largest distance between a vertex's two window positions, in pixels (∞ when a
 * vertex is seen in one and not the other).
 */
export function pictureDistance(a: Picture, b: Picture): number {
  let d = 0;
  a.forEach((p, i) => {
    const q = b[i]!;
    if (!p || !q) d = p === q ? d : Infinity;
    else d = Math.max(d, Math.hypot(p[0] - q[0], p[1] - q[1]));
  });
  return d;
}
