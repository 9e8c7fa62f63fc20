/**
 * Depth along the view axis: z_ndc and window depth as functions of z_view
 * for the current projection and viewport (hyperbolic for perspective, linear
 * for orthographic), and the resolution of a depth buffer of b bits there.
 *
 * On the axis (x = y = 0) only rows 3 and 4 of M_projection matter:
 *   z_ndc(z) = (P₃₃ z + P₃₄) / (P₄₃ z + P₄₄)
 *   depth(z) = S₃₃ z_ndc(z) + S₃₄
 *   d depth / dz = S₃₃ (P₃₃ P₄₄ − P₄₃ P₃₄) / (P₄₃ z + P₄₄)²
 * A b-bit buffer stores depth in steps of 2⁻ᵇ, so two surfaces closer than
 * Δz = 2⁻ᵇ / |d depth / dz| along the axis get the same depth: z-fighting.
 */
import { at } from '../math/mat4';
import type { Pipeline } from '../pipeline/pipeline';
import { unprojectedCorners } from './volume';

export interface DepthSample {
  /** z in view space (negative in front of the camera). */
  zView: number;
  zNdc: number;
  /** Window depth, after M_viewport. */
  depth: number;
}

/** The view volume's depth extent as distances along −z: [nearest, farthest] of its corners. */
export function viewDepthExtent(pl: Pipeline): [number, number] {
  const d = unprojectedCorners(pl.viewFromClip, pl.depth.range).map((c) => -c[2]);
  return [Math.min(...d), Math.max(...d)];
}

/** z_ndc and window depth at a view-space z on the axis (null where w ≤ 0: behind the eye). */
export function depthAt(pl: Pipeline, zView: number): DepthSample | null {
  const P = pl.clipFromView,
    S = pl.screenFromNdc;
  const w = at(P, 3, 2) * zView + at(P, 3, 3);
  if (!(w > 0)) return null;
  const zNdc = (at(P, 2, 2) * zView + at(P, 2, 3)) / w;
  return { zView, zNdc, depth: at(S, 2, 2) * zNdc + at(S, 2, 3) };
}

/** Samples from the near to the far extent, evenly in z_view. */
export function depthCurve(pl: Pipeline, samples = 96): DepthSample[] {
  const [n, f] = viewDepthExtent(pl);
  const out: DepthSample[] = [];
  for (let i = 0; i <= samples; i++) {
    const s = depthAt(pl, -(n + ((f - n) * i) / samples));
    if (s) out.push(s);
  }
  return out;
}

/** Δz_view between two depths a b-bit buffer tells apart, at view-space z (Infinity where depth does not change). */
export function depthResolution(pl: Pipeline, zView: number, bits: number): number {
  const P = pl.clipFromView,
    S = pl.screenFromNdc;
  const den = at(P, 3, 2) * zView + at(P, 3, 3);
  const slope = (at(S, 2, 2) * (at(P, 2, 2) * at(P, 3, 3) - at(P, 3, 2) * at(P, 2, 3))) / (den * den);
  return Math.abs(slope) > 0 ? 2 ** -bits / Math.abs(slope) : Infinity;
}

/** The z-fighting demonstration's two surfaces are this fraction of their distance apart. */
export const ZFIGHT_SEPARATION = 1e-5;
