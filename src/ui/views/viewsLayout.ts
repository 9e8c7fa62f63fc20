/**
 * The six view elements, each with `data-space`, a title with the space's
 * handedness, and (clip) the legend of the w colours. The canvas behind them
 * is shared; the render layer draws into each element's rectangle.
 */
import { panelEffect } from '../../state/deferred';
import { SPACES, SPACE_INFO, type Space } from '../../core/spaces';
import { clipWRange } from '../../core/volume';
import { morphToNdc } from '../../core/division';
import { isAffine } from '../../core/mat4';
import { ZFIGHT_SEPARATION, depthResolution, viewDepthExtent } from '../../core/depth';
import type { Store } from '../../state/store';
import { h, setText } from '../dom';
import { formatNumber } from '../format';
import { trailing } from '../later';
import type { Trace } from '../../core/pipeline';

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
      return t.screen ? `at window x ${formatNumber(t.screen[0], 2)} px, y ${formatNumber(t.screen[1], 2)} px from the ${windowYDown ? 'upper' : 'lower'} left, depth ${formatNumber(t.screen[2], 4)}` : 'behind the eye: not in the image';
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
    const t = store.probe.peek(), m = store.model.peek(), d = store.doc.peek();
    const yDown = store.pipeline.peek().depth.windowYDown;
    for (const s of SPACES) setText(alts[s], `${WHAT[s]} The ${m.title.toLowerCase()}, vertex ${d.probe} probed, ${probeWords(s, t, yDown)}. ${KEYS_HINT}`);
  }, 1000);
  panelEffect(() => {
    store.probe.value;
    store.model.value;
    say.schedule();
  });
  say.schedule();
  say.flush();
}

/**
 * The perspective division, animated: s ∈ [0, 1] morphs the clip view into
 * NDC (each point at xyz / (1 − s + s·w)); play runs s to 1 over two seconds.
 */
function morphControl(store: Store): HTMLElement {
  const play = h('button', { type: 'button', class: 'morph-play', 'aria-label': 'Play the division by w' }, '▶');
  const slider = h('input', { type: 'range', min: 0, max: 1, step: 0.01, value: 0, id: 'division-morph', 'aria-label': 'Division morph s, from clip space (0) to NDC (1)' });
  const value = h('output', { for: 'division-morph', class: 'morph-value' });
  const where = h('p', { class: 'morph-where', 'aria-live': 'polite' });
  let raf = 0;
  const stop = () => {
    cancelAnimationFrame(raf);
    raf = 0;
    setText(play, '▶');
    play.setAttribute('aria-label', 'Play the division by w');
  };
  play.addEventListener('click', () => {
    if (raf) return stop();
    let last = performance.now();
    if (store.morph.peek() >= 1) store.morph.value = 0;
    setText(play, '⏸');
    play.setAttribute('aria-label', 'Pause the division by w');
    const step = (t: number) => {
      const next = Math.min(1, store.morph.peek() + (t - last) / 2000);
      last = t;
      store.morph.value = next;
      if (next < 1) raf = requestAnimationFrame(step);
      else stop();
    };
    raf = requestAnimationFrame(step);
  });
  slider.addEventListener('input', () => {
    stop();
    store.morph.value = Number(slider.value);
  });
  panelEffect(() => {
    const m = store.morph.value;
    slider.value = String(m);
    setText(value, `s = ${m.toFixed(2)}`);
    const p = store.pipeline.value;
    const c = store.probe.value.clip;
    const shown = morphToNdc(c, m);
    const ortho = isAffine(p.clipFromView);
    setText(
      where,
      ortho
        ? 'Orthographic: w = 1 everywhere, so dividing by w moves nothing.'
        : shown
          ? `÷ (1 − s + s·w): the probe is shown at (${shown.map((v) => formatNumber(v, 3)).join(', ')})`
          : 'The probe is behind the eye (w ≤ 0): it has no place here.',
    );
  });
  // Keep the orbit controls from taking the pointer: the slider and the button need it.
  const box = h('div', { class: 'morph', role: 'group', 'aria-label': 'The perspective division, animated' }, h('div', { class: 'morph-row' }, play, h('span', { class: 'morph-label' }, '÷w'), slider, value), where);
  box.addEventListener('pointerdown', (e) => e.stopPropagation());
  return box;
}

/**
 * What clipping did, under the NDC view, and the toggle that shows why it
 * happens before the division: divided first, points behind the eye (w < 0)
 * flip through infinity and wrap around.
 */
function clippingNote(store: Store): HTMLElement {
  const toggle = h('input', { type: 'checkbox', id: 'divide-first' });
  toggle.addEventListener('change', () => (store.divideFirst.value = toggle.checked));
  const note = h('p', { class: 'clip-note', 'aria-live': 'polite' });
  panelEffect(() => {
    const c = store.clipped.value;
    const wrong = store.divideFirst.value;
    toggle.checked = wrong;
    if (wrong) {
      setText(note, 'Wrong order: every vertex divided by its w before clipping. A vertex behind the eye has w < 0, so x/w and y/w flip sign: its triangles wrap around through infinity. Clipping in clip space, before the division, prevents this.');
    } else if (!c) {
      setText(note, 'This model is clipped by the GPU alone.');
    } else {
      const behind = c.behindEye ? ` ${c.behindEye} vertices are behind the eye (w ≤ 0): never divided, their triangles cut at the near plane.` : '';
      setText(note, c.cut || c.dropped ? `Clipping cut ${c.cut} triangles, dropped ${c.dropped}, and made ${c.made.length} new vertices (dots).${behind}` : 'All of the model is inside the view volume: nothing to clip.');
    }
  });
  const box = h('div', { class: 'clip-panel' }, h('label', { class: 'check' }, toggle, ' divide before clipping (wrong)'), note);
  box.addEventListener('pointerdown', (e) => e.stopPropagation());
  return box;
}

/** The checkerboard floor of the screen view: off, perspective-correct, or affine (the wrong interpolation). */
function checkerControl(store: Store): HTMLElement {
  const select = h(
    'select',
    { id: 'checker-mode', 'aria-label': 'Checkerboard floor and its interpolation' },
    h('option', { value: 'off' }, 'no floor'),
    h('option', { value: 'correct' }, 'floor: perspective-correct'),
    h('option', { value: 'affine' }, 'floor: affine (wrong)'),
  );
  select.addEventListener('change', () => (store.checker.value = select.value as 'off'));
  const note = h('p', { class: 'checker-note' });
  panelEffect(() => {
    const m = store.checker.value;
    select.value = m;
    setText(
      note,
      m === 'correct'
        ? 'Every varying is divided too: the GPU interpolates u/w and 1/w and divides, so the checks shrink with distance.'
        : m === 'affine'
          ? 'Affine: u interpolated straight across the screen, without the division by w. The checks bend where the two triangles meet.'
          : '',
    );
  });
  const zf = h('input', { type: 'checkbox', id: 'zfight' });
  zf.addEventListener('change', () => (store.zFight.value = zf.checked));
  const zNote = h('p', { class: 'checker-note' });
  panelEffect(() => {
    zf.checked = store.zFight.value;
    const pl = store.pipeline.value;
    // Compare the 24-bit buffer's Δz with the surfaces' separation where they are nearest (60 % down the volume).
    const [n, f] = viewDepthExtent(pl);
    const d = n + 0.6 * (f - n);
    const dz = depthResolution(pl, -d, 24);
    const gap = ZFIGHT_SEPARATION * d;
    setText(
      zNote,
      store.zFight.value
        ? `Two surfaces ${formatNumber(gap, 6)} apart at distance ${formatNumber(d, 3)}; a 24-bit depth buffer resolves Δz = ${dz.toExponential(1).replace('-', '−')} there: ${dz > gap ? 'too coarse, they fight. Make n larger.' : 'fine enough, they stay apart. Make n small (0.01) and watch them fight.'}`
        : '',
    );
  });
  const box = h('div', { class: 'checker' }, select, note, h('label', { class: 'check' }, zf, ' z-fighting demo'), zNote);
  box.addEventListener('pointerdown', (e) => e.stopPropagation());
  return box;
}

/** Move / rotate / scale for the model's gizmo in the world view (keys W, E, R while the view has focus). */
function gizmoButtons(view: HTMLElement): HTMLElement {
  const modes = [
    ['translate', 'Move', 'W'],
    ['rotate', 'Rotate', 'E'],
    ['scale', 'Scale', 'R'],
  ] as const;
  const buttons = modes.map(([mode, text, key]) => {
    const b = h('button', { type: 'button', 'aria-pressed': mode === 'translate' ? 'true' : 'false', 'aria-keyshortcuts': key, title: `${text} the model (${key})`, 'data-mode': mode }, text);
    b.addEventListener('click', () => view.dispatchEvent(new CustomEvent('gizmo-mode', { detail: mode })));
    return b;
  });
  view.addEventListener('gizmo-mode-changed', (e) => {
    const mode = (e as CustomEvent<string>).detail;
    for (const b of buttons) b.setAttribute('aria-pressed', String(b.dataset.mode === mode));
  });
  const group = h('div', { class: 'gizmo-modes', role: 'group', 'aria-label': 'Gizmo on the model' }, ...buttons);
  // Keep the view's orbit controls from capturing the pointer: the buttons must get their clicks.
  group.addEventListener('pointerdown', (e) => e.stopPropagation());
  return group;
}

export interface ViewsLayout {
  readonly element: HTMLElement;
  /** The grid of the six views (presenter keys show one of them full size). */
  readonly grid: HTMLElement;
  readonly canvas: HTMLCanvasElement;
  readonly elements: Record<Space, HTMLElement>;
}

export function createViewsLayout(store: Store): ViewsLayout {
  const canvas = h('canvas', { class: 'views-canvas', 'aria-hidden': 'true' });
  const elements = {} as Record<Space, HTMLElement>;
  const hands = {} as Record<Space, HTMLElement>;
  const alts = {} as Record<Space, HTMLElement>;
  const grid = h('div', { class: 'views-grid' });
  let wLegend: HTMLElement | null = null;
  for (const s of SPACES) {
    const hand = h('span', { class: 'hand' });
    hands[s] = hand;
    const title = h('h2', { class: 'view-title', id: `view-title-${s}` }, SPACE_INFO[s].title, ' ', hand);
    // Said when it changes only while the view has focus: six views talking at once would drown each other.
    alts[s] = h('p', { class: 'view-alt visually-hidden', id: `view-alt-${s}`, 'aria-live': 'off' });
    const el = h('section', { class: 'view', 'data-space': s, tabindex: 0, 'aria-labelledby': `view-title-${s}`, 'aria-describedby': `view-alt-${s}` }, title, alts[s]);
    if (s === 'world') el.append(gizmoButtons(el));
    if (s === 'clip') el.append(morphControl(store));
    if (s === 'ndc') el.append(clippingNote(store));
    if (s === 'screen') el.append(checkerControl(store));
    if (s === 'clip') {
      wLegend = h('span', { class: 'w-range' });
      el.append(h('div', { class: 'w-legend', 'aria-label': 'Colour shows w' }, h('span', {}, 'w:'), h('span', { class: 'w-ramp' }), wLegend));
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
    if (wLegend) setText(wLegend, hi - lo < 1e-9 ? `${formatNumber(lo)} everywhere (orthographic)` : `${formatNumber(lo)} (near) → ${formatNumber(hi)} (far)`);
  });
  viewAlternatives(store, alts);
  const element = h('div', { class: 'views' }, canvas, grid);
  return { element, grid, canvas, elements };
}
