/**
 * The repair exercise's inputs (src/core/practice/repair.ts): the stage's
 * matrix as a grid of fields, the wrong cell among them, and the target
 * picture beside it with the picture the grid makes now drawn over it. A
 * cell typed (Enter or leaving it) sets the scene's matrix, so the screen
 * view follows; a cell that is not a number says so beside the grid and
 * changes nothing.
 */
import type { Rows, Row4 } from '../../core/math/mat4';
import { pictureOf } from '../../core/models/picture';
import type { Exercise } from '../../core/practice/exercise';
import { editableCells, STAGE_SYMBOL, withStageMatrix } from '../../core/practice/repair';
import { h, setText } from '../dom';
import { formatNumber } from '../format';
import { parseNumber } from '../parse';
import { targetPicture } from './targetPicture';

export interface RepairFields {
  element: HTMLElement;
  /** The grid's matrix, or null (with the messages shown) when a cell is not a number. */
  read(): Rows | null;
  /** Write a matrix into the grid (Show me) and draw its picture. */
  write(rows: Rows): void;
}

/** The grid and the picture of a repair exercise; `typed(rows)` sets the scene's matrix and returns the problem when it cannot be used. */
export function repairFields(ex: Exercise, typed: (rows: Rows) => string | null): RepairFields {
  const r = ex.repair!;
  const { params, model } = ex.scene;
  const vp = params.viewport;
  const editable = new Set(editableCells(r.stage).map(([i, j]) => `${i},${j}`));
  const error = h('p', { class: 'field-error', id: 'practice-repair-error', role: 'alert' });
  const inputs: HTMLInputElement[][] = r.wrong.map((row, i) =>
    row.map((v, j) => {
      const input = h('input', {
        type: 'text',
        inputmode: 'decimal',
        autocomplete: 'off',
        spellcheck: 'false',
        class: 'practice-cell',
        value: formatNumber(v, 3),
        'aria-label': `row ${i + 1}, column ${j + 1}`,
        'aria-describedby': 'practice-repair-error',
      });
      if (!editable.has(`${i},${j}`)) input.readOnly = true;
      return input;
    }),
  );
  const grid = h(
    'table',
    { class: 'practice-grid', 'aria-label': STAGE_SYMBOL[r.stage] },
    h('tbody', {}, ...inputs.map((row) => h('tr', {}, ...row.map((input) => h('td', {}, input))))),
  );

  const figure = targetPicture(
    params,
    model,
    pictureOf(withStageMatrix(params, r.stage, r.right), model),
    pictureOf(params, model),
    `The target picture (solid) and the picture ${STAGE_SYMBOL[r.stage]} makes now (dashed), in the ${vp.width} × ${vp.height} px window`,
    'Target: solid. Now: dashed. Enter in a cell tries it out; Check answers.',
  );
  const draw = (rows: Rows) => figure.draw(pictureOf(withStageMatrix(params, r.stage, rows), model));

  const read = (): Rows | null => {
    let problem = '';
    const rows = inputs.map(
      (row, i) =>
        row.map((input, j) => {
          const p = parseNumber(input.value);
          const bad = !p.ok ? p.message : !Number.isFinite(p.value) ? 'Type a finite number.' : '';
          input.toggleAttribute('aria-invalid', bad !== '');
          if (bad && !problem) problem = `Row ${i + 1}, column ${j + 1}: ${bad}`;
          return p.ok ? p.value : NaN;
        }) as Row4,
    ) as Rows;
    setText(error, problem);
    return problem ? null : rows;
  };
  const apply = () => {
    const rows = read();
    if (!rows) return;
    const problem = typed(rows);
    setText(error, problem ?? '');
    if (!problem) draw(rows);
  };
  for (const row of inputs)
    for (const input of row) {
      input.addEventListener('change', apply);
      // Enter tries the cell out (the picture follows); only Check answers, so trying is not a wrong answer.
      input.addEventListener('keydown', (e) => {
        if (e.key !== 'Enter') return;
        e.preventDefault();
        apply();
      });
    }
  return {
    element: h(
      'div',
      { class: 'practice-repair' },
      h(
        'div',
        { class: 'practice-repair-matrix' },
        h('p', { class: 'practice-stage' }, STAGE_SYMBOL[r.stage]),
        grid,
        error,
      ),
      figure.element,
    ),
    read,
    write(rows) {
      rows.forEach((row, i) => {
        row.forEach((v, j) => {
          inputs[i]![j]!.value = formatNumber(v, 3);
        });
      });
      read();
      draw(rows);
    },
  };
}
