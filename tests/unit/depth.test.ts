import { describe, expect, it } from 'vitest';
import { computePipeline, type PipelineParams } from '../../src/core/pipeline';
import { depthAt, depthCurve, depthResolution, viewDepthExtent } from '../../src/core/depth';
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
});
