import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { real } from './arbitraries';
import { PerspectiveCamera, Vector3 } from 'three';
import { FIT_MARGIN, fitPerspective } from '../../src/render/views/fitObserver';

/** Where three.js's own camera puts the points, in NDC (x, y), after it is placed as the fit says. */
function ndcOf(points: Vector3[], fov: number, aspect: number, direction: Vector3) {
  const f = fitPerspective(points, direction, new Vector3(0, 1, 0), fov, aspect);
  const cam = new PerspectiveCamera(fov, aspect, f.distance / 100, f.distance * 20);
  cam.position.copy(f.position);
  cam.lookAt(f.target);
  cam.updateMatrixWorld();
  return { f, ndc: points.map((p) => p.clone().project(cam)) };
}

describe('framing: the observer that sees every point with a margin', () => {
  it('a unit sphere’s box seen head-on: D from the hand calculation', () => {
    // Corners (±1, ±1, ±1), seen along +z, fov 60°, aspect 1: tanV = tan 30° · (1 − m). The nearest corners (z = +1)
    // bind: D = 1 + 1 / tanV.
    const pts = [-1, 1].flatMap((x) => [-1, 1].flatMap((y) => [-1, 1].map((z) => new Vector3(x, y, z))));
    const f = fitPerspective(pts, new Vector3(0, 0, 1), new Vector3(0, 1, 0), 60, 1);
    const tanV = Math.tan(Math.PI / 6) * (1 - FIT_MARGIN);
    expect(f.distance).toBeCloseTo(1 + 1 / tanV, 9);
    expect(f.target.toArray().map((v) => +v.toFixed(9) + 0)).toEqual([0, 0, 0]);
  });

  it('property: every point lies inside the picture with the margin, and the picture fills it in one direction (three.js projects)', () => {
    const pt = fc.tuple(real(-10, 10), real(-10, 10), real(-10, 10));
    const dir = fc.tuple(real(-1, 1), real(0.1, 1), real(-1, 1));
    fc.assert(
      fc.property(
        fc.array(pt, { minLength: 2, maxLength: 20 }),
        dir,
        real(20, 70),
        real(0.4, 3),
        (raw, d, fov, aspect) => {
          const points = raw.map(([x, y, z]) => new Vector3(x, y, z));
          const spread = Math.max(...points.map((p) => p.distanceTo(points[0]!)));
          fc.pre(spread > 0.5);
          // (An observer looking straight down has no "right" of its own: three.js and the fit pick different ones. The views never do.)
          fc.pre(Math.hypot(d[0], d[2]) > 0.2 * Math.hypot(...d));
          const { ndc } = ndcOf(points, fov, aspect, new Vector3(...d));
          const limit = 1 - FIT_MARGIN + 1e-6;
          for (const p of ndc) {
            expect(Math.abs(p.x)).toBeLessThanOrEqual(limit);
            expect(Math.abs(p.y)).toBeLessThanOrEqual(limit);
          }
          // Tight: the outermost point reaches the margin in x or in y.
          const reach = Math.max(...ndc.map((p) => Math.max(Math.abs(p.x), Math.abs(p.y))));
          expect(reach).toBeGreaterThan(0.8 * (1 - FIT_MARGIN));
        },
      ),
      { numRuns: 200 },
    );
  });

  it('centres the picture: its extreme points are as far from the left edge as from the right (within a few %)', () => {
    const pts = [new Vector3(0, 0, 0), new Vector3(4, 0, -6), new Vector3(-1, 2, 3), new Vector3(2, -1, 1)];
    const { ndc } = ndcOf(pts, 35, 1.5, new Vector3(1, 0.6, 0.35));
    const xs = ndc.map((p) => p.x),
      ys = ndc.map((p) => p.y);
    expect(Math.abs(Math.max(...xs) + Math.min(...xs))).toBeLessThan(0.05);
    expect(Math.abs(Math.max(...ys) + Math.min(...ys))).toBeLessThan(0.05);
  });
});
