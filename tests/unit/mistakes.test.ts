/**
 * The library of mistakes (src/core/practice/mistakes.ts): the answer each mistake
 * gives is checked against gl-matrix (mat4.perspectiveNO / perspectiveZO /
 * ortho / lookAt / invert / transpose) or a hand calculation on a scene
 * written out here, never against the code under test; the diagnosis names
 * a mistake only for its own answer, both where two give the same, and none
 * for a random answer.
 */
import { beforeAll, describe, expect, it } from 'vitest';
import { loadPartsSupport } from '../../src/state/partModels';
import fc from 'fast-check';
import { real } from './arbitraries';
import { mat4, vec4 } from 'gl-matrix';
import { computePipeline, trace, type PipelineParams } from '../../src/core/pipeline/pipeline';
import { MISTAKE_IDS, type MistakeId } from '../../src/core/practice/mistakeRules';
import { diagnose, mistakeMessage, mistakenAnswers, type Asked } from '../../src/core/practice/mistakes';
import { makeExercise, type Exercise } from '../../src/core/practice/exercise';
import { practicePipeline } from '../../src/core/practice/scene';
import { checkAnswer } from '../../src/core/practice/check';
import { out16, trsModeling } from './helpers';

// (A scene of more than one part is taken once the scenes of parts' code has loaded, as the page loads it.)
beforeAll(() => loadPartsSupport());

/** A scene in round numbers: M a translation, the eye at (1, 2, 5) looking at (0, 0.5, 0), θ_fovy = 60°, a = 1.5, n = 1, f = 10, a 600 × 400 viewport at (50, 30), OpenGL. */
const scene: PipelineParams = {
  modeling: trsModeling([0.5, -0.5, 1], [0, 0, 0], [1, 1, 1]),
  viewing: { eye: [1, 2, 5], target: [0, 0.5, 0], up: [0, 1, 0], matrix: null },
  projection: {
    kind: 'perspective',
    matrix: null,
    perspective: { fovyDeg: 60, aspect: 1.5, near: 1, far: 10 },
    orthographic: { left: -3, right: 3, bottom: -2, top: 2, near: 1, far: 10 },
    frustum: { left: -1, right: 1, bottom: -1, top: 1, near: 1, far: 10 },
    infiniteFar: false,
  },
  depth: { range: 'NO', reversed: false },
  viewport: { x: 50, y: 30, width: 600, height: 400, near: 0, far: 1 },
  api: 'opengl',
};
const p: [number, number, number] = [1, 1, -1];

/** The pipeline of a scene (valid by construction). */
const pipelineOf = (s: PipelineParams) => {
  const r = computePipeline(s);
  if (!r.ok) throw new Error('not a valid scene');
  return r.pipeline;
};

// The independent reference: gl-matrix's matrices, the viewport by hand.
const M = mat4.fromTranslation(out16(), [0.5, -0.5, 1]);
const V = mat4.lookAt(out16(), [1, 2, 5], [0, 0.5, 0], [0, 1, 0]);
const P = mat4.perspectiveNO(out16(), Math.PI / 3, 1.5, 1, 10);
const apply = (m: mat4, v: readonly number[]) => [
  ...vec4.transformMat4(new Float64Array(4) as unknown as vec4, v as unknown as vec4, m),
];
const mul = (...ms: mat4[]) => ms.reduce((a, b) => mat4.multiply(out16(), a, b));
/** The viewport by hand: x = s_x + w_s (x_ndc + 1)/2, y = s_y + h_s (y_ndc + 1)/2, depth = (z_ndc + 1)/2. */
const window = ([x, y, z]: number[]) => [50 + (600 * (x! + 1)) / 2, 30 + (400 * (y! + 1)) / 2, (z! + 1) / 2];
const divided = (c: number[], by = c[3]!) => [c[0]! / by, c[1]! / by, c[2]! / by];
const clipOf = (m: mat4 = mul(P, V, M), q: number[] = [...p, 1]) => apply(m, q);

const answers = (asked: Asked, s = scene, tolerance = 1e-6) => mistakenAnswers(pipelineOf(s), s, p, asked, tolerance);
/** The answer mistake `id` gives (the first of its kind: `transposed` comes once per stage). */
const answerOf = (asked: Asked, id: MistakeId, stage?: string, s = scene) =>
  answers(asked, s).find((a) => a.mistake.id === id && (!stage || a.mistake.stage === stage))?.answer;
const expectNear = (got: number[] | undefined, want: number[]) => {
  expect(got, 'the mistake gives an answer').toBeDefined();
  got!.forEach((v, i) => {
    expect(v).toBeCloseTo(want[i]!, 9);
  });
};

describe('the answer each mistake gives, against gl-matrix and the hand', () => {
  it('the right chain first: the reference clip coordinates are the pipeline’s', () => {
    const pl = pipelineOf(scene);
    expectNear(apply(pl.clipFromObject as unknown as mat4, [...p, 1]), clipOf());
  });

  it('transposed: each stage matrix transposed in its place (mat4.transpose)', () => {
    const T = (m: mat4) => mat4.transpose(out16(), m);
    expectNear(
      answerOf({ kind: 'compute', space: 'world' }, 'transposed', 'modeling'),
      apply(T(M), [...p, 1]).slice(0, 3),
    );
    expectNear(
      answerOf({ kind: 'compute', space: 'view' }, 'transposed', 'viewing'),
      apply(mul(T(V), M), [...p, 1]).slice(0, 3),
    );
    expectNear(answerOf({ kind: 'compute', space: 'clip' }, 'transposed', 'projection'), clipOf(mul(T(P), V, M)));
    // The viewport's matrix transposed: its translation column read as its bottom row.
    const n = divided(clipOf());
    const Mv = mat4.fromValues(300, 0, 0, 0, 0, 200, 0, 0, 0, 0, 0.5, 0, 350, 230, 0.5, 1);
    const s = apply(T(Mv), [...n, 1]);
    expectNear(answerOf({ kind: 'pixel' }, 'transposed', 'viewport'), s.slice(0, 2));
  });

  it('reversed-order: M·V·P·p for clip space, M·V·p for view space', () => {
    expectNear(answerOf({ kind: 'compute', space: 'clip' }, 'reversed-order'), clipOf(mul(M, V, P)));
    expectNear(answerOf({ kind: 'compute', space: 'view' }, 'reversed-order'), apply(mul(M, V), [...p, 1]).slice(0, 3));
    expect(answerOf({ kind: 'compute', space: 'world' }, 'reversed-order')).toBeUndefined();
  });

  it('no-translation: the point with w = 0 (hand: world = p, as M only translates)', () => {
    expectNear(answerOf({ kind: 'compute', space: 'world' }, 'no-translation'), [1, 1, -1]);
    expectNear(answerOf({ kind: 'compute', space: 'clip' }, 'no-translation'), clipOf(mul(P, V, M), [...p, 0]));
  });

  it('handout-misprint: a at (2, 2) of the perspective matrix (gl-matrix’s with m[5] = a); 2n/(r − l) at (1, 1) of the orthographic one', () => {
    const Ph = mat4.copy(out16(), P);
    Ph[5] = 1.5;
    expectNear(answerOf({ kind: 'compute', space: 'clip' }, 'handout-misprint'), clipOf(mul(Ph, V, M)));
    const ortho: PipelineParams = {
      ...scene,
      projection: {
        ...scene.projection,
        kind: 'orthographic',
        orthographic: { left: -3, right: 3, bottom: -2, top: 2, near: 2, far: 10 },
      },
    };
    const O = mat4.ortho(out16(), -3, 3, -2, 2, 2, 10);
    const Oh = mat4.copy(out16(), O);
    Oh[0] = (2 * 2) / 6;
    expectNear(
      answerOf({ kind: 'compute', space: 'clip' }, 'handout-misprint', undefined, ortho),
      clipOf(mul(Oh, V, M)),
    );
    // A frustum has no misprint in the handout.
    const frustum: PipelineParams = { ...scene, projection: { ...scene.projection, kind: 'frustum' } };
    expect(answerOf({ kind: 'compute', space: 'clip' }, 'handout-misprint', undefined, frustum)).toBeUndefined();
  });

  it('full-angle: d = 1/tan θ_fovy, the perspective of twice the angle (gl-matrix, 120°)', () => {
    expectNear(
      answerOf({ kind: 'compute', space: 'ndc' }, 'full-angle'),
      divided(clipOf(mul(mat4.perspectiveNO(out16(), (2 * Math.PI) / 3, 1.5, 1, 10), V, M))),
    );
  });

  it('camera-matrix: the camera’s placement, V⁻¹ (mat4.invert), for world → view', () => {
    expectNear(
      answerOf({ kind: 'compute', space: 'view' }, 'camera-matrix'),
      apply(mul(mat4.invert(out16(), V)!, M), [...p, 1]).slice(0, 3),
    );
  });

  it('other-depth-range: the NO scene’s depth as the [0, 1] range gives it (gl-matrix’s perspectiveZO)', () => {
    const c = clipOf(mul(mat4.perspectiveZO(out16(), Math.PI / 3, 1.5, 1, 10), V, M));
    expectNear(answerOf({ kind: 'compute', space: 'ndc' }, 'other-depth-range'), divided(c));
  });

  it('y-flip: NDC y negated (hand); y-down: the window y mirrored about the viewport’s centre, y = 2 s_y + h_s − y (hand); both give the same pixel, and both are named', () => {
    const n = divided(clipOf());
    expectNear(answerOf({ kind: 'compute', space: 'ndc' }, 'y-flip'), [n[0]!, -n[1]!, n[2]!]);
    const w = window(n);
    expectNear(answerOf({ kind: 'pixel' }, 'y-down'), [w[0]!, 2 * 30 + 400 - w[1]!]);
    const got = [w[0]!, 2 * 30 + 400 - w[1]! + 2];
    expect(
      diagnose(pipelineOf(scene), scene, p, { kind: 'pixel' }, 6, got)
        .map((m) => m.id)
        .sort(),
    ).toEqual(['y-down', 'y-flip']);
  });

  it('no-division: NDC given as the clip coordinates, the window made from them; divided-by-z: the division by z_clip (hand)', () => {
    const c = clipOf();
    expectNear(answerOf({ kind: 'compute', space: 'ndc' }, 'no-division'), c.slice(0, 3));
    expectNear(answerOf({ kind: 'pixel' }, 'no-division'), window(c.slice(0, 3)).slice(0, 2));
    expectNear(answerOf({ kind: 'compute', space: 'ndc' }, 'divided-by-z'), divided(c, c[2]!));
  });

  it('no-viewport-offset: s_x and s_y left out; ndc-depth: z_ndc as the window depth (hand)', () => {
    const n = divided(clipOf());
    const w = window(n);
    expectNear(answerOf({ kind: 'pixel' }, 'no-viewport-offset'), [w[0]! - 50, w[1]! - 30]);
    expectNear(answerOf({ kind: 'depth' }, 'ndc-depth'), [n[2]!]);
    // A viewport at the window's corner: leaving its offset out is no mistake there.
    const corner: PipelineParams = { ...scene, viewport: { ...scene.viewport, x: 0, y: 0 } };
    expect(answerOf({ kind: 'pixel' }, 'no-viewport-offset', undefined, corner)).toBeUndefined();
  });
});

describe('the diagnosis', () => {
  it('names each mistake for the answer it gives, rounded as a student types it, and for its stage', () => {
    // Each mistake's answer by gl-matrix and by hand (the tests above), never by the product's own mistakenAnswers.
    const T = (m: mat4) => mat4.transpose(out16(), m);
    const p1 = [...p, 1];
    const Ph = mat4.copy(out16(), P);
    Ph[5] = 1.5;
    const withColumn = (m: mat4, k: number, f: (v: number) => number) => {
      const out = mat4.copy(out16(), m);
      for (let i = 0; i < 4; i++) out[4 * k + i] = f(out[4 * k + i]!);
      return out;
    };
    const n = divided(clipOf());
    const world = { kind: 'compute', space: 'world' } as const,
      view = { kind: 'compute', space: 'view' } as const,
      clip = { kind: 'compute', space: 'clip' } as const,
      ndc = { kind: 'compute', space: 'ndc' } as const;
    const wrong: [string, Asked, number[]][] = [
      ['transposed modeling', world, apply(T(M), p1).slice(0, 3)],
      ['transposed viewing', view, apply(mul(T(V), M), p1).slice(0, 3)],
      ['transposed projection', clip, clipOf(mul(T(P), V, M))],
      ['reversed-order projection', clip, clipOf(mul(M, V, P))],
      ['no-translation modeling', world, [1, 1, -1]],
      ['handout-misprint projection', clip, clipOf(mul(Ph, V, M))],
      [
        'full-angle projection',
        ndc,
        divided(clipOf(mul(mat4.perspectiveNO(out16(), (2 * Math.PI) / 3, 1.5, 1, 10), V, M))),
      ],
      ['camera-matrix viewing', view, apply(mul(mat4.invert(out16(), V)!, M), p1).slice(0, 3)],
      [
        'other-depth-range projection',
        ndc,
        divided(clipOf(mul(mat4.perspectiveZO(out16(), Math.PI / 3, 1.5, 1, 10), V, M))),
      ],
      ['y-flip projection', ndc, [n[0]!, -n[1]!, n[2]!]],
      // The projection left out (clip = view coordinates); only the projection, on the object's own coordinates.
      ['no-projection projection', clip, apply(mul(V, M), p1)],
      ['object-as-view viewing', clip, apply(P, p1)],
      // The eye looking down +z: z_view taken with the other sign (P's third column negated).
      [
        'looking-down-plus-z projection',
        clip,
        clipOf(
          mul(
            withColumn(P, 2, (v) => -v),
            V,
            M,
          ),
        ),
      ],
      // d · a at (1, 1) where d / a belongs: x_clip times a², a = 1.5.
      ['aspect-multiplied projection', clip, (([x, y, z, w]) => [x! * 2.25, y!, z!, w!])(clipOf())],
    ];
    for (const [named, asked, answer] of wrong) {
      const typed = answer.map((v) => Math.round(v * 1000) / 1000);
      const found = diagnose(pipelineOf(scene), scene, p, asked, 0.01, typed);
      expect(
        found.map((m) => `${m.id} ${m.stage}`),
        named,
      ).toContain(named);
    }
  });

  it('names nothing for an answer no mistake gives (random numbers far from every mistake’s)', () => {
    const asked: Asked = { kind: 'compute', space: 'ndc' };
    const pl = pipelineOf(scene);
    const all = answers(asked, scene, 0.005).map((a) => a.answer);
    let checked = 0;
    fc.assert(
      fc.property(fc.array(real(-50, 50), { minLength: 3, maxLength: 3 }), (got) => {
        if (all.some((a) => a.every((v, i) => Math.abs(v - got[i]!) <= 0.005))) return;
        checked++;
        expect(diagnose(pl, scene, p, asked, 0.005, got)).toEqual([]);
      }),
      { numRuns: 300 },
    );
    expect(checked).toBeGreaterThan(290);
  });

  it('tells a mistake in words, naming its stage, with no number of the answer in it', () => {
    const pl = pipelineOf(scene);
    const right = divided(clipOf()).map((v) => v.toFixed(2));
    for (const asked of [{ kind: 'compute', space: 'ndc' }, { kind: 'pixel' }, { kind: 'depth' }] as Asked[]) {
      for (const { mistake } of mistakenAnswers(pl, scene, p, asked, 1e-6)) {
        const text = mistakeMessage(mistake, asked);
        expect(text).toMatch(/stage/);
        for (const r of right) expect(text).not.toContain(r);
        expect(text).not.toMatch(/\d+\.\d/);
      }
    }
    expect(mistakeMessage({ id: 'no-division', name: '', stage: 'division' }, { kind: 'compute', space: 'ndc' })).toBe(
      'These are clip coordinates: the division by w is still to come (Perspective division, stage 4).',
    );
  });
});

describe('the practice verdicts (checkAnswer) on seeded exercises', () => {
  // (The stack asks a part's world coordinates: its own mistakes, the parents left out and the stack child first, come up there.)
  const kinds = ['compute', 'pixel', 'depth', 'stack'] as const;
  const askedOf = (ex: ReturnType<typeof makeExercise>): Asked =>
    ex.kind === 'compute'
      ? { kind: 'compute', space: ex.space! }
      : ex.kind === 'stack'
        ? { kind: 'compute', space: 'world' }
        : { kind: ex.kind as 'pixel' | 'depth' };
  it('a student who makes any mistake the library has is told which one (its id among those named), and is not right', () => {
    let told = 0;
    const seen = new Set<string>();
    fc.assert(
      fc.property(
        fc.integer({ min: 0, max: 1e6 }),
        fc.constantFrom(1, 2, 3, 4) as fc.Arbitrary<1 | 2 | 3 | 4>,
        fc.constantFrom(...kinds),
        (seed, level, kind) => {
          const ex = makeExercise(kind, seed, level);
          const asked = askedOf(ex);
          for (const { mistake, answer } of mistakenAnswers(
            practicePipeline(ex.scene),
            ex.scene.params,
            ex.trace.object.slice(0, 3) as [number, number, number],
            asked,
            ex.tolerance!,
          )) {
            const v = checkAnswer(ex, { numbers: answer });
            expect(v.correct).toBe(false);
            expect(v.mistakes.map((m) => m.id)).toContain(mistake.id);
            expect(v.mistake).toEqual(v.mistakes[0]);
            seen.add(mistake.id);
            told++;
          }
        },
      ),
      { numRuns: 150, seed: 27 },
    );
    expect(told).toBeGreaterThan(300);
    // Every mistake of the library came up on some exercise (no-viewport-offset on level 4's viewports off the window's corner).
    expect([...seen].sort()).toEqual([...MISTAKE_IDS].sort());
  });

  it('no verdict on a wrong answer in numbers holds a number but the tolerance and the notation’s small whole numbers', () => {
    let checked = 0;
    fc.assert(
      fc.property(
        fc.integer({ min: 0, max: 1e6 }),
        fc.constantFrom(1, 2, 3, 4) as fc.Arbitrary<1 | 2 | 3 | 4>,
        fc.constantFrom(...kinds),
        fc.array(real(-5, 5), { minLength: 4, maxLength: 4 }),
        (seed, level, kind, nudge) => {
          const ex = makeExercise(kind, seed, level);
          const mistaken = mistakenAnswers(
            practicePipeline(ex.scene),
            ex.scene.params,
            ex.trace.object.slice(0, 3) as [number, number, number],
            askedOf(ex),
            ex.tolerance!,
          ).map((m) => m.answer);
          for (const got of [ex.expected!.map((v, i) => v + nudge[i]!), ...mistaken]) {
            const v = checkAnswer(ex, { numbers: got });
            if (v.correct) continue;
            checked++;
            for (const n of v.message.match(/\d+(\.\d+)?/g) ?? [])
              expect([String(ex.tolerance), '0', '1', '2', '3', '4', '5']).toContain(n);
          }
        },
      ),
      { numRuns: 200, seed: 28 },
    );
    expect(checked).toBeGreaterThan(400);
  });
});

describe('clipping judged under a mistake', () => {
  it('a vertex above the top plane called “outside bottom” is NDC y the other way; a random plane where no such mistake gives it names nothing', () => {
    // The cube's vertex k: x = +1 when bit 0 of k is set, y by bit 1, z by bit 2 (docs/api.md); found by gl-matrix outside the top plane alone.
    const cube = (k: number): [number, number, number] => [k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1];
    let found: { s: PipelineParams; k: number } | null = null;
    for (let ty = 0; ty <= 6 && !found; ty += 0.5) {
      const Mt = mat4.fromTranslation(out16(), [0, ty, 0]);
      for (let k = 0; k < 8 && !found; k++) {
        const [x, y, z, w] = apply(mul(P, V, Mt), [...cube(k), 1]);
        if (w! > 0 && y! > w! && Math.abs(x!) <= w! && Math.abs(z!) <= w!)
          found = { s: { ...scene, modeling: trsModeling([0, ty, 0], [0, 0, 0], [1, 1, 1]) }, k };
      }
    }
    expect(found).not.toBeNull();
    const { s, k } = found!;
    const pl = pipelineOf(s);
    const ex = {
      kind: 'clipped',
      seed: 0,
      level: 2,
      scene: { model: 'cube', params: s },
      vertex: k,
      prompt: '',
      planes: ['top'],
      trace: trace(pl, cube(k)),
    } as unknown as Exercise;
    expect(checkAnswer(ex, { plane: 'top' }).correct).toBe(true);
    const bottom = checkAnswer(ex, { plane: 'bottom' });
    expect(bottom).toMatchObject({ correct: false, mistake: { id: 'y-flip', stage: 'projection' } });
    expect(bottom.message).toMatch(/^It is inside the bottom plane\. NDC y runs the other way/);
    // Left, right, near, far: no mistake of the list puts this vertex there.
    for (const plane of ['left', 'right', 'far'] as const) expect(checkAnswer(ex, { plane }).mistake).toBeNull();
  });
});

describe('repair: the wrong cell is a mistake of the library, and named', () => {
  /** Equal to the 3 decimals a matrix is shown and typed with. */
  const to3 = (got: number, want: number) => expect(Math.abs(got - want)).toBeLessThanOrEqual(5e-4 + 1e-12);
  // Repair exercises on M_projection whose wrong cell the library names, at every level.
  const named = [1, 2, 3, 4].flatMap((level) =>
    Array.from({ length: 120 }, (_, seed) => makeExercise('repair', seed, level as 1 | 2 | 3 | 4)).filter(
      (ex) => ex.repair!.mistake !== null,
    ),
  );
  it('the wrong cell is what the mistake puts there, by hand: −d at (2, 2) for NDC y the other way; a at (2, 2) (erratum 1), or n·2/(r − l) at (1, 1) (erratum 2), for the handout’s misprint', () => {
    const ids = new Set(named.map((ex) => ex.repair!.mistake!.id));
    expect([...ids].sort()).toEqual(['handout-misprint', 'steps-left-to-right', 'y-flip']);
    for (const ex of named) {
      const { right, wrong, cell, mistake } = ex.repair!;
      const q = ex.scene.params.projection;
      if (mistake!.id === 'steps-left-to-right') {
        // M = T(t) · Ry(θ) · S(2) applied left to right is S(2) · Ry(θ) · T(t): its translation is 2 Ry(θ) t, with
        // Ry(θ) (x, y, z) = (x cos θ + z sin θ, y, −x sin θ + z cos θ) (hand calculation); it differs in one cell here.
        expect(ex.repair!.stage).toBe('modeling');
        const [t, rx, ry, rz, sc] = ex.repair!.params.modeling.steps as readonly {
          by?: readonly number[];
          deg?: number;
        }[];
        expect([rx!.deg, rz!.deg, sc!.by]).toEqual([0, 0, [2, 2, 2]]);
        const a = (ry!.deg! * Math.PI) / 180;
        const [x, y, z] = t!.by!;
        const want = [2 * (x! * Math.cos(a) + z! * Math.sin(a)), 2 * y!, 2 * (-x! * Math.sin(a) + z! * Math.cos(a))];
        for (let k = 0; k < 3; k++) to3(wrong[k]![3]!, want[k]!);
        expect(right.flatMap((row, i) => row.flatMap((v, j) => (v !== wrong[i]![j] ? [[i, j]] : [])))).toEqual([cell]);
        expect(cell[1]).toBe(3);
        continue;
      }
      expect(ex.repair!.stage).toBe('projection');
      // Only the wrong cell differs.
      expect(right.flatMap((row, i) => row.flatMap((v, j) => (v !== wrong[i]![j] ? [[i, j]] : [])))).toEqual([cell]);
      const [i, j] = cell;
      if (mistake!.id === 'y-flip') {
        expect(cell).toEqual([1, 1]);
        to3(wrong[1]![1]!, -right[1]![1]!);
      } else if (q.kind === 'perspective') {
        // d = 1/tan(θ_fovy/2) at (2, 2), up to the API's y flip: the misprint has the aspect a there.
        const d = 1 / Math.tan((q.perspective.fovyDeg * Math.PI) / 360);
        expect(cell).toEqual([1, 1]);
        to3(Math.abs(right[1]![1]!), d);
        to3(wrong[1]![1]!, Math.sign(right[1]![1]!) * q.perspective.aspect);
      } else {
        const o = q.orthographic;
        expect([i, j]).toEqual([0, 0]);
        to3(wrong[0]![0]!, (2 * o.near) / (o.right - o.left));
      }
      // Fixed, the verdict says what the mistake was.
      const fixed = wrong.map((row, a) => row.map((v, b) => (a === i && b === j ? right[a]![b]! : v)));
      const v = checkAnswer(ex, { matrix: fixed as never });
      expect(v.correct).toBe(true);
      expect(v.message).toContain(mistakeMessage(mistake!, { kind: 'compute', space: 'clip' }));
    }
    expect(named.length).toBeGreaterThan(60);
  });

  it('a matrix the student makes that is another mistake is named; a matrix no mistake makes names none, nor does the posed one sent back as it is', () => {
    // A repair whose wrong cell is not (2, 2) of an OpenGL perspective: the student fixes it and flips (2, 2), NDC y the other way.
    const ex = Array.from({ length: 200 }, (_, seed) => makeExercise('repair', seed, 1)).find(
      (e) => e.repair!.cell.join() !== '1,1',
    )!;
    const { right, wrong, cell } = ex.repair!;
    const flipped = right.map((row, i) => row.map((v, j) => (i === 1 && j === 1 ? -v : v)));
    const v = checkAnswer(ex, { matrix: flipped as never });
    expect(v).toMatchObject({ correct: false, mistake: { id: 'y-flip', stage: 'projection' } });
    expect(v.message).toContain('NDC y runs the other way');
    const nudged = right.map((row, i) => row.map((v, j) => (i === 0 && j === 3 ? v + 0.37 : v)));
    expect(checkAnswer(ex, { matrix: nudged as never }).mistake ?? null).toBeNull();
    expect(checkAnswer(ex, { matrix: wrong }).mistake ?? null).toBeNull();
    expect(cell).not.toEqual([1, 1]);
  });
});
