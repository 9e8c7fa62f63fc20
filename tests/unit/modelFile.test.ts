/**
 * Reading model files with three.js's loaders: the project's own small files
 * of each format (tests/fixtures, made by scripts/make-fixtures.mjs), and
 * files that are malformed, empty, truncated, oversized or of another type.
 */
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { FILE_LIMITS, readModelFile } from '../../src/render/modelFile';

const fixture = (name: string) => {
  const b = readFileSync(`tests/fixtures/${name}`);
  return { name, size: b.byteLength, arrayBuffer: async () => b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength) as ArrayBuffer };
};

describe('model files', () => {
  // (The .gltf's buffers are data: URLs, fetched by three.js's FileLoader with browser APIs: tests/browser/modelFile.spec.ts reads it.)
  for (const name of ['tetrahedron.obj', 'tetrahedron.stl', 'tetrahedron-ascii.stl', 'tetrahedron.glb']) {
    it(`reads ${name}: 4 faces, bounds x 0…4, y 0…2, z 0…1, scaled by 2/4 into [−1, 1]³`, async () => {
      const r = await readModelFile(fixture(name));
      if (!r.ok) throw new Error(r.message);
      expect(r.triangles).toBe(4);
      const { min, max } = r.fitted.bounds;
      [0, 0, 0].forEach((v, k) => expect(min[k]).toBeCloseTo(v, 6));
      [4, 2, 1].forEach((v, k) => expect(max[k]).toBeCloseTo(v, 6));
      expect(r.fitted.scale).toBeCloseTo(0.5, 6);
      expect(r.fitted.center.map((c) => +c.toFixed(6))).toEqual([2, 1, 0.5]);
      // The long edge along x spans −1…1 after fitting.
      const xs = Array.from(r.fitted.model.vertices).filter((_, i) => i % 3 === 0);
      expect(Math.min(...xs)).toBeCloseTo(-1, 6);
      expect(Math.max(...xs)).toBeCloseTo(1, 6);
    });
  }

  const bad: [string, RegExp][] = [
    ['empty.obj', /“empty\.obj” is empty \(0 bytes\)/],
    ['notes.txt', /“notes\.txt” is a \.txt file: the visualizer reads OBJ/],
    ['picture.png', /“picture\.png” is a \.png file/],
    ['truncated.stl', /“truncated\.stl” is truncated or damaged: its header promises 4 triangles \(284 bytes\), but the file has 150 bytes/],
    ['truncated.glb', /“truncated\.glb” is not a readable glTF file/],
    ['truncated.gltf', /“truncated\.gltf” is not a readable glTF file/],
    ['broken.obj', /“broken\.obj” has vertex coordinates that are not finite numbers/],
    ['lines-only.obj', /“lines-only\.obj” has no triangles/],
  ];
  for (const [name, message] of bad) {
    it(`refuses ${name} with a message naming it`, async () => {
      const r = await readModelFile(fixture(name));
      expect(r.ok).toBe(false);
      if (!r.ok) expect(r.message).toMatch(message);
    });
  }

  it('refuses a file over the size limit before reading it', async () => {
    let read = false;
    const r = await readModelFile({ name: 'huge.stl', size: FILE_LIMITS.bytes + 1, arrayBuffer: async () => ((read = true), new ArrayBuffer(0)) });
    expect(r).toEqual({ ok: false, message: '“huge.stl” is 104,857,601 bytes (100 MB): files up to 100 MB (104,857,600 bytes) can be read.' });
    expect(read).toBe(false);
  });

  it('refuses more triangles than the limit', async () => {
    // A binary STL whose header and size agree on 2,000,001 triangles (zeros: degenerate, but triangles).
    const n = FILE_LIMITS.triangles + 1;
    const buf = new ArrayBuffer(84 + 50 * n);
    new DataView(buf).setUint32(80, n, true);
    const r = await readModelFile({ name: 'many.stl', size: buf.byteLength, arrayBuffer: async () => buf });
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.message).toBe('“many.stl” has 2,000,001 triangles: up to 2,000,000 can be shown.');
  }, 30_000);
});

import fc from 'fast-check';
import { mergeEqualPositions } from '../../src/core/modelFromMesh';

describe('one vertex per distinct position (STL and OBJ list every corner on its own)', () => {
  it('two triangles with their six corners listed apart share two vertices (by hand)', () => {
    // (0,0,0) (1,0,0) (0,1,0) and (0,1,0) (1,0,0) (1,1,0), with −0 for one 0.
    const r = mergeEqualPositions(Float64Array.from([0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 1, -0, 1, 0, 0, 1, 1, 0]), Uint32Array.from([0, 1, 2, 3, 4, 5]));
    expect(Array.from(r.positions)).toEqual([0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0]);
    expect(Array.from(r.triangles)).toEqual([0, 1, 2, 2, 1, 3]);
  });

  it('property: every corner keeps its position, the positions left are distinct, and none is lost', () => {
    const coord = fc.integer({ min: -3, max: 3 }).map((v) => v / 2); // few values: many equal positions
    fc.assert(
      fc.property(fc.array(fc.tuple(coord, coord, coord), { minLength: 3, maxLength: 60 }), fc.array(fc.nat(), { minLength: 3, maxLength: 90 }), (points, picks) => {
        const positions = Float64Array.from(points.flat());
        const triangles = Uint32Array.from(picks.slice(0, picks.length - (picks.length % 3)).map((k) => k % points.length));
        const r = mergeEqualPositions(positions, triangles);
        for (let k = 0; k < triangles.length; k++)
          for (let c = 0; c < 3; c++) expect(r.positions[3 * r.triangles[k]! + c]).toBe(positions[3 * triangles[k]! + c]! + 0);
        // The reference: the distinct positions by their text (a Set).
        const distinct = new Set(points.map((p) => p.map((v) => v + 0).join(',')));
        expect(r.positions.length / 3).toBe(distinct.size);
      }),
      { numRuns: 500 },
    );
  });

  it('a file’s tetrahedron has 4 vertices in every format', async () => {
    for (const name of ['tetrahedron.obj', 'tetrahedron.stl', 'tetrahedron-ascii.stl', 'tetrahedron.glb']) {
      const r = await readModelFile(fixture(name));
      if (!r.ok) throw new Error(r.message);
      expect(r.vertices, name).toBe(4);
    }
  });
});
