/**
 * Picking through the hierarchy of boxes (src/render/pickIndex.ts) finds the
 * same vertex as trying every vertex, with the views' projection done by
 * three.js itself (a camera, Vector4 · matrices) and the nearest vertex
 * found by a plain loop written here.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { real } from './arbitraries';
import { BufferAttribute, BufferGeometry, Matrix4, PerspectiveCamera, Vector4 } from 'three';
import { MeshBVH } from 'three-mesh-bvh';
import { largeMesh, sphere, uvSphere, type Model } from '../../src/core/models/models';
import { PICK_INDEX_MIN_TRIANGLES } from '../../src/render/pickIndexLoad';
import { pickIndexOf, pickThroughIndex } from '../../src/render/pickIndex';
import type { ScreenProjector } from '../../src/render/pickIndexLoad';

const W = 640,
  H = 480;

/** three.js's camera as a view: clip = P · V · p, w > 0 and depth inside [−1, 1], pixels from the top left. */
function cameraProjector(eye: [number, number, number]): ScreenProjector {
  const cam = new PerspectiveCamera(40, W / H, 0.05, 50);
  cam.position.set(...eye);
  cam.lookAt(0, 0, 0);
  cam.updateMatrixWorld(true);
  const pv = new Matrix4().multiplyMatrices(cam.projectionMatrix, cam.matrixWorldInverse);
  const h = new Vector4();
  return (x, y, z, out) => {
    h.set(x, y, z, 1).applyMatrix4(pv);
    if (!(h.w > 0) || h.z / h.w < -1 || h.z / h.w > 1) return false;
    out.x = ((h.x / h.w + 1) / 2) * W;
    out.y = ((1 - h.y / h.w) / 2) * H;
    return true;
  };
}

function everyVertex(m: Model, project: ScreenProjector, x: number, y: number, r: number): number | null {
  const at = { x: 0, y: 0 };
  let best: number | null = null,
    bestD = r * r;
  for (let i = 0; i < m.vertices.length / 3; i++) {
    if (!project(m.vertices[3 * i]!, m.vertices[3 * i + 1]!, m.vertices[3 * i + 2]!, at)) continue;
    const d = (at.x - x) ** 2 + (at.y - y) ** 2;
    if (d < bestD) [best, bestD] = [i, d];
  }
  return best;
}

function indexOf(m: Model) {
  const g = new BufferGeometry();
  g.setAttribute('position', new BufferAttribute(Float32Array.from(m.vertices), 3));
  g.setIndex(new BufferAttribute(m.triangles.slice(), 1));
  return { bvh: new MeshBVH(g, { targetLeafSize: 16 }), index: g.index!.array };
}

describe('picking through a hierarchy of boxes', () => {
  const mid = uvSphere('sphere', 'test sphere', 120, 160, true);
  const entry = indexOf(mid);
  const eye = fc.tuple(real(-6, 6), real(-6, 6), real(-6, 6));

  it('finds the vertex that trying every vertex finds, from any eye, at any pointer (eyes inside the sphere too)', () => {
    fc.assert(
      fc.property(
        eye.filter(([a, b, c]) => Math.hypot(a, b, c) > 0.3),
        real(0, W),
        real(0, H),
        fc.constantFrom(4, 16, 28),
        (e, x, y, r) => {
          const project = cameraProjector(e);
          expect(pickThroughIndex(entry, mid.vertices, project, x, y, r)).toBe(everyVertex(mid, project, x, y, r));
        },
      ),
      { numRuns: 300 },
    );
  });

  it('hits a vertex where the pointer is on it, and nothing far from the model', () => {
    const project = cameraProjector([0, 0, 4]);
    const at = { x: 0, y: 0 };
    project(mid.vertices[300]!, mid.vertices[301]!, mid.vertices[302]!, at);
    expect(pickThroughIndex(entry, mid.vertices, project, at.x, at.y, 16)).toBe(
      everyVertex(mid, project, at.x, at.y, 16),
    );
    expect(pickThroughIndex(entry, mid.vertices, project, at.x, at.y, 16)).not.toBeNull();
    expect(pickThroughIndex(entry, mid.vertices, project, 2, 2, 16)).toBeNull();
  });

  it('is kept for large models only: small ones, and points, pick with the loop', () => {
    expect(pickIndexOf(sphere())).toBeNull();
    expect(sphere().triangles.length / 3).toBeLessThanOrEqual(PICK_INDEX_MIN_TRIANGLES);
  });

  it('searches a small part of the million-triangle mesh', () => {
    const big = largeMesh();
    const e = indexOf(big);
    const project = cameraProjector([0.5, 1, 3]);
    let tested = 0;
    const counting: ScreenProjector = (x, y, z, out) => {
      tested++;
      return project(x, y, z, out);
    };
    const got = pickThroughIndex(e, big.vertices, counting, W / 2, H / 2, 16);
    expect(got).toBe(everyVertex(big, project, W / 2, H / 2, 16));
    expect(got).not.toBeNull();
    expect(tested).toBeLessThan(big.vertices.length / 3 / 50);
  }, 30_000);
});
