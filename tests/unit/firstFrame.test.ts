import { afterEach, describe, expect, it, vi } from 'vitest';
import { afterFirstFrame, markFirstFrame } from '../../src/render/firstFrame';

/** Whether `p` has settled, after the microtasks queued so far have run (no timer runs meanwhile). */
async function settled(p: Promise<unknown>): Promise<boolean> {
  let done = false;
  void p.then(() => (done = true));
  for (let k = 0; k < 5; k++) await Promise.resolve();
  return done;
}

describe('afterFirstFrame: what waits for the views’ first frame is told right after its draw calls', () => {
  afterEach(() => {
    performance.clearMarks('first-frame');
    vi.useRealTimers();
  });

  it('is told by the mark itself, within the frame’s task (no timer, no observer’s task in between)', async () => {
    vi.useFakeTimers({ toFake: ['setTimeout', 'clearTimeout'] });
    const { ready } = afterFirstFrame();
    expect(await settled(ready), 'before the first frame').toBe(false);
    markFirstFrame();
    expect(performance.getEntriesByName('first-frame')).toHaveLength(1);
    expect(await settled(ready), 'right after the mark').toBe(true);
  });

  it('after a first frame already drawn, at once', async () => {
    markFirstFrame();
    expect(await settled(afterFirstFrame().ready)).toBe(true);
  });

  it('without a first frame (no WebGL, a hidden frame), after latestMs, or at once when told', async () => {
    vi.useFakeTimers({ toFake: ['setTimeout', 'clearTimeout'] });
    const late = afterFirstFrame(1000);
    vi.advanceTimersByTime(999);
    expect(await settled(late.ready)).toBe(false);
    vi.advanceTimersByTime(1);
    expect(await settled(late.ready)).toBe(true);
    const told = afterFirstFrame(1000);
    told.now();
    expect(await settled(told.ready)).toBe(true);
  });
});
