import { describe, expect, it } from 'vitest';
import { Matrix4 } from 'three';
import { fromRows } from '../../src/core/math/mat4';
import { exportMatrix } from '../../src/core/math/export';

const M = fromRows([
  [1, 2, 3, 4],
  [5, 6, 7, 8],
  [9, 10, 11, 12],
  [0, 0, 0, 1],
]);

describe('matrix export', () => {
  it('GLSL mat4 lists the columns: its first four numbers are column 1 (1, 5, 9, 0)', () => {
    expect(exportMatrix(M, 'glsl')).toBe(
      'mat4(\n  1.0, 5.0, 9.0, 0.0,\n  2.0, 6.0, 10.0, 0.0,\n  3.0, 7.0, 11.0, 0.0,\n  4.0, 8.0, 12.0, 1.0\n)',
    );
  });
  it('the array is three.js Matrix4.elements (column-major), readable back with fromArray', () => {
    const arr = JSON.parse(exportMatrix(M, 'array')) as number[];
    expect(arr).toEqual(new Matrix4().set(1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 0, 0, 1).elements);
  });
  it('LaTeX and plain text are row by row', () => {
    expect(exportMatrix(M, 'latex')).toBe(
      '\\begin{bmatrix}\n  1 & 2 & 3 & 4 \\\\\n  5 & 6 & 7 & 8 \\\\\n  9 & 10 & 11 & 12 \\\\\n  0 & 0 & 0 & 1\n\\end{bmatrix}',
    );
    expect(exportMatrix(M, 'rows').split('\n')[1]).toBe('5\t6\t7\t8');
    expect(
      exportMatrix(
        fromRows([
          [-0, 0.1 + 0.2, 0, 0],
          [0, 1, 0, 0],
          [0, 0, 1, 0],
          [0, 0, 0, 1],
        ]),
        'rows',
      ).split('\n')[0],
    ).toBe('0\t0.3\t0\t0');
  });
});
