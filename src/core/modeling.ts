/**
 * Modeling: object → world.  M_object→world = [A t; 0ᵀ 1], M p = A p + t.
 */
import { fromRows, multiply, type Mat4, type Rows, type Vec3 } from './mat4';

/** Translate / rotate / scale parameters of the modeling matrix. Angles in degrees. */
export interface TrsParams {
  translation: Vec3;
  /** Rotation about the object's x, y and z axes, in degrees (Euler order XYZ, see below). */
  rotationDeg: Vec3;
  /** Scale along x, y, z; a negative factor is a reflection. */
  scale: Vec3;
}

const RAD = Math.PI / 180;

/** Rotation by `deg` degrees about the x axis (right-handed: y turns towards z). */
export function rotationX(deg: number): Mat4 {
  const c = Math.cos(deg * RAD),
    s = Math.sin(deg * RAD);
  return fromRows([
    [1, 0, 0, 0],
    [0, c, -s, 0],
    [0, s, c, 0],
    [0, 0, 0, 1],
  ]);
}

/** Rotation by `deg` degrees about the y axis (z turns towards x). */
export function rotationY(deg: number): Mat4 {
  const c = Math.cos(deg * RAD),
    s = Math.sin(deg * RAD);
  return fromRows([
    [c, 0, s, 0],
    [0, 1, 0, 0],
    [-s, 0, c, 0],
    [0, 0, 0, 1],
  ]);
}

/** Rotation by `deg` degrees about the z axis (x turns towards y). */
export function rotationZ(deg: number): Mat4 {
  const c = Math.cos(deg * RAD),
    s = Math.sin(deg * RAD);
  return fromRows([
    [c, -s, 0, 0],
    [s, c, 0, 0],
    [0, 0, 1, 0],
    [0, 0, 0, 1],
  ]);
}

/**
 * The modeling matrix from translate / rotate / scale:
 *
 *   M_object→world = T(t) · Rx(θx) · Ry(θy) · Rz(θz) · S(s)
 *
 * Read right to left as it acts on a point: first scale, then rotate about z,
 * then about y, then about x (all about the object's origin), then translate.
 * This is three.js's default Euler order 'XYZ' (`Object3D.rotation`), so
 * `Matrix4.compose(t, quaternion(Euler(x, y, z, 'XYZ')), s)` gives the same matrix.
 */
export function worldFromObjectTRS(p: TrsParams): Mat4 {
  const [tx, ty, tz] = p.translation;
  const [sx, sy, sz] = p.scale;
  const T = fromRows([
    [1, 0, 0, tx],
    [0, 1, 0, ty],
    [0, 0, 1, tz],
    [0, 0, 0, 1],
  ]);
  const S = fromRows([
    [sx, 0, 0, 0],
    [0, sy, 0, 0],
    [0, 0, sz, 0],
    [0, 0, 0, 1],
  ]);
  const R = multiply(multiply(rotationX(p.rotationDeg[0]), rotationY(p.rotationDeg[1])), rotationZ(p.rotationDeg[2]));
  return multiply(multiply(T, R), S);
}

/**
 * The modeling matrix typed as rows. It must be affine: the last row is
 * (0 0 0 1); `validateAffineRows` says so in words before this is called.
 */
export function worldFromObjectAffine(rows: Rows): Mat4 {
  return fromRows(rows);
}
