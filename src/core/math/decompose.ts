/**
 * From a matrix back to the parameters that make it, where it has their form:
 *   M_object→world = T · Rx · Ry · Rz · S   →  t, rotation (degrees, order XYZ), s
 *   M_world→view   = [Rᵀ −Rᵀt; 0ᵀ 1]       →  eye, target, up
 *   M_projection   (perspective, frustum, orthographic, any depth convention)
 *   M_viewport     →  s_x, s_y, w_s, h_s, n_s, f_s
 * Each decoder rebuilds the matrix from what it found and accepts only if
 * the rebuild matches every entry: that is the test of "has the form".
 * Also: the nearest matrix that has the form, for "return to parameters".
 */
import { cross, dot, length, multiply, normalize, toRows, type Mat4, type Vec3 } from './mat4';
import { worldFromObjectTRS, type TrsParams } from '../pipeline/modeling';
import {
  FLIP_Y,
  clipFromViewOf,
  reverseDepth,
  type DepthConvention,
  type ProjectionConvention,
  type ProjectionParams,
} from '../pipeline/projection';
import { viewFromWorldLookAt, type LookAtParams } from '../pipeline/viewing';
import { screenFromNdc, type ViewportParams } from '../pipeline/viewport';

/** Relative tolerance for "the same matrix" after a rebuild. */
export const FORM_TOLERANCE = 1e-6;

export function sameMatrix(a: Mat4, b: Mat4, tol = FORM_TOLERANCE): boolean {
  let scale = 1;
  for (let i = 0; i < 16; i++) scale = Math.max(scale, Math.abs(b[i]!));
  for (let i = 0; i < 16; i++) if (!(Math.abs(a[i]! - b[i]!) <= tol * scale)) return false;
  return true;
}

const RAD = 180 / Math.PI;
const col = (m: Mat4, j: number): [number, number, number] => [m[4 * j]!, m[4 * j + 1]!, m[4 * j + 2]!];

/**
 * Below this |cos θy| the x and z turns are about the same axis (gimbal lock): z is taken as 0 and x as the whole
 * turn, which moves no entry of R by more than it.
 */
const GIMBAL = 1e-9;

/**
 * Euler angles XYZ (degrees) of a rotation matrix R = Rx · Ry · Rz, with R₀₂ = sin θy and R₀₀, R₀₁ = cos θy · (cos θz,
 * −sin θz): θy = atan2(R₀₂, |(R₀₀, R₀₁)|), θx = atan2(−R₁₂, R₂₂), θz = atan2(−R₀₁, R₀₀). three.js's
 * `Euler.setFromRotationMatrix(m, 'XYZ')` finds the same angles, but takes gimbal lock from |sin θy| ≥ 0.9999999,
 * where cos θy is still 4.5 · 10⁻⁴: its x and z there rebuild R only to about 10⁻⁶.
 */
function eulerXYZ(r: (i: number, j: number) => number): [number, number, number] {
  const cosY = Math.hypot(r(0, 0), r(0, 1));
  const y = Math.atan2(r(0, 2), cosY);
  const [x, z] =
    cosY > GIMBAL ? [Math.atan2(-r(1, 2), r(2, 2)), Math.atan2(-r(0, 1), r(0, 0))] : [Math.atan2(r(2, 1), r(1, 1)), 0];
  return [x * RAD, y * RAD, z * RAD];
}

/**
 * Translation, rotation and scale of an affine M = T · R · S, or null when
 * M has a shear (or is not affine). A reflection is put in the scale's x
 * factor (as three.js `Matrix4.decompose` does); a zero scale cannot be
 * undone and gives null.
 */
export function decomposeTRS(m: Mat4): TrsParams | null {
  const trs = nearestTRS(m);
  return trs && sameMatrix(worldFromObjectTRS(trs), m) ? trs : null;
}

/**
 * The TRS parameters of the nearest matrix without shear: scale from the
 * lengths of the columns of A, rotation from A with its columns made
 * orthonormal (Gram–Schmidt, x first), translation kept. Null when a column
 * is zero (a flattened model keeps no direction to recover).
 */
export function nearestTRS(m: Mat4): TrsParams | null {
  if (m[3] !== 0 || m[7] !== 0 || m[11] !== 0 || m[15] !== 1) return null;
  const cx = col(m, 0),
    cy = col(m, 1),
    cz = col(m, 2);
  const sx0 = length(cx),
    sy = length(cy),
    sz = length(cz);
  if (sx0 < 1e-12 || sy < 1e-12 || sz < 1e-12) return null;
  const det = dot(cross(cx, cy), cz);
  const sx = det < 0 ? -sx0 : sx0;
  // Orthonormal axes: x, then y made perpendicular to x, then z = x × y (a proper rotation).
  const ux = normalize([cx[0] / sx, cx[1] / sx, cx[2] / sx]);
  const d = dot(cy, ux);
  const uy = normalize([cy[0] - d * ux[0], cy[1] - d * ux[1], cy[2] - d * ux[2]]);
  const uz = cross(ux, uy);
  const R = [ux, uy, uz];
  const rotationDeg = eulerXYZ((i, j) => R[j]![i]!);
  return { translation: [m[12]!, m[13]!, m[14]!], rotationDeg, scale: [sx, sy, sz] };
}

/**
 * eye, target, up of a rigid view matrix: eye = t = −R (last column of V's
 * rotation part, transposed back), target = eye − z·distance, up = y. The
 * distance to the target is not in the matrix: it is taken from `distance`.
 * Null when V is not rigid (R not orthonormal, or a reflection).
 */
export function decomposeLookAt(v: Mat4, distance: number): LookAtParams | null {
  const p = nearestLookAt(v, distance);
  return p && sameMatrix(viewFromWorldLookAt(p), v) ? p : null;
}

/**
 * The look-at of the nearest rigid view matrix: the rows of V's 3 × 3 part
 * are the camera axes x, y, z (world coordinates); z is kept, y made
 * perpendicular to it, x = y × z. Null when the rows are degenerate or V is not affine.
 */
export function nearestLookAt(v: Mat4, distance: number): LookAtParams | null {
  if (v[3] !== 0 || v[7] !== 0 || v[11] !== 0 || v[15] !== 1) return null;
  const rows = toRows(v);
  const rx: Vec3 = [rows[0][0], rows[0][1], rows[0][2]];
  const ry: Vec3 = [rows[1][0], rows[1][1], rows[1][2]];
  const rz: Vec3 = [rows[2][0], rows[2][1], rows[2][2]];
  if (length(rz) < 1e-12 || length(ry) < 1e-12 || length(rx) < 1e-12) return null;
  const z = normalize(rz);
  const d = dot(ry, z);
  const yRaw: Vec3 = [ry[0] - d * z[0], ry[1] - d * z[1], ry[2] - d * z[2]];
  if (length(yRaw) < 1e-12) return null;
  const y = normalize(yRaw);
  const x = cross(y, z);
  // V = [Rᵀ −Rᵀt]: the last column is (−x·t, −y·t, −z·t), so t = −(c0 x + c1 y + c2 z).
  const c: Vec3 = [rows[0][3], rows[1][3], rows[2][3]];
  const eye: Vec3 = [
    -(c[0] * x[0] + c[1] * y[0] + c[2] * z[0]),
    -(c[0] * x[1] + c[1] * y[1] + c[2] * z[1]),
    -(c[0] * x[2] + c[1] * y[2] + c[2] * z[2]),
  ];
  const dist = distance > 0 ? distance : 1;
  const target: Vec3 = [eye[0] - z[0] * dist, eye[1] - z[1] * dist, eye[2] - z[2] * dist];
  return { eye, target, up: y };
}

/**
 * The parameters of a projection matrix built for `depth`: a symmetric
 * perspective, a general frustum or an orthographic box. Null when it has
 * none of these forms (an oblique or otherwise general projective matrix),
 * or when the parameters it would need are not valid (n ≤ 0, n ≥ f …).
 */
export function decomposeProjection(p: Mat4, depth: ProjectionConvention, far = NaN): ProjectionParams | null {
  const found = nearestProjection(p, depth, far);
  return found && sameMatrix(clipFromViewOf(found, depth), p) ? found : null;
}

/**
 * Parameters read off the entries that carry them, ignoring the rest: the
 * nearest parametric projection. Bottom row (0 0 −1 0): perspective or
 * frustum; (0 0 0 1): orthographic. Null when neither, or the values are unusable.
 * With an infinite far plane the matrix has no f: `far` is kept (the document's f).
 */
export function nearestProjection(p: Mat4, depth: ProjectionConvention, far = NaN): ProjectionParams | null {
  // Undo the y flip and reversed Z first: each is its own inverse.
  const unflipped = depth.ndcYDown ? multiply(FLIP_Y, p) : p;
  const r = toRows(depth.reversed ? multiply(reverseDepth(depth.range), unflipped) : unflipped);
  const zo = depth.range === 'ZO';
  const [C, D] = [r[2][2], r[2][3]];
  const ok = (...xs: number[]) => xs.every(Number.isFinite);
  if (near(r[3], [0, 0, -1, 0])) {
    const X = r[0][0],
      Y = r[1][1],
      A = r[0][2],
      B = r[1][2];
    // NO: C = (n+f)/(n−f), D = 2nf/(n−f) → n = D/(C−1), f = D/(C+1).   ZO: C = f/(n−f), D = nf/(n−f) → n = D/C, f = D/(C+1).
    // Infinite far (C = −1): NO D = −2n, ZO D = −n.
    const inf = depth.infiniteFar === true;
    const n = inf ? (zo ? -D : -D / 2) : zo ? D / C : D / (C - 1);
    const f = inf ? (far > n ? far : 100 * n) : D / (C + 1);
    if (!ok(n, f, X, Y) || !(n > 0) || !(f > n) || X === 0 || Y === 0) return null;
    if (Math.abs(A) < 1e-12 && Math.abs(B) < 1e-12 && X > 0 && Y > 0) {
      return {
        kind: 'perspective',
        perspective: { fovyDeg: 2 * Math.atan(1 / Y) * RAD, aspect: Y / X, near: n, far: f },
      };
    }
    // X = 2n/(r−l), A = (r+l)/(r−l)  →  l = n(A−1)/X, r = n(A+1)/X; likewise b, t.
    return {
      kind: 'frustum',
      frustum: {
        left: (n * (A - 1)) / X,
        right: (n * (A + 1)) / X,
        bottom: (n * (B - 1)) / Y,
        top: (n * (B + 1)) / Y,
        near: n,
        far: f,
      },
    };
  }
  if (near(r[3], [0, 0, 0, 1])) {
    const X = r[0][0],
      Y = r[1][1],
      tx = r[0][3],
      ty = r[1][3];
    // X = 2/(r−l), tx = −(r+l)/(r−l)  →  l = (−tx−1)/X, r = (1−tx)/X.
    // NO: C = −2/(f−n), D = −(f+n)/(f−n) → n = (D+1)/C, f = (D−1)/C.   ZO: C = −1/(f−n), D = −n/(f−n) → n = D/C, f = (D−1)/C.
    const n = zo ? D / C : (D + 1) / C;
    const f = (D - 1) / C;
    if (!ok(n, f, X, Y) || !(f > n) || X === 0 || Y === 0 || C === 0) return null;
    return {
      kind: 'orthographic',
      orthographic: {
        left: (-tx - 1) / X,
        right: (1 - tx) / X,
        bottom: (-ty - 1) / Y,
        top: (1 - ty) / Y,
        near: n,
        far: f,
      },
    };
  }
  return null;
}

function near(row: readonly number[], want: readonly number[]): boolean {
  return row.every((v, i) => Math.abs(v - want[i]!) < 1e-12);
}

/**
 * s_x, s_y, w_s, h_s, n_s, f_s of a viewport matrix, or null when it does not
 * have the viewport's form: glViewport and glDepthRange only scale and offset.
 */
export function decomposeViewport(s: Mat4, range: DepthConvention['range'], flipY = false): ViewportParams | null {
  const r = toRows(s);
  const w = 2 * r[0][0],
    h = (flipY ? -2 : 2) * r[1][1];
  const x = r[0][3] - w / 2,
    y = r[1][3] - h / 2;
  const [zs, zo] = [r[2][2], r[2][3]];
  const [n, f] = range === 'NO' ? [zo - zs, zo + zs] : [zo, zo + zs];
  const v = { x, y, width: w, height: h, near: n, far: f };
  return [x, y, w, h, n, f].every(Number.isFinite) && sameMatrix(screenFromNdc(v, range, flipY), s) ? v : null;
}

/** A camera's look-at distance (|target − eye|), for decoding a view matrix. */
export function lookAtDistance(p: LookAtParams): number {
  return length([p.target[0] - p.eye[0], p.target[1] - p.eye[1], p.target[2] - p.eye[2]]);
}
