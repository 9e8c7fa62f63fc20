/**
 * Perspective division: clip → NDC.  (x, y, z)_ndc = (x, y, z)_clip / w_clip.
 * Not a matrix: the GPU does it automatically between the vertex and the
 * fragment shader. A point with w ≤ 0 lies behind the eye (or in its plane,
 * w = 0) and is clipped away before the division: it has no NDC.
 */
import type { Vec4 } from '../math/mat4';

export type DivisionResult =
  | { readonly kind: 'ndc'; readonly ndc: [number, number, number] }
  | { readonly kind: 'behind-eye'; readonly w: number };

/** NDC of a clip-space point, or 'behind-eye' when w ≤ 0 (never divided). */
export function ndcFromClip(clip: Vec4): DivisionResult {
  const [x, y, z, w] = clip;
  if (!(w > 0)) return { kind: 'behind-eye', w };
  return { kind: 'ndc', ndc: [x / w, y / w, z / w] };
}

/**
 * The division morph: a clip-space point shown at xyz / (1 − s + s·w), which
 * is its clip coordinates (x, y, z) at s = 0 and its NDC at s = 1. Null where
 * the denominator is not positive (a point behind the eye on its way to infinity).
 */
export function morphToNdc(clip: Vec4, s: number): [number, number, number] | null {
  const den = 1 - s + s * clip[3];
  if (!(den > 1e-9)) return null;
  return [clip[0] / den, clip[1] / den, clip[2] / den];
}
