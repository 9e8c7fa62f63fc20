/**
 * A practice scene: a seed and a level make the pipeline's parameters and
 * the model, the same everywhere (mulberry32).
 *
 * Levels: 1, one stage with round numbers (a camera at the origin looking
 * down −z, a symmetric frustum with d = 1, whole-number positions);
 * 2, the whole chain with round numbers; 3, an asymmetric frustum or a box,
 * any API; 4, as 3 with Vulkan's y flip or reversed Z.
 */
import { API_INFO, type GraphicsApi } from '../pipeline/conventions';
import { MODEL_IDS, PART_MODELS, type ModelId } from '../models/models';
import { trsSteps } from '../pipeline/modeling';
import { computePipeline, type Pipeline, type PipelineParams } from '../pipeline/pipeline';

export const LEVELS = [1, 2, 3, 4] as const;
export type Level = (typeof LEVELS)[number];

/** mulberry32: a small, fast, well-mixed 32-bit generator; numbers in [0, 1). */
export function random(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

export type Rng = () => number;
export const pick = <T>(r: Rng, xs: readonly T[]): T => xs[Math.floor(r() * xs.length)]!;
const between = (r: Rng, lo: number, hi: number, step: number): number =>
  lo + step * Math.floor(r() * (Math.round((hi - lo) / step) + 1));
/** Rounded to `step`, and −0 as 0. */
const snap = (v: number, step: number) => Math.round(v / step) * step + 0;

/** A practice scene: the pipeline's parameters and the model (a built-in one, with its own vertex numbers). */
export interface PracticeScene {
  model: ModelId;
  params: PipelineParams;
}

/**
 * The models a set may be on besides the seed's own (the letter F or the
 * cube): any built-in one or the student's file, but not the million
 * triangles (every exercise runs through all of a model's vertices).
 */
export const PRACTICE_MODELS = MODEL_IDS.filter((m) => m !== 'mesh-1m' && !PART_MODELS.includes(m));
export type PracticeModel = (typeof PRACTICE_MODELS)[number];

/** The scene of a seed at a level, on the seed's model or on `model`; always a valid pipeline. */
export function practiceScene(seed: number, level: Level, on?: PracticeModel): PracticeScene {
  const r = random(seed * 7919 + level);
  const picked: ModelId = pick(r, ['letter-f', 'cube'] as const);
  const model: ModelId = on ?? picked;
  const api: GraphicsApi =
    level < 3
      ? 'opengl'
      : level === 3
        ? pick(r, ['opengl', 'direct3d', 'webgpu'] as const)
        : pick(r, ['vulkan', 'opengl', 'direct3d'] as const);
  const reversed = level === 4 && r() < 0.5;
  const round = level <= 2;
  const modeling =
    level === 1
      ? trsSteps({
          translation: [between(r, -1, 1, 1), between(r, -1, 1, 1), -between(r, 4, 6, 1)],
          rotationDeg: [0, 0, 0],
          scale: [1, 1, 1],
        })
      : trsSteps({
          translation: [
            between(r, -1, 1, round ? 1 : 0.1),
            between(r, -0.5, 0.5, round ? 0.5 : 0.1),
            between(r, -1, 1, round ? 1 : 0.1),
          ],
          rotationDeg: [0, between(r, -60, 60, round ? 30 : 5), 0],
          // (twice its size: the model then fills a good part of the picture a question is about)
          scale: [2, 2, 2],
        });
  const viewing =
    level === 1
      ? {
          eye: [0, 0, 0] as [number, number, number],
          target: [0, 0, -1] as [number, number, number],
          up: [0, 1, 0] as [number, number, number],
          matrix: null,
        }
      : {
          eye: [
            between(r, -2, 2, round ? 1 : 0.5),
            between(r, 1, 2, round ? 1 : 0.5),
            between(r, 3, round ? 4 : 5, round ? 1 : 0.5),
          ] as [number, number, number],
          target: [0, 0.5, 0] as [number, number, number],
          up: [0, 1, 0] as [number, number, number],
          matrix: null,
        };
  const near = level <= 2 ? 1 : snap(between(r, 0.5, 2, 0.25), 0.25);
  const far = level <= 2 ? 10 : between(r, 10, 20, 5);
  const kind = level <= 2 ? 'perspective' : pick(r, ['frustum', 'orthographic', 'perspective'] as const);
  const width = level <= 2 ? 400 : pick(r, [600, 640, 800]);
  const height = level <= 2 ? 400 : pick(r, [400, 480, 600]);
  const aspect = width / height;
  const frustum = {
    left: -snap(between(r, 0.3, 0.9, 0.1), 0.1),
    right: snap(between(r, 0.3, 0.9, 0.1), 0.1),
    bottom: -snap(between(r, 0.2, 0.6, 0.1), 0.1),
    top: snap(between(r, 0.2, 0.6, 0.1), 0.1),
    near,
    far,
  };
  const orthographic = {
    left: -between(r, 2, 4, 1),
    right: between(r, 2, 4, 1),
    bottom: -between(r, 2, 3, 1),
    top: between(r, 2, 3, 1),
    near,
    far,
  };
  const params: PipelineParams = {
    modeling: { steps: modeling },
    viewing,
    projection: {
      kind,
      matrix: null,
      perspective: { fovyDeg: level <= 2 ? 90 : pick(r, [40, 50, 60, 90]), aspect: level <= 2 ? 1 : aspect, near, far },
      orthographic,
      frustum,
      infiniteFar: false,
    },
    depth: { range: API_INFO[api].range, reversed },
    // At level 4 the viewport may lie off the window's corner, at (s_x, s_y) (drawn last, so that the other levels'
    // scenes stay as they were).
    viewport: {
      x: level === 4 ? pick(r, [0, 40, 80]) : 0,
      y: level === 4 ? pick(r, [0, 30, 60]) : 0,
      width,
      height,
      near: 0,
      far: 1,
    },
    api,
  };
  return { model, params };
}

/** The pipeline of a practice scene (its parameters are made valid by construction). */
export function practicePipeline(s: PracticeScene): Pipeline {
  const r = computePipeline(s.params);
  if (!r.ok) throw new Error(`practice: the scene is not valid (${r.problems.map((p) => p.message).join('; ')})`);
  return r.pipeline;
}
