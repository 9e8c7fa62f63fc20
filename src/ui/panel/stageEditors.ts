/**
 * The editor of each stage: its matrix (typed cells), what the matrix is,
 * and its parameters (sliders and number fields: stageParameters.ts). A parameter edit rewrites
 * the matrix; a cell edit rewrites the parameters where the matrix keeps
 * their form, and detaches them where it does not.
 */
import type { ReadonlySignal } from '@preact/signals-core';
import { panelEffect } from '../../state/deferred';
import type { MatrixOrder } from '../../state/display';
import { classify } from '../../core/math/classify';
import { decomposeTRS } from '../../core/math/decompose';
import type { Mat4 } from '../../core/math/mat4';
import { conventionOfParams, viewportFlipsY, type Pipeline } from '../../core/pipeline/pipeline';
import {
  modelingFormulas,
  projectionFormulas,
  viewingFormulas,
  viewportFormulas,
  type CellFormulas,
} from '../../core/math/symbolic';
import type { DocumentState } from '../../state/document';
import { patchForMatrix, toParametric, type EditableStage } from '../../state/editing';
import { copyText } from '../clipboard';
import type { Store } from '../../state/store';
import { h, setFlag, setText } from '../dom';
import { formatNumber } from '../format';
import { createMatrixEditor } from './matrixEditor';
import { parameterPanel } from './stageParameters';
import { exportMatrix, type ExportFormat } from '../../core/math/export';

type Doc = DocumentState;

const MATRIX: Record<EditableStage, { name: string; of(p: Pipeline): Mat4; formulas(d: Doc): CellFormulas }> = {
  modeling: {
    name: 'modeling matrix M_object→world',
    of: (p) => p.worldFromObject,
    formulas: () => modelingFormulas(),
  },
  viewing: { name: 'viewing matrix M_world→view', of: (p) => p.viewFromWorld, formulas: () => viewingFormulas() },
  projection: {
    name: 'projection matrix M_projection',
    of: (p) => p.clipFromView,
    formulas: (d) => projectionFormulas(d.projection.kind, conventionOfParams(d)),
  },
  viewport: {
    name: 'viewport matrix M_viewport',
    of: (p) => p.screenFromNdc,
    formulas: (d) => viewportFormulas(d.depth, viewportFlipsY(conventionOfParams(d))),
  },
};

/** What the matrix is, in a sentence, plus what matters for its stage. */
function describeMatrix(stage: EditableStage, m: Mat4, d: Doc): string {
  const c = classify(m);
  switch (stage) {
    case 'modeling':
      return c.summary;
    case 'viewing':
      return `${c.summary} R is ${c.orthonormal ? 'orthonormal: the camera’s axes are unit length and at right angles' : 'not orthonormal: this is not a camera a lookAt could give'}.`;
    case 'projection': {
      if (d.projection.matrix)
        return (
          `Projective, typed by hand: it has no ${d.projection.kind} parameters (an oblique or general ` +
          `projection). det = ${formatNumber(c.det, 4)}.`
        );
      const k = d.projection.kind;
      return k === 'orthographic'
        ? 'Orthographic: affine, w stays 1, so the division changes nothing.'
        : `Perspective${k === 'frustum' ? ' (general frustum)' : ''}: projective, w = −z_view, so the division shrinks far things.`;
    }
    case 'viewport':
      return 'Scale and offset only: done by fixed-function hardware (glViewport, glDepthRange).';
  }
}

const DETACH_WHY: Record<'modeling' | 'viewing' | 'projection', string> = {
  modeling: 'it has a shear, so no translate · rotate · scale gives it',
  viewing: 'it is not rigid, so no eye, target and up give it',
  projection: 'it has no perspective, orthographic or frustum form',
};

export interface StageEditor {
  readonly matrix: HTMLElement;
  readonly details: HTMLElement;
}

export function createStageEditor(stage: EditableStage, store: Store, order: ReadonlySignal<MatrixOrder>): StageEditor {
  const spec = MATRIX[stage];
  const editor = createMatrixEditor({
    name: spec.name,
    id: stage,
    order,
    apply(rows, preview) {
      const r = patchForMatrix(store.doc.peek(), stage, rows);
      if ('errors' in r) return r.errors.map((e) => e.message);
      const s = store.setState(r.patch, { preview });
      return s.ok ? [] : s.errors.map((e) => e.message);
    },
    commit: () => store.commit(),
    cancel: () => store.cancel(),
  });
  const kind = h('p', { class: 'matrix-kind', 'aria-live': 'polite' });
  const detachedText = h('span', {});
  const back = h('button', { type: 'button', class: 'back-to-params' }, 'Back to parameters');
  const detached = h('div', { class: 'detached', hidden: true }, detachedText, ' ', back);
  back.addEventListener('click', () => {
    if (stage === 'viewport') return;
    const d = store.doc.peek();
    // The nearest parametric matrix; if its parameters are not valid, the parameters kept from before.
    if (store.setState(toParametric(d, stage)).ok) return;
    // The nearest parametric matrix is not valid (a flattened M): the parameters kept from before, or T · R · S of I.
    store.setState(stage === 'modeling' ? { modeling: { translation: [0, 0, 0] } } : { [stage]: { matrix: null } });
  });
  const params = parameterPanel(stage, store);
  // Copy the matrix out: GLSL (column-major, as mat4 takes it), a gl-matrix / three.js array, LaTeX, plain rows.
  const format = h(
    'select',
    { 'aria-label': `Format to copy ${spec.name} in`, class: 'copy-format' },
    h('option', { value: 'glsl' }, 'GLSL mat4'),
    h('option', { value: 'array' }, 'gl-matrix / three.js array'),
    h('option', { value: 'latex' }, 'LaTeX bmatrix'),
    h('option', { value: 'rows' }, 'plain rows'),
  );
  const copy = h('button', { type: 'button', class: 'copy-matrix' }, 'Copy');
  const copied = h('output', { class: 'copy-status' });
  copy.addEventListener('click', async () => {
    await copyText(exportMatrix(spec.of(store.pipeline.peek()), format.value as ExportFormat), copied, 'Copied.');
  });
  const exporter = h('div', { class: 'matrix-export' }, format, copy, copied);
  const details = h('details', { class: 'params', open: true }, h('summary', {}, 'Parameters'), params);

  panelEffect(() => {
    const p = store.pipeline.value;
    const d = store.doc.value;
    const m = spec.of(p);
    editor.set(m, spec.formulas(d));
    setText(kind, describeMatrix(stage, m, d));
    // The modeling stage is detached when its steps are one typed matrix (a typed M the steps could not express).
    const typed =
      stage === 'modeling'
        ? d.modeling.steps.length === 1 && d.modeling.steps[0]!.kind === 'matrix'
        : stage !== 'viewport' && d[stage].matrix !== null;
    setFlag(detached, 'hidden', !typed);
    params.classList.toggle('is-detached', typed && stage !== 'modeling');
    if (typed)
      setText(
        detachedText,
        stage === 'modeling'
          ? `M is one typed matrix step${decomposeTRS(m) ? '' : `, because ${DETACH_WHY.modeling}`}.`
          : `Parameters detached: the matrix is used as typed, because ${DETACH_WHY[stage as 'viewing']}.`,
      );
  });
  return { matrix: h('div', {}, editor.element, kind, detached, exporter), details };
}
