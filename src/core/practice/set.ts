/**
 * A practice set, as a link gives it (`#practice=`, docs/url.md): the kinds
 * mixed, how many, the level, the seed, the model; read from its value and
 * written back, and its exercises made in order.
 */
import { type Exercise, makeExercise, PRACTICE_KINDS, type PracticeKind } from './exercise';
import { type Level, LEVELS, PRACTICE_MODELS, type PracticeModel, random } from './scene';

/** A set of exercises, as a link gives it: the kinds mixed, how many, the level, the seed. */
export interface PracticeSet {
  kinds: PracticeKind[];
  count: number;
  level: Level;
  seed: number;
  /**
   * The model every exercise is on (a built-in one, or `file`: the student's own); without it, each scene's seed
   * picks the letter F or the cube.
   */
  model?: PracticeModel;
}

/** Seeds are 32-bit (random() mixes 32 bits). */
export const MAX_SEED = 4294967295;
/** The most exercises a set may have. */
export const MAX_SET = 30;

/**
 * `#practice=` values: `<kind>:<seed>` (one exercise, level 2) or
 * `<kind>:<seed>:<level>`, and `set:<kind,kind,…>:<count>:<level>:<seed>`;
 * each may end with `:<model>`, the model every exercise is on.
 * Returns a set (one exercise is a set of one) or a message saying what is wrong.
 */
export function parsePractice(value: string): { set: PracticeSet } | { problem: string } {
  const parts = value.split(':');
  const isKind = (k: string): k is PracticeKind => (PRACTICE_KINDS as readonly string[]).includes(k);
  const int = (s: string | undefined) =>
    s !== undefined && /^\d{1,10}$/.test(s) && Number(s) <= MAX_SEED ? Number(s) : NaN;
  const level = (s: string | undefined, dflt: Level): Level | null =>
    s === undefined ? dflt : (LEVELS as readonly number[]).includes(int(s)) ? (int(s) as Level) : null;
  const modelOf = (m: string | undefined): { model?: PracticeModel } | { problem: string } =>
    m === undefined
      ? {}
      : (PRACTICE_MODELS as readonly string[]).includes(m)
        ? { model: m as PracticeModel }
        : { problem: `practice: “${m}” is not a model to practise on (${PRACTICE_MODELS.join(', ')})` };
  if (parts[0] === 'set') {
    const kinds = (parts[1] ?? '').split(',').filter(Boolean);
    const bad = kinds.filter((k) => !isKind(k));
    if (kinds.length === 0 || bad.length > 0)
      return {
        problem: `practice set: the kinds must be some of ${PRACTICE_KINDS.join(', ')}${bad.length ? ` (not ${bad.join(', ')})` : ''}`,
      };
    const count = int(parts[2]);
    if (!(count >= 1 && count <= MAX_SET))
      return { problem: `practice set: the count must be a whole number from 1 to ${MAX_SET}` };
    const lv = level(parts[3], 2);
    if (lv === null) return { problem: 'practice set: the level must be 1, 2, 3 or 4' };
    const seed = int(parts[4]);
    if (!Number.isFinite(seed))
      return { problem: `practice set: the seed must be a whole number from 0 to ${MAX_SEED}` };
    const m = modelOf(parts[5]);
    if ('problem' in m || parts.length > 6)
      return {
        problem:
          'problem' in m ? m.problem : 'practice set: too many parts (set:<kinds>:<count>:<level>:<seed>:<model>)',
      };
    return { set: { kinds: kinds as PracticeKind[], count, level: lv, seed, ...m } };
  }
  const kind = parts[0] ?? '';
  if (!isKind(kind)) return { problem: `practice: “${kind}” is not a kind of exercise (${PRACTICE_KINDS.join(', ')})` };
  const seed = int(parts[1]);
  if (!Number.isFinite(seed)) return { problem: `practice: the seed must be a whole number from 0 to ${MAX_SEED}` };
  const lv = level(parts[2], 2);
  if (lv === null) return { problem: 'practice: the level must be 1, 2, 3 or 4' };
  const m = modelOf(parts[3]);
  if ('problem' in m || parts.length > 4)
    return { problem: 'problem' in m ? m.problem : 'practice: too many parts (<kind>:<seed>:<level>:<model>)' };
  return { set: { kinds: [kind], count: 1, level: lv, seed, ...m } };
}

/** The `#practice=` value of a set (the inverse of parsePractice). */
export function encodePractice(s: PracticeSet): string {
  const on = s.model ? `:${s.model}` : '';
  return s.count === 1 && s.kinds.length === 1
    ? `${s.kinds[0]}:${s.seed}:${s.level}${on}`
    : `set:${s.kinds.join(',')}:${s.count}:${s.level}:${s.seed}${on}`;
}

/** The exercises of a set, in order: the kinds in turn, each with its own seed drawn from the set's. */
export function exercisesOf(s: PracticeSet): Exercise[] {
  if (s.count === 1 && s.kinds.length === 1) return [makeExercise(s.kinds[0]!, s.seed, s.level, s.model)];
  const r = random(s.seed);
  return Array.from({ length: s.count }, (_, i) =>
    makeExercise(s.kinds[i % s.kinds.length]!, Math.floor(r() * 1e9), s.level, s.model),
  );
}
