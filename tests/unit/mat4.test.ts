import { describe, expect, it } from 'vitest';
import { mat4 } from 'gl-matrix';
import {
  fitsGpu,
  fromRows,
  GPU_MAX_ENTRY,
  invert,
  isAffine,
  isFiniteMatrix,
  product,
  toRows,
} from '../../src/core/math/mat4';

/** A matrix with one entry (column-major index k) set to v, the identity elsewhere. */
const withEntry = (k: number, v: number) => {
  const m = mat4.identity(new Float64Array(16));
  m[k] = v;
  return m as unknown as Float64Array;
};

describe('the core’s 4 × 4 helpers', () => {
  it('fromRows reads rows; missing rows and entries are 0; toRows gives them back', () => {
    expect(
      Array.from(
        fromRows([
          [1, 2, 3, 4],
          [5, 6, 7, 8],
          [9, 10, 11, 12],
        ]),
      ),
    ).toEqual([1, 5, 9, 0, 2, 6, 10, 0, 3, 7, 11, 0, 4, 8, 12, 0]);
    expect(toRows(fromRows([[1, 2], [3]]))).toEqual([
      [1, 2, 0, 0],
      [3, 0, 0, 0],
      [0, 0, 0, 0],
      [0, 0, 0, 0],
    ]);
  });

  it('isAffine: the bottom row (0, 0, 0, 1) within 1e-12, each entry on its own, the bound itself outside', () => {
    expect(isAffine(withEntry(0, 5))).toBe(true);
    expect(isAffine(withEntry(3, 1e-13))).toBe(true);
    for (const k of [3, 7, 11]) {
      expect(isAffine(withEntry(k, 1e-6)), `entry ${k}`).toBe(false);
      expect(isAffine(withEntry(k, 1e-12)), `entry ${k} at the bound`).toBe(false);
    }
    expect(isAffine(withEntry(15, 1 + 1e-6))).toBe(false);
    expect(isAffine(withEntry(15, 1 + 2e-12))).toBe(false);
  });

  it('isFiniteMatrix looks at every entry, the last one too', () => {
    expect(isFiniteMatrix(withEntry(0, 1))).toBe(true);
    expect(isFiniteMatrix(withEntry(15, Number.NaN))).toBe(false);
    expect(isFiniteMatrix(withEntry(0, Number.POSITIVE_INFINITY))).toBe(false);
  });

  it('fitsGpu: entries up to GPU_MAX_ENTRY in size fit, one past it does not, nor NaN', () => {
    expect(fitsGpu(withEntry(5, GPU_MAX_ENTRY))).toBe(true);
    expect(fitsGpu(withEntry(5, -GPU_MAX_ENTRY))).toBe(true);
    expect(fitsGpu(withEntry(5, GPU_MAX_ENTRY * 1.0001))).toBe(false);
    expect(fitsGpu(withEntry(15, Number.NaN))).toBe(false);
  });

  it('invert: null for a singular matrix and for one whose inverse overflows a double', () => {
    expect(invert(withEntry(0, 0))).toBeNull();
    // det = 1e−310 is not 0, but 1/det overflows: the inverse has infinite entries.
    expect(invert(withEntry(0, 1e-310))).toBeNull();
    expect(Array.from(invert(withEntry(0, 4))!)).toEqual(Array.from(withEntry(0, 0.25)));
  });

  it('product(a, b, c) is a · b · c (gl-matrix), and the product of none is the identity', () => {
    const a = mat4.fromTranslation(new Float64Array(16), [1, 2, 3]);
    const b = mat4.fromZRotation(new Float64Array(16), 0.5);
    const c = mat4.fromScaling(new Float64Array(16), [2, 3, 4]);
    const abc = mat4.multiply(new Float64Array(16), mat4.multiply(new Float64Array(16), a, b), c);
    expect(Array.from(product(a as never, b as never, c as never))).toEqual(
      Array.from(abc).map((v) => expect.closeTo(v, 12)),
    );
    expect(Array.from(product())).toEqual(Array.from(mat4.identity(new Float64Array(16))));
  });
});
