/**
 * A read-only 4×4 matrix shown in rows, as the handout writes it, or in
 * memory order (see matrixEditor.ts). Each cell carries its row and column
 * for screen readers and tests.
 */
import type { ReadonlySignal } from '@preact/signals-core';
import { panelEffect } from '../../state/deferred';
import { toRows, type Mat4 } from '../../core/math/mat4';
import type { MatrixOrder } from '../../state/display';
import { h, setAttr, setText } from '../dom';
import { formatNumber } from '../format';
import { cellLabel, cellPlace, placeCells } from './matrixEditor';

export interface MatrixTable {
  readonly element: HTMLTableElement;
  set(m: Mat4): void;
}

export function createMatrixTable(name: string, id: string, order: ReadonlySignal<MatrixOrder>): MatrixTable {
  const cells: HTMLTableCellElement[][] = [];
  const body = h('tbody');
  const trs = [0, 1, 2, 3].map(() => h('tr'));
  body.append(...trs);
  // Each cell: its index (in memory order) and its number, a text node updated in place.
  for (let i = 0; i < 4; i++)
    cells.push(
      [0, 1, 2, 3].map((j) =>
        h(
          'td',
          { 'data-row': i + 1, 'data-col': j + 1 },
          h('span', { class: 'cell-index', 'aria-hidden': 'true' }),
          document.createTextNode(''),
        ),
      ),
    );
  let rows = toRows(new Float64Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]));
  const element = h(
    'table',
    { class: 'matrix', 'data-matrix': id, 'aria-label': `${name}, 4 rows of 4 numbers` },
    body,
  );
  const fill = () => {
    const o = order.peek();
    rows.forEach((r, i) => {
      r.forEach((v, j) => {
        const td = cells[i]![j]!;
        const text = formatNumber(v);
        setText(td.firstChild as HTMLElement, cellPlace(i, j, o).index);
        (td.lastChild as Text).data = text;
        setAttr(td, 'aria-label', cellLabel(name, i, j, text, o));
        setAttr(td, 'title', String(v));
      });
    });
  };
  panelEffect(() => {
    const o = order.value;
    element.dataset.order = o;
    placeCells(trs, cells, o);
    fill();
  });
  return {
    element,
    set(m) {
      rows = toRows(m);
      fill();
    },
  };
}
