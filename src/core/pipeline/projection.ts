/**
 * Projection: view → clip.  Every function here returns M_projection, named
 * `clipFromView` in code, for one depth convention, which its name says:
 *
 *   NO: z_ndc ∈ [−1, 1] (OpenGL / WebGL; gl-matrix `perspectiveNO`, `ortho`)
 *   ZO: z_ndc ∈ [0, 1]  (Direct3D, Vulkan, Metal, WebGPU; gl-matrix `perspectiveZO`, `orthoZO`)
 *
 * Distances n and f are positive distances along the view direction −z: the
 * near plane is z_view = −n, the far plane z_view = −f. Angles in degrees.
 */
import { fromRows, multiply, type Mat4 } from '../math/mat4';

export type DepthRange = 'NO' | 'ZO';

/** Depth convention: the NDC depth range and whether depth is reversed (near → 1, far → 0 under ZO). */
export interface DepthConvention {
  range: DepthRange;
  reversed: boolean;
}

/** A symmetric perspective frustum, in the handout's symbols θ_fovy, a, n, f. */
export interface PerspectiveParams {
  /** θ_fovy: the full vertical opening angle, between the top and bottom planes, in degrees. */
  fovyDeg: number;
  /** a: width / height of the near rectangle. */
  aspect: number;
  near: number;
  far: number;
}

/**
 * A box or frustum by its bounds: l, r, b, t are the sides of the near
 * rectangle (at z_view = −n), n and f the distances to the near and far planes.
 */
export interface FrustumBounds {
  left: number;
  right: number;
  bottom: number;
  top: number;
  near: number;
  far: number;
}

/** The NDC depth interval [z_min, z_max] of a range. */
export function ndcDepthInterval(range: DepthRange): [number, number] {
  return range === 'NO' ? [-1, 1] : [0, 1];
}

/**
 * Row 3 (A, B) of a perspective matrix, z_clip = A z + B w with w_clip = −z:
 *   NO: A = (n+f)/(n−f), B = 2nf/(n−f)   (z = −n ↦ z_ndc = −1, z = −f ↦ 1)
 *   ZO: A = f/(n−f),     B = nf/(n−f)    (z = −n ↦ 0,  z = −f ↦ 1)
 * and their limits for f = ∞ (an infinite far plane, as gl-matrix for far = Infinity):
 *   NO: A = −1, B = −2n        ZO: A = −1, B = −n
 */
function perspectiveDepthRow(n: number, f: number, range: DepthRange): [number, number] {
  if (f === Infinity) return range === 'NO' ? [-1, -2 * n] : [-1, -n];
  return range === 'NO' ? [(n + f) / (n - f), (2 * n * f) / (n - f)] : [f / (n - f), (n * f) / (n - f)];
}

/**
 * Row 3 (A, B) of an orthographic matrix, z_clip = A z + B (w = 1):
 *   NO: A = −2/(f−n), B = −(f+n)/(f−n)
 *   ZO: A = −1/(f−n), B = −n/(f−n)
 */
function orthographicDepthRow(n: number, f: number, range: DepthRange): [number, number] {
  return range === 'NO' ? [-2 / (f - n), -(f + n) / (f - n)] : [-1 / (f - n), -n / (f - n)];
}

/**
 * Symmetric perspective, d = 1 / tan(θ_fovy / 2):
 *   [ d/a  0  0  0 ]
 *   [ 0    d  0  0 ]
 *   [ 0    0  A  B ]
 *   [ 0    0  −1 0 ]
 * with (A, B) from `perspectiveDepthRow`. Row 2 holds d, not a (errata 1).
 */
function perspective(p: PerspectiveParams, range: DepthRange): Mat4 {
  const d = 1 / Math.tan((p.fovyDeg * Math.PI) / 360);
  const [A, B] = perspectiveDepthRow(p.near, p.far, range);
  return fromRows([
    [d / p.aspect, 0, 0, 0],
    [0, d, 0, 0],
    [0, 0, A, B],
    [0, 0, -1, 0],
  ]);
}

/**
 * General (possibly asymmetric) perspective frustum, as glFrustum:
 *   [ 2n/(r−l)  0         (r+l)/(r−l)  0 ]
 *   [ 0         2n/(t−b)  (t+b)/(t−b)  0 ]
 *   [ 0         0         A            B ]
 *   [ 0         0         −1           0 ]
 */
function frustum(b: FrustumBounds, range: DepthRange): Mat4 {
  const { left: l, right: r, bottom: bo, top: t, near: n, far: f } = b;
  const [A, B] = perspectiveDepthRow(n, f, range);
  return fromRows([
    [(2 * n) / (r - l), 0, (r + l) / (r - l), 0],
    [0, (2 * n) / (t - bo), (t + bo) / (t - bo), 0],
    [0, 0, A, B],
    [0, 0, -1, 0],
  ]);
}

/**
 * Orthographic box:
 *   [ 2/(r−l)  0        0  −(r+l)/(r−l) ]
 *   [ 0        2/(t−b)  0  −(t+b)/(t−b) ]
 *   [ 0        0        A   B           ]
 *   [ 0        0        0   1           ]
 * (1,1) is 2/(r−l), not 2n/(r−l) (errata 2).
 */
function orthographic(b: FrustumBounds, range: DepthRange): Mat4 {
  const { left: l, right: r, bottom: bo, top: t, near: n, far: f } = b;
  const [A, B] = orthographicDepthRow(n, f, range);
  return fromRows([
    [2 / (r - l), 0, 0, -(r + l) / (r - l)],
    [0, 2 / (t - bo), 0, -(t + bo) / (t - bo)],
    [0, 0, A, B],
    [0, 0, 0, 1],
  ]);
}

/** Perspective with z_ndc ∈ [−1, 1] (gl-matrix `perspectiveNO`, three.js WebGL). */
export const perspectiveNO = (p: PerspectiveParams): Mat4 => perspective(p, 'NO');
/** Perspective with z_ndc ∈ [0, 1] (gl-matrix `perspectiveZO`, three.js WebGPU). */
export const perspectiveZO = (p: PerspectiveParams): Mat4 => perspective(p, 'ZO');
/** General frustum with z_ndc ∈ [−1, 1] (gl-matrix `frustum`, glFrustum). */
export const frustumNO = (b: FrustumBounds): Mat4 => frustum(b, 'NO');
/** General frustum with z_ndc ∈ [0, 1] (three.js `makePerspective`, WebGPU). */
export const frustumZO = (b: FrustumBounds): Mat4 => frustum(b, 'ZO');
/** Orthographic with z_ndc ∈ [−1, 1] (gl-matrix `orthoNO`, glOrtho). */
export const orthographicNO = (b: FrustumBounds): Mat4 => orthographic(b, 'NO');
/** Orthographic with z_ndc ∈ [0, 1] (gl-matrix `orthoZO`). */
export const orthographicZO = (b: FrustumBounds): Mat4 => orthographic(b, 'ZO');

/**
 * The clip-space depth flip of reversed Z, applied after the projection:
 *   ZO: z' = w − z   (z_ndc' = 1 − z_ndc: near ↦ 1, far ↦ 0; three.js `reversedDepth`)
 *   NO: z' = −z      (z_ndc' = −z_ndc: near ↦ 1, far ↦ −1)
 */
export function reverseDepth(range: DepthRange): Mat4 {
  return fromRows([
    [1, 0, 0, 0],
    [0, 1, 0, 0],
    [0, 0, -1, range === 'ZO' ? 1 : 0],
    [0, 0, 0, 1],
  ]);
}

export type ProjectionKind = 'perspective' | 'orthographic' | 'frustum';

/** One projection: its kind and the parameters of that kind. */
export type ProjectionParams =
  | { kind: 'perspective'; perspective: PerspectiveParams }
  | { kind: 'orthographic'; orthographic: FrustumBounds }
  | { kind: 'frustum'; frustum: FrustumBounds };

/** What else a projection depends on: NDC y pointing down (Vulkan) and a far plane at infinity (see conventions.ts). */
export interface ProjectionConvention extends DepthConvention {
  ndcYDown?: boolean;
  infiniteFar?: boolean;
}

/** diag(1, −1, 1, 1): NDC y pointing down (Vulkan's projection, proj[1][1] *= −1). Its own inverse. */
export const FLIP_Y: Mat4 = fromRows([
  [1, 0, 0, 0],
  [0, -1, 0, 0],
  [0, 0, 1, 0],
  [0, 0, 0, 1],
]);

/**
 * M_projection of a kind and its parameters, under a convention: built for
 * its range (with f = ∞ for an infinite far plane: perspective and frustum
 * only), then reversed Z, then y flipped for NDC y down.
 */
export function clipFromViewOf(q: ProjectionParams, depth: ProjectionConvention): Mat4 {
  const zo = depth.range === 'ZO';
  const inf = depth.infiniteFar === true;
  const base =
    q.kind === 'perspective'
      ? (zo ? perspectiveZO : perspectiveNO)(inf ? { ...q.perspective, far: Infinity } : q.perspective)
      : q.kind === 'orthographic'
        ? (zo ? orthographicZO : orthographicNO)(q.orthographic)
        : (zo ? frustumZO : frustumNO)(inf ? { ...q.frustum, far: Infinity } : q.frustum);
  return withDepthConvention(base, depth);
}

/** Apply a convention to a projection built for its range: reversed Z pre-multiplies `reverseDepth`, NDC y down `FLIP_Y`. */
export function withDepthConvention(clipFromView: Mat4, depth: ProjectionConvention): Mat4 {
  const reversed = depth.reversed ? multiply(reverseDepth(depth.range), clipFromView) : clipFromView;
  return depth.ndcYDown ? multiply(FLIP_Y, reversed) : reversed;
}

/**
 * The conversion from clip coordinates of a convention to WebGL's own (NO,
 * not reversed, y up), so that the GPU clips and depth-tests what the
 * convention means and draws the image upright:
 *   z_gl = z (NO), −z (NO reversed), 2z − w (ZO), w − 2z (ZO reversed);  y_gl = −y for NDC y down.
 */
export function glClipFromClip(depth: ProjectionConvention): Mat4 {
  const [c, d] = depth.range === 'NO' ? (depth.reversed ? [-1, 0] : [1, 0]) : depth.reversed ? [-2, 1] : [2, -1];
  return fromRows([
    [1, 0, 0, 0],
    [0, depth.ndcYDown ? -1 : 1, 0, 0],
    [0, 0, c, d],
    [0, 0, 0, 1],
  ]);
}
