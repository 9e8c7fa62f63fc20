/**
 * One modeling step's fields (modelingSteps.ts): a translate or scale step's
 * x, y, z, a rotation's axis (x, y, z, or one typed) and θ, a typed matrix's
 * cells (matrixStep.ts). Each edit replaces that step alone; the fields
 * follow the store until `disposers` are run (the list is rebuilt).
 */
import type { ModelingStep } from '../../core/pipeline/modeling';
import { stepSymbol, withStep } from '../../core/pipeline/stepReadings';
import type { DocumentState } from '../../state/document';
import type { Store } from '../../state/store';
import { h } from '../dom';
import { createMatrixStepFields } from './matrixStep';
import { createNumberField, type FieldSpec } from './numberField';

const stepsOf = (d: DocumentState) => d.modeling.steps;

export function stepFields(store: Store, s: ModelingStep, i: number, disposers: (() => void)[]): HTMLElement[] {
  const field = (
    key: string,
    symbol: string,
    name: string,
    range: [number, number, number],
    get: FieldSpec['get'],
    make: (v: number) => ModelingStep,
    unit?: string,
  ) =>
    createNumberField(
      store,
      {
        id: `modeling-step-${i}-${key}`,
        symbol,
        name: `${stepSymbol(i)}, ${name}`,
        unit,
        min: range[0],
        max: range[1],
        step: range[2],
        get,
        patch: (v) => ({ modeling: { steps: withStep(stepsOf(store.doc.peek()), i, make(v)) } }),
      },
      disposers,
    );
  const current = () => stepsOf(store.doc.peek())[i]!;
  const vector = (key: 'by' | 'axis', symbol: string, name: string, range: [number, number, number]) =>
    ['x', 'y', 'z'].map((c, j) =>
      field(
        `${key === 'by' ? symbol : 'axis'}-${c}`,
        `${symbol} ${c}`,
        `${name}, ${c}`,
        range,
        (d) => {
          const st = stepsOf(d)[i];
          const v = st && (st as { by?: number[]; axis?: unknown })[key];
          return Array.isArray(v) ? (v[j] as number) : Number.NaN;
        },
        (v) => {
          const st = current() as ModelingStep & { by?: number[]; axis?: number[] };
          const next = [...(st[key] as number[])];
          next[j] = v;
          return { ...st, [key]: next } as ModelingStep;
        },
      ),
    );
  switch (s.kind) {
    case 'translate':
      return vector('by', 't', 'translation t', [-10, 10, 0.05]);
    case 'scale':
      return vector('by', 's', 'scale factor (negative: a reflection)', [-3, 3, 0.05]);
    case 'matrix':
      return [createMatrixStepFields(store, i, disposers)];
    case 'rotate': {
      const axis = h(
        'select',
        { id: `modeling-step-${i}-axis`, 'aria-label': `${stepSymbol(i)}, the axis of the rotation` },
        h('option', { value: 'x' }, 'x axis'),
        h('option', { value: 'y' }, 'y axis'),
        h('option', { value: 'z' }, 'z axis'),
        h('option', { value: 'typed' }, 'an axis typed (x, y, z)'),
      );
      axis.value = typeof s.axis === 'string' ? s.axis : 'typed';
      axis.addEventListener('change', () => {
        const st = current() as Extract<ModelingStep, { kind: 'rotate' }>;
        const from =
          typeof st.axis === 'string' ? ({ x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1] } as const)[st.axis] : st.axis;
        const to = axis.value === 'typed' ? [...from] : (axis.value as 'x' | 'y' | 'z');
        store.setState({
          modeling: { steps: withStep(stepsOf(store.doc.peek()), i, { ...st, axis: to as [number, number, number] }) },
        });
      });
      const deg = field(
        'deg',
        'θ',
        'rotation angle about the axis',
        [-180, 180, 1],
        (d) => {
          const st = stepsOf(d)[i];
          return st?.kind === 'rotate' ? st.deg : Number.NaN;
        },
        (v) => ({ ...(current() as Extract<ModelingStep, { kind: 'rotate' }>), deg: v }),
        '°',
      );
      return [
        h('label', { class: 'select' }, 'about ', axis),
        ...(typeof s.axis === 'string' ? [] : vector('axis', 'a', 'axis direction', [-1, 1, 0.05])),
        deg,
      ];
    }
  }
}
