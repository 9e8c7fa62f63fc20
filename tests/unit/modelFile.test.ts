/**
 * Reading model files (OBJ by its own numbers, glTF and STL with three.js's loaders): the project's own small files
 * of each format (tests/fixtures, made by scripts/make-fixtures.mjs), and
 * files that are malformed, empty, truncated, oversized or of another type.
 */
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { readModelFile } from '../../src/render/modelFile/read';
import { FILE_LIMITS } from '../../src/render/modelFile/limits';

const fixture = (name: string) => {
  const b = readFileSync(`tests/fixtures/${name}`);
  return {
    name,
    size: b.byteLength,
    arrayBuffer: async () => b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength) as ArrayBuffer,
  };
};

describe('model files', () => {
  // (The .gltf's buffers are data: URLs, fetched by three.js's FileLoader with browser APIs: tests/browser/modelFile.spec.ts reads it.)
  for (const name of ['tetrahedron.obj', 'tetrahedron.stl', 'tetrahedron-ascii.stl', 'tetrahedron.glb']) {
    it(`reads ${name}: 4 faces, bounds x 0…4, y 0…2, z 0…1, scaled by 2/4 into [−1, 1]³`, async () => {
      const r = await readModelFile(fixture(name));
      if (!r.ok) throw new Error(r.message);
      expect(r.triangles).toBe(4);
      const { min, max } = r.fitted.bounds;
      [0, 0, 0].forEach((v, k) => {
        expect(min[k]).toBeCloseTo(v, 6);
      });
      [4, 2, 1].forEach((v, k) => {
        expect(max[k]).toBeCloseTo(v, 6);
      });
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
    [
      'truncated.stl',
      /“truncated\.stl” is truncated or damaged: its header promises 4 triangles \(284 bytes\), but the file has 150 bytes/,
    ],
    ['truncated.glb', /“truncated\.glb” is not a readable glTF file/],
    ['truncated.gltf', /“truncated\.gltf” is not a readable glTF file/],
    [
      'broken.obj',
      /“broken\.obj” is not a readable OBJ file: line 2: a vertex needs three finite coordinates \(“v 1 2”\)/,
    ],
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
    const r = await readModelFile({
      name: 'huge.stl',
      size: FILE_LIMITS.bytes + 1,
      arrayBuffer: async () => {
        read = true;
        return new ArrayBuffer(0);
      },
    });
    expect(r).toEqual({
      ok: false,
      message: '“huge.stl” is 104,857,601 bytes (100 MB): files up to 100 MB (104,857,600 bytes) can be read.',
    });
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
import { mergeEqualPositions } from '../../src/core/models/modelFromMesh';

describe('one vertex per distinct position (STL and OBJ list every corner on its own)', () => {
  it('two triangles with their six corners listed apart share two vertices (by hand)', () => {
    // (0,0,0) (1,0,0) (0,1,0) and (0,1,0) (1,0,0) (1,1,0), with −0 for one 0.
    const r = mergeEqualPositions(
      Float64Array.from([0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 1, -0, 1, 0, 0, 1, 1, 0]),
      Uint32Array.from([0, 1, 2, 3, 4, 5]),
    );
    expect(Array.from(r.positions)).toEqual([0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0]);
    expect(Array.from(r.triangles)).toEqual([0, 1, 2, 2, 1, 3]);
  });

  it('property: every corner keeps its position, the positions left are distinct, and none is lost', () => {
    const coord = fc.integer({ min: -3, max: 3 }).map((v) => v / 2); // few values: many equal positions
    fc.assert(
      fc.property(
        fc.array(fc.tuple(coord, coord, coord), { minLength: 3, maxLength: 60 }),
        fc.array(fc.nat(), { minLength: 3, maxLength: 90 }),
        (points, picks) => {
          const positions = Float64Array.from(points.flat());
          const triangles = Uint32Array.from(
            picks.slice(0, picks.length - (picks.length % 3)).map((k) => k % points.length),
          );
          const r = mergeEqualPositions(positions, triangles);
          for (let k = 0; k < triangles.length; k++)
            for (let c = 0; c < 3; c++)
              expect(r.positions[3 * r.triangles[k]! + c]).toBe(positions[3 * triangles[k]! + c]! + 0);
          // The reference: the distinct positions by their text (a Set).
          const distinct = new Set(points.map((p) => p.map((v) => v + 0).join(',')));
          expect(r.positions.length / 3).toBe(distinct.size);
        },
      ),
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

import { createRequire } from 'node:module';
import { parseObjIndexed } from '../../src/core/models/objMesh';

describe('an OBJ keeps the vertex numbers of its file', () => {
  /** The teapot package's mesh (792 positions, 529 of them distinct) written as an OBJ: v lines in order, f lines 1-based. */
  const teapot = createRequire(import.meta.url)('teapot') as { positions: number[][]; cells: number[][] };
  const obj = [
    '# the Utah teapot',
    ...teapot.positions.map((p) => `v ${p.join(' ')}`),
    ...teapot.cells.map((c) => `f ${c.map((k) => k + 1).join(' ')}`),
  ].join('\n');
  const file = (text: string, name = 'teapot.obj') => {
    const b = new TextEncoder().encode(text);
    return { name, size: b.byteLength, arrayBuffer: async () => b.buffer as ArrayBuffer };
  };

  it('the teapot’s OBJ has its 792 vertices, vertex k at its k + 1-th v line, and says so', async () => {
    const r = await readModelFile(file(obj));
    if (!r.ok) throw new Error(r.message);
    expect(r.vertices).toBe(792);
    expect(r.numbering).toBe('file');
    expect(r.fitted.model.objNumbering).toBe(true);
    expect(r.triangles).toBe(992);
    // Vertex 600 of the file, fitted by hand: centred on the middle of the bounds, scaled by 2 / the largest side.
    const lo = [0, 1, 2].map((k) => Math.min(...teapot.positions.map((p) => p[k]!)));
    const hi = [0, 1, 2].map((k) => Math.max(...teapot.positions.map((p) => p[k]!)));
    const s = 2 / Math.max(...[0, 1, 2].map((k) => hi[k]! - lo[k]!));
    const want = teapot.positions[600]!.map((v, k) => (v - (lo[k]! + hi[k]!) / 2) * s);
    const got = Array.from(r.fitted.model.vertices.subarray(1800, 1803));
    want.forEach((v, k) => {
      expect(got[k]).toBeCloseTo(v, 12);
    });
    // The same triangles as the file's faces.
    expect(Array.from(r.fitted.model.triangles.subarray(0, 3))).toEqual(teapot.cells[0]);
  });

  it('an STL is merged by position and says from how many corners; an indexed glTF keeps its list', async () => {
    const stl = await readModelFile(fixture('tetrahedron.stl'));
    expect(stl).toMatchObject({ ok: true, vertices: 4, numbering: 'merged', listed: 12 });
    const glb = await readModelFile(fixture('tetrahedron.glb'));
    expect(glb).toMatchObject({ ok: true, numbering: 'file' });
  });

  it('reads every form of a face corner, negative indices and polygons (by hand)', () => {
    const r = parseObjIndexed(
      [
        'v 0 0 0',
        'v 1 0 0',
        'v 1 1 0',
        'v 0 1 0',
        'vt 0 0',
        'vn 0 0 1',
        'f 1/1/1 2//1 3/1 4',
        'f -4 -3 -1',
        '# f 9 9 9',
        'l 1 2',
      ].join('\r\n'),
    );
    if ('problem' in r) throw new Error(r.problem);
    expect(Array.from(r.triangles)).toEqual([0, 1, 2, 0, 2, 3, 0, 1, 3]);
    expect(r.positions.length).toBe(12);
  });

  it('a face naming a vertex the file does not have is refused with its line', async () => {
    expect(parseObjIndexed('v 0 0 0\nv 1 0 0\nf 1 2 3')).toEqual({
      problem: 'line 3: the face names vertex 3, and the file has 2 so far',
    });
    expect(parseObjIndexed('v 0 0 0\nf 1 1')).toEqual({ problem: 'line 2: a face needs three corners or more' });
    const r = await readModelFile(file('v 0 0 0\nf 0 1 2', 'zero.obj'));
    expect(r).toEqual({
      ok: false,
      message: '“zero.obj” is not a readable OBJ file: line 2: the face names vertex 0, and the file has 1 so far.',
    });
  });
});
