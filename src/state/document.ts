/**
 * The document state: plain data, the single source of truth, what a shared
 * link will carry. Versioned from day one so that old links can be migrated.
 * Validated as a whole on every way in: the schema (documentSchema.ts)
 * checks the shape, the core's checks (`computePipeline`) the meaning.
 */
import { MODEL_TITLES, modelById, modelReady, vertexCount } from '../core/models/models';
import { computePipeline, type Pipeline, type PipelineParams } from '../core/pipeline/pipeline';
import type { Problem } from '../core/pipeline/validate';
import { DEFAULT_VERTEX_SHADER } from '../core/shader/source';
import { shaderProblem } from './shaderEngine';
import { trsSteps } from '../core/pipeline/modeling';
import type { DocumentShape } from './documentSchema';

export type DocumentState = DocumentShape & PipelineParams;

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
    // (The schema's DOCUMENT_VERSION: the type is that literal, so that a new version cannot be missed here.)
    version: 1,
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

/** Every problem with a candidate document: shape first, then meaning. Empty when it is valid. */
export function validateDocument(doc: unknown): Problem[] {
  return checkDocument(doc).problems;
}

/** The schema's check of a document's shape, once its chunk has come (null before). */
let shapeProblems: ((doc: unknown) => Problem[]) | null = null;
let schemaLoading: Promise<void> | null = null;
/**
 * Load the document's schema, a chunk of its own. The page's first frame
 * needs none: its scene is the default one, or a link's or the kept one, read
 * after this has come. Until then only the page's own controls set the
 * document, whose patches have the document's shape by construction: their
 * values are still checked, by the core.
 */
export function loadDocumentSchema(): Promise<void> {
  schemaLoading ??= import('./documentSchema').then((m) => {
    shapeProblems = m.shapeProblems;
  });
  return schemaLoading;
}

/**
 * `validateDocument`, and the pipeline of the document when it has one
 * (computed once here, so that the store need not compute it again).
 */
export function checkDocument(doc: unknown): { problems: Problem[]; pipeline?: Pipeline } {
  const wrongShape = shapeProblems?.(doc) ?? [];
  if (wrongShape.length) return { problems: wrongShape };
  const d = doc as DocumentState;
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
