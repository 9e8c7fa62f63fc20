/**
 * Practice, set up: the student moves parameters or handles until
 * a stated goal holds, and the check reads the scene as it is then. Each goal
 * is made from a solution known beforehand ("Show me" applies it):
 *
 * - near: the near plane just in front of the vertex nearest the eye,
 *   n ∈ [d − within, d] with d = −z_view (nothing of the model is cut, and
 *   the near plane is as close as it goes: depth precision is best so);
 * - far: the far plane just behind the farthest vertex, f ∈ [d, d + within];
 * - pixel: vertex k on a given window pixel, moving the model (its
 *   translation), to ±tolerance px;
 * - width: the model's picture filling the window's width: as wide, from its
 *   leftmost to its rightmost vertex, as the widest θ_fovy that keeps it all
 *   in the window makes it.
 */
import { computePipeline, trace, type Pipeline, type PipelineParams } from '../pipeline/pipeline';
import { vertexName } from '../models/vertexName';
import { modelById, vertexCount, vertexOf, type ModelId } from '../models/models';
import { pictureUnder } from '../models/picture';
import { translateStepIndex, withStep } from '../pipeline/stepReadings';
import type { Vec3 } from '../math/mat4';

export type SetupGoal =
  | { kind: 'near'; vertex: number; within: number }
  | { kind: 'far'; vertex: number; within: number }
  | { kind: 'pixel'; vertex: number; at: [number, number]; tolerance: number }
  | { kind: 'width'; vertex: number; px: number; tolerance: number };

export interface Setup {
  goal: SetupGoal;
  prompt: string;
  /** Parameters with which the goal holds. */
  solution: PipelineParams;
}

const fmt = (v: number) => String(Number(v.toPrecision(4)) + 0);
const round = (v: number, step: number) => Math.round(v / step) * step + 0;

/** Each vertex's depth in front of the eye, d = −z_view. */
function depths(pl: Pipeline, model: ModelId): number[] {
  const m = modelById(model);
  return Array.from({ length: vertexCount(m) }, (_, i) => -trace(pl, vertexOf(m, i)).view[2]);
}

/** The selected projection's near and far planes. */
const planesOf = (p: PipelineParams): { near: number; far: number } => p.projection[p.projection.kind];

/** The parameters with the selected projection's near or far plane moved. */
function withPlane(p: PipelineParams, plane: 'near' | 'far', value: number): PipelineParams {
  const kind = p.projection.kind;
  return { ...p, projection: { ...p.projection, [kind]: { ...p.projection[kind], [plane]: value } } };
}

/** The picture's width: its rightmost vertex's window x less its leftmost's (null if a vertex is behind the eye). */
function pictureWidth(
  pl: Pipeline,
  model: ModelId,
  vp: PipelineParams['viewport'],
): { width: number; left: number; inside: boolean } | null {
  const pic = pictureUnder(pl, model);
  if (pic.some((q) => q === null)) return null;
  const xs = pic.map((q) => q![0]),
    ys = pic.map((q) => q![1]);
  const { x, y, width, height } = vp;
  const inside = xs.every((v) => v >= x && v <= x + width) && ys.every((v) => v >= y && v <= y + height);
  return { width: Math.max(...xs) - Math.min(...xs), left: xs.indexOf(Math.min(...xs)), inside };
}

/** A set-up exercise on a scene (a valid one), or null when no goal suits it. */
export function makeSetup(r: () => number, params: PipelineParams, model: ModelId, level: number): Setup | null {
  const res = computePipeline(params);
  if (!res.ok || params.projection.matrix) return null;
  const pl = res.pipeline;
  const d = depths(pl, model);
  const proj = planesOf(params);
  const within = level <= 2 ? 0.1 : 0.05;
  const name = (k: number) => vertexName(modelById(model), k);
  const makers: (() => Setup | null)[] = [
    () => {
      const dMin = Math.min(...d),
        k = d.indexOf(dMin);
      const n = round(dMin - within / 2, 0.005);
      if (!(n > 0.05 && dMin - within > proj.near && n < proj.far)) return null;
      return {
        goal: { kind: 'near', vertex: k, within },
        solution: withPlane(params, 'near', n),
        prompt:
          `Move the near plane as close to the model as it goes without cutting it: just in front of ` +
          `${name(k)}, the one nearest the eye (n at most ${within} in front of it, and not behind it): with n in the ` +
          `projection's parameters, or the near plane's handle in the view (eye) space view.`,
      };
    },
    () => {
      const dMax = Math.max(...d),
        k = d.indexOf(dMax);
      const f = round(dMax + within / 2, 0.005);
      if (!(dMax + within < proj.far && f > proj.near + 0.1)) return null;
      return {
        goal: { kind: 'far', vertex: k, within },
        solution: withPlane(params, 'far', f),
        prompt:
          `Bring the far plane in as close as it goes without cutting the model: just behind ${name(k)}, the ` +
          `one farthest from the eye (f at most ${within} behind it, and not in front of it): with f in the ` +
          `projection's parameters, or the far plane's handle in the view (eye) space view.`,
      };
    },
    () => {
      const i = translateStepIndex(params.modeling.steps);
      const t = params.modeling.steps[i];
      if (t?.kind !== 'translate') return null;
      const steps = level <= 2 ? [-1, -0.5, 0.5, 1] : [-0.8, -0.4, 0.3, 0.6];
      const m = modelById(model);
      const k = Math.floor(r() * vertexCount(m));
      const [tx, ty, tz] = t.by;
      const by: Vec3 = [tx + steps[Math.floor(r() * 4)]!, ty + steps[Math.floor(r() * 4)]!, tz];
      const solution = {
        ...params,
        modeling: { steps: withStep(params.modeling.steps, i, { kind: 'translate', by }) },
      };
      const moved = computePipeline(solution);
      if (!moved.ok) return null;
      const now = trace(pl, vertexOf(m, k)).screen,
        then = trace(moved.pipeline, vertexOf(m, k)).screen;
      const { x, y, width, height } = params.viewport;
      if (
        !now ||
        !then ||
        then[0] < x + 0.1 * width ||
        then[0] > x + 0.9 * width ||
        then[1] < y + 0.1 * height ||
        then[1] > y + 0.9 * height ||
        Math.hypot(then[0] - now[0], then[1] - now[1]) < 20
      )
        return null;
      const at: [number, number] = [Math.round(then[0]), Math.round(then[1])];
      return {
        goal: { kind: 'pixel', vertex: k, at, tolerance: 4 },
        solution,
        prompt:
          `Move the model (its translation) so that ${name(k)} lands on the window pixel (${at[0]}, ${at[1]}), ` +
          `to ±4 px: with the modeling stage's translation, or by dragging the model in the world view.`,
      };
    },
    () => {
      if (params.projection.kind !== 'perspective') return null;
      const now = pictureWidth(pl, model, params.viewport);
      let best: { fovy: number; w: NonNullable<ReturnType<typeof pictureWidth>> } | null = null;
      for (let fovy = 20; fovy <= 120; fovy += 5) {
        const p = computePipeline({
          ...params,
          projection: { ...params.projection, perspective: { ...params.projection.perspective, fovyDeg: fovy } },
        });
        const w = p.ok ? pictureWidth(p.pipeline, model, params.viewport) : null;
        if (w?.inside && (!best || w.width > best.w.width)) best = { fovy, w };
      }
      if (!best || !now || Math.abs(best.w.width - now.width) < 30) return null;
      const px = Math.round(best.w.width);
      const solution = {
        ...params,
        projection: { ...params.projection, perspective: { ...params.projection.perspective, fovyDeg: best.fovy } },
      };
      return {
        goal: { kind: 'width', vertex: best.w.left, px, tolerance: 4 },
        solution,
        prompt:
          `Make the model fill the window's width: change θ_fovy (or move the camera) so that its picture is ` +
          `${px} px wide, from its leftmost to its rightmost vertex, to ±4 px (it is ${Math.round(now.width)} px now).`,
      };
    },
  ];
  const start = Math.floor(r() * makers.length);
  for (let k = 0; k < makers.length; k++) {
    const s = makers[(start + k) % makers.length]!();
    if (s) return s;
  }
  return null;
}

/** Whether the scene's parameters meet the goal, and if not what is off and by how much. */
export function checkSetup(
  goal: SetupGoal,
  params: PipelineParams,
  model: ModelId,
): { correct: boolean; message: string } {
  const res = computePipeline(params);
  if (!res.ok) return { correct: false, message: `The scene is not valid: ${res.problems[0]!.message}` };
  const pl = res.pipeline;
  if (goal.kind === 'near' || goal.kind === 'far') {
    if (params.projection.matrix)
      return {
        correct: false,
        message:
          `M_projection is typed, so it has no ${goal.kind} parameter: go back to the parameters and move ` +
          `${goal.kind === 'near' ? 'n' : 'f'}.`,
      };
    const d = depths(pl, model)[goal.vertex]!;
    const plane = planesOf(params)[goal.kind];
    // (What is off and which way, never by how much: a distance or the vertex's depth would give n or f away.)
    const v = `vertex ${goal.vertex}`;
    if (goal.kind === 'near') {
      if (plane > d)
        return {
          correct: false,
          message: `The near plane (n = ${fmt(plane)}) is behind ${v}: it cuts it. Bring n nearer the eye than that vertex.`,
        };
      if (d - plane > goal.within)
        return {
          correct: false,
          message:
            `Nothing is cut, but the near plane (n = ${fmt(plane)}) is more than ${goal.within} in front of ` +
            `${v}: bring it closer to the vertex.`,
        };
      return {
        correct: true,
        message: `Right: the near plane (n = ${fmt(plane)}) is ${fmt(d - plane)} in front of ${v} (at depth ${fmt(d)}).`,
      };
    }
    if (plane < d)
      return {
        correct: false,
        message: `The far plane (f = ${fmt(plane)}) is in front of ${v}: it cuts it. Move f farther from the eye than that vertex.`,
      };
    if (plane - d > goal.within)
      return {
        correct: false,
        message:
          `Nothing is cut, but the far plane (f = ${fmt(plane)}) is more than ${goal.within} behind ${v}: ` +
          `bring it closer to the vertex.`,
      };
    return {
      correct: true,
      message: `Right: the far plane (f = ${fmt(plane)}) is ${fmt(plane - d)} behind ${v} (at depth ${fmt(d)}).`,
    };
  }
  if (goal.kind === 'pixel') {
    const s = trace(pl, vertexOf(modelById(model), goal.vertex)).screen;
    if (!s) return { correct: false, message: `Vertex ${goal.vertex} is behind the eye: it lands on no pixel.` };
    const dx = s[0] - goal.at[0],
      dy = s[1] - goal.at[1];
    if (Math.hypot(dx, dy) <= goal.tolerance)
      return { correct: true, message: `Right: vertex ${goal.vertex} lands on (${fmt(s[0])}, ${fmt(s[1])}).` };
    // (Which way each coordinate is off, in the window's own terms, never by how much.)
    const way = (name: string, off: number) =>
      Math.abs(off) <= goal.tolerance / 2 ? `${name} is near enough` : `${name} is too ${off > 0 ? 'large' : 'small'}`;
    return {
      correct: false,
      message:
        `Vertex ${goal.vertex} lands away from (${goal.at[0]}, ${goal.at[1]}): ${way('its x', dx)}, ` +
        `${way('its y', dy)} (within ${goal.tolerance} px is right).`,
    };
  }
  const w = pictureWidth(pl, model, params.viewport);
  if (!w) return { correct: false, message: 'Some of the model is behind the eye: its picture has no width.' };
  const off = w.width - goal.px;
  if (Math.abs(off) <= goal.tolerance)
    return {
      correct: true,
      message: `Right: the picture is ${fmt(w.width)} px wide${w.inside ? '' : ', though some of it is outside the window'}.`,
    };
  return {
    correct: false,
    message: `The picture is too ${off > 0 ? 'wide' : 'narrow'} (${goal.px} ± ${goal.tolerance} px is right).`,
  };
}
