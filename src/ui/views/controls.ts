/**
 * The controls on the views' strips (below each drawing, never over it):
 * the division morph (clip), the clipping order and what clipping did
 * (NDC), the checkerboard floor and the z-fighting demonstration (screen),
 * and the gizmo's modes (world).
 */
import { panelEffect } from '../../state/deferred';
import { morphToNdc } from '../../core/pipeline/division';
import { isAffine } from '../../core/math/mat4';
import { ZFIGHT_SEPARATION, depthResolution, viewDepthExtent } from '../../core/volume/depth';
import type { Store } from '../../state/store';
import { h, setText, setValue } from '../dom';
import { formatNumber } from '../format';

/** How long the division takes when played, from s = 0 to 1 (ms). */
export const DIVISION_PLAY_MS = 2000;

/**
 * Play the division: s runs from where it is (from 0 when it is at 1) to 1
 * over DIVISION_PLAY_MS, one step per animation frame; `onEnd` when it is
 * there. Returns a function that stops it.
 */
export function playDivision(store: Store, onEnd: () => void = () => {}): () => void {
  let raf = 0;
  let last = performance.now();
  if (store.morph.peek() >= 1) store.morph.value = 0;
  const step = (t: number) => {
    const next = Math.min(1, store.morph.peek() + Math.max(0, t - last) / DIVISION_PLAY_MS);
    last = t;
    store.morph.value = next;
    if (next < 1) raf = requestAnimationFrame(step);
    else onEnd();
  };
  raf = requestAnimationFrame(step);
  return () => cancelAnimationFrame(raf);
}

/**
 * The perspective division, animated: s ∈ [0, 1] morphs the clip view into
 * NDC (each point at xyz / (1 − s + s·w)); play runs s to 1 over two seconds.
 */
export function morphControl(store: Store): HTMLElement {
  const play = h('button', { type: 'button', class: 'morph-play', 'aria-label': 'Play the division by w' }, '▶');
  const slider = h('input', {
    type: 'range',
    min: 0,
    max: 1,
    step: 0.01,
    value: 0,
    id: 'division-morph',
    'aria-label': 'Division morph s, from clip space (0) to NDC (1)',
  });
  const value = h('output', { for: 'division-morph', class: 'morph-value' });
  const where = h('p', { class: 'morph-where', 'aria-live': 'polite' });
  let stopPlay: (() => void) | null = null;
  const stop = () => {
    stopPlay?.();
    stopPlay = null;
    setText(play, '▶');
    play.setAttribute('aria-label', 'Play the division by w');
  };
  play.addEventListener('click', () => {
    if (stopPlay) return stop();
    setText(play, '⏸');
    play.setAttribute('aria-label', 'Pause the division by w');
    stopPlay = playDivision(store, stop);
  });
  slider.addEventListener('input', () => {
    stop();
    store.morph.value = Number(slider.value);
  });
  panelEffect(() => {
    const m = store.morph.value;
    setValue(slider, String(m));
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
  return h(
    'div',
    { class: 'morph', role: 'group', 'aria-label': 'The perspective division, animated' },
    h('div', { class: 'morph-row' }, play, h('span', { class: 'morph-label' }, '÷w'), slider, value),
    where,
  );
}

/**
 * What clipping did, under the NDC view, and the toggle that shows why it
 * happens before the division: divided first, points behind the eye (w < 0)
 * flip through infinity and wrap around.
 */
export function clippingNote(store: Store): HTMLElement {
  const toggle = h('input', { type: 'checkbox', id: 'divide-first' });
  toggle.addEventListener('change', () => (store.divideFirst.value = toggle.checked));
  const note = h('p', { class: 'clip-note', 'aria-live': 'polite' });
  panelEffect(() => {
    const c = store.clipped.value;
    const wrong = store.divideFirst.value;
    toggle.checked = wrong;
    if (wrong) {
      setText(
        note,
        'Wrong order: every vertex divided by its w before clipping. A vertex behind the eye has w < 0, so x/w and ' +
          'y/w flip sign: its triangles wrap around through infinity. Clipping in clip space, before the division, prevents this.',
      );
    } else if (!c) {
      setText(note, 'This model is clipped by the GPU alone.');
    } else {
      const behind = c.behindEye
        ? ` ${c.behindEye} vertices are behind the eye (w ≤ 0): never divided, their triangles cut at the near plane.`
        : '';
      setText(
        note,
        c.cut || c.dropped
          ? `Clipping cut ${c.cut} triangles, dropped ${c.dropped}, and made ${c.made.length} new vertices (dots).${behind}`
          : 'All of the model is inside the view volume: nothing to clip.',
      );
    }
  });
  return h(
    'div',
    { class: 'clip-panel' },
    h('label', { class: 'check' }, toggle, ' divide before clipping (wrong)'),
    note,
  );
}

/** The checkerboard floor of the screen view: off, perspective-correct, or affine (the wrong interpolation). */
export function checkerControl(store: Store): HTMLElement {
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
    setValue(select, m);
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
        ? `Two surfaces ${formatNumber(gap, 6)} apart at distance ${formatNumber(d, 3)}; a 24-bit depth buffer ` +
            `resolves Δz = ${dz.toExponential(1).replace('-', '−')} there: ` +
            `${dz > gap ? 'too coarse, they fight. Make n larger.' : 'fine enough, they stay apart. Make n small (0.01) and watch them fight.'}`
        : '',
    );
  });
  return h('div', { class: 'checker' }, select, h('label', { class: 'check' }, zf, ' z-fighting demo'), note, zNote);
}

/** Move / rotate / scale for the model's gizmo in the world view (keys W, E, R while the view has focus). */
export function gizmoButtons(view: HTMLElement): HTMLElement {
  const modes = [
    ['translate', 'Move', 'W'],
    ['rotate', 'Rotate', 'E'],
    ['scale', 'Scale', 'R'],
  ] as const;
  const buttons = modes.map(([mode, text, key]) => {
    const b = h(
      'button',
      {
        type: 'button',
        'aria-pressed': mode === 'translate' ? 'true' : 'false',
        'aria-keyshortcuts': key,
        title: `${text} the model (${key})`,
        'data-mode': mode,
      },
      text,
    );
    b.addEventListener('click', () => view.dispatchEvent(new CustomEvent('gizmo-mode', { detail: mode })));
    return b;
  });
  view.addEventListener('gizmo-mode-changed', (e) => {
    const mode = (e as CustomEvent<string>).detail;
    for (const b of buttons) b.setAttribute('aria-pressed', String(b.dataset.mode === mode));
  });
  const group = h('div', { class: 'gizmo-modes', role: 'group', 'aria-label': 'Gizmo on the model' }, ...buttons);
  return group;
}
