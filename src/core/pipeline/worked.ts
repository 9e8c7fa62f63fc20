/**
 * The worked arithmetic of one point through the pipeline: every matrix
 * product written out row by row as the sum it is (M p is a 4-vector whose
 * entries are sums, errata 3), the division by w, and the viewport mapping.
 * Plain data; the UI typesets it. Its results are the trace's.
 */
import { toRows, type Mat4 } from '../math/mat4';
import type { Pipeline } from './pipeline';
import { stepMatrix, type ModelingStep } from './modeling';
import { stepSymbol, throughSteps } from './stepReadings';
import { throughStack } from '../parts/tree';
import type { Part } from '../parts/parts';

export interface ProductRow {
  /** The output coordinate's name, e.g. 'x_world'. */
  name: string;
  /** The row's entries and the input's coordinates, term by term: Σ coefficient · value. */
  terms: { coefficient: number; value: number }[];
  result: number;
}

export type WorkedStep =
  | {
      kind: 'product';
      stage: 'modeling' | 'viewing' | 'projection' | 'viewport';
      symbol: string;
      input: number[];
      rows: ProductRow[];
      /** Modeling only: the point through the steps of M one by one (p, S_k p, …), when M has more than one step. */
      through?: ReturnType<typeof throughSteps>;
      /** Modeling only, in a scene of parts: the point in its part's frame, its parent's, …, the world's. */
      stack?: ReturnType<typeof throughStack>;
    }
  | { kind: 'division'; w: number; rows: { name: string; numerator: number; result: number }[] }
  /** The student's vertex shader in place of the three products: its gl_Position for the point. */
  | { kind: 'shader'; input: number[]; clip: number[] }
  | { kind: 'behind-eye'; w: number };

function product(m: Mat4, input: number[], names: string[]): ProductRow[] {
  return toRows(m).map((row, i) => {
    const terms = row.map((coefficient, j) => ({ coefficient, value: input[j]! }));
    return { name: names[i]!, terms, result: terms.reduce((s, t) => s + t.coefficient * t.value, 0) };
  });
}

/**
 * The five stages for an object-space point p (with M's steps, the point
 * through them one by one too; in a scene of parts, through its parents'
 * frames up to the world's). Where the student's vertex
 * shader gave the point's clip coordinates (`shaderClip`, its gl_Position),
 * that one step stands for the three products, and the division and the
 * viewport act on what it gave.
 */
export function workedSteps(
  pl: Pipeline,
  p: readonly [number, number, number],
  shaderClip: ArrayLike<number> | null = null,
  modelingSteps: readonly ModelingStep[] = [],
  scene: { parts: readonly Part[]; part: number } | null = null,
): WorkedStep[] {
  const object = [p[0], p[1], p[2], 1];
  const steps: WorkedStep[] = [];
  let clip: number[];
  if (shaderClip) {
    clip = [shaderClip[0]!, shaderClip[1]!, shaderClip[2]!, shaderClip[3]!];
    steps.push({ kind: 'shader', input: object, clip });
  } else {
    const modeling = product(pl.worldFromObject, object, ['x_world', 'y_world', 'z_world', 'w_world']);
    const world = modeling.map((r) => r.result);
    const viewing = product(pl.viewFromWorld, world, ['x_view', 'y_view', 'z_view', 'w_view']);
    const view = viewing.map((r) => r.result);
    const projection = product(pl.clipFromView, view, ['x_clip', 'y_clip', 'z_clip', 'w_clip']);
    clip = projection.map((r) => r.result);
    steps.push(
      {
        kind: 'product',
        stage: 'modeling',
        symbol: 'M_object→world',
        input: object,
        rows: modeling,
        ...(modelingSteps.filter((s) => s.on !== false).length > 1 ? { through: throughSteps(modelingSteps, p) } : {}),
        ...(scene && scene.parts[scene.part]!.parent !== null
          ? { stack: throughStack(scene.parts, scene.part, p) }
          : {}),
      },
      { kind: 'product', stage: 'viewing', symbol: 'M_world→view', input: world, rows: viewing },
      { kind: 'product', stage: 'projection', symbol: 'M_projection', input: view, rows: projection },
    );
  }
  const w = clip[3]!;
  if (!(w > 0)) return [...steps, { kind: 'behind-eye', w }];
  const ndc = [clip[0]! / w, clip[1]! / w, clip[2]! / w];
  steps.push({
    kind: 'division',
    w,
    rows: ['x_ndc', 'y_ndc', 'z_ndc'].map((name, i) => ({ name, numerator: clip[i]!, result: ndc[i]! })),
  });
  steps.push({
    kind: 'product',
    stage: 'viewport',
    symbol: 'M_viewport',
    input: [...ndc, 1],
    rows: product(pl.screenFromNdc, [...ndc, 1], ['x_screen', 'y_screen', 'depth', 'w']),
  });
  return steps;
}

/**
 * The steps S_from · … · Sₖ one by one as they act on p, the last first, as
 * products written out (practice's hints for where a vertex is after a step).
 */
export function stepProducts(
  steps: readonly ModelingStep[],
  from: number,
  p: readonly [number, number, number],
): WorkedStep[] {
  let input = [p[0], p[1], p[2], 1];
  const out: WorkedStep[] = [];
  for (let i = steps.length - 1; i >= from; i--) {
    const rows = product(stepMatrix(steps[i]!), input, ['x', 'y', 'z', 'w']);
    out.push({ kind: 'product', stage: 'modeling', symbol: stepSymbol(i), input, rows });
    input = rows.map((r) => r.result);
  }
  return out;
}
