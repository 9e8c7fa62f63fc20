import { describe, expect, it } from 'vitest';
import { applyHandle, dragHit, handlesOf } from '../../src/core/volume/handles';
import type { ProjectionParams } from '../../src/core/pipeline/projection';

const persp: ProjectionParams = { kind: 'perspective', perspective: { fovyDeg: 60, aspect: 1.5, near: 1, far: 10 } };
const ortho: ProjectionParams = {
  kind: 'orthographic',
  orthographic: { left: -3, right: 3, bottom: -2, top: 2, near: 1, far: 9 },
};

describe('view-volume handles', () => {
  it('sit on the volume: the fovy handle on the far face’s top edge, the aspect handle on its right edge', () => {
    const h = Object.fromEntries(handlesOf(persp).map((x) => [x.id, x.point]));
    // Hand calculation: far = 10, tan 30° = 0.57735: top edge at y = 5.7735, right edge at x = 1.5 · 5.7735 = 8.6603.
    expect(h.far).toEqual([0, 0, -10]);
    expect(h.fovy![1]).toBeCloseTo(5.7735, 4);
    expect(h.aspect![0]).toBeCloseTo(8.6603, 4);
  });

  it('a ray meets the near handle’s line (the view axis) at its closest point', () => {
    const near = handlesOf(persp).find((x) => x.id === 'near')!;
    // A ray from (5, 0, −4) straight along −x passes the axis at z = −4: n becomes 4.
    const hit = dragHit(near, [5, 0, -4], [-1, 0, 0])!;
    expect(hit.map((c) => c + 0)).toEqual([0, 0, -4]);
    expect(applyHandle(persp, 'near', hit)).toEqual({
      kind: 'perspective',
      perspective: { fovyDeg: 60, aspect: 1.5, near: 4, far: 10 },
    });
  });

  it('dragging the top edge to (0, 10, −10) opens θ_fovy to 90° (tan 45° = 1)', () => {
    const fovy = handlesOf(persp).find((x) => x.id === 'fovy')!;
    const hit = dragHit(fovy, [5, 10, -10], [-1, 0, 0])!; // crosses the plane x = 0 at (0, 10, −10)
    const q = applyHandle(persp, 'fovy', hit);
    expect(q.kind === 'perspective' && q.perspective.fovyDeg).toBeCloseTo(90, 12);
  });

  it('dragging the right edge to x = 2 · tan 30° · 10 sets a = 2', () => {
    const hit: [number, number, number] = [2 * Math.tan(Math.PI / 6) * 10, 0, -10];
    const q = applyHandle(persp, 'aspect', hit);
    expect(q.kind === 'perspective' && q.perspective.aspect).toBeCloseTo(2, 12);
  });

  it('the orthographic box has six face handles, each moving its own bound', () => {
    const ids = handlesOf(ortho)
      .map((x) => x.id)
      .sort();
    expect(ids).toEqual(['bottom', 'far', 'left', 'near', 'right', 'top']);
    const right = handlesOf(ortho).find((x) => x.id === 'right')!;
    const hit = dragHit(right, [4, 5, -5], [0, -1, 0])!;
    expect(hit[0]).toBeCloseTo(4, 12);
    const q = applyHandle(ortho, 'right', hit);
    expect(q.kind === 'orthographic' && q.orthographic.right).toBeCloseTo(4, 12);
  });

  it('a ray parallel to the constraint gives no hit', () => {
    const near = handlesOf(persp).find((x) => x.id === 'near')!;
    expect(dragHit(near, [1, 1, 0], [0, 0, -1])).toBeNull();
  });
});
