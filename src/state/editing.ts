/**
 * From an edit of a matrix cell to a patch of the document. A typed matrix
 * that still has its stage's parametric form rewrites the parameters (and the
 * stage stays parametric); one that does not is kept as typed, and the
 * parameters are detached. `toParametric` is the one action back.
 */
import { fromRows, toRows, type Mat4, type Rows } from '../core/math/mat4';
import {
  decomposeLookAt,
  decomposeProjection,
  decomposeTRS,
  decomposeViewport,
  lookAtDistance,
  nearestLookAt,
  nearestProjection,
  nearestTRS,
} from '../core/math/decompose';
import { screenFromNdc } from '../core/pipeline/viewport';
import { trsSteps, worldFromObjectSteps } from '../core/pipeline/modeling';
import { matrixSteps } from './modelingPatch';
import type { Problem } from '../core/pipeline/validate';
import type { DocumentState } from './document';
import { conventionOfParams, selectedFar, viewportFlipsY } from '../core/pipeline/pipeline';

export type EditableStage = 'modeling' | 'viewing' | 'projection' | 'viewport';

export type Patch = Record<string, unknown>;

/** The patch that makes a stage's matrix equal `rows`, or the reason it cannot. */
export function patchForMatrix(
  doc: DocumentState,
  stage: EditableStage,
  rows: Rows,
): { patch: Patch } | { errors: Problem[] } {
  const m = fromRows(rows);
  switch (stage) {
    case 'modeling': {
      // Typed cells that keep the form T · R · S are the five steps again; any other M is one typed step.
      const trs = decomposeTRS(m);
      return { patch: { modeling: { steps: trs ? trsSteps(trs) : matrixSteps(rows) } } };
    }
    case 'viewing': {
      const look = decomposeLookAt(m, lookAtDistance(doc.viewing));
      return { patch: { viewing: look ? { ...look, matrix: null } : { matrix: rows } } };
    }
    case 'projection': {
      const q = decomposeProjection(m, conventionOfParams(doc), selectedFar(doc.projection));
      if (!q) return { patch: { projection: { matrix: rows } } };
      const extra =
        q.kind === 'perspective' &&
        doc.projection.aspectLinked &&
        q.perspective.aspect !== doc.viewport.width / doc.viewport.height
          ? { aspectLinked: false }
          : {};
      return { patch: { projection: { ...q, matrix: null, ...extra } } };
    }
    case 'viewport': {
      const v = decomposeViewport(m, doc.depth.range, viewportFlipsY(conventionOfParams(doc)));
      if (v) return { patch: { viewport: v } };
      return { errors: [viewportFormProblem(m, doc)] };
    }
  }
}

/**
 * M_viewport is fixed-function (glViewport, glDepthRange): it only scales and
 * offsets. Names the first entry that breaks that form and the value it must have.
 */
function viewportFormProblem(m: Mat4, doc: DocumentState): Problem {
  const r = toRows(m);
  // The viewport the diagonal and the last column ask for, rebuilt: its entries are the form.
  const flip = viewportFlipsY(conventionOfParams(doc));
  const w = 2 * r[0][0],
    h = (flip ? -2 : 2) * r[1][1];
  const want = toRows(
    screenFromNdc(
      { x: r[0][3] - w / 2, y: r[1][3] - h / 2, width: w, height: h, near: doc.viewport.near, far: doc.viewport.far },
      doc.depth.range,
      flip,
    ),
  );
  for (let i = 0; i < 4; i++)
    for (let j = 0; j < 4; j++) {
      const fixed = !(i === j && i < 3) && !(j === 3 && i < 3);
      if (fixed && Math.abs(r[i]![j]! - want[i]![j]!) > 1e-12) {
        return {
          path: `viewport.matrix.${i}.${j}`,
          message:
            `M_viewport is done by fixed-function hardware (glViewport, glDepthRange), which can only scale ` +
            `and offset: row ${i + 1}, column ${j + 1} must be ${want[i]![j]}.`,
        };
      }
    }
  return {
    path: 'viewport.matrix',
    message: 'M_viewport must map NDC to window pixels by a scale and an offset per axis.',
  };
}

/** The patch that returns a detached stage to its parameters, taking the nearest parametric matrix. */
export function toParametric(doc: DocumentState, stage: 'modeling' | 'viewing' | 'projection'): Patch {
  switch (stage) {
    case 'modeling': {
      const trs = nearestTRS(worldFromObjectSteps(doc.modeling.steps));
      return trs ? { modeling: { steps: trsSteps(trs) } } : {};
    }
    case 'viewing': {
      const rows = doc.viewing.matrix;
      const look = rows ? nearestLookAt(fromRows(rows), lookAtDistance(doc.viewing)) : null;
      return { viewing: { ...(look ?? {}), matrix: null } };
    }
    case 'projection': {
      const rows = doc.projection.matrix;
      const q = rows ? nearestProjection(fromRows(rows), conventionOfParams(doc), selectedFar(doc.projection)) : null;
      return { projection: { ...(q ?? {}), matrix: null } };
    }
  }
}
