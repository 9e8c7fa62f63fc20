/**
 * The guided tour: an introduction and one step per stage. Each step
 * highlights the views and the stage card it is about; next / previous by
 * button or arrow keys; each step has its own link (#tour=0 … #tour=5).
 */
import { signal, effect, type Signal } from '@preact/signals-core';
import type { Space, Stage } from '../../core/pipeline/spaces';
import { h, setText, typedIn } from '../dom';

interface Step {
  title: string;
  text: string;
  views: Space[];
  stage?: Stage;
}

export const TOUR: readonly Step[] = [
  {
    title: 'How a point becomes a pixel',
    text:
      'The same model is drawn six times, once in each space of the pipeline. Five stages lead from one space to ' +
      'the next: four are matrices, one is the division by w. Click any vertex to follow it through every space in ' +
      'the table; drag in a view to look around it.',
    views: ['object', 'world', 'view', 'clip', 'ndc', 'screen'],
  },
  {
    title: '1 · Modeling: object → world',
    text:
      'The model is made in its own frame. M_object→world places it in the world: its 3 × 3 part rotates and ' +
      'scales (a negative scale mirrors it), its last column moves it. Try the gizmo in the world view, or type into the matrix.',
    views: ['object', 'world'],
    stage: 'modeling',
  },
  {
    title: '2 · Viewing: world → view',
    text:
      'M_world→view moves the whole world so that the camera is at the origin looking down −z. Its rows are the ' +
      'camera’s axes; it is the inverse of the camera’s placement. Drag the eye or the target in the world view and ' +
      'watch the view space turn.',
    views: ['world', 'view'],
    stage: 'viewing',
  },
  {
    title: '3 · Projection: view → clip',
    text:
      'M_projection takes the frustum to the region −w ≤ x, y, z ≤ w. For perspective its last row puts −z into ' +
      'w, so w grows with distance (the colours in the clip view). Drag the near and far planes or the frustum’s top edge.',
    views: ['view', 'clip'],
    stage: 'projection',
  },
  {
    title: '4 · Perspective division: clip → NDC',
    text:
      'Dividing by w turns the frustum into the NDC box: far things shrink, near things grow. Press play in the ' +
      'clip view to watch it happen. Clipping came first, in clip space, so no point behind the eye is ever divided.',
    views: ['clip', 'ndc'],
    stage: 'division',
  },
  {
    title: '5 · Viewport: NDC → screen',
    text:
      'M_viewport scales and shifts NDC to pixels, with the origin at the lower left, and maps z to the depth ' +
      'range. Change w_s or h_s: with a linked to w_s / h_s the image keeps its shape; unlink it and it stretches.',
    views: ['ndc', 'screen'],
    stage: 'viewport',
  },
];

/** The step a location hash asks for, or null. */
export function tourStepOf(hash: string): number | null {
  const m = /(?:^#|&)tour=(\d+)/.exec(hash);
  if (!m) return null;
  const n = Number(m[1]);
  return n >= 0 && n < TOUR.length ? n : null;
}

/**
 * `start()` opens the step the link asks for: call it once the views and
 * cards are in the page, so that they can be focused. `show` brings each
 * step's stage card (or, for the introduction, null) into sight.
 */
export function createTour(
  root: HTMLElement,
  show: (card: HTMLElement | null) => void,
): { element: HTMLElement; open(step?: number): void; start(): void; step: Signal<number | null> } {
  const step = signal<number | null>(null);
  const asked = tourStepOf(location.hash);
  const title = h('h2', { id: 'tour-title' });
  const text = h('p', { class: 'tour-text' });
  const counter = h('span', { class: 'tour-counter', 'aria-live': 'polite' });
  const prev = h('button', { type: 'button', 'aria-keyshortcuts': 'ArrowLeft' }, '← Previous');
  const next = h('button', { type: 'button', 'aria-keyshortcuts': 'ArrowRight' }, 'Next →');
  const close = h('button', { type: 'button', 'aria-label': 'Close the tour', class: 'tour-close' }, '✕');
  const panel = h(
    'section',
    { class: 'tour', 'aria-labelledby': 'tour-title', hidden: true },
    h('div', { class: 'tour-head' }, title, close),
    text,
    h('div', { class: 'tour-nav' }, prev, counter, next),
  );
  const go = (n: number) => (step.value = Math.max(0, Math.min(TOUR.length - 1, n)));
  prev.addEventListener('click', () => go((step.peek() ?? 0) - 1));
  next.addEventListener('click', () => go((step.peek() ?? 0) + 1));
  close.addEventListener('click', () => (step.value = null));
  window.addEventListener('hashchange', () => {
    const n = tourStepOf(location.hash);
    if (n !== null) step.value = n;
  });
  window.addEventListener('keydown', (e) => {
    if (step.peek() === null || e.altKey || e.ctrlKey || e.metaKey) return;
    const t = typedIn(e);
    if (t.text || t.element?.closest('.view')) return; // arrows there move cells, sliders, the editor's caret and observers
    if (e.key === 'ArrowRight') go((step.peek() ?? 0) + 1);
    else if (e.key === 'ArrowLeft') go((step.peek() ?? 0) - 1);
    else if (e.key === 'Escape') step.value = null;
    else return;
    e.preventDefault();
  });

  let started = false;
  effect(() => {
    const n = step.value;
    panel.hidden = n === null;
    root.classList.toggle('touring', n !== null);
    for (const el of root.querySelectorAll('.tour-focus')) el.classList.remove('tour-focus');
    if (n === null) {
      // Closed: the link no longer names a step (but before start() the link's step waits to be opened).
      if (started && tourStepOf(location.hash) !== null)
        history.replaceState(null, '', location.pathname + location.search);
      return;
    }
    const s = TOUR[n]!;
    setText(title, s.title);
    setText(text, s.text);
    setText(counter, `Step ${n + 1} of ${TOUR.length}`);
    prev.disabled = n === 0;
    next.disabled = n === TOUR.length - 1;
    for (const v of s.views) root.querySelector(`.view[data-space="${v}"]`)?.classList.add('tour-focus');
    const card = s.stage ? root.querySelector<HTMLElement>(`.stage[data-stage="${s.stage}"]`) : null;
    card?.classList.add('tour-focus');
    show(card);
    // The link names the step, unless it names something else (a class's #class=, which a student's page keeps).
    if (location.hash !== `#tour=${n}` && (location.hash === '' || tourStepOf(location.hash) !== null))
      history.replaceState(null, '', `#tour=${n}`);
  });
  return {
    element: panel,
    open: (n = 0) => go(n),
    start: () => {
      started = true;
      step.value = asked;
    },
    step,
  };
}
