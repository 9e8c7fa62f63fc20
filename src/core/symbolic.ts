/**
 * Which entries of each stage matrix its parameters set, and by which
 * formula, in the handout's symbols; the other entries are fixed by the form
 * (0 or 1 or −1). Used to mark the cells of the matrix editors.
 */
import type { DepthConvention, ProjectionKind } from './projection';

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

/** The depth row's two entries for a projection kind and depth convention. */
function depthRow(kind: ProjectionKind, depth: DepthConvention): [string, string] {
  const persp = kind !== 'orthographic';
  let row: [string, string] = persp
    ? depth.range === 'NO' ? ['(n+f)/(n−f)', '2nf/(n−f)'] : ['f/(n−f)', 'nf/(n−f)']
    : depth.range === 'NO' ? ['−2/(f−n)', '−(f+n)/(f−n)'] : ['−1/(f−n)', '−n/(f−n)'];
  if (depth.reversed) row = [`reversed: −(${row[0]})`, depth.range === 'ZO' ? `reversed: ${persp ? '−' : '1 −'}(${row[1]})` : `reversed: −(${row[1]})`];
  return row;
}

/** M_projection's parameter entries for each kind (perspective: d = 1/tan(θ_fovy/2)). */
export function projectionFormulas(kind: ProjectionKind, depth: DepthConvention): CellFormulas {
  const [A, B] = depthRow(kind, depth);
  if (kind === 'perspective') return grid({ '00': 'd/a', '11': 'd', '22': A, '23': B });
  if (kind === 'frustum') return grid({ '00': '2n/(r−l)', '02': '(r+l)/(r−l)', '11': '2n/(t−b)', '12': '(t+b)/(t−b)', '22': A, '23': B });
  return grid({ '00': '2/(r−l)', '03': '−(r+l)/(r−l)', '11': '2/(t−b)', '13': '−(t+b)/(t−b)', '22': A, '23': B });
}

/** M_viewport's parameter entries. */
export function viewportFormulas(depth: DepthConvention): CellFormulas {
  const z: [string, string] = depth.range === 'NO' ? ['(f_s−n_s)/2', '(f_s+n_s)/2'] : ['f_s−n_s', 'n_s'];
  return grid({ '00': 'w_s/2', '03': 's_x + w_s/2', '11': 'h_s/2', '13': 's_y + h_s/2', '22': z[0], '23': z[1] });
}
