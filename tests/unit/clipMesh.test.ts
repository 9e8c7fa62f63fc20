/**
 * A whole model clipped (core/volume/clipMesh.ts), worked by hand: which triangles are kept whole, cut or dropped, the new
 * vertices, the division, and the colours and texture coordinates each kept corner gets.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { real } from './arbitraries';
import { vec4 } from 'gl-matrix';
import { clipCoordinates, clipMeshAt } from '../../src/core/volume/clipMesh';
import { modelById, type Model } from '../../src/core/models/models';

/** Clip coordinates given by hand, x y z w per vertex. */
const CLIP = [
  [0, 0, 0, 0], // 0: on the eye's plane, in no triangle
  // Triangle 0 crosses x = w: kept (0, 0), cut at (1, 0) and (1, 0.25), kept (0, 0.5).
  [0, 0, 0, 1],
  [2, 0, 0, 1],
  [0, 0.5, 0, 1],
  // Triangle 1 is inside, at w = 2: its NDC is half its x y z.
  [0.2, 0.2, 0, 2],
  [0.4, 0.2, 0, 2],
  [0.2, 0.4, 0, 2],
  // Triangle 2 lies on the face x = w: inside (the inequality is x ≤ w), kept whole.
  [1, 0, 0, 1],
  [1, 0.5, 0, 1],
  [1, 0, 0.5, 1],
  // Triangle 3 is wholly right of x = w: dropped.
  [3, 0, 0, 1],
  [4, 0, 0, 1],
  [3, 1, 0, 1],
  [0, 0, 0, -1], // 13: behind the eye, in no triangle
];
const TRIANGLES = [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12];
/** Every vertex its own colour and texture coordinates, so that a corner blended from the wrong ones shows. */
const VERTEX_COLORS = [
  [0.9, 0.9, 0.9],
  [0.2, 0.4, 0.6],
  [0.8, 0.6, 0.4],
  [0.4, 0.2, 1.0],
  [0.1, 0.3, 0.5],
  [0.7, 0.5, 0.3],
  [0.3, 0.9, 0.7],
  [0.15, 0.25, 0.35],
  [0.45, 0.55, 0.65],
  [0.75, 0.85, 0.95],
  [0.05, 0.05, 0.05],
  [0.05, 0.05, 0.05],
  [0.05, 0.05, 0.05],
  [0.05, 0.05, 0.05],
];
const UVS = [
  [0.9, 0.9],
  [0.1, 0.2],
  [0.5, 0.6],
  [0.3, 0.9],
  [0.2, 0.1],
  [0.4, 0.3],
  [0.6, 0.5],
  [0.7, 0.2],
  [0.8, 0.3],
  [0.9, 0.4],
  [0, 0],
  [0, 0],
  [0, 0],
  [0, 0],
];
const TRIANGLE_COLORS = [
  [0.1, 0.2, 0.3],
  [0.4, 0.5, 0.6],
  [0.7, 0.8, 0.9],
  [1, 1, 1],
];

function model(parts: { vertexColors?: boolean; uvs?: boolean }): Model {
  return {
    id: 'cube',
    title: 'by hand',
    vertices: new Float64Array(3 * CLIP.length),
    triangles: Uint32Array.from(TRIANGLES),
    triangleColors: Float32Array.from(TRIANGLE_COLORS.flat()),
    ...(parts.vertexColors ? { vertexColors: Float32Array.from(VERTEX_COLORS.flat()) } : {}),
    ...(parts.uvs ? { uvs: Float32Array.from(UVS.flat()) } : {}),
    numbered: false,
  };
}

const close = (got: Float32Array | undefined, want: number[][]) => {
  expect(got).toBeDefined();
  expect(got!.length).toBe(want.flat().length);
  for (const [i, x] of want.flat().entries()) expect(got![i]).toBeCloseTo(x, 6);
};

describe('a model clipped in clip space, by hand', () => {
  it('keeps, cuts and drops the right triangles, makes the cut vertices, and divides what it keeps', () => {
    const c = clipMeshAt(model({}), CLIP.flat(), 'NO');
    expect([c.cut, c.dropped]).toEqual([1, 1]);
    // w = 0 and w = −1 are behind the eye; every other vertex has w > 0.
    expect(c.behindEye).toBe(2);
    // Sutherland–Hodgman against x ≤ w: half along the edge 1 → 2, and half along the edge 2 → 3.
    expect(c.made).toEqual([
      [1, 0, 0, 1],
      [1, 0.25, 0, 1],
    ]);
    // The cut triangle as the fan (0, 0)–(1, 0)–(1, 0.25) and (0, 0)–(1, 0.25)–(0, 0.5); then triangles 1 and 2.
    close(c.ndc, [
      [0, 0, 0],
      [1, 0, 0],
      [1, 0.25, 0],
      [0, 0, 0],
      [1, 0.25, 0],
      [0, 0.5, 0],
      [0.1, 0.1, 0],
      [0.2, 0.1, 0],
      [0.1, 0.2, 0],
      [1, 0, 0],
      [1, 0.5, 0],
      [1, 0, 0.5],
    ]);
    // Without vertex colours each corner has its triangle's colour; without texture coordinates there are none.
    close(c.colors, [
      ...Array(6).fill(TRIANGLE_COLORS[0]),
      ...Array(3).fill(TRIANGLE_COLORS[1]),
      ...Array(3).fill(TRIANGLE_COLORS[2]),
    ]);
    expect(c.uvs).toBeUndefined();
  });

  it('blends the vertex colours and texture coordinates of a cut corner by its place along the edge', () => {
    const c = clipMeshAt(model({ vertexColors: true, uvs: true }), CLIP.flat(), 'NO');
    const [v1, v3] = [VERTEX_COLORS[1]!, VERTEX_COLORS[3]!];
    // (1, 0) is ½ v1 + ½ v2 and (1, 0.25) is ½ v2 + ½ v3: worked out by hand.
    const m1 = [0.5, 0.5, 0.5],
      m2 = [0.6, 0.4, 0.7];
    close(c.colors, [v1, m1, m2, v1, m2, v3, ...VERTEX_COLORS.slice(4, 10)]);
    const [u1, u3] = [UVS[1]!, UVS[3]!];
    const t1 = [0.3, 0.4],
      t2 = [0.4, 0.75];
    close(c.uvs, [u1, t1, t2, u1, t2, u3, ...UVS.slice(4, 10)]);
  });

  it('the same cut by the ZO range: the near plane is z ≥ 0, so a corner at z = −0.5 is cut off', () => {
    const clip = [
      [0, 0, 0.5, 1],
      [0.5, 0, 0.5, 1],
      [0, 0.5, -0.5, 1],
    ];
    const m: Model = { ...model({}), vertices: new Float64Array(9), triangles: Uint32Array.from([0, 1, 2]) };
    const zo = clipMeshAt(m, clip.flat(), 'ZO');
    // z = 0 halfway along the edges 1 → 2 and 2 → 0: (0.25, 0.25, 0) and (0, 0.25, 0).
    expect(zo.made).toEqual([
      [0.25, 0.25, 0, 1],
      [0, 0.25, 0, 1],
    ]);
    // In NO's range (z ≥ −w) the same triangle is inside.
    const no = clipMeshAt(m, clip.flat(), 'NO');
    expect([no.cut, no.made.length, no.ndc.length]).toEqual([0, 0, 9]);
  });
});

describe('a model taken to clip coordinates', () => {
  it('is clipFromObject · (p, 1) for every vertex, as gl-matrix transforms it', () => {
    const f = modelById('letter-f');
    const entry = real(-3, 3);
    fc.assert(
      fc.property(fc.array(entry, { minLength: 16, maxLength: 16 }), (m) => {
        const got = clipCoordinates(f, Float64Array.from(m));
        const n = f.vertices.length / 3;
        expect(got.length).toBe(4 * n);
        for (let i = 0; i < n; i++) {
          // (Into a plain array: gl-matrix's own vectors are single precision.)
          const want = vec4.transformMat4(
            [0, 0, 0, 0],
            [f.vertices[3 * i]!, f.vertices[3 * i + 1]!, f.vertices[3 * i + 2]!, 1],
            m as unknown as mat4Like,
          );
          for (let r = 0; r < 4; r++) expect(got[4 * i + r]).toBeCloseTo(want[r]!, 9);
        }
      }),
      { numRuns: 50 },
    );
  });
});

type mat4Like = Parameters<typeof vec4.transformMat4>[2];
