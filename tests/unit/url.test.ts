import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { applyLink, decodeQuery, encodeQuery } from '../../src/state/url';
import { createStore } from '../../src/state/store';
import { defaultDocument } from '../../src/state/document';

describe('the document in the URL', () => {
  it('the default scene is just the version', () => {
    expect(encodeQuery(defaultDocument())).toBe('?v=1');
  });

  it('reads a link written by hand', () => {
    const s = createStore();
    const problems = applyLink(s.setState, decodeQuery('?model=cube&fovy=60&near=1&far=10&eye=3,2,5'));
    expect(problems).toEqual([]);
    const d = s.doc.value;
    expect([d.model, d.projection.perspective.fovyDeg, d.projection.perspective.near, d.projection.perspective.far]).toEqual(['cube', 60, 1, 10]);
    expect(d.viewing.eye).toEqual([3, 2, 5]);
  });

  it('round-trips edited documents: encode, then decode into a fresh store, gives the same document', () => {
    fc.assert(
      fc.property(
        fc.record({
          // (+ 0 turns −0 into 0: a link writes both as 0)
          t: fc.tuple(...[0, 1, 2].map(() => fc.double({ min: -9, max: 9, noNaN: true }).map((v) => v + 0)) as [fc.Arbitrary<number>, fc.Arbitrary<number>, fc.Arbitrary<number>]),
          fovy: fc.double({ min: 5, max: 170, noNaN: true }),
          near: fc.double({ min: 0.05, max: 4, noNaN: true }),
          kind: fc.constantFrom('perspective', 'orthographic', 'frustum'),
          range: fc.constantFrom('NO', 'ZO'),
          reversed: fc.boolean(),
          w: fc.integer({ min: 1, max: 4000 }),
          model: fc.constantFrom('letter-f', 'cube'),
        }),
        (r) => {
          const a = createStore();
          const ok = a.setState({ model: r.model, probe: 3, modeling: { translation: r.t }, projection: { kind: r.kind, perspective: { fovyDeg: r.fovy, near: r.near } }, depth: { range: r.range, reversed: r.reversed }, viewport: { width: r.w } });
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
    const problems = applyLink(s.setState, decodeQuery('?fovy=abc&near=20&eye=1,2&bogus=1&__proto__=x&model=teapot&t=1,2,3'));
    const by = Object.fromEntries(problems.map((p) => [p.path, p.message]));
    expect(Object.keys(by).sort()).toEqual(['__proto__', 'bogus', 'eye', 'fovy', 'model', 'near']);
    expect(by.fovy).toMatch(/“abc” is not a number/);
    expect(by.near).toMatch(/less than f/);
    expect(by.eye).toMatch(/needs 3 numbers/);
    expect(by.model).toMatch(/must be one of letter-f, cube/);
    expect(s.doc.value.modeling.translation).toEqual([1, 2, 3]); // the valid one is applied
    expect(s.doc.value.projection.perspective.near).toBe(1.5); // the default stands
    expect(({} as Record<string, unknown>).x).toBeUndefined();
  });

  it('a typed matrix travels as 16 numbers row by row', () => {
    const a = createStore();
    const rows = [[1, 0.5, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]];
    a.setState({ modeling: { matrix: rows } });
    const q = encodeQuery(a.doc.value);
    expect(q).toContain('M=1,0.5,0,0,0,1,0,0,0,0,1,0,0,0,0,1');
    const b = createStore();
    applyLink(b.setState, decodeQuery(q));
    expect(b.doc.value.modeling.matrix).toEqual(rows);
  });
});
