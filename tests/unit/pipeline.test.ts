import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { real } from './arbitraries';
import { Euler, Matrix4, PerspectiveCamera, Quaternion, Vector3, Vector4 } from 'three';
import { isFiniteMatrix } from '../../src/core/math/mat4';
import { computePipeline, trace, type Pipeline, type PipelineParams } from '../../src/core/pipeline/pipeline';
import { clipVolumeCorners, unprojectedCorners } from '../../src/core/volume/volume';
import { ndcFromClip } from '../../src/core/pipeline/division';
import { trsModeling, trsOf } from './helpers';

type V3 = [number, number, number];

const DEG = Math.PI / 180;

function params(over: Partial<PipelineParams> = {}): PipelineParams {
  return {
    modeling: trsModeling([0.5, 0.25, -1], [10, 35, -5], [1, 1.5, 0.75]),
    viewing: { eye: [4, 3, 6], target: [0, 0, 0], up: [0, 1, 0], matrix: null },
    projection: {
      kind: 'perspective',
      matrix: null,
      perspective: { fovyDeg: 50, aspect: 1.5, near: 1, far: 12 },
      orthographic: { left: -3, right: 3, bottom: -2, top: 2, near: 0.5, far: 20 },
      frustum: { left: -0.8, right: 0.4, bottom: -0.3, top: 0.5, near: 1, far: 12 },
    },
    depth: { range: 'NO', reversed: false },
    viewport: { x: 20, y: 10, width: 600, height: 400, near: 0, far: 1 },
    ...over,
  };
}

function ok(p: PipelineParams): Pipeline {
  const r = computePipeline(p);
  if (!r.ok) throw new Error(JSON.stringify(r.problems));
  return r.pipeline;
}

/** The same scene built with three.js objects: the independent reference for a trace. */
function threeReference(p: PipelineParams, point: [number, number, number]) {
  const m = trsOf(p.modeling) as { translation: V3; rotationDeg: V3; scale: V3 };
  const model = new Matrix4().compose(
    new Vector3(...m.translation),
    new Quaternion().setFromEuler(
      new Euler(m.rotationDeg[0] * DEG, m.rotationDeg[1] * DEG, m.rotationDeg[2] * DEG, 'XYZ'),
    ),
    new Vector3(...m.scale),
  );
  const pp = p.projection.perspective;
  const cam = new PerspectiveCamera(pp.fovyDeg, pp.aspect, pp.near, pp.far);
  cam.position.set(...p.viewing.eye);
  cam.up.set(...p.viewing.up);
  cam.lookAt(...p.viewing.target);
  cam.updateMatrixWorld(true);
  cam.updateProjectionMatrix();
  const world = new Vector4(...point, 1).applyMatrix4(model);
  const view = world.clone().applyMatrix4(cam.matrixWorldInverse);
  const clip = view.clone().applyMatrix4(cam.projectionMatrix);
  const ndc = new Vector3(...point).applyMatrix4(model).project(cam); // three.js's own divide
  const vp = p.viewport;
  // glViewport / glDepthRange, written out by hand.
  const screen = [
    vp.x + ((ndc.x + 1) * vp.width) / 2,
    vp.y + ((ndc.y + 1) * vp.height) / 2,
    vp.near + ((ndc.z + 1) * (vp.far - vp.near)) / 2,
  ];
  const clipFromObject = cam.projectionMatrix.clone().multiply(cam.matrixWorldInverse).multiply(model);
  return {
    world: world.toArray(),
    view: view.toArray(),
    clip: clip.toArray(),
    ndc: ndc.toArray(),
    screen,
    clipFromObject,
  };
}

function close(a: readonly number[], b: readonly number[], tol = 1e-9) {
  expect(a.length).toBe(b.length);
  a.forEach((v, i) => {
    expect(Math.abs(v - (b[i] as number))).toBeLessThan(tol * Math.max(1, Math.abs(b[i] as number)));
  });
}

describe('trace through all six spaces', () => {
  it('agrees with three.js (Object3D compose, camera.lookAt, projectionMatrix, Vector3.project) and a hand viewport', () => {
    const p = params();
    const pl = ok(p);
    for (const point of [
      [0, 0, 0],
      [1, 1, 1],
      [-0.7, 1, 0.5],
      [0.3, -1, -0.5],
    ] as [number, number, number][]) {
      const t = trace(pl, point);
      const r = threeReference(p, point);
      close(t.world, r.world);
      close(t.view, r.view);
      close(t.clip, r.clip);
      expect(t.ndc).not.toBeNull();
      close(t.ndc!, r.ndc, 1e-6);
      close(t.screen!, r.screen, 1e-6);
    }
  });

  it('a point behind the eye has w ≤ 0 and no NDC or screen coordinates', () => {
    const pl = ok(params({ modeling: trsModeling([8, 6, 12], [0, 0, 0], [1, 1, 1]) }));
    const t = trace(pl, [0, 0, 0]); // (8, 6, 12) lies behind the eye at (4, 3, 6) looking at the origin
    expect(t.clip[3]).toBeLessThan(0);
    expect(t.ndc).toBeNull();
    expect(t.screen).toBeNull();
    expect(ndcFromClip([1, 2, 3, 0]).kind).toBe('behind-eye');
  });

  it('w_clip = −z_view for perspective and 1 for orthographic', () => {
    const t = trace(ok(params()), [0.2, 0.4, 0.1]);
    expect(t.clip[3]).toBeCloseTo(-t.view[2], 12);
    const o = trace(ok(params({ projection: { ...params().projection, kind: 'orthographic' } })), [0.2, 0.4, 0.1]);
    expect(o.clip[3]).toBe(1);
  });
});

describe('determinants and handedness', () => {
  it('object, world and view are right-handed; clip, NDC and screen left-handed (OpenGL)', () => {
    const pl = ok(params());
    expect(pl.handedness).toEqual({
      object: 'right',
      world: 'right',
      view: 'right',
      clip: 'left',
      ndc: 'left',
      screen: 'left',
    });
    expect(pl.det.viewing).toBeCloseTo(1, 12); // a rigid motion
    expect(pl.det.projection).toBeLessThan(0);
    expect(pl.det.viewport).toBeGreaterThan(0);
    expect(pl.modelFrameInWorld).toBe('right');
  });

  it('a reflection in M flips the model’s frame (det M < 0), not the world’s', () => {
    const pl = ok(params({ modeling: trsModeling([0, 0, 0], [0, 0, 0], [1, 1, -1]) }));
    expect(pl.det.modeling).toBeCloseTo(-1, 12);
    expect(pl.modelFrameInWorld).toBe('left');
    expect(pl.handedness.world).toBe('right');
  });

  it('reversed Z flips z once more: clip and NDC become right-handed', () => {
    const pl = ok(params({ depth: { range: 'ZO', reversed: true } }));
    expect(pl.det.projection).toBeGreaterThan(0);
    expect(pl.handedness.clip).toBe('right');
    expect(pl.handedness.ndc).toBe('right');
  });
});

describe('view volume geometry (un-projected from the NDC cube)', () => {
  it('the perspective frustum’s corners in view space lie on the near and far planes, with the opening θ_fovy', () => {
    const p = params();
    const pl = ok(p);
    const pp = p.projection.perspective;
    const corners = unprojectedCorners(pl.viewFromClip, 'NO');
    const half = Math.tan((pp.fovyDeg / 2) * DEG);
    for (const [x, y, z] of corners) {
      const dist = -z;
      expect([pp.near, pp.far].some((d) => Math.abs(d - dist) < 1e-9)).toBe(true);
      expect(Math.abs(y)).toBeCloseTo(dist * half, 9);
      expect(Math.abs(x)).toBeCloseTo(dist * half * pp.aspect, 9);
    }
  });

  it('the world-space frustum has its apex-side corners at distance n from the eye along the view direction', () => {
    const p = params();
    const pl = ok(p);
    const corners = unprojectedCorners(pl.worldFromClip, 'NO');
    const eye = new Vector3(...p.viewing.eye);
    const dir = new Vector3(...p.viewing.target).sub(eye).normalize();
    for (const k of [0, 1, 2, 3])
      expect(new Vector3(...corners[k]!).sub(eye).dot(dir)).toBeCloseTo(p.projection.perspective.near, 9);
    for (const k of [4, 5, 6, 7])
      expect(new Vector3(...corners[k]!).sub(eye).dot(dir)).toBeCloseTo(p.projection.perspective.far, 9);
  });

  it('in clip space the volume is −w ≤ x, y, z ≤ w (NO) and 0 ≤ z ≤ w (ZO)', () => {
    for (const range of ['NO', 'ZO'] as const) {
      const pl = ok(params({ depth: { range, reversed: false } }));
      for (const [x, y, z, w] of clipVolumeCorners(pl.clipFromView, pl.viewFromClip, range)) {
        expect(w).toBeGreaterThan(0);
        expect(Math.abs(Math.abs(x) - w)).toBeLessThan(1e-9 * w);
        expect(Math.abs(Math.abs(y) - w)).toBeLessThan(1e-9 * w);
        if (range === 'NO') expect(Math.abs(Math.abs(z) - w)).toBeLessThan(1e-9 * w);
        else expect(Math.min(Math.abs(z), Math.abs(z - w))).toBeLessThan(1e-9 * w);
      }
    }
  });

  it('the asymmetric frustum and the orthographic box un-project to their bounds', () => {
    const f = params().projection.frustum;
    const pl = ok(params({ projection: { ...params().projection, kind: 'frustum' } }));
    const near = unprojectedCorners(pl.viewFromClip, 'NO').slice(0, 4);
    expect(near.map(([x, y, z]) => [x, y, z].map((c) => Number(c.toFixed(9)) + 0))).toEqual([
      [f.left, f.bottom, -f.near],
      [f.right, f.bottom, -f.near],
      [f.left, f.top, -f.near],
      [f.right, f.top, -f.near],
    ]);
    const o = params().projection.orthographic;
    const plo = ok(params({ projection: { ...params().projection, kind: 'orthographic' } }));
    const far = unprojectedCorners(plo.viewFromClip, 'NO')[7]!;
    expect(far.map((c) => Number(c.toFixed(9)))).toEqual([o.right, o.top, -o.far]);
  });
});

describe('validation: every bad parameter is named, and nothing non-finite comes out', () => {
  const bad: [string, (p: PipelineParams) => void, string, RegExp][] = [
    [
      'n = 0 for perspective',
      (p) => (p.projection.perspective.near = 0),
      'projection.perspective.near',
      /greater than 0/,
    ],
    [
      'n < 0 for perspective',
      (p) => (p.projection.perspective.near = -1),
      'projection.perspective.near',
      /greater than 0/,
    ],
    ['n ≥ f', (p) => (p.projection.perspective.near = 12), 'projection.perspective.far', /less than f/],
    [
      'θ_fovy = 0',
      (p) => (p.projection.perspective.fovyDeg = 0),
      'projection.perspective.fovyDeg',
      /between 0° and 180°/,
    ],
    [
      'θ_fovy = 180',
      (p) => (p.projection.perspective.fovyDeg = 180),
      'projection.perspective.fovyDeg',
      /between 0° and 180°/,
    ],
    ['a ≤ 0', (p) => (p.projection.perspective.aspect = 0), 'projection.perspective.aspect', /greater than 0/],
    [
      'l = r (orthographic)',
      (p) => {
        p.projection.kind = 'orthographic';
        p.projection.orthographic.right = -3;
      },
      'projection.orthographic.right',
      /no width/,
    ],
    [
      'b = t (frustum)',
      (p) => {
        p.projection.kind = 'frustum';
        p.projection.frustum.top = -0.3;
      },
      'projection.frustum.top',
      /no height/,
    ],
    [
      'n ≤ 0 (frustum)',
      (p) => {
        p.projection.kind = 'frustum';
        p.projection.frustum.near = 0;
      },
      'projection.frustum.near',
      /greater than 0/,
    ],
    [
      'n ≥ f (orthographic)',
      (p) => {
        p.projection.kind = 'orthographic';
        p.projection.orthographic.far = 0.5;
      },
      'projection.orthographic.far',
      /less than f/,
    ],
    ['up ∥ view direction', (p) => (p.viewing.up = [4, 3, 6]), 'viewing.up', /parallel/],
    ['up = 0', (p) => (p.viewing.up = [0, 0, 0]), 'viewing.up', /zero vector/],
    ['eye = target', (p) => (p.viewing.target = [4, 3, 6]), 'viewing.target', /differ/],
    ['w_s = 0', (p) => (p.viewport.width = 0), 'viewport.width', /greater than 0 pixels/],
    ['h_s < 0', (p) => (p.viewport.height = -5), 'viewport.height', /greater than 0 pixels/],
    ['n_s outside [0, 1]', (p) => (p.viewport.near = 2), 'viewport.near', /between 0 and 1/],
    ['NaN', (p) => (p.viewing.eye = [NaN, 0, 0]), 'viewing.eye.0', /NaN/],
    [
      'Infinity',
      (p) => (p.modeling = trsModeling([0, Infinity, 0], [0, 0, 0], [1, 1, 1])),
      'modeling.steps.0.by.1',
      /finite/,
    ],
    [
      'too large',
      (p) => (p.modeling = trsModeling([0, 0, 0], [0, 0, 0], [1e9, 1, 1])),
      'modeling.steps.4.by.0',
      /too large/,
    ],
    [
      'a non-affine M',
      (p) =>
        (p.modeling = {
          steps: [
            {
              kind: 'matrix',
              rows: [
                [1, 0, 0, 0],
                [0, 1, 0, 0],
                [0, 0, 1, 0],
                [0, 0, 1, 0],
              ],
            },
          ],
        }),
      'modeling.steps.0.rows.3',
      /affine/,
    ],
    // A view volume too thin for the GPU's 32-bit floats: 2 / (t − b) = 7.9 · 10¹⁴⁷ put −∞ into the clipped mesh (found by the fuzz test).
    [
      't − b = 2.5 · 10⁻¹⁴⁸',
      (p) => {
        p.projection.kind = 'orthographic';
        Object.assign(p.projection.orthographic, { bottom: -1.27e-148, top: 1.27e-148 });
      },
      'projection.orthographic.top',
      /t − b = 2\.54e−148 is too small.*32-bit/,
    ],
    [
      'r − l = 10⁻⁹',
      (p) => Object.assign(p.projection.frustum, { left: 0.2, right: 0.2 + 1e-9 }),
      'projection.frustum.right',
      /r − l = .* is too small: keep l and r at least 0\.000001 apart/,
    ],
    [
      'f − n = 10⁻⁹',
      (p) => (p.projection.perspective.far = 1 + 1e-9),
      'projection.perspective.far',
      /f − n = .* is too small/,
    ],
    [
      'θ_fovy = 10⁻³⁰⁰',
      (p) => (p.projection.perspective.fovyDeg = 1e-300),
      'projection.perspective.fovyDeg',
      /too small: keep it at least 0\.001°/,
    ],
    ['a = 10⁻³⁰⁰', (p) => (p.projection.perspective.aspect = 1e-300), 'projection.perspective.aspect', /too small/],
    // Entries of at most 10⁶ each, but an inverse of 10³⁵: too large for the 32-bit floats the volume is drawn with.
    [
      'a projection whose inverse is 10³⁵',
      (p) =>
        (p.projection.matrix = [
          [1, 0, 0, 0],
          [0, 1, 0, 0],
          [0, 0, 1, 0],
          [0, 0, 0, 1e-35],
        ]),
      'projection',
      /too large or too small/,
    ],
  ];
  for (const [name, spoil, path, message] of bad) {
    it(`rejects ${name} with a message for ${path}`, () => {
      const p = structuredClone(params());
      spoil(p);
      const r = computePipeline(p);
      expect(r.ok).toBe(false);
      if (r.ok) return;
      const hit = r.problems.find((x) => x.path === path);
      expect(hit, JSON.stringify(r.problems)).toBeDefined();
      expect(hit!.message).toMatch(message);
    });
  }

  it('never throws and never yields a matrix that is not finite in 32-bit floats, whatever the numbers', () => {
    const num = fc.oneof(fc.double(), fc.constantFrom(0, -0, 1e-300, 1e300, NaN, Infinity, -Infinity));
    // Numbers of any sign from 10⁻⁶ to 10⁶ in size, the range the page takes (past it, a number is refused with a message).
    const positive = real(-6, 5.9).map((e) => 10 ** e);
    const sized = fc.tuple(fc.boolean(), positive).map(([neg, v]) => (neg ? -v : v));
    /** Numbers that make a valid volume and viewport (0 < n < f, l < r, b < t, 0 < θ < 180°, sizes > 0), large and small: the other half of the runs, so that the check of finite matrices is reached. */
    const plausible = fc
      .record({
        t: fc.array(sized, { minLength: 6, maxLength: 6 }),
        fovy: real(1e-3, 179.999),
        aspect: positive,
        near: positive,
        depth: positive,
        lo: fc.array(positive, { minLength: 2, maxLength: 2 }),
        hi: fc.array(positive, { minLength: 2, maxLength: 2 }),
        vp: fc.array(positive, { minLength: 2, maxLength: 2 }),
      })
      .map(({ t, fovy, aspect, near, depth, lo, hi, vp }) => [
        ...t,
        fovy,
        aspect,
        near,
        near + near * depth,
        -lo[0]!,
        hi[0]!,
        -lo[1]!,
        hi[1]!,
        0,
        0,
        vp[0]!,
        vp[1]!,
        0,
        0,
      ]);
    let reached = 0,
      runs = 0;
    fc.assert(
      fc.property(
        fc.oneof(fc.array(num, { minLength: 20, maxLength: 20 }), plausible),
        fc.constantFrom('perspective', 'orthographic', 'frustum'),
        (n, kind) => {
          runs++;
          const p = params();
          p.modeling = trsModeling([n[0]!, n[1]!, n[2]!], [10, 35, -5], [1, 1.5, 0.75]);
          p.viewing.eye = [n[3]!, n[4]!, n[5]!];
          p.projection.kind = kind as never;
          p.projection.perspective = { fovyDeg: n[6]!, aspect: n[7]!, near: n[8]!, far: n[9]! };
          p.projection.orthographic = {
            left: n[10]!,
            right: n[11]!,
            bottom: n[12]!,
            top: n[13]!,
            near: n[8]!,
            far: n[9]!,
          };
          p.projection.frustum = { ...p.projection.orthographic };
          p.viewport = { x: n[14]!, y: n[15]!, width: n[16]!, height: n[17]!, near: 0, far: 1 };
          const r = computePipeline(p);
          if (r.ok) {
            reached++;
            // Finite on the GPU too: a coordinate of up to 10⁶ times any entry stays a finite 32-bit float.
            for (const m of [
              r.pipeline.clipFromObject,
              r.pipeline.screenFromNdc,
              r.pipeline.worldFromClip,
              r.pipeline.viewFromClip,
            ]) {
              expect(isFiniteMatrix(m)).toBe(true);
              for (const v of m) expect(Number.isFinite(Math.fround(v * 1e6))).toBe(true);
            }
          } else {
            expect(r.problems.length).toBeGreaterThan(0);
            for (const pr of r.problems) expect(pr.message.length).toBeGreaterThan(10);
          }
        },
      ),
      { numRuns: 2000 },
    );
    // (The success branch is where the GPU's floats are checked: a sixth of the runs at least reach it. Sizes spread
    // evenly over 10⁻⁶…10⁶ make many volumes the page refuses, each with its message: that branch is checked too.)
    expect(reached / runs, `${reached} of ${runs} runs reached it`).toBeGreaterThan(1 / 6);
  });
});

describe('composites', () => {
  it('P · V · M equals the product of three.js’s own matrices', () => {
    const p = params();
    const pl = ok(p);
    const r = threeReference(p, [0, 0, 0]);
    close(Array.from(pl.clipFromObject), r.clipFromObject.elements, 1e-9);
  });
});

import { createStore as storeForKinds } from '../../src/state/store';

describe('the parameters of every projection kind are checked, not only the chosen one (found by the fuzz test)', () => {
  it('refuses an infinite or reversed far plane for a kind not shown, so switching to it always works', () => {
    const s = storeForKinds();
    expect(s.setState({ projection: { kind: 'orthographic' } }).ok).toBe(true);
    const r = s.setState({ projection: { perspective: { far: Infinity } } });
    expect(r.ok).toBe(false);
    expect(r.ok ? [] : r.errors.map((e) => e.path)).toContain('projection.perspective.far');
    // (A perspective frustum needs n > 0.)
    expect(s.setState({ projection: { frustum: { near: 0 } } })).toMatchObject({
      ok: false,
      errors: [{ path: 'projection.frustum.near' }],
    });
    expect(s.setState({ projection: { kind: 'perspective' } }).ok).toBe(true);
    expect(s.doc.value.projection.perspective.far).toBe(10);
  });
});
