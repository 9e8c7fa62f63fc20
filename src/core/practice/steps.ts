/**
 * Practice, where after a step: M_object→world is a few steps, S₁ · … · Sₖ,
 * and the question is where a vertex is after the last of them, the partial
 * product S_j · … · Sₖ p (they act first). Posed from a seed; judged against
 * the product; a wrong answer that is a known way of getting it wrong is
 * named (the steps applied in written order, or all of them), never with a
 * number from which the answer follows.
 *
 * Levels: 1, two steps with whole numbers (a move and a quarter turn about z),
 * after the last; 2, three steps with whole numbers, after the last two;
 * 3 and 4, three or four steps (turns of 30° and 45°, halves), after any of them.
 */
import { isOn, stepMatrix, worldFromObjectSteps, type ModelingStep } from '../pipeline/modeling';
import { transform } from '../math/mat4';
import type { Level, Rng } from './scene';
import { pick } from './scene';
import { productSymbol, stepSymbol } from '../pipeline/stepReadings';

export interface AfterStep {
  /** The steps of M, all on. */
  steps: ModelingStep[];
  /** The first step of the partial product asked for (0-based): S_from · … · Sₖ p. */
  from: number;
}

const ints = (r: Rng, lo: number, hi: number) => lo + Math.floor(r() * (hi - lo + 1));

/** One seeded step of a kind, in the level's numbers. */
function stepOf(r: Rng, kind: 'translate' | 'rotate' | 'scale', level: Level): ModelingStep {
  const half = level >= 3;
  const num = () => {
    const v = ints(r, half ? -4 : -2, half ? 4 : 2);
    return half ? v / 2 : v;
  };
  if (kind === 'translate') {
    const by: [number, number, number] = [num(), num(), level === 1 ? 0 : num()];
    if (by.every((v) => v === 0)) by[0] = 1;
    return { kind, by };
  }
  if (kind === 'scale') {
    const f = () => pick(r, half ? [-1, 0.5, 2, 3] : [-1, 2, 3]);
    return { kind, by: pick(r, [true, false]) ? [f(), 1, 1] : [2, 2, 2] };
  }
  const axis = level === 1 ? 'z' : pick(r, ['x', 'y', 'z'] as const);
  const deg = level <= 2 ? pick(r, [90, -90, 180]) : pick(r, [30, 45, 60, 90, -90, 135]);
  return { kind, axis, deg };
}

/** A few seeded steps, in a seeded order, in the level's numbers (the two step questions' M). */
export function makeSteps(r: Rng, level: Level): ModelingStep[] {
  const count = level === 1 ? 2 : level === 2 ? 3 : pick(r, [3, 4]);
  const kinds: ('translate' | 'rotate' | 'scale')[] =
    level === 1 ? ['translate', 'rotate'] : ['translate', 'rotate', 'scale', pick(r, ['rotate', 'translate'] as const)];
  const chosen = kinds.slice(0, count);
  // A seeded order: the point of the exercise is that it matters.
  for (let k = chosen.length - 1; k > 0; k--) {
    const m = Math.floor(r() * (k + 1));
    [chosen[k], chosen[m]] = [chosen[m]!, chosen[k]!];
  }
  return chosen.map((k) => stepOf(r, k, level));
}

/** The steps and the partial product a seed asks about. */
export function makeAfterStep(r: Rng, level: Level): AfterStep {
  const steps = makeSteps(r, level);
  const from = level <= 2 ? 1 : 1 + Math.floor(r() * (steps.length - 1));
  return { steps, from };
}

/**
 * The orders an order question offers: the right one, the same steps
 * reversed (read in the wrong direction) and, from level 2, one more
 * permutation; each placing the model's box somewhere else than the right
 * order does by `apart` at least (a corner moved that far), in a seeded order.
 */
export function orderOptions(
  r: Rng,
  steps: readonly ModelingStep[],
  level: Level,
  corners: readonly (readonly [number, number, number])[],
  apart = 0.5,
): { orders: ModelingStep[][]; answerIndex: number } | null {
  const place = (o: readonly ModelingStep[]) => {
    const m = worldFromObjectSteps(o);
    return corners.map((c) => transform(m, [c[0], c[1], c[2], 1]));
  };
  const right = place(steps);
  const far = (o: readonly ModelingStep[]) =>
    place(o).some((q, i) => Math.hypot(q[0] - right[i]![0], q[1] - right[i]![1], q[2] - right[i]![2]) >= apart);
  const reversed = [...steps].reverse();
  const others = [reversed];
  if (level >= 2 && steps.length >= 3) {
    // One more: the first step moved to the end (a rotation of the order).
    others.push([...steps.slice(1), steps[0]!]);
  }
  const wrong = others.filter(
    (o, k) => far(o) && others.slice(0, k).every((q) => JSON.stringify(q) !== JSON.stringify(o)),
  );
  if (wrong.length === 0) return null;
  const answerIndex = Math.floor(r() * (wrong.length + 1));
  const orders = [...wrong];
  orders.splice(answerIndex, 0, [...steps]);
  return { orders, answerIndex };
}

/** The point p after S_from · … · Sₖ: the steps from `from` on, the last first. */
export function afterSteps(a: AfterStep, p: readonly [number, number, number]): [number, number, number] {
  const q = transform(worldFromObjectSteps(a.steps.slice(a.from)), [p[0], p[1], p[2], 1]);
  return [q[0], q[1], q[2]];
}

/** What the question calls the partial product: "S₂·S₃, the last two steps". */
export function afterText(a: AfterStep): string {
  const n = a.steps.length - a.from;
  const symbol = productSymbol(a.steps.map((_, i) => i).slice(a.from));
  return `${symbol}, the last ${['step', 'two steps', 'three steps', 'four steps'][n - 1] ?? `${n} steps`}`;
}

/**
 * The wrong answers a student is likely to give, each named: the same steps
 * applied in written order (S_from first: S_k · … · S_from p), and every step
 * of M (M p). Only those that differ from the right answer.
 */
export function afterStepMistakes(
  a: AfterStep,
  p: readonly [number, number, number],
): { id: 'steps-left-to-right' | 'all-steps'; answer: [number, number, number] }[] {
  const right = afterSteps(a, p);
  const part = a.steps.slice(a.from).filter(isOn);
  const reversed = transform(worldFromObjectSteps([...part].reverse()), [p[0], p[1], p[2], 1]);
  const all = transform(worldFromObjectSteps(a.steps), [p[0], p[1], p[2], 1]);
  const out: { id: 'steps-left-to-right' | 'all-steps'; answer: [number, number, number] }[] = [];
  const differs = (q: readonly number[]) => q.slice(0, 3).some((v, i) => Math.abs(v - right[i]!) > 1e-6);
  if (differs(reversed)) out.push({ id: 'steps-left-to-right', answer: [reversed[0], reversed[1], reversed[2]] });
  if (differs(all)) out.push({ id: 'all-steps', answer: [all[0], all[1], all[2]] });
  return out;
}

/** The message for a named wrong answer: what was done, in words, and which steps the question is about. */
export function afterStepMessage(id: 'steps-left-to-right' | 'all-steps', a: AfterStep): string {
  const asked = afterText(a);
  if (id === 'all-steps')
    return `That is where every step of M takes it, M p. The question is about ${asked}: stop before the steps written to their left.`;
  return (
    `It looks as if the steps were applied in the order they are written, ${stepSymbol(a.from)} first. In ` +
    `${asked}, the rightmost step acts on the point first.`
  );
}

/** The steps one by one as they act on the point, for the hints: each step's matrix and the point it takes. */
export function afterStepChain(
  a: AfterStep,
  p: readonly [number, number, number],
): { step: number; matrix: Float64Array; input: [number, number, number, number] }[] {
  let q: [number, number, number, number] = [p[0], p[1], p[2], 1];
  const out: { step: number; matrix: Float64Array; input: [number, number, number, number] }[] = [];
  for (let i = a.steps.length - 1; i >= a.from; i--) {
    const m = stepMatrix(a.steps[i]!);
    out.push({ step: i, matrix: m, input: q });
    q = transform(m, q);
  }
  return out;
}
