/**
 * `pipeline.practice`: a practice set (src/ui/practice/practice.ts) driven from
 * a script or, through the bridge, from a slide deck: start a set from its
 * link value, read what is asked, answer, go on, get the summary, leave.
 * It comes with the teaching panels (right after the first frame).
 */
import * as v from 'valibot';
import { type Exercise, type NamedMistake, PLANE_NAMES } from '../../core/practice';
import type { Rows } from '../../core/mat4';
import type { Verdict } from '../../core/practiceCheck';
import { partLabels } from './answerFields';
import type { Practice } from './practice';

/** Where a set stands, for the API: the exercise posed (null when the set is done) and how far the set is. */
export interface PracticeState {
  active: boolean;
  link: string | null;
  index: number;
  count: number;
  exercise: {
    kind: Exercise['kind'];
    level: Exercise['level'];
    seed: number;
    vertex: number;
    prompt: string;
    parts?: string[];
    choices?: number;
    /** repair: the stage and its matrix as posed (one cell wrong). */
    matrix?: { stage: string; rows: Rows };
    /** setup: the kind of goal. */
    goal?: string;
    /** fix the shader: the shader posed and its wrong line. */
    shader?: { source: string; line: number };
  } | null;
  done: boolean;
}

/** A verdict as the page gives it: with its mistake (null: none named), every match, and this exercise's count of Checks. */
export type Checked = Verdict & { mistake: NamedMistake | null; mistakes: NamedMistake[]; attempt: number };

/** An answer as the API takes it: numbers, "kept", a plane, or a matrix's index. */
export const AnswerSchema = v.union(
  [
    v.strictObject({ numbers: v.pipe(v.array(v.number()), v.maxLength(8)) }),
    v.strictObject({ kept: v.literal(true) }),
    v.strictObject({ plane: v.picklist(PLANE_NAMES) }),
    v.strictObject({ option: v.pipe(v.number(), v.integer()) }),
    v.strictObject({
      matrix: v.pipe(v.array(v.pipe(v.array(v.pipe(v.number(), v.finite())), v.length(4))), v.length(4)),
    }),
    v.strictObject({ scene: v.literal(true) }),
    v.strictObject({ shader: v.literal(true) }),
  ],
  'an answer is { numbers: [...] }, { kept: true }, { plane: "left" | "right" | "bottom" | "top" | "near" | "far" | "behind the eye" }, { option: 0–3 }, { matrix: [4 rows of 4 numbers] } (repair), { scene: true } (set up: the scene as it is now) or { shader: true } (fix the shader: what the vertex shader gives now)',
);

/** The exercise posed, as `state()` gives it: what is asked, and what the answer is made of. */
export const exerciseState = (ex: Exercise): NonNullable<PracticeState['exercise']> => ({
  kind: ex.kind,
  level: ex.level,
  seed: ex.seed,
  vertex: ex.vertex,
  prompt: ex.prompt,
  ...(ex.expected ? { parts: partLabels(ex) } : {}),
  ...(ex.options ? { choices: ex.options.length } : {}),
  ...(ex.repair ? { matrix: { stage: ex.repair.stage, rows: ex.repair.wrong } } : {}),
  ...(ex.setup ? { goal: ex.setup.goal.kind } : {}),
  ...(ex.shaderFix ? { shader: { source: ex.shaderFix.source, line: ex.shaderFix.line } } : {}),
});

export interface PracticeApi {
  /** Start a set: the value of a `#practice=` link, e.g. `set:compute,matrix:4:2:7` (docs/url.md). */
  start(link: string): { ok: true; state: PracticeState } | { ok: false; errors: { path: string; message: string }[] };
  /** The exercise posed and how far the set is. */
  state(): PracticeState;
  /** Check an answer: `{ numbers: [...] }`, `{ kept: true }`, `{ plane: 'near' }` or `{ option: 2 }`. */
  answer(answer: unknown): Checked;
  /** Go on once the exercise is right or shown; ok is false before. */
  next(): { ok: boolean; state: PracticeState };
  /** The summary the student can copy (null without a set). */
  summary(): string | null;
  /** Leave the set: the scene from before it comes back. */
  leave(): PracticeState;
}

export function practiceApiOf(p: Practice): PracticeApi {
  return {
    start(link) {
      if (typeof link !== 'string')
        return {
          ok: false,
          errors: [
            {
              path: 'practice',
              message: 'start takes the value of a #practice= link, a string such as "set:compute,matrix:4:2:7"',
            },
          ],
        };
      const problem = p.start(link);
      return problem ? { ok: false, errors: [{ path: 'practice', message: problem }] } : { ok: true, state: p.state() };
    },
    state: () => p.state(),
    answer: (a) => p.answer(a),
    next: () => ({ ok: p.next(), state: p.state() }),
    summary: () => p.summary(),
    leave() {
      p.leave();
      return p.state();
    },
  };
}
