/**
 * A typed matrix step's cells: rows 1 to 3 of an affine matrix (row 4 is
 * 0 0 0 1), typed. A cell that is not a number, or a matrix the step cannot
 * take, says why beside the cells; the last valid matrix stays.
 */
import type { ModelingStep } from '../../core/pipeline/modeling';
import { stepSymbol, withStep } from '../../core/pipeline/stepReadings';
import type { Rows } from '../../core/math/mat4';
import { panelEffect } from '../../state/deferred';
import type { Store } from '../../state/store';
import { h, setText, setValue } from '../dom';
import { formatNumber } from '../format';
import { parseNumber } from '../parse';

export function createMatrixStepFields(store: Store, i: number, disposers: (() => void)[]): HTMLElement {
  const msgId = `modeling-step-${i}-matrix-msg`;
  const msg = h('span', { class: 'field-msg', id: msgId, role: 'status' });
  const rowsOf = (): Rows | null => {
    const s = store.doc.peek().modeling.steps[i];
    return s?.kind === 'matrix' ? s.rows : null;
  };
  const cells = [0, 1, 2].map((r) =>
    [0, 1, 2, 3].map((c) =>
      h('input', {
        type: 'text',
        inputmode: 'decimal',
        class: 'matrix-step-cell',
        id: `modeling-step-${i}-m${r + 1}${c + 1}`,
        'aria-label': `${stepSymbol(i)}, row ${r + 1}, column ${c + 1}`,
        'aria-describedby': msgId,
        autocomplete: 'off',
        spellcheck: 'false',
      }),
    ),
  );
  const apply = (commit: boolean) => {
    const rows = rowsOf();
    if (!rows) return;
    const next = rows.map((row) => [...row]) as Rows;
    for (const [r, line] of cells.entries())
      for (const [c, cell] of line.entries()) {
        const p = parseNumber(cell.value);
        if (!p.ok) {
          setText(msg, `Row ${r + 1}, column ${c + 1}: ${p.message}`);
          cell.setAttribute('aria-invalid', 'true');
          return;
        }
        cell.removeAttribute('aria-invalid');
        next[r]![c] = p.value;
      }
    const r = store.setState(
      {
        modeling: {
          steps: withStep(store.doc.peek().modeling.steps, i, { kind: 'matrix', rows: next } as ModelingStep),
        },
      },
      { preview: !commit },
    );
    setText(msg, r.ok ? '' : `${r.errors.map((e) => e.message).join(' ')} It stays as it was.`);
    if (commit) store.commit();
  };
  for (const line of cells)
    for (const cell of line) {
      cell.addEventListener('input', () => apply(false));
      cell.addEventListener('change', () => apply(true));
    }
  disposers.push(
    panelEffect(() => {
      const s = store.doc.value.modeling.steps[i];
      if (s?.kind !== 'matrix') return;
      for (const [r, line] of cells.entries())
        for (const [c, cell] of line.entries())
          if (document.activeElement !== cell) setValue(cell, formatNumber(s.rows[r]![c]!, 6));
    }),
  );
  return h(
    'div',
    { class: 'matrix-step' },
    h(
      'div',
      { class: 'matrix-step-grid', role: 'group', 'aria-label': `${stepSymbol(i)}, rows 1 to 3 (row 4 is 0 0 0 1)` },
      ...cells.flat(),
      ...['0', '0', '0', '1'].map((t) => h('span', { class: 'matrix-step-fixed', 'aria-hidden': 'true' }, t)),
    ),
    msg,
  );
}
