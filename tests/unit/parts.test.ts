import { beforeAll, describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { mat4, vec4 } from 'gl-matrix';
import { worldFromEachPart, MAX_PARTS, type Part } from '../../src/core/parts/parts';
import { checkParts } from '../../src/core/parts/check';
import { computePipeline, pipelineOfPart } from '../../src/core/pipeline/pipeline';
import type { ModelingStep } from '../../src/core/pipeline/modeling';
import type { Problem } from '../../src/core/pipeline/validate';
import { PART_PRESETS } from '../../src/core/parts/presets';
import { freshName, subtreeOf, treeOrder, withoutSubtree } from '../../src/core/parts/tree';
import { defaultDocument } from '../../src/state/document';
import { createStore } from '../../src/state/store';
import { decodeQuery, encodeQuery, applyLink } from '../../src/state/url';
import { readParts, writeParts } from '../../src/state/partsLink';
import { loadPartsSupport } from '../../src/state/partModels';
import { glMatrixProduct, threeWorldOfParts } from '../browser/reference';
import { expectClose } from './helpers';
import { makeExercise } from '../../src/core/practice/exercise';
import { checkAnswer } from '../../src/core/practice/check';
import { LEVELS } from '../../src/core/practice/scene';
import { modelById, vertexOf, type ModelId } from '../../src/core/models/models';

beforeAll(() => loadPartsSupport());

/**
 * How far out of the view volume each part's farthest vertex is, max(|x|, |y|, |z|) / w (≤ 1: inside), by
 * gl-matrix's lookAt and perspective and three.js's scene graph (OpenGL's depth range).
 */
function reachOfParts(
  parts: readonly Part[],
  viewing: { eye: readonly number[]; target: readonly number[]; up: readonly number[] },
  { fovyDeg, aspect, near, far }: { fovyDeg: number; aspect: number; near: number; far: number },
): [string, number][] {
  const v3 = (a: readonly number[]) => [a[0]!, a[1]!, a[2]!] as [number, number, number];
  const clipFromWorld = mat4.multiply(
    new Float64Array(16),
    mat4.perspective(new Float64Array(16), (fovyDeg * Math.PI) / 180, aspect, near, far),
    mat4.lookAt(new Float64Array(16), v3(viewing.eye), v3(viewing.target), v3(viewing.up)),
  );
  const world = threeWorldOfParts(parts);
  return parts.map((p, i) => {
    const m = modelById(p.model as ModelId);
    const clipFromObject = mat4.multiply(new Float64Array(16), clipFromWorld, Float64Array.from(world[i]!));
    let reach = 0;
    for (let v = 0; v < m.vertices.length / 3; v++) {
      const [x, y, z, w] = vec4.transformMat4(new Float64Array(4), [...vertexOf(m, v), 1], clipFromObject);
      reach = Math.max(reach, w! > 0 ? Math.max(Math.abs(x!), Math.abs(y!), Math.abs(z!)) / w! : Infinity);
    }
    return [p.name, reach];
  });
}

const step = fc.oneof(
  fc.record({
    kind: fc.constant('translate' as const),
    by: fc.tuple(fc.integer({ min: -3, max: 3 }), fc.integer({ min: -3, max: 3 }), fc.integer({ min: -3, max: 3 })),
  }),
  fc.record({
    kind: fc.constant('rotate' as const),
    axis: fc.constantFrom('x' as const, 'y' as const, 'z' as const),
    deg: fc.integer({ min: -180, max: 180 }),
  }),
  fc.record({ kind: fc.constant('scale' as const), by: fc.constantFrom([1, 1, 1], [2, 2, 2], [0.5, 1, 2]) }),
);
/** A tree of 1 to 8 parts: each parent an earlier part or none. */
const tree = fc.integer({ min: 1, max: MAX_PARTS }).chain((n) =>
  fc.tuple(
    ...Array.from({ length: n }, (_, i) =>
      fc.record({
        name: fc.constant(`part ${i}`),
        model: fc.constant('cube'),
        parent: i === 0 ? fc.constant(null) : fc.option(fc.integer({ min: 0, max: i - 1 }), { nil: null }),
        modeling: fc.record({ steps: fc.array(step, { maxLength: 4 }) }),
      }),
    ),
  ),
);

describe('a part’s M_object→world is its parents’ product times its own', () => {
  it('property: every part of a random tree, against three.js’s Object3D.updateMatrixWorld', () => {
    fc.assert(
      fc.property(tree, (parts: Part[]) => {
        const reference = threeWorldOfParts(parts);
        for (const [i, m] of worldFromEachPart(parts).entries()) expectClose(m, reference[i]!, 1e-9);
      }),
    );
  });

  it('each preset, through the pipeline of each of its parts, against three.js and against gl-matrix by hand', () => {
    const base = defaultDocument();
    for (const preset of PART_PRESETS) {
      const reference = threeWorldOfParts(preset.parts);
      preset.parts.forEach((p, i) => {
        const r = computePipeline({ ...base, parts: preset.parts, part: i, modeling: p.modeling });
        if (!r.ok) throw new Error(r.problems.map((e) => e.message).join(' '));
        expectClose(r.pipeline.worldFromObject, reference[i]!, 1e-9);
        // The part in hand's pipeline places every other part as three.js does.
        for (const j of preset.parts.keys())
          expectClose(pipelineOfPart(r.pipeline, j).worldFromObject, reference[j]!, 1e-9);
      });
    }
  });

  it('each preset’s camera sees every vertex of every part, inside the default view volume (gl-matrix’s lookAt and perspective)', () => {
    const d = defaultDocument();
    // (A margin of 2 %: no part grazes the edge of the picture, nor the near and far planes.)
    for (const preset of PART_PRESETS)
      for (const [name, reach] of reachOfParts(preset.parts, preset.viewing, d.projection.perspective))
        expect(reach, `${preset.id}: ${name}`).toBeLessThan(0.98);
  });

  it('the robot arm’s hand, by hand: M_base · M_upper · M_fore · M_hand with gl-matrix’s multiply', () => {
    const arm = PART_PRESETS.find((p) => p.id === 'robot-arm')!;
    const [b, u, f, h] = arm.parts.map((p) => glMatrixProduct(p.modeling.steps));
    const hand = mat4.multiply(new Float64Array(16), mat4.multiply(new Float64Array(16), b!, u!), f!);
    mat4.multiply(hand, hand, h!);
    const r = computePipeline({ ...defaultDocument(), parts: arm.parts, part: 3, modeling: arm.parts[3]!.modeling });
    expect(r.ok).toBe(true);
    if (r.ok) {
      expectClose(r.pipeline.worldFromObject, hand, 1e-12);
      // M_parent→world is the first three; M_object→parent the hand's own.
      expectClose(r.pipeline.parentFromObject, h!, 1e-12);
    }
  });
});

describe('a tree that is not one is refused, by name', () => {
  const p = (parent: number | null, name = 'x'): Part => ({ name, model: 'cube', parent, modeling: { steps: [] } });
  const problems = (parts: Part[]) => {
    const out: Problem[] = [];
    checkParts(parts, 0, out);
    return out;
  };
  it('a cycle names its path; a parent later in the list, or itself, or not a part, says so', () => {
    const cycle = problems([p(null, 'a'), p(2, 'b'), p(1, 'c')]);
    expect(cycle.map((e) => e.path)).toEqual(['parts.1.parent', 'parts.2.parent']);
    expect(cycle[0]!.message).toContain('b → c → b');
    expect(problems([p(null), p(1, 'b')])[0]!.message).toContain('is itself');
    expect(problems([p(null), p(2, 'b'), p(null, 'c')])[0]!.message).toContain('comes later');
    expect(problems([p(null), p(7, 'b')])[0]!.message).toContain('0 to 1, not 7');
    expect(problems([p(null), p(0.5, 'b')])[0]!.message).toContain('not 0.5');
  });
  it('no part, more than 8, or a name empty or too long', () => {
    expect(problems([])[0]!.message).toContain('at least one part');
    expect(problems(Array.from({ length: 9 }, () => p(null)))[0]!.message).toContain('at most 8');
    expect(problems([p(null, '  ')])[0]!.path).toBe('parts.0.name');
    expect(problems([p(null, 'x'.repeat(41))])[0]!.path).toBe('parts.0.name');
  });
});

describe('the document keeps the part in hand and its model and modeling in step', () => {
  const arm = PART_PRESETS.find((p) => p.id === 'robot-arm')!;
  const rz = (deg: number): ModelingStep => ({ kind: 'rotate', axis: 'z', deg });

  it('a scene of one part reads as it always has; setState({ parts }) makes a tree', () => {
    const store = createStore();
    const d = store.doc.value;
    expect(d.parts).toEqual([{ name: 'model', model: 'letter-f', parent: null, modeling: d.modeling }]);
    expect(d.part).toBe(0);
    expect(store.setState({ parts: arm.parts, part: 2 })).toEqual({ ok: true });
    expect(store.doc.value.model).toBe('limb');
    expect(store.doc.value.modeling).toEqual(arm.parts[2]!.modeling);
  });

  it('model and modeling edit the part in hand; its children follow; undo brings the tree back', () => {
    const store = createStore();
    store.setState({ parts: arm.parts, part: 1 });
    const handBefore = store.pipeline.value.worldFromEachPart[3]!;
    store.setState({ modeling: { steps: [{ kind: 'translate', by: [0, 1, 0] }, rz(60)] } });
    const d = store.doc.value;
    expect(d.parts[1]!.modeling.steps[1]).toEqual(rz(60));
    expect(d.parts[0]).toEqual(arm.parts[0]);
    const edited = d.parts.map((q, i) => (i === 1 ? { ...q, modeling: { steps: [q.modeling.steps[0]!, rz(60)] } } : q));
    expectClose(store.pipeline.value.worldFromEachPart[3]!, threeWorldOfParts(edited)[3]!, 1e-9);
    expect(store.pipeline.value.worldFromEachPart[3]).not.toEqual(handBefore);
    store.setState({ model: 'sphere' });
    expect(store.doc.value.parts[1]!.model).toBe('sphere');
    store.undo();
    store.undo();
    expect(store.doc.value.parts).toEqual(arm.parts);
    expect(store.doc.value.modeling).toEqual(arm.parts[1]!.modeling);
  });

  it('switching the part in hand switches model and modeling; a new list keeps the part where it still is', () => {
    const store = createStore();
    store.setState({ parts: arm.parts, part: 3 });
    store.setState({ part: 0 });
    expect(store.doc.value.modeling).toEqual(arm.parts[0]!.modeling);
    store.setState({ part: 3 });
    store.setState({ parts: arm.parts.slice(0, 2) });
    expect(store.doc.value.part).toBe(0);
  });

  it('a bad tree or part changes nothing and says why', () => {
    const store = createStore();
    store.setState({ parts: arm.parts });
    const before = store.doc.value;
    const cycle = arm.parts.map((q, i) => (i === 1 ? { ...q, parent: 2 } : q));
    const r = store.setState({ parts: cycle });
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.errors.map((e) => e.path)).toContain('parts.1.parent');
    const why = (r: ReturnType<typeof store.setState>) => (r.ok ? [] : r.errors.map((e) => [e.path, e.message]));
    expect(why(store.setState({ part: 9 }))).toEqual([['part', 'part must be the number of a part, 0 to 3, not 9.']]);
    expect(why(store.setState({ parts: [...arm.parts, ...arm.parts, arm.parts[0]] }))).toEqual([
      ['parts', 'The scene has 9 parts; at most 8 can be shown: remove 1.'],
    ]);
    // (Part 0 is the part in hand: its model is the document's `model`, and the message says where.)
    expect(why(store.setState({ parts: [{ ...arm.parts[0]!, model: 'kettle' }] }))[0]![0]).toBe('model');
    expect(store.doc.value).toBe(before);
  });
});

describe('the link carries a tree', () => {
  it('each preset round-trips through parts= (and part=), and gives the same matrices', () => {
    for (const preset of PART_PRESETS) {
      const a = createStore();
      a.setState({ parts: preset.parts, part: 1 });
      const q = encodeQuery(a.doc.value);
      expect(q).toContain('parts=');
      expect(q).not.toContain('steps=');
      const b = createStore();
      expect(applyLink(b.setState, decodeQuery(q))).toEqual([]);
      expect(b.doc.value.parts).toEqual(a.doc.value.parts);
      expect(b.doc.value.part).toBe(1);
      for (const [i, m] of b.pipeline.value.worldFromEachPart.entries())
        expectClose(m, threeWorldOfParts(preset.parts)[i]!, 1e-9);
    }
  });

  it('a scene of one part keeps its old link; a name with the separators in it comes back as it was', () => {
    const s = createStore();
    s.setState({ modeling: { steps: [{ kind: 'translate', by: [1, 2, 3] }] } });
    expect(encodeQuery(s.doc.value)).toBe('?v=1&steps=t1,2,3');
    const parts = [{ name: 'a~b|c%d', model: 'cube' as const, parent: null, modeling: { steps: [] } }];
    expect(readParts(writeParts(parts))).toEqual(parts);
  });

  it('a link with a cycle is refused with its message, and the rest of the link applies', () => {
    const s = createStore();
    const problems = applyLink(s.setState, decodeQuery('?parts=a~cube~-~none|b~cube~2~none|c~cube~1~none&near=2'));
    expect(problems.map((p) => p.path)).toEqual(['parts']);
    expect(problems[0]!.message).toContain('leads back round');
    expect(s.doc.value.parts).toHaveLength(1);
    expect(s.doc.value.projection.perspective.near).toBe(2);
    expect(applyLink(s.setState, decodeQuery('?parts=a~kettle~-~none'))[0]!.message).toContain('the model must be');
    expect(applyLink(s.setState, decodeQuery('?parts=a~cube~x~none'))[0]!.message).toContain('parent');
  });
});

describe('the parts card’s edits keep the tree a tree', () => {
  const arm = PART_PRESETS.find((p) => p.id === 'robot-arm')!.parts;
  const car = PART_PRESETS.find((p) => p.id === 'car')!.parts;
  it('the tree’s order is depth first, each part under its parent', () => {
    const parts = [...arm, { ...arm[0]!, name: 'second base', parent: null }, { ...arm[1]!, name: 'b', parent: 4 }];
    expect(treeOrder(parts)).toEqual([
      { index: 0, depth: 0 },
      { index: 1, depth: 1 },
      { index: 2, depth: 2 },
      { index: 3, depth: 3 },
      { index: 4, depth: 0 },
      { index: 5, depth: 1 },
    ]);
  });
  it('removing a part takes what is under it, renumbers the parents, and keeps each kept part where three.js puts it', () => {
    const { parts, part } = withoutSubtree(arm, 1, 3);
    expect(parts.map((p) => p.name)).toEqual(['base']);
    expect(part).toBe(0);
    const wheels = withoutSubtree(car, 2, 4);
    expect(wheels.parts.map((p) => [p.name, p.parent])).toEqual([
      ['car', null],
      ['front left wheel', 0],
      ['back left wheel', 0],
      ['back right wheel', 0],
    ]);
    expect(wheels.part).toBe(3);
    const before = threeWorldOfParts(car);
    for (const [i, m] of threeWorldOfParts(wheels.parts).entries()) expectClose(m, before[[0, 1, 3, 4][i]!]!, 1e-12);
    expect(subtreeOf(arm, 2)).toEqual([2, 3]);
  });
  it('a new part’s name is one no part has', () => {
    expect(freshName([{ name: 'part 2' }, { name: 'x' }])).toBe('part 3');
  });
});

describe('practice, the stack: a child part’s vertex in the world', () => {
  const seeds = fc.integer({ min: 0, max: 4294967295 });
  const levels = fc.constantFrom(...LEVELS);
  /** The reference's three answers for the posed vertex: three.js's matrixWorld, the part's own steps alone, and the stack child first (gl-matrix). */
  const answers = (ex: ReturnType<typeof makeExercise>) => {
    const parts = ex.scene.params.parts!;
    const p = vertexOf(modelById(ex.scene.model), ex.vertex);
    const at = (m: ArrayLike<number>) =>
      [0, 1, 2].map((i) => m[i]! * p[0] + m[4 + i]! * p[1] + m[8 + i]! * p[2] + m[12 + i]!);
    const own = parts.map((q) => glMatrixProduct(q.modeling.steps));
    const reversed = [...own].reverse().reduce((m, x) => mat4.multiply(new Float64Array(16), m, x), mat4.create());
    return {
      right: at(threeWorldOfParts(parts)[parts.length - 1]!),
      alone: at(own[own.length - 1]!),
      reversed: at(reversed),
    };
  };

  it('the expected answer is three.js’s matrixWorld of the posed tree times the vertex; the tree is a chain of 2 (3 from level 3)', () => {
    fc.assert(
      fc.property(seeds, levels, (seed, level) => {
        const ex = makeExercise('stack', seed, level);
        const parts = ex.scene.params.parts!;
        expect(parts).toHaveLength(level >= 3 ? 3 : 2);
        expect(ex.scene.params.part).toBe(parts.length - 1);
        const { right } = answers(ex);
        for (let i = 0; i < 3; i++) expect(Math.abs(ex.expected![i]! - right[i]!)).toBeLessThan(1e-9);
        expect(checkAnswer(ex, { numbers: right.map((v) => v + 0.004) }).correct).toBe(true);
        expect(checkAnswer(ex, { numbers: right.map((v) => v + 0.02) }).correct).toBe(false);
      }),
      { numRuns: 200 },
    );
  });

  it('the stack’s camera sees the whole tree, every vertex of every part inside its view volume', () => {
    fc.assert(
      fc.property(seeds, levels, (seed, level) => {
        const ex = makeExercise('stack', seed, level);
        const { parts, viewing, projection } = ex.scene.params;
        expect(projection.kind).toBe('perspective');
        for (const [name, reach] of reachOfParts(parts!, viewing, projection.perspective))
          expect(reach, `seed ${seed}, level ${level}: ${name}`).toBeLessThan(1);
      }),
      { numRuns: 100 },
    );
  });

  it('the parents left out, and the stack multiplied child first, are named; the message holds no number of the answer', () => {
    let alone = 0,
      reversed = 0;
    fc.assert(
      fc.property(seeds, levels, (seed, level) => {
        const ex = makeExercise('stack', seed, level);
        const a = answers(ex);
        const far = (q: number[]) => q.some((v, i) => Math.abs(v - a.right[i]!) > 0.05);
        const shown = (v: number) => String(Number(v.toFixed(2)) + 0).replace('-', '−');
        for (const [given, id] of [
          [a.alone, 'parent-left-out'],
          [a.reversed, 'stack-reversed'],
        ] as const) {
          if (!far(given)) continue;
          const v = checkAnswer(ex, { numbers: given });
          expect(v.correct).toBe(false);
          expect(v.mistakes.map((m) => m.id)).toContain(id);
          expect(['parent-left-out', 'stack-reversed']).toContain(v.mistake?.id);
          // (Stage numbers are the message's own: "stage 1".)
          const words = v.message.replace(/stages? [\d, andto]+/g, '');
          for (const x of a.right) if (Math.abs(x) > 1.5) expect(words).not.toContain(shown(x));
          if (id === 'parent-left-out') alone++;
          else reversed++;
        }
      }),
      { numRuns: 200 },
    );
    expect(alone).toBeGreaterThan(150);
    expect(reversed).toBeGreaterThan(150);
  });

  it('by hand: the arm T(2, 0, 0) on a base turned Rz(90°) has its origin at (0, 2, 0) in the world', () => {
    const base = makeExercise('stack', 1, 1);
    const parts = [
      { name: 'base', model: 'cube', parent: null, modeling: { steps: [{ kind: 'rotate', axis: 'z', deg: 90 }] } },
      { name: 'arm', model: 'cube', parent: 0, modeling: { steps: [{ kind: 'translate', by: [2, 0, 0] }] } },
    ] as Part[];
    const world = threeWorldOfParts(parts)[1]!;
    expectClose([world[12]!, world[13]!, world[14]!], [0, 2, 0], 1e-12);
    const r = computePipeline({ ...base.scene.params, parts, part: 1, modeling: parts[1]!.modeling });
    expect(r.ok).toBe(true);
    if (r.ok) expectClose(r.pipeline.worldFromObject, world, 1e-12);
  });
});
