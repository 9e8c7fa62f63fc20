/**
 * A practice set's progress, kept in this browser per set (localStorage, by the set's link): where the student is,
 * what they did on each exercise, the scene from before the set, and the exercises a named mistake added. Read back
 * only when it fits the set; otherwise the set starts again. Nothing is sent anywhere.
 */
import { encodePractice, MAX_SEED, type PracticeSet } from '../../core/practice/set';
import { PRACTICE_KINDS, type Exercise, type PracticeKind } from '../../core/practice/exercise';

/** What a student did on one exercise. */
export interface Result {
  correct: boolean;
  tries: number;
  hints: number;
  /** A named mistake here has added an exercise (one per exercise). */
  added?: boolean;
  revealed: boolean;
  ms: number;
}
export interface Progress {
  index: number;
  results: (Result | null)[];
  startedAt: number;
  /** The scene before the set began, given back on leaving (kept here so that a reload does not lose it). */
  before?: unknown;
  /** A set the student made in the panel: a named mistake adds one more exercise on the same step (a link's set stays as its link says). */
  adaptive?: boolean;
  /** The exercises added so, after the set's own. */
  extra?: { kind: PracticeKind; seed: number }[];
}

/** Where a set's progress is kept in localStorage: one entry per set, by its link. */
const KEY = (s: PracticeSet) => `pipeline.practice:${encodePractice(s)}`;

/** The progress kept for a set of `n` exercises (and the ones a named mistake added to it), or a fresh one. */
export function readProgress(storage: Storage | null, set: PracticeSet, n: number): Progress {
  try {
    const v = JSON.parse(storage?.getItem(KEY(set)) ?? 'null') as Progress | null;
    const extra =
      v &&
      Array.isArray(v.extra) &&
      v.extra.every(
        (e) =>
          (PRACTICE_KINDS as readonly string[]).includes(e?.kind) &&
          Number.isInteger(e?.seed) &&
          e.seed >= 0 &&
          e.seed <= MAX_SEED,
      )
        ? v.extra.length
        : v?.extra === undefined
          ? 0
          : NaN;
    const all = n + extra;
    if (
      v &&
      Number.isInteger(v.index) &&
      v.index >= 0 &&
      v.index <= all &&
      Array.isArray(v.results) &&
      v.results.length === all &&
      Number.isFinite(v.startedAt)
    )
      return v;
  } catch {
    // (an entry that cannot be read starts the set again)
  }
  return { index: 0, results: Array.from({ length: n }, () => null), startedAt: Date.now() };
}

/** The summary a student can copy: the set, the score, the time, what was hinted or shown. */
export function practiceSummary(
  set: PracticeSet,
  exercises: readonly Exercise[],
  p: Progress,
  now = Date.now(),
): string {
  const done = p.results.filter((r): r is Result => r !== null);
  const right = done.filter((r) => r.correct && !r.revealed).length;
  const minutes = Math.max(0, Math.round((now - p.startedAt) / 60000));
  const lines = exercises.map((e, i) => {
    const r = p.results[i];
    const what = !r
      ? 'not done'
      : r.revealed
        ? 'shown'
        : r.correct
          ? `right${r.tries > 1 ? ` after ${r.tries} tries` : ''}`
          : 'not right';
    return `${i + 1}. ${e.kind} (vertex ${e.vertex}): ${what}${r?.hints ? `, ${r.hints} hint${r.hints > 1 ? 's' : ''}` : ''}`;
  });
  return [
    `Practice ${encodePractice(set)} (level ${set.level}): ${right} of ${exercises.length} right, in ${minutes} min.`,
    ...lines,
  ].join('\n');
}

/** This browser's localStorage, or null where it is refused (a sandboxed frame, privacy settings). */
export function safeStorage(): Storage | null {
  try {
    return window.localStorage;
  } catch {
    return null;
  }
}

/** Keep `p` for `set`; a full or refused storage keeps nothing, and the set goes on. */
export function saveProgress(storage: Storage | null, set: PracticeSet, p: Progress): void {
  try {
    storage?.setItem(KEY(set), JSON.stringify(p));
  } catch {
    // (a full or refused storage: the set goes on, unkept)
  }
}
