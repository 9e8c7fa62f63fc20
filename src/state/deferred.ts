/**
 * Effects that run later. A slider sends an input event per frame; the
 * views draw in the animation frame that follows, and the teaching panels
 * in sight update in that same frame right after the draw, so that an edit
 * makes one compositor frame, not two; many changes before a run cost one
 * run. The panels out of sight update in tasks right after that frame, so
 * that what the edit shows reaches the screen without waiting for them.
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

/**
 * How long (ms) the deferred runs may go on in one frame before they leave
 * the rest to the next: after an edit a frame holds the views' draw and then
 * the panels' runs (about 10–20 ms in all for the default scene); during a
 * gesture, where every frame draws, and in a heavy scene (isHeavyScene),
 * whose draw keeps the machine's cores busy, they go in slices of 4 ms, so
 * that no frame becomes a long task (measured: 51–62 ms in a drag with 24).
 */
export const SLICE_MS = 4;
export const LIGHT_SLICE_MS = 24;
const always = () => true;
/** A queued run, and whether its card is in sight then. */
interface Queued {
  run: () => void;
  inSight: () => boolean;
}
const queue: Queued[] = [];
let scheduled = false;
/** The runs of cards out of sight, for the tasks after the frame. */
const unseen: Queued[] = [];
let unseenScheduled = false;
const sliceMs = () => (heavy || inGesture() ? SLICE_MS : LIGHT_SLICE_MS);
/** Run one, reporting what it throws as before; the runs after it still run. */
function runOne(q: Queued): void {
  try {
    q.run();
  } catch (e) {
    queueMicrotask(() => {
      throw e;
    });
  }
}
/**
 * Run the queued runs of cards in sight in order; when they take longer than
 * the slice, the rest goes on in the next frame. Those of cards out of sight
 * go to the tasks after the frame (runUnseen).
 */
function runQueued(): void {
  const start = performance.now();
  lastRun = start;
  const slice = sliceMs();
  while (queue.length > 0) {
    const q = queue.shift()!;
    if (!q.inSight()) {
      unseen.push(q);
      continue;
    }
    runOne(q);
    if (performance.now() - start > slice) {
      inFrame(runQueued);
      scheduleUnseen();
      return;
    }
  }
  scheduled = false;
  scheduleUnseen();
}
function scheduleUnseen(): void {
  if (unseen.length === 0 || unseenScheduled) return;
  unseenScheduled = true;
  setTimeout(runUnseen, 0);
}
/** The runs of cards out of sight, in tasks after the frame, a slice each. */
function runUnseen(): void {
  unseenScheduled = false;
  const start = performance.now();
  const slice = sliceMs();
  while (unseen.length > 0) {
    runOne(unseen.shift()!);
    if (performance.now() - start > slice) break;
  }
  scheduleUnseen();
}
/**
 * Queue a run for the next animation frame, after the views' draw when one
 * is due (see inFrame), or for a task after it when `inSight` then says its
 * card is out of sight; during a gesture at most every GESTURE_PANEL_MS.
 */
export function inNextFrame(run: () => void, inSight: () => boolean = always): void {
  queue.push({ run, inSight });
  if (scheduled) return;
  scheduled = true;
  const wait = inGesture() ? lastRun + GESTURE_PANEL_MS - performance.now() : 0;
  const go = () => inFrame(runQueued);
  if (wait > 0) {
    const timer = setTimeout(() => {
      held = null;
      return go();
    }, wait);
    held = { timer, go };
  } else go();
}
/**
 * Run fn in a task of its own right after the frame the views draw next (or
 * the next animation frame): work that is not drawn and costs milliseconds,
 * such as a history entry (`pushState`, 5–20 ms), stays out of the frame.
 */
export function afterFrame(fn: () => void): void {
  inFrame(() => setTimeout(fn, 0));
}
/**
 * Run fn when the page is next idle (requestIdleCallback), or after
 * `timeoutMs` at the latest; where there is no requestIdleCallback (Safari),
 * after `fallbackMs`. For work that nothing on screen waits for.
 */
export function whenIdle(fn: () => void, timeoutMs: number, fallbackMs = 0): void {
  if (typeof requestIdleCallback === 'function') requestIdleCallback(() => fn(), { timeout: timeoutMs });
  else setTimeout(fn, fallbackMs);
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
 * The picture first, and one compositor frame per edit. While the views have
 * a frame due (`frameIsDue`, set by the visualizer), fn runs in that frame
 * right after the draw (`frameDrawn`); otherwise in the next animation frame.
 * At most FRAME_WAIT_MS later in any case, for a frame the browser never
 * draws (a hidden page).
 */
const FRAME_WAIT_MS = 100;
let frameIsDue = (): boolean => false;
let waitingForFrame: (() => void)[] = [];
function inFrame(fn: () => void): void {
  let done = false;
  const go = () => {
    if (done) return;
    done = true;
    fn();
  };
  if (frameIsDue()) waitingForFrame.push(go);
  // A views' frame asked for later in this task (the store tells the views after some panels) is drawn in the same
  // animation frame, but after this callback: the run waits for its draw then too. Run first, the panels' writes made
  // the views' first read of their rectangles lay the page out inside the edit's time to its pixels (6 ms at 1280 × 720).
  else requestAnimationFrame(() => (frameIsDue() ? waitingForFrame.push(go) : go()));
  setTimeout(go, FRAME_WAIT_MS);
}
/** The visualizer says whether a frame is due. */
export function viewsFrameDue(due: () => boolean): void {
  frameIsDue = due;
}
/** The visualizer is drawing its frame: what waited for it runs when the frame's callback returns (a microtask: after the draw). */
export function frameDrawn(): void {
  const w = waitingForFrame;
  waitingForFrame = [];
  w.forEach((go) => {
    queueMicrotask(go);
  });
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

/** Whether the card being built is in sight (buildWithSight); outside any card, always. */
let cardInSight: () => boolean = always;

/**
 * Build a card whose panel effects ask `inSight` (the UI's watch of the
 * viewport) at each run: while it is out of sight, they run in tasks after
 * the views' frame instead of in it.
 */
export function buildWithSight<T>(inSight: () => boolean, build: () => T): T {
  const outer = cardInSight;
  cardInSight = inSight;
  try {
    return build();
  } finally {
    cardInSight = outer;
  }
}

/** A panel's effect: deferred to the next frame, after the views' draw in it (or after that frame, out of sight). */
export function panelEffect(fn: () => void): () => void {
  const inSight = cardInSight;
  return deferredEffect(fn, (run) => inNextFrame(run, inSight));
}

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
