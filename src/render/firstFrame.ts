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
