import { expect } from 'vitest';

/** Expect two column-major matrices (or arrays) to agree element by element within tol. */
export function expectClose(actual: ArrayLike<number>, expected: ArrayLike<number>, tol = 1e-9): void {
  expect(actual.length).toBe(expected.length);
  for (let i = 0; i < expected.length; i++) {
    const a = actual[i] as number,
      e = expected[i] as number;
    if (!(Math.abs(a - e) <= tol * Math.max(1, Math.abs(e)))) {
      throw new Error(
        `element ${i}: got ${a}, expected ${e} (tol ${tol})\nactual   ${Array.from(actual).join(', ')}\nexpected ${Array.from(expected).join(', ')}`,
      );
    }
  }
}

/** Expect rows (math order) to match expected rows rounded to `digits` decimals. */
export function expectRows(actual: number[][], expected: number[][], digits = 4): void {
  const r = (v: number) => Number(v.toFixed(digits)) + 0; // + 0 turns −0 into 0
  expect(actual.map((row) => row.map(r))).toEqual(expected.map((row) => row.map(r)));
}

/** A fresh float64 gl-matrix output array. */
export const out16 = () => new Float64Array(16);

type V3 = [number, number, number];
/** The modeling stage as the five steps T(t) · Rx · Ry · Rz · S(s), written out here (not built by the code under test). */
export function trsModeling(translation: readonly number[], rotationDeg: readonly number[], scale: readonly number[]) {
  return {
    steps: [
      { kind: 'translate' as const, by: [...translation] as V3 },
      { kind: 'rotate' as const, axis: 'x' as const, deg: rotationDeg[0]! },
      { kind: 'rotate' as const, axis: 'y' as const, deg: rotationDeg[1]! },
      { kind: 'rotate' as const, axis: 'z' as const, deg: rotationDeg[2]! },
      { kind: 'scale' as const, by: [...scale] as V3 },
    ],
  };
}

export { trsOf } from '../browser/reference';
