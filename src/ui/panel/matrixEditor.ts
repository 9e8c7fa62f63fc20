/**
 * A 4 × 4 matrix in rows whose cells can be typed into. Tab and the arrow
 * keys move between cells, Enter commits, Escape cancels; the mouse wheel or
 * a vertical drag on a cell nudges it (shift: finer). Cells set by the
 * parameters are marked, with their formula as a tooltip. Each cell tells a
 * screen reader its matrix, row, column and value.
 *
 * Shown in math order (row i of the matrix as row i on screen) or in memory
 * order (gl-matrix, three.js and GLSL store column by column: each line on
 * screen is then one column, elements [0..3], [4..7], …). Each cell shows its
 * index: ij in math order, [k] = [4j + i] in memory order.
 */
import type { ReadonlySignal } from '@preact/signals-core';
import { panelEffect } from '../../state/deferred';
import { toRows, type Mat4, type Rows } from '../../core/math/mat4';
import type { MatrixOrder } from '../../state/display';
import type { CellFormulas } from '../../core/math/symbolic';
import { h, setAttr, setText, setValue } from '../dom';
import { formatNumber } from '../format';
import { parseNumber } from '../parse';
import { checkNumber, type Problem } from '../../core/pipeline/validate';

export interface MatrixEditorOptions {
  /** The matrix's name for people, e.g. "projection matrix M_projection". */
  name: string;
  id: string;
  /** Apply a new matrix: as a preview (wheel, drag) or committed. Returns the problems, if any. */
  apply(rows: Rows, preview: boolean): string[];
  commit(): void;
  cancel(): void;
  /** Math (rows) or memory (column-major) order on screen. */
  order: ReadonlySignal<MatrixOrder>;
}

/** Where math cell (i, j) stands on screen, and the index it shows, in each order. */
export function cellPlace(i: number, j: number, order: MatrixOrder): { row: number; col: number; index: string } {
  return order === 'memory'
    ? { row: j, col: i, index: `[${4 * j + i}]` }
    : { row: i, col: j, index: `${i + 1}${j + 1}` };
}

/**
 * Put the cells (math rows of tds) into the four table rows in the order asked for: the same elements move, so focus
 * and typed text survive a switch.
 */
export function placeCells(
  trs: readonly HTMLTableRowElement[],
  tds: readonly (readonly HTMLTableCellElement[])[],
  order: MatrixOrder,
): void {
  for (const tr of trs) tr.replaceChildren();
  const placed = tds
    .flatMap((row, i) => row.map((td, j) => ({ td, at: cellPlace(i, j, order) })))
    .sort((a, b) => a.at.row - b.at.row || a.at.col - b.at.col);
  for (const { td, at } of placed) trs[at.row]!.append(td);
}

/** What a screen reader says of a cell. */
export function cellLabel(name: string, i: number, j: number, text: string, order: MatrixOrder): string {
  return order === 'memory'
    ? `${name}, element [${4 * j + i}] in memory (row ${i + 1}, column ${j + 1}), ${text}`
    : `${name}, row ${i + 1}, column ${j + 1}, ${text}`;
}

export interface MatrixEditor {
  readonly element: HTMLElement;
  set(m: Mat4, formulas: CellFormulas): void;
  /** Show a message under the matrix (or clear it with ''). */
  say(message: string): void;
}

export function createMatrixEditor(o: MatrixEditorOptions): MatrixEditor {
  let current: Rows = [
    [1, 0, 0, 0],
    [0, 1, 0, 0],
    [0, 0, 1, 0],
    [0, 0, 0, 1],
  ];
  const msg = h('p', { class: 'matrix-msg', role: 'status', id: `${o.id}-msg` });
  const cells: HTMLInputElement[][] = [];
  /** Cells with typed text not yet committed: updates leave them alone. */
  const dirty = [0, 1, 2, 3].map(() => [false, false, false, false]);
  const table = h('table', {
    class: 'matrix editable',
    'data-matrix': o.id,
    role: 'grid',
    'aria-label': `${o.name}, 4 rows of 4 numbers`,
    'aria-describedby': `${o.id}-msg`,
  });
  const body = h('tbody');
  table.append(body);

  const say = (m: string) => setText(msg, m);
  const label = (i: number, j: number, v: number) => cellLabel(o.name, i, j, formatNumber(v), o.order.peek());
  const withCell = (i: number, j: number, v: number): Rows =>
    current.map((row, a) => row.map((x, b) => (a === i && b === j ? v : x))) as Rows;
  /**
   * A cell's new value: held to the rule of a typed matrix's entries (finite, at
   * most 10⁶ in size) even where the matrix becomes parameters again, then applied.
   */
  const applyCell = (i: number, j: number, v: number, preview: boolean): string[] => {
    const bad: Problem[] = [];
    return checkNumber('', 'This entry', v, bad) ? o.apply(withCell(i, j, v), preview) : bad.map((b) => b.message);
  };
  const move = (i: number, j: number) => {
    const c = cells[(i + 4) % 4]![(j + 4) % 4]!;
    c.focus();
    c.select();
  };
  /** Move by an arrow as it looks on screen: in memory order a screen row is a column. */
  const moveBy = (i: number, j: number, di: number, dj: number) =>
    o.order.peek() === 'memory' ? move(i + dj, j + di) : move(i + di, j + dj);

  const cellContext: CellContext = {
    value: (i, j) => current[i]![j]!,
    dirty,
    say,
    applyCell,
    commit: () => o.commit(),
    moveBy,
  };
  const tds: HTMLTableCellElement[][] = [];
  const indices: HTMLElement[][] = [];
  const trs = [0, 1, 2, 3].map(() => h('tr', { role: 'row' }));
  body.append(...trs);
  for (let i = 0; i < 4; i++) {
    const row: HTMLInputElement[] = [];
    const tdRow: HTMLTableCellElement[] = [];
    const indexRow: HTMLElement[] = [];
    for (let j = 0; j < 4; j++) {
      const input = editableCell(i, j, cellContext);
      row.push(input);
      const index = h('span', { class: 'cell-index', 'aria-hidden': 'true' });
      indexRow.push(index);
      tdRow.push(h('td', { role: 'gridcell' }, index, input));
    }
    cells.push(row);
    tds.push(tdRow);
    indices.push(indexRow);
  }
  // Lay the cells out in the order asked for, each with its index.
  const orderNote = h('p', { class: 'note order-note' });
  panelEffect(() => {
    const order = o.order.value;
    table.dataset.order = order;
    setText(
      orderNote,
      order === 'memory'
        ? 'As stored in memory: each line is one column of the matrix; [k] is the index in the array.'
        : '',
    );
    placeCells(trs, tds, order);
    for (let i = 0; i < 4; i++)
      for (let j = 0; j < 4; j++) {
        setText(indices[i]![j]!, cellPlace(i, j, order).index);
        cells[i]![j]!.setAttribute('aria-label', label(i, j, current[i]![j]!));
      }
  });

  return {
    element: h('div', { class: 'matrix-editor' }, table, orderNote, msg),
    say,
    set(m, formulas) {
      current = toRows(m);
      current.forEach((row, i) => {
        row.forEach((v, j) => {
          const c = cells[i]![j]!;
          if (!dirty[i]![j]) setValue(c, formatNumber(v));
          setAttr(c, 'aria-label', label(i, j, v));
          const f = formulas[i]![j];
          c.classList.toggle('param-cell', f !== null);
          setAttr(c, 'title', f ? `${f} = ${v}` : `fixed by the form: ${v}`);
        });
      });
    },
  };
}

/** What a cell needs of its editor: the values, which cells hold typed text, the message, applying, moving. */
interface CellContext {
  value(i: number, j: number): number;
  /** Cells with typed text not yet committed: updates leave them alone. */
  dirty: boolean[][];
  say(message: string): void;
  applyCell(i: number, j: number, v: number, preview: boolean): string[];
  commit(): void;
  moveBy(i: number, j: number, di: number, dj: number): void;
}

/**
 * Cell (i, j): typed into (Enter commits, Escape restores, an arrow key
 * commits and moves), nudged by the wheel of a focused cell or a vertical
 * drag (a preview, committed when it stops).
 */
function editableCell(i: number, j: number, c: CellContext): HTMLInputElement {
  const input = h('input', {
    type: 'text',
    inputmode: 'decimal',
    autocomplete: 'off',
    spellcheck: 'false',
    'data-row': i + 1,
    'data-col': j + 1,
    class: 'cell',
  });
  const restore = () => {
    c.dirty[i]![j] = false;
    input.value = formatNumber(c.value(i, j));
    input.removeAttribute('aria-invalid');
  };
  const commitTyped = (): boolean => {
    if (!c.dirty[i]![j]) return true;
    const p = parseNumber(input.value);
    const where = `Row ${i + 1}, column ${j + 1}: `;
    if (!p.ok) {
      c.say(`${where}${p.message} It stays ${formatNumber(c.value(i, j))}.`);
      input.setAttribute('aria-invalid', 'true');
      restore();
      return false;
    }
    const problems = c.applyCell(i, j, p.value, false);
    if (problems.length) {
      c.say(`${where}${problems.join(' ')} It stays ${formatNumber(c.value(i, j))}.`);
      restore();
      return false;
    }
    c.say('');
    c.dirty[i]![j] = false;
    return true;
  };
  input.addEventListener('input', () => (c.dirty[i]![j] = true));
  // Focus selects the number (as a spreadsheet does): typing replaces it, an arrow key moves on.
  input.addEventListener('focus', () => input.select());
  input.addEventListener('blur', () => void commitTyped());
  input.addEventListener('keydown', (e) => {
    const atStart = input.selectionStart === 0 && input.selectionEnd === 0;
    const atEnd = input.selectionStart === input.value.length;
    if (e.key === 'Enter') {
      e.preventDefault();
      commitTyped();
      input.select();
    } else if (e.key === 'Escape') {
      e.preventDefault();
      restore();
      c.say('');
    } else if (
      e.key === 'ArrowUp' ||
      e.key === 'ArrowDown' ||
      (e.key === 'ArrowLeft' && (atStart || input.selectionStart !== input.selectionEnd)) ||
      (e.key === 'ArrowRight' && (atEnd || input.selectionStart !== input.selectionEnd))
    ) {
      e.preventDefault();
      if (!commitTyped()) return;
      const [di, dj] = { ArrowUp: [-1, 0], ArrowDown: [1, 0], ArrowLeft: [0, -1], ArrowRight: [0, 1] }[
        e.key as 'ArrowUp'
      ]!;
      c.moveBy(i, j, di!, dj!);
    }
  });
  // Nudge: the wheel steps the value; a vertical drag scrubs it. Both preview, and commit when they stop.
  const step = (e: { shiftKey: boolean }) => {
    const base = Math.abs(c.value(i, j)) >= 10 ? 1 : 0.1;
    return e.shiftKey ? base / 10 : base;
  };
  let wheelTimer = 0;
  input.addEventListener(
    'wheel',
    (e) => {
      if (document.activeElement !== input) return; // only a focused cell takes the wheel; otherwise the page scrolls
      e.preventDefault();
      const v = c.value(i, j) + (e.deltaY < 0 ? 1 : -1) * step(e);
      const problems = c.applyCell(i, j, round(v), true);
      c.say(problems.length ? `Row ${i + 1}, column ${j + 1}: ${problems.join(' ')}` : '');
      clearTimeout(wheelTimer);
      wheelTimer = window.setTimeout(() => {
        wheelTimer = 0;
        c.commit();
      }, 400);
    },
    { passive: false },
  );
  let drag: { y: number; v: number; id: number; moved: boolean } | null = null;
  input.addEventListener('pointerdown', (e) => {
    // A wheel's step still waiting to commit is its own step: committed now, before the drag previews over it.
    if (wheelTimer) {
      clearTimeout(wheelTimer);
      wheelTimer = 0;
      c.commit();
    }
    drag = { y: e.clientY, v: c.value(i, j), id: e.pointerId, moved: false };
  });
  input.addEventListener('pointermove', (e) => {
    if (!drag || drag.id !== e.pointerId) return;
    const dy = drag.y - e.clientY;
    if (!drag.moved && Math.abs(dy) < 4) return;
    if (!drag.moved) input.setPointerCapture(e.pointerId);
    drag.moved = true;
    e.preventDefault();
    const problems = c.applyCell(i, j, round(drag.v + Math.round(dy / 4) * step(e)), true);
    c.say(problems.length ? `Row ${i + 1}, column ${j + 1}: ${problems.join(' ')}` : '');
  });
  const endDrag = (e: PointerEvent) => {
    if (!drag || drag.id !== e.pointerId) return;
    if (drag.moved) c.commit();
    drag = null;
  };
  input.addEventListener('pointerup', endDrag);
  input.addEventListener('pointercancel', endDrag);
  return input;
}

/** Rounds a nudged value to 10 decimals (no 0.30000000000000004). */
function round(v: number): number {
  return Math.round(v * 1e10) / 1e10;
}
