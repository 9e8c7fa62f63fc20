import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { LEVELS } from '../../src/core/practice/scene';
import { makeExercise } from '../../src/core/practice/exercise';
import { checkAnswer } from '../../src/core/practice/check';
import { vertexOf, modelById } from '../../src/core/models/models';
import { glMatrixProduct, pointThroughSteps } from '../browser/reference';

const seeds = fc.integer({ min: 0, max: 4294967295 });
const levels = fc.constantFrom(...LEVELS);
const through = pointThroughSteps;

describe('practice: where a vertex is after the last steps of M', () => {
  it('the expected answer is the partial product of the steps asked about, by gl-matrix; right within the tolerance', () => {
    fc.assert(
      fc.property(seeds, levels, (seed, level) => {
        const ex = makeExercise('after-step', seed, level);
        const a = ex.afterStep!;
        expect(a.steps.length).toBe(level === 1 ? 2 : level === 2 ? 3 : a.steps.length);
        expect(a.from).toBeGreaterThanOrEqual(1);
        expect(a.from).toBeLessThan(a.steps.length);
        const p = vertexOf(modelById(ex.scene.model), ex.vertex);
        const want = through(a.steps.slice(a.from), p);
        for (let i = 0; i < 3; i++) expect(Math.abs(ex.expected![i]! - want[i]!)).toBeLessThan(1e-9);
        expect(checkAnswer(ex, { numbers: want.map((v) => v + 0.004) }).correct).toBe(true);
        expect(checkAnswer(ex, { numbers: want.map((v) => v + 0.02) }).correct).toBe(false);
        // The posed scene is M of those steps.
        expect(ex.scene.params.modeling.steps).toEqual(a.steps);
      }),
      { numRuns: 200 },
    );
  });

  it('the steps applied in written order are named, and so is all of M; the message holds no number of the answer', () => {
    let named = 0,
      all = 0;
    fc.assert(
      fc.property(seeds, levels, (seed, level) => {
        const ex = makeExercise('after-step', seed, level);
        const a = ex.afterStep!;
        const p = vertexOf(modelById(ex.scene.model), ex.vertex);
        const right = through(a.steps.slice(a.from), p);
        const reversed = through([...a.steps.slice(a.from)].reverse(), p);
        const whole = through(a.steps, p);
        const differs = (q: number[]) => q.some((v, i) => Math.abs(v - right[i]!) > 0.05);
        const shown = (v: number) => String(Number(v.toFixed(2)) + 0).replace('-', '−');
        if (differs(reversed)) {
          const v = checkAnswer(ex, { numbers: reversed });
          expect(v.correct).toBe(false);
          expect(v.mistake?.id).toBe('steps-left-to-right');
          expect(v.message).toMatch(/applied in the order they are written/);
          for (const x of right) if (Math.abs(x) > 1.5) expect(v.message).not.toContain(shown(x));
          named++;
        }
        if (differs(whole) && (!differs(reversed) || reversed.some((v, i) => Math.abs(v - whole[i]!) > 0.05))) {
          const v = checkAnswer(ex, { numbers: whole });
          expect(v.correct).toBe(false);
          expect(v.message).toMatch(/every step of M takes it/);
          all++;
        }
      }),
      { numRuns: 200 },
    );
    expect(named).toBeGreaterThan(50);
    expect(all).toBeGreaterThan(50);
  });

  it('a worked case by hand: T(1, 0, 0) · Rz(90°) and the vertex after the last step', () => {
    // Find a level-1 exercise whose steps are T · Rz(90°) with the move first in writing, on the cube.
    const ex = Array.from({ length: 400 }, (_, s) => makeExercise('after-step', s, 1, 'cube')).find(
      (e) => e.afterStep!.steps[0]!.kind === 'translate' && (e.afterStep!.steps[1] as { deg?: number }).deg === 90,
    )!;
    expect(ex).toBeDefined();
    const p = vertexOf(modelById('cube'), ex.vertex);
    // Rz(90°) (x, y, z) = (−y, x, z): after the last step, S₂ p.
    expect(ex.expected!.map((v) => +v.toFixed(12) + 0)).toEqual([-p[1], p[0], p[2]].map((v) => v + 0));
    expect(ex.prompt).toMatch(/after S₂, the last step\?/);
  });
});

describe('practice: which order of the steps made the picture', () => {
  it('the right option is the scene’s own M (gl-matrix); every other order places the model’s box elsewhere; feedback names no option', () => {
    fc.assert(
      fc.property(seeds, levels, (seed, level) => {
        const ex = makeExercise('order', seed, level);
        const steps = ex.scene.params.modeling.steps;
        const m = glMatrixProduct(steps);
        const right = ex.options![ex.answerIndex!]!;
        // The right option's matrix is the product of the scene's steps (rows, row i column j = m[4j + i]).
        for (let i = 0; i < 4; i++)
          for (let j = 0; j < 4; j++) expect(Math.abs(right.rows[i]![j]! - m[4 * j + i]!)).toBeLessThan(1e-9);
        expect(ex.options!.length).toBeGreaterThanOrEqual(2);
        expect(checkAnswer(ex, { option: ex.answerIndex! }).correct).toBe(true);
        const box = [0, 1, 2, 3, 4, 5, 6, 7].map((k) => {
          const b = modelById(ex.scene.model);
          const lo = [Infinity, Infinity, Infinity],
            hi = [-Infinity, -Infinity, -Infinity];
          for (let v = 0; v < b.vertices.length; v += 3)
            for (let c = 0; c < 3; c++) {
              lo[c] = Math.min(lo[c]!, b.vertices[v + c]!);
              hi[c] = Math.max(hi[c]!, b.vertices[v + c]!);
            }
          return [k & 1 ? hi[0]! : lo[0]!, k & 2 ? hi[1]! : lo[1]!, k & 4 ? hi[2]! : lo[2]!];
        });
        ex.options!.forEach((o, k) => {
          if (k === ex.answerIndex) return;
          const moved = box.some((c) => {
            const at = (rows: number[][]) =>
              rows.slice(0, 3).map((r) => r[0]! * c[0]! + r[1]! * c[1]! + r[2]! * c[2]! + r[3]!);
            const a = at(o.rows),
              b = at(right.rows);
            return Math.hypot(a[0]! - b[0]!, a[1]! - b[1]!, a[2]! - b[2]!) >= 0.5;
          });
          expect(moved, `order ${k} differs in the picture`).toBe(true);
          const v = checkAnswer(ex, { option: k });
          expect(v.correct).toBe(false);
          expect(v.message).toMatch(/^That order places the model elsewhere: read right to left/);
          // No option is named in the verdict.
          for (const other of ex.options!) expect(v.message).not.toContain(other.label);
        });
      }),
      { numRuns: 120 },
    );
  });

  it('the order lesson by hand: T(2, 0, 0) · Rz(90°) and Rz(90°) · T(2, 0, 0) are different options', () => {
    const ex = Array.from({ length: 300 }, (_, s) => makeExercise('order', s, 1)).find((e) => e.options!.length === 2)!;
    const [a, b] = ex.options!;
    // Two orders of a move and a quarter turn about z: the object's origin lands at t or at Rz(90°) t.
    const origin = (rows: number[][]) => [rows[0]![3]!, rows[1]![3]!, rows[2]![3]!];
    const steps = ex.scene.params.modeling.steps;
    const t = (steps.find((s) => s.kind === 'translate') as { by: readonly number[] }).by;
    const deg = (steps.find((s) => s.kind === 'rotate') as { deg: number }).deg;
    const c = Math.round(Math.cos((deg * Math.PI) / 180)),
      s = Math.round(Math.sin((deg * Math.PI) / 180));
    const turned = [c * t[0]! - s * t[1]!, s * t[0]! + c * t[1]!, t[2]!];
    expect([origin(a!.rows), origin(b!.rows)].map((o) => o.map((v) => +v.toFixed(9) + 0)).sort()).toEqual(
      [t, turned].map((o) => o.map((v) => +v.toFixed(9) + 0)).sort(),
    );
  });
});
