/**
 * The six views' chrome. Each view is a section with `data-space`, in three
 * bands: a title strip (the space, its handedness, the w legend in clip
 * space, and a button that opens the stage that made the space in the
 * panel), the drawing (`.view-surface`: the render layer draws into its
 * rectangle of the shared canvas and puts its labels there), and, for the
 * views that have controls, a strip of them (controls.ts). Nothing of the
 * chrome lies over a drawing.
 */
import { panelEffect } from '../../state/deferred';
import { SPACES, SPACE_INFO, STAGES, STAGE_INFO, type Space, type Stage } from '../../core/pipeline/spaces';
import { clipWRange } from '../../core/volume/volume';
import type { Store } from '../../state/store';
import { checkerControl, clippingNote, gizmoButtons, morphControl } from './controls';
import { h, setText } from '../dom';
import { formatNumber } from '../format';
import { trailing } from '../later';
import type { Trace } from '../../core/pipeline/pipeline';

const WHAT: Record<Space, string> = {
  object: 'The model in its own frame.',
  world: 'The model placed by M_object→world, the world axes, the camera with its axes and its view frustum.',
  view: 'The camera at the origin looking down −z, its frustum, and the model in eye coordinates.',
  clip: 'The model at its clip coordinates x, y, z; colour shows w. The box is the frustum’s image, −w ≤ x, y, z ≤ w.',
  ndc: 'The model after the division by w, and the NDC box.',
  screen: 'The image the camera sees, in window pixels; depth points into the screen.',
};

/** How to move a view's observer from the keyboard (spaceView.ts). */
const KEYS_HINT = 'With the view focused, the arrow keys orbit, Shift and the arrows pan, + and − zoom, Home resets.';

/** The probed vertex in a view's space, in words. */
function probeWords(s: Space, t: Trace, windowYDown: boolean): string {
  const list = (v: readonly number[]) => v.map((c) => formatNumber(c, 3)).join(', ');
  switch (s) {
    case 'clip':
      return `at clip (x, y, z, w) = (${list(t.clip)})`;
    case 'ndc':
      return t.ndc ? `at NDC (${list(t.ndc)})` : 'behind the eye (w ≤ 0): it has no NDC position';
    case 'screen':
      return t.screen
        ? `at window x ${formatNumber(t.screen[0], 2)} px, y ${formatNumber(t.screen[1], 2)} px from the ` +
            `${windowYDown ? 'upper' : 'lower'} left, depth ${formatNumber(t.screen[2], 4)}`
        : 'behind the eye: not in the image';
    default:
      return `at (${list(t[s].slice(0, 3))})`;
  }
}

/**
 * Each view's text alternative, for a screen reader: what it shows and where
 * the probed vertex is, said politely and at most once a second (a drag
 * would otherwise talk over itself).
 */
function viewAlternatives(store: Store, alts: Record<Space, HTMLElement>): void {
  const say = trailing(() => {
    const t = store.probe.peek(),
      m = store.model.peek(),
      d = store.doc.peek();
    const yDown = store.pipeline.peek().depth.windowYDown;
    for (const s of SPACES)
      setText(
        alts[s],
        `${WHAT[s]} The ${m.title.toLowerCase()}, vertex ${d.probe} probed, ${probeWords(s, t, yDown)}. ${KEYS_HINT}`,
      );
  }, 1000);
  panelEffect(() => {
    store.probe.value;
    store.model.value;
    say.schedule();
  });
  say.schedule();
  say.flush();
}

export interface ViewsLayout {
  readonly element: HTMLElement;
  /** The grid of the six views (presenter keys show one of them full size). */
  readonly grid: HTMLElement;
  readonly canvas: HTMLCanvasElement;
  readonly elements: Record<Space, HTMLElement>;
  /** The strips of controls under the drawings (hidden with the `controls` panel). */
  readonly controls: HTMLElement[];
  /** The title strips' buttons that open a stage in the panel. */
  readonly stageButtons: HTMLButtonElement[];
}

/** The stage whose output each view shows (object space is the pipeline's input: none). */
const STAGE_OF: Readonly<Partial<Record<Space, Stage>>> = Object.fromEntries(STAGES.map((s) => [STAGE_INFO[s].to, s]));

/** A short name of a stage's matrix for a view's title strip. */
const STAGE_SHORT: Record<Stage, string> = {
  modeling: 'M',
  viewing: 'V',
  projection: 'P',
  division: '÷w',
  viewport: 'Vp',
};

/** `openStage` opens the panel on a stage (src/ui/panel/panel.ts). */
export function createViewsLayout(store: Store, openStage: (stage: Stage) => void): ViewsLayout {
  const canvas = h('canvas', { class: 'views-canvas', 'aria-hidden': 'true' });
  const elements = {} as Record<Space, HTMLElement>;
  const hands = {} as Record<Space, HTMLElement>;
  const alts = {} as Record<Space, HTMLElement>;
  const grid = h('div', { class: 'views-grid' });
  const controls: HTMLElement[] = [];
  const stageButtons: HTMLButtonElement[] = [];
  let wLegend: HTMLElement | null = null;
  for (const s of SPACES) {
    const hand = h('span', { class: 'hand' });
    hands[s] = hand;
    const head = h(
      'div',
      { class: 'view-head' },
      h('h2', { class: 'view-title', id: `view-title-${s}` }, SPACE_INFO[s].title, ' ', hand),
    );
    // Said when it changes only while the view has focus: six views talking at once would drown each other.
    alts[s] = h('p', { class: 'view-alt visually-hidden', id: `view-alt-${s}`, 'aria-live': 'off' });
    const el = h(
      'section',
      {
        class: 'view',
        'data-space': s,
        tabindex: 0,
        'aria-labelledby': `view-title-${s}`,
        'aria-describedby': `view-alt-${s}`,
      },
      head,
      h('div', { class: 'view-surface' }),
      alts[s],
    );
    if (s === 'clip') {
      wLegend = h('span', { class: 'w-range' });
      head.append(
        h(
          'div',
          { class: 'w-legend', 'aria-label': 'Colour shows w' },
          h('span', {}, 'w:'),
          h('span', { class: 'w-ramp' }),
          wLegend,
        ),
      );
    }
    const stage = STAGE_OF[s];
    if (stage) {
      // (Its name starts with the text it shows, so that a voice command "click P" finds it.)
      const what = `stage ${STAGES.indexOf(stage) + 1}, ${STAGE_INFO[stage].title}: open it in the panel`;
      const open = h(
        'button',
        {
          type: 'button',
          class: 'view-stage',
          'data-stage': stage,
          title: what,
          'aria-label': `${STAGE_SHORT[stage]}, ${what}`,
        },
        STAGE_SHORT[stage],
        h('span', { 'aria-hidden': 'true' }, ' ›'),
      );
      open.addEventListener('click', () => openStage(stage));
      stageButtons.push(open);
      head.append(open);
    }
    const control =
      s === 'world'
        ? gizmoButtons(el)
        : s === 'clip'
          ? morphControl(store)
          : s === 'ndc'
            ? clippingNote(store)
            : s === 'screen'
              ? checkerControl(store)
              : null;
    if (control) {
      const foot = h('div', { class: 'view-foot' }, control);
      controls.push(foot);
      el.append(foot);
    }
    el.addEventListener('focusin', () => alts[s].setAttribute('aria-live', 'polite'));
    el.addEventListener('focusout', () => alts[s].setAttribute('aria-live', 'off'));
    elements[s] = el;
    grid.append(el);
  }
  panelEffect(() => {
    const p = store.pipeline.value;
    for (const s of SPACES) setText(hands[s], `${p.handedness[s]}-handed`);
    const [lo, hi] = clipWRange(p.clipFromView, p.viewFromClip, p.depth.range);
    if (wLegend)
      setText(
        wLegend,
        hi - lo < 1e-9
          ? `${formatNumber(lo)} everywhere (orthographic)`
          : `${formatNumber(lo)} (near) → ${formatNumber(hi)} (far)`,
      );
  });
  viewAlternatives(store, alts);
  const element = h('div', { class: 'views' }, canvas, grid);
  return { element, grid, canvas, elements, controls, stageButtons };
}
