/**
 * Practice exercises (src/core/practice/exercise.ts) against references that do not
 * use the code under test: three.js for M_object→world and the camera,
 * gl-matrix (and three.js for an asymmetric ZO frustum) for M_projection,
 * the viewport and the division by hand, and the view volume's faces found
 * in view space from the frustum's own bounds.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { mat4, vec4 } from 'gl-matrix';
import { Matrix4, Object3D, PerspectiveCamera, WebGPUCoordinateSystem } from 'three';
import { API_INFO } from '../../src/core/pipeline/conventions';
import { modelById, registerModel, vertexCount, vertexOf } from '../../src/core/models/models';
import {
  LEVELS,
  PRACTICE_MODELS,
  practicePipeline,
  practiceScene,
  type Level,
  type PracticeScene,
} from '../../src/core/practice/scene';
import { MAX_SET, encodePractice, exercisesOf, parsePractice } from '../../src/core/practice/set';
import {
  MIN_IMAGE_DIFFERENCE_PX,
  PRACTICE_KINDS,
  makeExercise,
  outsidePlanes,
  type PlaneName,
  EYE_MARGIN,
} from '../../src/core/practice/exercise';
import { checkAnswer, checkNumbers, answerParts } from '../../src/core/practice/check';
import { MIN_WRONG_PX } from '../../src/core/practice/repair';
import { out16, trsOf } from './helpers';

type V3 = [number, number, number];

const DEG = Math.PI / 180;
/** A float64 gl-matrix 4-vector (its vec4.create() is float32). */
const v64 = () => new Float64Array(4) as unknown as vec4;
const seeds = fc.integer({ min: 0, max: 4294967295 });
const levels = fc.constantFrom(...LEVELS);

/** M_object→world and M_world→view of a scene's parameters, from three.js (an Object3D, a camera looking at the target). */
function threeModelView(p: PracticeScene['params']) {
  const o = new Object3D();
  // A posed scene's M is the five steps T · Rx · Ry · Rz · S: three.js's position, Euler XYZ and scale.
  const m = trsOf(p.modeling) as { translation: V3; rotationDeg: V3; scale: V3 };
  o.position.set(...m.translation);
  o.rotation.set(m.rotationDeg[0] * DEG, m.rotationDeg[1] * DEG, m.rotationDeg[2] * DEG, 'XYZ');
  o.scale.set(...m.scale);
  o.updateMatrix();
  const cam = new PerspectiveCamera();
  cam.position.set(...p.viewing.eye);
  cam.up.set(...p.viewing.up);
  cam.lookAt(...p.viewing.target);
  cam.updateMatrixWorld();
  return { o, cam };
}

/** The reference chain of a practice scene: M_object→world and M_world→view from three.js, M_projection from gl-matrix / three.js. */
function reference(s: PracticeScene) {
  const p = s.params;
  const { o, cam } = threeModelView(p);
  const api = API_INFO[p.api!];
  const zo = api.range === 'ZO';
  const pr = p.projection;
  const b = pr.kind === 'orthographic' ? pr.orthographic : pr.frustum;
  let P: number[];
  if (pr.kind === 'perspective')
    P = Array.from(
      (zo ? mat4.perspectiveZO : mat4.perspectiveNO)(
        out16(),
        pr.perspective.fovyDeg * DEG,
        pr.perspective.aspect,
        pr.perspective.near,
        pr.perspective.far,
      ) as Float64Array,
    );
  else if (pr.kind === 'frustum')
    P = zo
      ? new Matrix4().makePerspective(b.left, b.right, b.top, b.bottom, b.near, b.far, WebGPUCoordinateSystem).elements
      : Array.from(mat4.frustum(out16(), b.left, b.right, b.bottom, b.top, b.near, b.far) as Float64Array);
  else
    P = Array.from(
      (zo ? mat4.orthoZO : mat4.orthoNO)(out16(), b.left, b.right, b.bottom, b.top, b.near, b.far) as Float64Array,
    );
  // Reversed Z by hand: NO negates z' (row 2); ZO makes z' = w − z.
  if (p.depth.reversed) P = P.map((v, k) => (k % 4 === 2 ? (zo ? P[k + 1]! - v : -v) : v));
  if (api.ndcYDown) P = P.map((v, k) => (k % 4 === 1 ? -v : v));
  const vp = p.viewport;
  /** One object-space point through the chain, the division and the viewport written out. */
  const run = (q: readonly [number, number, number]) => {
    const world = vec4.transformMat4(v64(), [q[0], q[1], q[2], 1], o.matrix.elements as unknown as mat4);
    const view = vec4.transformMat4(v64(), world, cam.matrixWorldInverse.elements as unknown as mat4);
    const clip = vec4.transformMat4(v64(), view, P as unknown as mat4);
    const w = clip[3]!;
    const ndc = [clip[0]! / w, clip[1]! / w, clip[2]! / w];
    const flip = api.windowYDown !== api.ndcYDown;
    const screen = [
      vp.x + ((ndc[0]! + 1) / 2) * vp.width,
      vp.y + ((flip ? 1 - ndc[1]! : ndc[1]! + 1) / 2) * vp.height,
      zo ? vp.near + ndc[2]! * (vp.far - vp.near) : vp.near + ((ndc[2]! + 1) / 2) * (vp.far - vp.near),
    ];
    return { world: Array.from(world), view: Array.from(view), clip: Array.from(clip), ndc, screen };
  };
  return { run, P };
}

/** The faces of the view volume a view-space point is outside of, from the frustum's bounds (top: +y in view space, the image's top). */
function outsideInView(s: PracticeScene, v: readonly number[]): PlaneName[] {
  const pr = s.params.projection;
  const [x, y, z] = v as [number, number, number];
  const ortho = pr.kind === 'orthographic';
  const d = -z;
  if (!ortho && !(d > 0)) return ['behind the eye'];
  let l: number, r: number, b: number, t: number, n: number, f: number;
  if (pr.kind === 'perspective') {
    const { fovyDeg, aspect, near, far } = pr.perspective;
    t = near * Math.tan((fovyDeg * DEG) / 2);
    [l, r, b, n, f] = [-t * aspect, t * aspect, -t, near, far];
  } else ({ left: l, right: r, bottom: b, top: t, near: n, far: f } = ortho ? pr.orthographic : pr.frustum);
  const k = ortho ? 1 : d / n; // the frustum's cross-section at this depth, scaled from the near plane's
  const out: PlaneName[] = [];
  if (x < l * k) out.push('left');
  if (x > r * k) out.push('right');
  if (y < b * k) out.push('bottom');
  if (y > t * k) out.push('top');
  if (d < n) out.push('near');
  if (d > f) out.push('far');
  return out;
}

const close = (a: readonly number[], b: readonly number[], tol: number) =>
  a.length === b.length && a.every((v, i) => Math.abs(v - b[i]!) <= tol * Math.max(1, Math.abs(b[i]!)));

describe('practice scenes', () => {
  it('every seed at every level makes a valid scene, the same one each time', () => {
    fc.assert(
      fc.property(seeds, levels, (seed, level) => {
        const a = practiceScene(seed, level),
          b = practiceScene(seed, level);
        expect(a).toEqual(b);
        expect(() => makeExercise('compute', seed, level)).not.toThrow();
      }),
      { numRuns: 300 },
    );
  });

  it('level 1 is one stage with round numbers: the camera at the origin looking down −z, d = 1, whole-number positions', () => {
    fc.assert(
      fc.property(seeds, (seed) => {
        const s = practiceScene(seed, 1);
        expect(s.params.viewing.eye).toEqual([0, 0, 0]);
        expect(s.params.projection.perspective.fovyDeg).toBe(90);
        expect(trsOf(s.params.modeling).translation!.every(Number.isInteger)).toBe(true);
      }),
    );
  });

  it('level 4 brings Vulkan’s y flip or reversed Z into some scenes, and levels 3–4 an asymmetric frustum', () => {
    const scenes = Array.from({ length: 200 }, (_, i) => practiceScene(i, 4));
    expect(scenes.some((s) => s.params.api === 'vulkan')).toBe(true);
    expect(scenes.some((s) => s.params.depth.reversed)).toBe(true);
    expect(
      scenes.some(
        (s) =>
          s.params.projection.kind === 'frustum' &&
          s.params.projection.frustum.left !== -s.params.projection.frustum.right,
      ),
    ).toBe(true);
  });
});

describe('practice exercises against the references', () => {
  it('compute: the expected coordinates are the reference chain’s, in the space asked', () => {
    fc.assert(
      fc.property(seeds, levels, (seed, level) => {
        const ex = makeExercise('compute', seed, level);
        const ref = reference(ex.scene).run(vertexOf(modelById(ex.scene.model), ex.vertex));
        const want = {
          world: ref.world.slice(0, 3),
          view: ref.view.slice(0, 3),
          clip: ref.clip,
          ndc: ref.ndc,
          screen: ref.screen,
        }[ex.space!];
        expect(close(ex.expected!, want, 1e-9)).toBe(true);
        expect(ex.prompt).toContain(`±${ex.tolerance}`);
      }),
      { numRuns: 300 },
    );
  });

  it('pixel and depth: the vertex’s window position and depth by the reference viewport', () => {
    fc.assert(
      fc.property(seeds, levels, fc.constantFrom('pixel' as const, 'depth' as const), (seed, level, kind) => {
        const ex = makeExercise(kind, seed, level);
        const ref = reference(ex.scene).run(vertexOf(modelById(ex.scene.model), ex.vertex));
        expect(close(ex.expected!, kind === 'pixel' ? ref.screen.slice(0, 2) : [ref.screen[2]!], 1e-9)).toBe(true);
      }),
      { numRuns: 200 },
    );
  });

  it('clipped: the planes named are the faces of the view volume the vertex is outside of, found in view space', () => {
    let outside = 0;
    fc.assert(
      fc.property(seeds, levels, (seed, level) => {
        const ex = makeExercise('clipped', seed, level);
        const ref = reference(ex.scene).run(vertexOf(modelById(ex.scene.model), ex.vertex));
        const want = outsideInView(ex.scene, ref.view);
        expect([...ex.planes!].sort()).toEqual([...want].sort());
        if (want.length) outside++;
        // Not on a face, where kept or cut would turn on a rounding: its reference NDC at least 0.01 from every face (in front of the eye).
        if (ref.clip[3]! > 0) {
          const low = API_INFO[ex.scene.params.api!].range === 'ZO' ? 0 : -1;
          const [x, y, z] = ref.ndc as [number, number, number];
          for (const gap of [x + 1, x - 1, y + 1, y - 1, z - low, z - 1])
            expect(Math.abs(gap)).toBeGreaterThan(0.01 - 1e-9);
        }
      }),
      // (The first example is a seed that once posed a vertex on the eye's plane, w = 4 × 10⁻¹⁶: kept as a fixed case.)
      { numRuns: 400, examples: [[2833658112, 4]] },
    );
    expect(outside).toBeGreaterThan(0); // the property saw vertices cut off, not only kept ones
  });

  it('every kind that poses a vertex keeps it off the eye’s plane: its reference w is EYE_MARGIN or more', () => {
    let checked = 0;
    fc.assert(
      fc.property(
        seeds,
        levels,
        fc.constantFrom(...(['compute', 'pixel', 'depth', 'clipped', 'matrix', 'shader'] as const)),
        (seed, level, kind) => {
          const ex = makeExercise(kind, seed, level);
          const ref = reference(ex.scene).run(vertexOf(modelById(ex.scene.model), ex.vertex));
          expect(ref.clip[3], `${kind}:${seed}:${level}`).toBeGreaterThan(EYE_MARGIN);
          checked++;
        },
      ),
      { numRuns: 400, examples: [[2833658112, 4, 'clipped']] },
    );
    expect(checked).toBe(400); // (the fixed case among the runs)
  });

  it('clipped: under Vulkan’s y flip and reversed Z, a point above the frustum is outside “top” and one before the near plane “near”', () => {
    const found = { vulkan: 0, reversed: 0 };
    for (let seed = 0; seed < 400; seed++) {
      const s = practiceScene(seed, 4);
      const key = s.params.api === 'vulkan' ? 'vulkan' : s.params.depth.reversed ? 'reversed' : null;
      if (!key || s.params.projection.kind === 'orthographic') continue;
      found[key]++;
      const { P } = reference(s);
      const pl = practicePipeline(s);
      const n =
        s.params.projection.kind === 'perspective'
          ? s.params.projection.perspective.near
          : s.params.projection.frustum.near;
      for (const [view, want] of [
        [[0, 100, -5, 1], ['top']],
        [[0, -100, -5, 1], ['bottom']],
        [[0, 0, -n / 2, 1], ['near']],
        [[0, 0, -1000, 1], ['far']],
        [[0, 0, 3, 1], ['behind the eye']],
      ] as const) {
        expect(outsideInView(s, view)).toEqual(want);
        const clip = vec4.transformMat4(v64(), view as unknown as vec4, P as unknown as mat4);
        expect(outsidePlanes(Array.from(clip) as [number, number, number, number], pl)).toEqual(want);
      }
    }
    expect(found.vulkan).toBeGreaterThan(0);
    expect(found.reversed).toBeGreaterThan(0);
  });

  it('which matrix: one option is the reference M_projection, and every other one changes the image by at least 4 px', () => {
    fc.assert(
      fc.property(seeds, levels, (seed, level) => {
        const ex = makeExercise('matrix', seed, level);
        const { P, run } = reference(ex.scene);
        const rowsOf = (m: readonly number[]) => [0, 1, 2, 3].map((i) => [0, 1, 2, 3].map((j) => m[j * 4 + i]!));
        const refRows = rowsOf(P);
        expect(ex.options!.length).toBe(4);
        for (const o of ex.options!)
          expect(
            Math.abs(
              mat4.determinant(
                new Float64Array(o.rows[0]!.flatMap((_, j) => o.rows.map((r) => r[j]!))) as unknown as mat4,
              ),
            ),
          ).toBeGreaterThan(1e-9);
        const same = ex.options!.map((o) => close(o.rows.flat(), refRows.flat(), 1e-12));
        expect(same.filter(Boolean).length).toBe(1);
        expect(same[ex.answerIndex!]).toBe(true);
        // The image of every vertex under an option, by the reference viewport.
        const m = modelById(ex.scene.model);
        const vp = ex.scene.params.viewport;
        const api = API_INFO[ex.scene.params.api!];
        const image = (rows: number[][]) =>
          Array.from({ length: vertexCount(m) }, (_, i) => {
            const v = run(vertexOf(m, i)).view;
            const c = rows.map((r) => r[0]! * v[0]! + r[1]! * v[1]! + r[2]! * v[2]! + r[3]! * v[3]!);
            if (!(c[3]! > 0)) return null;
            const flip = api.windowYDown !== api.ndcYDown;
            return [
              vp.x + ((c[0]! / c[3]! + 1) / 2) * vp.width,
              vp.y + ((flip ? 1 - c[1]! / c[3]! : c[1]! / c[3]! + 1) / 2) * vp.height,
            ];
          });
        const right = image(refRows);
        ex.options!.forEach((o, k) => {
          if (k === ex.answerIndex) return;
          const img = image(o.rows.map((r) => [...r]));
          const d = Math.max(
            ...img.map((p, i) =>
              !p || !right[i]
                ? p === right[i]
                  ? 0
                  : Infinity
                : Math.hypot(p[0]! - right[i]![0]!, p[1]! - right[i]![1]!),
            ),
          );
          expect(d).toBeGreaterThanOrEqual(MIN_IMAGE_DIFFERENCE_PX);
        });
      }),
      { numRuns: 200 },
    );
  });
});

describe('checking answers', () => {
  it('the right numbers are right; each wrong component is named with the way it is off, never by how much', () => {
    const v = checkNumbers([1, 2, 3], [1.004, 2.5, 2.9], 0.01, ['x', 'y', 'z']);
    expect(v.correct).toBe(false);
    expect(v.message).toBe('y is too large; z is too small; x is right (each within ±0.01 is right).');
    expect(v.parts).toEqual([
      { name: 'x', ok: true, direction: 'right' },
      { name: 'y', ok: false, direction: 'too large' },
      { name: 'z', ok: false, direction: 'too small' },
    ]);
    expect(checkNumbers([1, 2, 3], [1.004, 2, 3.01], 0.01, ['x', 'y', 'z']).correct).toBe(true);
  });

  it('an answer built from the expected numbers is right, and one nudged past the tolerance is not', () => {
    fc.assert(
      fc.property(
        seeds,
        levels,
        fc.constantFrom('compute' as const, 'pixel' as const, 'depth' as const),
        fc.boolean(),
        (seed, level, kind, nudge) => {
          const ex = makeExercise(kind, seed, level);
          const got = ex.expected!.map((e, i) => (nudge && i === 0 ? e + ex.tolerance! * 2 : e));
          expect(checkAnswer(ex, { numbers: got }).correct).toBe(!nudge);
        },
      ),
    );
  });

  it('bad answers (text turned NaN, too few numbers, huge, the wrong shape) get a message and are not right', () => {
    const ex = makeExercise('compute', 7, 2);
    for (const numbers of [[NaN, 1, 2], [1], [Infinity, 0, 0, 0], [1e300, 1e300, 1e300, 1e300]]) {
      const v = checkAnswer(ex, { numbers });
      expect(v.correct).toBe(false);
      expect(v.message.length).toBeGreaterThan(5);
    }
    expect(checkAnswer(ex, { option: 1 }).message).toBe('This question wants numbers.');
    const m = makeExercise('matrix', 7, 2);
    expect(checkAnswer(m, { option: 99 }).correct).toBe(false);
    expect(checkAnswer(m, { option: m.answerIndex! }).correct).toBe(true);
    const wrong = (m.answerIndex! + 1) % m.options!.length;
    expect(checkAnswer(m, { option: wrong }).message).toContain(m.options![wrong]!.label);
  });

  it('clipped: “kept” is right exactly when no plane cuts the vertex, and any plane it is outside of is right', () => {
    fc.assert(
      fc.property(seeds, levels, (seed, level) => {
        const ex = makeExercise('clipped', seed, level);
        expect(checkAnswer(ex, { kept: true }).correct).toBe(ex.planes!.length === 0);
        for (const p of ex.planes!) expect(checkAnswer(ex, { plane: p }).correct).toBe(true);
        const inside = (['left', 'right', 'bottom', 'top', 'near', 'far'] as const).filter(
          (p) => !ex.planes!.includes(p),
        );
        for (const p of inside) expect(checkAnswer(ex, { plane: p }).correct).toBe(false);
      }),
    );
  });
});

describe('practice links', () => {
  it('a set round-trips through its link', () => {
    fc.assert(
      fc.property(
        fc.uniqueArray(fc.constantFrom(...PRACTICE_KINDS), { minLength: 1, maxLength: 7 }),
        fc.integer({ min: 1, max: MAX_SET }),
        levels,
        seeds,
        fc.option(fc.constantFrom(...PRACTICE_MODELS), { nil: undefined }),
        (kinds, count, level, seed, model) => {
          const set = { kinds, count, level: level as Level, seed, ...(model ? { model } : {}) };
          expect(parsePractice(encodePractice(set))).toEqual({ set });
        },
      ),
    );
  });

  it('one exercise is kind:seed (level 2) or kind:seed:level; a set gives count exercises of its kinds in turn, the same each time', () => {
    expect(parsePractice('pixel:42')).toEqual({ set: { kinds: ['pixel'], count: 1, level: 2, seed: 42 } });
    const got = parsePractice('set:compute,matrix:4:3:9');
    expect('set' in got).toBe(true);
    if (!('set' in got)) return;
    const a = exercisesOf(got.set),
      b = exercisesOf(got.set);
    expect(a.map((e) => e.kind)).toEqual(['compute', 'matrix', 'compute', 'matrix']);
    expect(a.map((e) => e.seed)).toEqual(b.map((e) => e.seed));
    expect(a.every((e) => e.level === 3)).toBe(true);
  });

  it('a broken link says what is wrong', () => {
    for (const [v, says] of [
      ['nope:1', 'not a kind'],
      ['pixel:x', 'seed'],
      ['pixel:1:9', 'level'],
      ['set::3:2:1', 'kinds'],
      ['set:pixel:0:2:1', 'count'],
      ['set:pixel:99:2:1', 'count'],
      ['set:pixel:3:5:1', 'level'],
      ['set:pixel,foo:3:2:1', 'not foo'],
      ['set:pixel:3:2:', 'seed'],
    ] as const) {
      const r = parsePractice(v);
      expect('problem' in r ? r.problem : '').toContain(says);
    }
  });
});

describe('the parts of an answer in numbers, as the fields are labelled and the verdict names them', () => {
  it('names each coordinate of its space, with px for a window x and y', () => {
    const labels = (kind: 'compute' | 'pixel' | 'depth', space?: 'world' | 'clip' | 'screen') =>
      answerParts({ kind, space }).map((p) => (p.unit ? `${p.name} (${p.unit})` : p.name));
    expect(labels('compute', 'world')).toEqual(['x', 'y', 'z']);
    expect(labels('compute', 'clip')).toEqual(['x', 'y', 'z', 'w']);
    expect(labels('compute', 'screen')).toEqual(['x (px)', 'y (px)', 'depth']);
    expect(labels('pixel')).toEqual(['x (px)', 'y (px)']);
    expect(labels('depth')).toEqual(['depth']);
  });
});

/**
 * The picture (window x, y per vertex) of a practice scene with one stage's
 * matrix typed in, by the reference chain: the other two stages from
 * three.js / gl-matrix, the typed one as given, the division and the
 * viewport written out.
 */
function referencePicture(
  s: PracticeScene,
  stage: 'modeling' | 'viewing' | 'projection',
  rows: readonly (readonly number[])[],
) {
  const p = s.params;
  const { o, cam } = threeModelView(p);
  const colMajor = (r: readonly (readonly number[])[]) =>
    [0, 1, 2, 3].flatMap((j) => [0, 1, 2, 3].map((i) => r[i]![j]!)) as unknown as mat4;
  const M = stage === 'modeling' ? colMajor(rows) : (o.matrix.elements as unknown as mat4);
  const V = stage === 'viewing' ? colMajor(rows) : (cam.matrixWorldInverse.elements as unknown as mat4);
  const P =
    stage === 'projection'
      ? colMajor(rows)
      : (reference({ ...s, params: { ...p, projection: { ...p.projection, matrix: null } } }).P as unknown as mat4);
  const api = API_INFO[p.api!];
  const vp = p.viewport;
  const m = modelById(s.model);
  return Array.from({ length: vertexCount(m) }, (_, i) => {
    const q = vertexOf(m, i);
    const clip = vec4.transformMat4(
      v64(),
      vec4.transformMat4(v64(), vec4.transformMat4(v64(), [q[0], q[1], q[2], 1], M), V),
      P,
    );
    const w = clip[3]!;
    if (!(w > 0)) return null;
    const flip = api.windowYDown !== api.ndcYDown;
    return [
      vp.x + ((clip[0]! / w + 1) / 2) * vp.width,
      vp.y + ((flip ? 1 - clip[1]! / w : clip[1]! / w + 1) / 2) * vp.height,
      clip,
    ] as const;
  });
}
const farthest = (a: ReturnType<typeof referencePicture>, b: ReturnType<typeof referencePicture>) =>
  Math.max(
    ...a.map((p, i) => (!p || !b[i] ? (p === b[i] ? 0 : Infinity) : Math.hypot(p[0] - b[i]![0], p[1] - b[i]![1]))),
  );

describe('repair: one wrong cell, found and fixed', () => {
  it('the matrix shown is the reference stage matrix (to the 3 decimals shown) with exactly one cell changed, and that change moves the picture', () => {
    fc.assert(
      fc.property(seeds, levels, (seed, level) => {
        const ex = makeExercise('repair', seed, level);
        const r = ex.repair!;
        if (level === 1) expect(r.stage).toBe('projection');
        const s = ex.scene;
        // The posed scene has the wrong matrix typed in: M_object→world as its one typed step, the others as the stage's matrix.
        if (r.stage === 'modeling') expect(s.params.modeling.steps).toEqual([{ kind: 'matrix', rows: r.wrong }]);
        else expect(s.params[r.stage].matrix).toEqual(r.wrong);
        // The right matrix, by the references (three.js's Object3D and camera, gl-matrix's projection) from the scene before it was typed.
        const { P } = reference({ ...s, params: r.params });
        const { o, cam } = threeModelView(r.params);
        const e =
          r.stage === 'modeling' ? o.matrix.elements : r.stage === 'viewing' ? cam.matrixWorldInverse.elements : P;
        for (let i = 0; i < 4; i++)
          for (let j = 0; j < 4; j++)
            expect(Math.abs(r.right[i]![j]! - e[j * 4 + i]!)).toBeLessThanOrEqual(5e-4 + 1e-12);
        const changed = r.right
          .flatMap((row, i) => row.map((v, j) => (v !== r.wrong[i]![j] ? [i, j] : null)))
          .filter(Boolean);
        expect(changed).toEqual([r.cell]);
        expect(
          farthest(
            referencePicture({ ...s, params: r.params }, r.stage, r.wrong),
            referencePicture({ ...s, params: r.params }, r.stage, r.right),
          ),
        ).toBeGreaterThanOrEqual(MIN_WRONG_PX);
      }),
      { numRuns: 60 },
    );
  });

  it('is solvable: the wrong cell set to its right value gives the target picture, and the check says right', () => {
    fc.assert(
      fc.property(seeds, levels, (seed, level) => {
        const ex = makeExercise('repair', seed, level);
        const r = ex.repair!;
        const fixed = r.wrong.map((row, i) =>
          row.map((v, j) => (i === r.cell[0] && j === r.cell[1] ? r.right[i]![j]! : v)),
        );
        expect(
          farthest(
            referencePicture({ ...ex.scene, params: r.params }, r.stage, fixed),
            referencePicture({ ...ex.scene, params: r.params }, r.stage, r.right),
          ),
        ).toBeLessThan(1e-9);
        expect(checkAnswer(ex, { matrix: fixed as never }).correct).toBe(true);
        expect(checkAnswer(ex, { matrix: r.wrong }).correct).toBe(false);
      }),
      { numRuns: 60 },
    );
  });

  it('has one solution: no other single cell, at any value, brings the picture within 3 px of the target (solved by hand from the reference clip coordinates)', () => {
    fc.assert(
      fc.property(seeds, levels, (seed, level) => {
        const ex = makeExercise('repair', seed, level);
        const r = ex.repair!;
        const target = referencePicture({ ...ex.scene, params: r.params }, r.stage, r.right);
        const vp = ex.scene.params.viewport;
        const api = API_INFO[ex.scene.params.api!];
        const flip = api.windowYDown !== api.ndcYDown;
        const rowsWith = (i: number, j: number, v: number) =>
          r.wrong.map((row, a) => row.map((x, b) => (a === i && b === j ? v : x)));
        const cells = (r.stage === 'projection' ? [0, 1, 2, 3] : [0, 1, 2]).flatMap((i) =>
          [0, 1, 2, 3].map((j) => [i, j] as const),
        );
        for (const [i, j] of cells) {
          if (i === r.cell[0] && j === r.cell[1]) continue;
          // Clip coordinates are affine in the cell: clip(c₀ + u) = clip(c₀) + u·g; solve each vertex's x_ndc or y_ndc = target's for u.
          const c0 = r.wrong[i]![j]!;
          const a = referencePicture({ ...ex.scene, params: r.params }, r.stage, rowsWith(i, j, c0));
          const b = referencePicture({ ...ex.scene, params: r.params }, r.stage, rowsWith(i, j, c0 + 1));
          const tries: number[] = [];
          target.forEach((t, k) => {
            if (!t || !a[k] || !b[k]) return;
            const ca = a[k]![2],
              cb = b[k]![2];
            const ndc = [
              ((t[0] - vp.x) / vp.width) * 2 - 1,
              flip ? 1 - ((t[1] - vp.y) / vp.height) * 2 : ((t[1] - vp.y) / vp.height) * 2 - 1,
            ];
            for (const axis of [0, 1]) {
              const den = cb[axis]! - ca[axis]! - ndc[axis]! * (cb[3]! - ca[3]!);
              if (Math.abs(den) > 1e-12) tries.push(c0 + (ndc[axis]! * ca[3]! - ca[axis]!) / den);
            }
          });
          for (const v of tries)
            expect(
              farthest(referencePicture({ ...ex.scene, params: r.params }, r.stage, rowsWith(i, j, v)), target),
            ).toBeGreaterThan(3);
        }
      }),
      { numRuns: 40 },
    );
  });

  it('says what is off: a right cell changed is named with its value, the wrong cell at a wrong value which way, a singular matrix why', () => {
    const ex = makeExercise('repair', 7, 2);
    const r = ex.repair!;
    const [wi, wj] = r.cell;
    // Another cell changed (the first editable one that is not the wrong one).
    const [oi, oj] = wi === 0 && wj === 0 ? [0, 1] : [0, 0];
    const other = r.wrong.map((row, i) => row.map((v, j) => (i === oi && j === oj ? v + 1 : v)));
    const v1 = checkAnswer(ex, { matrix: other as never });
    expect(v1.correct).toBe(false);
    expect(v1.message).toContain(`row ${oi + 1}, column ${oj + 1} was right as it was`);
    const near = r.wrong.map((row, i) => row.map((v, j) => (i === wi && j === wj ? r.right[i]![j]! + 0.25 : v)));
    const v2 = checkAnswer(ex, { matrix: near as never });
    expect(v2.correct).toBe(false);
    expect(v2.message).toContain(`row ${wi + 1}, column ${wj + 1} is the wrong cell`);
    expect(v2.message).toContain('is not its value: it is too large');
    expect(v2.message).not.toMatch(/off by/);
    // (M_projection with a row of zeros: level 1's stage is M_projection.)
    const one = makeExercise('repair', 7, 1);
    const zero = one.repair!.wrong.map((row, i) => row.map((v) => (i === 1 ? 0 : v)));
    const v3 = checkAnswer(one, { matrix: zero as never });
    expect(v3.correct).toBe(false);
    expect(v3.message).toMatch(/singular|det/);
    expect(checkAnswer(ex, { numbers: [1, 2] }).correct).toBe(false);
  });
});

describe('set up: a goal met by moving parameters', () => {
  it('the solution meets the goal by the reference chain, the scene as posed does not, and the check tells them apart', () => {
    const goals = new Set<string>();
    fc.assert(
      fc.property(seeds, levels, (seed, level) => {
        const ex = makeExercise('setup', seed, level);
        const { goal, solution } = ex.setup!;
        goals.add(goal.kind);
        const sol: PracticeScene = { model: ex.scene.model, params: solution };
        const m = modelById(ex.scene.model);
        const n = vertexCount(m);
        const ref = reference(sol);
        if (goal.kind === 'near' || goal.kind === 'far') {
          const d = Array.from({ length: n }, (_, i) => -ref.run(vertexOf(m, i)).view[2]!);
          const plane = solution.projection[solution.projection.kind][goal.kind];
          // (The nearest or farthest vertex: another at the same depth may come out an ulp nearer by the reference's arithmetic.)
          if (goal.kind === 'near') {
            expect(d[goal.vertex]! - Math.min(...d)).toBeLessThanOrEqual(1e-9);
            expect(plane).toBeLessThanOrEqual(d[goal.vertex]!);
            expect(d[goal.vertex]! - plane).toBeLessThanOrEqual(goal.within);
          } else {
            expect(Math.max(...d) - d[goal.vertex]!).toBeLessThanOrEqual(1e-9);
            expect(plane).toBeGreaterThanOrEqual(d[goal.vertex]!);
            expect(plane - d[goal.vertex]!).toBeLessThanOrEqual(goal.within);
          }
        } else if (goal.kind === 'pixel') {
          const s = ref.run(vertexOf(m, goal.vertex)).screen;
          expect(Math.hypot(s[0]! - goal.at[0], s[1]! - goal.at[1])).toBeLessThanOrEqual(goal.tolerance);
        } else {
          const xs = Array.from({ length: n }, (_, i) => ref.run(vertexOf(m, i)).screen[0]!);
          expect(Math.abs(Math.max(...xs) - Math.min(...xs) - goal.px)).toBeLessThanOrEqual(goal.tolerance);
        }
        expect(checkAnswer(ex, { params: solution }).correct).toBe(true);
        expect(checkAnswer(ex, { params: ex.scene.params }).correct).toBe(false);
      }),
      { numRuns: 150 },
    );
    expect([...goals].sort()).toEqual(['far', 'near', 'pixel', 'width']);
  });

  it('says what is off and which way, never by how much: a near plane that cuts, one too far in front', () => {
    let ex = makeExercise('setup', 0, 2);
    for (let s = 1; ex.setup!.goal.kind !== 'near'; s++) ex = makeExercise('setup', s, 2);
    const goal = ex.setup!.goal as { kind: 'near'; vertex: number; within: number };
    const p = ex.scene.params;
    const d = -reference(ex.scene).run(vertexOf(modelById(ex.scene.model), goal.vertex)).view[2]!;
    const at = (near: number) => ({
      ...p,
      projection: { ...p.projection, perspective: { ...p.projection.perspective, near } },
    });
    const cut = checkAnswer(ex, { params: at(d + 0.3) });
    expect(cut.correct).toBe(false);
    expect(cut.message).toContain(`behind vertex ${goal.vertex}: it cuts it`);
    const far = checkAnswer(ex, { params: at(d - 0.5) });
    expect(far.correct).toBe(false);
    expect(far.message).toContain(`more than ${goal.within} in front of vertex ${goal.vertex}`);
    // Neither says the vertex's depth nor the distance to it, from which n would follow: no number but the vertex's,
    // the margin the prompt gave and the student's own n.
    const numbers = (m: string) => (m.match(/\d+(?:\.\d+)?/g) ?? []).map(Number);
    const own = (m: string) => Number(/n = (-?[\d.]+)/.exec(m)![1]);
    for (const wrong of [cut, far])
      expect(
        numbers(wrong.message).filter((x) => x !== goal.vertex && x !== goal.within && x !== own(wrong.message)),
      ).toEqual([]);
    expect(checkAnswer(ex, { params: at(d - 0.02) }).correct).toBe(true);
    expect(checkAnswer(ex, { numbers: [1] }).correct).toBe(false);
  });
});

describe('set up: a wrong pixel or width says which way, by the reference chain, and no number that gives it', () => {
  const numbers = (m: string) => (m.match(/\d+(?:\.\d+)?/g) ?? []).map(Number);
  it('a vertex off its pixel: each coordinate too large or too small as the reference puts it; a picture too wide or too narrow', () => {
    const checked = { pixel: 0, width: 0, ways: new Set<string>() };
    for (let seed = 0; seed < 120; seed++) {
      const ex = makeExercise('setup', seed, 2);
      const goal = ex.setup!.goal;
      const m = modelById(ex.scene.model);
      const ref = reference(ex.scene);
      const verdict = checkAnswer(ex, { params: ex.scene.params });
      if (goal.kind === 'pixel') {
        const s = ref.run(vertexOf(m, goal.vertex)).screen;
        const way = (off: number) =>
          Math.abs(off) <= goal.tolerance / 2 ? 'is near enough' : off > 0 ? 'is too large' : 'is too small';
        const [wx, wy] = [way(s[0]! - goal.at[0]), way(s[1]! - goal.at[1])];
        expect(verdict.message).toContain(`its x ${wx}, its y ${wy}`);
        checked.ways.add(`${wx} ${wy}`);
        // (Where it landed is not said: with the target, it would give the offset.)
        expect(numbers(verdict.message).sort()).toEqual([goal.vertex, ...goal.at, goal.tolerance].sort());
        checked.pixel++;
      } else if (goal.kind === 'width') {
        const xs = Array.from({ length: vertexCount(m) }, (_, i) => ref.run(vertexOf(m, i)).screen[0]!);
        const wide = Math.max(...xs) - Math.min(...xs) > goal.px;
        expect(verdict.message).toBe(
          `The picture is too ${wide ? 'wide' : 'narrow'} (${goal.px} ± ${goal.tolerance} px is right).`,
        );
        checked.width++;
      }
    }
    expect(checked.pixel).toBeGreaterThanOrEqual(5);
    expect(checked.width).toBeGreaterThanOrEqual(5);
    expect(checked.ways.size).toBeGreaterThanOrEqual(2);
  });
});

describe('practice on a model of the student’s choosing', () => {
  it('a set may be on any model but the million triangles, named in its link; a bad one is said', () => {
    expect(parsePractice('set:compute,repair:4:2:9:sphere')).toEqual({
      set: { kinds: ['compute', 'repair'], count: 4, level: 2, seed: 9, model: 'sphere' },
    });
    expect(parsePractice('pixel:42:3:file')).toEqual({
      set: { kinds: ['pixel'], count: 1, level: 3, seed: 42, model: 'file' },
    });
    expect(parsePractice('set:compute:4:2:9:mesh-1m')).toMatchObject({
      problem: expect.stringContaining('not a model to practise on'),
    });
    expect(parsePractice('pixel:42:3:cube:extra')).toMatchObject({
      problem: expect.stringContaining('too many parts'),
    });
    for (const ex of exercisesOf({ kinds: [...PRACTICE_KINDS], count: 7, level: 2, seed: 3, model: 'sphere' }))
      expect(ex.scene.model).toBe('sphere');
  });

  it('an OBJ file’s vertex is asked for by its number and its v line, and the answer is that vertex’s, by the reference chain', () => {
    // A file as the page registers it: vertex k is the file's line v k + 1 (kept as the file lists them).
    const verts = [0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1, -1, 0.5, 0.2];
    registerModel({
      id: 'file',
      title: 'my.obj',
      vertices: new Float64Array(verts),
      triangles: new Uint32Array([0, 1, 2, 0, 1, 3, 0, 3, 2, 1, 2, 3, 4, 1, 2, 5, 0, 2]),
      triangleColors: new Float32Array(18).fill(0.5),
      numbered: true,
      objNumbering: true,
    });
    for (let seed = 0; seed < 20; seed++) {
      const ex = makeExercise('compute', seed, 2, 'file');
      expect(ex.scene.model).toBe('file');
      expect(ex.prompt).toContain(`ertex ${ex.vertex} (line v ${ex.vertex + 1} of the file)`);
      const q = verts.slice(3 * ex.vertex, 3 * ex.vertex + 3) as [number, number, number];
      const t = reference(ex.scene).run(q);
      const want = { world: t.world.slice(0, 3), view: t.view.slice(0, 3), clip: t.clip, ndc: t.ndc, screen: t.screen }[
        ex.space!
      ];
      expect(close(ex.expected!, want, 1e-9)).toBe(true);
    }
  });
});
