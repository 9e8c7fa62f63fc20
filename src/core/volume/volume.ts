/**
 * The view volume as geometry, un-projected from the NDC cube through an
 * inverse matrix (as three.js's CameraHelper does), so it is right for any
 * projection matrix. Views draw exactly these corners and edges.
 */
import { transform, type Mat4 } from '../math/mat4';
import { ndcDepthInterval, type DepthRange } from '../pipeline/projection';

/** Corner k of the NDC box: bit 0 → x, bit 1 → y, bit 2 → z (0 = low end). */
export function ndcCorners(range: DepthRange): [number, number, number][] {
  const [z0, z1] = ndcDepthInterval(range);
  const out: [number, number, number][] = [];
  for (let k = 0; k < 8; k++) out.push([k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? z1 : z0]);
  return out;
}

/** The 12 edges of the box, as pairs of corner indices of `ndcCorners`. */
export const BOX_EDGES: readonly (readonly [number, number])[] = [
  [0, 1],
  [2, 3],
  [4, 5],
  [6, 7], // along x
  [0, 2],
  [1, 3],
  [4, 6],
  [5, 7], // along y
  [0, 4],
  [1, 5],
  [2, 6],
  [3, 7], // along z
];

/** The NDC box's corners taken through `spaceFromClip` (an inverse projection) and de-homogenised. */
export function unprojectedCorners(spaceFromClip: Mat4, range: DepthRange): [number, number, number][] {
  return ndcCorners(range).map(([x, y, z]) => {
    const [hx, hy, hz, hw] = transform(spaceFromClip, [x, y, z, 1]);
    return [hx / hw, hy / hw, hz / hw];
  });
}

/**
 * The view volume's corners in clip space (x, y, z, w): the view-space
 * corners taken by M_projection, so that −w ≤ x, y, z ≤ w holds on the box.
 */
export function clipVolumeCorners(
  clipFromView: Mat4,
  viewFromClip: Mat4,
  range: DepthRange,
): [number, number, number, number][] {
  return unprojectedCorners(viewFromClip, range).map(([x, y, z]) => transform(clipFromView, [x, y, z, 1]));
}

/** The range [w_min, w_max] of w over the view volume (n … f for perspective, 1 … 1 for orthographic). */
export function clipWRange(clipFromView: Mat4, viewFromClip: Mat4, range: DepthRange): [number, number] {
  const ws = clipVolumeCorners(clipFromView, viewFromClip, range).map((c) => c[3]);
  return [Math.min(...ws), Math.max(...ws)];
}
