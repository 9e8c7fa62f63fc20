/**
 * `pipeline.practice`: a practice set (src/ui/practice/practice.ts) driven from
 * a script or, through the bridge, from a slide deck: start a set from its
 * link value, read what is asked, answer, go on, get the summary, leave.
 * It comes with the teaching panels (right after the first frame).
 */
import type { Checked, Practice, PracticeState } from './practice';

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
