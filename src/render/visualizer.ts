/**
 * The six views in one canvas: one WebGLRenderer, one scissor rectangle per
 * view element, rendered on demand — a frame is drawn only after something
 * changed (the pipeline, an observer camera, the layout), never in a loop,
 * and in it only the views whose picture changed (`drawSignature`): an edit
 * of the viewport draws the screen view alone, orbiting a view draws it alone.
 */
import { type BufferGeometry, WebGLRenderer } from 'three';
import { effect, signal, type ReadonlySignal } from '@preact/signals-core';
import { deferredEffect, frameDrawn, isHeavyScene, setHeavyScene, viewsFrameDue } from '../state/deferred';
import { sameSignature } from './signature';
import { vertexCount, vertexOf, type Model } from '../core/models/models';
import { traceWithClip } from '../core/pipeline/pipeline';
import type { Space } from '../core/pipeline/spaces';
import type { Store } from '../state/store';
import type { ViewContext } from './views/viewContext';
import { shaderEngine } from '../state/shaderEngine';
import { modelGeometry, setShaderClip, whenWideLinesLoad } from './primitives';
import { markFirstFrame, viewsAfterFirstFrame } from './firstFrame';
import { renderLabelLayers } from './labelLayer';
import type { Editor } from './handles/editor';
import { ClipView } from './views/clipView';
import { EyeView } from './views/eyeView';
import { NdcView } from './views/ndcView';
import { ObjectView } from './views/objectView';
import { ScreenView } from './views/screenView';
import { loadPartsDrawing, partsDrawing, pickingLoaded, type SpaceView } from './views/spaceView';
import { BACKGROUND, pixelRatio, usePalette } from './theme';
import type { Theme } from '../state/display';
import { WorldView } from './views/worldView';

export interface Visualizer {
  readonly views: readonly SpaceView[];
  requestRender(): void;
  /** Draw one whole frame now, every view, synchronously (for the benchmark). */
  frameNow(): void;
  /** A picture of the given views as shown (all shown views when empty), titles and labels included. */
  snapshot(spaces?: readonly Space[]): HTMLCanvasElement;
  /** The WebGL context (for the benchmark's GPU sync). */
  readonly gl: WebGLRenderingContext | WebGL2RenderingContext;
  dispose(): void;
}

export interface VisualizerOptions {
  canvas: HTMLCanvasElement;
  elements: Record<Space, HTMLElement>;
  store: Store;
  /** A vertex was clicked or tapped in a view: its part and its number. */
  onPick(hit: { part: number; vertex: number }): void;
  /** The theme: the views' colours and line widths follow it. */
  theme: ReadonlySignal<Theme>;
  /** The WebGL context was lost (true: nothing can be drawn until it is restored) or restored (false: drawn again). */
  onContext?(lost: boolean): void;
}

let pictures: typeof import('./snapshot') | null = null;
/** The picture taker (snapshot.ts), loaded right after the first frame, which does not need it. */
export const pictureTakerLoaded = () =>
  viewsAfterFirstFrame().then((m) => {
    pictures = m.pictureTaker;
  });

/** How far (CSS px) a pointer may move between down and up and still count as a click. */
const CLICK_SLOP = 5;
/**
 * Above this many triangles a scene is heavy (see isHeavyScene): its draw goes
 * to a task after the animation frame, so that the frame's task stays short.
 * Measured with npm run bench: the default scene draws in the frame itself.
 */
export const HEAVY_TRIANGLES = 200_000;

/**
 * Link the programs of the views' first frame before it, and take each
 * program's first use (three.js asks the GPU for the link's result and the
 * uniforms' places) for all of them at once. In the frame, each first use
 * waited for everything the GPU had queued: SwiftShader compiles a program
 * at its first draw, 25–80 ms each (docs/performance.md), so the frame waited
 * for one compile after another. Now it only queues its draws.
 */
function linkPrograms(renderer: WebGLRenderer, views: readonly SpaceView[]): void {
  for (const v of views)
    for (const { scene, target, camera } of v.drawsInto()) {
      renderer.setRenderTarget(target);
      renderer.compile(scene, camera);
    }
  renderer.setRenderTarget(null);
  for (const program of renderer.info.programs ?? []) program.getUniforms();
}

/**
 * The views' renderer. The context is asked for here, so that a browser
 * without WebGL 2 gets our message (main.ts) rather than three.js's console
 * error; the drawing buffer is kept between frames: a frame draws only the
 * views that changed. The canvas is given its size (CSS px × pixel ratio)
 * before the context, which makes the drawing buffer at that size: resized
 * in the first frame, it made that frame wait for the GPU
 * (docs/performance.md, "The cold start").
 */
function rendererOn(canvas: HTMLCanvasElement): WebGLRenderer {
  const ratio = pixelRatio();
  const box = canvas.getBoundingClientRect();
  const [width, height] = [Math.max(1, box.width), Math.max(1, box.height)];
  canvas.width = Math.floor(width * ratio);
  canvas.height = Math.floor(height * ratio);
  const gl = canvas.getContext('webgl2', {
    alpha: true,
    antialias: true,
    depth: true,
    stencil: false,
    premultipliedAlpha: true,
    preserveDrawingBuffer: true,
  });
  if (!gl) throw new Error('this browser or device offers no WebGL 2');
  const renderer = new WebGLRenderer({ canvas, context: gl, antialias: true, alpha: true });
  // (The size and the ratio together, so that the canvas keeps the buffer it has.)
  renderer.setDrawingBufferSize(width, height, ratio);
  renderer.autoClear = false;
  return renderer;
}

/** A click or tap (without dragging) probes the nearest vertex, or answers a practice question of a window pixel. */
function probeOnClick(views: readonly SpaceView[], store: Store, onPick: VisualizerOptions['onPick']): () => void {
  const offs: (() => void)[] = [];
  for (const view of views) {
    let down: { x: number; y: number; id: number } | null = null;
    const el = view.surface;
    const onDown = (e: PointerEvent) => {
      down = { x: e.clientX, y: e.clientY, id: e.pointerId };
    };
    const onUp = (e: PointerEvent) => {
      if (!down || down.id !== e.pointerId) return;
      const moved = Math.hypot(e.clientX - down.x, e.clientY - down.y);
      down = null;
      if (moved > CLICK_SLOP) return;
      const r = el.getBoundingClientRect();
      // A practice question about where a vertex lands: the click is the answer, a window pixel (src/ui/practice/practice.ts).
      if (view instanceof ScreenView && store.blind.peek()) {
        el.dispatchEvent(
          new CustomEvent('window-pixel', {
            detail: view.windowPixelAt(e.clientX - r.left, e.clientY - r.top),
            bubbles: true,
          }),
        );
        return;
      }
      const hit = view.pick(e.clientX - r.left, e.clientY - r.top, e.pointerType === 'touch' ? 28 : 16);
      if (hit !== null) onPick(hit);
    };
    el.addEventListener('pointerdown', onDown);
    el.addEventListener('pointerup', onUp);
    offs.push(() => {
      el.removeEventListener('pointerdown', onDown);
      el.removeEventListener('pointerup', onUp);
    });
  }

  return () => {
    for (const off of offs) off();
  };
}

/**
 * What of the session one view alone shows: the division morph (the clip
 * view), the modeling steps (the world view), a live class's answers (the
 * screen view).
 */
function followSession(store: Store, views: readonly SpaceView[], requestRender: () => void): () => void {
  // The division morph acts on the clip view alone.
  const clipView = views.find((v) => v instanceof ClipView) as ClipView;
  const stopMorph = effect(() => {
    clipView.setMorph(store.morph.value);
    requestRender();
  });
  // How the modeling steps are shown (ghosts, the animation's time, the step the gizmo edits) is the world view's alone.
  const worldView = views.find((v) => v instanceof WorldView) as WorldView;
  const stopSteps = effect(() => {
    worldView.showSteps(store.steps.value);
    requestRender();
  });
  // A live class's answers are dots in the screen view alone: they change nothing else.
  const screenView = views.find((v) => v instanceof ScreenView) as ScreenView;
  const stopDots = effect(() => {
    screenView.showAnswers(store.answerDots.value);
    requestRender();
  });

  return () => {
    stopMorph();
    stopSteps();
    stopDots();
  };
}

/** What each view last drew (its signature), and the layout it was drawn in: another layout draws every view. */
interface Drawn {
  as: Map<SpaceView, number[]>;
  layout: string;
  /** Draw every view at the next frame (the context restored, a synchronous frame asked for). */
  all: boolean;
}

/**
 * Draw, in the canvas that `cr` places, each view whose signature differs
 * from what it last drew, cleared in its rectangle; the rest keep their
 * pixels. Then the label layers. Gives false: the next frame need not draw all.
 */
function drawChanged(
  renderer: WebGLRenderer,
  canvas: HTMLCanvasElement,
  cr: DOMRect,
  views: readonly SpaceView[],
  drawn: Drawn,
): false {
  for (const v of views) v.prepare(renderer);
  // Read every rectangle before drawing: the label layers write styles, and a read after a write forces a layout.
  const rects = views.map((v) => v.surface.getBoundingClientRect());
  const layout = [
    canvas.width,
    canvas.height,
    BACKGROUND.getHex(),
    ...rects.flatMap((r) => [r.left - cr.left, r.top - cr.top, r.width, r.height]),
  ].join(' ');
  if (drawn.all || layout !== drawn.layout) {
    drawn.as.clear();
    renderer.setScissorTest(false);
    renderer.setClearColor(0x000000, 0);
    renderer.clear();
  }
  drawn.layout = layout;
  renderer.setScissorTest(true);
  views.forEach((v, i) => {
    const r = rects[i]!;
    const w = Math.round(r.width),
      h = Math.round(r.height);
    if (w < 2 || h < 2) return;
    const x = Math.round(r.left - cr.left),
      y = Math.round(cr.bottom - r.bottom);
    v.resize(w, h);
    // The camera first: helpers sized by their distance to it (the gizmo, the handles) read its matrix while the scene updates.
    v.camera.updateMatrixWorld();
    v.scene.updateMatrixWorld();
    const signature = v.signature();
    if (sameSignature(drawn.as.get(v) ?? null, signature)) return;
    drawn.as.set(v, signature);
    renderer.setViewport(x, y, w, h);
    renderer.setScissor(x, y, w, h);
    renderer.setClearColor(BACKGROUND, 1);
    renderer.clear();
    renderer.render(v.scene, v.camera);
    v.drawn();
  });
  renderLabelLayers(
    views.flatMap((v, i) => (rects[i]!.width >= 2 && rects[i]!.height >= 2 ? (v.labelJob() ?? []) : [])),
  );
  return false;
}

/** The model's geometry, made anew only when the model changes, and the student's gl_Position it holds. */
function modelGeometryKept() {
  let geometry: BufferGeometry | null = null;
  let geometryOf: Model | null = null;
  /** The student's gl_Position the geometry holds (store.shaderClip). */
  let clip: Float32Array | null = null;
  return {
    /** The geometry of `model`, holding `shaderClip`. */
    of(model: Model, shaderClip: Float32Array | null): BufferGeometry {
      if (!geometry || geometryOf !== model) {
        geometry?.dispose();
        geometry = modelGeometry(model);
        geometryOf = model;
        setHeavyScene(model.triangles.length / 3 > HEAVY_TRIANGLES);
        // A large model's picking hierarchy starts coming, and building in a worker, once picking has come.
        void pickingLoaded().then((m) => m.indexedPick(model));
        clip = null;
      }
      if (shaderClip !== clip) {
        setShaderClip(geometry, model, shaderClip, shaderEngine()?.lay);
        clip = shaderClip;
      }
      return geometry;
    },
    clip: () => clip,
    dispose: () => geometry?.dispose(),
  };
}

/**
 * What every view draws from, read from the store (src/render/views/viewContext.ts):
 * the pipeline, the model and its geometry, the probe, every numbered vertex's
 * trace, the other parts (their drawing code asked for, `partsCame` when it has come).
 */
function viewContextOf(store: Store, kept: ReturnType<typeof modelGeometryKept>, partsCame: () => void): ViewContext {
  const model = store.model.value;
  const pipeline = store.pipeline.value;
  const shaderClip = store.shaderClip.value;
  const geometry = kept.of(model, shaderClip);
  const n = vertexCount(model);
  const vertexTraces = model.numbered
    ? Array.from({ length: n }, (_, i) =>
        traceWithClip(pipeline, vertexOf(model, i), shaderClip ? shaderClip.subarray(4 * i, 4 * i + 4) : null),
      )
    : [];
  const others = store.otherParts.value;
  const drawing = partsDrawing();
  if (others.length && !drawing) void loadPartsDrawing().then(partsCame);
  return {
    otherParts: drawing?.partGeometries(others, { model, geometry, clip: kept.clip() }) ?? [],
    pipeline,
    model,
    geometry,
    probe: store.probe.value,
    params: store.doc.value,
    clipped: store.clipped.value,
    divideFirst: store.divideFirst.value,
    checker: store.checker.value,
    zFight: store.zFight.value,
    vertexTraces,
    blind: store.blind.value,
    shaderClip,
    // (The steps' view is the world view's alone: it follows them below, without the other views' updates.)
    steps: store.steps.peek(),
  };
}

/**
 * A lost context (a GPU reset, a driver update, too many pages): three.js
 * keeps the scene and uploads everything again once the browser restores it;
 * until then nothing is drawn. Restored, every view is drawn again.
 */
function watchContext(
  canvas: HTMLCanvasElement,
  views: readonly SpaceView[],
  drawn: Drawn,
  requestRender: () => void,
  onContext: VisualizerOptions['onContext'],
): { lost(): boolean; off(): void } {
  let lost = false;
  const onLost = () => {
    lost = true;
    onContext?.(true);
  };
  const onRestored = () => {
    lost = false;
    drawn.all = true;
    views.forEach((v) => {
      v.forgetDrawn();
    });
    onContext?.(false);
    requestRender();
  };
  canvas.addEventListener('webglcontextlost', onLost);
  canvas.addEventListener('webglcontextrestored', onRestored);
  return {
    lost: () => lost,
    off() {
      canvas.removeEventListener('webglcontextlost', onLost);
      canvas.removeEventListener('webglcontextrestored', onRestored);
    },
  };
}

export function createVisualizer({ canvas, elements, store, onPick, theme, onContext }: VisualizerOptions): Visualizer {
  const editor: Editor = {
    edit(patch, preview) {
      const r = store.setState(patch, { preview });
      return r.ok ? [] : r.errors.map((e) => e.message);
    },
    commit: () => store.commit(),
  };
  const renderer = rendererOn(canvas);

  /**
   * Drawing is asked for by an animation frame, at most one draw per frame,
   * and done in that frame, so the picture shows with it. A heavy scene
   * (a million triangles) draws in a task of its own right after the frame's:
   * the frame's task then holds only the input and the page's paint, and the
   * draw does not make it a long task (the picture shows a frame later).
   */
  let pending = false;
  let disposed = false;
  const requestRender = () => {
    if (pending) return;
    pending = true;
    requestAnimationFrame(() => {
      if (!pending) return;
      if (isHeavyScene()) setTimeout(() => pending && frame(), 0);
      else frame();
    });
  };
  // The panels' updates wait for a due frame: the picture first (src/state/deferred.ts).
  viewsFrameDue(() => pending);
  // The projector theme's wide lines come in a chunk of their own: drawn when it has come.
  whenWideLinesLoad(requestRender);

  const views: SpaceView[] = [
    new ObjectView(elements.object, requestRender),
    new WorldView(elements.world, requestRender, editor),
    new EyeView(elements.view, requestRender, editor),
    new ClipView(elements.clip, requestRender),
    new NdcView(elements.ndc, requestRender),
    new ScreenView(elements.screen, requestRender),
  ];

  const geometry = modelGeometryKept();
  // The other parts are drawn once their drawing code has come (a scene of one part never loads it).
  const partsCame = signal(0);
  // The views follow the store in the frame that draws them, once however many changes came before.
  let updateViews: (() => void) | null = null;
  const flushViews = () => {
    const update = updateViews;
    updateViews = null;
    update?.();
  };
  const stop = deferredEffect(
    () => {
      usePalette(theme.value);
      partsCame.value;
      const ctx = viewContextOf(store, geometry, () => partsCame.value++);
      for (const v of views) v.update(ctx);
      requestRender();
    },
    (run) => {
      updateViews = run;
      requestRender();
    },
  );

  const stopSession = followSession(store, views, requestRender);

  const cleanups: (() => void)[] = [probeOnClick(views, store, onPick)];

  /** What each view last drew: a new layout, or a restored context, draws them all. */
  const drawn: Drawn = { as: new Map(), layout: '', all: true };
  const context = watchContext(canvas, views, drawn, requestRender, onContext);
  cleanups.push(context.off);

  linkPrograms(renderer, views);

  void pictureTakerLoaded();
  void pickingLoaded();
  const resize = new ResizeObserver(requestRender);
  resize.observe(canvas);
  for (const v of views) resize.observe(v.surface);

  let firstFrame = true;
  /** What each view last drew (its signature), and the layout it was drawn in: another layout draws every view. */
  /**
   * Draw the views that changed: first the views follow a pending change of
   * the store, then each view whose signature differs from what it last drew
   * is cleared and drawn in its rectangle; the rest keep their pixels.
   */
  function frame(): void {
    flushViews(); // (its requestRender is a no-op: this frame is still pending)
    pending = false;
    frameDrawn(); // what waited for this frame runs right after it, drawn or not (lost, hidden)
    if (context.lost() || disposed) return;
    if (firstFrame) {
      firstFrame = false;
      queueMicrotask(markFirstFrame);
    }
    const cr = canvas.getBoundingClientRect();
    if (cr.width < 1 || cr.height < 1) return;
    // (three.js sizes the buffer as floor(CSS size × pixel ratio): compared so, a canvas 899.6 px wide is not resized
    // on every frame, a write of its width that invalidates the page's layout each time.)
    if (
      canvas.width !== Math.floor(cr.width * renderer.getPixelRatio()) ||
      canvas.height !== Math.floor(cr.height * renderer.getPixelRatio())
    ) {
      renderer.setSize(cr.width, cr.height, false);
    }
    drawn.all = drawChanged(renderer, canvas, cr, views, drawn);
  }

  return {
    views,
    requestRender,
    frameNow: () => {
      drawn.all = true;
      frame();
    },
    snapshot: (spaces = []) => {
      if (!pictures) throw new Error('the picture taker is still loading; try again in a moment');
      return pictures.snapshotViews(
        canvas,
        () => frame(),
        views.filter((v) => spaces.length === 0 || spaces.includes(v.space)).map((v) => v.element),
      );
    },
    gl: renderer.getContext(),
    dispose() {
      stop();
      stopSession();
      resize.disconnect();
      cleanups.forEach((c) => {
        c();
      });
      disposed = true;
      views.forEach((v) => {
        v.dispose();
      });
      geometry.dispose();
      renderer.dispose();
    },
  };
}
