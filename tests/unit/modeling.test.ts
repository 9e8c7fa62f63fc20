/**
 * The modeling stage's own pieces (core/pipeline/modeling.ts), by hand and by gl-matrix: the axes of a rotation step, a
 * rotation about a named axis, and when a list of steps is the five of the t / rotation / s fields.
 */
import { describe, expect, it } from 'vitest';
import { mat4 } from 'gl-matrix';
import {
  axisVector,
  rotationAbout,
  trsOfSteps,
  trsSteps,
  worldFromObjectTRS,
  type ModelingStep,
} from '../../src/core/pipeline/modeling';
import { transform } from '../../src/core/math/mat4';
import { expectClose, out16 } from './helpers';

const DEG = Math.PI / 180;

describe('the axis of a rotation step', () => {
  it('a named axis is its unit vector, and a typed one is divided by its length (by hand)', () => {
    expect(axisVector('x')).toEqual([1, 0, 0]);
    expect(axisVector('y')).toEqual([0, 1, 0]);
    expect(axisVector('z')).toEqual([0, 0, 1]);
    // |(0, 3, 4)| = 5; |(−2, 0, 0)| = 2.
    expect(axisVector([0, 3, 4])).toEqual([0, 0.6, 0.8]);
    expect(axisVector([-2, 0, 0])).toEqual([-1, 0, 0]);
  });

  it('a turn about a named axis leaves a point on that axis exactly where it is, at every whole degree', () => {
    // (Rodrigues' c + (1 − c) is not always 1 in doubles: at −269° it is 1 − 2⁻⁵³. The card writes these entries.)
    const axes = [
      ['x', [2, 0, 0, 1]],
      ['y', [0, 2, 0, 1]],
      ['z', [0, 0, 2, 1]],
    ] as const;
    for (const [axis, p] of axes)
      for (let deg = -360; deg <= 360; deg++) expect(transform(rotationAbout(axis, deg), [...p])).toEqual([...p]);
  });

  it('a turn about a named axis is gl-matrix fromXRotation, fromYRotation, fromZRotation', () => {
    for (const deg of [-269, -90, 30, 45, 123.4, 300]) {
      expectClose(rotationAbout('x', deg), mat4.fromXRotation(out16(), deg * DEG), 1e-12);
      expectClose(rotationAbout('y', deg), mat4.fromYRotation(out16(), deg * DEG), 1e-12);
      expectClose(rotationAbout('z', deg), mat4.fromZRotation(out16(), deg * DEG), 1e-12);
    }
  });
});

describe('the t / rotation / s fields and the steps', () => {
  const trs = {
    translation: [1, -2, 3] as [number, number, number],
    rotationDeg: [10, 20, 30] as [number, number, number],
    scale: [2, 1, 0.5] as [number, number, number],
  };

  it('the five steps of the fields read back as the fields, and their product is T · Rx · Ry · Rz · S by gl-matrix', () => {
    expect(trsOfSteps(trsSteps(trs))).toEqual(trs);
    const want = mat4.create();
    mat4.translate(want, want, trs.translation);
    mat4.rotateX(want, want, 10 * DEG);
    mat4.rotateY(want, want, 20 * DEG);
    mat4.rotateZ(want, want, 30 * DEG);
    mat4.scale(want, want, trs.scale);
    expectClose(worldFromObjectTRS(trs), want, 1e-6);
  });

  it('any other list is not the fields: another length, a step off, another kind or axis in any place', () => {
    const five = trsSteps(trs);
    const changed = (i: number, step: ModelingStep) => five.map((s, j) => (j === i ? step : s));
    const other: ModelingStep[][] = [
      [],
      five.slice(0, 4),
      [...five, { kind: 'translate', by: [0, 0, 0] }],
      changed(0, { ...five[0]!, on: false }),
      changed(4, { ...five[4]!, on: false }),
      changed(0, { kind: 'scale', by: [1, 1, 1] }),
      changed(4, { kind: 'translate', by: [1, 1, 1] }),
      changed(1, { kind: 'translate', by: [1, 1, 1] }),
      changed(2, { kind: 'scale', by: [1, 1, 1] }),
      changed(3, { kind: 'translate', by: [1, 1, 1] }),
      changed(1, { kind: 'rotate', axis: 'y', deg: 10 }),
      changed(2, { kind: 'rotate', axis: 'z', deg: 20 }),
      changed(3, { kind: 'rotate', axis: 'x', deg: 30 }),
      changed(1, { kind: 'rotate', axis: [1, 0, 0], deg: 10 }),
    ];
    for (const steps of other) expect(trsOfSteps(steps), JSON.stringify(steps)).toBeNull();
  });
});
