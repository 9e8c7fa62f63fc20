import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { real } from './arbitraries';
import { mat4 } from 'gl-matrix';
import { Matrix4, PerspectiveCamera, WebGLCoordinateSystem, WebGPUCoordinateSystem } from 'three';
import { invert, multiply, toRows, transform, identity } from '../../src/core/math/mat4';
import {
  frustumNO,
  frustumZO,
  glClipFromClip,
  orthographicNO,
  orthographicZO,
  perspectiveNO,
  perspectiveZO,
  withDepthConvention,
  type FrustumBounds,
} from '../../src/core/pipeline/projection';
import { expectClose, expectRows, out16 } from './helpers';

const DEG = Math.PI / 180;
const ref = { fovyDeg: 60, aspect: 1.5, near: 0.5, far: 20 };
const box: FrustumBounds = { left: -2, right: 3, bottom: -1, top: 2, near: 0.5, far: 20 };

const perspectiveArb = fc
  .record({
    fovyDeg: real(1, 179),
    aspect: real(0.1, 10),
    near: real(0.01, 10),
    far: real(0.5, 1000),
  })
  .filter((p) => p.far > p.near * 1.01);

const boundsArb = fc
  .record({
    left: real(-10, -0.1),
    right: real(0.1, 10),
    bottom: real(-10, -0.1),
    top: real(0.1, 10),
    near: real(0.01, 10),
    far: real(0.5, 1000),
  })
  .filter((b) => b.far > b.near * 1.01);

describe('perspective projection', () => {
  it('matches the reference values of docs/pipeline.md (θ_fovy 60°, a 1.5, n 0.5, f 20, OpenGL depth)', () => {
    // Values from docs/pipeline.md, themselves checked against gl-matrix and three.js.
    expectRows(toRows(perspectiveNO(ref)), [
      [1.1547, 0, 0, 0],
      [0, 1.7321, 0, 0],
      [0, 0, -1.0513, -1.0256],
      [0, 0, -1, 0],
    ]);
  });

  it('errata 1: row 2 holds d = 1/tan(θ/2), not the aspect a', () => {
    const rows = toRows(perspectiveNO(ref));
    // Hand calculation: d = 1/tan(30°) = √3 = 1.7320508…; the handout's entry would be a = 1.5.
    expect(rows[1][1]).toBeCloseTo(Math.sqrt(3), 12);
    expect(rows[1][1]).not.toBeCloseTo(1.5, 2);
    expect(rows[0][0]).toBeCloseTo(Math.sqrt(3) / 1.5, 12);
  });

  it('errata 5: θ_fovy is the full vertical angle — the top plane maps to y_ndc = 1', () => {
    const P = perspectiveNO(ref);
    const z = -3; // any depth in the frustum
    const yTop = -z * Math.tan((ref.fovyDeg / 2) * DEG); // half of θ above the axis
    const [, y, , w] = transform(P, [0, yTop, z, 1]);
    expect(y / w).toBeCloseTo(1, 12);
  });

  it('agrees with gl-matrix perspectiveNO and perspectiveZO for any valid parameters', () => {
    fc.assert(
      fc.property(perspectiveArb, (p) => {
        expectClose(perspectiveNO(p), mat4.perspectiveNO(out16(), p.fovyDeg * DEG, p.aspect, p.near, p.far), 1e-9);
        expectClose(perspectiveZO(p), mat4.perspectiveZO(out16(), p.fovyDeg * DEG, p.aspect, p.near, p.far), 1e-9);
      }),
    );
  });

  it('agrees with three.js PerspectiveCamera (WebGL and WebGPU coordinate systems, reversed depth)', () => {
    const cam = new PerspectiveCamera(ref.fovyDeg, ref.aspect, ref.near, ref.far);
    cam.updateProjectionMatrix();
    expectClose(perspectiveNO(ref), cam.projectionMatrix.elements, 1e-12);

    const top = ref.near * Math.tan((ref.fovyDeg / 2) * DEG);
    const right = top * ref.aspect;
    const webgpu = new Matrix4().makePerspective(-right, right, top, -top, ref.near, ref.far, WebGPUCoordinateSystem);
    expectClose(perspectiveZO(ref), webgpu.elements, 1e-12);
    const reversed = new Matrix4().makePerspective(
      -right,
      right,
      top,
      -top,
      ref.near,
      ref.far,
      WebGPUCoordinateSystem,
      true,
    );
    expectClose(withDepthConvention(perspectiveZO(ref), { range: 'ZO', reversed: true }), reversed.elements, 1e-12);
  });

  it('maps the near plane to z_ndc = −1 (NO) or 0 (ZO), the far plane to 1, reversed Z swaps them', () => {
    const depthAt = (P: Float64Array, zView: number) => {
      const [, , z, w] = transform(P, [0.1, -0.2, zView, 1]);
      return z / w;
    };
    const cases = [
      { range: 'NO', reversed: false, near: -1, far: 1 },
      { range: 'ZO', reversed: false, near: 0, far: 1 },
      { range: 'NO', reversed: true, near: 1, far: -1 },
      { range: 'ZO', reversed: true, near: 1, far: 0 },
    ] as const;
    for (const c of cases) {
      const P = withDepthConvention(c.range === 'NO' ? perspectiveNO(ref) : perspectiveZO(ref), c);
      expect(depthAt(P, -ref.near)).toBeCloseTo(c.near, 10);
      expect(depthAt(P, -ref.far)).toBeCloseTo(c.far, 10);
    }
  });

  it('is left-handed: det < 0 (the −1 in row 4 flips z), and reversed Z makes det > 0', () => {
    // gl-matrix determinant as the reference.
    expect(mat4.determinant(perspectiveNO(ref))).toBeLessThan(0);
    expect(mat4.determinant(perspectiveZO(ref))).toBeLessThan(0);
    expect(mat4.determinant(withDepthConvention(perspectiveZO(ref), { range: 'ZO', reversed: true }))).toBeGreaterThan(
      0,
    );
  });

  it('P⁻¹ P = I, and points inside the frustum land inside the NDC cube', () => {
    fc.assert(
      fc.property(perspectiveArb, real(0, 1), real(-0.99, 0.99), real(-0.99, 0.99), (p, s, u, v) => {
        const P = perspectiveNO(p);
        expectClose(multiply(invert(P)!, P), identity(), 1e-6);
        const dist = p.near + s * (p.far - p.near);
        const half = dist * Math.tan((p.fovyDeg / 2) * DEG);
        const [x, y, z, w] = transform(P, [u * half * p.aspect, v * half, -dist, 1]);
        for (const c of [x / w, y / w, z / w]) expect(Math.abs(c)).toBeLessThanOrEqual(1 + 1e-9);
      }),
    );
  });
});

describe('general frustum', () => {
  it('agrees with gl-matrix frustum (NO) and three.js makePerspective (WebGL, WebGPU)', () => {
    fc.assert(
      fc.property(boundsArb, (b) => {
        expectClose(frustumNO(b), mat4.frustum(out16(), b.left, b.right, b.bottom, b.top, b.near, b.far), 1e-9);
        const gl = new Matrix4().makePerspective(
          b.left,
          b.right,
          b.top,
          b.bottom,
          b.near,
          b.far,
          WebGLCoordinateSystem,
        );
        expectClose(frustumNO(b), gl.elements, 1e-9);
        const gpu = new Matrix4().makePerspective(
          b.left,
          b.right,
          b.top,
          b.bottom,
          b.near,
          b.far,
          WebGPUCoordinateSystem,
        );
        expectClose(frustumZO(b), gpu.elements, 1e-9);
      }),
    );
  });

  it('an asymmetric frustum maps its near corners to the NDC corners', () => {
    // Hand calculation: the near rectangle's corner (r, t, −n) must land on (1, 1, −1).
    const P = frustumNO(box);
    const [x, y, z, w] = transform(P, [box.right, box.top, -box.near, 1]);
    expect([x / w, y / w, z / w].map((c) => Number(c.toFixed(12)))).toEqual([1, 1, -1]);
    const [x2, y2, , w2] = transform(P, [box.left, box.bottom, -box.near, 1]);
    expect([x2 / w2, y2 / w2].map((c) => Number(c.toFixed(12)))).toEqual([-1, -1]);
  });
});

describe('orthographic projection', () => {
  it('matches the reference values of docs/pipeline.md (l −2, r 3, b −1, t 2, n 0.5, f 20)', () => {
    expectRows(toRows(orthographicNO(box)), [
      [0.4, 0, 0, -0.2],
      [0, 0.6667, 0, -0.3333],
      [0, 0, -0.1026, -1.0513],
      [0, 0, 0, 1],
    ]);
  });

  it('errata 2: (1,1) is 2/(r−l) = 0.4, not 2n/(r−l) = 0.2', () => {
    const rows = toRows(orthographicNO(box));
    expect(rows[0][0]).toBeCloseTo(2 / 5, 12);
    expect(rows[0][0]).not.toBeCloseTo((2 * 0.5) / 5, 3);
  });

  it('agrees with gl-matrix orthoNO / orthoZO and three.js makeOrthographic', () => {
    fc.assert(
      fc.property(boundsArb, (b) => {
        expectClose(orthographicNO(b), mat4.orthoNO(out16(), b.left, b.right, b.bottom, b.top, b.near, b.far), 1e-9);
        expectClose(orthographicZO(b), mat4.orthoZO(out16(), b.left, b.right, b.bottom, b.top, b.near, b.far), 1e-9);
        const gl = new Matrix4().makeOrthographic(
          b.left,
          b.right,
          b.top,
          b.bottom,
          b.near,
          b.far,
          WebGLCoordinateSystem,
        );
        expectClose(orthographicNO(b), gl.elements, 1e-9);
        const rev = new Matrix4().makeOrthographic(
          b.left,
          b.right,
          b.top,
          b.bottom,
          b.near,
          b.far,
          WebGPUCoordinateSystem,
          true,
        );
        expectClose(withDepthConvention(orthographicZO(b), { range: 'ZO', reversed: true }), rev.elements, 1e-9);
      }),
    );
  });

  it('keeps w = 1 and is linear in depth', () => {
    const P = orthographicNO(box);
    const [, , z1, w1] = transform(P, [0, 0, -5, 1]);
    const [, , z2] = transform(P, [0, 0, -10, 1]);
    const [, , z3] = transform(P, [0, 0, -15, 1]);
    expect(w1).toBe(1);
    expect(z2 - z1).toBeCloseTo(z3 - z2, 12);
  });
});

describe('conversion to WebGL clip coordinates', () => {
  it('turns every depth convention back into OpenGL’s: glClipFromClip · P_convention = gl-matrix perspectiveNO', () => {
    const expected = mat4.perspectiveNO(out16(), ref.fovyDeg * DEG, ref.aspect, ref.near, ref.far);
    for (const range of ['NO', 'ZO'] as const) {
      for (const reversed of [false, true]) {
        const depth = { range, reversed };
        const P = withDepthConvention(range === 'NO' ? perspectiveNO(ref) : perspectiveZO(ref), depth);
        expectClose(multiply(glClipFromClip(depth), P), expected, 1e-12);
      }
    }
  });
});
