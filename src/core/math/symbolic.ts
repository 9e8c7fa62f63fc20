/**
 * Which entries of each stage matrix its parameters set, and by which
 * formula, in the handout's symbols; the other entries are fixed by the form
 * (0 or 1 or −1). Used to mark the cells of the matrix editors.
 */
import type { DepthConvention, ProjectionConvention, ProjectionKind } from '../pipeline/projection';
import { isOn, type ModelingStep } from '../pipeline/modeling';

/** An entry negated, in plain text (U+2212) or in TeX: y flipped for NDC y down, y negated by M_viewport. */
const negPlain = (x: string) => (x.startsWith('−') ? x.slice(1) : `−${x}`);
const negTex = (x: string) => (x.startsWith('-') ? x.slice(1) : `-${x}`);

/** A 4 × 4 grid: a formula where a parameter sets the entry, null where the form fixes it. */
export type CellFormulas = (string | null)[][];

const grid = (cells: Record<string, string>): CellFormulas =>
  [0, 1, 2, 3].map((i) => [0, 1, 2, 3].map((j) => cells[`${i}${j}`] ?? null));

/** M_object→world = [A t; 0ᵀ 1]: A from rotation and scale, t the translation. */
export function modelingFormulas(): CellFormulas {
  const c: Record<string, string> = {};
  for (let i = 0; i < 3; i++) {
    for (let j = 0; j < 3; j++) c[`${i}${j}`] = `a${i + 1}${j + 1} (rotation · scale)`;
    c[`${i}3`] = `t${i + 1}`;
  }
  return grid(c);
}

/** M_world→view = [Rᵀ −Rᵀt; 0ᵀ 1]: rows of Rᵀ are the camera axes x, y, z. */
export function viewingFormulas(): CellFormulas {
  const axis = ['x', 'y', 'z'];
  const c: Record<string, string> = {};
  for (let i = 0; i < 3; i++) {
    for (let j = 0; j < 3; j++) c[`${i}${j}`] = `${axis[i]}${j + 1} (camera ${axis[i]} axis)`;
    c[`${i}3`] = `−${axis[i]} · t`;
  }
  return grid(c);
}

/**
 * The depth row (A, B) of an infinite far plane: −1, −2n (NO) or −1, −n (ZO); reversed 1, 2n (NO) or 0, n (ZO).
 * `minus` is the notation's minus sign.
 */
function infiniteDepthRow(depth: DepthConvention, minus: string): [string, string] {
  const zo = depth.range === 'ZO';
  return depth.reversed ? (zo ? ['0', 'n'] : ['1', '2n']) : [`${minus}1`, zo ? `${minus}n` : `${minus}2n`];
}

/** The depth row's two entries for a projection kind and depth convention. */
function depthRow(kind: ProjectionKind, depth: ProjectionConvention): [string, string] {
  const persp = kind !== 'orthographic';
  if (persp && depth.infiniteFar) return infiniteDepthRow(depth, '−');
  let row: [string, string] = persp
    ? depth.range === 'NO'
      ? ['(n+f)/(n−f)', '2nf/(n−f)']
      : ['f/(n−f)', 'nf/(n−f)']
    : depth.range === 'NO'
      ? ['−2/(f−n)', '−(f+n)/(f−n)']
      : ['−1/(f−n)', '−n/(f−n)'];
  // Reversed Z: row 3 becomes −row 3, plus row 4 under ZO (z' = w − z).
  if (depth.reversed) {
    const zo = depth.range === 'ZO';
    row = [persp && zo ? `−(${row[0]}) − 1` : `−(${row[0]})`, !persp && zo ? `1 − (${row[1]})` : `−(${row[1]})`];
  }
  return row;
}

/** M_projection's parameter entries for each kind (perspective: d = 1/tan(θ_fovy/2)); row 2 negated for NDC y down. */
export function projectionFormulas(kind: ProjectionKind, depth: ProjectionConvention): CellFormulas {
  const [A, B] = depthRow(kind, depth);
  const y = (x: string) => (depth.ndcYDown ? negPlain(x) : x);
  if (kind === 'perspective') return grid({ '00': 'd/a', '11': y('d'), '22': A, '23': B });
  if (kind === 'frustum')
    return grid({
      '00': '2n/(r−l)',
      '02': '(r+l)/(r−l)',
      '11': y('2n/(t−b)'),
      '12': y('(t+b)/(t−b)'),
      '22': A,
      '23': B,
    });
  return grid({ '00': '2/(r−l)', '03': '−(r+l)/(r−l)', '11': y('2/(t−b)'), '13': y('−(t+b)/(t−b)'), '22': A, '23': B });
}

/** M_viewport's parameter entries; `flipY` when the window's y runs against NDC's. */
export function viewportFormulas(depth: DepthConvention, flipY = false): CellFormulas {
  const z: [string, string] = depth.range === 'NO' ? ['(f_s−n_s)/2', '(f_s+n_s)/2'] : ['f_s−n_s', 'n_s'];
  return grid({
    '00': 'w_s/2',
    '03': 's_x + w_s/2',
    '11': flipY ? '−h_s/2' : 'h_s/2',
    '13': 's_y + h_s/2',
    '22': z[0],
    '23': z[1],
  });
}

/** LaTeX of a 4 × 4 matrix from its entries (row by row). */
function bmatrix(rows: string[][]): string {
  return `\\begin{bmatrix} ${rows.map((r) => r.join(' & ')).join(' \\\\ ')} \\end{bmatrix}`;
}

/** The symbolic form of each stage, in the handout's notation, for KaTeX. */
export function stageTex(
  stage: 'modeling' | 'viewing' | 'projection' | 'division' | 'viewport',
  kind: ProjectionKind,
  depth: ProjectionConvention,
  flipY = false,
): string {
  switch (stage) {
    case 'modeling':
      return `\\mathbf{M}_{\\text{object}\\to\\text{world}} = ${bmatrix([
        ['a_{11}', 'a_{12}', 'a_{13}', 't_1'],
        ['a_{21}', 'a_{22}', 'a_{23}', 't_2'],
        ['a_{31}', 'a_{32}', 'a_{33}', 't_3'],
        ['0', '0', '0', '1'],
      ])} = \\mathbf{T}\\,\\mathbf{R}_x\\mathbf{R}_y\\mathbf{R}_z\\,\\mathbf{S}`;
    case 'viewing':
      return (
        `\\mathbf{M}_{\\text{world}\\to\\text{view}} = \\begin{bmatrix} \\mathbf{R}^T & ` +
        `-\\mathbf{R}^T\\mathbf{t} \\\\ \\mathbf{0}^T & 1 \\end{bmatrix},\\quad \\mathbf{R} = \\begin{bmatrix} ` +
        `\\mathbf{x} & \\mathbf{y} & \\mathbf{z} \\end{bmatrix}`
      );
    case 'division':
      return `(x, y, z)_{\\text{ndc}} = \\frac{(x, y, z)_{\\text{clip}}}{w_{\\text{clip}}}`;
    case 'viewport': {
      const z = depth.range === 'NO' ? ['\\frac{f_s-n_s}{2}', '\\frac{f_s+n_s}{2}'] : ['f_s-n_s', 'n_s'];
      return `\\mathbf{M}_{\\text{viewport}} = ${bmatrix([
        ['\\frac{w_s}{2}', '0', '0', 's_x+\\frac{w_s}{2}'],
        ['0', flipY ? '-\\frac{h_s}{2}' : '\\frac{h_s}{2}', '0', 's_y+\\frac{h_s}{2}'],
        ['0', '0', z[0]!, z[1]!],
        ['0', '0', '0', '1'],
      ])}`;
    }
    case 'projection': {
      const persp = kind !== 'orthographic';
      let [A, B] = persp
        ? depth.range === 'NO'
          ? ['\\frac{n+f}{n-f}', '\\frac{2nf}{n-f}']
          : ['\\frac{f}{n-f}', '\\frac{nf}{n-f}']
        : depth.range === 'NO'
          ? ['\\frac{-2}{f-n}', '-\\frac{f+n}{f-n}']
          : ['\\frac{-1}{f-n}', '-\\frac{n}{f-n}'];
      const wRow = persp ? ['0', '0', '-1', '0'] : ['0', '0', '0', '1'];
      // Reversed Z pre-multiplies the flip z' = −z (NO) or z' = w − z (ZO): row 3 becomes −row 3 (+ row 4 under ZO).
      if (persp && depth.infiniteFar) [A, B] = infiniteDepthRow(depth, '-');
      else if (depth.reversed) {
        const zo = depth.range === 'ZO';
        [A, B] = [
          persp && zo ? `-\\left(${A}\\right) - 1` : `-\\left(${A}\\right)`,
          !persp && zo ? `1 - \\left(${B}\\right)` : `-\\left(${B}\\right)`,
        ];
      }
      const d = kind === 'perspective' ? ',\\quad d = \\frac{1}{\\tan(\\theta_{fovy}/2)}' : '';
      const rows: string[][] =
        kind === 'perspective'
          ? [['\\frac{d}{a}', '0', '0', '0'], ['0', 'd', '0', '0'], ['0', '0', A, B], wRow]
          : kind === 'frustum'
            ? [
                ['\\frac{2n}{r-l}', '0', '\\frac{r+l}{r-l}', '0'],
                ['0', '\\frac{2n}{t-b}', '\\frac{t+b}{t-b}', '0'],
                ['0', '0', A, B],
                wRow,
              ]
            : [
                ['\\frac{2}{r-l}', '0', '0', '-\\frac{r+l}{r-l}'],
                ['0', '\\frac{2}{t-b}', '0', '-\\frac{t+b}{t-b}'],
                ['0', '0', A, B],
                wRow,
              ];
      // NDC y down (Vulkan): row 2 negated.
      if (depth.ndcYDown) rows[1] = rows[1]!.map((x) => (x === '0' ? x : negTex(x)));
      return `\\mathbf{M}_{\\text{projection}} = ${bmatrix(rows)}${d}`;
    }
  }
}

/** A number as the product of steps shows it: at most 3 decimals, a true minus sign in text, "-" in TeX. */
const stepNumber = (v: number, tex: boolean) => {
  const s = String(Number(v.toFixed(3)) + 0);
  return tex ? s : s.replace('-', '−');
};

/** One step's factor: T(t), R_x(θ), R_a(θ) about a typed axis a, S(s), A (a typed matrix). */
function stepFactor(s: ModelingStep, tex: boolean, numbers: boolean): string {
  const n = (v: number) => stepNumber(v, tex);
  const vec = (v: readonly number[]) => `(${v.map(n).join(', ')})`;
  const bold = (x: string) => (tex ? `\\mathbf{${x}}` : x);
  const sub = (x: string, i: string) => (tex ? `${bold(x)}_{${i}}` : `${x}_${i}`);
  switch (s.kind) {
    case 'translate':
      return numbers ? `${bold('T')}${vec(s.by)}` : bold('T');
    case 'scale':
      return numbers ? `${bold('S')}${vec(s.by)}` : bold('S');
    case 'rotate': {
      const axis = typeof s.axis === 'string' ? s.axis : tex ? '\\mathbf{a}' : 'a';
      const angle = `${n(s.deg)}${tex ? '^\\circ' : '°'}`;
      const about = typeof s.axis === 'string' || !numbers ? '' : `, a = ${vec(s.axis)}`;
      return numbers ? `${sub('R', axis)}(${angle}${about})` : sub('R', axis);
    }
    case 'matrix':
      return bold('A');
  }
}

/**
 * M_object→world as the product of its steps that are on, in symbols and in
 * numbers, e.g.  M = T R_y S  and  M = T(1.9, 0.7, 0.6) R_y(−30°) S(1, 1, 1).
 * TeX for KaTeX, and the same in plain text (shown until KaTeX has loaded).
 */
export function stepsProduct(steps: readonly ModelingStep[]): { tex: string; plain: string } {
  const on = steps.filter(isOn);
  const lhs = { tex: '\\mathbf{M}_{\\text{object}\\to\\text{world}}', plain: 'M_object→world' };
  if (on.length === 0) return { tex: `${lhs.tex} = \\mathbf{I}`, plain: `${lhs.plain} = I` };
  const join = (tex: boolean, numbers: boolean) => on.map((s) => stepFactor(s, tex, numbers)).join(tex ? '\\,' : ' · ');
  return {
    tex: `\\begin{aligned} ${lhs.tex} &= ${join(true, false)} \\\\ &= ${join(true, true)} \\end{aligned}`,
    plain: `${lhs.plain} = ${join(false, false)} = ${join(false, true)}`,
  };
}
