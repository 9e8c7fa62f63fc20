/** Wiring only: the store, the views, the panels and the API. */
import './style.css';
import { SPACES, STAGE_INFO } from './core/pipeline/spaces';
import { createStore, type Store } from './state/store';
import { defaultDocument, loadDocumentSchema, type DocumentState } from './state/document';
import type { Problem } from './core/pipeline/validate';
import { setShaderEngine } from './state/shaderEngine';
import type { PipelineApi } from './api/pipelineApi';
import { createViewsLayout, type ViewsLayout } from './ui/views/viewsLayout';
import { createBar } from './ui/bar/bar';
import { createPanel, type Panel } from './ui/panel/panel';
import { loadFailed, notice } from './ui/link';
import { createViewsOnly, toggleFullscreen } from './ui/presenter';
import { loadStoredQuery, storeQuery } from './state/storage';
import { h } from './ui/dom';
import { preloadOnSlowNetwork, trailing } from './ui/later';
import { computed, signal, type Signal } from '@preact/signals-core';
import { DISPLAY_KEYS, defaultDisplay, displayOfLink, type Display } from './state/display';
import { applyDisplay } from './ui/display';

import type { Snapshot } from './ui/bar/exportPng';

import { loadTeapot, preloadTeapot } from './render/teapot';
import { asksPartsSupport, loadPartsSupport } from './state/partModels';
import { parseAllow } from './api/allow';
import type { Space } from './core/pipeline/spaces';
import { createVisualizer, pictureTakerLoaded } from './render/visualizer';
import { afterFirstFrame, provideViewsAfterFirstFrame } from './render/firstFrame';
import { pickingLoaded } from './render/views/spaceView';

/** The display as applied to the page: the panels join it once they have come. */
type ShownPage = ReturnType<typeof applyDisplay>;

declare global {
  interface Window {
    pipeline: PipelineApi;
  }
}

// What the link shows (embed mode, views, panels, theme: read as the page starts) and who may drive it by message (allow).
const display = signal(defaultDisplay());
const allow = parseAllow(new URLSearchParams(location.search).get('allow'));
/** Link parameters that are not the document's. */
const NOT_SCENE: readonly string[] = [...DISPLAY_KEYS, 'allow', 'bench'];

/**
 * Where the last scene is kept in this browser. An embedded visualizer shows what its slide asks for: it neither
 * reads nor keeps the last scene.
 */
function keptScenes(shown: Display): Storage | null {
  if (shown.embed) return null;
  try {
    return window.localStorage;
  } catch {
    return null;
  }
}
// The student's vertex shader runs in WebGL 2 (src/render/shaderRun.ts, a chunk of its own: its context is made when a
// shader first needs it). A scene with a shader waits for it, to compile the shader before it is taken; others load it
// after the first frame.
let shaderLoading: Promise<void> | null = null;
const loadShaderEngine = (): Promise<void> =>
  (shaderLoading ??= import('./render/shaderRun').then((m) => setShaderEngine(m.createShaderEngine())));
const asksShader = (q: string | null) => q !== null && new URLSearchParams(q).has('shader');
// The teapot comes from a three.js add-on, loaded when a scene asks for it.
const asksTeapot = (q: string | null) =>
  q !== null &&
  (new URLSearchParams(q).get('model') === 'teapot' || /~teapot~/.test(new URLSearchParams(q).get('parts') ?? ''));
/** What a link's scene needs loaded before it can be read: the teapot, the scenes of parts' code and models. */
const loadModelsOf = (q: string | null) =>
  Promise.all([
    asksTeapot(q) ? loadTeapot().catch(() => {}) : null,
    asksPartsSupport(q) ? loadPartsSupport().catch(() => {}) : null,
  ]);
/**
 * The scene the page opens with: the link's, else the one kept in this browser (the defaults where they say nothing
 * usable), with what of it could not be read. Reading one loads the link's reader and the document's schema; the
 * default scene needs neither.
 */
async function openingScene(
  storage: Storage | null,
): Promise<{ doc: DocumentState; problems: Problem[]; stored: boolean }> {
  await loadModelsOf(location.search);
  const linkHasScene = [...new URLSearchParams(location.search).keys()].some(
    (k) => k !== 'v' && !NOT_SCENE.includes(k),
  );
  const kept = linkHasScene ? { query: null, unreadable: false } : loadStoredQuery(storage);
  const stored = kept.query;
  await loadModelsOf(stored);
  if (asksShader(stored ?? location.search)) await loadShaderEngine().catch(() => {});
  const fromUrl =
    linkHasScene || stored !== null
      ? await Promise.all([import('./state/url'), loadDocumentSchema()]).then(([u]) =>
          u.documentFromUrl(stored ?? location.search, NOT_SCENE),
        )
      : { doc: defaultDocument(), problems: [] };
  if (stored)
    fromUrl.problems.forEach((p) => {
      p.message = `Kept from your last visit: ${p.message}`;
    });
  if (kept.unreadable)
    fromUrl.problems.push({
      path: 'stored',
      message:
        'The scene kept from your last visit could not be read (another version stored it); the default scene is shown.',
    });
  return { doc: fromUrl.doc, problems: fromUrl.problems, stored: stored !== null };
}

/** The page's regions before the first frame: the panel, the views and their strips, the views-only mode. */
interface Regions {
  app: HTMLElement;
  panel: Panel;
  layout: ViewsLayout;
  viewsOnly: ReturnType<typeof createViewsOnly>;
}

/**
 * What comes right after the first frame, in one chunk
 * (src/afterFirstFrame.ts): the Share menu's items (the URL following the
 * document, the picture's export), `window.pipeline`, and the teaching
 * panels. `page` is the display the panels join once they have come.
 */
function afterTheFirstFrame(
  firstFrame: Promise<void>,
  store: Store,
  regions: Regions,
  stored: boolean,
  snapshot: () => Snapshot | null,
  page: () => ShownPage,
) {
  const { app, panel, layout } = regions;
  // One chunk (src/afterFirstFrame.ts); the views' part of it goes to them.
  const modules = firstFrame.then(() => import('./afterFirstFrame'));
  // (If it cannot come, the page says so once: the panels' notice, in start.)
  modules.then(provideViewsAfterFirstFrame).catch(() => {});
  // window.pipeline, the API for decks and tests (docs/api.md): nothing the first frame draws needs it. Everything
  // that reaches for it (the panels, the bridge) waits for it. So do the URL's following the document (Back,
  // Forward, Copy link) and the picture's export: the API waits for them, so that a step made through it is
  // already written to the URL.
  // (Back and Forward read the link, checked whole: the document's schema comes with them.)
  const shareItems = Promise.all([modules, firstFrame.then(loadDocumentSchema)]).then(
    ([{ linkUrl, createPngExport }]) => [
      linkUrl(store, display, NOT_SCENE, stored),
      createPngExport(display, snapshot),
    ],
  );
  // (And so do the scenes of parts' own code, so that the API, and all that waits for it, takes a scene of parts at once.
  // The document's schema, which checks what the API is given, comes with the share items.)
  const apiReady = Promise.all([
    modules,
    shareItems,
    firstFrame.then(loadPartsSupport).catch((e) => console.warn('The scenes of parts could not load:', e)),
  ]).then(([{ createPipelineApi }]) => {
    window.pipeline = createPipelineApi(store, SPACES, display, snapshot, loadShaderEngine);
  });
  // The teaching panels (src/ui/panel/panels.ts), in the panel's body. The views' orbit controls, handles,
  // picking and picture taker come with them, and are set up first: a page with its panels answers to the pointer
  // everywhere.
  const panels = Promise.all([modules, pictureTakerLoaded(), pickingLoaded(), apiReady]).then(
    ([{ createPanels, fillCardsInSight, linkCardsToViews }]) => {
      const p = createPanels(store, display, app, panel);
      panel.body.append(...p.cards);
      linkCardsToViews(
        [...panel.body.querySelectorAll<HTMLElement>('.strip .stage')],
        (stage) => layout.elements[STAGE_INFO[stage].to],
      );
      p.tour.start();
      page().addPanels({
        probe: [p.probe],
        worked: [p.worked],
        depth: [p.depth],
        strip: [...p.strip, p.composites, p.mistakes, ...layout.stageButtons, panel.stages],
        practice: [p.practice.element, p.practiceLauncher],
        class: [p.classCard],
        shader: [p.shader],
      });
      // The stage cards in sight (the panels shown, the tour's step scrolled to) are filled for the frame that
      // paints the panels; the rest later (sight.ts).
      fillCardsInSight(panel.body);
      // Drawn once the next frame has painted them (the benchmark's "panels ready").
      requestAnimationFrame(() => setTimeout(() => performance.mark('panels-ready'), 0));
      return p;
    },
  );
  return { modules, shareItems, apiReady, panels };
}

/** The bar's full-screen and presenter-keys buttons; the keys and their list come after the first frame. */
function presenterButtons(
  modules: Promise<typeof import('./afterFirstFrame')>,
  focus: Signal<Space | null>,
  regions: Regions,
): HTMLElement[] {
  const { layout, panel, viewsOnly } = regions;
  const fullscreen = h(
    'button',
    { type: 'button', 'aria-keyshortcuts': 'f', title: 'Full screen on or off (F)' },
    '⛶ Full screen',
  );
  fullscreen.addEventListener('click', () => toggleFullscreen(document.documentElement));
  const keysButton = h(
    'button',
    { type: 'button', 'aria-keyshortcuts': '?', title: 'The presenter keys (?)' },
    '⌨ Keys',
  );
  const presenterKeys = modules.then(({ createPresenterKeys }) => {
    const keys = createPresenterKeys(document.documentElement, focus, viewsOnly.on, {
      playMorph: () => layout.elements.clip.querySelector<HTMLButtonElement>('.morph-play')?.click(),
      togglePanel: () => panel.toggle.click(),
    });
    viewsOnly.exit.before(keys.help);
    return keys;
  });
  presenterKeys.catch(() => {}); // (said by the panels' notice)
  keysButton.addEventListener(
    'click',
    () =>
      void presenterKeys.then(
        (k) => k.toggleHelp(),
        () => {},
      ),
  );
  return [viewsOnly.enter, fullscreen, keysButton];
}

/**
 * The views in their canvas, with a notice for a lost context; or, without
 * WebGL 2, the reason they could not start (the tables and the strip still
 * work). Gives the picture taker's snapshot, or null.
 */
function startViews(layout: ViewsLayout, store: Store, firstFrame: { now(): void }): Snapshot | null {
  const contextNotice = h(
    'p',
    { class: 'context-notice', role: 'status', hidden: true },
    'The graphics context was lost (the GPU was reset or is busy elsewhere). The views come back by themselves when ' +
      'the browser restores it; the matrices and tables work meanwhile, and nothing is lost.',
  );
  layout.element.append(contextNotice);
  try {
    const vis = createVisualizer({
      canvas: layout.canvas,
      elements: layout.elements,
      store,
      onPick: ({ part, vertex }) => store.setState({ part, probe: vertex }),
      theme: computed(() => display.value.theme),
      onContext: (lost) => (contextNotice.hidden = !lost),
    });
    // `?bench` exposes a synchronous frame for `npm run bench` (bench/run.mjs); nothing else uses it.
    if (new URLSearchParams(location.search).has('bench'))
      (window as unknown as { __bench: unknown }).__bench = { frame: vis.frameNow, gl: vis.gl };
    return vis.snapshot;
  } catch (e) {
    firstFrame.now();
    layout.element.append(
      h(
        'p',
        { class: 'fatal', role: 'alert' },
        `The 3D views could not start (${e instanceof Error ? e.message : String(e)}). ` +
          'The matrices and the probe table still work.',
      ),
    );
    return null;
  }
}

// The page starts in a function, not at the module's top level: the page's modules share one chunk with those that
// later chunks import, and a chunk that awaits at its top level holds every import of it until it is done (the
// shader's engine, awaited here for a scene that has a shader, imports it: the page would wait for itself).
async function start(): Promise<void> {
  const shown = await displayOfLink(location.search);
  display.value = shown.display;
  const storage = keptScenes(shown.display);
  const opened = await openingScene(storage);
  preloadOnSlowNetwork();
  opened.problems.push(...shown.problems, ...allow.problems);
  const store = createStore(opened.doc);
  let snapshot: Snapshot | null = null;
  const focus = signal<Space | null>(null);

  const app = document.getElementById('app')!;
  const main = h('main', { class: 'layout' });
  const panel = createPanel(display, main, storage);
  const regions: Regions = {
    app,
    panel,
    layout: createViewsLayout(store, (stage) => panel.openStage(stage)),
    viewsOnly: createViewsOnly(document.documentElement),
  };
  const { layout, viewsOnly } = regions;

  // What waits for the first frame starts once the views have drawn it, or after a second at the latest
  // (src/render/firstFrame.ts).
  const firstFrame = afterFirstFrame();
  void firstFrame.ready.then(loadShaderEngine);
  // The scene is kept in this browser in its link's words: the link's writer comes right after the first frame. (Once
  // it has come, a step kept as the page is hidden is written within that event: a resolved promise's reaction.)
  const linkWriter = firstFrame.ready.then(() => import('./state/url'));
  const keeping = trailing(
    () => void linkWriter.then((u) => storeQuery(storage, u.encodeQuery(store.doc.peek()))),
    500,
  );
  store.onStep(keeping.schedule);
  const later = afterTheFirstFrame(
    firstFrame.ready,
    store,
    regions,
    opened.stored,
    () => snapshot,
    () => page,
  );
  const bar = createBar({
    store,
    display,
    // (The file reader loads when a file is opened: the first frame has no need of it.)
    readFile: (file) => import('./render/modelFile/thread').then((m) => m.readModelFileOffPage(file)),
    dropTarget: layout.element,
    scenesMenu: later.modules,
    shareItems: later.shareItems,
    tour: () => void later.panels.then((p) => p.tour.open(0)),
    panelToggle: panel.toggle,
    displayButtons: presenterButtons(later.modules, focus, regions),
  });
  main.append(
    h('h1', { class: 'embed-title visually-hidden' }, 'The transformation pipeline'),
    layout.element,
    panel.resizer,
    panel.element,
  );
  app.append(bar, notice(opened.problems), viewsOnly.exit, main);
  // (A page whose panels could not come, their chunk lost on the way, says so under the bar, and how to get them.)
  later.panels.catch((e) => {
    console.warn('The teaching panels could not load:', e);
    bar.after(loadFailed());
  });
  const page = applyDisplay(display, focus, {
    grid: layout.grid,
    views: layout.elements,
    layout: main,
    panels: {
      toolbar: [bar],
      probe: [],
      worked: [],
      depth: [],
      strip: [...layout.stageButtons, panel.stages],
      controls: layout.controls,
      practice: [],
      class: [],
      shader: [],
    },
  });
  snapshot = startViews(layout, store, firstFrame);

  // Last: a page that embeds this one hears `ready` once everything, the views included, can answer
  // (the bridge comes right after the first frame).
  Promise.all([later.modules, later.apiReady])
    .then(([{ startBridge }]) => startBridge(window.pipeline, allow.origins))
    .catch(() => {}); // (said by the panels' notice)
  // The teapot is made ready a while after the load, so that the API can switch to it at once.
  setTimeout(() => void preloadTeapot().catch((e) => console.warn('The teapot could not load:', e)), 3000);
}

void start();
