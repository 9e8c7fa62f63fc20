/**
 * Viewport: NDC → screen (window) coordinates, as glViewport + glDepthRange.
 * The window origin is at the lower left, y up; x and y in pixels.
 *
 *   M_viewport = [ w_s/2  0      0            s_x + w_s/2 ]
 *                [ 0      h_s/2  0            s_y + h_s/2 ]
 *                [ 0      0      (f_s−n_s)/2  (f_s+n_s)/2 ]
 *                [ 0      0      0            1           ]
 *
 * It maps NDC (after the division), not clip space (errata 4). The depth
 * rows map z_ndc ∈ [−1, 1] to [n_s, f_s]; under the [0, 1] depth range
 * the z row is (f_s − n_s) z + n_s instead (as Direct3D / Vulkan do).
 *
 * In a window whose y runs the other way from NDC's (origin at the upper
 * left with NDC y up: Direct3D, Metal, WebGPU) the y row is negated:
 *   y_w = s_y + h_s/2 − (h_s/2) y_ndc,  s_y the viewport's top edge from the window's top.
 */
import { fromRows, type Mat4 } from '../math/mat4';
import type { DepthRange } from './projection';

/** The viewport in the handout's symbols s_x, s_y, w_s, h_s, n_s, f_s. */
export interface ViewportParams {
  /** s_x: left edge of the viewport, pixels from the window's left. */
  x: number;
  /**
   * s_y: bottom edge of the viewport, pixels from the window's bottom (top edge from the top, in a window with its
   * origin at the upper left).
   */
  y: number;
  /** w_s: width in pixels. */
  width: number;
  /** h_s: height in pixels. */
  height: number;
  /** n_s: window depth of the near plane (glDepthRange near, default 0). */
  near: number;
  /** f_s: window depth of the far plane (glDepthRange far, default 1). */
  far: number;
}

/** M_viewport for NDC depth range NO ([−1, 1]) or ZO ([0, 1]); `flipY` when the window's y runs against NDC's. */
export function screenFromNdc(v: ViewportParams, range: DepthRange, flipY = false): Mat4 {
  const [zs, zo] = range === 'NO' ? [(v.far - v.near) / 2, (v.far + v.near) / 2] : [v.far - v.near, v.near];
  return fromRows([
    [v.width / 2, 0, 0, v.x + v.width / 2],
    [0, flipY ? -v.height / 2 : v.height / 2, 0, v.y + v.height / 2],
    [0, 0, zs, zo],
    [0, 0, 0, 1],
  ]);
}
