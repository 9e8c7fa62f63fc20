import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { real } from './arbitraries';
import { mat4, vec3 } from 'gl-matrix';
import { Euler, Matrix4, Quaternion, Vector3 } from 'three';
import { worldFromObjectSteps, type ModelingStep } from '../../src/core/pipeline/modeling';
import {
  STEP_PRESETS,
  axisAngleOf,
  eulerOrderOfSteps,
  mergeRotations,
  partialProducts,
  shownPartials,
  stepsAt,
} from '../../src/core/pipeline/stepReadings';
import { transform } from '../../src/core/math/mat4';
import { validateSteps, type Problem } from '../../src/core/pipeline/validate';
import { createStore } from '../../src/state/store';
import { applyLink, decodeQuery, encodeQuery, readSteps, writeSteps } from '../../src/state/url';
import { expectClose, out16 } from './helpers';
import { glMatrixProduct as glProduct } from '../browser/reference';

const DEG = Math.PI / 180;
const coord = real(-5, 5);
const v3 = fc.tuple(coord, coord, coord);
const angle = real(-360, 360);
const axis = fc.oneof(
  fc.constantFrom('x' as const, 'y' as const, 'z' as const),
  v3.filter((a) => Math.hypot(...a) > 0.1),
);
const row = fc.tuple(coord, coord, coord, coord);
const step: fc.Arbitrary<ModelingStep> = fc.oneof(
  fc.record({ kind: fc.constant('translate' as const), by: v3 }),
  fc.record({ kind: fc.constant('rotate' as const), axis, deg: angle }),
  fc.record({ kind: fc.constant('scale' as const), by: v3 }),
  fc.record({
    kind: fc.constant('matrix' as const),
    rows: fc.tuple(row, row, row).map(([a, b, c]) => [a, b, c, [0, 0, 0, 1]] as ModelingStep & never),
  }),
);
const steps = fc.array(
  fc.tuple(step, fc.boolean()).map(([s, on]) => (on ? s : { ...s, on: false })),
  { maxLength: 8 },
);

const glMatrixProduct = (list: readonly ModelingStep[]) => glProduct(list);

describe('M_object→world = S₁ · S₂ · … · Sₖ', () => {
  it('any steps, in any order, some off: the product gl-matrix makes calling translate / rotate / scale / multiply in written order', () => {
    fc.assert(
      fc.property(steps, (list) => {
        expectClose(worldFromObjectSteps(list), glMatrixProduct(list), 1e-9);
      }),
    );
  });

  it('the order matters: T · R and R · T put a point in different places (hand calculation)', () => {
    const T: ModelingStep = { kind: 'translate', by: [1, 0, 0] };
    const R: ModelingStep = { kind: 'rotate', axis: 'z', deg: 90 };
    // T · Rz(90°) p: the rotation acts first, (1, 0, 0) → (0, 1, 0), then the move → (1, 1, 0).
    const tr = transform(worldFromObjectSteps([T, R]), [1, 0, 0, 1]);
    expect(tr.map((v) => +v.toFixed(12) + 0)).toEqual([1, 1, 0, 1]);
    // Rz(90°) · T p: the move first, → (2, 0, 0), then the turn → (0, 2, 0).
    const rt = transform(worldFromObjectSteps([R, T]), [1, 0, 0, 1]);
    expect(rt.map((v) => +v.toFixed(12) + 0)).toEqual([0, 2, 0, 1]);
  });

  it('an empty list, or every step off, is the identity', () => {
    expectClose(worldFromObjectSteps([]), mat4.create());
    expectClose(worldFromObjectSteps([{ kind: 'translate', by: [1, 2, 3], on: false }]), mat4.create());
  });

  it('a rotation about a typed axis is gl-matrix fromRotation about that axis, normalised', () => {
    fc.assert(
      fc.property(
        v3.filter((a) => Math.hypot(...a) > 0.1),
        angle,
        (a, deg) => {
          // (Normalised in doubles: gl-matrix's own vectors are single precision.)
          const want = mat4.fromRotation(out16(), deg * DEG, vec3.normalize(new Float64Array(3), a as vec3));
          expectClose(worldFromObjectSteps([{ kind: 'rotate', axis: a, deg }]), want, 1e-9);
        },
      ),
    );
  });

  it('a negative scale is a reflection: det < 0 (hand calculation: diag(−1, 2, 1) has det −2)', () => {
    const m = worldFromObjectSteps([{ kind: 'scale', by: [-1, 2, 1] }]);
    expect(mat4.determinant(m as unknown as mat4)).toBeCloseTo(-2, 12);
  });
});

describe('the partial products and the two readings', () => {
  it('after[j] is S_{k−j} · … · S_k and frames[i] is S₁ · … · S_i, by gl-matrix', () => {
    fc.assert(
      fc.property(steps, (list) => {
        const on = list.filter((s) => s.on !== false);
        const { after, frames } = partialProducts(list);
        expect(after.length).toBe(on.length);
        expect(frames.length).toBe(on.length + 1);
        for (const j of on.keys()) expectClose(after[j]!, glMatrixProduct(on.slice(on.length - 1 - j)), 1e-9);
        for (const [i, f] of frames.entries()) expectClose(f, glMatrixProduct(on.slice(0, i)), 1e-9);
      }),
    );
  });

  it('the ghosts of T · Ry(90°) · S(2) read right to left: S p, then Ry · S p (M itself is the model)', () => {
    const list: ModelingStep[] = [
      { kind: 'translate', by: [3, 0, 0] },
      { kind: 'rotate', axis: 'y', deg: 90 },
      { kind: 'scale', by: [2, 2, 2] },
    ];
    const world = shownPartials(list, 'world');
    expect(world.map((g) => g.symbol)).toEqual(['S₃', 'S₂·S₃']);
    // The point (1, 0, 0): scaled → (2, 0, 0); turned 90° about y (z towards x, so x towards −z) → (0, 0, −2).
    expect(transform(world[0]!.matrix, [1, 0, 0, 1]).map((v) => +v.toFixed(12) + 0)).toEqual([2, 0, 0, 1]);
    expect(transform(world[1]!.matrix, [1, 0, 0, 1]).map((v) => +v.toFixed(12) + 0)).toEqual([0, 0, -2, 1]);
    // Read left to right: the frame moved by T, then turned in it.
    const object = shownPartials(list, 'object');
    expect(object.map((g) => g.symbol)).toEqual(['S₁', 'S₁·S₂']);
    expect(transform(object[0]!.matrix, [0, 0, 0, 1])).toEqual([3, 0, 0, 1]);
    expect(transform(object[1]!.matrix, [1, 0, 0, 1]).map((v) => +v.toFixed(12) + 0)).toEqual([3, 0, -1, 1]);
  });

  it('a step that does nothing adds no ghost; the later product names the picture', () => {
    const list: ModelingStep[] = [
      { kind: 'translate', by: [1, 0, 0] },
      { kind: 'rotate', axis: 'x', deg: 0 },
      { kind: 'scale', by: [2, 2, 2] },
    ];
    expect(shownPartials(list, 'world').map((g) => g.symbol)).toEqual(['S₂·S₃']);
  });

  it('both readings start at I and end at M; one step in, the world reading has done S_k and the object reading S₁', () => {
    fc.assert(
      fc.property(
        steps.filter((l) => l.some((s) => s.on !== false)),
        (list) => {
          const on = list.filter((s) => s.on !== false);
          const k = on.length;
          for (const reading of ['world', 'object'] as const) {
            expectClose(stepsAt(list, reading, 0), mat4.create());
            expectClose(stepsAt(list, reading, k), glMatrixProduct(list), 1e-9);
          }
          expectClose(stepsAt(list, 'world', 1), glMatrixProduct(on.slice(k - 1)), 1e-9);
          expectClose(stepsAt(list, 'object', 1), glMatrixProduct(on.slice(0, 1)), 1e-9);
        },
      ),
    );
  });

  it('half way through a step is half of it: half the move, half the angle', () => {
    const list: ModelingStep[] = [
      { kind: 'translate', by: [4, 0, 0] },
      { kind: 'rotate', axis: 'z', deg: 90 },
    ];
    // World reading, u = 0.5: Rz(45°) alone.
    expectClose(stepsAt(list, 'world', 0.5), mat4.fromZRotation(out16(), 45 * DEG), 1e-12);
    // Object reading, u = 1.5: T(4, 0, 0) · Rz(45°).
    const want = mat4.fromTranslation(out16(), [4, 0, 0]);
    mat4.rotateZ(want, want, 45 * DEG);
    expectClose(stepsAt(list, 'object', 1.5), want, 1e-12);
  });
});

describe('three rotations in any order: three.js Euler orders', () => {
  const ORDERS = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX'] as const;
  it.each(ORDERS)('R in the written order %s is three.js makeRotationFromEuler with that order', (order) => {
    const deg = { x: 20, y: -35, z: 50 };
    const list: ModelingStep[] = [...order.toLowerCase()].map((a) => ({
      kind: 'rotate',
      axis: a as 'x' | 'y' | 'z',
      deg: deg[a as 'x'],
    }));
    expect(eulerOrderOfSteps(list)).toEqual({ order, first: 0 });
    const want = new Matrix4().makeRotationFromEuler(new Euler(deg.x * DEG, deg.y * DEG, deg.z * DEG, order));
    expectClose(worldFromObjectSteps(list), want.elements, 1e-12);
  });

  it('names the run among other steps, and none when there is no run of three different axes', () => {
    const t: ModelingStep = { kind: 'translate', by: [1, 0, 0] };
    const r = (axis: 'x' | 'y' | 'z'): ModelingStep => ({ kind: 'rotate', axis, deg: 10 });
    expect(eulerOrderOfSteps([t, r('z'), r('x'), r('y'), t])).toEqual({ order: 'ZXY', first: 1 });
    expect(eulerOrderOfSteps([r('x'), r('x'), r('y')])).toBeNull();
    expect(eulerOrderOfSteps([r('x'), t, r('y'), r('z')])).toBeNull();
  });
});

describe('bad steps are refused with a message at the step', () => {
  const problems = (list: unknown[]): Problem[] => {
    const out: Problem[] = [];
    validateSteps(list as ModelingStep[], out);
    return out;
  };
  it.each([
    ['NaN in a move', [{ kind: 'translate', by: [Number.NaN, 0, 0] }], 'modeling.steps.0.by.0', /NaN/],
    ['Infinity as an angle', [{ kind: 'rotate', axis: 'x', deg: Infinity }], 'modeling.steps.0.deg', /finite/],
    ['an axis of length 0', [{ kind: 'rotate', axis: [0, 0, 0], deg: 30 }], 'modeling.steps.0.axis', /no direction/],
    [
      'a typed step that projects',
      [
        { kind: 'scale', by: [1, 1, 1] },
        {
          kind: 'matrix',
          rows: [
            [1, 0, 0, 0],
            [0, 1, 0, 0],
            [0, 0, 1, 0],
            [0, 0, -1, 0],
          ],
        },
      ],
      'modeling.steps.1.rows.3',
      /affine/,
    ],
    ['17 steps', Array.from({ length: 17 }, () => ({ kind: 'scale', by: [1, 1, 1] })), 'modeling.steps', /at most 16/],
  ])('%s', (_, list, path, message) => {
    const p = problems(list);
    expect(p[0]?.path).toBe(path);
    expect(p[0]?.message).toMatch(message);
  });

  it('an empty list is valid (M = I), and the store keeps the last valid steps when one is refused', () => {
    expect(problems([])).toEqual([]);
    const s = createStore();
    const before = s.doc.value.modeling.steps;
    const r = s.setState({ modeling: { steps: [{ kind: 'rotate', axis: [0, 0, 0], deg: 1 }] } });
    expect(r.ok).toBe(false);
    expect(s.doc.value.modeling.steps).toBe(before);
    expect(s.setState({ modeling: { steps: [] } })).toEqual({ ok: true });
    expect(Array.from(s.pipeline.value.worldFromObject)).toEqual(Array.from(mat4.create()));
  });
});

describe('old links and the API’s old fields', () => {
  /** three.js's Object3D matrix for a position, Euler XYZ angles in degrees and a scale: what the old fields meant. */
  const three = (t: number[], r: number[], s: number[]) =>
    new Matrix4().compose(
      new Vector3(...t),
      new Quaternion().setFromEuler(new Euler(r[0]! * DEG, r[1]! * DEG, r[2]! * DEG, 'XYZ')),
      new Vector3(...s),
    ).elements;

  it('t, rot and scale of an old link give their old matrix, T · Rx · Ry · Rz · S', () => {
    const s = createStore();
    expect(applyLink(s.setState, decodeQuery('?t=1,-2,0.5&rot=10,-30,45&scale=2,1,-1'))).toEqual([]);
    expectClose(s.pipeline.value.worldFromObject, three([1, -2, 0.5], [10, -30, 45], [2, 1, -1]), 1e-12);
    // Only t: the rest is the default scene's (rotation −30° about y).
    const d = createStore();
    applyLink(d.setState, decodeQuery('?t=0,0,0'));
    expectClose(d.pipeline.value.worldFromObject, three([0, 0, 0], [0, -30, 0], [1, 1, 1]), 1e-12);
  });

  it('the default scene keeps its matrix, and its link has no steps', () => {
    const s = createStore();
    expectClose(s.pipeline.value.worldFromObject, three([1.9, 0.7, 0.6], [0, -30, 0], [1, 1, 1]), 1e-12);
    expect(encodeQuery(s.doc.value)).not.toContain('steps');
  });

  it('setState with translation, rotationDeg or scale, as the API took them, sets the five steps', () => {
    const s = createStore();
    expect(s.setState({ modeling: { rotationDeg: [90, 0, 0] } })).toEqual({ ok: true });
    expectClose(s.pipeline.value.worldFromObject, three([1.9, 0.7, 0.6], [90, 0, 0], [1, 1, 1]), 1e-12);
    // A refused old field is named as it was written.
    const r = s.setState({ modeling: { scale: [1, Number.NaN, 1] } });
    expect(r.ok ? null : r.errors[0]!.path).toBe('modeling.scale.1');
  });
});

describe('the steps in a link', () => {
  it('any steps are written and read back the same', () => {
    fc.assert(
      fc.property(steps, (list) => {
        const text = writeSteps(list);
        // (−0 is written as 0: JSON's copy says the same.)
        expect(readSteps(text)).toEqual(JSON.parse(JSON.stringify(list)));
      }),
    );
  });

  it('a link of steps loads them, and is kept as the same link', () => {
    const s = createStore();
    const q = '?v=1&steps=ry90;t2,0,0';
    expect(applyLink(s.setState, decodeQuery(q))).toEqual([]);
    // Ry(90°) · T(2, 0, 0): the point (0, 0, 0) moves to (2, 0, 0), then turns to (0, 0, −2).
    expect(transform(s.pipeline.value.worldFromObject, [0, 0, 0, 1]).map((v) => +v.toFixed(12) + 0)).toEqual([
      0, 0, -2, 1,
    ]);
    expect(encodeQuery(s.doc.value)).toBe(q);
  });

  it.each([
    ['q1,2,3', /must start with t, rx, ry, rz, ra, s or m/],
    ['t1,2', /step 1 .* needs 3 numbers/],
    ['t1,2,3;rxabc', /step 2 .*“abc” is not a number/],
    ['ra1,0,0', /needs 4 numbers/],
  ])('steps=%s is refused in words', (text, message) => {
    const r = readSteps(text);
    expect(typeof r).toBe('string');
    expect(r).toMatch(message);
  });

  it('steps=none is no step at all', () => {
    expect(readSteps('none')).toEqual([]);
    expect(writeSteps([])).toBe('none');
  });
});

describe('gimbal lock and its way out', () => {
  const preset = STEP_PRESETS.find((p) => p.id === 'gimbal-lock')!;
  const withDeg = (i: number, d: number) =>
    preset.steps.map((s, j) => (j === i && s.kind === 'rotate' ? { ...s, deg: s.deg + d } : s));

  it('with Ry at 90°, turning Rx or Rz by the same angle gives the same M: one degree of freedom is gone (gl-matrix)', () => {
    for (const d of [10, -25, 40]) {
      const byX = glMatrixProduct(withDeg(1, d));
      const byZ = glMatrixProduct(withDeg(3, d));
      expectClose(byX, byZ, 1e-12);
      // …and it is a turn: not the matrix before.
      expect(Math.abs(byX[5]! - glMatrixProduct(preset.steps)[5]!)).toBeGreaterThan(1e-3);
    }
    // Away from 90° the two differ.
    const free = preset.steps.map((s, j) => (j === 2 && s.kind === 'rotate' ? { ...s, deg: 60 } : s));
    const a = glMatrixProduct(free.map((s, j) => (j === 1 && s.kind === 'rotate' ? { ...s, deg: s.deg + 10 } : s)));
    const b = glMatrixProduct(free.map((s, j) => (j === 3 && s.kind === 'rotate' ? { ...s, deg: s.deg + 10 } : s)));
    expect(Math.max(...a.map((v, i) => Math.abs(v - b[i]!)))).toBeGreaterThan(0.01);
  });

  it('axisAngleOf finds the axis and angle three.js finds (Quaternion.setFromRotationMatrix), 180° too', () => {
    fc.assert(
      fc.property(
        v3.filter((a) => Math.hypot(...a) > 0.1),
        real(0.5, 180),
        (a, deg) => {
          const m = mat4.fromRotation(out16(), deg * DEG, vec3.normalize(vec3.create(), a as vec3));
          const got = axisAngleOf(m as unknown as Float64Array);
          const q = new Quaternion().setFromRotationMatrix(new Matrix4().fromArray(Array.from(m)));
          const angle = 2 * Math.acos(Math.min(1, Math.abs(q.w)));
          expect(got.deg).toBeCloseTo((angle * 180) / Math.PI, 5);
          // The same turn: rebuilt by gl-matrix from what was found.
          expectClose(mat4.fromRotation(out16(), got.deg * DEG, got.axis as vec3), m, 1e-6);
        },
      ),
    );
  });

  it('making the three rotations one keeps M (gl-matrix) and leaves one rotate step about an axis', () => {
    fc.assert(
      fc.property(angle, angle, angle, (a, b, c) => {
        const list: ModelingStep[] = [
          { kind: 'translate', by: [1, 2, 3] },
          { kind: 'rotate', axis: 'z', deg: a },
          { kind: 'rotate', axis: 'x', deg: b },
          { kind: 'rotate', axis: 'y', deg: c },
        ];
        const merged = mergeRotations(list, 1);
        expect(merged.map((s) => s.kind)).toEqual(['translate', 'rotate']);
        expectClose(glMatrixProduct(merged), glMatrixProduct(list), 1e-5);
      }),
    );
  });

  it('the order lesson: T · Rz(90°) and Rz(90°) · T put the model in different places (hand calculation)', () => {
    const [a, b] = ['rotate-then-move', 'move-then-rotate'].map((id) => STEP_PRESETS.find((p) => p.id === id)!.steps);
    // The object's origin: T · R leaves it at (2, 0, 0); R · T takes it to (0, 2, 0).
    expect(transform(worldFromObjectSteps(a!), [0, 0, 0, 1]).map((v) => +v.toFixed(12) + 0)).toEqual([2, 0, 0, 1]);
    expect(transform(worldFromObjectSteps(b!), [0, 0, 0, 1]).map((v) => +v.toFixed(12) + 0)).toEqual([0, 2, 0, 1]);
  });
});

describe('the steps in the session (a slide deck shows them)', () => {
  it('setSession sets how the world view shows the steps, checked whole', async () => {
    const { setSession, getSession } = await import('../../src/state/session');
    const s = createStore();
    expect(setSession(s, { steps: { shown: true, reading: 'object', at: 1.5 } })).toEqual({ ok: true });
    expect(getSession(s).steps).toEqual({ selected: null, shown: true, reading: 'object', at: 1.5 });
    const bad = setSession(s, { steps: { at: Number.NaN, reading: 'sideways' } });
    expect(bad.ok).toBe(false);
    expect(getSession(s).steps.at).toBe(1.5);
    expect(setSession(s, { steps: { colour: 'red' } }).ok).toBe(false);
  });
});
