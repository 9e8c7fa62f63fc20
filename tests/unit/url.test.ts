import { DEFAULT_VERTEX_SHADER, shaderWithBody } from '../../src/core/shader/source';
import { beforeAll, describe, expect, it } from 'vitest';
import { loadPartsSupport } from '../../src/state/partModels';
import fc from 'fast-check';
import { real } from './arbitraries';
import { PARAMS, applyLink, changedParams, decodeQuery, encodeQuery } from '../../src/state/url';
import { createStore } from '../../src/state/store';
import { defaultDocument } from '../../src/state/document';
import { setShaderEngine } from '../../src/state/shaderEngine';
import { createShaderEngine } from '../../src/render/shaderRun';
import { trsOf } from './helpers';

// (A scene of more than one part is taken once the scenes of parts' code has loaded, as the page loads it.)
beforeAll(() => loadPartsSupport());

// The page's engine; without a GPU (here) it checks a shader as text only.
setShaderEngine(createShaderEngine());

/** A shader no matrix can stand for: each vertex lifted by 0.2 · sin(4x). */
const WAVE = shaderWithBody(
  'vec3 p = position;\np.y += 0.2 * sin(4.0 * p.x);\ngl_Position = projectionMatrix * viewMatrix * modelMatrix * vec4(p, 1.0);',
);

describe('the document in the URL', () => {
  it('the default scene is just the version', () => {
    expect(encodeQuery(defaultDocument())).toBe('?v=1');
  });

  it('reads a link written by hand', () => {
    const s = createStore();
    const problems = applyLink(s.setState, decodeQuery('?model=cube&fovy=60&near=1&far=10&eye=3,2,5'));
    expect(problems).toEqual([]);
    const d = s.doc.value;
    expect([
      d.model,
      d.projection.perspective.fovyDeg,
      d.projection.perspective.near,
      d.projection.perspective.far,
    ]).toEqual(['cube', 60, 1, 10]);
    expect(d.viewing.eye).toEqual([3, 2, 5]);
  });

  it('round-trips edited documents: encode, then decode into a fresh store, gives the same document', () => {
    fc.assert(
      fc.property(
        fc.record({
          // (+ 0 turns −0 into 0: a link writes both as 0)
          t: fc.tuple(
            ...([0, 1, 2].map(() => real(-9, 9).map((v) => v + 0)) as [
              fc.Arbitrary<number>,
              fc.Arbitrary<number>,
              fc.Arbitrary<number>,
            ]),
          ),
          fovy: real(5, 170),
          near: real(0.05, 4),
          kind: fc.constantFrom('perspective', 'orthographic', 'frustum'),
          range: fc.constantFrom('NO', 'ZO'),
          reversed: fc.boolean(),
          w: fc.integer({ min: 1, max: 4000 }),
          model: fc.constantFrom('letter-f', 'cube'),
        }),
        (r) => {
          const a = createStore();
          const ok = a.setState({
            model: r.model,
            probe: 3,
            modeling: { translation: r.t },
            projection: { kind: r.kind, perspective: { fovyDeg: r.fovy, near: r.near } },
            depth: { range: r.range, reversed: r.reversed },
            viewport: { width: r.w },
          });
          expect(ok).toEqual({ ok: true });
          const b = createStore();
          expect(applyLink(b.setState, decodeQuery(encodeQuery(a.doc.value)))).toEqual([]);
          expect(b.doc.value).toEqual(a.doc.value);
        },
      ),
      { numRuns: 300 },
    );
  });

  it('names each unknown or invalid parameter, keeps the defaults for those, applies the rest', () => {
    const s = createStore();
    const problems = applyLink(
      s.setState,
      decodeQuery('?fovy=abc&near=20&eye=1,2&bogus=1&__proto__=x&model=dragon&t=1,2,3'),
    );
    const by = Object.fromEntries(problems.map((p) => [p.path, p.message]));
    expect(Object.keys(by).sort()).toEqual(['__proto__', 'bogus', 'eye', 'fovy', 'model', 'near']);
    expect(by.fovy).toMatch(/“abc” is not a number/);
    expect(by.near).toMatch(/less than f/);
    expect(by.eye).toMatch(/needs 3 numbers/);
    expect(by.model).toMatch(/must be one of letter-f, cube/);
    expect(trsOf(s.doc.value.modeling).translation).toEqual([1, 2, 3]); // the valid one is applied
    expect(s.doc.value.projection.perspective.near).toBe(1.5); // the default stands
    expect(({} as Record<string, unknown>).x).toBeUndefined();
  });

  it('a typed matrix of an old link (M=, 16 numbers row by row) is one typed step, written as the step', () => {
    const a = createStore();
    const rows = [
      [1, 0.5, 0, 0],
      [0, 1, 0, 0],
      [0, 0, 1, 0],
      [0, 0, 0, 1],
    ];
    a.setState({ modeling: { matrix: rows } });
    const q = encodeQuery(a.doc.value);
    expect(q).toContain('steps=m1,0.5,0,0,0,1,0,0,0,0,1,0');
    const b = createStore();
    applyLink(b.setState, decodeQuery('?M=1,0.5,0,0,0,1,0,0,0,0,1,0,0,0,0,1'));
    expect(b.doc.value.modeling.steps).toEqual([{ kind: 'matrix', rows }]);
    const c = createStore();
    applyLink(c.setState, decodeQuery(q));
    expect(c.doc.value.modeling.steps).toEqual([{ kind: 'matrix', rows }]);
  });
});

describe('every parameter of the link', () => {
  // One hand-written value per parameter, and where it lands in the document.
  const CASES: [string, string, (d: ReturnType<typeof defaultDocument>) => unknown, unknown][] = [
    ['model', 'cube', (d) => d.model, 'cube'],
    ['t', '1,-2,3.5', (d) => trsOf(d.modeling).translation, [1, -2, 3.5]],
    ['rot', '10,20,30', (d) => trsOf(d.modeling).rotationDeg, [10, 20, 30]],
    ['scale', '2,1,-1', (d) => trsOf(d.modeling).scale, [2, 1, -1]],
    [
      'steps',
      'rz90;t1,0,0;!s2;ra0,1,1,45;m1,0,0,2,0,1,0,0,0,0,1,0',
      (d) => d.modeling.steps,
      [
        { kind: 'rotate', axis: 'z', deg: 90 },
        { kind: 'translate', by: [1, 0, 0] },
        { kind: 'scale', by: [2, 2, 2], on: false },
        { kind: 'rotate', axis: [0, 1, 1], deg: 45 },
        {
          kind: 'matrix',
          rows: [
            [1, 0, 0, 2],
            [0, 1, 0, 0],
            [0, 0, 1, 0],
            [0, 0, 0, 1],
          ],
        },
      ],
    ],
    [
      'M',
      '1,0,0,2,0,1,0,0,0,0,1,0,0,0,0,1',
      (d) => (d.modeling.steps[0]?.kind === 'matrix' ? d.modeling.steps[0].rows : null),
      [
        [1, 0, 0, 2],
        [0, 1, 0, 0],
        [0, 0, 1, 0],
        [0, 0, 0, 1],
      ],
    ],
    ['eye', '0,1,6', (d) => d.viewing.eye, [0, 1, 6]],
    ['target', '0,1,0', (d) => d.viewing.target, [0, 1, 0]],
    ['up', '0,1,0.5', (d) => d.viewing.up, [0, 1, 0.5]],
    [
      'V',
      '2,0,0,0,0,1,0,0,0,0,1,-5,0,0,0,1',
      (d) => d.viewing.matrix,
      [
        [2, 0, 0, 0],
        [0, 1, 0, 0],
        [0, 0, 1, -5],
        [0, 0, 0, 1],
      ],
    ],
    ['proj', 'orthographic', (d) => d.projection.kind, 'orthographic'],
    ['fovy', '60', (d) => d.projection.perspective.fovyDeg, 60],
    ['aspect', '2', (d) => [d.projection.perspective.aspect, d.projection.aspectLinked], [2, false]],
    ['near', '0.5', (d) => d.projection.perspective.near, 0.5],
    ['far', '50', (d) => d.projection.perspective.far, 50],
    [
      'ortho',
      '-4,4,-3,3,0.5,20',
      (d) => d.projection.orthographic,
      { left: -4, right: 4, bottom: -3, top: 3, near: 0.5, far: 20 },
    ],
    [
      'frustum',
      '-1,1,-0.5,0.5,1,30',
      (d) => d.projection.frustum,
      { left: -1, right: 1, bottom: -0.5, top: 0.5, near: 1, far: 30 },
    ],
    [
      'P',
      '1,0,0.3,0,0,1,0,0,0,0,-1.2,-2.2,0,0,-1,0',
      (d) => d.projection.matrix,
      [
        [1, 0, 0.3, 0],
        [0, 1, 0, 0],
        [0, 0, -1.2, -2.2],
        [0, 0, -1, 0],
      ],
    ],
    ['depth', 'ZO', (d) => d.depth.range, 'ZO'],
    ['reversed', '1', (d) => d.depth.reversed, true],
    ['api', 'vulkan', (d) => d.api, 'vulkan'],
    ['inf', '1', (d) => d.projection.infiniteFar, true],
    [
      'vp',
      '10,20,800,600',
      (d) => [d.viewport.x, d.viewport.y, d.viewport.width, d.viewport.height],
      [10, 20, 800, 600],
    ],
    ['vpdepth', '0.25,0.75', (d) => [d.viewport.near, d.viewport.far], [0.25, 0.75]],
    ['probe', '3', (d) => d.probe, 3],
    [
      'parts',
      'a~cube~-~t1,0,0|b%20c~sphere~0~rz90;s0.5',
      (d) => d.parts.map((p) => [p.name, p.model, p.parent, p.modeling.steps.length]),
      [
        ['a', 'cube', null, 1],
        ['b c', 'sphere', 0, 2],
      ],
    ],
    // (The part in hand needs a second part: the link names both.)
    [
      'part',
      '1&parts=a~cube~-~none|b~cube~0~t1,0,0',
      (d) => [d.part, d.model, d.modeling.steps.length],
      [1, 'cube', 1],
    ],
    ['shader', encodeURIComponent(WAVE), (d) => d.shader, WAVE],
  ];

  it('refuses a shader that cannot run, with its message, and keeps the default shader; the default’s own text is held as the default', () => {
    const a = createStore();
    const loop = shaderWithBody('for (int i = 0; i < 9; i++) {}\ngl_Position = vec4(position, 1.0);');
    const problems = applyLink(a.setState, decodeQuery(`?near=2&shader=${encodeURIComponent(loop)}`));
    expect(problems.map((p) => p.path)).toEqual(['shader']);
    expect(problems[0]!.message).toMatch(
      /line 6: A loop that runs too long .* \('for' : loops are not run on this page\)/,
    );
    expect(a.doc.value.shader).toBeNull();
    expect(a.doc.value.projection.perspective.near).toBe(2);
    const huge = `${DEFAULT_VERTEX_SHADER}//${'x'.repeat(17000)}`;
    expect(applyLink(a.setState, decodeQuery(`?shader=${encodeURIComponent(huge)}`))[0]!.message).toMatch(/16 kB/);
    expect(applyLink(a.setState, decodeQuery(`?shader=${encodeURIComponent(DEFAULT_VERTEX_SHADER)}`))).toEqual([]);
    expect(a.doc.value.shader).toBeNull();
    expect(new URLSearchParams(encodeQuery(a.doc.value)).has('shader')).toBe(false);
  });

  it('covers every parameter', () => {
    expect(CASES.map((c) => c[0]).sort()).toEqual(Object.keys(PARAMS).sort());
  });

  it.each(CASES)('%s=%s is read, and written back the same', (key, text, get, want) => {
    const a = createStore();
    expect(applyLink(a.setState, decodeQuery(`?${key}=${text}`))).toEqual([]);
    expect(get(a.doc.value)).toEqual(want);
    const written = new URLSearchParams(encodeQuery(a.doc.value));
    // The fields of links from before the steps are read, and written as the steps.
    if (['t', 'rot', 'scale', 'M'].includes(key))
      expect([written.has(key), written.has('steps')]).toEqual([false, true]);
    else if (key === 'part') expect(written.get(key)).toBe('1');
    else if (key !== 'aspect') expect(written.get(key)).toBe(decodeURIComponent(text));
    const b = createStore();
    applyLink(b.setState, decodeQuery(encodeQuery(a.doc.value)));
    expect(b.doc.value).toEqual(a.doc.value);
  });

  it('any random or hostile query: never throws, always a valid document, and every valid parameter in it is applied', () => {
    // Valid values that agree with each other and with the defaults (n < f whatever else is set).
    const valid = fc.record(
      {
        fovy: fc.integer({ min: 1, max: 179 }).map(String),
        near: real(0.01, 1.4).map(String),
        far: fc.integer({ min: 11, max: 500 }).map(String),
        t: fc
          .tuple(fc.integer({ min: -9, max: 9 }), fc.integer({ min: -9, max: 9 }), fc.integer({ min: -9, max: 9 }))
          .map((v) => v.join(',')),
        depth: fc.constantFrom('NO', 'ZO'),
        model: fc.constantFrom('letter-f', 'cube'),
      },
      { requiredKeys: [] },
    );
    const hostileKey = fc.oneof(
      fc.constantFrom(
        '__proto__',
        'constructor',
        'prototype',
        'toString',
        'hasOwnProperty',
        'valueOf',
        '__defineGetter__',
        'M[0]',
        'near.',
        '',
      ),
      fc.string(),
    );
    const hostileValue = fc.oneof(
      fc.constantFrom(
        'NaN',
        'Infinity',
        '-Infinity',
        '1e999',
        '',
        ',,,',
        '<script>alert(1)</script>',
        '{"__proto__":{"x":1}}',
        '0x10',
        '1_000',
        '\u0000',
      ),
      fc.string(),
      fc.string({ unit: 'grapheme' }),
    );
    fc.assert(
      fc.property(
        valid,
        fc.array(fc.tuple(hostileKey, hostileValue), { maxLength: 8 }),
        fc.boolean(),
        (good, junk, junkFirst) => {
          // Junk may name a real parameter: then it must not shadow the valid one, so those keys are left out of the junk.
          const junkOk = junk.filter(([k]) => !(k in good));
          const q = new URLSearchParams(
            junkFirst ? [...junkOk, ...Object.entries(good)] : [...Object.entries(good), ...junkOk],
          );
          const s = createStore();
          expect(() => applyLink(s.setState, decodeQuery(`?${q}`))).not.toThrow();
          const d = s.doc.value;
          if (good.fovy) expect(d.projection.perspective.fovyDeg).toBe(Number(good.fovy));
          if (good.near) expect(d.projection.perspective.near).toBe(Number(good.near));
          if (good.far) expect(d.projection.perspective.far).toBe(Number(good.far));
          if (good.t) expect(trsOf(d.modeling).translation).toEqual(good.t.split(',').map(Number));
          if (good.depth) expect(d.depth.range).toBe(good.depth);
          if (good.model) expect(d.model).toBe(good.model);
          expect(({} as Record<string, unknown>).x).toBeUndefined();
          expect(Object.hasOwn(Object.prototype, 'x')).toBe(false);
        },
      ),
      { numRuns: 300 },
    );
  });
});

describe('what a step changed (a run of steps of the same parameters joins one history entry)', () => {
  it('names the parameters whose values differ, added or removed ones too, sorted', () => {
    expect(changedParams('?fovy=40&near=1', '?fovy=46&near=1')).toEqual(['fovy']);
    expect(changedParams('?fovy=40', '?near=2&fovy=40')).toEqual(['near']);
    expect(changedParams('?t=1,2,3&model=cube', '?model=letter-f')).toEqual(['model', 't']);
    expect(changedParams('?a=1', '?a=1')).toEqual([]);
  });

  it('sees the change of one parameter of an encoded document, and only that', () => {
    const s = createStore();
    const before = encodeQuery(s.doc.value);
    s.setState({ projection: { perspective: { fovyDeg: 47 } } });
    const fovy = encodeQuery(s.doc.value);
    expect(changedParams(before, fovy)).toEqual(['fovy']);
    s.setState({ model: 'cube' });
    expect(changedParams(fovy, encodeQuery(s.doc.value))).toEqual(['model']);
  });
});
