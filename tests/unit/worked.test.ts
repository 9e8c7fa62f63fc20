import { describe, expect, it } from 'vitest';
import { mat4, vec4 } from 'gl-matrix';
import { computePipeline } from '../../src/core/pipeline/pipeline';
import { workedSteps } from '../../src/core/pipeline/worked';
import { defaultDocument } from '../../src/state/document';

const DEG = Math.PI / 180;

describe('worked arithmetic', () => {
  it('writes M·p as four sums whose terms are the matrix rows times p, and agrees with gl-matrix', () => {
    const doc = defaultDocument();
    const r = computePipeline(doc);
    if (!r.ok) throw new Error('invalid');
    const p: [number, number, number] = [-0.2, 1, -0.1];
    const steps = workedSteps(r.pipeline, p);
    expect(steps.map((s) => s.kind)).toEqual(['product', 'product', 'product', 'division', 'product']);
    // Independent reference: gl-matrix for V and P, the product by gl-matrix's transformMat4.
    const V = mat4.lookAt(new Float64Array(16), doc.viewing.eye, doc.viewing.target, doc.viewing.up);
    const pp = doc.projection.perspective;
    const P = mat4.perspectiveNO(new Float64Array(16), pp.fovyDeg * DEG, pp.aspect, pp.near, pp.far);
    const modeling = steps[0]!;
    if (modeling.kind !== 'product') throw new Error();
    const world = modeling.rows.map((x) => x.result);
    const view = Array.from(vec4.transformMat4(new Float64Array(4), world as unknown as vec4, V));
    const viewing = steps[1]!;
    if (viewing.kind !== 'product') throw new Error();
    viewing.rows.forEach((row, i) => {
      // Row i's coefficients are V's row i (column-major: V[4j + i]).
      row.terms.forEach((t, j) => {
        expect(t.coefficient).toBeCloseTo(V[4 * j + i]!, 12);
      });
      expect(row.result).toBeCloseTo(view[i]!, 12);
    });
    const clip = Array.from(vec4.transformMat4(new Float64Array(4), view as unknown as vec4, P));
    const projection = steps[2]!;
    if (projection.kind !== 'product') throw new Error();
    projection.rows.forEach((row, i) => {
      expect(row.result).toBeCloseTo(clip[i]!, 12);
    });
    const division = steps[3]!;
    if (division.kind !== 'division') throw new Error();
    expect(division.w).toBeCloseTo(clip[3]!, 12);
    division.rows.forEach((row, i) => {
      expect(row.result).toBeCloseTo(clip[i]! / clip[3]!, 12);
    });
    // Viewport by hand: x_s = w_s/2 · x_ndc + s_x + w_s/2.
    const vp = steps[4]!;
    if (vp.kind !== 'product') throw new Error();
    expect(vp.rows[0]!.result).toBeCloseTo(300 * (clip[0]! / clip[3]!) + 300, 9);
  });

  it('stops at the division for a point behind the eye', () => {
    const doc = defaultDocument();
    doc.modeling = trsModeling([5, 4, 9], [0, -30, 0], [1, 1, 1]);
    const r = computePipeline(doc);
    if (!r.ok) throw new Error('invalid');
    const steps = workedSteps(r.pipeline, [0, 0, 0]);
    expect(steps.at(-1)!.kind).toBe('behind-eye');
    expect(steps.length).toBe(4);
  });
});

import { morphToNdc, ndcFromClip } from '../../src/core/pipeline/division';
import fc from 'fast-check';
import { real } from './arbitraries';
import { trsModeling } from './helpers';

describe('the division morph', () => {
  it('starts at the clip coordinates and ends at NDC', () => {
    fc.assert(
      fc.property(fc.tuple(real(-10, 10), real(-10, 10), real(-10, 10), real(0.01, 20)), (c) => {
        expect(morphToNdc(c, 0)).toEqual([c[0], c[1], c[2]]);
        const n = ndcFromClip(c);
        if (n.kind !== 'ndc') throw new Error();
        morphToNdc(c, 1)!.forEach((v, i) => {
          expect(v).toBeCloseTo(n.ndc[i]!, 12);
        });
      }),
    );
  });
  it('moves nothing when w = 1 (orthographic), and has no position for w ≤ 0 at s = 1', () => {
    expect(morphToNdc([0.3, -0.2, 0.5, 1], 0.37)).toEqual([0.3, -0.2, 0.5]);
    expect(morphToNdc([1, 1, 1, -2], 1)).toBeNull();
    // Hand calculation: w = 3, s = 0.5: den = 0.5 + 1.5 = 2, so (2, 4, 6) is shown at (1, 2, 3).
    expect(morphToNdc([2, 4, 6, 3], 0.5)).toEqual([1, 2, 3]);
  });
});
