/**
 * Clipping in homogeneous clip coordinates, before the division, as the GPU
 * does it: Sutherland–Hodgman against the planes of the view volume
 *
 *   −w ≤ x ≤ w,  −w ≤ y ≤ w,  −w ≤ z ≤ w   (NO; 0 ≤ z ≤ w under ZO)
 *
 * each written as a · (x, y, z, w) ≥ 0. A point is kept where every a · v ≥ 0;
 * an edge that crosses a plane is cut at t = d₀ / (d₀ − d₁), which is linear in
 * clip space — the division comes after, so no point with w ≤ 0 is ever divided.
 * A seventh plane w ≥ ε guards typed matrices whose volume reaches the eye.
 * The new vertex is then put exactly on the plane (`onPlane`): where the two
 * ends are huge (y = ±10²⁰ in a very flat volume, say), the blend's rounding
 * alone could leave it far outside, and its NDC beyond the GPU's floats.
 */
import type { Vec4 } from '../math/mat4';
import type { DepthRange } from '../pipeline/projection';

export type ClipPlaneId = 'left' | 'right' | 'bottom' | 'top' | 'near' | 'far' | 'w>0';

export interface ClipPlane {
  id: ClipPlaneId;
  /** The plane's coefficients a: a point v is inside when a · v ≥ 0. */
  a: Vec4;
  /** The inequality as a student reads it. */
  text: string;
}

/** Smallest w kept: the division by w must stay finite. */
export const MIN_W = 1e-9;

export function clipPlanes(range: DepthRange): ClipPlane[] {
  return [
    { id: 'left', a: [1, 0, 0, 1], text: '−w ≤ x' },
    { id: 'right', a: [-1, 0, 0, 1], text: 'x ≤ w' },
    { id: 'bottom', a: [0, 1, 0, 1], text: '−w ≤ y' },
    { id: 'top', a: [0, -1, 0, 1], text: 'y ≤ w' },
    range === 'NO' ? { id: 'near', a: [0, 0, 1, 1], text: '−w ≤ z' } : { id: 'near', a: [0, 0, 1, 0], text: '0 ≤ z' },
    { id: 'far', a: [0, 0, -1, 1], text: 'z ≤ w' },
    { id: 'w>0', a: [0, 0, 0, 1], text: 'w > 0' },
  ];
}

/** A vertex of a clipped polygon: an input vertex kept, or a new one made where an edge crosses a plane. */
export interface ClippedVertex {
  clip: [number, number, number, number];
  /** Index of the input vertex it is, or null for a new vertex. */
  source: number | null;
  /** For a new vertex: the plane that cut the edge, and where along the edge (t from its first end). */
  made?: { plane: ClipPlaneId; t: number };
  /**
   * The vertex as a blend of the input vertices (one weight each, summing to 1):
   * every attribute (colour, texture coordinates) is blended the same way,
   * linearly in clip space like the position, before the division.
   */
  weights: number[];
}

const dot = (a: Vec4, v: Vec4) => a[0] * v[0] + a[1] * v[1] + a[2] * v[2] + a[3] * v[3];

/**
 * v moved onto the plane a · v = offset along the plane's own axis (x for
 * −w ≤ x, w for w > 0): that coordinate solved from the other three,
 * v_k = (offset − Σ_{j≠k} a_j v_j) / a_k.
 */
function onPlane(a: Vec4, offset: number, v: [number, number, number, number]): [number, number, number, number] {
  const k = a[0] !== 0 ? 0 : a[1] !== 0 ? 1 : a[2] !== 0 ? 2 : 3;
  let rest = 0;
  for (let j = 0; j < 4; j++) if (j !== k) rest += a[j]! * v[j]!;
  v[k] = (offset - rest) / a[k]!;
  return v;
}

/** Signed distances a · v of a point to every plane (all ≥ 0 inside). */
export function insideAll(v: Vec4, range: DepthRange, eps = 0): boolean {
  return clipPlanes(range).every((p) => dot(p.a, v) - (p.id === 'w>0' ? MIN_W : 0) >= -eps);
}

/**
 * Clip a convex polygon (a triangle, say) given by its clip coordinates.
 * Returns the kept polygon in order; empty when nothing of it is visible.
 */
export function clipPolygon(polygon: readonly Vec4[], range: DepthRange): ClippedVertex[] {
  let poly: ClippedVertex[] = polygon.map((v, i) => ({
    clip: [v[0], v[1], v[2], v[3]],
    source: i,
    weights: polygon.map((_, j) => (j === i ? 1 : 0)),
  }));
  for (const plane of clipPlanes(range)) {
    if (poly.length === 0) break;
    const offset = plane.id === 'w>0' ? MIN_W : 0;
    const d = (v: ClippedVertex) => dot(plane.a, v.clip) - offset;
    const out: ClippedVertex[] = [];
    for (let k = 0; k < poly.length; k++) {
      const cur = poly[k]!,
        next = poly[(k + 1) % poly.length]!;
      const dc = d(cur),
        dn = d(next);
      if (dc >= 0) out.push(cur);
      if (dc >= 0 !== dn >= 0) {
        const t = dc / (dc - dn);
        const c = cur.clip,
          n = next.clip;
        out.push({
          clip: onPlane(plane.a, offset, [
            c[0] + t * (n[0] - c[0]),
            c[1] + t * (n[1] - c[1]),
            c[2] + t * (n[2] - c[2]),
            c[3] + t * (n[3] - c[3]),
          ]),
          source: null,
          made: { plane: plane.id, t },
          weights: cur.weights.map((w, j) => w + t * (next.weights[j]! - w)),
        });
      }
    }
    poly = out;
  }
  return poly;
}
