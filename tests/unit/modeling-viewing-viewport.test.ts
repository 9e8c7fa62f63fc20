import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { real } from './arbitraries';
import { mat4, vec3 } from 'gl-matrix';
import { Euler, Matrix4, PerspectiveCamera, Quaternion, Vector3 } from 'three';
import { fromRows, toRows, transform } from '../../src/core/math/mat4';
import {
  rotationX,
  rotationY,
  rotationZ,
  worldFromObjectSteps,
  worldFromObjectTRS,
} from '../../src/core/pipeline/modeling';
import {
  cameraAxesLookAt,
  viewFromWorldLookAt,
  viewFromWorldRT,
  worldFromViewRT,
} from '../../src/core/pipeline/viewing';
import { screenFromNdc } from '../../src/core/pipeline/viewport';
import { expectClose, expectRows, out16 } from './helpers';

const DEG = Math.PI / 180;
const v3 = fc.tuple(real(-50, 50), real(-50, 50), real(-50, 50));
const angles = fc.tuple(real(-360, 360), real(-360, 360), real(-360, 360));

describe('storage order', () => {
  it('stores rows column-major: the translation sits at m[12..14], as in gl-matrix and three.js', () => {
    const M = fromRows([
      [1, 2, 3, 4],
      [5, 6, 7, 8],
      [9, 10, 11, 12],
      [0, 0, 0, 1],
    ]);
    expect(Array.from(M)).toEqual([1, 5, 9, 0, 2, 6, 10, 0, 3, 7, 11, 0, 4, 8, 12, 1]);
    expect(Array.from(M)).toEqual(new Matrix4().set(1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 0, 0, 1).elements);
    expect(toRows(M)[1]).toEqual([5, 6, 7, 8]);
  });
});

describe('modeling: worldFromObject', () => {
  it('single rotations agree with gl-matrix fromXRotation / fromYRotation / fromZRotation', () => {
    for (const deg of [0, 30, -75, 180, 400]) {
      expectClose(rotationX(deg), mat4.fromXRotation(out16(), deg * DEG));
      expectClose(rotationY(deg), mat4.fromYRotation(out16(), deg * DEG));
      expectClose(rotationZ(deg), mat4.fromZRotation(out16(), deg * DEG));
    }
  });

  it('T · Rx · Ry · Rz · S agrees with three.js Matrix4.compose and Euler order XYZ', () => {
    fc.assert(
      fc.property(v3, angles, v3, (t, r, s) => {
        const expected = new Matrix4().compose(
          new Vector3(...t),
          new Quaternion().setFromEuler(new Euler(r[0] * DEG, r[1] * DEG, r[2] * DEG, 'XYZ')),
          new Vector3(...s),
        );
        expectClose(worldFromObjectTRS({ translation: t, rotationDeg: r, scale: s }), expected.elements, 1e-9);
      }),
    );
  });

  it('scales first, then rotates, then translates (hand calculation)', () => {
    // p = (1, 0, 0); scale 2 → (2, 0, 0); rotate 90° about z → (0, 2, 0); translate (1, 2, 3) → (1, 4, 3).
    const M = worldFromObjectTRS({ translation: [1, 2, 3], rotationDeg: [0, 0, 90], scale: [2, 2, 2] });
    expect(transform(M, [1, 0, 0, 1]).map((c) => Number(c.toFixed(12)) + 0)).toEqual([1, 4, 3, 1]);
    // A direction (w = 0) is not translated.
    expect(transform(M, [1, 0, 0, 0]).map((c) => Number(c.toFixed(12)) + 0)).toEqual([0, 2, 0, 0]);
  });

  it('a negative scale is a reflection: det < 0', () => {
    const M = worldFromObjectTRS({ translation: [0, 0, 0], rotationDeg: [10, 20, 30], scale: [-1, 1, 1] });
    expect(mat4.determinant(M)).toBeCloseTo(-1, 12);
  });

  it('a typed affine matrix step is taken as written, row by row', () => {
    const rows = [
      [1, 0.5, 0, 2],
      [0, 1, 0, -1],
      [0, 0, 1, 0.25],
      [0, 0, 0, 1],
    ] as const;
    const M = worldFromObjectSteps([{ kind: 'matrix', rows: rows.map((r) => [...r]) as never }]);
    // Hand calculation: (1, 2, 3) ↦ (1 + 0.5·2 + 2, 2 − 1, 3 + 0.25) = (4, 1, 3.25).
    expect(transform(M, [1, 2, 3, 1])).toEqual([4, 1, 3.25, 1]);
  });
});

describe('viewing: viewFromWorld', () => {
  it('agrees with gl-matrix lookAt and with three.js camera.matrixWorldInverse', () => {
    fc.assert(
      fc.property(v3, v3, (eye, target) => {
        fc.pre(Math.hypot(eye[0] - target[0], eye[1] - target[1], eye[2] - target[2]) > 1e-3);
        const dir = vec3.normalize(vec3.create(), [target[0] - eye[0], target[1] - eye[1], target[2] - eye[2]]);
        fc.pre(Math.abs(dir[1]) < 0.999); // up = +y must not be parallel to the view direction
        const V = viewFromWorldLookAt({ eye, target, up: [0, 1, 0] });
        expectClose(V, mat4.lookAt(out16(), eye, target, [0, 1, 0]), 1e-6);
        const cam = new PerspectiveCamera();
        cam.position.set(...eye);
        cam.lookAt(...target);
        cam.updateMatrixWorld(true);
        expectClose(V, cam.matrixWorldInverse.elements, 1e-6);
      }),
    );
  });

  it('R holds the camera axes as columns and t the camera position (hand calculation)', () => {
    // Eye on +x looking at the origin: the camera's z points back along +x, its x along −z.
    const axes = cameraAxesLookAt({ eye: [5, 0, 0], target: [0, 0, 0], up: [0, 1, 0] });
    expect(axes.z).toEqual([1, 0, 0]);
    expect(axes.x.map((c) => c + 0)).toEqual([0, 0, -1]);
    expect(axes.y.map((c) => c + 0)).toEqual([0, 1, 0]);
    const V = viewFromWorldRT(axes, [5, 0, 0]);
    expectRows(toRows(V), [
      [0, 0, -1, 0],
      [0, 1, 0, 0],
      [1, 0, 0, -5],
      [0, 0, 0, 1],
    ]);
    // The eye maps to the origin, the target to (0, 0, −5): straight down −z.
    expect(transform(V, [5, 0, 0, 1]).map((c) => c + 0)).toEqual([0, 0, 0, 1]);
    expect(transform(V, [0, 0, 0, 1]).map((c) => c + 0)).toEqual([0, 0, -5, 1]);
  });

  it('[Rᵀ −Rᵀt] is the inverse of the camera placement [R t] (gl-matrix invert)', () => {
    const p = { eye: [3, 2, 6] as const, target: [0, 0.5, 0] as const, up: [0, 1, 0] as const };
    const axes = cameraAxesLookAt(p);
    expectClose(viewFromWorldRT(axes, p.eye), mat4.invert(out16(), worldFromViewRT(axes, p.eye))!, 1e-12);
  });
});

describe('viewport: screenFromNdc', () => {
  it('maps NDC to window pixels with the origin at the lower left (hand calculation, with an offset)', () => {
    const vp = { x: 100, y: 50, width: 640, height: 480, near: 0, far: 1 };
    const S = screenFromNdc(vp, 'NO');
    expectRows(toRows(S), [
      [320, 0, 0, 420],
      [0, 240, 0, 290],
      [0, 0, 0.5, 0.5],
      [0, 0, 0, 1],
    ]);
    expect(transform(S, [-1, -1, -1, 1])).toEqual([100, 50, 0, 1]); // lower-left near corner
    expect(transform(S, [1, 1, 1, 1])).toEqual([740, 530, 1, 1]); // upper-right far corner
    expect(transform(S, [0, 0, 0, 1])).toEqual([420, 290, 0.5, 1]); // centre
  });

  it('maps z_ndc ∈ [0, 1] to [n_s, f_s] under the ZO range, and a custom glDepthRange under NO', () => {
    const Szo = screenFromNdc({ x: 0, y: 0, width: 2, height: 2, near: 0.2, far: 0.8 }, 'ZO');
    expect(transform(Szo, [0, 0, 0, 1])[2]).toBeCloseTo(0.2, 12);
    expect(transform(Szo, [0, 0, 1, 1])[2]).toBeCloseTo(0.8, 12);
    const Sno = screenFromNdc({ x: 0, y: 0, width: 2, height: 2, near: 0.2, far: 0.8 }, 'NO');
    expect(transform(Sno, [0, 0, -1, 1])[2]).toBeCloseTo(0.2, 12);
    expect(transform(Sno, [0, 0, 1, 1])[2]).toBeCloseTo(0.8, 12);
  });
});
