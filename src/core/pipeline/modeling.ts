/**
 * Modeling: object → world.  M_object→world = [A t; 0ᵀ 1], M p = A p + t.
 */
import { fromRows, multiply, type Mat4, type Rows, type Vec3 } from '../math/mat4';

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
  return worldFromObjectSteps(trsSteps(p));
}

/** An axis of the object's frame, or any direction through the origin. */
export type StepAxis = 'x' | 'y' | 'z' | Vec3;

/**
 * One factor of M_object→world = S₁ · S₂ · … · Sₖ (written in the product's
 * order, the order code calls them in; the last acts on the point first).
 * `on: false` leaves the step in the list but out of the product.
 */
export type ModelingStep =
  | { kind: 'translate'; by: Vec3; on?: boolean }
  | { kind: 'rotate'; axis: StepAxis; deg: number; on?: boolean }
  | { kind: 'scale'; by: Vec3; on?: boolean }
  | { kind: 'matrix'; rows: Rows; on?: boolean };

export type StepKind = ModelingStep['kind'];

/** At most this many steps in a product: enough for any lesson, few enough to read. */
export const MAX_STEPS = 16;

export const isOn = (s: ModelingStep): boolean => s.on !== false;

/** The unit direction of an axis (a typed axis normalised; its length must not be 0). */
export function axisVector(axis: StepAxis): Vec3 {
  if (axis === 'x') return [1, 0, 0];
  if (axis === 'y') return [0, 1, 0];
  if (axis === 'z') return [0, 0, 1];
  const l = Math.hypot(axis[0], axis[1], axis[2]);
  return [axis[0] / l, axis[1] / l, axis[2] / l];
}

/** T(t) = [I t; 0ᵀ 1] */
export function translation(t: Vec3): Mat4 {
  return fromRows([
    [1, 0, 0, t[0]],
    [0, 1, 0, t[1]],
    [0, 0, 1, t[2]],
    [0, 0, 0, 1],
  ]);
}

/** S(s) = diag(s_x, s_y, s_z, 1) */
export function scaling(s: Vec3): Mat4 {
  return fromRows([
    [s[0], 0, 0, 0],
    [0, s[1], 0, 0],
    [0, 0, s[2], 0],
    [0, 0, 0, 1],
  ]);
}

/**
 * Rotation by θ about the unit axis a through the origin (Rodrigues, right-handed):
 *   R = cos θ · I + sin θ · [a]× + (1 − cos θ) · a aᵀ
 */
export function rotationAbout(axis: StepAxis, deg: number): Mat4 {
  if (axis === 'x') return rotationX(deg);
  if (axis === 'y') return rotationY(deg);
  if (axis === 'z') return rotationZ(deg);
  const [x, y, z] = axisVector(axis);
  const c = Math.cos(deg * RAD),
    s = Math.sin(deg * RAD),
    k = 1 - c;
  return fromRows([
    [c + k * x * x, k * x * y - s * z, k * x * z + s * y, 0],
    [k * y * x + s * z, c + k * y * y, k * y * z - s * x, 0],
    [k * z * x - s * y, k * z * y + s * x, c + k * z * z, 0],
    [0, 0, 0, 1],
  ]);
}

/** The matrix of one step (whether it is on or not). */
export function stepMatrix(step: ModelingStep): Mat4 {
  switch (step.kind) {
    case 'translate':
      return translation(step.by);
    case 'rotate':
      return rotationAbout(step.axis, step.deg);
    case 'scale':
      return scaling(step.by);
    case 'matrix':
      return fromRows(step.rows);
  }
}

/** The product of the steps that are on, in written order: S₁ · S₂ · … · Sₖ (the identity for none). */
export function worldFromObjectSteps(steps: readonly ModelingStep[]): Mat4 {
  let m = fromRows(IDENTITY_ROWS);
  for (const s of steps) if (isOn(s)) m = multiply(m, stepMatrix(s));
  return m;
}

export const IDENTITY_ROWS: Rows = [
  [1, 0, 0, 0],
  [0, 1, 0, 0],
  [0, 0, 1, 0],
  [0, 0, 0, 1],
];

/** Today's five steps for t, rotation and s: T(t) · Rx(θx) · Ry(θy) · Rz(θz) · S(s). */
export function trsSteps(p: TrsParams): ModelingStep[] {
  return [
    { kind: 'translate', by: [...p.translation] },
    { kind: 'rotate', axis: 'x', deg: p.rotationDeg[0] },
    { kind: 'rotate', axis: 'y', deg: p.rotationDeg[1] },
    { kind: 'rotate', axis: 'z', deg: p.rotationDeg[2] },
    { kind: 'scale', by: [...p.scale] },
  ];
}

/** Whether a step is a rotation about the named axis (only rotations have an axis). */
const turnsAbout = (step: ModelingStep, axis: 'x' | 'y' | 'z'): step is Extract<ModelingStep, { kind: 'rotate' }> =>
  (step as { axis?: StepAxis }).axis === axis;

/** t, rotation and s when the steps are exactly the five of `trsSteps`, all on; null otherwise. */
export function trsOfSteps(steps: readonly ModelingStep[]): TrsParams | null {
  if (steps.length !== 5 || !steps.every(isOn)) return null;
  const [t, rx, ry, rz, s] = steps as readonly [ModelingStep, ModelingStep, ModelingStep, ModelingStep, ModelingStep];
  if (t.kind !== 'translate' || s.kind !== 'scale') return null;
  if (!turnsAbout(rx, 'x') || !turnsAbout(ry, 'y') || !turnsAbout(rz, 'z')) return null;
  return { translation: t.by, rotationDeg: [rx.deg, ry.deg, rz.deg], scale: s.by };
}
