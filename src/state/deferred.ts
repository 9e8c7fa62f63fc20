/**
 * Effects that run later. A slider sends an input event per frame; the
 * frame's task should hold only what the frame needs (the store, the views,
 * the draw), so the teaching panels update in a task of their own right
 * after it, and many changes before a run cost one run.
 */
import { effect, signal } from '@preact/signals-core';

/**
 * Like `effect(fn)`, but when a signal that fn read changes, fn runs again
 * from `schedule`, once, with the values as they are then. (While a run is
 * scheduled the effect listens only for its own run: whatever changes
 * meanwhile, the run reads it.)
 */
export function deferredEffect(fn: () => void, schedule: (run: () => void) => void): () => void {
  const runs = signal(0);
  let ran = -1;
  return effect(() => {
    const due = runs.value;
    if (due !== ran) {
      ran = due;
      fn();
    } else schedule(() => runs.value++);
  });
}

let queue: (() => void)[] = [];
let afterRuns = (): void => {};
/** One task after the current one runs every run queued, in order, then `afterRuns`. */
export function inNextTask(run: () => void): void {
  if (queue.push(run) > 1) return;
  setTimeout(() => {
    const due = queue;
    queue = [];
    for (const r of due) r();
    afterRuns();
  }, 0);
}

/**
 * What to do at the end of each task of deferred runs. The page lays itself
 * out there (main.ts), so that the panels' changes are laid out in their own
 * task and not in the next frame's, which then holds only the frame's work.
 */
export function afterDeferredRuns(fn: () => void): void {
  afterRuns = fn;
}

/** A panel's effect: deferred to the task after the frame's. */
export const panelEffect = (fn: () => void): (() => void) => deferredEffect(fn, inNextTask);
