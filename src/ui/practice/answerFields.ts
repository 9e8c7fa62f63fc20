/**
 * The fields an exercise is answered in: a number field per part (with its
 * unit and its own error line), the planes to choose from for a clipped
 * vertex, the four matrices for "which matrix", or the repair grid
 * (practiceRepair.ts). A set-up has none: its answer is the scene. A shader
 * exercise shows its target picture: its answer is what the shader gives.
 */
import { answerParts, type Answer } from '../../core/practice/check';
import { asksNumbers, type Exercise, matrixLetter, PLANE_NAMES } from '../../core/practice/exercise';
import type { Rows } from '../../core/math/mat4';
import { h, setText } from '../dom';
import { formatNumber } from '../format';
import { parseNumber } from '../parse';
import { repairFields, type RepairFields } from './practiceRepair';

/** The labels of an answer's number fields: each part with its unit, `x (px)`. */
export const partLabels = (ex: Exercise): string[] =>
  answerParts(ex).map((p) => (p.unit ? `${p.name} (${p.unit})` : p.name));

export interface AnswerFields {
  element: HTMLElement;
  /** Lay out the fields of an exercise (none for a set-up). */
  pose(ex: Exercise): void;
  /** The answer typed or chosen; a string when none is chosen; null when a number field says why it cannot be read. */
  read(ex: Exercise): Answer | string | null;
  /** Type numbers into the number fields, as a click in the screen view does. */
  fill(numbers: readonly number[]): void;
  /** The repair grid shows these rows ("Show me"). */
  writeRepair(rows: Rows): void;
  /** The field a student types in first. */
  first(): HTMLElement | null;
}

/**
 * `setMatrix(stage, rows)` sets a repaired stage's matrix in the scene; it returns the problem, or null.
 * `shaderPicture(ex)` is a shader exercise's target picture, following the shader.
 */
export function createAnswerFields(
  setMatrix: (stage: string, rows: Rows) => string | null,
  shaderPicture: (ex: Exercise) => HTMLElement,
): AnswerFields {
  const element = h('div', { class: 'practice-fields' });
  let repair: RepairFields | null = null;
  const numberInputs = () => [...element.querySelectorAll<HTMLInputElement>('input')];

  function pose(ex: Exercise): void {
    element.replaceChildren();
    repair = null;
    if (ex.kind === 'repair') {
      const stage = ex.repair!.stage;
      repair = repairFields(ex, (rows) => setMatrix(stage, rows));
      element.append(repair.element);
      return;
    }
    if (ex.kind === 'setup') return;
    if (ex.kind === 'shader') {
      element.append(shaderPicture(ex));
      return;
    }
    if (asksNumbers(ex.kind)) {
      partLabels(ex).forEach((n, i) => {
        const input = h('input', {
          type: 'text',
          inputmode: 'decimal',
          autocomplete: 'off',
          spellcheck: 'false',
          id: `practice-n${i}`,
          'aria-describedby': `practice-e${i}`,
        });
        element.append(
          h(
            'label',
            { class: 'practice-number' },
            h('span', {}, n),
            input,
            h('span', { class: 'field-error', id: `practice-e${i}` }),
          ),
        );
      });
      return;
    }
    const group = h(
      'fieldset',
      { class: 'practice-choice' },
      h('legend', {}, ex.kind === 'clipped' ? 'The vertex is' : ex.kind === 'order' ? 'The order' : 'The matrix'),
    );
    const choices =
      ex.kind === 'clipped'
        ? [
            'kept',
            ...PLANE_NAMES.map((p) => `cut by ${p === 'behind the eye' ? 'w > 0 (behind the eye)' : `the ${p} plane`}`),
          ]
        : ex.kind === 'order'
          ? ex.options!.map((o, k) => `order ${matrixLetter(k)}: ${o.label}`)
          : ex.options!.map((_, k) => `matrix ${matrixLetter(k)}`);
    choices.forEach((c, k) => {
      const radio = h('input', { type: 'radio', name: 'practice-choice', value: String(k) });
      const label = h('label', { class: 'practice-option' }, radio, ` ${c}`);
      if (ex.kind === 'matrix') label.append(matrixTable(ex.options![k]!.rows));
      group.append(label);
    });
    element.append(group);
  }

  function read(ex: Exercise): Answer | string | null {
    if (asksNumbers(ex.kind)) {
      const numbers: number[] = [];
      let ok = true;
      numberInputs().forEach((input, i) => {
        const p = parseNumber(input.value);
        const message = !p.ok ? p.message : !Number.isFinite(p.value) ? 'Type a finite number.' : '';
        setText(element.querySelector(`#practice-e${i}`)!, message);
        input.toggleAttribute('aria-invalid', message !== '');
        if (message) ok = false;
        else numbers.push((p as { value: number }).value);
      });
      return ok ? { numbers } : null;
    }
    if (ex.kind === 'repair') {
      const rows = repair!.read();
      return rows ? { matrix: rows } : null;
    }
    const chosen = element.querySelector<HTMLInputElement>('input[type=radio]:checked');
    if (!chosen) return 'Choose one first.';
    const k = Number(chosen.value);
    if (ex.kind === 'matrix' || ex.kind === 'order') return { option: k };
    return k === 0 ? { kept: true } : { plane: PLANE_NAMES[k - 1]! };
  }

  return {
    element,
    pose,
    read,
    fill(numbers) {
      numberInputs().forEach((input, i) => {
        input.value = formatNumber(numbers[i]!, 1);
      });
    },
    writeRepair: (rows) => repair?.write(rows),
    first: () => element.querySelector<HTMLElement>('input:not([readonly])'),
  };
}

/** A stage matrix as a small table of its rows. */
function matrixTable(rows: readonly (readonly number[])[]): HTMLElement {
  return h(
    'table',
    { class: 'practice-matrix' },
    h('tbody', {}, ...rows.map((r) => h('tr', {}, ...r.map((v) => h('td', {}, formatNumber(v, 3)))))),
  );
}
