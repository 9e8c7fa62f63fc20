import { describe, expect, it } from 'vitest';
import { computePipeline, type PipelineParams } from '../../src/core/pipeline/pipeline';
import { depthAt, depthCurve, depthResolution, viewDepthExtent } from '../../src/core/volume/depth';
import { defaultDocument } from '../../src/state/document';

function pipelineWith(
  n: number,
  f: number,
  range: 'NO' | 'ZO',
  reversed = false,
  kind: 'perspective' | 'orthographic' = 'perspective',
) {
  const d = defaultDocument() as PipelineParams;
  d.projection.kind = kind;
  d.projection.perspective = { ...d.projection.perspective, near: n, far: f };
  d.projection.orthographic = { ...d.projection.orthographic, near: n, far: f };
  d.depth = { range, reversed };
  const r = computePipeline(d);
  if (!r.ok) throw new Error(JSON.stringify(r.problems));
  return r.pipeline;
}

describe('depth along the view axis', () => {
  it('perspective, NO: z_ndc = −1 at n, 1 at f, 0.5 at z = −2 for n = 1, f = 3 (hand calculation)', () => {
    // z_ndc(z) = ((n+f)/(n−f) z + 2nf/(n−f)) / (−z) = (−2z − 3)/(−z); at z = −2: (4 − 3)/2 = 0.5; window depth (0.5 + 1)/2 = 0.75.
    const pl = pipelineWith(1, 3, 'NO');
    expect(depthAt(pl, -1)!.zNdc).toBeCloseTo(-1, 12);
    expect(depthAt(pl, -3)!.zNdc).toBeCloseTo(1, 12);
    expect(depthAt(pl, -2)!.zNdc).toBeCloseTo(0.5, 12);
    expect(depthAt(pl, -2)!.depth).toBeCloseTo(0.75, 12);
    expect(depthAt(pl, 1)).toBeNull(); // behind the eye
    expect(viewDepthExtent(pl).map((v) => +v.toFixed(9))).toEqual([1, 3]);
  });

  it('perspective, ZO: z_ndc = f(z + n)/((f − n)(−z))… 0 at n, 1 at f, 0.75 at z = −2 (hand calculation)', () => {
    // ZO: z_ndc(z) = (f z + n f)/((n − f)(−z)); n = 1, f = 3, z = −2: (−6 + 3)/((−2)(2)) = 0.75.
    const pl = pipelineWith(1, 3, 'ZO');
    expect(depthAt(pl, -1)!.zNdc).toBeCloseTo(0, 12);
    expect(depthAt(pl, -3)!.zNdc).toBeCloseTo(1, 12);
    expect(depthAt(pl, -2)!.zNdc).toBeCloseTo(0.75, 12);
    expect(depthAt(pl, -2)!.depth).toBeCloseTo(0.75, 12); // ZO viewport: depth = n_s + (f_s − n_s) z_ndc
    const rev = pipelineWith(1, 3, 'ZO', true);
    expect(depthAt(rev, -2)!.zNdc).toBeCloseTo(0.25, 12);
  });

  it('orthographic depth is linear in z_view', () => {
    const pl = pipelineWith(1, 9, 'NO', false, 'orthographic');
    const c = depthCurve(pl, 8);
    const steps = c.slice(1).map((s, i) => s.zNdc - c[i]!.zNdc);
    for (const s of steps) expect(s).toBeCloseTo(steps[0]!, 12);
  });

  it('the depth buffer resolves Δz = 2⁻ᵇ / |d depth/dz|: 6·2⁻²⁴ at the far plane for n = 1, f = 3 (hand calculation)', () => {
    // d z_ndc/dz = −(2nf/(n−f))/z² · … = 3/z² in size; at z = −3: 1/3; window (NO): ½ · ⅓ = 1/6; Δz = 2⁻²⁴ · 6.
    const pl = pipelineWith(1, 3, 'NO');
    expect(depthResolution(pl, -3, 24)).toBeCloseTo(6 * 2 ** -24, 18);
    // Precision is best near the eye and worst far away, and a small n makes it much worse far away.
    expect(depthResolution(pl, -1, 16)).toBeLessThan(depthResolution(pl, -3, 16));
    const small = pipelineWith(0.01, 3, 'NO');
    expect(depthResolution(small, -3, 16)).toBeGreaterThan(50 * depthResolution(pl, -3, 16));
  });

  it('the curve samples evenly in z_view from n to f, each sample the hand’s z_ndc: perspective (n = 1, f = 3) and orthographic (n = 1, f = 9)', () => {
    // Perspective, NO, n = 1, f = 3: z_ndc(z) = (−2z − 3)/(−z).
    const persp = depthCurve(pipelineWith(1, 3, 'NO'), 8);
    expect(persp.map((s) => s.zView)).toEqual([-1, -1.25, -1.5, -1.75, -2, -2.25, -2.5, -2.75, -3]);
    for (const s of persp) expect(s.zNdc).toBeCloseTo((-2 * s.zView - 3) / -s.zView, 12);
    // Orthographic, NO, n = 1, f = 9: z_ndc(z) = −z/4 − 5/4, −1 at n and 1 at f; w = 1 everywhere.
    const ortho = depthCurve(pipelineWith(1, 9, 'NO', false, 'orthographic'), 4);
    expect(ortho.map((s) => s.zView)).toEqual([-1, -3, -5, -7, -9]);
    expect(ortho.map((s) => +s.zNdc.toFixed(12))).toEqual([-1, -0.5, 0, 0.5, 1]);
    expect(depthAt(pipelineWith(1, 9, 'NO', false, 'orthographic'), -5)!.depth).toBeCloseTo(0.5, 12);
    // On the eye's plane (z = 0) a perspective has w = 0: no depth there.
    expect(depthAt(pipelineWith(1, 3, 'NO'), 0)).toBeNull();
  });

  it('orthographic: the resolution is the same at every depth, 2⁻ᵇ (f − n) (hand: d depth/dz = ½ · 2/(f − n))', () => {
    const pl = pipelineWith(1, 9, 'NO', false, 'orthographic');
    for (const z of [-1, -4, -9]) expect(depthResolution(pl, z, 24)).toBeCloseTo(8 * 2 ** -24, 18);
  });

  it('a typed M_projection whose last row has both a z and a constant term: z_ndc, w and the resolution by hand', () => {
    // Rows 3 and 4: (0, 0, −2, −3) and (0, 0, −1, 0.5). At z = −2: w = 2.5, z_ndc = (4 − 3)/2.5 = 0.4, depth 0.7;
    // d z_ndc/dz = (P₃₃P₄₄ − P₄₃P₃₄)/w² = (−1 − 3)/6.25 = −0.64, d depth/dz = −0.32.
    const d = defaultDocument() as PipelineParams;
    d.projection.matrix = [
      [1, 0, 0, 0],
      [0, 1, 0, 0],
      [0, 0, -2, -3],
      [0, 0, -1, 0.5],
    ];
    const r = computePipeline(d);
    if (!r.ok) throw new Error(JSON.stringify(r.problems));
    const at2 = depthAt(r.pipeline, -2)!;
    expect(at2.zNdc).toBeCloseTo(0.4, 12);
    expect(at2.depth).toBeCloseTo(0.7, 12);
    expect(depthResolution(r.pipeline, -2, 24)).toBeCloseTo(2 ** -24 / 0.32, 18);
  });
});
