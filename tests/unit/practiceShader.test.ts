/**
 * "Fix the shader": the exercise posed, and the verdicts on what a student's
 * shader gives. The clip coordinates a shader would give are written here
 * with gl-matrix from the exercise's own matrices, as the GPU would compute
 * them (the browser test runs the real shader).
 */
import { describe, expect, it } from 'vitest';
import { mat4, vec4 } from 'gl-matrix';
import { makeExercise, PRACTICE_KINDS } from '../../src/core/practice/exercise';
import { checkAnswer } from '../../src/core/practice/check';
import { practicePipeline } from '../../src/core/practice/scene';
import { SHADER_FIX_MISTAKES } from '../../src/core/practice/shaderFix';
import { SHADER_PRESETS } from '../../src/core/shader/presets';
import { modelById, vertexCount, vertexOf } from '../../src/core/models/models';
import { parsePractice } from '../../src/core/practice/set';

type Formula = (M: mat4, V: mat4, P: mat4, p: number[]) => number[];
const mul = (...ms: mat4[]) => ms.reduce((a, b) => mat4.multiply(mat4.create(), a, b));
const at = (m: mat4, v: number[]) => Array.from(vec4.transformMat4(vec4.create(), v as unknown as vec4, m));
/** What each shader gives, by gl-matrix: the right one and the five mistakes posed. */
const FORMULAS: Record<string, Formula> = {
  right: (M, V, P, p) => at(mul(P, V, M), [...p, 1]),
  'wrong-order': (M, V, P, p) => at(mul(M, V, P), [...p, 1]),
  'w-zero': (M, V, P, p) => at(mul(P, V, M), [...p, 0]),
  'transposed-projection': (M, V, P, p) => at(mul(mat4.transpose(mat4.create(), P), V, M), [...p, 1]),
  'no-projection': (M, V, _P, p) => at(mul(V, M), [...p, 1]),
  'projection-only': (_M, _V, P, p) => at(P, [...p, 1]),
  wave: (M, V, P, p) => at(mul(P, V, M), [p[0]!, p[1]! + 0.2 * Math.sin(4 * p[0]!), p[2]!, 1]),
};

/** The clip coordinates of every vertex of the exercise's model under a formula, as 32-bit floats (the GPU's). */
function clipUnder(ex: ReturnType<typeof makeExercise>, f: Formula): Float32Array {
  const pl = practicePipeline(ex.scene);
  const M = Float32Array.from(pl.worldFromObject) as unknown as mat4,
    V = Float32Array.from(pl.viewFromWorld) as unknown as mat4,
    P = Float32Array.from(pl.clipFromView) as unknown as mat4;
  const m = modelById(ex.scene.model);
  const out = new Float32Array(4 * vertexCount(m));
  for (let i = 0; i < vertexCount(m); i++) out.set(f(M, V, P, [...vertexOf(m, i)]), 4 * i);
  return out;
}

/** The wrong line of each preset a fix-the-shader exercise poses, written out by hand. */
const WRONG_LINES: Record<string, string> = {
  'wrong-order': 'gl_Position = modelMatrix * viewMatrix * projectionMatrix * vec4(position, 1.0);',
  'w-zero': 'gl_Position = projectionMatrix * viewMatrix * modelMatrix * vec4(position, 0.0);',
  'no-projection': 'gl_Position = viewMatrix * modelMatrix * vec4(position, 1.0);',
  'projection-only': 'gl_Position = projectionMatrix * vec4(position, 1.0);',
  'transposed-projection':
    'gl_Position = transpose(projectionMatrix) * viewMatrix * modelMatrix * vec4(position, 1.0);',
};

describe('fix the shader', () => {
  it('is a kind of its own, in a link too, and poses one of the five classic mistakes, the same for the same seed', () => {
    expect(PRACTICE_KINDS).toContain('shader');
    expect('set' in parsePractice('set:shader,compute:3:2:7')).toBe(true);
    const seen = new Set<string>();
    for (let seed = 1; seed <= 40; seed++) {
      const ex = makeExercise('shader', seed, 2);
      expect(makeExercise('shader', seed, 2).shaderFix).toEqual(ex.shaderFix);
      const fix = ex.shaderFix!;
      seen.add(fix.preset);
      expect(fix.source).toBe(SHADER_PRESETS.find((p) => p.id === fix.preset)!.source);
      // The line posed is the preset's wrong one, as a student would write it (by hand, not from the presets).
      expect(fix.source.split('\n')[fix.line - 1]!.trim()).toBe(WRONG_LINES[fix.preset]);
      expect(ex.prompt).toContain(`line ${fix.line}`);
    }
    expect([...seen].sort()).toEqual(Object.keys(SHADER_FIX_MISTAKES).sort());
    // Level 1: the three a first program makes most.
    for (let seed = 1; seed <= 20; seed++)
      expect(['wrong-order', 'w-zero', 'no-projection']).toContain(makeExercise('shader', seed, 1).shaderFix!.preset);
  });

  it('is right when gl_Position is P · V · M · p at every vertex, within the GPU’s precision', () => {
    for (const seed of [3, 11, 29]) {
      const ex = makeExercise('shader', seed, 3);
      const v = checkAnswer(ex, { clip: clipUnder(ex, FORMULAS.right!) });
      expect(v.correct, `seed ${seed}`).toBe(true);
      expect(v.mistake).toBeNull();
    }
  });

  it('names each classic mistake as the practice library does, with its stage, and no number of the answer', () => {
    let named = 0;
    for (const [preset, id] of Object.entries(SHADER_FIX_MISTAKES)) {
      for (const seed of [5, 17]) {
        const ex = makeExercise('shader', seed, 3);
        const v = checkAnswer(ex, { clip: clipUnder(ex, FORMULAS[preset]!) });
        expect(v.correct, `${preset} seed ${seed}`).toBe(false);
        expect(
          v.mistakes.map((m) => m.id),
          `${preset} seed ${seed}`,
        ).toContain(id);
        expect(v.message).toMatch(/^Not yet\. It looks as if|^Not yet\. The translation is lost/);
        // No coordinate of any vertex's right gl_Position in the words.
        const right = clipUnder(ex, FORMULAS.right!);
        for (const x of right) {
          const written = String(Number(x.toPrecision(3)));
          if (/\.\d\d/.test(written)) expect(v.message).not.toContain(written);
        }
        expect(v.message).not.toMatch(/\d\.\d/);
        named++;
      }
    }
    expect(named).toBe(10);
  });

  it('says how many vertices are off, and where to look, for a shader that is wrong in no known way', () => {
    const ex = makeExercise('shader', 9, 2);
    const v = checkAnswer(ex, { clip: clipUnder(ex, FORMULAS.wave!) });
    expect(v.correct).toBe(false);
    expect(v.mistake).toBeNull();
    expect(v.message).toMatch(/^Not yet: gl_Position is not P · V · M · \(p, 1\) at (any|\d+) of the \d+ vertices\./);
    expect(v.message).toContain(`line ${ex.shaderFix!.line}`);
    // An answer of another shape, or of the wrong length, is said so.
    expect(checkAnswer(ex, { numbers: [1, 2] }).message).toBe('This question checks what your vertex shader gives.');
    expect(checkAnswer(ex, { clip: [1, 2, 3, 4] }).message).toMatch(/must give \d+ vertices/);
  });
});
