/**
 * A model's outline: the edges a drawing of it keeps, in object space, as
 * segment end points. For small models the feature edges (an edge of one
 * triangle only, or between two triangles that are not coplanar: the
 * diagonals of a flat face drop out); for large ones the bounding box.
 * Drawn for each partial product of the modeling steps (the ghosts).
 */
import { boundsCorners, type Model } from './models';
import type { Vec3 } from '../math/mat4';

/** Above this many triangles the outline is the bounding box: a ghost must cost nothing to draw. */
export const OUTLINE_MAX_TRIANGLES = 4000;
/** The box's 12 edges by corner index (corner k has x by bit 0, y by bit 1, z by bit 2, as `boundsCorners`). */
const BOX = [0, 1, 2, 3, 4, 5, 6, 7, 0, 2, 1, 3, 4, 6, 5, 7, 0, 4, 1, 5, 2, 6, 3, 7];

const cache = new WeakMap<Model, Vec3[]>();

export function modelOutline(m: Model): Vec3[] {
  const hit = cache.get(m);
  if (hit) return hit;
  const out = m.triangles.length / 3 > OUTLINE_MAX_TRIANGLES || m.points ? boxOutline(m) : featureEdges(m);
  cache.set(m, out);
  return out;
}

function boxOutline(m: Model): Vec3[] {
  const c = boundsCorners(m);
  return BOX.map((k) => c[k]!);
}

function featureEdges(m: Model): Vec3[] {
  const v = m.vertices,
    t = m.triangles;
  const p = (i: number): Vec3 => [v[3 * i]!, v[3 * i + 1]!, v[3 * i + 2]!];
  const normal = (k: number): Vec3 => {
    const [a, b, c] = [p(t[3 * k]!), p(t[3 * k + 1]!), p(t[3 * k + 2]!)];
    const u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]],
      w = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
    const n: Vec3 = [u[1]! * w[2]! - u[2]! * w[1]!, u[2]! * w[0]! - u[0]! * w[2]!, u[0]! * w[1]! - u[1]! * w[0]!];
    const l = Math.hypot(...n) || 1;
    return [n[0] / l, n[1] / l, n[2] / l];
  };
  // Each undirected edge with the triangles that share it.
  const edges = new Map<string, { a: number; b: number; tris: number[] }>();
  for (let k = 0; k < t.length / 3; k++)
    for (let e = 0; e < 3; e++) {
      const i = t[3 * k + e]!,
        j = t[3 * k + ((e + 1) % 3)]!;
      const key = i < j ? `${i},${j}` : `${j},${i}`;
      const entry = edges.get(key) ?? { a: i, b: j, tris: [] };
      entry.tris.push(k);
      edges.set(key, entry);
    }
  const out: Vec3[] = [];
  for (const { a, b, tris } of edges.values()) {
    const [n1, n2] = [tris[0]!, tris[1]];
    const keep =
      tris.length !== 2 ||
      n2 === undefined ||
      (() => {
        const x = normal(n1),
          y = normal(n2);
        return x[0] * y[0] + x[1] * y[1] + x[2] * y[2] < 0.9999;
      })();
    if (keep) out.push(p(a), p(b));
  }
  return out;
}
