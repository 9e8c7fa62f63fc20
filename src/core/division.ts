/**
 * Perspective division: clip → NDC.  (x, y, z)_ndc = (x, y, z)_clip / w_clip.
 * Not a matrix: the GPU does it automatically between the vertex and the
 * fragment shader. A point with w ≤ 0 lies behind the eye (or in its plane,
 * w = 0) and is clipped away before the division: it has no NDC.
 */
import type { Vec4 } from './mat4';

export type DivisionResult =
  | { readonly kind: 'ndc'; readonly ndc: [number, number, number] }
  | { readonly kind: 'behind-eye'; readonly w: number };

/** NDC of a clip-space point, or 'behind-eye' when w ≤ 0 (never divided). */
export function ndcFromClip(clip: Vec4): DivisionResult {
  const [x, y, z, w] = clip;
  if (!(w > 0)) return { kind: 'behind-eye', w };
  return { kind: 'ndc', ndc: [x / w, y / w, z / w] };
}
