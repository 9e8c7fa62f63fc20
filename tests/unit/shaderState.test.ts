/**
 * The student's vertex shader as the state holds it: from clip space on,
 * everything follows the gl_Position it gives. The GPU is stood in for by an
 * engine that returns given clip coordinates (the browser tests run the real one).
 */
import { describe, expect, it } from 'vitest';
import { signal } from '@preact/signals-core';
import { mat4, vec4 } from 'gl-matrix';
import { computePipeline, traceWithClip } from '../../src/core/pipeline/pipeline';
import { clipMesh, clipMeshAt } from '../../src/core/volume/clipMesh';
import { workedSteps } from '../../src/core/pipeline/worked';
import { modelById } from '../../src/core/models/models';
import { defaultDocument } from '../../src/state/document';
import { createStore } from '../../src/state/store';
import { setShaderEngine, type ShaderEngine } from '../../src/state/shaderEngine';
import { shaderWithBody } from '../../src/core/shader/source';
import { messagesOf, messagesText } from '../../src/core/shader/messages';
import { clipBox, drawnClip, shownAt } from '../../src/core/shader/output';

const pipelineOf = () => {
  const r = computePipeline(defaultDocument());
  if (!r.ok) throw new Error('invalid');
  return r.pipeline;
};

describe('a given gl_Position, from clip space on', () => {
  it('is divided and mapped to the window as P · V · M · p would be (a hand calculation)', () => {
    const pl = pipelineOf();
    // Clip (2, −1, 0.5, 4): NDC (0.5, −0.25, 0.125); the 600 × 400 viewport at (0, 0) with depth [0, 1]:
    // x = (0.5 + 1) · 300 = 450, y = (−0.25 + 1) · 200 = 150, depth = (0.125 + 1) / 2 = 0.5625.
    const t = traceWithClip(pl, [-0.2, 1, -0.1], [2, -1, 0.5, 4]);
    expect(t.clip).toEqual([2, -1, 0.5, 4]);
    expect(t.ndc).toEqual([0.5, -0.25, 0.125]);
    expect(t.screen![0]).toBeCloseTo(450, 12);
    expect(t.screen![1]).toBeCloseTo(150, 12);
    expect(t.screen![2]).toBeCloseTo(0.5625, 12);
    // Object, world and view stay the matrices' (gl-matrix: the view of p).
    const d = defaultDocument();
    const V = mat4.lookAt(mat4.create(), d.viewing.eye, d.viewing.target, d.viewing.up);
    const view = vec4.transformMat4(vec4.create(), t.world as unknown as vec4, V);
    t.view.forEach((x, i) => {
      expect(x).toBeCloseTo(view[i]!, 5);
    });
    // w ≤ 0: behind the eye, no NDC, no pixel.
    expect(traceWithClip(pl, [0, 0, 0], [1, 1, 1, 0]).ndc).toBeNull();
  });

  it('clips the same as P · V · M · p when it is P · V · M · p, and cuts what a moved vertex takes out of the volume', () => {
    const pl = pipelineOf();
    const model = modelById('letter-f');
    const n = model.vertices.length / 3;
    const clip = new Float64Array(4 * n);
    for (let i = 0; i < n; i++) {
      const p = vec4.fromValues(model.vertices[3 * i]!, model.vertices[3 * i + 1]!, model.vertices[3 * i + 2]!, 1);
      clip.set(vec4.transformMat4(vec4.create(), p, pl.clipFromObject as unknown as mat4), 4 * i);
    }
    const a = clipMesh(model, pl.clipFromObject, 'NO'),
      b = clipMeshAt(model, clip, 'NO');
    expect(b.ndc.length).toBe(a.ndc.length);
    b.ndc.forEach((x, i) => {
      expect(x).toBeCloseTo(a.ndc[i]!, 5);
    });
    expect([b.cut, b.dropped, b.behindEye]).toEqual([a.cut, a.dropped, a.behindEye]);
    // Every vertex behind the eye (w = −1): nothing is kept.
    const behind = clip.map((x, i) => (i % 4 === 3 ? -1 : x));
    const c = clipMeshAt(model, behind, 'NO');
    expect(c.ndc.length).toBe(0);
    expect(c.behindEye).toBe(n);
  });

  it('stands in the worked arithmetic for the three products, and the division and viewport act on it', () => {
    const steps = workedSteps(pipelineOf(), [-0.2, 1, -0.1], [2, -1, 0.5, 4]);
    expect(steps.map((s) => s.kind)).toEqual(['shader', 'division', 'product']);
    const division = steps[1]!;
    if (division.kind !== 'division') throw new Error();
    expect(division.rows.map((r) => r.result)).toEqual([0.5, -0.25, 0.125]);
  });
});

describe('the shader in the document', () => {
  /** An engine that "runs" any shader as gl_Position = (p.x, p.y, p.z, 2) and refuses a source with `oops` in it. */
  const fake: ShaderEngine = {
    messages: (source) =>
      messagesOf(source, (s) => (s.includes('oops') ? "ERROR: 0:6: 'oops' : undeclared identifier\n" : '')),
    run: (_source, vertices) => {
      const n = vertices.length / 3;
      const out = new Float32Array(4 * n);
      for (let i = 0; i < n; i++) out.set([vertices[3 * i]!, vertices[3 * i + 1]!, vertices[3 * i + 2]!, 2], 4 * i);
      return out;
    },
    agrees: () => false,
    problem: (source) => messagesText(fake.messages(source)),
    lay: drawnClip,
    box: clipBox,
    shown: shownAt,
    generation: signal(0),
    stopped: signal(null),
    resume: () => {},
  };
  const other = shaderWithBody('gl_Position = vec4(position, 2.0);');

  it('is one undo step; the probe follows the shader’s gl_Position, and comes back with undo', () => {
    setShaderEngine(fake);
    try {
      const s = createStore();
      const before = s.probe.value.clip;
      expect(s.shaderClip.value).toBeNull();
      expect(s.setState({ shader: other })).toEqual({ ok: true });
      // Vertex 7 of the F is (−0.2, 1, −0.1).
      expect(Array.from(s.probe.value.clip)).toEqual([-0.2, 1, -0.1, 2].map(Math.fround));
      expect(s.probe.value.ndc![1]).toBeCloseTo(0.5, 6);
      expect(s.undo()).toBe(true);
      expect(s.doc.value.shader).toBeNull();
      expect(s.probe.value.clip).toEqual(before);
      expect(s.redo()).toBe(true);
      expect(s.doc.value.shader).toBe(other);
    } finally {
      setShaderEngine(null);
    }
  });

  it('refuses a shader the driver does not compile, with its line and our words, and keeps the one that ran', () => {
    setShaderEngine(fake);
    try {
      const s = createStore();
      s.setState({ shader: other });
      const r = s.setState({ shader: shaderWithBody('gl_Position = oops;') });
      expect(r.ok).toBe(false);
      if (r.ok) return;
      expect(r.errors[0]!.path).toBe('shader');
      expect(r.errors[0]!.message).toMatch(
        /^The vertex shader cannot run: line 6: “oops” is not declared: check its spelling\..*\('oops' : undeclared identifier\)\.$/,
      );
      expect(s.doc.value.shader).toBe(other);
    } finally {
      setShaderEngine(null);
    }
  });

  it('is refused when it is not text', () => {
    const r = createStore().setState({ shader: 42 });
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.errors[0]!.message).toMatch(/shader must be the shader's text or null, not 42/);
  });
});
