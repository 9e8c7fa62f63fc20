/**
 * Reading the modeling steps M = S₁ · … · Sₖ (modeling.ts): their partial
 * products, the two readings and the animation through them, their symbols,
 * a point through them one by one, and editing the list. Apart from
 * modeling.ts so that the first frame, which needs only the product, loads none of it.
 */
import { fromRows, multiply, type Mat4, type Rows } from '../math/mat4';
import {
  IDENTITY_ROWS,
  isOn,
  rotationAbout,
  scaling,
  stepMatrix,
  translation,
  worldFromObjectSteps,
  type ModelingStep,
  type StepKind,
} from './modeling';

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

/**
 * A point through the steps as they act on it, right to left:
 * p, S_k p, S_{k−1} S_k p, …, S₁ ⋯ S_k p = M p. Each entry names its product
 * and the step just done (its index); steps that are off are passed over.
 */
export function throughSteps(
  steps: readonly ModelingStep[],
  p: readonly [number, number, number],
): { symbol: string; step: number | null; point: [number, number, number] }[] {
  const on = steps.map((s, i) => (isOn(s) ? i : -1)).filter((i) => i >= 0);
  let q: [number, number, number] = [p[0], p[1], p[2]];
  const out: { symbol: string; step: number | null; point: [number, number, number] }[] = [
    { symbol: 'p', step: null, point: q },
  ];
  for (let j = on.length - 1; j >= 0; j--) {
    const m = stepMatrix(steps[on[j]!]!);
    q = [
      m[0]! * q[0] + m[4]! * q[1] + m[8]! * q[2] + m[12]!,
      m[1]! * q[0] + m[5]! * q[1] + m[9]! * q[2] + m[13]!,
      m[2]! * q[0] + m[6]! * q[1] + m[10]! * q[2] + m[14]!,
    ];
    out.push({ symbol: `${productSymbol(on.slice(j))} p`, step: on[j]!, point: q });
  }
  return out;
}

/**
 * The axis and angle of a rotation matrix R (the 3 × 3 part of m, which must
 * be a rotation): cos θ = (tr R − 1) / 2, and the axis from R − Rᵀ, or near
 * θ = 180° from the largest diagonal of R + I. θ in degrees, in [0, 180].
 */
export function axisAngleOf(m: Mat4): { axis: [number, number, number]; deg: number } {
  const r = (i: number, j: number) => m[4 * j + i]!;
  const c = Math.max(-1, Math.min(1, (r(0, 0) + r(1, 1) + r(2, 2) - 1) / 2));
  const theta = Math.acos(c);
  if (theta < 1e-9) return { axis: [0, 0, 1], deg: 0 };
  let axis: [number, number, number];
  if (Math.PI - theta > 1e-6) {
    axis = [r(2, 1) - r(1, 2), r(0, 2) - r(2, 0), r(1, 0) - r(0, 1)];
  } else {
    // θ = 180°: R = 2 a aᵀ − I, so a aᵀ = (R + I) / 2; its largest diagonal entry gives a column of a aᵀ.
    const d = [r(0, 0), r(1, 1), r(2, 2)];
    const k = d.indexOf(Math.max(...d));
    axis = [0, 1, 2].map((i) => (r(i, k) + (i === k ? 1 : 0)) / 2) as [number, number, number];
  }
  const l = Math.hypot(...axis);
  return { axis: [axis[0] / l, axis[1] / l, axis[2] / l], deg: (theta * 180) / Math.PI };
}

/**
 * The steps with the run of three rotations at `first` (eulerOrderOfSteps)
 * made one turn about an axis, the same matrix: the way out of gimbal lock.
 */
export function mergeRotations(steps: readonly ModelingStep[], first: number): ModelingStep[] {
  const run = steps.slice(first, first + 3);
  const { axis, deg } = axisAngleOf(worldFromObjectSteps(run));
  const round = (v: number) => Math.round(v * 1e6) / 1e6 + 0;
  return [
    ...steps.slice(0, first),
    { kind: 'rotate', axis: axis.map(round) as [number, number, number], deg: round(deg) },
    ...steps.slice(first + 3),
  ];
}

/** Lessons in one choice: the steps, and what to look at. */
export const STEP_PRESETS: readonly { id: string; title: string; steps: readonly ModelingStep[]; explain: string }[] = [
  {
    id: 'trs',
    title: 'T · Rx · Ry · Rz · S (three.js’s order)',
    steps: [
      { kind: 'translate', by: [1.9, 0.7, 0.6] },
      { kind: 'rotate', axis: 'x', deg: 0 },
      { kind: 'rotate', axis: 'y', deg: -30 },
      { kind: 'rotate', axis: 'z', deg: 0 },
      { kind: 'scale', by: [1, 1, 1] },
    ],
    explain:
      'Scale first, then rotate about z, y and x, then move: the order three.js’s Object3D composes position, rotation and scale in.',
  },
  {
    id: 'rotate-then-move',
    title: 'T · R: turn the model, then move it',
    steps: [
      { kind: 'translate', by: [2, 0, 0] },
      { kind: 'rotate', axis: 'z', deg: 90 },
    ],
    explain:
      'Read right to left: the model turns about its own origin, then moves 2 along x. Swap the two steps to see it ' +
      'move first and then swing about the world’s origin.',
  },
  {
    id: 'move-then-rotate',
    title: 'R · T: move the model, then turn it',
    steps: [
      { kind: 'rotate', axis: 'z', deg: 90 },
      { kind: 'translate', by: [2, 0, 0] },
    ],
    explain:
      'Read right to left: the model moves 2 along x, then the whole moved model swings 90° about the world’s z axis, ' +
      'so it ends up on the y axis.',
  },
  {
    id: 'gimbal-lock',
    title: 'Gimbal lock: Rx · Ry(90°) · Rz',
    steps: [
      { kind: 'translate', by: [0, 1, 0] },
      { kind: 'rotate', axis: 'x', deg: 20 },
      { kind: 'rotate', axis: 'y', deg: 90 },
      { kind: 'rotate', axis: 'z', deg: 0 },
    ],
    explain:
      'With the middle rotation at 90°, Ry turns z onto x: Rz now turns the model about the same axis as Rx. Change θ ' +
      'of S₂ or of S₄ and the model turns the same way; no angle of the three tilts it about the third axis from ' +
      'here. One turn about an axis has no lock: “Make the three rotations one” does it.',
  },
];
