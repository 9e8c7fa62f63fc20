import { describe, expect, it } from 'vitest';
import { mat4 } from 'gl-matrix';
import { BOX_EDGES, clipVolumeCorners, clipWRange, ndcCorners, unprojectedCorners } from '../../src/core/volume/volume';
import type { Mat4 } from '../../src/core/math/mat4';
import { out16 } from './helpers';

/** gl-matrix's perspective (θ = 60°, a = 1.5, n = 1, f = 10), OpenGL's depth range, and its inverse. */
const P = mat4.perspectiveNO(out16(), Math.PI / 3, 1.5, 1, 10);
const Pinv = mat4.invert(out16(), P)!;
const O = mat4.ortho(out16(), -3, 3, -2, 2, 2, 10);
const Oinv = mat4.invert(out16(), O)!;
const m = (x: mat4) => x as unknown as Mat4;

describe('the view volume as geometry', () => {
  it('the NDC box’s corners: bit 0 is x, bit 1 y, bit 2 z, each at its low or high end, for either depth range (by hand)', () => {
    expect(ndcCorners('NO')).toEqual([
      [-1, -1, -1],
      [1, -1, -1],
      [-1, 1, -1],
      [1, 1, -1],
      [-1, -1, 1],
      [1, -1, 1],
      [-1, 1, 1],
      [1, 1, 1],
    ]);
    expect(ndcCorners('ZO').map((c) => c[2])).toEqual([0, 0, 0, 0, 1, 1, 1, 1]);
  });

  it('the box’s 12 edges join each pair of corners that differ in one coordinate, once, 4 along each axis', () => {
    const adjacent: [number, number][] = [];
    for (let a = 0; a < 8; a++) for (let b = a + 1; b < 8; b++) if ([1, 2, 4].includes(a ^ b)) adjacent.push([a, b]);
    expect([...BOX_EDGES].map(([a, b]) => [a, b]).sort((x, y) => x[0]! - y[0]! || x[1]! - y[1]!)).toEqual(adjacent);
    expect(BOX_EDGES.map(([a, b]) => a ^ b)).toEqual([1, 1, 1, 1, 2, 2, 2, 2, 4, 4, 4, 4]);
  });

  it('un-projected, the corners are the frustum’s: the near plane’s at z = −n, half-height n·tan(θ/2), half-width a times it (by hand)', () => {
    const c = unprojectedCorners(m(Pinv), 'NO');
    const h = Math.tan(Math.PI / 6);
    const want = [
      [-1.5 * h, -h, -1],
      [1.5 * h, -h, -1],
      [-1.5 * h, h, -1],
      [1.5 * h, h, -1],
      [-15 * h, -10 * h, -10],
      [15 * h, -10 * h, -10],
      [-15 * h, 10 * h, -10],
      [15 * h, 10 * h, -10],
    ];
    expect(c).toEqual(want.map((p) => p.map((v) => expect.closeTo(v, 9))));
    // The orthographic box: its six planes, by hand.
    const o = unprojectedCorners(m(Oinv), 'NO');
    expect(o.map((p) => p.map((v) => +v.toFixed(9)))).toEqual([
      [-3, -2, -2],
      [3, -2, -2],
      [-3, 2, -2],
      [3, 2, -2],
      [-3, -2, -10],
      [3, -2, -10],
      [-3, 2, -10],
      [3, 2, -10],
    ]);
  });

  it('in clip space the corners lie on the box −w ≤ x, y, z ≤ w; w runs from n to f in perspective, and is 1 orthographic', () => {
    for (const c of clipVolumeCorners(m(P), m(Pinv), 'NO'))
      for (const v of c.slice(0, 3)) expect(Math.abs(Math.abs(v) - c[3]!)).toBeLessThan(1e-9);
    const [lo, hi] = clipWRange(m(P), m(Pinv), 'NO');
    expect(lo).toBeCloseTo(1, 9);
    expect(hi).toBeCloseTo(10, 9);
    const [olo, ohi] = clipWRange(m(O), m(Oinv), 'NO');
    expect([olo, ohi].map((v) => +v.toFixed(9))).toEqual([1, 1]);
  });
});
