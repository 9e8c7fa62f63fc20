/**
 * Session state: what a lesson shows for a moment (the division morph, the
 * wrong clipping order, the checkerboard floor, the z-fighting demo, how the
 * world view shows the modeling steps). Never in a link, never undone; a
 * slide deck sets it through `setSession`.
 */
import * as v from 'valibot';
import type { Problem } from '../core/pipeline/validate';
import type { Store, StepsView } from './store';
import { MAX_STEPS } from '../core/pipeline/modeling';

export interface Session {
  /** s ∈ [0, 1] of the clip view's morph: each point shown at xyz / (1 − s + s·w). */
  morph: number;
  /** Divide by w before clipping (the wrong order). */
  divideFirst: boolean;
  checker: 'off' | 'correct' | 'affine';
  zFight: boolean;
  /** The modeling steps in the world view (Store.steps): the step chosen, its ghosts shown, the reading, the time u. */
  steps: StepsView;
}

const bool = v.boolean('must be true or false');
export const SessionPatchSchema = v.strictObject(
  {
    morph: v.optional(
      v.pipe(
        v.number('must be a number'),
        v.finite('must be a finite number'),
        v.minValue(0, 'must be 0 or more'),
        v.maxValue(1, 'must be at most 1'),
      ),
    ),
    divideFirst: v.optional(bool),
    checker: v.optional(v.picklist(['off', 'correct', 'affine'], 'must be off, correct or affine')),
    zFight: v.optional(bool),
    steps: v.optional(
      v.strictObject(
        {
          selected: v.optional(
            v.nullable(v.pipe(v.number('must be a number'), v.integer('must be a whole number'), v.minValue(0))),
          ),
          shown: v.optional(bool),
          reading: v.optional(v.picklist(['world', 'object'], 'must be world or object')),
          at: v.optional(
            v.nullable(
              v.pipe(
                v.number('must be a number'),
                v.finite('must be a finite number'),
                v.minValue(0, 'must be 0 or more'),
                v.maxValue(MAX_STEPS, `must be at most ${MAX_STEPS}`),
              ),
            ),
          ),
          alone: v.optional(bool),
        },
        (i) =>
          i.expected === 'never'
            ? 'is not a setting of the steps (selected, shown, reading, at, alone)'
            : 'must be an object',
      ),
    ),
  },
  (i) =>
    i.expected === 'never'
      ? `is not a session setting (morph, divideFirst, checker, zFight, steps)`
      : 'must be an object',
);

export function getSession(store: Store): Session {
  return {
    morph: store.morph.value,
    divideFirst: store.divideFirst.value,
    checker: store.checker.value,
    zFight: store.zFight.value,
    steps: { ...store.steps.value },
  };
}

/** Apply a session patch as a whole, or nothing and the problems. */
export function setSession(store: Store, patch: unknown): { ok: true } | { ok: false; errors: Problem[] } {
  const r = v.safeParse(SessionPatchSchema, patch);
  if (!r.success)
    return {
      ok: false,
      errors: r.issues.map((i) => {
        const path = v.getDotPath(i) ?? '(session)';
        return { path, message: `${path} ${i.message}` };
      }),
    };
  const p = r.output;
  if (p.morph !== undefined) store.morph.value = p.morph;
  if (p.divideFirst !== undefined) store.divideFirst.value = p.divideFirst;
  if (p.checker !== undefined) store.checker.value = p.checker;
  if (p.zFight !== undefined) store.zFight.value = p.zFight;
  if (p.steps !== undefined) {
    const given = Object.fromEntries(Object.entries(p.steps).filter(([, x]) => x !== undefined));
    store.steps.value = { ...store.steps.value, ...given };
  }
  return { ok: true };
}
