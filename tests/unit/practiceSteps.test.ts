import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { LEVELS } from '../../src/core/practiceScene';
import { makeExercise } from '../../src/core/practice';
import { checkAnswer } from '../../src/core/practiceCheck';
import { vertexOf, modelById } from '../../src/core/models';
import { glMatrixProduct } from '../browser/reference';
import { type mat4, vec4 } from 'gl-matrix';

const seeds = fc.integer({ min: 0, max: 4294967295 });
const levels = fc.constantFrom(...LEVELS);
/** The point through gl-matrix's product of the steps given (a reference of its own). */
const through = (steps: Parameters<typeof glMatrixProduct>[0], p: number[]) =>
  Array.from(
    vec4.transformMat4(
      new Float64Array(4) as unknown as vec4,
      [p[0]!, p[1]!, p[2]!, 1],
      glMatrixProduct(steps) as unknown as mat4,
    ),
  ).slice(0, 3);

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
