/**
 * The document state: plain data, the single source of truth, what a shared
 * link will carry. Versioned from day one so that old links can be migrated.
 * Validated as a whole on every way in: the schema checks the shape, the
 * core's checks (`validateParams`) the meaning.
 */
import * as v from 'valibot';
import { MODEL_IDS, MODEL_TITLES, modelById, modelReady, vertexCount } from '../core/models/models';
import { computePipeline, type Pipeline, type PipelineParams } from '../core/pipeline/pipeline';
import { GRAPHICS_APIS } from '../core/pipeline/conventions';
import type { Problem } from '../core/pipeline/validate';
import { DEFAULT_VERTEX_SHADER } from '../core/shader/source';
import { shaderProblem } from './shaderEngine';
import { trsSteps, type ModelingStep } from '../core/pipeline/modeling';

export const DOCUMENT_VERSION = 1;

function describe(x: unknown): string {
  if (typeof x === 'string') return `the text "${x.length > 40 ? `${x.slice(0, 40)}…` : x}"`;
  if (x === null) return 'null';
  if (Array.isArray(x)) return `a list of ${x.length}`;
  return typeof x === 'object' ? 'an object' : String(x);
}

/** Any JS number; NaN and ±Infinity pass here so that the core's check can explain them. */
const num = v.custom<number>(
  (x) => typeof x === 'number',
  (issue) => `must be a number, not ${describe(issue.input)}`,
);
const vec3 = v.tuple([num, num, num], (issue) => `must be a list of 3 numbers, not ${describe(issue.input)}`);
const row4 = v.tuple([num, num, num, num], (issue) => `must be a row of 4 numbers, not ${describe(issue.input)}`);
const rows = v.tuple([row4, row4, row4, row4], (issue) => `must be 4 rows of 4 numbers, not ${describe(issue.input)}`);
const bounds = v.strictObject({ left: num, right: num, bottom: num, top: num, near: num, far: num });
const obj = <T extends v.ObjectEntries>(entries: T) =>
  v.strictObject(entries, (issue) =>
    issue.expected === 'never' ? `is not a field of the state` : `must be an object, not ${describe(issue.input)}`,
  );

const modelId = v.picklist(
  MODEL_IDS,
  (issue) => `must be one of ${MODEL_IDS.join(', ')}, not ${describe(issue.input)}`,
);
const modeling = obj({
  // Each step's shape and meaning are checked by the core (validateSteps), which names the step.
  steps: v.custom<ModelingStep[]>(
    (x) => Array.isArray(x),
    (issue) => `must be a list of steps, not ${describe(issue.input)}`,
  ),
});

export const DocumentSchema = obj({
  version: v.literal(DOCUMENT_VERSION, (issue) => `must be ${DOCUMENT_VERSION}, not ${describe(issue.input)}`),
  /** The model of the part in hand, `parts[part].model` (partsPatch.ts keeps them in step). */
  model: modelId,
  /** The own steps of the part in hand, `parts[part].modeling`: S₁ · … · Sₖ, in written order. */
  modeling,
  /** The scene's parts, each in its parent's frame (core/parts/parts.ts checks the tree). */
  parts: v.array(
    obj({
      name: v.string((issue) => `must be the part's name, not ${describe(issue.input)}`),
      model: modelId,
      parent: v.nullable(num),
      modeling,
    }),
    (issue) => `must be a list of parts, not ${describe(issue.input)}`,
  ),
  /** The part the probe, the model menu and the steps are on. */
  part: v.pipe(num, v.integer('must be a whole number'), v.minValue(0, 'must be 0 or more')),
  viewing: obj({ eye: vec3, target: vec3, up: vec3, matrix: v.nullable(rows) }),
  projection: obj({
    kind: v.picklist(
      ['perspective', 'orthographic', 'frustum'],
      (issue) => `must be perspective, orthographic or frustum, not ${describe(issue.input)}`,
    ),
    matrix: v.nullable(rows),
    /** a follows w_s / h_s while true. */
    aspectLinked: v.boolean((issue) => `must be true or false, not ${describe(issue.input)}`),
    perspective: obj({ fovyDeg: num, aspect: num, near: num, far: num }),
    orthographic: bounds,
    frustum: bounds,
    /** The far plane at infinity (perspective and frustum). */
    infiniteFar: v.boolean((issue) => `must be true or false, not ${describe(issue.input)}`),
  }),
  depth: obj({
    range: v.picklist(['NO', 'ZO'], (issue) => `must be NO ([−1, 1]) or ZO ([0, 1]), not ${describe(issue.input)}`),
    reversed: v.boolean((issue) => `must be true or false, not ${describe(issue.input)}`),
  }),
  viewport: obj({ x: num, y: num, width: num, height: num, near: num, far: num }),
  /** Whose conventions: NDC y and the window's origin (the depth range is `depth.range`). */
  api: v.picklist(GRAPHICS_APIS, (issue) => `must be one of ${GRAPHICS_APIS.join(', ')}, not ${describe(issue.input)}`),
  /** Index of the probed vertex in the model's vertex list. */
  probe: v.pipe(num, v.integer('must be a whole number'), v.minValue(0, 'must be 0 or more')),
  /**
   * The vertex shader's GLSL source (src/core/shader/source.ts); null for the
   * default, P · V · M · (p, 1), which the matrices draw without running it.
   */
  shader: v.nullable(v.string((issue) => `must be the shader's text or null, not ${describe(issue.input)}`)),
});

export type DocumentState = v.InferOutput<typeof DocumentSchema> & PipelineParams;

type Steps = DocumentState['modeling']['steps'];
/** The default scene's M = T · Rx · Ry · Rz · S: lifted, and turned −30° about y. */
const DEFAULT_STEPS = () =>
  trsSteps({ translation: [1.9, 0.7, 0.6], rotationDeg: [0, -30, 0], scale: [1, 1, 1] }) as Steps;

/** The name of a scene's one part, until it is named. */
export const LONE_PART_NAME = 'model';

/**
 * The default scene: the block letter F, turned and lifted so that its top arm
 * pokes out of the right side of the frustum, seen by a camera from the upper
 * right front, through a 40° perspective with the aspect of the 600 × 400 viewport.
 */
export function defaultDocument(): DocumentState {
  const modeling = { steps: DEFAULT_STEPS() };
  return {
    version: DOCUMENT_VERSION,
    model: 'letter-f',
    modeling,
    parts: [{ name: LONE_PART_NAME, model: 'letter-f', parent: null, modeling }],
    part: 0,
    viewing: { eye: [2.5, 2, 4.5], target: [0, 0.2, 0], up: [0, 1, 0], matrix: null },
    projection: {
      kind: 'perspective',
      matrix: null,
      aspectLinked: true,
      perspective: { fovyDeg: 40, aspect: 1.5, near: 1.5, far: 10 },
      orthographic: { left: -3, right: 3, bottom: -2, top: 2, near: 1.5, far: 10 },
      frustum: { left: -0.9, right: 0.5, bottom: -0.4, top: 0.6, near: 1.5, far: 10 },
      infiniteFar: false,
    },
    depth: { range: 'NO', reversed: false },
    viewport: { x: 0, y: 0, width: 600, height: 400, near: 0, far: 1 },
    api: 'opengl',
    probe: 7,
    shader: null,
  };
}

/**
 * Keep the document consistent after a patch: while `aspectLinked`, a follows
 * w_s / h_s; a patch that sets a to another value unlinks it (the user meant that a).
 * A shader that is the default's text is held as null.
 */
export function normalizeDocument(given: DocumentState, patch: unknown): DocumentState {
  // The default shader's own text is the default: null, drawn by the matrices.
  let next = given.shader === DEFAULT_VERTEX_SHADER ? { ...given, shader: null } : given;
  // A step that is on is written without `on` (only `on: false` is kept), so that equal products read the same.
  if (next.modeling.steps.some((s) => s.on === true))
    next = {
      ...next,
      modeling: { steps: next.modeling.steps.map(({ on, ...s }) => (on === false ? { ...s, on } : s)) as Steps },
    };
  const pr = next.projection;
  const w = next.viewport.width,
    h = next.viewport.height;
  if (!pr.aspectLinked || !(w > 0 && h > 0)) return next;
  const patched = (patch as { projection?: { perspective?: { aspect?: unknown }; aspectLinked?: unknown } } | null)
    ?.projection;
  const wantsAspect = patched?.perspective?.aspect !== undefined && patched.aspectLinked === undefined;
  if (wantsAspect && pr.perspective.aspect !== w / h) return { ...next, projection: { ...pr, aspectLinked: false } };
  if (pr.perspective.aspect === w / h) return next;
  return { ...next, projection: { ...pr, perspective: { ...pr.perspective, aspect: w / h } } };
}

/** The dotted path of a valibot issue, e.g. 'projection.perspective.near'. */
function pathOf(issue: v.BaseIssue<unknown>): string {
  return (issue.path ?? []).map((p) => String(p.key)).join('.') || '(state)';
}

/** Every problem with a candidate document: shape first, then meaning. Empty when it is valid. */
export function validateDocument(doc: unknown): Problem[] {
  return checkDocument(doc).problems;
}

/**
 * `validateDocument`, and the pipeline of the document when it has one
 * (computed once here, so that the store need not compute it again).
 */
export function checkDocument(doc: unknown): { problems: Problem[]; pipeline?: Pipeline } {
  const parsed = v.safeParse(DocumentSchema, doc);
  if (!parsed.success) {
    const problems = parsed.issues.map((issue) => {
      const path = pathOf(issue);
      return { path, message: `${path} ${issue.message}.` };
    });
    return { problems };
  }
  const d = parsed.output as DocumentState;
  const problems: Problem[] = [];
  const r = computePipeline(d);
  if (!r.ok) problems.push(...r.problems);
  const pipeline = r.ok ? r.pipeline : undefined;
  const shaderWrong = d.shader === null ? null : shaderProblem(d.shader);
  if (shaderWrong) problems.push({ path: 'shader', message: shaderWrong });
  const unready = d.parts.findIndex((q) => !modelReady(q.model));
  if (unready >= 0) {
    const m = d.parts[unready]!.model;
    problems.push({
      path: unready === d.part ? 'model' : `parts.${unready}.model`,
      message:
        m === 'file'
          ? 'No model file has been read yet: open one first (OBJ, glTF or STL).'
          : `The ${MODEL_TITLES[m]} is still loading; choose it again in a moment.`,
    });
    return { problems, pipeline };
  }
  const n = vertexCount(modelById(d.model));
  if (d.probe >= n)
    problems.push({
      path: 'probe',
      message: `probe must be a vertex number from 0 to ${n - 1} of this model, not ${d.probe}.`,
    });
  return { problems, pipeline };
}
