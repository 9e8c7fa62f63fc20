/**
 * A read-only 4×4 matrix shown in rows, as the handout writes it. Each cell
 * carries its row and column for screen readers and tests.
 */
import { toRows, type Mat4 } from '../core/mat4';
import { h, setText } from './dom';
import { formatNumber } from './format';

export interface MatrixTable {
  readonly element: HTMLTableElement;
  set(m: Mat4): void;
}

export function createMatrixTable(name: string, id: string): MatrixTable {
  const cells: HTMLTableCellElement[][] = [];
  const body = h('tbody');
  for (let i = 0; i < 4; i++) {
    const row: HTMLTableCellElement[] = [];
    const tr = h('tr');
    for (let j = 0; j < 4; j++) {
      const td = h('td', { 'data-row': i + 1, 'data-col': j + 1 });
      row.push(td);
      tr.append(td);
    }
    cells.push(row);
    body.append(tr);
  }
  const element = h('table', { class: 'matrix', 'data-matrix': id, 'aria-label': `${name}, 4 rows of 4 numbers` }, body);
  return {
    element,
    set(m) {
      const rows = toRows(m);
      rows.forEach((r, i) =>
        r.forEach((v, j) => {
          const td = cells[i]![j]!;
          const text = formatNumber(v);
          setText(td, text);
          td.setAttribute('aria-label', `${name}, row ${i + 1}, column ${j + 1}, ${text}`);
          td.title = String(v);
        }),
      );
    },
  };
}
