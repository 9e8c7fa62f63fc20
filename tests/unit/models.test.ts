/** The built-in models beyond the F and the cube, and fitting any mesh into the object view. */
import { describe, expect, it } from 'vitest';
import { TeapotGeometry } from 'three/addons/geometries/TeapotGeometry.js';
import {
  checkerPlane,
  largeMesh,
  modelById,
  pointGrid,
  sphere,
  vertexCount,
  vertexOf,
  type Model,
} from '../../src/core/models/models';
import { modelFromTriangles } from '../../src/core/models/modelFromMesh';

/** Signed volume of a closed mesh (divergence theorem): positive when its triangles turn counter-clockwise seen from outside. */
function signedVolume(m: Model): number {
  let v = 0;
  const p = m.vertices,
    t = m.triangles;
  for (let k = 0; k < t.length; k += 3) {
    const a = 3 * t[k]!,
      b = 3 * t[k + 1]!,
      c = 3 * t[k + 2]!;
    v +=
      (p[a]! * (p[b + 1]! * p[c + 2]! - p[b + 2]! * p[c + 1]!) -
        p[a + 1]! * (p[b]! * p[c + 2]! - p[b + 2]! * p[c]!) +
        p[a + 2]! * (p[b]! * p[c + 1]! - p[b + 1]! * p[c]!)) /
      6;
  }
  return v;
}

describe('more built-in models', () => {
  it('the sphere is closed, wound outward, and close to the volume 4π/3 of the unit ball (from inside: a polyhedron)', () => {
    const m = sphere();
    const v = signedVolume(m);
    expect(v).toBeGreaterThan(0.95 * (4 / 3) * Math.PI);
    expect(v).toBeLessThan((4 / 3) * Math.PI);
    for (let i = 0; i < vertexCount(m); i++) expect(Math.hypot(...vertexOf(m, i))).toBeCloseTo(1, 12);
    expect(m.triangles.length / 3).toBe(2 * 24 * 15);
  });

  it('the large mesh has about a million triangles, indexed, wound outward, with a colour per vertex', () => {
    const m = largeMesh();
    expect(m.triangles.length / 3).toBe(1_000_122);
    expect(vertexCount(m)).toBe(500_063);
    expect(m.vertexColors!.length).toBe(m.vertices.length);
    expect(signedVolume(m)).toBeCloseTo((4 / 3) * Math.PI, 3);
    expect(modelById('mesh-1m')).toBe(modelById('mesh-1m')); // made once
  });

  it('the checkerboard plane faces up (+y) and carries texture coordinates from (0, 0) to (1, 1)', () => {
    const m = checkerPlane();
    for (let k = 0; k < m.triangles.length; k += 3) {
      const [a, b, c] = [0, 1, 2].map((j) => vertexOf(m, m.triangles[k + j]!));
      const ny = (b![2] - a![2]) * (c![0] - a![0]) - (b![0] - a![0]) * (c![2] - a![2]);
      expect(ny).toBeGreaterThan(0);
    }
    expect(Math.min(...m.uvs!)).toBe(0);
    expect(Math.max(...m.uvs!)).toBe(1);
  });

  it('the point grid is 5 × 5 × 5 points in [−1, 1]³ and has no triangles', () => {
    const m = pointGrid();
    expect(vertexCount(m)).toBe(125);
    expect(m.triangles.length).toBe(0);
    expect(vertexOf(m, 0)).toEqual([-1, -1, -1]);
    expect(vertexOf(m, 124)).toEqual([1, 1, 1]);
    expect(vertexOf(m, 1)).toEqual([-0.5, -1, -1]);
  });
});

describe('fitting a mesh into the object view', () => {
  it('centres the bounds and scales the largest side to 2 (hand values)', () => {
    // A triangle spanning x 10…14, y 2…4, z 0…1: centre (12, 3, 0.5), largest side 4, factor 0.5.
    const f = modelFromTriangles(
      'teapot',
      't',
      new Float64Array([10, 2, 0, 14, 2, 1, 10, 4, 0]),
      new Uint32Array([0, 1, 2]),
    );
    expect(f.scale).toBe(0.5);
    expect(f.center).toEqual([12, 3, 0.5]);
    expect(Array.from(f.model.vertices)).toEqual([-1, -0.5, -0.25, 1, -0.5, 0.25, -1, 0.5, -0.25]);
    expect(f.bounds).toEqual({ min: [10, 2, 0], max: [14, 4, 1] });
  });

  it('the teapot from three.js fits [−1, 1]³ with its largest side exactly 2', () => {
    const g = new TeapotGeometry(1, 6);
    const m = modelFromTriangles(
      'teapot',
      'Utah teapot',
      Float64Array.from(g.getAttribute('position').array),
      Uint32Array.from(g.getIndex()!.array),
    ).model;
    const lo = [Infinity, Infinity, Infinity],
      hi = [-Infinity, -Infinity, -Infinity];
    for (let i = 0; i < vertexCount(m); i++)
      vertexOf(m, i).forEach((c, k) => {
        lo[k] = Math.min(lo[k]!, c);
        hi[k] = Math.max(hi[k]!, c);
      });
    expect(Math.max(...hi.map((h, k) => h - lo[k]!))).toBeCloseTo(2, 12);
    for (let k = 0; k < 3; k++) expect(lo[k]! + hi[k]!).toBeCloseTo(0, 12);
  });
});
