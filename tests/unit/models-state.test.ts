import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { letterF, numberedCube, vertexCount, vertexOf, type Model } from '../../src/core/models/models';
import { defaultDocument, validateDocument } from '../../src/state/document';
import { mergePatch } from '../../src/state/merge';
import { createStore } from '../../src/state/store';
import { createPipelineApi } from '../../src/api/pipelineApi';
import { SPACES } from '../../src/core/pipeline/spaces';
import { signal } from '@preact/signals-core';
import { defaultDisplay } from '../../src/state/display';
import { formatNumber } from '../../src/ui/format';
import { trsOf } from './helpers';

/** Signed volume of a closed triangle mesh: positive when every triangle is counter-clockwise seen from outside. */
function signedVolume(m: Model): number {
  let v = 0;
  for (let t = 0; t < m.triangles.length; t += 3) {
    const [a, b, c] = [0, 1, 2].map((k) => vertexOf(m, m.triangles[t + k]!));
    v +=
      (a![0] * (b![1] * c![2] - b![2] * c![1]) -
        a![1] * (b![0] * c![2] - b![2] * c![0]) +
        a![2] * (b![0] * c![1] - b![1] * c![0])) /
      6;
  }
  return v;
}

describe('built-in models', () => {
  it('the letter F is mapped onto itself by no axis flip (its orientation cannot be mistaken)', () => {
    const m = letterF();
    const key = (p: number[]) => p.map((c) => c.toFixed(6)).join(',');
    const set = new Set(Array.from({ length: vertexCount(m) }, (_, i) => key(vertexOf(m, i))));
    for (let flips = 1; flips < 8; flips++) {
      const s = [flips & 1 ? -1 : 1, flips & 2 ? -1 : 1, flips & 4 ? -1 : 1];
      const mirrored = Array.from({ length: vertexCount(m) }, (_, i) => key(vertexOf(m, i).map((c, k) => c * s[k]!)));
      expect(
        mirrored.every((k) => set.has(k)),
        `flip ${s}`,
      ).toBe(false);
    }
  });

  it('the letter F is centred on the origin and its faces are wound counter-clockwise from outside', () => {
    const m = letterF();
    const lo = [Infinity, Infinity, Infinity],
      hi = [-Infinity, -Infinity, -Infinity];
    for (let i = 0; i < vertexCount(m); i++)
      vertexOf(m, i).forEach((c, k) => {
        lo[k] = Math.min(lo[k]!, c);
        hi[k] = Math.max(hi[k]!, c);
      });
    expect(lo.map((l, k) => (l + hi[k]!) / 2).map((c) => Math.abs(c) < 1e-12)).toEqual([true, true, true]);
    // Hand calculation: stem 0.4·2·0.4 + top arm 0.8·0.4·0.4 + middle arm 0.5·0.4·0.4 + foot 0.4·0.4·0.6 = 0.624.
    expect(signedVolume(m)).toBeCloseTo(0.624, 9);
  });

  it('the cube numbers vertex k by its bits: x by bit 0, y by bit 1, z by bit 2', () => {
    const m = numberedCube();
    expect(vertexCount(m)).toBe(8);
    expect(m.numbered).toBe(true);
    for (let k = 0; k < 8; k++) expect(vertexOf(m, k)).toEqual([k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1]);
    expect(signedVolume(m)).toBeCloseTo(8, 12);
    expect(m.triangles.length / 3).toBe(12);
  });
});

describe('document state', () => {
  it('the default document is valid', () => {
    expect(validateDocument(defaultDocument())).toEqual([]);
  });

  it('names the field of a wrong shape', () => {
    const d = defaultDocument() as unknown as Record<string, Record<string, unknown>>;
    d.viewport!.width = 'wide';
    const problems = validateDocument(d);
    expect(problems.map((p) => p.path)).toEqual(['viewport.width']);
    expect(problems[0]!.message).toMatch(/must be a number, not the text "wide"/);
  });

  it('merging takes only known keys: __proto__, constructor and typos are refused', () => {
    const base = defaultDocument();
    const r = mergePatch(
      base,
      JSON.parse('{"__proto__": {"x": 1}, "constructor": {"prototype": {"y": 2}}, "projection": {"prespective": {}}}'),
    );
    expect(r.problems.map((p) => p.path).sort()).toEqual(['__proto__', 'constructor', 'projection.prespective']);
    expect(({} as Record<string, unknown>).x).toBeUndefined();
    expect(r.value).toEqual(base);
  });

  it('a merged-in list replaces the old one whole', () => {
    const r = mergePatch(defaultDocument(), { viewing: { eye: [1, 2, 3] } });
    expect(r.value.viewing.eye).toEqual([1, 2, 3]);
    expect(r.value.viewing.target).toEqual(defaultDocument().viewing.target);
  });
});

describe('store and API', () => {
  it('setState is all or nothing', () => {
    const store = createStore();
    const before = store.doc.value;
    const r = store.setState({ modeling: { translation: [9, 9, 9] }, projection: { perspective: { near: -1 } } });
    expect(r.ok).toBe(false);
    expect(store.doc.value).toBe(before);
    expect(store.setState({ modeling: { translation: [9, 9, 9] } })).toEqual({ ok: true });
    // The API's old field is read as the five steps, t in the first.
    expect(trsOf(store.doc.value.modeling).translation).toEqual([9, 9, 9]);
  });

  it('switching to a model with fewer vertices takes vertex 0 unless a probe is given', () => {
    const store = createStore();
    expect(store.doc.value.probe).toBe(7);
    expect(store.setState({ model: 'cube' })).toEqual({ ok: true });
    expect(store.doc.value.probe).toBe(7); // the cube has a vertex 7
    store.setState({ model: 'letter-f', probe: 20 });
    expect(store.setState({ model: 'cube' })).toEqual({ ok: true });
    expect(store.doc.value.probe).toBe(0);
    expect(store.setState({ model: 'letter-f', probe: 99 })).toMatchObject({ ok: false, errors: [{ path: 'probe' }] });
  });

  it('the API hands out copies, reports changes and unsubscribes', () => {
    const store = createStore();
    const api = createPipelineApi(store, SPACES, signal(defaultDisplay()));
    const s = api.getState();
    s.viewing.eye[0] = 123;
    expect(api.getState().viewing.eye[0]).toBe(2.5);
    const seen: number[] = [];
    const off = api.on('change', (st) => seen.push(st.probe));
    api.setState({ probe: 3 });
    api.setState({ probe: -1 }); // invalid: no change event
    off();
    api.setState({ probe: 4 });
    expect(seen).toEqual([3]);
    expect(() => api.on('nope' as 'change', () => {})).toThrow(TypeError);
  });

  it('never throws, whatever it is given', () => {
    const store = createStore();
    fc.assert(
      fc.property(fc.anything(), (x) => {
        const r = store.setState(x);
        expect(typeof r.ok).toBe('boolean');
        expect(validateDocument(store.doc.value)).toEqual([]);
      }),
      { numRuns: 500 },
    );
  });
});

describe('number formatting', () => {
  it('uses a true minus sign, trims zeros and never shows −0', () => {
    expect(formatNumber(-1.05128205)).toBe('−1.0513');
    expect(formatNumber(-0.00001)).toBe('0');
    expect(formatNumber(2.5)).toBe('2.5');
    expect(formatNumber(600)).toBe('600');
    expect(formatNumber(495.4294, 2)).toBe('495.43');
  });
});

describe('models read from files in the undo history', () => {
  it('undo and redo bring back each file with its scene, not only the last one read', () => {
    const fileA: Model = { ...numberedCube(), id: 'file', title: 'a.obj' };
    const fileB: Model = { ...letterF(), id: 'file', title: 'b.stl' };
    const store = createStore();
    expect(store.openFile(fileA)).toEqual({ ok: true });
    expect(store.model.value).toBe(fileA);
    expect(store.setState({ probe: 5 })).toEqual({ ok: true });
    expect(store.openFile(fileB)).toEqual({ ok: true });
    expect([store.model.value.title, store.doc.value.probe]).toEqual(['b.stl', 0]);
    store.undo(); // back to a.obj, probe 5
    expect([store.model.value.title, store.doc.value.model, store.doc.value.probe]).toEqual(['a.obj', 'file', 5]);
    expect(store.probe.value.object.slice(0, 3)).toEqual(vertexOf(fileA, 5));
    store.undo();
    store.undo(); // before any file: the default F
    expect([store.doc.value.model, store.model.value.title]).toEqual(['letter-f', letterF().title]);
    store.redo();
    store.redo();
    expect([store.model.value.title, store.doc.value.probe]).toEqual(['a.obj', 5]);
    store.redo();
    expect([store.model.value.title, store.doc.value.probe]).toEqual(['b.stl', 0]);
    expect(store.undoable.value).toEqual({ undo: true, redo: false });
  });

  it('reading the same scene from a second file is still a step of its own', () => {
    const store = createStore();
    store.openFile({ ...numberedCube(), id: 'file', title: 'a.obj' });
    store.openFile({ ...numberedCube(), id: 'file', title: 'again.obj' });
    store.undo();
    expect(store.model.value.title).toBe('a.obj');
  });
});
