import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { real } from './arbitraries';
import { mat4 } from 'gl-matrix';
import { Euler, Matrix4, Quaternion, Vector3, WebGPUCoordinateSystem } from 'three';
import { fromRows, toRows } from '../../src/core/math/mat4';
import { classify } from '../../src/core/math/classify';
import {
  decomposeLookAt,
  decomposeProjection,
  decomposeTRS,
  decomposeViewport,
  nearestLookAt,
  nearestTRS,
} from '../../src/core/math/decompose';
import { withDepthConvention } from '../../src/core/pipeline/projection';
import { expectClose, out16 } from './helpers';

const DEG = Math.PI / 180;
const num = real;
const v3 = (min: number, max: number) => fc.tuple(num(min, max), num(min, max), num(min, max));
const scaleArb = fc.tuple(fc.oneof(num(0.1, 4), num(-4, -0.1)), num(0.1, 4), num(0.1, 4));

/** three.js compose with Euler XYZ: the reference for modeling matrices. */
function threeTRS(t: number[], r: number[], s: number[]): Matrix4 {
  return new Matrix4().compose(
    new Vector3(...t),
    new Quaternion().setFromEuler(new Euler(r[0]! * DEG, r[1]! * DEG, r[2]! * DEG, 'XYZ')),
    new Vector3(...s),
  );
}

describe('decomposeTRS', () => {
  it('recovers t, rotation and scale of any matrix without shear (round trip through three.js compose)', () => {
    fc.assert(
      fc.property(v3(-10, 10), v3(-179, 179), scaleArb, (t, r, s) => {
        const m = new Float64Array(threeTRS(t, r, s).elements);
        const d = decomposeTRS(m);
        expect(d).not.toBeNull();
        // Rebuilt by three.js from what we found: the same matrix.
        expectClose(threeTRS([...d!.translation], [...d!.rotationDeg], [...d!.scale]).elements, m, 1e-6);
        // three.js's own decompose agrees on translation and scale (it also puts a reflection into x).
        const pos = new Vector3(),
          q = new Quaternion(),
          sc = new Vector3();
        new Matrix4().fromArray(m).decompose(pos, q, sc);
        expectClose([...d!.translation], pos.toArray(), 1e-9);
        expectClose([...d!.scale], sc.toArray(), 1e-6);
      }),
      { numRuns: 300 },
    );
  });

  it('near gimbal lock and in it, the angles found rebuild the matrix to rounding (found by the property above)', () => {
    // θy = −90.0256°: |sin θy| = 0.9999999001, where three.js's Euler already takes gimbal lock and rebuilds to 10⁻⁶.
    const cases: [number[], number[], number[]][] = [
      [
        [-10, -10, -10],
        [0, -90.02562335319817, -179],
        [0.1, 0.1, 0.12812427189201117],
      ],
      [
        [1, 2, 3],
        [30, 90, 0],
        [1, 2, 3],
      ],
      [
        [0, 0, 0],
        [-45, -90, 20],
        [-1, 1, 1],
      ],
      [
        [0, 0, 0],
        [10, 89.9999, -30],
        [2, 2, 2],
      ],
    ];
    for (const [t, r, s] of cases) {
      const m = new Float64Array(threeTRS(t, r, s).elements);
      const d = decomposeTRS(m)!;
      expectClose(threeTRS([...d.translation], [...d.rotationDeg], [...d.scale]).elements, m, 1e-12);
    }
  });

  it('finds no TRS in a shear, nor in a zero scale, but a nearest TRS for the shear', () => {
    const shear = fromRows([
      [1, 0.5, 0, 1],
      [0, 1, 0, 2],
      [0, 0, 1, 3],
      [0, 0, 0, 1],
    ]);
    expect(decomposeTRS(shear)).toBeNull();
    const n = nearestTRS(shear)!;
    expect(n.translation).toEqual([1, 2, 3]);
    expect(decomposeTRS(threeTRSArray(n))).not.toBeNull();
    const flat = fromRows([
      [1, 0, 0, 0],
      [0, 0, 0, 0],
      [0, 0, 1, 0],
      [0, 0, 0, 1],
    ]);
    expect(decomposeTRS(flat)).toBeNull();
  });
});

function threeTRSArray(n: {
  translation: readonly number[];
  rotationDeg: readonly number[];
  scale: readonly number[];
}) {
  return new Float64Array(threeTRS([...n.translation], [...n.rotationDeg], [...n.scale]).elements);
}

describe('decomposeLookAt', () => {
  it('recovers eye, a target along the view direction and up from gl-matrix lookAt', () => {
    fc.assert(
      fc.property(v3(-20, 20), v3(-20, 20), (eye, target) => {
        const dist = Math.hypot(target[0] - eye[0], target[1] - eye[1], target[2] - eye[2]);
        fc.pre(dist > 0.01);
        fc.pre(Math.abs(target[1] - eye[1]) / dist < 0.99);
        const V = mat4.lookAt(out16(), eye, target, [0, 1, 0]) as Float64Array;
        const d = decomposeLookAt(V, dist)!;
        expect(d).not.toBeNull();
        expectClose([...d.eye], eye, 1e-6);
        expectClose([...d.target], target, 1e-6);
        expectClose(mat4.lookAt(out16(), d.eye, d.target, d.up), V, 1e-9);
      }),
      { numRuns: 300 },
    );
  });

  it('rejects a view matrix that is not rigid, and finds the nearest rigid one', () => {
    const V = mat4.lookAt(out16(), [3, 2, 5], [0, 0, 0], [0, 1, 0]) as Float64Array;
    const skewed = new Float64Array(V);
    skewed[4] = skewed[4]! + 0.3; // row 1, column 2: R is no longer orthonormal
    expect(decomposeLookAt(skewed, 6)).toBeNull();
    const n = nearestLookAt(skewed, 6)!;
    expect(decomposeLookAt(mat4.lookAt(out16(), n.eye, n.target, n.up) as Float64Array, 6)).not.toBeNull();
    expect(classify(skewed).orthonormal).toBe(false);
    expect(classify(V).orthonormal).toBe(true);
  });
});

describe('decomposeProjection', () => {
  const persp = fc.record({ fovyDeg: num(5, 170), aspect: num(0.2, 5), near: num(0.05, 5), far: num(6, 500) });
  const box = fc.record({
    left: num(-10, -0.5),
    right: num(0.5, 10),
    bottom: num(-10, -0.5),
    top: num(0.5, 10),
    near: num(0.05, 5),
    far: num(6, 500),
  });
  const conventions = [
    { range: 'NO', reversed: false },
    { range: 'ZO', reversed: false },
    { range: 'NO', reversed: true },
    { range: 'ZO', reversed: true },
  ] as const;

  it('reads θ_fovy, a, n, f back from gl-matrix perspectiveNO / perspectiveZO, in every depth convention', () => {
    fc.assert(
      fc.property(persp, fc.constantFrom(...conventions), (p, depth) => {
        const base = (depth.range === 'NO' ? mat4.perspectiveNO : mat4.perspectiveZO)(
          out16(),
          p.fovyDeg * DEG,
          p.aspect,
          p.near,
          p.far,
        ) as Float64Array;
        const d = decomposeProjection(withDepthConvention(base, depth), depth);
        expect(d?.kind).toBe('perspective');
        if (d?.kind !== 'perspective') return;
        expectClose(
          [d.perspective.fovyDeg, d.perspective.aspect, d.perspective.near, d.perspective.far],
          [p.fovyDeg, p.aspect, p.near, p.far],
          1e-6,
        );
      }),
      { numRuns: 300 },
    );
  });

  it('reads l, r, b, t, n, f back from gl-matrix frustum and three.js makePerspective (WebGPU)', () => {
    fc.assert(
      fc.property(box, (b) => {
        fc.pre(Math.abs(b.right + b.left) > 1e-3 || Math.abs(b.top + b.bottom) > 1e-3); // asymmetric
        const no = decomposeProjection(
          mat4.frustum(out16(), b.left, b.right, b.bottom, b.top, b.near, b.far) as Float64Array,
          { range: 'NO', reversed: false },
        );
        expect(no?.kind).toBe('frustum');
        if (no?.kind === 'frustum') expectClose(Object.values(no.frustum), Object.values(b), 1e-6);
        const gpu = new Matrix4().makePerspective(
          b.left,
          b.right,
          b.top,
          b.bottom,
          b.near,
          b.far,
          WebGPUCoordinateSystem,
        );
        const zo = decomposeProjection(new Float64Array(gpu.elements), { range: 'ZO', reversed: false });
        if (zo?.kind === 'frustum') expectClose(Object.values(zo.frustum), Object.values(b), 1e-6);
        else throw new Error('no frustum found');
      }),
      { numRuns: 300 },
    );
  });

  it('reads the box back from gl-matrix orthoNO / orthoZO', () => {
    fc.assert(
      fc.property(box, fc.constantFrom(...conventions), (b, depth) => {
        const base = (depth.range === 'NO' ? mat4.orthoNO : mat4.orthoZO)(
          out16(),
          b.left,
          b.right,
          b.bottom,
          b.top,
          b.near,
          b.far,
        ) as Float64Array;
        const d = decomposeProjection(withDepthConvention(base, depth), depth);
        expect(d?.kind).toBe('orthographic');
        if (d?.kind === 'orthographic') expectClose(Object.values(d.orthographic), Object.values(b), 1e-6);
      }),
      { numRuns: 300 },
    );
  });

  it('an oblique projection has no parameters', () => {
    const P = mat4.perspectiveNO(out16(), 60 * DEG, 1.5, 0.5, 20) as Float64Array;
    P[4] = 0.3; // row 1, column 2: x now depends on y
    expect(decomposeProjection(P, { range: 'NO', reversed: false })).toBeNull();
    expect(classify(P).kind).toBe('projective');
  });
});

describe('decomposeViewport', () => {
  it('reads s_x, s_y, w_s, h_s, n_s, f_s back from the viewport matrix (hand-built), and rejects a shear', () => {
    // Hand-built glViewport(100, 50, 640, 480) + glDepthRange(0.1, 0.9) under NO.
    const S = fromRows([
      [320, 0, 0, 420],
      [0, 240, 0, 290],
      [0, 0, 0.4, 0.5],
      [0, 0, 0, 1],
    ]);
    const no = decomposeViewport(S, 'NO')!;
    expectClose([no.x, no.y, no.width, no.height, no.near, no.far], [100, 50, 640, 480, 0.1, 0.9], 1e-12);
    const zo = fromRows([
      [320, 0, 0, 420],
      [0, 240, 0, 290],
      [0, 0, 0.8, 0.1],
      [0, 0, 0, 1],
    ]);
    const d = decomposeViewport(zo, 'ZO')!;
    expectClose([d.near, d.far], [0.1, 0.9], 1e-12);
    const sheared = fromRows([
      [320, 5, 0, 420],
      [0, 240, 0, 290],
      [0, 0, 0.5, 0.5],
      [0, 0, 0, 1],
    ]);
    expect(decomposeViewport(sheared, 'NO')).toBeNull();
  });
});

describe('classify', () => {
  const rows = (m: Float64Array) => toRows(m);
  it('names rigid, similarity, scaling, shear, singular, reflection and projective matrices', () => {
    const rigid = mat4.fromRotationTranslation(
      out16(),
      [0.2, 0.3, 0.1, Math.sqrt(1 - 0.14)],
      [1, 2, 3],
    ) as Float64Array;
    expect(classify(rigid)).toMatchObject({ kind: 'rigid', reflection: false, orthonormal: true });
    const similarity = mat4.scale(out16(), rigid, [2, 2, 2]) as Float64Array;
    expect(classify(similarity).kind).toBe('similarity');
    const scaling = mat4.fromScaling(out16(), [1, 2, 3]) as Float64Array;
    expect(classify(scaling).kind).toBe('scaling');
    const shear = fromRows([
      [1, 0.5, 0, 0],
      [0, 1, 0, 0],
      [0, 0, 1, 0],
      [0, 0, 0, 1],
    ]);
    expect(classify(shear).kind).toBe('shear');
    const flat = mat4.fromScaling(out16(), [1, 0, 1]) as Float64Array;
    expect(classify(flat).kind).toBe('singular');
    const mirror = mat4.fromScaling(out16(), [1, 1, -1]) as Float64Array;
    expect(classify(mirror)).toMatchObject({ kind: 'rigid', reflection: true });
    expect(classify(mirror).summary).toMatch(/front faces become back faces/);
    const persp = mat4.perspectiveNO(out16(), 1, 1.5, 0.5, 20) as Float64Array;
    expect(classify(persp).kind).toBe('projective');
    expect(rows(persp)[3]).toEqual([0, 0, -1, 0]);
  });
});
