/**
 * The drag handles of the view volume, as geometry in view space, and what a
 * drag to a point does to the parameters. Pure: the render layer casts the
 * pointer's ray into view space, asks `dragHit` where it meets the handle's
 * line or plane, and `applyHandle` turns that point into new parameters.
 *
 *   perspective: near, far (along the view axis), fovy (the far face's top
 *                edge, in the plane x = 0), aspect (its right edge, in y = 0)
 *   orthographic: the six faces l, r, b, t, n, f, each along its own axis
 *   frustum: l, r, b, t (edges of the near face, along x or y), near, far
 */
import { cross, dot, type Vec3 } from '../math/mat4';
import type { FrustumBounds, PerspectiveParams, ProjectionParams } from '../pipeline/projection';

export type HandleId = 'near' | 'far' | 'fovy' | 'aspect' | 'left' | 'right' | 'bottom' | 'top';

/** How a handle moves: along a line through `point`, or within a plane through it. */
export interface Handle {
  id: HandleId;
  /** Where it is drawn, in view space. */
  point: Vec3;
  constraint: { kind: 'line'; dir: Vec3 } | { kind: 'plane'; normal: Vec3 };
  /** The symbol of the parameter it changes, for the label shown while dragging. */
  symbol: string;
}

const DEG = Math.PI / 180;
const X: Vec3 = [1, 0, 0],
  Y: Vec3 = [0, 1, 0],
  Z: Vec3 = [0, 0, 1];

export function handlesOf(q: ProjectionParams): Handle[] {
  if (q.kind === 'perspective') {
    const { fovyDeg, aspect, near, far } = q.perspective;
    const t = Math.tan((fovyDeg / 2) * DEG);
    return [
      { id: 'near', point: [0, 0, -near], constraint: { kind: 'line', dir: Z }, symbol: 'n' },
      { id: 'far', point: [0, 0, -far], constraint: { kind: 'line', dir: Z }, symbol: 'f' },
      { id: 'fovy', point: [0, far * t, -far], constraint: { kind: 'plane', normal: X }, symbol: 'θ_fovy' },
      { id: 'aspect', point: [far * t * aspect, 0, -far], constraint: { kind: 'plane', normal: Y }, symbol: 'a' },
    ];
  }
  const b = q.kind === 'orthographic' ? q.orthographic : q.frustum;
  const cx = (b.left + b.right) / 2,
    cy = (b.bottom + b.top) / 2;
  // Orthographic: the side faces' centres halfway in depth; frustum: the near face's edges.
  const z = q.kind === 'orthographic' ? -(b.near + b.far) / 2 : -b.near;
  return [
    { id: 'near', point: [0, 0, -b.near], constraint: { kind: 'line', dir: Z }, symbol: 'n' },
    { id: 'far', point: [0, 0, -b.far], constraint: { kind: 'line', dir: Z }, symbol: 'f' },
    { id: 'left', point: [b.left, cy, z], constraint: { kind: 'line', dir: X }, symbol: 'l' },
    { id: 'right', point: [b.right, cy, z], constraint: { kind: 'line', dir: X }, symbol: 'r' },
    { id: 'bottom', point: [cx, b.bottom, z], constraint: { kind: 'line', dir: Y }, symbol: 'b' },
    { id: 'top', point: [cx, b.top, z], constraint: { kind: 'line', dir: Y }, symbol: 't' },
  ];
}

/**
 * Where a ray (origin o, direction d, view space) meets a handle's
 * constraint: the closest point of the line to the ray, or the point where
 * it crosses the plane. Null when the ray runs parallel to it.
 */
export function dragHit(h: Handle, o: Vec3, d: Vec3): Vec3 | null {
  const p = h.point;
  if (h.constraint.kind === 'plane') {
    const n = h.constraint.normal;
    const denom = dot(n, d);
    if (Math.abs(denom) < 1e-9) return null;
    const s = dot(n, [p[0] - o[0], p[1] - o[1], p[2] - o[2]]) / denom;
    return [o[0] + s * d[0], o[1] + s * d[1], o[2] + s * d[2]];
  }
  // Closest point on the line p + u·e to the ray o + s·d.
  const e = h.constraint.dir;
  const w: Vec3 = [p[0] - o[0], p[1] - o[1], p[2] - o[2]];
  const a = dot(e, e),
    b = dot(e, d),
    c = dot(d, d),
    dd = dot(e, w),
    ee = dot(d, w);
  const denom = a * c - b * b;
  if (Math.abs(denom) < 1e-12 * a * c || length2(cross(e, d)) < 1e-18) return null;
  const u = (b * ee - c * dd) / denom;
  return [p[0] + u * e[0], p[1] + u * e[1], p[2] + u * e[2]];
}

function length2(v: Vec3): number {
  return dot(v, v);
}

/** The new parameters after dragging handle `id` to the view-space point `at`. */
export function applyHandle(q: ProjectionParams, id: HandleId, at: Vec3): ProjectionParams {
  if (q.kind === 'perspective') {
    const p: PerspectiveParams = { ...q.perspective };
    const depth = -at[2];
    if (id === 'near') p.near = depth;
    else if (id === 'far') p.far = depth;
    else if (id === 'fovy')
      p.fovyDeg = (2 * Math.atan2(Math.abs(at[1]), depth)) / DEG; // half the angle above the axis (errata 5)
    else if (id === 'aspect') p.aspect = Math.abs(at[0]) / (depth * Math.tan((p.fovyDeg / 2) * DEG));
    return { kind: 'perspective', perspective: p };
  }
  const b: FrustumBounds = { ...(q.kind === 'orthographic' ? q.orthographic : q.frustum) };
  if (id === 'near') b.near = -at[2];
  else if (id === 'far') b.far = -at[2];
  else if (id === 'left') b.left = at[0];
  else if (id === 'right') b.right = at[0];
  else if (id === 'bottom') b.bottom = at[1];
  else if (id === 'top') b.top = at[1];
  return q.kind === 'orthographic' ? { kind: 'orthographic', orthographic: b } : { kind: 'frustum', frustum: b };
}
