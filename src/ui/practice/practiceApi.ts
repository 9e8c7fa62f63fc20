/**
 * `pipeline.practice`: a practice set (src/ui/practice/practice.ts) driven from
 * a script or, through the bridge, from a slide deck: start a set from its
 * link value, read what is asked, answer, go on, get the summary, leave.
 * It comes with the teaching panels (right after the first frame).
 */
import * as v from 'valibot';
import { type Exercise, PLANE_NAMES } from '../../core/practice/exercise';
import type { NamedMistake, Verdict } from '../../core/practice/verdict';
import type { Rows } from '../../core/math/mat4';
import { partLabels } from './answerFields';

/** The practice card (src/ui/practice/practice.ts makes it), as the panels, the class and this API hold it. */
export interface Practice {
  element: HTMLElement;
  /** Start the set of a `#practice=` value; returns the problem when the value cannot be used. */
  start(value: string): string | null;
  /** The set of this value, when it next starts, is one the student made in the panel: a named mistake adds an exercise to it. */
  madeInPanel(value: string): void;
  leave(): void;
  active(): boolean;
  state(): PracticeState;
  /** Check an answer to the exercise posed, as the Check button does (recorded, shown in the panel). */
  answer(a: unknown): Checked;
  /** Go on to the next exercise (once the one posed is right or shown); false when it may not yet. */
  next(): boolean;
  summary(): string | null;
  /** Show the answer of the exercise posed, as "Show me" does (a live class's teacher reveals it to all). */
  reveal(): void;
}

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
  'an answer is { numbers: [...] }, { kept: true }, { plane: "left" | "right" | "bottom" | "top" | "near" | "far" | ' +
    '"behind the eye" }, { option: 0–3 }, { matrix: [4 rows of 4 numbers] } (repair), { scene: true } (set up: the ' +
    'scene as it is now) or { shader: true } (fix the shader: what the vertex shader gives now)',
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
