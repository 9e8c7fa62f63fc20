/**
 * The handout's errata as matrices and numbers, to show what each mistake
 * does (docs/pipeline.md, "The handout's errata"). Each function builds the wrong thing from
 * the right parameters; the tool never uses them for its own pipeline.
 */
import { toRows, transform, type Mat4, type Rows } from '../math/mat4';
import { orthographicNO, perspectiveNO, type FrustumBounds, type PerspectiveParams } from './projection';

/** Errata 1: the handout's perspective matrix, with a (the aspect) at (2,2) instead of d. */
export function handoutPerspective(p: PerspectiveParams): Rows {
  const r = toRows(perspectiveNO(p));
  r[1][1] = p.aspect;
  return r;
}

/** Errata 2: the handout's orthographic matrix, with 2n/(r−l) at (1,1) instead of 2/(r−l). */
export function handoutOrthographic(b: FrustumBounds): Rows {
  const r = toRows(orthographicNO(b));
  r[0][0] = (2 * b.near) / (b.right - b.left);
  return r;
}

/** Errata 5: θ_fovy taken as the half angle, d = 1/tan(θ) instead of 1/tan(θ/2): the view widens to 2θ. */
export function halfAnglePerspective(p: PerspectiveParams): Rows {
  const d = 1 / Math.tan((p.fovyDeg * Math.PI) / 180);
  const r = toRows(perspectiveNO(p));
  r[0][0] = d / p.aspect;
  r[1][1] = d;
  return r;
}

/** Errata 3: M p written as the handout does, a 4 × 4 array of terms a_ij p_j, instead of the 4-vector of their sums. */
export function handoutProductArray(m: Mat4, p: readonly [number, number, number]): number[][] {
  const v = [p[0], p[1], p[2], 1];
  return toRows(m).map((row) => row.map((a, j) => a * v[j]!));
}

/** Errata 4: the viewport applied to clip coordinates (no division) — where a point would land, in pixels. */
export function viewportOfClip(screenFromNdc: Mat4, clip: readonly [number, number, number, number]): [number, number] {
  const [x, y] = transform(screenFromNdc, [clip[0], clip[1], clip[2], 1]);
  return [x, y];
}
