/**
 * The checks of a student's answers to a practice exercise (src/core/practice/exercise.ts makes the exercises): numbers
 * within the stated tolerance, which way the others are off, a plane or "kept", the matrix offered, a repaired
 * matrix, a scene set up. A wrong answer that matches a mistake of the library (src/core/practice/mistakes.ts) is named with
 * its stage; no verdict carries a number from which the answer follows. Pure.
 */
import type { Rows } from '../math/mat4';
import { diagnose, mistakeMessage, mistakenClips, type Asked } from './mistakes';
import { asksNumbers, outsidePlanes, type ComputeSpace, type Exercise, type PlaneName } from './exercise';
import { afterStepMessage, afterStepMistakes } from './steps';
import { practicePipeline } from './scene';
import { judgeRepair, mistakeOfMatrix, STAGE_SYMBOL } from './repair';
import { checkSetup } from './setup';
import { judgeShader } from './shaderFix';
import type { NamedMistake, Verdict } from './verdict';
import type { PipelineParams } from '../pipeline/pipeline';

const PART_NAMES: Record<ComputeSpace, string[]> = {
  world: ['x', 'y', 'z'],
  view: ['x', 'y', 'z'],
  clip: ['x', 'y', 'z', 'w'],
  ndc: ['x', 'y', 'z'],
  screen: ['x', 'y', 'depth'],
};

/** The parts of an exercise's answer in numbers, as the verdict names them, each with its unit ('px' for a window x or y). */
export function answerParts(ex: Pick<Exercise, 'kind' | 'space'>): { name: string; unit: string }[] {
  if (!asksNumbers(ex.kind)) return [];
  const names =
    ex.kind === 'compute'
      ? PART_NAMES[ex.space!]
      : ex.kind === 'pixel'
        ? ['x', 'y']
        : ex.kind === 'after-step' || ex.kind === 'stack'
          ? ['x', 'y', 'z']
          : ['depth'];
  const inPixels = ex.kind === 'pixel' || (ex.kind === 'compute' && ex.space === 'screen');
  return names.map((name) => ({ name, unit: inPixels && name !== 'depth' ? 'px' : '' }));
}

const fmt = (v: number) => String(Number(v.toPrecision(4)) + 0);

/**
 * Numbers typed by a student against the expected ones, each within the tolerance: which are right, and which way the
 * others are off (never by how much).
 */
export function checkNumbers(
  expected: readonly number[],
  got: readonly number[],
  tolerance: number,
  names: readonly string[],
): Verdict {
  if (got.length !== expected.length)
    return {
      correct: false,
      message: `Give ${expected.length} numbers (${names.join(', ')}); there ${got.length === 1 ? 'is' : 'are'} ${got.length}.`,
    };
  if (!got.every(Number.isFinite)) return { correct: false, message: 'Every answer must be a finite number.' };
  const parts = expected.map((e, i) => {
    const d = got[i]! - e;
    return {
      name: names[i] ?? `#${i + 1}`,
      ok: Math.abs(d) <= tolerance,
      direction:
        Math.abs(d) <= tolerance ? ('right' as const) : d > 0 ? ('too large' as const) : ('too small' as const),
    };
  });
  const wrong = parts.filter((p) => !p.ok);
  if (wrong.length === 0) return { correct: true, message: 'Right.', parts };
  const right = parts.filter((p) => p.ok).map((p) => p.name);
  const rightText = right.length === 0 ? '' : `; ${right.join(' and ')} ${right.length === 1 ? 'is' : 'are'} right`;
  return {
    correct: false,
    message: `${wrong.map((p) => `${p.name} is ${p.direction}`).join('; ')}${rightText} (each within ±${tolerance} is right).`,
    parts,
  };
}

/** The mistakes of the stack (mistakeRules.ts). */
const STACK_MISTAKES: ReadonlySet<string> = new Set(['parent-left-out', 'stack-reversed']);

/** What a numbers exercise asks, as the library of mistakes reads it. */
const askedOf = (ex: Exercise): Asked =>
  ex.kind === 'compute'
    ? { kind: 'compute', space: ex.space! }
    : ex.kind === 'stack'
      ? { kind: 'compute', space: 'world' }
      : ex.kind === 'pixel'
        ? { kind: 'pixel' }
        : { kind: 'depth' };

/**
 * A wrong answer in numbers, held against the library of mistakes on the
 * exercise's own scene: a match is named with its stage (all matches are
 * listed); with none, the verdict says which numbers are right and which
 * way the others are off.
 */
function numbersVerdict(ex: Exercise, got: readonly number[]): Verdict {
  const v = checkNumbers(
    ex.expected!,
    got,
    ex.tolerance!,
    answerParts(ex).map((p) => p.name),
  );
  if (v.correct || !v.parts) return v;
  if (ex.afterStep) return afterStepVerdict(ex, got, v);
  const asked = askedOf(ex);
  const found = diagnose(
    practicePipeline(ex.scene),
    ex.scene.params,
    ex.trace.object.slice(0, 3) as [number, number, number],
    asked,
    ex.tolerance!,
    got,
  );
  if (found.length === 0) return v;
  // (A stack question names the stack's own mistakes first, where another would give the same numbers.)
  if (ex.kind === 'stack') found.sort((a, b) => Number(!STACK_MISTAKES.has(a.id)) - Number(!STACK_MISTAKES.has(b.id)));
  const mistakes = found.map((m) => ({ id: m.id, name: m.name, stage: m.stage }));
  const also =
    found.length > 1
      ? ` (${found
          .slice(1)
          .map((m) => m.name)
          .join(', ')} would give the same answer.)`
      : '';
  return { ...v, message: `${mistakeMessage(found[0]!, asked)}${also}`, mistake: mistakes[0]!, mistakes };
}

/** A wrong after-step answer that is the steps in written order, or all of M, named (with no number of the answer). */
function afterStepVerdict(ex: Exercise, got: readonly number[], v: Verdict): Verdict {
  const a = ex.afterStep!;
  const p = ex.trace.object.slice(0, 3) as [number, number, number];
  const found = afterStepMistakes(a, p).filter((m) => m.answer.every((x, i) => Math.abs(x - got[i]!) <= ex.tolerance!));
  const first = found[0];
  if (!first) return v;
  // The written order is the library's mistake (src/core/practice/mistakeRules.ts); taking all of M is this question's own.
  const mistake =
    first.id === 'steps-left-to-right'
      ? { id: 'steps-left-to-right' as const, name: 'the steps applied in written order', stage: 'modeling' as const }
      : null;
  return { ...v, message: afterStepMessage(first.id, a), ...(mistake ? { mistake, mistakes: [mistake] } : {}) };
}

/** An answer to an exercise: numbers (compute, pixel, depth), a plane or "kept" (clipped), an option's index (matrix). */
export type Answer =
  | { numbers: readonly number[] }
  | { kept: true }
  | { plane: PlaneName }
  | { option: number }
  | { matrix: Rows }
  | { params: PipelineParams }
  /** shader: what the student's vertex shader gives, x y z w per vertex of the exercise's model. */
  | { clip: ArrayLike<number> };

/** Check an answer; an answer of the wrong shape is said so, never thrown. Every verdict says its mistake (null: none named). */
export function checkAnswer(
  ex: Exercise,
  a: Answer,
): Verdict & { mistake: NamedMistake | null; mistakes: NamedMistake[] } {
  const v = verdictOf(ex, a);
  return { ...v, mistake: v.mistake ?? null, mistakes: v.mistakes ?? [] };
}

function verdictOf(ex: Exercise, a: Answer): Verdict {
  if (asksNumbers(ex.kind)) {
    if (!('numbers' in a)) return { correct: false, message: 'This question wants numbers.' };
    return numbersVerdict(ex, a.numbers);
  }
  if (ex.kind === 'clipped') return clippedVerdict(ex, a);
  if (ex.kind === 'repair') {
    if (!('matrix' in a))
      return { correct: false, message: `This question wants the ${STAGE_SYMBOL[ex.repair!.stage]} fixed.` };
    return repairVerdict(ex, a.matrix);
  }
  if (ex.kind === 'setup') {
    if (!('params' in a)) return { correct: false, message: 'This question checks the scene as you have set it up.' };
    return checkSetup(ex.setup!.goal, a.params, ex.scene.model);
  }
  if (ex.kind === 'shader') {
    if (!('clip' in a)) return { correct: false, message: 'This question checks what your vertex shader gives.' };
    return judgeShader(ex.scene, ex.shaderFix?.line ?? 6, a.clip);
  }
  const what = ex.kind === 'order' ? 'orders' : 'matrices';
  if (!('option' in a) || !Number.isInteger(a.option) || a.option < 0 || a.option >= ex.options!.length)
    return { correct: false, message: `Choose one of the ${ex.options!.length} ${what}.` };
  if (a.option === ex.answerIndex) return { correct: true, message: 'Right.' };
  const o = ex.options![a.option]!;
  // (An order is not named as the written order's reverse: that would say which other one is right.)
  if (ex.kind === 'order')
    return { correct: false, message: `That order places the model elsewhere: ${o.why} (Modeling, stage 1).` };
  return {
    correct: false,
    message: `That one has ${o.label}: ${o.why} (Projection, stage 3).`,
    mistake: o.mistake ?? null,
    mistakes: o.mistake ? [o.mistake] : [],
  };
}

/**
 * Whether clipping keeps the vertex, or which plane cuts it, judged as the planes are; a wrong answer that a mistake
 * of the library makes right is named.
 */
function plainClippedVerdict(ex: Exercise, a: Answer): Verdict {
  const planes = ex.planes!;
  // (Kept where it is not: which plane cuts it is the answer, so the verdict says only how to find it.)
  if ('kept' in a)
    return planes.length === 0
      ? { correct: true, message: 'Right: it is inside every plane, and kept.' }
      : {
          correct: false,
          message:
            'It is not kept: it lies outside at least one plane. Compare each of its clip coordinates x, y and z with ' +
            'w (stage 3, Projection).',
        };
  if (!('plane' in a)) return { correct: false, message: 'Say “kept” or name a plane.' };
  if (planes.length === 0) return { correct: false, message: 'It is inside every plane: nothing cuts it.' };
  return planes.includes(a.plane)
    ? {
        correct: true,
        message:
          planes.length > 1
            ? `Right; it is also outside ${planes.filter((p) => p !== a.plane).join(' and ')}.`
            : 'Right.',
      }
    : { correct: false, message: `It is inside the ${a.plane} plane.` };
}

function clippedVerdict(ex: Exercise, a: Answer): Verdict {
  const v = plainClippedVerdict(ex, a);
  if (v.correct || !('kept' in a || 'plane' in a)) return v;
  const pl = practicePipeline(ex.scene);
  // The answer is right under a mistake whose planes are not the right ones: that mistake is named.
  const rightUnder = (planes: PlaneName[]) => ('kept' in a ? planes.length === 0 : planes.includes(a.plane));
  const found = mistakenClips(pl, ex.scene.params, ex.trace.object.slice(0, 3) as [number, number, number])
    .filter(({ clip }) => rightUnder(outsidePlanes(clip, pl)))
    .map(({ mistake }) => mistake);
  if (found.length === 0) return v;
  return {
    ...v,
    message: `${v.message} ${mistakeMessage(found[0]!, { kind: 'compute', space: 'clip' })}`,
    mistake: found[0]!,
    mistakes: found,
  };
}

/**
 * What a repaired matrix does: right when its picture is the target's (and
 * then what the wrong cell was, named by the library when it is a mistake);
 * else which cells it changed that were right, which way the wrong cell is
 * still off, or the library's mistake the student's matrix now is.
 */
function repairVerdict(ex: Exercise, got: Rows): Verdict {
  const r = ex.repair!;
  const j = judgeRepair(ex.scene.params, ex.scene.model, r, got);
  const at = ([i, k]: [number, number]) => `row ${i + 1}, column ${k + 1}`;
  const asked: Asked = { kind: 'compute', space: 'clip' };
  if (j.unusable) return { correct: false, message: j.unusable };
  if (j.correct) {
    const why = r.mistake ? ` The wrong value is a common mistake. ${mistakeMessage(r.mistake, asked)}` : '';
    return {
      correct: true,
      message:
        `Right: the picture is the target's. ${at(r.cell)} was wrong (${fmt(r.wrong[r.cell[0]]![r.cell[1]]!)}; ` +
        `it is ${fmt(r.right[r.cell[0]]![r.cell[1]]!)}).${why}`,
    };
  }
  const said: string[] = [];
  if (j.changedRight.length > 0)
    said.push(
      `${j.changedRight.map((c) => `${at(c)} was right as it was (${fmt(r.right[c[0]]![c[1]]!)})`).join('; ')}.`,
    );
  if (j.wrongCellValue !== null)
    said.push(
      `${at(r.cell)} is the wrong cell, but ${fmt(j.wrongCellValue)} is not its value: it is ` +
        `${j.wrongCellValue > r.right[r.cell[0]]![r.cell[1]]! ? 'too large' : 'too small'}.`,
    );
  else said.push('A cell is still wrong.');
  // A matrix the student made that is a mistake of the library (not the one posed, which would point at its cell).
  const changed = got.some((row, i) => row.some((v, k) => Math.abs(v - r.wrong[i]![k]!) > 5e-4));
  const m = changed ? mistakeOfMatrix(r.params, r.stage, got) : null;
  if (m) said.push(mistakeMessage(m, asked));
  const named = m ? { mistake: m, mistakes: [m] } : {};
  return {
    correct: false,
    message: `The picture is up to ${Number.isFinite(j.off) ? fmt(j.off) : 'infinitely many'} px from the target. ${said.join(' ')}`,
    ...named,
  };
}
