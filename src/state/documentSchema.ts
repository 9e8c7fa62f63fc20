/**
 * The document's shape, as a valibot schema: each field's type, with a message
 * in words for each way it can be wrong. The meaning of the values is the
 * core's to check (src/core/pipeline/validate.ts). A chunk of its own, loaded
 * by `loadDocumentSchema` (document.ts) before anything from outside the page
 * is set: a link, the scene kept in this browser, the API.
 */
import * as v from 'valibot';
import { MODEL_IDS } from '../core/models/models';
import { GRAPHICS_APIS } from '../core/pipeline/conventions';
import type { Problem } from '../core/pipeline/validate';
import type { ModelingStep } from '../core/pipeline/modeling';

/** The document format's version: a new one migrates the old (none has been needed yet). */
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

/** The document's fields as the schema types them. */
export type DocumentShape = v.InferOutput<typeof DocumentSchema>;

/** The dotted path of a valibot issue, e.g. 'projection.perspective.near'. */
function pathOf(issue: v.BaseIssue<unknown>): string {
  return (issue.path ?? []).map((p) => String(p.key)).join('.') || '(state)';
}

/** What is wrong with the shape of a candidate document, each with its path; empty when the shape is right. */
export function shapeProblems(doc: unknown): Problem[] {
  const parsed = v.safeParse(DocumentSchema, doc);
  if (parsed.success) return [];
  return parsed.issues.map((issue) => {
    const path = pathOf(issue);
    return { path, message: `${path} ${issue.message}.` };
  });
}
