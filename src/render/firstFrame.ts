/**
 * After the views' first frame (the performance mark 'first-frame' that
 * visualizer.ts sets), or after `latestMs` at most (the views may never
 * draw: no WebGL, a hidden frame), in a task of its own. What the first
 * frame does not need — the teaching panels, the model's gizmo — waits for
 * it, so that it does not delay the picture.
 */
export function afterFirstFrame(latestMs = 1000): { ready: Promise<void>; now(): void } {
  let now = (): void => {};
  const ready = new Promise<void>((resolve) => {
    const drawn = () => performance.getEntriesByName('first-frame').length > 0;
    const go = () => {
      marks.disconnect();
      clearTimeout(timer);
      setTimeout(resolve, 0);
    };
    const marks = new PerformanceObserver(() => drawn() && go());
    marks.observe({ type: 'mark' });
    const timer = setTimeout(go, latestMs);
    if (drawn()) go();
    now = go;
  });
  return { ready, now };
}

/**
 * A chunk the first frame does not need, loaded once right after it:
 * `const loaded = afterFirstFrameLoad(() => import('./x'))`, then `loaded()`
 * wherever it is wanted (the same promise each time).
 */
export function afterFirstFrameLoad<T>(load: () => Promise<T>): () => Promise<T> {
  let loading: Promise<T> | null = null;
  return () => (loading ??= afterFirstFrame().ready.then(load));
}
