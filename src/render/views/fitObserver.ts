/**
 * Framing: where an observer stands to see a view's points whole, with a
 * margin, its picture centred. Used when a view is reset and when its
 * content changes size.
 */
import { Vector3 } from 'three';
import { sphereOf, toP3 } from '../primitives';

/** Half the size of the picture kept free on each side when the observer frames its points. */
export const FIT_MARGIN = 0.08;

/**
 * The nearest observer, looking from `direction` (towards the points) with
 * vertical field `fovDeg` and width / height `aspect`, that sees every point
 * with a margin. In the observer's frame (right r, up u, back d = direction),
 * a point at (x, y, z) from the target is in sight at distance D when
 * |x| ≤ tanH · (D − z) and |y| ≤ tanV · (D − z), tanV = tan(fov / 2) · (1 − margin)
 * and tanH = tanV · aspect: so D = max over the points of z + max(|x| / tanH, |y| / tanV).
 * The target is then moved across so that the points' picture is centred, and D found again.
 */
export function fitPerspective(
  points: readonly Vector3[],
  direction: Vector3,
  up: Vector3,
  fovDeg: number,
  aspect: number,
  margin = FIT_MARGIN,
): { position: Vector3; target: Vector3; distance: number } {
  const d = direction.clone().normalize();
  const r = new Vector3().crossVectors(up, d);
  if (r.lengthSq() < 1e-12) r.set(1, 0, 0);
  r.normalize();
  const u = new Vector3().crossVectors(d, r);
  const c = new Vector3(...sphereOf(points.map(toP3)).center);
  const local = points.map((p) => {
    const q = p.clone().sub(c);
    return [q.dot(r), q.dot(u), q.dot(d)] as const;
  });
  const tanV = Math.tan((fovDeg * Math.PI) / 360) * (1 - margin);
  const tanH = tanV * Math.max(1e-3, aspect);
  let sx = 0,
    sy = 0,
    D = 0;
  const distance = () =>
    Math.max(1e-6, ...local.map(([x, y, z]) => z + Math.max(Math.abs(x - sx) / tanH, Math.abs(y - sy) / tanV)));
  for (let k = 0; k < 4; k++) {
    D = distance();
    // Where the points' picture lies, in units of the distance: centre it.
    let x0 = Infinity,
      x1 = -Infinity,
      y0 = Infinity,
      y1 = -Infinity;
    for (const [x, y, z] of local) {
      const w = Math.max(1e-9, D - z);
      x0 = Math.min(x0, (x - sx) / w);
      x1 = Math.max(x1, (x - sx) / w);
      y0 = Math.min(y0, (y - sy) / w);
      y1 = Math.max(y1, (y - sy) / w);
    }
    sx += ((x0 + x1) / 2) * D;
    sy += ((y0 + y1) / 2) * D;
  }
  D = distance();
  const target = c.clone().addScaledVector(r, sx).addScaledVector(u, sy);
  return { position: target.clone().addScaledVector(d, D), target, distance: D };
}
