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

/** How long (ms) one task of deferred runs may go on before it leaves the rest to the next task. */
export const SLICE_MS = 4;
const queue: (() => void)[] = [];
let scheduled = false;
let afterRuns = (): void => {};
/**
 * Run the queued runs in order, then `afterRuns`, in the task after the
 * current one; when they take longer than SLICE_MS, the rest (or afterRuns)
 * goes on in the next task. (A million-triangle draw keeps the machine's
 * cores busy, and what would be one long task stalls the page.)
 */
function runQueued(): void {
  const start = performance.now();
  lastRun = start;
  while (queue.length > 0) {
    const run = queue.shift()!;
    try {
      run();
    } catch (e) {
      queueMicrotask(() => {
        throw e; // reported as before, and the runs after it still run
      });
    }
    if (performance.now() - start > SLICE_MS) {
      setTimeout(runQueued, 0);
      return;
    }
  }
  scheduled = false;
  afterRuns();
}
/** Queue a run for the task after the current one (see runQueued), or after the views' frame when one is due. */
export function inNextTask(run: () => void): void {
  queue.push(run);
  if (scheduled) return;
  scheduled = true;
  const wait = inGesture() ? lastRun + GESTURE_PANEL_MS - performance.now() : 0;
  const go = () => afterDueFrame(() => setTimeout(runQueued, 0));
  if (wait > 0) {
    const timer = setTimeout(() => ((held = null), go()), wait);
    held = { timer, go };
  } else go();
}
/** The runs held back by a gesture, until GESTURE_PANEL_MS has passed or the gesture ends. */
let held: { timer: ReturnType<typeof setTimeout>; go: () => void } | null = null;

/**
 * While a gesture goes on (a drag's or a slider's steps, previews in the
 * store), the panels follow at most every GESTURE_PANEL_MS: every frame
 * draws the views, and the page's text is laid out and painted four times a
 * second, not sixty (measured: at ten times a second a slider drag drew half
 * the frames). The gesture's end (commit) brings them up to date at once.
 */
export const GESTURE_PANEL_MS = 250;
let lastStep = -Infinity;
let lastRun = -Infinity;
const inGesture = () => performance.now() - lastStep < 2 * GESTURE_PANEL_MS;
/** The store previewed a step of a gesture. */
export function gestureStep(): void {
  lastStep = performance.now();
}
/** The gesture ended (committed or cancelled): the panels follow at once (a key's step on a slider ends at once too). */
export function gestureEnded(): void {
  lastStep = -Infinity;
  if (!held) return;
  clearTimeout(held.timer);
  const go = held.go;
  held = null;
  go();
}

/**
 * The picture first. While the views have a frame due (`frameIsDue`, set by
 * the visualizer), the panels' runs wait until it is drawn (`frameDrawn`),
 * so that an edit's pixels are not queued behind its text; at most
 * FRAME_WAIT_MS, for a frame the browser never draws (a hidden page).
 */
const FRAME_WAIT_MS = 100;
let frameIsDue = (): boolean => false;
let waitingForFrame: (() => void)[] = [];
function afterDueFrame(fn: () => void): void {
  if (!frameIsDue()) return fn();
  let done = false;
  const go = () => {
    if (done) return;
    done = true;
    fn();
  };
  waitingForFrame.push(go);
  setTimeout(go, FRAME_WAIT_MS);
}
/** The visualizer says whether a frame is due. */
export function viewsFrameDue(due: () => boolean): void {
  frameIsDue = due;
}
/** The visualizer has drawn its frame: what waited for it goes on. */
export function frameDrawn(): void {
  const w = waitingForFrame;
  waitingForFrame = [];
  w.forEach((go) => go());
}

/**
 * A heavy scene (a large model, set by the visualizer): its draw keeps the
 * machine busy, so a gesture's steps and the draw go to tasks after the
 * frame's (latestInTask, requestRender). A light scene does them at once.
 */
let heavy = false;
export function setHeavyScene(isHeavy: boolean): void {
  heavy = isHeavy;
}
export const isHeavyScene = (): boolean => heavy;

/**
 * What to do when the deferred runs are done. The page lays itself out there
 * (main.ts), so that the panels' changes are laid out in their own task and
 * not in the next frame's, which then holds only the frame's work.
 */
export function afterDeferredRuns(fn: () => void): void {
  afterRuns = fn;
}

/** A panel's effect: deferred to the task after the frame's. */
export const panelEffect = (fn: () => void): (() => void) => deferredEffect(fn, inNextTask);

/**
 * A gesture's steps (a slider's input, a handle's pointermove) arrive in the
 * frame's task, once per frame. In a heavy scene `latestInTask(fn)` runs fn
 * in a task of its own right after, once, with the latest arguments, so the
 * frame's task holds only the event and the page's paint; in a light one it
 * runs fn at once, so that the frame about to be drawn shows the step.
 * `flush()` runs a step still waiting at once: call it before the gesture
 * ends (commit, release), so the end sees the last step.
 */
export function latestInTask<A extends unknown[]>(fn: (...args: A) => void): { (...args: A): void; flush(): void } {
  let args: A | null = null;
  const flush = () => {
    const a = args;
    args = null;
    if (a) fn(...a);
  };
  const step = (...a: A) => {
    if (!heavy) {
      args = null;
      return fn(...a);
    }
    if (args === null) setTimeout(flush, 0);
    args = a;
  };
  return Object.assign(step, { flush });
}
