import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { signal } from '@preact/signals-core';
import {
  afterFrame,
  buildWithSight,
  frameDrawn,
  gestureEnded,
  gestureStep,
  GESTURE_PANEL_MS,
  inNextFrame,
  latestInTask,
  panelEffect,
  setHeavyScene,
  SLICE_MS,
  LIGHT_SLICE_MS,
  viewsFrameDue,
} from '../../src/state/deferred';

// A clock the runs move on by hand: each run says how long it took.
let now = 0;
/** An animation frame comes every 16 ms (node has none: one that the fake timers move on). */
const FRAME = 16;
beforeEach(() => {
  vi.stubGlobal('requestAnimationFrame', (f: FrameRequestCallback) => setTimeout(() => f(now), FRAME));
  vi.useFakeTimers();
  now = 0;
  vi.spyOn(performance, 'now').mockImplementation(() => now);
});
afterEach(() => {
  setHeavyScene(false);
  viewsFrameDue(() => false);
  gestureEnded();
  vi.restoreAllMocks();
  vi.useRealTimers();
  vi.unstubAllGlobals();
});

describe('latestInTask: a gesture step per task, with its latest arguments', () => {
  it('in a light scene runs each step at once, so the frame about to be drawn shows it', () => {
    const seen: number[] = [];
    const step = latestInTask((v: number) => seen.push(v));
    step(1);
    step(2);
    expect(seen).toEqual([1, 2]);
    expect(vi.getTimerCount()).toBe(0);
  });

  it('in a heavy scene runs once in the next task, with the last arguments of this one', () => {
    setHeavyScene(true);
    const seen: number[] = [];
    const step = latestInTask((v: number) => seen.push(v));
    step(1);
    step(2);
    step(3);
    expect(seen).toEqual([]); // not in the event's task
    vi.advanceTimersToNextTimer();
    expect(seen).toEqual([3]);
    step(4);
    vi.runAllTimers();
    expect(seen).toEqual([3, 4]);
  });

  it('flush runs a waiting step at once (before a commit), and the task then has nothing left', () => {
    setHeavyScene(true);
    const seen: number[] = [];
    const step = latestInTask((v: number) => seen.push(v));
    step(7);
    step.flush();
    expect(seen).toEqual([7]);
    vi.runAllTimers();
    expect(seen).toEqual([7]);
    step.flush(); // nothing waiting: nothing runs
    expect(seen).toEqual([7]);
  });
});

describe('inNextFrame: the panels’ runs, in the next animation frame, in slices', () => {
  it('runs every queued run in order in the next animation frame, not before', () => {
    const seen: string[] = [];
    inNextFrame(() => seen.push('a'));
    inNextFrame(() => seen.push('b'));
    expect(seen).toEqual([]);
    vi.advanceTimersByTime(FRAME - 1);
    expect(seen).toEqual([]);
    vi.advanceTimersByTime(1);
    expect(seen).toEqual(['a', 'b']);
  });

  it('in a light scene leaves the rest to the next frame when the runs go over LIGHT_SLICE_MS', () => {
    const seen: string[] = [];
    const slow = (name: string) => () => {
      seen.push(name);
      now += LIGHT_SLICE_MS / 2 + 0.5; // two of these go over the budget
    };
    inNextFrame(slow('a'));
    inNextFrame(slow('b'));
    inNextFrame(slow('c'));
    vi.advanceTimersByTime(FRAME);
    expect(seen).toEqual(['a', 'b']); // b ended the slice over the budget
    vi.advanceTimersByTime(FRAME);
    expect(seen).toEqual(['a', 'b', 'c']);
  });

  it('in a heavy scene the slices are SLICE_MS', () => {
    setHeavyScene(true);
    const seen: string[] = [];
    const slow = (name: string) => () => {
      seen.push(name);
      now += SLICE_MS / 2 + 0.5;
    };
    inNextFrame(slow('a'));
    inNextFrame(slow('b'));
    inNextFrame(slow('c'));
    vi.advanceTimersByTime(FRAME);
    expect(seen).toEqual(['a', 'b']);
    vi.advanceTimersByTime(FRAME);
    expect(seen).toEqual(['a', 'b', 'c']);
  });

  it('a run that throws is reported and the runs after it still run', () => {
    const seen: string[] = [];
    const errors: unknown[] = [];
    const spy = vi.spyOn(globalThis, 'queueMicrotask').mockImplementation((fn) => {
      try {
        fn();
      } catch (e) {
        errors.push(e);
      }
    });
    inNextFrame(() => {
      throw new Error('broken panel');
    });
    inNextFrame(() => seen.push('after'));
    vi.runAllTimers();
    expect(seen).toEqual(['after']);
    expect(String(errors[0])).toContain('broken panel');
    spy.mockRestore();
    // and the queue still works afterwards
    inNextFrame(() => seen.push('next'));
    vi.runAllTimers();
    expect(seen).toEqual(['after', 'next']);
  });

  it('a panel effect runs at once, then once per task however many changes came', () => {
    const s = signal(0);
    const seen: number[] = [];
    panelEffect(() => seen.push(s.value));
    expect(seen).toEqual([0]);
    s.value = 1;
    s.value = 2;
    expect(seen).toEqual([0]);
    vi.runAllTimers();
    expect(seen).toEqual([0, 2]);
  });
});

describe('the picture first: the panels run in the views’ frame after its draw, and follow a gesture four times a second', () => {
  it('while a frame is due, the runs wait for it and run when its callback has drawn (one compositor frame)', async () => {
    let due = true;
    viewsFrameDue(() => due);
    const seen: string[] = [];
    inNextFrame(() => seen.push('panel'));
    vi.advanceTimersByTime(50);
    expect(seen).toEqual([]);
    due = false;
    frameDrawn();
    seen.push('draw'); // the rest of the frame's callback
    await Promise.resolve();
    expect(seen).toEqual(['draw', 'panel']);
    vi.runAllTimers(); // and not again
    expect(seen).toEqual(['draw', 'panel']);
  });

  it('a run queued before the views ask for their frame, in the same task, waits for that frame’s draw too', async () => {
    // (The store tells some panels before the views: their run's animation frame callback then comes first.)
    let due = false;
    viewsFrameDue(() => due);
    const seen: string[] = [];
    inNextFrame(() => seen.push('panel'));
    due = true; // the views asked for their frame
    vi.advanceTimersByTime(FRAME); // the animation frame: the panels' callback, before the views'
    expect(seen).toEqual([]);
    due = false;
    frameDrawn();
    seen.push('draw');
    await Promise.resolve();
    expect(seen).toEqual(['draw', 'panel']);
    vi.runAllTimers();
    expect(seen).toEqual(['draw', 'panel']);
  });

  it('a frame that never comes (a hidden page) holds them 100 ms at most', () => {
    viewsFrameDue(() => true);
    const seen: string[] = [];
    inNextFrame(() => seen.push('panel'));
    vi.advanceTimersByTime(99);
    expect(seen).toEqual([]);
    vi.advanceTimersByTime(2);
    expect(seen).toEqual(['panel']);
  });

  it('during a gesture a run waits until GESTURE_PANEL_MS after the last; after it ends, at once', () => {
    const seen: number[] = [];
    inNextFrame(() => seen.push(now));
    vi.runAllTimers();
    expect(seen).toEqual([0]);
    now = 10;
    gestureStep();
    inNextFrame(() => seen.push(now));
    vi.advanceTimersByTime(GESTURE_PANEL_MS - 11);
    expect(seen).toEqual([0]);
    now = GESTURE_PANEL_MS;
    vi.advanceTimersByTime(2);
    expect(seen).toEqual([0]); // then in the next frame
    vi.advanceTimersByTime(FRAME);
    expect(seen).toEqual([0, GESTURE_PANEL_MS]);
    gestureEnded();
    now += 5;
    inNextFrame(() => seen.push(now));
    vi.advanceTimersToNextTimer();
    expect(seen).toEqual([0, GESTURE_PANEL_MS, GESTURE_PANEL_MS + 5]);
  });

  it('a run held back by a gesture goes on at once when the gesture ends (a key on a slider: one step)', () => {
    const seen: string[] = [];
    inNextFrame(() => seen.push('first'));
    vi.runAllTimers();
    gestureStep();
    inNextFrame(() => seen.push('held'));
    vi.advanceTimersByTime(1);
    expect(seen).toEqual(['first']);
    gestureEnded();
    vi.advanceTimersByTime(FRAME);
    expect(seen).toEqual(['first', 'held']);
  });
});

describe('afterFrame: work that is not drawn (a history entry) goes in a task right after the frame', () => {
  it('runs after the views’ frame, in a task of its own, not in the frame', async () => {
    viewsFrameDue(() => true);
    const seen: string[] = [];
    afterFrame(() => seen.push('push'));
    inNextFrame(() => seen.push('panel'));
    frameDrawn();
    await Promise.resolve();
    expect(seen).toEqual(['panel']); // the panels in the frame; the push not yet
    vi.advanceTimersToNextTimer();
    expect(seen).toEqual(['panel', 'push']);
  });
});

describe('cards out of sight: their runs go in tasks after the views’ frame, not in it', () => {
  it('a run whose card is out of sight waits for a task after the frame; one in sight runs in it', async () => {
    viewsFrameDue(() => true);
    let away = false;
    const seen: string[] = [];
    inNextFrame(
      () => seen.push('away'),
      () => !away,
    );
    inNextFrame(() => seen.push('here'));
    away = true; // asked when the run is due, not when it was queued
    frameDrawn();
    await Promise.resolve();
    expect(seen).toEqual(['here']);
    vi.advanceTimersToNextTimer();
    expect(seen).toEqual(['here', 'away']);
  });

  it('out of sight, the runs go in slices, a task each', () => {
    const seen: string[] = [];
    const slow = (name: string) => () => {
      seen.push(name);
      now += LIGHT_SLICE_MS / 2 + 0.5;
    };
    for (const n of ['a', 'b', 'c']) inNextFrame(slow(n), () => false);
    vi.advanceTimersByTime(FRAME); // the frame: none of them
    expect(seen).toEqual([]);
    vi.advanceTimersToNextTimer();
    expect(seen).toEqual(['a', 'b']);
    vi.advanceTimersToNextTimer();
    expect(seen).toEqual(['a', 'b', 'c']);
  });

  it('a panel effect made in buildWithSight asks its card; one made outside any card counts as in sight', async () => {
    viewsFrameDue(() => true);
    const s = signal(0);
    const seen: string[] = [];
    buildWithSight(
      () => false,
      () => panelEffect(() => seen.push(`away ${s.value}`)),
    );
    panelEffect(() => seen.push(`here ${s.value}`));
    expect(seen).toEqual(['away 0', 'here 0']); // the first run is at once, as for any effect
    s.value = 1;
    frameDrawn();
    await Promise.resolve();
    expect(seen).toEqual(['away 0', 'here 0', 'here 1']);
    vi.runAllTimers();
    expect(seen).toEqual(['away 0', 'here 0', 'here 1', 'away 1']);
  });
});
