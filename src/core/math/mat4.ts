/**
 * 4×4 matrices and 3/4-vectors for the pipeline core.
 *
 * Storage: a `Mat4` is 16 numbers in **column-major** order, as gl-matrix,
 * three.js (`Matrix4.elements`) and GLSL store them: the element in row i,
 * column j (both 0-based) is at index `4·j + i`, so `m[12..14]` is the
 * translation. The UI and `Rows` show matrices row by row, acting on column
 * vectors (p' = M p). Float64 throughout, for exact readouts.
 *
 * Generic linear algebra (product, inverse, determinant) is gl-matrix's; the
 * stage matrices themselves are built from the handout's formulas in the
 * stage modules.
 */
import { mat4 } from 'gl-matrix';

export type Mat4 = Float64Array;
export type Vec3 = readonly [number, number, number];
export type Vec4 = readonly [number, number, number, number];
export type Row4 = [number, number, number, number];
/** A matrix written as 4 rows of 4 numbers (math order, not storage order). */
export type Rows = [Row4, Row4, Row4, Row4];

/** The 4×4 identity. */
export function identity(): Mat4 {
  const m = new Float64Array(16);
  m[0] = m[5] = m[10] = m[15] = 1;
  return m;
}

/** A matrix from its rows: fromRows([[a, b, c, d], …]) has a at (1,1), b at (1,2). */
export function fromRows(rows: readonly (readonly number[])[]): Mat4 {
  const m = new Float64Array(16);
  for (let i = 0; i < 4; i++) for (let j = 0; j < 4; j++) m[4 * j + i] = rows[i]?.[j] ?? 0;
  return m;
}

/** The rows of a matrix: rows[i][j] is the element in row i, column j. */
export function toRows(m: Mat4): Rows {
  const row = (i: number): Row4 => [at(m, i, 0), at(m, i, 1), at(m, i, 2), at(m, i, 3)];
  return [row(0), row(1), row(2), row(3)];
}

/** Element in row i, column j (0-based). */
export function at(m: Mat4, i: number, j: number): number {
  return m[4 * j + i] as number;
}

/** The product a · b (b acts first on a column vector). */
export function multiply(a: Mat4, b: Mat4): Mat4 {
  return mat4.multiply(new Float64Array(16), a, b) as Mat4;
}

/** The product of several matrices, left to right: product(a, b, c) = a · b · c. */
export function product(...ms: Mat4[]): Mat4 {
  return ms.reduce((acc, m) => multiply(acc, m), identity());
}

/** The determinant of m. */
export function determinant(m: Mat4): number {
  return mat4.determinant(m);
}

/** The inverse of m, or null when m is singular (or too close to it to invert in floating point). */
export function invert(m: Mat4): Mat4 | null {
  const out = mat4.invert(new Float64Array(16), m) as Mat4 | null;
  return out && isFiniteMatrix(out) ? out : null;
}

/** M · v for a 4-vector v (column vector). */
export function transform(m: Mat4, v: Vec4): [number, number, number, number] {
  const [x, y, z, w] = v;
  const r = (i: number) => at(m, i, 0) * x + at(m, i, 1) * y + at(m, i, 2) * z + at(m, i, 3) * w;
  return [r(0), r(1), r(2), r(3)];
}

/** Whether the bottom row is (0 0 0 1) within 1e-12: affine, w stays 1 (an orthographic projection, a modeling matrix). */
export function isAffine(m: Mat4): boolean {
  return Math.abs(m[3]!) < 1e-12 && Math.abs(m[7]!) < 1e-12 && Math.abs(m[11]!) < 1e-12 && Math.abs(m[15]! - 1) < 1e-12;
}

/** True when every element is a finite number (no NaN, no ±Infinity). */
export function isFiniteMatrix(m: ArrayLike<number>): boolean {
  for (let i = 0; i < m.length; i++) if (!Number.isFinite(m[i])) return false;
  return true;
}

/**
 * Largest entry a matrix sent to the GPU may have: its 32-bit floats end at
 * 3.4 · 10³⁸, and a coordinate of up to 10⁶ times the entry must stay below.
 */
export const GPU_MAX_ENTRY = 1e30;

/** Every entry finite and at most GPU_MAX_ENTRY in size: it survives the GPU's 32-bit floats. */
export function fitsGpu(m: ArrayLike<number>): boolean {
  for (let i = 0; i < m.length; i++) if (!(Math.abs(m[i]!) <= GPU_MAX_ENTRY)) return false;
  return true;
}

// ---- small vector helpers (3D) ----
export function sub(a: Vec3, b: Vec3): [number, number, number] {
  return [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
}
export function dot(a: Vec3, b: Vec3): number {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
export function cross(a: Vec3, b: Vec3): [number, number, number] {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}
export function length(a: Vec3): number {
  return Math.hypot(a[0], a[1], a[2]);
}
export function normalize(a: Vec3): [number, number, number] {
  const l = length(a);
  return [a[0] / l, a[1] / l, a[2] / l];
}
