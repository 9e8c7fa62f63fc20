/**
 * A scene of parts, each placed in its parent's frame: the matrix stack of
 * glPushMatrix / glPopMatrix, three.js's Object3D (matrixWorld =
 * parent.matrixWorld · matrix) and glTF's nodes. Part i has its own steps,
 * M_own,i = S₁ · … · Sₖ (modeling.ts), and its M_object→world is its
 * ancestors' product times its own:
 *
 *   M_i = M_own,root · … · M_own,parent · M_own,i
 *
 * A parent is an earlier part (or none), so the list is its own topological
 * order and has no cycle.
 */
import { multiply, type Mat4 } from '../math/mat4';
import { worldFromObjectSteps, type ModelingStep } from '../pipeline/modeling';
import type { Problem } from '../pipeline/validate';

/** At most this many parts in a scene. */
export const MAX_PARTS = 8;
/** A part's name is at most this many characters. */
export const MAX_PART_NAME = 40;

export interface Part {
  name: string;
  /** The model's id (core/models/models.ts). */
  model: string;
  /** The index of an earlier part, or null for a root. */
  parent: number | null;
  /** The part's own steps, in its parent's frame. */
  modeling: { steps: readonly ModelingStep[] };
}

/** M_object→world of every part, index for index: each its parent's M times its own steps' product. */
export function worldFromEachPart(parts: readonly Part[]): Mat4[] {
  const out: Mat4[] = [];
  parts.forEach((p, i) => {
    const own = worldFromObjectSteps(p.modeling.steps);
    out[i] = p.parent === null ? own : multiply(out[p.parent]!, own);
  });
  return out;
}

/** What a scene of more than one part is checked by (core/parts/check.ts, which comes with the scenes of parts). */
type PartsCheck = (parts: readonly Part[], part: number, out: Problem[]) => void;
let fullCheck: PartsCheck | null = null;

/** Check scenes of parts with `check` from now on (state/partsSupport.ts installs core/parts/check.ts's). */
export function usePartsCheck(check: PartsCheck): void {
  fullCheck = check;
}

/** Whether a scene of more than one part can be checked yet. */
export const partsCheckReady = (): boolean => fullCheck !== null;

/**
 * Every problem with a list of parts and the part in hand. A scene of one
 * part with no parent, the scene of every link without `parts`, needs nothing
 * more; any other waits for the scenes of parts' own checks to have loaded.
 */
export function validateParts(parts: readonly Part[], part: number, out: Problem[]): void {
  if (fullCheck) fullCheck(parts, part, out);
  else if (parts.length !== 1 || parts[0]!.parent !== null || part !== 0)
    out.push({ path: 'parts', message: 'The scene of parts is still loading; try again in a moment.' });
}
