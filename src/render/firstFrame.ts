/** What waits for the first frame (afterFirstFrame's), told by markFirstFrame. */
const waiting = new Set<() => void>();

/** The views' first frame is drawn (visualizer.ts, right after its draw calls): its performance mark 'first-frame', and what waits for it is told. */
export function markFirstFrame(): void {
  performance.mark('first-frame');
  for (const go of [...waiting]) go();
}

/**
 * After the views' first frame (markFirstFrame), or after `latestMs` at most
 * (the views may never draw: no WebGL, a hidden frame). What the first frame
 * does not need — the teaching panels, the model's gizmo — waits for it, so
 * that it does not delay the picture. It is told within the frame's task,
 * right after the draw calls: what waits asks for its chunks then, and they
 * come while the browser paints the frame (their code runs once they have
 * come, in tasks after it). Told in the task after the frame's, or by a
 * PerformanceObserver of the mark, the requests went out some 60 ms later,
 * and the panels came about 50 ms later (docs/performance.md).
 */
export function afterFirstFrame(latestMs = 1000): { ready: Promise<void>; now(): void } {
  let now = (): void => {};
  const ready = new Promise<void>((resolve) => {
    const go = () => {
      waiting.delete(go);
      clearTimeout(timer);
      resolve();
    };
    const timer = setTimeout(go, latestMs);
    if (performance.getEntriesByName('first-frame').length > 0) go();
    else waiting.add(go);
    now = go;
  });
  return { ready, now };
}

/**
 * What the views use once the first frame is drawn: three.js's orbit controls and TransformControls (the gizmo), the
 * handles, picking, the picture taker, the image's demonstrations.
 */
export interface ViewsAfterFirstFrame {
  OrbitControls: typeof import('three/addons/controls/OrbitControls.js').OrbitControls;
  TransformControls: typeof import('three/addons/controls/TransformControls.js').TransformControls;
  viewHandles: typeof import('./handles/viewHandles');
  picking: typeof import('./views/picking');
  pictureTaker: typeof import('./snapshot');
  ImageDemos: typeof import('./imageDemos').ImageDemos;
}

let provide: (m: ViewsAfterFirstFrame) => void = () => {};
const viewsModules = new Promise<ViewsAfterFirstFrame>((resolve) => (provide = resolve));

/**
 * What the views use after the first frame, once it has come: main.ts loads
 * it, with the panels, in one chunk (src/afterFirstFrame.ts), and gives it
 * here (`provideViewsAfterFirstFrame`).
 */
export const viewsAfterFirstFrame = (): Promise<ViewsAfterFirstFrame> => viewsModules;

/** Give the views what they use after the first frame (main.ts, once its chunk has come). */
export const provideViewsAfterFirstFrame = (m: ViewsAfterFirstFrame): void => provide(m);
