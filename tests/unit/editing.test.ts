import { describe, expect, it } from 'vitest';
import { mat4 } from 'gl-matrix';
import { createHistory } from '../../src/state/history';
import { createStore } from '../../src/state/store';
import { patchForMatrix, toParametric } from '../../src/state/editing';
import { defaultDocument } from '../../src/state/document';
import type { Rows } from '../../src/core/math/mat4';
import { trsOf } from './helpers';

const DEG = Math.PI / 180;
const rowsOf = (m: ArrayLike<number>): Rows =>
  [0, 1, 2, 3].map((i) => [0, 1, 2, 3].map((j) => m[4 * j + i] as number)) as Rows;

describe('undo history', () => {
  it('steps back and forth, and a new edit clears the redo list', () => {
    const h = createHistory<number>();
    h.push(1);
    h.push(2);
    expect(h.undo(3)).toBe(2);
    expect(h.undo(2)).toBe(1);
    expect(h.undo(1)).toBeNull();
    expect(h.redo(1)).toBe(2);
    h.push(2);
    expect(h.canRedo).toBe(false);
  });

  it('keeps at most its limit of steps', () => {
    const h = createHistory<number>(3);
    for (let i = 0; i < 10; i++) h.push(i);
    expect([h.undo(10), h.undo(9), h.undo(8), h.undo(7)]).toEqual([9, 8, 7, null]);
  });
});

describe('store: commits, previews, undo and redo', () => {
  it('a preview sequence is one undo step; cancel goes back', () => {
    const s = createStore();
    const n0 = s.doc.value.projection.perspective.near;
    for (const n of [1.6, 1.7, 1.8]) s.setState({ projection: { perspective: { near: n } } }, { preview: true });
    s.commit();
    expect(s.doc.value.projection.perspective.near).toBe(1.8);
    expect(s.undo()).toBe(true);
    expect(s.doc.value.projection.perspective.near).toBe(n0);
    expect(s.redo()).toBe(true);
    expect(s.doc.value.projection.perspective.near).toBe(1.8);
    s.setState({ projection: { perspective: { near: 2 } } }, { preview: true });
    s.cancel();
    expect(s.doc.value.projection.perspective.near).toBe(1.8);
  });

  it('an invalid edit is no step; a change to the same value is no step; reset is one step', () => {
    const s = createStore();
    expect(s.setState({ projection: { perspective: { near: 0 } } })).toMatchObject({
      ok: false,
      errors: [{ path: 'projection.perspective.near' }],
    });
    expect(s.setState({ probe: s.doc.value.probe }).ok).toBe(true);
    expect(s.undoable.value.undo).toBe(false);
    s.setState({ probe: 1 });
    s.reset();
    expect(s.doc.value.probe).toBe(7);
    s.undo();
    expect(s.doc.value.probe).toBe(1);
  });

  it('a follows w_s / h_s while linked; setting a itself unlinks', () => {
    const s = createStore();
    s.setState({ viewport: { width: 800, height: 400 } });
    expect(s.doc.value.projection.perspective.aspect).toBe(2);
    s.setState({ projection: { perspective: { aspect: 1 } } });
    expect(s.doc.value.projection.aspectLinked).toBe(false);
    expect(s.doc.value.projection.perspective.aspect).toBe(1);
    s.setState({ viewport: { width: 300 } });
    expect(s.doc.value.projection.perspective.aspect).toBe(1);
    s.setState({ projection: { aspectLinked: true } });
    expect(s.doc.value.projection.perspective.aspect).toBe(0.75);
  });
});

describe('cell edits: parameters follow where the form holds', () => {
  it('a modeling matrix without shear rewrites t, rotation and scale', () => {
    const doc = defaultDocument();
    // gl-matrix: translate (1, 2, 3), rotate 30° about y, scale 2 — no shear.
    const m = mat4.create();
    mat4.translate(m, m, [1, 2, 3]);
    mat4.rotateY(m, m, 30 * DEG);
    mat4.scale(m, m, [2, 2, 2]);
    const r = patchForMatrix(doc, 'modeling', rowsOf(m));
    expect('patch' in r).toBe(true);
    if (!('patch' in r)) return;
    // The five steps T · Rx · Ry · Rz · S again, with the values gl-matrix put in.
    const patched = r.patch.modeling as Parameters<typeof trsOf>[0];
    expect(patched.steps.map((st) => st.kind)).toEqual(['translate', 'rotate', 'rotate', 'rotate', 'scale']);
    const mod = trsOf(patched) as { translation: number[]; rotationDeg: number[]; scale: number[] };
    expect(mod.translation.map((v) => +v.toFixed(5))).toEqual([1, 2, 3]);
    expect(mod.rotationDeg.map((v) => +v.toFixed(4) + 0)).toEqual([0, 30, 0]);
    expect(mod.scale.map((v) => +v.toFixed(5))).toEqual([2, 2, 2]);
  });

  it('a shear detaches the parameters, and toParametric returns to the nearest TRS', () => {
    const s = createStore();
    const rows: Rows = [
      [1, 0.5, 0, 0],
      [0, 1, 0, 0],
      [0, 0, 1, 0],
      [0, 0, 0, 1],
    ];
    const r = patchForMatrix(s.doc.value, 'modeling', rows);
    if (!('patch' in r)) throw new Error('expected a patch');
    expect(s.setState(r.patch)).toEqual({ ok: true });
    // A shear no translate · rotate · scale gives: one typed matrix step, as typed.
    expect(s.doc.value.modeling.steps).toEqual([{ kind: 'matrix', rows }]);
    expect(s.setState(toParametric(s.doc.value, 'modeling'))).toEqual({ ok: true });
    expect(s.doc.value.modeling.steps.map((st) => st.kind)).toEqual([
      'translate',
      'rotate',
      'rotate',
      'rotate',
      'scale',
    ]);
    expect(trsOf(s.doc.value.modeling).scale![0]).toBeCloseTo(1, 12);
  });

  it('a projection cell edit keeps the perspective form and rewrites n and f; an oblique one detaches', () => {
    const doc = defaultDocument();
    const P = mat4.perspectiveNO(new Float64Array(16), 60 * DEG, 1.5, 0.5, 20);
    const r = patchForMatrix(doc, 'projection', rowsOf(P));
    if (!('patch' in r)) throw new Error('expected a patch');
    const pr = r.patch.projection as {
      kind: string;
      perspective: { fovyDeg: number; near: number; far: number };
      matrix: null;
    };
    expect(pr.kind).toBe('perspective');
    expect(pr.perspective.fovyDeg).toBeCloseTo(60, 9);
    expect(pr.perspective.near).toBeCloseTo(0.5, 9);
    expect(pr.perspective.far).toBeCloseTo(20, 9);
    const oblique = rowsOf(P);
    oblique[0][2] = 0.2;
    oblique[1][0] = 0.1;
    const o = patchForMatrix(doc, 'projection', oblique);
    expect('patch' in o && (o.patch.projection as { matrix: Rows }).matrix).toEqual(oblique);
  });

  it('a viewport entry outside glViewport’s form is refused with the entry named', () => {
    const doc = defaultDocument();
    const rows: Rows = [
      [300, 4, 0, 300],
      [0, 200, 0, 200],
      [0, 0, 0.5, 0.5],
      [0, 0, 0, 1],
    ];
    const r = patchForMatrix(doc, 'viewport', rows);
    expect('errors' in r && r.errors[0]!.message).toMatch(/row 1, column 2 must be 0/);
    const ok = patchForMatrix(doc, 'viewport', [
      [400, 0, 0, 400],
      [0, 200, 0, 200],
      [0, 0, 0.5, 0.5],
      [0, 0, 0, 1],
    ]);
    expect('patch' in ok && ok.patch.viewport).toMatchObject({ x: 0, y: 0, width: 800, height: 400 });
  });

  it('a rigid view matrix rewrites eye, target and up; a scaled one is typed as is', () => {
    const doc = defaultDocument();
    const V = mat4.lookAt(new Float64Array(16), [1, 2, 8], [0, 0, 0], [0, 1, 0]);
    const r = patchForMatrix(doc, 'viewing', rowsOf(V));
    if (!('patch' in r)) throw new Error('expected a patch');
    const vw = r.patch.viewing as { eye: number[]; matrix: null };
    expect(vw.eye.map((v) => +v.toFixed(6))).toEqual([1, 2, 8]);
    const scaled = rowsOf(V).map((row, i) => (i < 3 ? row.map((v) => v * 2) : row)) as Rows;
    const d = patchForMatrix(doc, 'viewing', scaled);
    expect('patch' in d && (d.patch.viewing as { matrix: Rows }).matrix).toEqual(scaled);
  });
});
