/**
 * A matrix written out for another place: GLSL (mat4 takes its 16 numbers
 * column by column), a gl-matrix / three.js `elements` array (column-major
 * too), LaTeX bmatrix and plain rows (both row by row, as in math).
 */
import { toRows, type Mat4 } from './mat4';

export type ExportFormat = 'glsl' | 'array' | 'latex' | 'rows';

const n = (v: number) => (Object.is(v, -0) ? '0' : String(Number(v.toPrecision(9))));
/** GLSL float literals need a decimal point. */
const f = (v: number) => {
  const s = n(v);
  return /[.e]/.test(s) ? s : `${s}.0`;
};

export function exportMatrix(m: Mat4, format: ExportFormat): string {
  const cols = [0, 1, 2, 3].map((j) => [0, 1, 2, 3].map((i) => m[4 * j + i]!));
  const rows = toRows(m);
  switch (format) {
    case 'glsl':
      return `mat4(\n${cols.map((c) => `  ${c.map(f).join(', ')}`).join(',\n')}\n)`;
    case 'array':
      return `[${Array.from(m, n).join(', ')}]`;
    case 'latex':
      return `\\begin{bmatrix}\n${rows.map((r) => `  ${r.map(n).join(' & ')}`).join(' \\\\\n')}\n\\end{bmatrix}`;
    case 'rows':
      return rows.map((r) => r.map(n).join('\t')).join('\n');
  }
}
