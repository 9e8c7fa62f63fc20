/**
 * The repair exercise's inputs (src/core/practiceRepair.ts): the stage's
 * matrix as a grid of fields, the wrong cell among them, and the target
 * picture beside it with the picture the grid makes now drawn over it. A
 * cell typed (Enter or leaving it) sets the scene's matrix, so the screen
 * view follows; a cell that is not a number says so beside the grid and
 * changes nothing.
 */
import { API_INFO } from '../../core/conventions';
import type { Rows, Row4 } from '../../core/mat4';
import { modelById, type Model } from '../../core/models';
import { pictureOf, type Picture } from '../../core/picture';
import type { Exercise } from '../../core/practice';
import { editableCells, STAGE_SYMBOL, withStageMatrix } from '../../core/practiceRepair';
import { h, setText } from '../dom';
import { formatNumber } from '../format';
import { parseNumber } from '../parse';

const SVG = 'http://www.w3.org/2000/svg';
const svg = (name: string, attrs: Record<string, string | number>) => {
  const el = document.createElementNS(SVG, name);
  for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, String(v));
  return el;
};

/**
 * The model's edges as index pairs: each triangle side once, leaving out a
 * side between two triangles of one flat face (the diagonals a quad is cut by).
 */
function edgesOf(m: Model): [number, number][] {
  const { triangles: t, vertices: v } = m;
  const normal = (k: number): [number, number, number] => {
    const [a, b, c] = [t[k]! * 3, t[k + 1]! * 3, t[k + 2]! * 3];
    const u = [v[b]! - v[a]!, v[b + 1]! - v[a + 1]!, v[b + 2]! - v[a + 2]!],
      w = [v[c]! - v[a]!, v[c + 1]! - v[a + 1]!, v[c + 2]! - v[a + 2]!];
    const n: [number, number, number] = [
      u[1]! * w[2]! - u[2]! * w[1]!,
      u[2]! * w[0]! - u[0]! * w[2]!,
      u[0]! * w[1]! - u[1]! * w[0]!,
    ];
    const l = Math.hypot(...n) || 1;
    return [n[0] / l, n[1] / l, n[2] / l];
  };
  const sides = new Map<string, { pair: [number, number]; normals: [number, number, number][] }>();
  for (let k = 0; k < t.length; k += 3) {
    const n = normal(k);
    for (const [a, b] of [
      [t[k]!, t[k + 1]!],
      [t[k + 1]!, t[k + 2]!],
      [t[k + 2]!, t[k]!],
    ] as const) {
      const key = a < b ? `${a},${b}` : `${b},${a}`;
      const side = sides.get(key) ?? { pair: [a, b], normals: [] };
      side.normals.push(n);
      sides.set(key, side);
    }
  }
  const flat = (ns: [number, number, number][]) =>
    ns.length === 2 && ns[0]![0] * ns[1]![0] + ns[0]![1] * ns[1]![1] + ns[0]![2] * ns[1]![2] > 0.999;
  return [...sides.values()].filter((s) => !flat(s.normals)).map((s) => s.pair);
}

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

  // The picture: the window's rectangle, the target's edges solid, the grid's now dashed; window y up (OpenGL) or down.
  const edges = edgesOf(modelById(model));
  const yDown = API_INFO[params.api ?? 'opengl'].windowYDown;
  const pad = 0.08 * Math.max(vp.width, vp.height);
  const picture = svg('svg', {
    class: 'practice-picture',
    viewBox: `${vp.x - pad} ${-pad} ${vp.width + 2 * pad} ${vp.height + 2 * pad}`,
    role: 'img',
    'aria-label': `The target picture (solid) and the picture ${STAGE_SYMBOL[r.stage]} makes now (dashed), in the ${vp.width} × ${vp.height} px window`,
  });
  picture.append(svg('rect', { x: vp.x, y: 0, width: vp.width, height: vp.height, class: 'window' }));
  const y = (v: number) => (yDown ? v - vp.y : vp.height - (v - vp.y));
  const lines = (pic: Picture | null, cls: string) => {
    const g = svg('g', { class: cls });
    if (pic)
      for (const [a, b] of edges)
        if (pic[a] && pic[b])
          g.append(svg('line', { x1: pic[a]![0], y1: y(pic[a]![1]), x2: pic[b]![0], y2: y(pic[b]![1]) }));
    return g;
  };
  const target = lines(pictureOf(withStageMatrix(params, r.stage, r.right), model), 'target');
  let now = lines(pictureOf(params, model), 'now');
  picture.append(target, now);
  const draw = (rows: Rows) => {
    const next = lines(pictureOf(withStageMatrix(params, r.stage, rows), model), 'now');
    now.replaceWith(next);
    now = next;
  };
  const legend = h(
    'figcaption',
    { class: 'note practice-legend' },
    'Target: solid. Now: dashed. Enter in a cell tries it out; Check answers.',
  );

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
      h('figure', { class: 'practice-target' }, picture, legend),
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
