/**
 * The model's geometry as the GPU gets it (src/render/modelCorners.ts,
 * src/render/primitives.ts): corners by hand, the bounding sphere against
 * three.js's own.
 */
import { describe, expect, it } from 'vitest';
import { type BufferAttribute, BufferGeometry, type InterleavedBufferAttribute } from 'three';
import { cornersOf, useCorners } from '../../src/render/modelCorners';
import { modelGeometry } from '../../src/render/primitives';
import { setGeometry } from '../../src/render/buffers';
import { setWideSegments, wideLines } from '../../src/render/wideLines';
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

describe('a drawn object’s buffers, rewritten in place (setGeometry)', () => {
  const drawn = () => ({ geometry: new BufferGeometry() });
  const attribute = (g: BufferGeometry, name: string) => g.getAttribute(name) as BufferAttribute;
  const values = (g: BufferGeometry, name: string) => Array.from(attribute(g, name).array);

  it('a first set makes a geometry that holds a copy of the values, the empty one disposed', () => {
    const d = drawn();
    const first = d.geometry;
    let disposed = 0;
    first.addEventListener('dispose', () => disposed++);
    const position = [0, 1, 2, 3, 4, 5];
    setGeometry(d, { position: [position, 3], color: [[1, 0, 0, 0, 1, 0], 3] });
    expect(d.geometry).not.toBe(first);
    expect(disposed).toBe(1);
    position[0] = 9; // (the caller's array is not the buffer)
    expect(values(d.geometry, 'position')).toEqual([0, 1, 2, 3, 4, 5]);
    expect(values(d.geometry, 'color')).toEqual([1, 0, 0, 0, 1, 0]);
  });

  it('values that fit are written into the same buffers: only the changed ones go up, only as far as they reach, and that many vertices are drawn', () => {
    const d = drawn();
    setGeometry(d, { position: [[0, 0, 0, 1, 1, 1, 2, 2, 2], 3], color: [[1, 0, 0, 1, 0, 0, 1, 0, 0], 3] });
    const g = d.geometry;
    const pos = attribute(g, 'position'),
      col = attribute(g, 'color');
    const [posVersion, colVersion] = [pos.version, col.version];
    // Two vertices now, of the three the buffers hold; the colours the same as the first two.
    setGeometry(d, { position: [[5, 5, 5, 6, 6, 6], 3], color: [[1, 0, 0, 1, 0, 0], 3] });
    expect(d.geometry).toBe(g);
    expect(g.getAttribute('position')).toBe(pos);
    expect(pos.version).toBe(posVersion + 1);
    expect(pos.updateRanges).toEqual([{ start: 0, count: 6 }]);
    expect(Array.from(pos.array).slice(0, 6)).toEqual([5, 5, 5, 6, 6, 6]);
    expect(col.version).toBe(colVersion); // unchanged: no upload
    expect(g.drawRange).toEqual({ start: 0, count: 2 });
    // Three again: the whole buffer goes up, and all three are drawn.
    setGeometry(d, { position: [[7, 7, 7, 8, 8, 8, 9, 9, 9], 3], color: [[0, 0, 1, 0, 0, 1, 0, 0, 1], 3] });
    expect(d.geometry).toBe(g);
    expect(pos.updateRanges).toEqual([]);
    expect(col.version).toBe(colVersion + 1);
    expect(Array.from(col.array)).toEqual([0, 0, 1, 0, 0, 1, 0, 0, 1]);
    expect(g.drawRange.count).toBe(3);
  });

  it('colours compared as the 32-bit floats the buffer holds: the same colour again is no upload', () => {
    const d = drawn();
    const grey = [0.1, 0.2, 0.3]; // (not exact in 32 bits)
    setGeometry(d, { position: [[0, 0, 0], 3], color: [grey, 3] });
    const col = attribute(d.geometry, 'color');
    const v = col.version;
    setGeometry(d, { position: [[1, 0, 0], 3], color: [[0.1, 0.2, 0.3], 3] });
    expect(col.version).toBe(v);
  });

  it('more vertices than the buffers hold, or other attributes, make a new geometry and dispose the old', () => {
    const d = drawn();
    setGeometry(d, { position: [[0, 0, 0], 3], uv: [[0, 0], 2] });
    const g = d.geometry;
    let disposed = 0;
    g.addEventListener('dispose', () => disposed++);
    setGeometry(d, { position: [[0, 0, 0, 1, 1, 1], 3], uv: [[0, 0, 1, 1], 2] });
    expect(d.geometry).not.toBe(g);
    expect(disposed).toBe(1);
    expect(d.geometry.drawRange).toEqual({ start: 0, count: 2 });
    const g2 = d.geometry;
    setGeometry(d, { position: [[0, 0, 0], 3], uv: undefined }); // (the uv gone)
    expect(d.geometry).not.toBe(g2);
    expect(d.geometry.getAttribute('uv')).toBeUndefined();
  });
});

describe('wide lines, rewritten in place (setWideSegments)', () => {
  it('fewer segments go into the same buffers and that many are drawn; more make a new geometry, the old disposed', () => {
    const lines = wideLines(3);
    const seg = (n: number) => Array.from({ length: 6 * n }, (_, i) => i);
    const red = (n: number) => Array.from({ length: 6 * n }, (_, i) => (i % 3 === 0 ? 1 : 0));
    setWideSegments(lines, 3, seg(2), red(2));
    const g = lines.geometry;
    expect(g.instanceCount).toBe(2);
    setWideSegments(
      lines,
      3,
      seg(1).map((x) => x + 10),
      red(1),
    );
    expect(lines.geometry).toBe(g);
    expect(g.instanceCount).toBe(1);
    const start = g.getAttribute('instanceStart') as InterleavedBufferAttribute;
    expect(Array.from(start.data.array).slice(0, 6)).toEqual([10, 11, 12, 13, 14, 15]);
    expect(start.data.updateRanges).toEqual([{ start: 0, count: 6 }]);
    let disposed = 0;
    g.addEventListener('dispose', () => disposed++);
    setWideSegments(lines, 3, seg(3), red(3));
    expect(lines.geometry).not.toBe(g);
    expect(disposed).toBe(1);
    expect(lines.geometry.instanceCount).toBe(3);
  });
});
