/**
 * The worked arithmetic of the probed vertex: each stage's product written
 * out row by row with the actual numbers, the division by w, the viewport.
 */
import { panelEffect } from '../../state/deferred';
import { vertexOf } from '../../core/models/models';
import { workedSteps, type WorkedStep } from '../../core/pipeline/worked';
import type { Store } from '../../state/store';
import { h, patchChildren } from '../dom';
import { formatNumber } from '../format';
import { stepSymbol } from '../../core/pipeline/stepReadings';
import { cardFilledLater } from './sight';

/** A number inside a sum: negative values in parentheses, as on paper. */
const term = (v: number) => (v < 0 ? `(${formatNumber(v)})` : formatNumber(v));

/** One step of the worked arithmetic as a list item (the panel lists them all; practice shows them one hint at a time). */
export function renderStep(s: WorkedStep, n: number): HTMLElement {
  if (s.kind === 'behind-eye') {
    return h(
      'li',
      { 'data-step': 'division' },
      h('h3', {}, `${n} · Perspective division`),
      h(
        'p',
        { class: 'behind' },
        `w_clip = ${formatNumber(s.w)} ≤ 0: the point is behind the eye. It is clipped away before any division, so ` +
          `it has no NDC and no pixel.`,
      ),
    );
  }
  if (s.kind === 'division') {
    return h(
      'li',
      { 'data-step': 'division' },
      h('h3', {}, `${n} · Perspective division: divide by w = ${formatNumber(s.w)}`),
      ...s.rows.map((r) =>
        h(
          'p',
          { class: 'sum', 'data-out': r.name },
          `${r.name} = ${term(r.numerator)} / ${term(s.w)} = `,
          h('b', {}, formatNumber(r.result)),
        ),
      ),
    );
  }
  if (s.kind === 'shader') {
    return h(
      'li',
      { 'data-step': 'shader' },
      h(
        'h3',
        {},
        `${n} · Your vertex shader: position = (${s.input
          .slice(0, 3)
          .map((v) => formatNumber(v))
          .join(', ')})`,
      ),
      h(
        'p',
        { class: 'note' },
        'Your shader, not the product of the three matrices, gives the clip coordinates; the GPU takes them from here on.',
      ),
      h(
        'p',
        { class: 'sum', 'data-out': 'gl_Position' },
        'gl_Position = ',
        h('b', {}, `(${s.clip.map((v) => formatNumber(v)).join(', ')})`),
      ),
    );
  }
  const titles = { modeling: 'Modeling', viewing: 'Viewing', projection: 'Projection', viewport: 'Viewport' } as const;
  const vec = (v: readonly number[]) => `(${v.map((x) => formatNumber(x)).join(', ')})`;
  return h(
    'li',
    { 'data-step': s.stage },
    h('h3', {}, `${n} · ${titles[s.stage]}: ${s.symbol} · ${vec(s.input)}`),
    s.through
      ? h(
          'ol',
          { class: 'through-steps', 'aria-label': 'The point through the steps of M, the last step first' },
          ...s.through.map((t) =>
            h(
              'li',
              { 'data-symbol': t.symbol },
              `${t.symbol} = `,
              h('b', {}, vec(t.point)),
              t.step === null ? '' : ` (after ${stepSymbol(t.step)})`,
            ),
          ),
        )
      : null,
    s.stack
      ? h(
          'ol',
          {
            class: 'through-stack',
            'aria-label': 'The point through the stack: its part’s frame, its parents’, the world',
          },
          ...s.stack.map((t, k) =>
            h(
              'li',
              { 'data-frame': t.frame },
              k === 0
                ? `in ${t.frame}’s own frame: `
                : `in ${t.frame === 'world' ? 'the world' : `${t.frame}’s frame`}: `,
              h('b', {}, vec(t.point)),
            ),
          ),
        )
      : null,
    ...s.rows
      .filter((r) => !(s.stage === 'viewport' && r.name === 'w'))
      .map((r) =>
        h(
          'p',
          { class: 'sum', 'data-out': r.name },
          `${r.name} = ${r.terms.map((t) => `${term(t.coefficient)}·${term(t.value)}`).join(' + ')} = `,
          h('b', {}, formatNumber(r.result)),
        ),
      ),
  );
}

/**
 * The worked arithmetic's card: its summary at once, the steps when the card is needed (sight.ts: it lies far
 * below the fold on a laptop).
 */
export function createWorkedArithmetic(store: Store): HTMLElement {
  const shell = h(
    'details',
    { class: 'worked', open: true },
    h('summary', {}, 'Worked arithmetic for the probed vertex'),
  );
  return cardFilledLater(shell, (details) => {
    const list = h('ol', { class: 'worked-steps' });
    details.append(
      h('p', { class: 'note' }, 'Each coordinate is a row of the matrix times the point: a sum of four products.'),
      list,
    );
    // (Worked out in the run, not in a `computed`: an effect's computed is worked out in the edit itself, to tell
    // whether the effect must run, even while the card is out of sight.)
    panelEffect(() => {
      const i = store.doc.value.probe,
        given = store.shaderClip.value;
      const s = workedSteps(
        store.pipeline.value,
        vertexOf(store.model.value, i),
        given ? given.subarray(4 * i, 4 * i + 4) : null,
        store.doc.value.modeling.steps,
        store.doc.value,
      );
      patchChildren(
        list,
        s.map((step, i) => renderStep(step, i + 1)),
      );
    });
  });
}
