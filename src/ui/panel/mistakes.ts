/**
 * Common mistakes: the five errata of the handout, each with a one-click
 * live demonstration, for a student comparing notes with the tool. A demo
 * that changes the scene is one undo step (Ctrl+Z brings the right one back).
 */
import { panelEffect } from '../../state/deferred';
import {
  halfAnglePerspective,
  handoutOrthographic,
  handoutPerspective,
  handoutProductArray,
  viewportOfClip,
} from '../../core/pipeline/errata';
import { vertexOf } from '../../core/models/models';
import type { Store } from '../../state/store';
import type { Rows } from '../../core/math/mat4';
import { patchForMatrix } from '../../state/editing';
import { h, setText } from '../dom';
import { formatNumber } from '../format';

interface Mistake {
  title: string;
  text: string;
  /** A live demonstration: changes the scene (undoable), or fills `out` with numbers. */
  show(out: HTMLElement): void;
  action: string;
}

export function createMistakes(store: Store): HTMLElement {
  /** Put a wrong projection matrix in, as if typed into the cells: one undo step; the parameters show what it means. */
  const typed = (rows: Rows) => {
    const r = patchForMatrix(store.doc.peek(), 'projection', rows);
    if ('patch' in r) store.setState(r.patch);
  };
  const mistakes: Mistake[] = [
    {
      title: '1 · Row 2 of the perspective matrix holds d, not a',
      text:
        'The handout puts the aspect a at (2, 2). It must be d = 1/tan(θ_fovy/2), like (1, 1) = d/a. With a ' +
        'there, the vertical scale no longer matches the field of view: the image is stretched.',
      action: 'Use the handout’s matrix',
      show: () => typed(handoutPerspective(store.doc.peek().projection.perspective)),
    },
    {
      title: '2 · The orthographic (1, 1) is 2/(r − l), not 2n/(r − l)',
      text:
        '2n/(r − l) belongs to the perspective frustum. In an orthographic box it makes the x scale depend on n: ' +
        'with n ≠ 1 the image is squashed or stretched sideways.',
      action: 'Use the handout’s matrix',
      show: () => typed(handoutOrthographic(store.doc.peek().projection.orthographic)),
    },
    {
      title: '3 · M p is a 4-vector of sums, not a 4 × 4 array',
      text:
        'The handout writes M p as an array of the terms a_ij p_j. Each coordinate is the sum of one row of those ' +
        'terms; here is the array for the probed vertex, with each row’s sum:',
      action: 'Show the array for the probe',
      show: (out) => {
        const p = store.pipeline.peek();
        const v = vertexOf(store.model.peek(), store.doc.peek().probe);
        const arr = handoutProductArray(p.worldFromObject, v);
        out.replaceChildren(
          h(
            'table',
            { class: 'mistake-array' },
            ...arr.map((row) =>
              h(
                'tr',
                {},
                ...row.map((x) => h('td', {}, formatNumber(x))),
                h('td', { class: 'sum' }, `Σ = ${formatNumber(row.reduce((a, b) => a + b, 0))}`),
              ),
            ),
          ),
          h('p', { class: 'note' }, 'The sums are M p (x_world, y_world, z_world, 1), as in the probe table.'),
        );
      },
    },
    {
      title: '4 · The viewport maps NDC, not clip coordinates',
      text:
        'The handout says the viewport transformation starts from clip space. It starts from NDC, after the ' +
        'division by w. Applied to clip coordinates, a point lands in the wrong place, off by the factor w:',
      action: 'Where would the probe land?',
      show: (out) => {
        const t = store.probe.peek();
        if (!t.screen)
          return setText(out, 'The probed vertex is behind the eye (w ≤ 0): it lands nowhere. Probe another vertex.');
        const [x, y] = viewportOfClip(store.pipeline.peek().screenFromNdc, t.clip);
        setText(
          out,
          `From NDC (right): (${formatNumber(t.screen[0], 2)}, ${formatNumber(t.screen[1], 2)}) px. From clip ` +
            `coordinates (wrong): (${formatNumber(x, 2)}, ${formatNumber(y, 2)}) px, with w = ${formatNumber(t.clip[3])}.`,
        );
      },
    },
    {
      title: '5 · θ_fovy is the full vertical angle',
      text:
        'θ_fovy is the angle between the frustum’s top and bottom planes; half of it lies above the view axis, so ' +
        'd = 1/tan(θ_fovy/2). Reading θ_fovy as the half angle uses tan(θ_fovy) and opens the frustum to twice the ' +
        'angle: everything looks smaller.',
      action: 'Use the half-angle matrix',
      show: () => typed(halfAnglePerspective(store.doc.peek().projection.perspective)),
    },
  ];
  const items = mistakes.map((m, i) => {
    const out = h('div', { class: 'mistake-out', 'aria-live': 'polite' });
    const button = h('button', { type: 'button', 'data-mistake': i + 1 }, m.action);
    button.addEventListener('click', () => {
      m.show(out);
      if (!out.textContent)
        setText(out, 'Shown in the views and the matrices. Undo (Ctrl+Z) brings the right one back.');
    });
    return h('li', { 'data-mistake': i + 1 }, h('h3', {}, m.title), h('p', {}, m.text), button, out);
  });
  // Numbers shown for a demo go stale when the scene changes: clear them.
  panelEffect(() => {
    void store.doc.value;
    for (const li of items) li.querySelector('.mistake-out')!.replaceChildren();
  });
  return h(
    'details',
    { class: 'mistakes' },
    h('summary', {}, 'Common mistakes: where the handout is wrong'),
    h('ol', {}, ...items),
  );
}
