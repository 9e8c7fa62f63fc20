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
  return worldFromObjectSteps(trsSteps(p));
}

/**
 * The modeling matrix typed as rows. It must be affine: the last row is
 * (0 0 0 1); `validateAffineRows` says so in words before this is called.
 */
export function worldFromObjectAffine(rows: Rows): Mat4 {
  return fromRows(rows);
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

const IDENTITY_ROWS: Rows = [
  [1, 0, 0, 0],
  [0, 1, 0, 0],
  [0, 0, 1, 0],
  [0, 0, 0, 1],
];

/**
 * The step a fraction f ∈ [0, 1] of the way from doing nothing: t → f t,
 * θ → f θ, s → 1 + f (s − 1), a typed matrix → (1 − f) I + f A. For
 * the animation through the steps; f = 1 is the step itself.
 */
export function stepPart(step: ModelingStep, f: number): Mat4 {
  if (f >= 1) return stepMatrix(step);
  switch (step.kind) {
    case 'translate':
      return translation([f * step.by[0], f * step.by[1], f * step.by[2]]);
    case 'rotate':
      return rotationAbout(step.axis, f * step.deg);
    case 'scale':
      return scaling([1 + f * (step.by[0] - 1), 1 + f * (step.by[1] - 1), 1 + f * (step.by[2] - 1)]);
    case 'matrix':
      return fromRows(step.rows.map((row, i) => row.map((a, j) => (1 - f) * (i === j ? 1 : 0) + f * a)));
  }
}

/**
 * The two readings of M = S₁ · … · Sₖ (the steps that are on).
 *   'world' (right to left): each step about the world's fixed axes; the
 *     point is moved by Sₖ first, then Sₖ₋₁, …
 *   'object' (left to right): each step moves the object's own frame, and
 *     the next step acts in the frame so moved.
 */
export type StepReading = 'world' | 'object';

/**
 * The model's matrix a time u ∈ [0, k] into the chosen reading's animation
 * (n = ⌊u⌋ steps done, the next a fraction u − n of the way):
 *   'world':  stepPart(S_{k−n}, u − n) · S_{k−n+1} · … · Sₖ
 *   'object': S₁ · … · S_n · stepPart(S_{n+1}, u − n)
 * At u = k both are M; at u = 0 both are I.
 */
export function stepsAt(steps: readonly ModelingStep[], reading: StepReading, u: number): Mat4 {
  const on = steps.filter(isOn);
  const k = on.length;
  const t = Math.max(0, Math.min(k, u));
  const n = Math.floor(t);
  const f = t - n;
  let m = fromRows(IDENTITY_ROWS);
  if (reading === 'world') {
    for (let i = k - n; i < k; i++) m = multiply(m, stepMatrix(on[i]!));
    return n < k && f > 0 ? multiply(stepPart(on[k - n - 1]!, f), m) : m;
  }
  for (let i = 0; i < n; i++) m = multiply(m, stepMatrix(on[i]!));
  return n < k && f > 0 ? multiply(m, stepPart(on[n]!, f)) : m;
}

/**
 * The partial products of the steps that are on.
 *   after[j] = S_{k−j} · … · Sₖ: the model after the last j + 1 steps (read right to left);
 *   frames[i] = S₁ · … · Sᵢ: the frame that step i + 1 acts in (read left to right), frames[0] = I.
 * after[k − 1] and frames[k] are M itself.
 */
export function partialProducts(steps: readonly ModelingStep[]): { after: Mat4[]; frames: Mat4[] } {
  const on = steps.filter(isOn);
  const after: Mat4[] = [];
  let m = fromRows(IDENTITY_ROWS);
  for (let i = on.length - 1; i >= 0; i--) {
    m = multiply(stepMatrix(on[i]!), m);
    after.push(m);
  }
  m = fromRows(IDENTITY_ROWS);
  const frames: Mat4[] = [m];
  for (const s of on) {
    m = multiply(m, stepMatrix(s));
    frames.push(m);
  }
  return { after, frames };
}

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

/** t, rotation and s when the steps are exactly the five of `trsSteps`, all on; null otherwise. */
export function trsOfSteps(steps: readonly ModelingStep[]): TrsParams | null {
  const [t, rx, ry, rz, s] = steps;
  if (steps.length !== 5 || !steps.every(isOn)) return null;
  if (t?.kind !== 'translate' || s?.kind !== 'scale') return null;
  if (rx?.kind !== 'rotate' || ry?.kind !== 'rotate' || rz?.kind !== 'rotate') return null;
  if (rx.axis !== 'x' || ry.axis !== 'y' || rz.axis !== 'z') return null;
  return { translation: t.by, rotationDeg: [rx.deg, ry.deg, rz.deg], scale: s.by };
}

/**
 * three.js's Euler order (`Euler.order`) that a run of three rotations about
 * different axes of the object's frame gives, read in written order:
 * Rx · Ry · Rz is 'XYZ' (three.js's `makeRotationFromEuler` multiplies them so).
 * Null unless the steps that are on hold exactly one such run of three.
 */
export function eulerOrderOfSteps(steps: readonly ModelingStep[]): { order: string; first: number } | null {
  const on = steps.map((s, i) => ({ s, i })).filter(({ s }) => isOn(s));
  let found: { order: string; first: number } | null = null;
  for (let j = 0; j + 2 < on.length; j++) {
    const run = on.slice(j, j + 3).map(({ s }) => (s.kind === 'rotate' && typeof s.axis === 'string' ? s.axis : null));
    if (run.some((a) => a === null) || new Set(run).size !== 3) continue;
    if (found) return null;
    found = { order: run.join('').toUpperCase(), first: on[j]!.i };
  }
  return found;
}

/** The index of the first translate step that is on (the one "the model's translation" means), or −1. */
export const translateStepIndex = (steps: readonly ModelingStep[]): number =>
  steps.findIndex((s) => s.kind === 'translate' && isOn(s));

/** The steps with step i replaced. */
export const withStep = (steps: readonly ModelingStep[], i: number, step: ModelingStep): ModelingStep[] =>
  steps.map((s, j) => (j === i ? step : s));

/** Step i's symbol (0-based i): S₁, S₂, …, S₁₆. */
export const stepSymbol = (i: number): string => `S${String(i + 1).replace(/\d/g, (d) => '₀₁₂₃₄₅₆₇₈₉'[Number(d)]!)}`;

/** A partial product's symbol from its steps' indices (0-based, in order): S₅, S₄·S₅, S₃⋯S₅. */
export function productSymbol(indices: readonly number[]): string {
  if (indices.length === 0) return 'I';
  if (indices.length <= 2) return indices.map(stepSymbol).join('·');
  return `${stepSymbol(indices[0]!)}⋯${stepSymbol(indices[indices.length - 1]!)}`;
}

/**
 * The partial products a reading shows, each with its symbol, identical
 * neighbours merged (a step that does nothing, rx0, adds no picture), and M
 * itself left out (it is the model):
 *   'world':  S_k p, S_{k−1}·S_k p, … (the model after each step, about fixed axes);
 *   'object': S₁, S₁·S₂, … (the frame each next step acts in; the model rides it).
 */
export function shownPartials(
  steps: readonly ModelingStep[],
  reading: StepReading,
): { matrix: Mat4; symbol: string }[] {
  const onIndex = steps.map((s, i) => (isOn(s) ? i : -1)).filter((i) => i >= 0);
  const { after, frames } = partialProducts(steps);
  const k = onIndex.length;
  const list =
    reading === 'world'
      ? after.slice(0, k - 1).map((matrix, j) => ({ matrix, symbol: productSymbol(onIndex.slice(k - 1 - j)) }))
      : frames.slice(1, k).map((matrix, i) => ({ matrix, symbol: productSymbol(onIndex.slice(0, i + 1)) }));
  const m = worldFromObjectSteps(steps);
  const same = (a: Mat4, b: Mat4) => a.every((x, i) => Math.abs(x - b[i]!) < 1e-12);
  const out: { matrix: Mat4; symbol: string }[] = [];
  for (const g of list) {
    if (same(g.matrix, m)) continue;
    const last = out[out.length - 1];
    // Identical neighbours: the later symbol (more steps done) names the picture.
    if (last && same(last.matrix, g.matrix)) out[out.length - 1] = g;
    else out.push(g);
  }
  return out;
}

/** The steps with step `from` moved to place `to` (the others keep their order). */
export function moveStep(steps: readonly ModelingStep[], from: number, to: number): ModelingStep[] {
  const out = [...steps];
  const [s] = out.splice(from, 1);
  if (s) out.splice(Math.max(0, Math.min(out.length, to)), 0, s);
  return out;
}

/** A step that does nothing yet, of each kind (the identity): the new step of "Add". */
export function identityStep(kind: StepKind): ModelingStep {
  switch (kind) {
    case 'translate':
      return { kind, by: [0, 0, 0] };
    case 'rotate':
      return { kind, axis: 'z', deg: 0 };
    case 'scale':
      return { kind, by: [1, 1, 1] };
    case 'matrix':
      return { kind, rows: IDENTITY_ROWS.map((r) => [...r]) as Rows };
  }
}
