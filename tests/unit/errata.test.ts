import { describe, expect, it } from 'vitest';
import { mat4 } from 'gl-matrix';
import {
  halfAnglePerspective,
  handoutOrthographic,
  handoutPerspective,
  handoutProductArray,
  viewportOfClip,
} from '../../src/core/pipeline/errata';
import { fromRows } from '../../src/core/math/mat4';

const DEG = Math.PI / 180;
const rowsOf = (m: ArrayLike<number>) => [0, 1, 2, 3].map((i) => [0, 1, 2, 3].map((j) => m[4 * j + i] as number));

describe('the errata, as the handout writes them', () => {
  const p = { fovyDeg: 60, aspect: 1.5, near: 0.5, far: 20 };
  it('errata 1: only (2,2) differs from gl-matrix, holding a = 1.5 instead of d = 1.7321', () => {
    const right = rowsOf(mat4.perspectiveNO(new Float64Array(16), 60 * DEG, 1.5, 0.5, 20));
    const wrong = handoutPerspective(p);
    const diffs = right.flatMap((r, i) => r.flatMap((v, j) => (Math.abs(v - wrong[i]![j]!) > 1e-12 ? [[i, j]] : [])));
    expect(diffs).toEqual([[1, 1]]);
    expect(wrong[1]![1]).toBe(1.5);
  });
  it('errata 2: only (1,1) differs from gl-matrix ortho, holding 2n/(r−l) = 0.2 instead of 0.4', () => {
    const b = { left: -2, right: 3, bottom: -1, top: 2, near: 0.5, far: 20 };
    const right = rowsOf(mat4.ortho(new Float64Array(16), -2, 3, -1, 2, 0.5, 20));
    const wrong = handoutOrthographic(b);
    expect(wrong[0]![0]).toBeCloseTo(0.2, 12);
    expect(right[0]![0]).toBeCloseTo(0.4, 12);
    expect(wrong.slice(1)).toEqual(right.slice(1));
  });
  it('errata 5: reading θ_fovy as the half angle gives d = 1/tan 60°, the matrix of a 120° frustum', () => {
    const wrong = halfAnglePerspective(p);
    // Hand calculation: 1/tan(60°) = 0.57735; that is gl-matrix's matrix for θ_fovy = 120°.
    expect(wrong[1]![1]).toBeCloseTo(0.57735, 5);
    const wide = rowsOf(mat4.perspectiveNO(new Float64Array(16), 120 * DEG, 1.5, 0.5, 20));
    wrong.forEach((r, i) => {
      r.forEach((v, j) => {
        expect(v).toBeCloseTo(wide[i]![j]!, 12);
      });
    });
  });
  it('errata 3: the array of terms sums, row by row, to M p', () => {
    const M = fromRows([
      [1, 2, 3, 4],
      [5, 6, 7, 8],
      [9, 10, 11, 12],
      [0, 0, 0, 1],
    ]);
    const arr = handoutProductArray(M, [1, -1, 2]);
    expect(arr[0]).toEqual([1, -2, 6, 4]);
    expect(arr.map((r) => r.reduce((a, b) => a + b, 0))).toEqual([9, 21, 33, 1]);
  });
  it('errata 4: the viewport of clip coordinates is off by the factor w', () => {
    // Hand calculation: 600 × 400 viewport, clip (1, 0.5, 0, 2): NDC (0.5, 0.25) lands at (450, 250); the clip point at (600, 300).
    const S = fromRows([
      [300, 0, 0, 300],
      [0, 200, 0, 200],
      [0, 0, 0.5, 0.5],
      [0, 0, 0, 1],
    ]);
    expect(viewportOfClip(S, [1, 0.5, 0, 2])).toEqual([600, 300]);
  });
});
