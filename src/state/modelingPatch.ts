/**
 * The modeling stage's old fields, read as steps. Links, kept scenes and
 * API calls from before the steps name `translation`, `rotationDeg`,
 * `scale` and `matrix`; they mean the five steps T · Rx · Ry · Rz · S, or one
 * typed matrix. A patch that names them is rewritten to name `steps`.
 */
import type { Rows } from '../core/math/mat4';
import { trsOfSteps, trsSteps, type ModelingStep, type TrsParams } from '../core/pipeline/modeling';
import type { DocumentState } from './document';
import { isPlainObject } from './merge';

const LEGACY = ['translation', 'rotationDeg', 'scale', 'matrix'] as const;
const IDENTITY_TRS: TrsParams = { translation: [0, 0, 0], rotationDeg: [0, 0, 0], scale: [1, 1, 1] };

/** t, rotation and s of the current steps when they are the five; else those of the identity (the old fields name no other steps). */
export function currentTrs(steps: readonly ModelingStep[]): TrsParams {
  return trsOfSteps(steps) ?? IDENTITY_TRS;
}

/** The steps a typed matrix is read as: one matrix step. */
export const matrixSteps = (rows: Rows): ModelingStep[] => [{ kind: 'matrix', rows }];

/**
 * The patch with its old modeling fields as steps:
 *   matrix: rows            → one matrix step (the old link's exact M);
 *   matrix: null (alone)    → the steps as they are (the typed matrix stays a step: the panel's
 *                             "Back to parameters" takes its nearest T · R · S, state/editing.ts);
 *   translation, rotationDeg, scale → the five steps, the fields not named kept from the current
 *                             five (or the identity's, when the steps are not those five).
 * `steps` in the same patch wins. Fields of the wrong shape are passed on for the schema to name.
 */
export function readLegacyModeling(current: DocumentState, patch: Record<string, unknown>): Record<string, unknown> {
  const m = patch.modeling;
  if (!isPlainObject(m) || !LEGACY.some((k) => k in m)) return patch;
  const { translation, rotationDeg, scale, matrix, ...rest } = m;
  if ('steps' in rest) return { ...patch, modeling: rest };
  let steps: unknown;
  if (matrix !== undefined && matrix !== null) steps = matrixSteps(matrix as Rows);
  else if (translation === undefined && rotationDeg === undefined && scale === undefined)
    steps = current.modeling.steps;
  else {
    const base = currentTrs(current.modeling.steps);
    steps = trsSteps({
      translation: (translation ?? base.translation) as TrsParams['translation'],
      rotationDeg: (rotationDeg ?? base.rotationDeg) as TrsParams['rotationDeg'],
      scale: (scale ?? base.scale) as TrsParams['scale'],
    });
  }
  return { ...patch, modeling: { ...rest, steps } };
}

/**
 * A problem's path in the steps an old patch was read as, back in that
 * patch's fields (so that a message points at what the caller wrote):
 *   modeling.steps.0.by.i → modeling.translation.i, steps.(1|2|3).deg → rotationDeg.(0|1|2),
 *   steps.4.by.i → scale.i, steps.0.rows… → matrix… (a typed matrix's one step).
 */
export function legacyPath(patch: Record<string, unknown>, path: string): string {
  const m = patch.modeling;
  if (!isPlainObject(m) || !LEGACY.some((k) => k in m) || 'steps' in m) return path;
  const hit = /^modeling\.steps\.(\d+)\.(by|deg|rows)(.*)$/.exec(path);
  if (!hit) return path;
  const [, i, field, tail] = hit;
  if (field === 'rows') return `modeling.matrix${tail}`;
  if (field === 'deg') return `modeling.rotationDeg.${Number(i) - 1}`;
  return `modeling.${i === '0' ? 'translation' : 'scale'}${tail}`;
}
