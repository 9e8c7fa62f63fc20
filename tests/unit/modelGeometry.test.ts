/**
 * The model's geometry as the GPU gets it (src/render/modelCorners.ts,
 * src/render/primitives.ts): corners by hand, the bounding sphere against
 * three.js's own.
 */
import { describe, expect, it } from 'vitest';
import { BufferGeometry } from 'three';
import { cornersOf, useCorners } from '../../src/render/modelCorners';
import { modelGeometry } from '../../src/render/primitives';
import { checkerPlane, largeMesh, letterF, type Model } from '../../src/core/models/models';

// Two triangles sharing the edge 1–2 of the square (0,0,0) (2,0,0) (0,1,0) (2,1,0), red and green, with texture coordinates.
const square: Model = {
  id: 'file',
  title: 'square',
  vertices: Float64Array.from([0, 0, 0, 2, 0, 0, 0, 1, 0, 2, 1, 0]),
  triangles: Uint32Array.from([0, 1, 2, 2, 1, 3]),
  triangleColors: Float32Array.from([1, 0, 0, 0, 1, 0]),
  uvs: Float32Array.from([0, 0, 1, 0, 0, 1, 1, 1]),
  numbered: false,
};

describe('the corners the GPU draws', () => {
  it('one corner per triangle corner, with its triangle’s colour and its vertex’s texture coordinates (by hand)', () => {
    const c = cornersOf(square);
    expect(Array.from(c.position)).toEqual([0, 0, 0, 2, 0, 0, 0, 1, 0, 0, 1, 0, 2, 0, 0, 2, 1, 0]);
    expect(Array.from(c.faceColor)).toEqual([1, 0, 0, 1, 0, 0, 1, 0, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0]);
    expect(Array.from(c.uv!)).toEqual([0, 0, 1, 0, 0, 1, 0, 1, 1, 0, 1, 1]);
  });

  it('corners made elsewhere (the file worker) are the ones used', () => {
    const model = { ...square };
    const given = { position: new Float32Array(18).fill(7), faceColor: new Float32Array(18).fill(0.5) };
    useCorners(model, given);
    expect(cornersOf(model)).toBe(given);
    expect(modelGeometry(model).getAttribute('position').array).toBe(given.position);
  });

  it('the geometry’s bounding sphere has three.js’s centre and holds every corner (flat, textured and indexed models)', () => {
    for (const model of [letterF(), checkerPlane(), square, largeMesh()]) {
      const g = modelGeometry(model);
      const ours = g.boundingSphere!;
      const theirs = new BufferGeometry();
      theirs.setAttribute('position', g.getAttribute('position'));
      theirs.computeBoundingSphere();
      expect(ours.center.distanceTo(theirs.boundingSphere!.center), model.title).toBeLessThan(1e-6);
      expect(ours.radius, model.title).toBeGreaterThanOrEqual(theirs.boundingSphere!.radius - 1e-6);
      // No larger than the box's half diagonal, which three.js's own never exceeds either.
      expect(ours.radius, model.title).toBeLessThanOrEqual(theirs.boundingSphere!.radius * Math.sqrt(3) + 1e-6);
    }
  });
});
