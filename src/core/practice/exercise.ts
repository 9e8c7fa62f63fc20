import { determinant, fromRows, toRows, type Rows } from '../math/mat4';
import { boundsCorners, modelById, vertexCount, vertexOf } from '../models/models';
import { worldFromObjectSteps } from '../pipeline/modeling';
import { trace, type Pipeline, type Trace } from '../pipeline/pipeline';
import { pictureDistance, pictureOf, pictureUnder } from '../models/picture';
import { makeRepair, REPAIR_STAGES, STAGE_SYMBOL, withStageMatrix, type Repair, type RepairStage } from './repair';
import { makeSetup, type Setup } from './setup';
import { makeShaderFix, type ShaderFix } from './shaderFix';
import { afterSteps, afterText, makeAfterStep, makeSteps, orderOptions, type AfterStep } from './steps';
import { stepsProduct } from '../math/symbolic';
import { framedOnStack, makeStack, stackText } from './stack';
import { vertexName } from '../models/vertexName';
import {
  type Level,
  pick,
  type PracticeModel,
  type PracticeScene,
  practicePipeline,
  practiceScene,
  random,
  type Rng,
} from './scene';
import type { NamedMistake } from './verdict';
import { mistakenAnswers, projectionMistakes } from './mistakes';

export const PRACTICE_KINDS = [
  'compute',
  'pixel',
  'clipped',
  'depth',
  'matrix',
  'repair',
  'setup',
  'shader',
  'after-step',
  'order',
  'stack',
] as const;
export type PracticeKind = (typeof PRACTICE_KINDS)[number];

/** The kinds answered in numbers (the answer fields, the check, a class's histograms). */
export const asksNumbers = (k: PracticeKind): boolean =>
  k === 'compute' || k === 'pixel' || k === 'depth' || k === 'after-step' || k === 'stack';
/** The spaces a compute exercise asks for. */
export const COMPUTE_SPACES = ['world', 'view', 'clip', 'ndc', 'screen'] as const;
export type ComputeSpace = (typeof COMPUTE_SPACES)[number];

/** The frustum's faces, named as a student sees them in the picture (top: the image's top edge), and behind the eye. */
export const PLANE_NAMES = ['left', 'right', 'bottom', 'top', 'near', 'far', 'behind the eye'] as const;
export type PlaneName = (typeof PLANE_NAMES)[number];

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

/**
 * A matrix the which-matrix exercise offers: its rows, a label, why it is what it is, and the mistake that makes it
 * (none: the right one).
 */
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
  /** shader: the vertex shader posed, one line wrong. */
  shaderFix?: ShaderFix;
  /** after-step: M's steps, and the partial product asked about (S_from · … · Sₖ p). */
  afterStep?: AfterStep;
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

/**
 * A clipping question stays clear of every plane by this much of w: |x ± w|, |y ± w|, |z − z_low|, |z − w| >
 * CLIP_MARGIN·w (in NDC, 0.01).
 */
export const CLIP_MARGIN = 0.01;
const clearOfPlanes = ([x, y, z, w]: readonly [number, number, number, number], pl: Pipeline) => {
  const low = pl.depth.range === 'NO' ? -w : 0;
  return w > 0 && [x + w, x - w, y + w, y - w, z - low, z - w].every((d) => Math.abs(d) > CLIP_MARGIN * w);
};

/**
 * Every vertex a question poses stays this far from the eye's plane, w = 0 (in clip w: for a perspective the view
 * depth, −z_view, in the scene's units). On the plane itself w is a rounding error (4 × 10⁻¹⁶, say), its NDC
 * 10¹⁵, and whether it is behind the eye or cut by the near plane turns on the rounding.
 */
export const EYE_MARGIN = 0.01;

/**
 * A vertex whose pixel exists (in front of the eye, by EYE_MARGIN at
 * least), when possible: for pixel and depth questions (`inside`), also
 * inside the volume; for a clipping question (`clear`), not on a plane,
 * where whether it is kept would turn on a rounding.
 */
function chooseVertex(r: Rng, s: PracticeScene, pl: Pipeline, want: 'inside' | 'clear' | 'any'): number {
  const m = modelById(s.model);
  const n = vertexCount(m);
  const start = Math.floor(r() * n);
  let fallback = -1;
  for (let k = 0; k < n; k++) {
    const i = (start + k) % n;
    const t = trace(pl, vertexOf(m, i));
    if (!t.screen || t.clip[3] <= EYE_MARGIN) continue;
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
  if (kind === 'after-step') return makeAfterStepExercise(seed, level, model);
  if (kind === 'order') return makeOrderExercise(seed, level, model);
  if (kind === 'stack') return makeStackExercise(seed, level, model);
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
  if (kind === 'shader') {
    const shaderFix = makeShaderFix(r, level);
    return {
      ...base,
      shaderFix,
      prompt:
        `One line of this vertex shader is wrong (line ${shaderFix.line}): the views from clip space on show ` +
        `the picture it makes, and the target beside it the picture it should make. Fix the line in the vertex-shader card, then Check.`,
    };
  }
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
      prompt:
        `Where does ${named(vertex)} land in the window? Click its pixel in the screen view (the model is ` +
        `hidden there), or type its x and y in pixels, each to ±6.`,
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
        prompt:
          `One cell of ${STAGE_SYMBOL[stage]} is wrong. The screen view shows the picture it makes; the target ` +
          `beside the matrix is the picture it should make. Find the cell and type its right value.`,
      };
    }
  }
}

/** The letter of the i-th matrix a which-matrix exercise offers (A, B, …), as the practice card and the class's bars name it. */
export const matrixLetter = (i: number): string => String.fromCharCode(65 + i);

/** The tolerance of a stack answer, per coordinate. */
export const STACK_TOLERANCE = 0.01;

/**
 * The stack: the seed's scene with a chain of parts (stack.ts), and a
 * vertex of the last asked in the world. The seed's next trees are tried until
 * the order of the stack, and the parents, change where the vertex lands (by
 * 0.5 at least): otherwise neither mistake could be told from the answer.
 */
function makeStackExercise(seed: number, level: Level, model?: PracticeModel): Exercise {
  const base = practiceScene(seed, level, model);
  const m = modelById(base.model);
  for (let attempt = 0; ; attempt++) {
    const r = random(seed * 104729 + PRACTICE_KINDS.indexOf('stack') + attempt * 31);
    const parts = makeStack(r, level, base.model);
    const part = parts.length - 1;
    const vertex = Math.floor(r() * vertexCount(m));
    const p = vertexOf(m, vertex);
    const params = framedOnStack({ ...base.params, parts, part, modeling: parts[part]!.modeling }, parts);
    const pl = practicePipeline({ model: base.model, params });
    const t = trace(pl, p);
    const world = t.world.slice(0, 3);
    const wrong = mistakenAnswers(pl, params, p, { kind: 'compute', space: 'world' }, STACK_TOLERANCE).filter(
      (w) => w.mistake.id === 'parent-left-out' || w.mistake.id === 'stack-reversed',
    );
    const apart = wrong.length === 2 && wrong.every((w) => Math.hypot(...w.answer.map((v, i) => v - world[i]!)) >= 0.5);
    if (!apart && attempt < 20) continue;
    const at = `(${p.map((v) => String(v).replace('-', '−')).join(', ')})`;
    return {
      kind: 'stack',
      seed,
      level,
      scene: { model: base.model, params },
      vertex,
      trace: t,
      expected: world,
      tolerance: STACK_TOLERANCE,
      prompt:
        `${stackText(parts)} Where is ${vertexName(m, vertex)} of ${parts[part]!.name}, p = ${at} in its own ` +
        `frame, in the world? Its coordinates (x, y, z), each to ±${STACK_TOLERANCE}.`,
    };
  }
}

/** The tolerance of an after-step answer, per coordinate. */
export const AFTER_STEP_TOLERANCE = 0.01;

/** Where after a step: the seed's scene with M made of a few seeded steps, and a partial product of them asked. */
function makeAfterStepExercise(seed: number, level: Level, model?: PracticeModel): Exercise {
  const base = practiceScene(seed, level, model);
  const r = random(seed * 104729 + PRACTICE_KINDS.indexOf('after-step'));
  const afterStep = makeAfterStep(r, level);
  const scene: PracticeScene = { ...base, params: { ...base.params, modeling: { steps: afterStep.steps } } };
  const m = modelById(scene.model);
  const vertex = Math.floor(r() * vertexCount(m));
  const p = vertexOf(m, vertex);
  const t = trace(practicePipeline(scene), p);
  const name = vertexName(m, vertex);
  const at = `(${p.map((v) => String(v).replace('-', '−')).join(', ')})`;
  return {
    kind: 'after-step',
    seed,
    level,
    scene,
    vertex,
    trace: t,
    afterStep,
    expected: afterSteps(afterStep, p),
    tolerance: AFTER_STEP_TOLERANCE,
    prompt:
      `${stepsProduct(afterStep.steps).plain.replace(/^M_object→world = [^=]+= /, 'M_object→world = ')}, in the ` +
      `order code calls them. Where is ${name}, p = ${at}, after ${afterText(afterStep)}? Its coordinates (x, y, z), ` +
      `each to ±${AFTER_STEP_TOLERANCE}.`,
  };
}

/**
 * Which order made the picture: the views show the model placed by M, a few
 * seeded steps; the choices are those steps in two or three orders, each
 * placing the model elsewhere. The seed's next scenes are tried until one
 * gives two orders that differ in the picture.
 */
function makeOrderExercise(seed: number, level: Level, model?: PracticeModel): Exercise {
  for (let attempt = 0; ; attempt++) {
    const base = practiceScene(attempt === 0 ? seed : (seed + attempt * 2654435761) >>> 0, level, model);
    const r = random(seed * 104729 + PRACTICE_KINDS.indexOf('order') + attempt * 31);
    const steps = makeSteps(r, level);
    const m = modelById(base.model);
    const offered = orderOptions(r, steps, level, boundsCorners(m));
    if (!offered) continue;
    const scene: PracticeScene = { ...base, params: { ...base.params, modeling: { steps } } };
    const vertex = Math.floor(r() * vertexCount(m));
    const options: Option[] = offered.orders.map((o, k) => ({
      rows: toRows(worldFromObjectSteps(o)),
      label: stepsProduct(o).plain.replace(/^M_object→world = [^=]+= /, ''),
      why:
        k === offered.answerIndex
          ? 'these steps, the last acting first, place the model as the views show it'
          : 'read right to left, the step written last acts on the point first: follow one corner of the model ' +
            'through these steps and see where it ends up',
    }));
    return {
      kind: 'order',
      seed,
      level,
      scene,
      vertex,
      trace: trace(practicePipeline(scene), vertexOf(m, vertex)),
      options,
      answerIndex: offered.answerIndex,
      prompt:
        `The views show the model placed by M_object→world, the product of the steps below in one of these ` +
        `orders (written as code calls them: the last step acts first). Which order made the picture?`,
    };
  }
}
