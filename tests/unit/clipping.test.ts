import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { real } from './arbitraries';
import { mat4 } from 'gl-matrix';
import { MIN_W, clipPlanes, clipPolygon, insideAll } from '../../src/core/volume/clipping';
import type { Vec4 } from '../../src/core/math/mat4';

const coord = real(-5, 5);
const vec4 = fc.tuple(coord, coord, coord, real(-2, 5)) as fc.Arbitrary<Vec4>;
const tri = fc.tuple(vec4, vec4, vec4);

describe('homogeneous clipping (Sutherland–Hodgman)', () => {
  it('cuts a triangle at x = w where an edge crosses it (hand calculation)', () => {
    // (0,0,0,1), (2,0,0,1), (0,1,0,1): x ≤ w = 1 cuts the edge to (2,0) at (1,0) and the edge (2,0)→(0,1) at t = ½: (1, 0.5).
    const out = clipPolygon(
      [
        [0, 0, 0, 1],
        [2, 0, 0, 1],
        [0, 1, 0, 1],
      ],
      'NO',
    );
    expect(out.map((v) => v.clip)).toEqual([
      [0, 0, 0, 1],
      [1, 0, 0, 1],
      [1, 0.5, 0, 1],
      [0, 1, 0, 1],
    ]);
    expect(out.map((v) => v.source)).toEqual([0, null, null, 2]);
    expect(out[1]!.made).toEqual({ plane: 'right', t: 0.5 });
  });

  it('cuts before the division: an edge to a point behind the eye ends on the near plane, never at w ≤ 0', () => {
    // Hand calculation with n = 1, f = 3 (NO): z_clip = −2 z − 3, w = −z. From (0,0,−2) to (0,0,+1) (behind the eye):
    // clip (0,0,1,2) → (0,0,−5,−1); −w ≤ z means z + w ≥ 0: 3 at the start, −6 at the end, t = 1/3 → (0, 0, −1, 1) = the near plane.
    const out = clipPolygon(
      [
        [0, 0, 1, 2],
        [0, 0, -5, -1],
        [0.1, 0, 1, 2],
      ],
      'NO',
    );
    for (const v of out) expect(v.clip[3]).toBeGreaterThan(0);
    const made = out.filter((v) => v.source === null);
    expect(made.length).toBeGreaterThan(0);
    expect(made[0]!.clip.map((c) => +c.toFixed(12) + 0)).toEqual([0, 0, -1, 1]);
  });

  it('keeps a triangle that is inside, unchanged', () => {
    const t: Vec4[] = [
      [0.1, 0.2, 0.3, 1],
      [-0.5, 0.4, -0.2, 2],
      [0.3, -0.9, 0.5, 1.5],
    ];
    const out = clipPolygon(t, 'NO');
    expect(out.map((v) => v.clip)).toEqual(t);
    expect(out.every((v, i) => v.source === i)).toBe(true);
  });

  it('drops a triangle that is outside', () => {
    expect(
      clipPolygon(
        [
          [2, 0, 0, 1],
          [3, 1, 0, 1],
          [2, -1, 0.5, 1],
        ],
        'NO',
      ),
    ).toEqual([]);
    expect(
      clipPolygon(
        [
          [0, 0, 0, -1],
          [0.1, 0, 0, -2],
          [0, 0.1, 0, -1],
        ],
        'NO',
      ),
    ).toEqual([]); // all behind the eye
    expect(
      clipPolygon(
        [
          [0, 0, -0.5, 1],
          [0.1, 0, -0.2, 1],
          [0, 0.1, -0.1, 1],
        ],
        'ZO',
      ),
    ).toEqual([]); // z < 0 under ZO
  });

  it('property: every vertex kept satisfies all the plane inequalities, in both depth ranges', () => {
    fc.assert(
      fc.property(tri, fc.constantFrom('NO', 'ZO' as const), (t, range) => {
        for (const v of clipPolygon(t, range)) expect(insideAll(v.clip, range, 1e-9)).toBe(true);
      }),
      { numRuns: 2000 },
    );
  });

  it('property: a triangle inside is unchanged; one with every vertex beyond one plane vanishes', () => {
    fc.assert(
      fc.property(tri, (t) => {
        const inside = t.every((v) => insideAll(v, 'NO'));
        if (inside) expect(clipPolygon(t, 'NO').map((v) => v.clip)).toEqual(t.map((v) => [...v]));
        if (t.every((v) => v[0] > v[3])) expect(clipPolygon(t, 'NO')).toEqual([]);
      }),
      { numRuns: 2000 },
    );
  });

  it('property: the clipped polygon lies in the triangle’s plane (in homogeneous space: det[v0 v1 v2 v] = 0, gl-matrix)', () => {
    fc.assert(
      fc.property(tri, (t) => {
        const norm = (v: readonly number[]) => Math.hypot(...v);
        for (const v of clipPolygon(t, 'NO')) {
          // Float64 (gl-matrix's default is Float32); |det| is bounded by the product of the lengths (Hadamard).
          const m = mat4.set(new Float64Array(16), ...t[0], ...t[1], ...t[2], ...v.clip);
          const scale = Math.max(...t.flat().map(Math.abs), ...v.clip.map(Math.abs));
          expect(Math.abs(mat4.determinant(m))).toBeLessThanOrEqual(
            1e-9 * norm(t[0]) * norm(t[1]) * norm(t[2]) * norm(v.clip) + 1e-12 * scale ** 4,
          );
        }
      }),
      { numRuns: 2000 },
    );
  });
});

import { clipMesh } from '../../src/core/volume/clipMesh';
import { numberedCube } from '../../src/core/models/models';
import { computePipeline } from '../../src/core/pipeline/pipeline';
import { defaultDocument } from '../../src/state/document';

describe('clipping a whole model', () => {
  it('keeps a cube inside the frustum whole, and cuts one that crosses the near plane to the eye', () => {
    const doc = defaultDocument();
    doc.model = 'cube';
    doc.modeling = trsModeling([0, 0.2, 0], [0, 0, 0], [0.3, 0.3, 0.3]);
    const r = computePipeline(doc);
    if (!r.ok) throw new Error();
    const inside = clipMesh(numberedCube(), r.pipeline.clipFromObject, 'NO');
    expect([inside.cut, inside.dropped, inside.made.length, inside.behindEye]).toEqual([0, 0, 0, 0]);
    expect(inside.ndc.length).toBe(12 * 3 * 3);
    // Put the cube around the eye: part of it behind the camera (w ≤ 0), cut at the near plane.
    doc.modeling = trsModeling(doc.viewing.eye, [0, 0, 0], [1, 1, 1]);
    const r2 = computePipeline(doc);
    if (!r2.ok) throw new Error();
    const around = clipMesh(numberedCube(), r2.pipeline.clipFromObject, 'NO');
    expect(around.behindEye).toBeGreaterThan(0);
    expect(around.cut).toBeGreaterThan(0);
    for (const m of around.made) expect(insideAll(m as unknown as Vec4, 'NO', 1e-9)).toBe(true);
    // Everything kept, once divided, lies in the NDC cube.
    for (const c of around.ndc) expect(Math.abs(c)).toBeLessThanOrEqual(1 + 1e-6);
  });
});

import { checkerPlane, modelById } from '../../src/core/models/models';
import { trsModeling } from './helpers';

describe('clipping a whole model: attributes and the quick paths', () => {
  it('a cut corner of the checker plane gets the texture coordinates of its place along the edge (worked by hand)', () => {
    // One triangle of the plane's texture, (u, v) = (0, 0), (1, 0), (0, 1), in clip space so that x = w is crossed at half of edge 0 → 1.
    const model = {
      ...checkerPlane(),
      vertices: Float64Array.from([0, 0, 0, 2, 0, 0, 0, 0.5, 0]),
      triangles: Uint32Array.from([0, 1, 2]),
      triangleColors: Float32Array.from([1, 1, 1]),
      uvs: Float32Array.from([0, 0, 1, 0, 0, 1]),
    };
    // clip = p with w = 1: the identity matrix.
    const identity = Float64Array.from([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
    const c = clipMesh(model, identity, 'NO');
    expect(c.cut).toBe(1);
    // Sutherland–Hodgman against x ≤ w: kept (0,0,0) → made (1, 0) at t = 1/2 of edge 0→1 → made (1, 0.25) at t = 1/2 of edge 1→2 → kept (0, 0.5).
    expect(Array.from(c.ndc)).toEqual([0, 0, 0, 1, 0, 0, 1, 0.25, 0, 0, 0, 0, 1, 0.25, 0, 0, 0.5, 0]);
    expect(Array.from(c.uvs!)).toEqual([0, 0, 0.5, 0, 0.5, 0.5, 0, 0, 0.5, 0.5, 0, 1]);
  });

  it('property: the whole-model clip (outcodes first) equals clipping every triangle by itself', () => {
    const f = modelById('letter-f');
    const mat = fc.array(real(-3, 3), { minLength: 16, maxLength: 16 });
    fc.assert(
      fc.property(mat, fc.constantFrom('NO' as const, 'ZO' as const), (m, range) => {
        // Vertices on a plane to within rounding (a degenerate matrix puts every one there) may fall either side of it.
        const planes = clipPlanes(range);
        for (let i = 0; i < f.vertices.length / 3; i++) {
          const [x, y, z] = [f.vertices[3 * i]!, f.vertices[3 * i + 1]!, f.vertices[3 * i + 2]!];
          const c = [0, 1, 2, 3].map((r) => m[r]! * x + m[4 + r]! * y + m[8 + r]! * z + m[12 + r]!);
          const size = Math.hypot(...c) + 1e-300;
          fc.pre(
            planes.every(
              (p) => Math.abs(p.a[0] * c[0]! + p.a[1] * c[1]! + p.a[2] * c[2]! + p.a[3] * c[3]!) > 1e-9 * size,
            ),
          );
        }
        const got = clipMesh(f, Float64Array.from(m), range);
        const ndc: number[] = [];
        let cut = 0,
          dropped = 0;
        for (let t = 0; t < f.triangles.length / 3; t++) {
          const corners = [0, 1, 2].map((j) => {
            const i = f.triangles[3 * t + j]!;
            const [x, y, z] = [f.vertices[3 * i]!, f.vertices[3 * i + 1]!, f.vertices[3 * i + 2]!];
            return [0, 1, 2, 3].map((r) => m[r]! * x + m[4 + r]! * y + m[8 + r]! * z + m[12 + r]!) as unknown as Vec4;
          });
          const poly = clipPolygon(corners, range);
          if (!poly.length) dropped++;
          else if (poly.some((p) => p.source === null)) cut++;
          for (let k = 1; k + 1 < poly.length; k++)
            for (const p of [poly[0]!, poly[k]!, poly[k + 1]!])
              ndc.push(p.clip[0] / p.clip[3], p.clip[1] / p.clip[3], p.clip[2] / p.clip[3]);
        }
        expect([got.cut, got.dropped]).toEqual([cut, dropped]);
        expect(Array.from(got.ndc)).toEqual(Array.from(Float32Array.from(ndc)));
      }),
      { numRuns: 300 },
    );
  });
});

describe('clipping where clip coordinates are huge (a very flat view volume, found by the fuzz test)', () => {
  it('puts each new vertex exactly on the plane that made it (hand calculation)', () => {
    // w = 1 and y = ±10²⁰: only the sliver |y| ≤ 1 is kept. The edge (0, 10²⁰) → (0, −10²⁰) crosses y = ∓1 at x = 0,
    // the edge (0, 10²⁰) → (0.5, −10²⁰) at x = 0.25 ± 2.5 · 10⁻²¹. The plain blend c + t (n − c) gives y = 0, not −1,
    // at t = ½: its rounding is 10²⁰ times the error of t.
    const out = clipPolygon(
      [
        [0, 1e20, 0, 1],
        [0, -1e20, 0, 1],
        [0.5, -1e20, 0, 1],
      ],
      'NO',
    );
    expect(out.map((v) => v.clip.map((c) => +c.toFixed(12) + 0))).toEqual([
      [0, 1, 0, 1],
      [0, -1, 0, 1],
      [0.25, -1, 0, 1],
      [0.25, 1, 0, 1],
    ]);
    expect(out.map((v) => v.made?.plane)).toEqual(['top', 'bottom', 'bottom', 'top']);
  });

  it('the same with x = ±10²⁰: a new vertex keeps the w of its place along the edge, and x is set to ±w', () => {
    // The edge (10²⁰, 0, 0, 1) → (−10²⁰, 0, 0, 3) crosses x = w where 10²⁰ (1 − 2t) = 1 + 2t, t = ½ − 10⁻²⁰: w = 2 and
    // x = w = 2 exactly. Solving the plane for w instead of x would give w = x, which the blend rounds to 0.
    const out = clipPolygon(
      [
        [1e20, 0, 0, 1],
        [-1e20, 0, 0, 3],
        [-1e20, 1, 0, 3],
      ],
      'NO',
    );
    const right = out.filter((v) => v.made?.plane === 'right');
    expect(right.map((v) => [v.clip[0], v.clip[3]])).toEqual([
      [2, 2],
      [2, 2],
    ]);
  });

  it('a point with 0 < w < MIN_W is behind the eye for the clipper, and an edge to it is cut at w = MIN_W (by hand)', () => {
    // MIN_W = 10⁻⁹: the plane w > 0 is w ≥ 10⁻⁹, so that no kept point is divided by a w of 0 or next to it.
    expect(MIN_W).toBe(1e-9);
    expect(insideAll([0, 0, 0, 5e-10], 'NO')).toBe(false);
    expect(insideAll([0, 0, 0, 2e-9], 'NO')).toBe(true);
    // (0, 0, 0, 1), (0, 0, 0, 5 · 10⁻¹⁰), (0, 0, 0, 0.5): inside every other plane (|x|, |y|, |z| = 0 ≤ w), so only
    // w ≥ MIN_W cuts, on the two edges to the second corner: at w = MIN_W, t = (1 − 10⁻⁹) / (1 − 5 · 10⁻¹⁰) along the first.
    const out = clipPolygon(
      [
        [0, 0, 0, 1],
        [0, 0, 0, 5e-10],
        [0, 0, 0, 0.5],
      ],
      'NO',
    );
    expect(out.map((v) => v.made?.plane ?? v.source)).toEqual([0, 'w>0', 'w>0', 2]);
    expect(out.map((v) => v.clip[3])).toEqual([1, MIN_W, MIN_W, 0.5]);
    expect(out[1]!.weights[1]).toBeCloseTo((1 - 1e-9) / (1 - 5e-10), 15);
  });

  it('the letter F under the fuzz state’s clip matrix (t − b = 2.5 · 10⁻¹⁴⁸) clips into the NDC cube, with no infinite coordinate', () => {
    // M_projection · M_world→view of that state, column-major: 2 / (t − b) ≈ 7.9 · 10¹⁴⁷ in the y row. The plain blend gave −∞ for one corner.
    const fuzz = Float64Array.from([
      2.6224718283646133, -1.2617853540341754e147, -0.10786501210044687, 0, 3e-7, 7.430513751534589e147,
      -0.07766280871232176, 0, 3e-7, -2.271213637261516e147, -0.19415702178080438, 0, 0, -1.486102750306918e147,
      -0.054246430781208055, 1,
    ]);
    const c = clipMesh(modelById('letter-f'), fuzz, 'NO');
    expect(c.cut).toBeGreaterThan(0);
    expect(c.ndc.length).toBeGreaterThan(0);
    for (const v of c.ndc) expect(Math.abs(v)).toBeLessThanOrEqual(1 + 1e-6);
    for (const m of c.made) expect(Math.abs(m[1]! / m[3]!)).toBeLessThanOrEqual(1 + 1e-9);
  });
});

describe('the planes of the view volume, as the page writes them', () => {
  it('six faces and w > 0, each with its inequality in words, for both depth ranges (by hand)', () => {
    const said = (range: 'NO' | 'ZO') => clipPlanes(range).map((p) => [p.id, [...p.a], p.text]);
    expect(said('NO')).toEqual([
      ['left', [1, 0, 0, 1], '−w ≤ x'],
      ['right', [-1, 0, 0, 1], 'x ≤ w'],
      ['bottom', [0, 1, 0, 1], '−w ≤ y'],
      ['top', [0, -1, 0, 1], 'y ≤ w'],
      ['near', [0, 0, 1, 1], '−w ≤ z'],
      ['far', [0, 0, -1, 1], 'z ≤ w'],
      ['w>0', [0, 0, 0, 1], 'w > 0'],
    ]);
    expect(said('ZO')[4]).toEqual(['near', [0, 0, 1, 0], '0 ≤ z']);
  });

  it('a point on a face is inside (−w ≤ x ≤ w holds with equality); a hair past it is not', () => {
    expect(insideAll([1, 0, 0, 1], 'NO')).toBe(true);
    expect(insideAll([-1, 1, -1, 1], 'NO')).toBe(true);
    expect(insideAll([1 + 1e-9, 0, 0, 1], 'NO')).toBe(false);
    expect(insideAll([0, 0, 0, 1], 'ZO')).toBe(true);
    expect(insideAll([0, 0, -1e-9, 1], 'ZO')).toBe(false);
  });
});
