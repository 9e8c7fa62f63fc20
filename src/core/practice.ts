/**
 * Practice: exercises made from a seeded random scene, and the sets a link
 * gives (the checks of the answers are src/core/practiceCheck.ts). Pure: a
 * seed and a level give the same exercise everywhere, so an exercise is a
 * link (`#practice=<kind>:<seed>`).
 *
 * Levels: 1, one stage with round numbers (a camera at the origin looking
 * down −z, a symmetric frustum with d = 1, whole-number positions);
 * 2, the whole chain with round numbers; 3, an asymmetric frustum or a box,
 * any API; 4, as 3 with Vulkan's y flip or reversed Z.
 */
import { API_INFO, type GraphicsApi } from './conventions';
import { determinant, fromRows, toRows, type Rows } from './mat4';
import { MODEL_IDS, modelById, vertexCount, vertexOf, type ModelId } from './models';
import { computePipeline, trace, type Pipeline, type PipelineParams, type Trace } from './pipeline';
import { pictureDistance, pictureOf, pictureUnder } from './picture';
import {
  makeRepair,
  REPAIR_STAGES,
  STAGE_SYMBOL,
  withStageMatrix,
  type Repair,
  type RepairStage,
} from './practiceRepair';
import { makeSetup, type Setup } from './practiceSetup';
import { vertexName } from './vertexName';
import type { MistakeId } from './mistakeRules';
import { projectionMistakes } from './mistakes';
import type { Stage } from './spaces';

export const PRACTICE_KINDS = ['compute', 'pixel', 'clipped', 'depth', 'matrix', 'repair', 'setup'] as const;
export type PracticeKind = (typeof PRACTICE_KINDS)[number];
export const LEVELS = [1, 2, 3, 4] as const;
export type Level = (typeof LEVELS)[number];
/** The spaces a compute exercise asks for. */
export const COMPUTE_SPACES = ['world', 'view', 'clip', 'ndc', 'screen'] as const;
export type ComputeSpace = (typeof COMPUTE_SPACES)[number];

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

type Rng = () => number;
const pick = <T>(r: Rng, xs: readonly T[]): T => xs[Math.floor(r() * xs.length)]!;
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
export const PRACTICE_MODELS = MODEL_IDS.filter((m) => m !== 'mesh-1m');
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
      ? {
          translation: [between(r, -1, 1, 1), between(r, -1, 1, 1), -between(r, 4, 6, 1)] as [number, number, number],
          rotationDeg: [0, 0, 0] as [number, number, number],
          scale: [1, 1, 1] as [number, number, number],
          matrix: null,
        }
      : {
          translation: [
            between(r, -1, 1, round ? 1 : 0.1),
            between(r, -0.5, 0.5, round ? 0.5 : 0.1),
            between(r, -1, 1, round ? 1 : 0.1),
          ] as [number, number, number],
          rotationDeg: [0, between(r, -60, 60, round ? 30 : 5), 0] as [number, number, number],
          // (twice its size: the model then fills a good part of the picture a question is about)
          scale: [2, 2, 2] as [number, number, number],
          matrix: null,
        };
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
    modeling,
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
    // At level 4 the viewport may lie off the window's corner, at (s_x, s_y) (drawn last, so that the other levels' scenes stay as they were).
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

/** The frustum's faces, named as a student sees them in the picture (top: the image's top edge), and behind the eye. */
export type PlaneName = 'left' | 'right' | 'bottom' | 'top' | 'near' | 'far' | 'behind the eye';

/**
 * The faces of the view volume that a point in clip coordinates lies outside
 * of (empty: inside), named by the picture: with y down in NDC (Vulkan,
 * Direct3D's window) y_clip > w is the image's bottom, and with reversed Z
 * z = w is the near plane.
 */
export function outsidePlanes(clip: readonly [number, number, number, number], pl: Pipeline): PlaneName[] {
  const [x, y, z, w] = clip;
  if (!(w > 0)) return ['behind the eye'];
  const out: PlaneName[] = [];
  if (x < -w) out.push('left');
  if (x > w) out.push('right');
  const yDown = pl.depth.ndcYDown;
  if (y < -w) out.push(yDown ? 'top' : 'bottom');
  if (y > w) out.push(yDown ? 'bottom' : 'top');
  const low = pl.depth.range === 'NO' ? -w : 0;
  const rev = pl.depth.reversed;
  if (z < low) out.push(rev ? 'far' : 'near');
  if (z > w) out.push(rev ? 'near' : 'far');
  return out;
}

/** A mistake as a verdict names it (src/core/mistakes.ts): its id, its few words, the stage where it happens. */
export interface NamedMistake {
  id: MistakeId;
  name: string;
  stage: Stage;
}

/** A matrix the which-matrix exercise offers: its rows, a label, why it is what it is, and the mistake that makes it (none: the right one). */
export interface Option {
  rows: Rows;
  label: string;
  why: string;
  mistake?: NamedMistake;
}

/** One exercise: what is asked, about which vertex, and what the answer is. */
export interface Exercise {
  kind: PracticeKind;
  seed: number;
  level: Level;
  scene: PracticeScene;
  /** The model's vertex the question is about (0-based, the model's own numbering). */
  vertex: number;
  prompt: string;
  /** compute: the space asked for. */
  space?: ComputeSpace;
  /** compute, pixel, depth: the expected numbers; clipped: none (see planes). */
  expected?: number[];
  /** The tolerance stated with the question (absolute, per component). */
  tolerance?: number;
  /** clipped: the faces the vertex lies outside of (empty: it is kept). */
  planes?: PlaneName[];
  /** matrix: the four M_projection offered (rows), and which one made the image shown. */
  options?: Option[];
  answerIndex?: number;
  /** repair: the stage, its matrix right and with the wrong cell (the scene posed has the wrong one typed in). */
  repair?: Repair;
  /** setup: the goal, and parameters that meet it. */
  setup?: Setup;
  /** The vertex's trace through the scene (for hints and "show me"). */
  trace: Trace;
}

const SPACE_TEXT: Record<ComputeSpace, { name: string; parts: string }> = {
  world: { name: 'world', parts: '(x, y, z)' },
  view: { name: 'view (eye)', parts: '(x, y, z)' },
  clip: { name: 'clip', parts: '(x, y, z, w)' },
  ndc: { name: 'NDC', parts: '(x, y, z)' },
  screen: { name: 'window', parts: '(x in px, y in px, depth)' },
};

/** The tolerance stated with a compute question of a space (window x, y in pixels; the rest as written). */
export const COMPUTE_TOLERANCE: Record<ComputeSpace, number> = {
  world: 0.01,
  view: 0.01,
  clip: 0.01,
  ndc: 0.005,
  screen: 0.5,
};

/** The expected components of a vertex's coordinates in a space (world, view: x, y, z; clip: x, y, z, w). */
export function coordinates(t: Trace, space: ComputeSpace): number[] | null {
  if (space === 'world') return t.world.slice(0, 3);
  if (space === 'view') return t.view.slice(0, 3);
  if (space === 'clip') return [...t.clip];
  if (space === 'ndc') return t.ndc ? [...t.ndc] : null;
  return t.screen ? [...t.screen] : null;
}

/** A clipping question stays clear of every plane by this much of w: |x ± w|, |y ± w|, |z − z_low|, |z − w| > CLIP_MARGIN·w (in NDC, 0.01). */
export const CLIP_MARGIN = 0.01;
const clearOfPlanes = ([x, y, z, w]: readonly [number, number, number, number], pl: Pipeline) => {
  const low = pl.depth.range === 'NO' ? -w : 0;
  return w > 0 && [x + w, x - w, y + w, y - w, z - low, z - w].every((d) => Math.abs(d) > CLIP_MARGIN * w);
};

/**
 * A vertex whose pixel exists (in front of the eye), when possible: for
 * pixel and depth questions (`inside`), also inside the volume; for a
 * clipping question (`clear`), not on a plane, where whether it is kept
 * would turn on a rounding.
 */
function chooseVertex(r: Rng, s: PracticeScene, pl: Pipeline, want: 'inside' | 'clear' | 'any'): number {
  const m = modelById(s.model);
  const n = vertexCount(m);
  const start = Math.floor(r() * n);
  let fallback = -1;
  for (let k = 0; k < n; k++) {
    const i = (start + k) % n;
    const t = trace(pl, vertexOf(m, i));
    if (!t.screen) continue;
    if (want === 'any' || (want === 'inside' ? outsidePlanes(t.clip, pl).length === 0 : clearOfPlanes(t.clip, pl)))
      return i;
    if (fallback < 0) fallback = i;
  }
  return fallback >= 0 ? fallback : start;
}

/** The projection matrices a student may confuse with the right one, each with its mistake named (the library of mistakes). */
function wrongProjections(pl: Pipeline, s: PracticeScene): Option[] {
  return projectionMistakes(pl, s.params).map(({ mistake, rows, why }) => ({
    rows,
    label: mistake.name,
    why,
    mistake: { id: mistake.id, name: mistake.name, stage: mistake.stage },
  }));
}

/** Smallest difference in pixels an offered wrong matrix must make in the image. */
export const MIN_IMAGE_DIFFERENCE_PX = 4;

const cap = (t: string) => t[0]!.toUpperCase() + t.slice(1);

/** The exercise of a kind, seed and level, on the seed's model or on `model`. */
export function makeExercise(kind: PracticeKind, seed: number, level: Level, model?: PracticeModel): Exercise {
  if (kind === 'repair' || kind === 'setup') return makeTask(kind, seed, level, model);
  const scene = practiceScene(seed, level, model);
  const named = (k: number) => vertexName(modelById(scene.model), k);
  const pl = practicePipeline(scene);
  const r = random(seed * 104729 + PRACTICE_KINDS.indexOf(kind));
  const vertex = chooseVertex(
    r,
    scene,
    pl,
    kind === 'pixel' || kind === 'depth' || kind === 'matrix' ? 'inside' : kind === 'clipped' ? 'clear' : 'any',
  );
  const t = trace(pl, vertexOf(modelById(scene.model), vertex));
  const base = { kind, seed, level, scene, vertex, trace: t };
  if (kind === 'compute') {
    const spaces: readonly ComputeSpace[] = level === 1 ? ['view', 'clip'] : COMPUTE_SPACES;
    let space = pick(r, spaces);
    if (!coordinates(t, space)) space = 'clip';
    const tolerance = COMPUTE_TOLERANCE[space];
    return {
      ...base,
      space,
      expected: coordinates(t, space)!,
      tolerance,
      prompt: `${cap(named(vertex))}: its ${SPACE_TEXT[space].name} coordinates ${SPACE_TEXT[space].parts}, each to ±${tolerance}.`,
    };
  }
  if (kind === 'pixel')
    return {
      ...base,
      expected: t.screen!.slice(0, 2),
      tolerance: 6,
      prompt: `Where does ${named(vertex)} land in the window? Click its pixel in the screen view (the model is hidden there), or type its x and y in pixels, each to ±6.`,
    };
  if (kind === 'depth')
    return {
      ...base,
      expected: [t.screen![2]],
      tolerance: 0.005,
      prompt: `${cap(named(vertex))}: its window depth, to ±0.005.`,
    };
  if (kind === 'clipped')
    return {
      ...base,
      planes: outsidePlanes(t.clip, pl),
      prompt: `Is ${named(vertex)} kept by clipping? If not, by which plane is it cut?`,
    };
  // matrix: three wrong matrices that really change the image, and the right one, in a seeded order.
  const right = { rows: toRows(pl.clipFromView), label: 'the right one', why: 'this is the M_projection of the scene' };
  const rightImage = pictureUnder(pl, scene.model);
  // (A singular one, θ = 90° taken as the half angle, say, draws no picture at all: not a choice worth offering.)
  const wrong = wrongProjections(pl, scene).filter(
    (o) =>
      Math.abs(determinant(fromRows(o.rows))) > 1e-9 &&
      pictureDistance(pictureUnder({ ...pl, clipFromView: fromRows(o.rows) }, scene.model), rightImage) >=
        MIN_IMAGE_DIFFERENCE_PX,
  );
  while (wrong.length > 3) wrong.splice(Math.floor(r() * wrong.length), 1);
  const options = [...wrong];
  const answerIndex = Math.floor(r() * (options.length + 1));
  options.splice(answerIndex, 0, right);
  return { ...base, options, answerIndex, prompt: 'Which M_projection made the screen view shown?' };
}

/**
 * A repair or a set-up exercise. Not every scene suits one (a wrong cell
 * that no other cell could fix, a goal not met already): the scenes of the
 * seed's next attempts are tried in turn, the same ones everywhere.
 */
function makeTask(kind: 'repair' | 'setup', seed: number, level: Level, model?: PracticeModel): Exercise {
  for (let attempt = 0; ; attempt++) {
    const scene = practiceScene(attempt === 0 ? seed : (seed + attempt * 2654435761) >>> 0, level, model);
    const r = random(seed * 104729 + PRACTICE_KINDS.indexOf(kind) + attempt * 31);
    const m = modelById(scene.model);
    if (kind === 'setup') {
      const setup = makeSetup(r, scene.params, scene.model, level);
      if (!setup) continue;
      const t = trace(practicePipeline(scene), vertexOf(m, setup.goal.vertex));
      return { kind, seed, level, scene, vertex: setup.goal.vertex, trace: t, setup, prompt: setup.prompt };
    }
    // Level 1 is one stage: M_projection; above, any of the three.
    const stages: readonly RepairStage[] = level === 1 ? ['projection'] : REPAIR_STAGES;
    const first = Math.floor(r() * stages.length);
    for (let k = 0; k < stages.length; k++) {
      const stage = stages[(first + k) % stages.length]!;
      const repair = makeRepair(r, scene.params, scene.model, stage, level <= 2);
      if (!repair) continue;
      const posed: PracticeScene = { model: scene.model, params: withStageMatrix(scene.params, stage, repair.wrong) };
      // The vertex the wrong cell moves most: probed, its arithmetic in the hints (through the right matrix).
      const right = pictureOf(withStageMatrix(scene.params, stage, repair.right), scene.model)!;
      const wrong = pictureOf(posed.params, scene.model)!;
      const moved = right.map((p, i) => Math.hypot(p![0] - wrong[i]![0], p![1] - wrong[i]![1]));
      const vertex = moved.indexOf(Math.max(...moved));
      const t = trace(
        practicePipeline({ model: scene.model, params: withStageMatrix(scene.params, stage, repair.right) }),
        vertexOf(m, vertex),
      );
      return {
        kind,
        seed,
        level,
        scene: posed,
        vertex,
        trace: t,
        repair,
        prompt: `One cell of ${STAGE_SYMBOL[stage]} is wrong. The screen view shows the picture it makes; the target beside the matrix is the picture it should make. Find the cell and type its right value.`,
      };
    }
  }
}

/** A set of exercises, as a link gives it: the kinds mixed, how many, the level, the seed. */
export interface PracticeSet {
  kinds: PracticeKind[];
  count: number;
  level: Level;
  seed: number;
  /** The model every exercise is on (a built-in one, or `file`: the student's own); without it, each scene's seed picks the letter F or the cube. */
  model?: PracticeModel;
}

/** Seeds are 32-bit (random() mixes 32 bits). */
export const MAX_SEED = 4294967295;
/** The most exercises a set may have. */
export const MAX_SET = 30;

/**
 * `#practice=` values: `<kind>:<seed>` (one exercise, level 2) or
 * `<kind>:<seed>:<level>`, and `set:<kind,kind,…>:<count>:<level>:<seed>`;
 * each may end with `:<model>`, the model every exercise is on.
 * Returns a set (one exercise is a set of one) or a message saying what is wrong.
 */
export function parsePractice(value: string): { set: PracticeSet } | { problem: string } {
  const parts = value.split(':');
  const isKind = (k: string): k is PracticeKind => (PRACTICE_KINDS as readonly string[]).includes(k);
  const int = (s: string | undefined) =>
    s !== undefined && /^\d{1,10}$/.test(s) && Number(s) <= MAX_SEED ? Number(s) : NaN;
  const level = (s: string | undefined, dflt: Level): Level | null =>
    s === undefined ? dflt : (LEVELS as readonly number[]).includes(int(s)) ? (int(s) as Level) : null;
  const modelOf = (m: string | undefined): { model?: PracticeModel } | { problem: string } =>
    m === undefined
      ? {}
      : (PRACTICE_MODELS as readonly string[]).includes(m)
        ? { model: m as PracticeModel }
        : { problem: `practice: “${m}” is not a model to practise on (${PRACTICE_MODELS.join(', ')})` };
  if (parts[0] === 'set') {
    const kinds = (parts[1] ?? '').split(',').filter(Boolean);
    const bad = kinds.filter((k) => !isKind(k));
    if (kinds.length === 0 || bad.length > 0)
      return {
        problem: `practice set: the kinds must be some of ${PRACTICE_KINDS.join(', ')}${bad.length ? ` (not ${bad.join(', ')})` : ''}`,
      };
    const count = int(parts[2]);
    if (!(count >= 1 && count <= MAX_SET))
      return { problem: `practice set: the count must be a whole number from 1 to ${MAX_SET}` };
    const lv = level(parts[3], 2);
    if (lv === null) return { problem: 'practice set: the level must be 1, 2, 3 or 4' };
    const seed = int(parts[4]);
    if (!Number.isFinite(seed))
      return { problem: `practice set: the seed must be a whole number from 0 to ${MAX_SEED}` };
    const m = modelOf(parts[5]);
    if ('problem' in m || parts.length > 6)
      return {
        problem:
          'problem' in m ? m.problem : 'practice set: too many parts (set:<kinds>:<count>:<level>:<seed>:<model>)',
      };
    return { set: { kinds: kinds as PracticeKind[], count, level: lv, seed, ...m } };
  }
  const kind = parts[0] ?? '';
  if (!isKind(kind)) return { problem: `practice: “${kind}” is not a kind of exercise (${PRACTICE_KINDS.join(', ')})` };
  const seed = int(parts[1]);
  if (!Number.isFinite(seed)) return { problem: `practice: the seed must be a whole number from 0 to ${MAX_SEED}` };
  const lv = level(parts[2], 2);
  if (lv === null) return { problem: 'practice: the level must be 1, 2, 3 or 4' };
  const m = modelOf(parts[3]);
  if ('problem' in m || parts.length > 4)
    return { problem: 'problem' in m ? m.problem : 'practice: too many parts (<kind>:<seed>:<level>:<model>)' };
  return { set: { kinds: [kind], count: 1, level: lv, seed, ...m } };
}

/** The `#practice=` value of a set (the inverse of parsePractice). */
export function encodePractice(s: PracticeSet): string {
  const on = s.model ? `:${s.model}` : '';
  return s.count === 1 && s.kinds.length === 1
    ? `${s.kinds[0]}:${s.seed}:${s.level}${on}`
    : `set:${s.kinds.join(',')}:${s.count}:${s.level}:${s.seed}${on}`;
}

/** The exercises of a set, in order: the kinds in turn, each with its own seed drawn from the set's. */
export function exercisesOf(s: PracticeSet): Exercise[] {
  if (s.count === 1 && s.kinds.length === 1) return [makeExercise(s.kinds[0]!, s.seed, s.level, s.model)];
  const r = random(s.seed);
  return Array.from({ length: s.count }, (_, i) =>
    makeExercise(s.kinds[i % s.kinds.length]!, Math.floor(r() * 1e9), s.level, s.model),
  );
}

/** The letter of the i-th matrix a which-matrix exercise offers (A, B, …), as the practice card and the class's bars name it. */
export const matrixLetter = (i: number): string => String.fromCharCode(65 + i);
