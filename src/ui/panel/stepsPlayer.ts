/**
 * See the modeling steps: the world view draws the model after each partial
 * product, in one of the two readings of M = S₁ · … · Sₖ, and plays (or a
 * slider scrubs) the model through them. Session state only (store.steps):
 * never in a link, never an undo step. The animation runs only while it
 * plays, one frame request at a time, and stops at its end.
 */
import { isOn } from '../../core/pipeline/modeling';
import { stepSymbol, type StepReading } from '../../core/pipeline/stepReadings';
import { panelEffect } from '../../state/deferred';
import type { Store } from '../../state/store';
import { h, setFlag, setText, setValue } from '../dom';

/** Seconds the animation spends on each step. */
const SECONDS_PER_STEP = 0.9;

const READINGS: Record<StepReading, { label: string; explain: string }> = {
  world: {
    label: 'right to left: about the world’s fixed axes',
    explain:
      'Read right to left, each step acts on the point about the world’s fixed axes: Sₖ first, then Sₖ₋₁, … , S₁ last.',
  },
  object: {
    label: 'left to right: in the object’s own moving axes',
    explain:
      'Read left to right, each step moves the object’s own axes, and the next step acts in the axes so moved: S₁ ' +
      'first, then S₂ in its frame, …',
  },
};

export function createStepsPlayer(store: Store): HTMLElement {
  const set = (patch: Partial<ReturnType<typeof store.steps.peek>>) => {
    store.steps.value = { ...store.steps.peek(), ...patch };
  };
  const count = () => store.doc.peek().modeling.steps.filter(isOn).length;

  const shown = h('input', { type: 'checkbox', id: 'steps-shown' });
  shown.addEventListener('change', () => {
    stop();
    set({ shown: shown.checked, at: shown.checked ? store.steps.peek().at : null });
  });
  const radios = (Object.keys(READINGS) as StepReading[]).map((k) => {
    const r = h('input', { type: 'radio', name: 'steps-reading', value: k, id: `steps-reading-${k}` });
    r.addEventListener('change', () => r.checked && set({ reading: k }));
    return { k, r, el: h('label', { for: `steps-reading-${k}`, class: 'radio' }, r, ` ${READINGS[k].label}`) };
  });
  const explain = h('p', { class: 'note steps-explain' });
  const slider = h('input', {
    type: 'range',
    id: 'steps-time',
    min: 0,
    max: 1,
    step: 0.01,
    value: 0,
    'aria-label': 'How far through the steps',
    class: 'param-slider',
  });
  slider.addEventListener('input', () => {
    stop();
    set({ at: Number(slider.value) });
  });
  const play = h('button', { type: 'button', class: 'steps-play' }, 'Play the steps');
  const where = h('p', { class: 'note steps-where', 'aria-live': 'polite' });

  let frame = 0;
  const stop = () => {
    if (frame) cancelAnimationFrame(frame);
    frame = 0;
    setText(play, 'Play the steps');
  };
  play.addEventListener('click', () => {
    if (frame) return stop();
    const k = count();
    if (k === 0) return;
    set({ shown: true });
    const reduced = matchMedia('(prefers-reduced-motion: reduce)').matches;
    const start = performance.now();
    setText(play, 'Stop');
    const tick = (now: number) => {
      const t = (now - start) / 1000 / SECONDS_PER_STEP;
      // With reduced motion, whole steps only: the model jumps from one partial product to the next.
      const u = Math.min(k, reduced ? Math.floor(t) : t);
      set({ at: u });
      if (u >= k) {
        frame = 0;
        setText(play, 'Play the steps');
        return;
      }
      frame = requestAnimationFrame(tick);
    };
    frame = requestAnimationFrame(tick);
  });

  panelEffect(() => {
    const v = store.steps.value;
    const steps = store.doc.value.modeling.steps;
    const on = steps.map((s, i) => (isOn(s) ? i : -1)).filter((i) => i >= 0);
    const k = on.length;
    shown.checked = v.shown;
    for (const { k: reading, r } of radios) r.checked = v.reading === reading;
    setText(explain, READINGS[v.reading].explain);
    slider.max = String(Math.max(1, k));
    setValue(slider, String(v.at ?? k));
    for (const el of [slider, play]) setFlag(el, 'disabled', k === 0);
    if (v.at === null || k === 0) {
      setText(where, '');
      return;
    }
    // Which steps are done at time u, in the reading's order.
    const order = v.reading === 'world' ? [...on].reverse() : on;
    const n = Math.floor(v.at);
    const f = v.at - n;
    const done = order.slice(0, n).map(stepSymbol);
    const next = n < k && f > 0 ? `, ${stepSymbol(order[n]!)} ${Math.round(f * 100)} % of the way` : '';
    setText(
      where,
      n >= k
        ? `All ${k} steps done: the model is at M_object→world.`
        : `${done.length ? `${done.join(', ')} done` : 'No step done yet'}${next}.`,
    );
  });

  return h(
    'fieldset',
    { class: 'param-group steps-player' },
    h('legend', {}, 'See the steps in the world view'),
    h('label', { class: 'check' }, shown, ' the model after each step (faint, named by its product)'),
    h('div', { class: 'radios', role: 'radiogroup', 'aria-label': 'Read the product' }, ...radios.map((r) => r.el)),
    explain,
    h('div', { class: 'steps-time' }, play, slider),
    where,
  );
}
