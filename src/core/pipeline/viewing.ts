/**
 * Viewing: world → view (eye) space.
 *
 * The camera sits at the origin of view space looking down −z with +y up. R
 * holds the camera's x, y, z axes (in world coordinates) as its columns and t
 * is the camera position in world coordinates; then
 *
 *   M_world→view = [ Rᵀ  −Rᵀ t ]
 *                  [ 0ᵀ    1   ]
 *
 * the inverse of the camera's own placement [R t; 0ᵀ 1].
 */
import { cross, dot, fromRows, normalize, sub, type Mat4, type Vec3 } from '../math/mat4';

export interface LookAtParams {
  eye: Vec3;
  target: Vec3;
  up: Vec3;
}

/** The camera axes, each a unit vector in world coordinates: the columns of R. */
export interface CameraAxes {
  x: Vec3;
  y: Vec3;
  z: Vec3;
}

/**
 * The camera axes of lookAt(eye, target, up):
 *   z = normalize(eye − target)  (the camera looks down −z, so z points back at the viewer)
 *   x = normalize(up × z)
 *   y = z × x
 * Undefined when eye = target or up is parallel to the view direction
 * (`validateLookAt` rejects both first).
 */
export function cameraAxesLookAt(p: LookAtParams): CameraAxes {
  const z = normalize(sub(p.eye, p.target));
  const x = normalize(cross(p.up, z));
  const y = cross(z, x);
  return { x, y, z };
}

/** M_world→view = [Rᵀ −Rᵀt; 0ᵀ 1] from the camera axes (columns of R) and position t. */
export function viewFromWorldRT(R: CameraAxes, t: Vec3): Mat4 {
  const { x, y, z } = R;
  return fromRows([
    [x[0], x[1], x[2], -dot(x, t)],
    [y[0], y[1], y[2], -dot(y, t)],
    [z[0], z[1], z[2], -dot(z, t)],
    [0, 0, 0, 1],
  ]);
}

/** The camera's placement in the world, M_view→world = [R t; 0ᵀ 1]. */
export function worldFromViewRT(R: CameraAxes, t: Vec3): Mat4 {
  const { x, y, z } = R;
  return fromRows([
    [x[0], y[0], z[0], t[0]],
    [x[1], y[1], z[1], t[1]],
    [x[2], y[2], z[2], t[2]],
    [0, 0, 0, 1],
  ]);
}

/** M_world→view of lookAt(eye, target, up): R from `cameraAxesLookAt`, t = eye. */
export function viewFromWorldLookAt(p: LookAtParams): Mat4 {
  return viewFromWorldRT(cameraAxesLookAt(p), p.eye);
}
