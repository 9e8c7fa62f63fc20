/**
 * The modeling stage's steps, M_object→world = S₁ · S₂ · … · Sₖ, as a list
 * in written order (the last step acts on the point first). Each step has
 * its fields, a switch, and buttons to move, duplicate and remove it; a step
 * is moved by dragging its grip (mouse, pen or touch) or by Alt+↑ / Alt+↓.
 * The step that has focus is the one the world view's handle edits
 * (store.steps.selected; Escape on the step lets it go). Every change is one undo step.
 */
import { computed, type ReadonlySignal } from '@preact/signals-core';
import { MAX_STEPS, isOn, type ModelingStep, type StepKind } from '../../core/pipeline/modeling';
import {
  STEP_PRESETS,
  eulerOrderOfSteps,
  identityStep,
  mergeRotations,
  moveStep,
  stepSymbol,
  withStep,
} from '../../core/pipeline/stepReadings';
import { panelEffect } from '../../state/deferred';
import type { DocumentState } from '../../state/document';
import type { Store } from '../../state/store';
import { h, setAttr, setFlag, setText } from '../dom';
import { formatNumber } from '../format';
import { stepFields } from './stepFields';
import { dragStep } from './stepDrag';
import './modelingSteps.css';
import { createStepsPlayer } from './stepsPlayer';

type Steps = readonly ModelingStep[];
const stepsOf = (d: DocumentState): Steps => d.modeling.steps;

const KIND_WORD: Record<StepKind, string> = {
  translate: 'translate',
  rotate: 'rotate',
  scale: 'scale',
  matrix: 'typed matrix',
};

const vec = (v: readonly number[]) => `(${v.map((x) => formatNumber(x, 3)).join(', ')})`;

/** A step in words, as a screen reader says it: "S₂: rotate by −30° about y". */
export function describeStep(s: ModelingStep, i: number): string {
  const off = isOn(s) ? '' : ' (off)';
  switch (s.kind) {
    case 'translate':
      return `${stepSymbol(i)}: translate by ${vec(s.by)}${off}`;
    case 'scale':
      return `${stepSymbol(i)}: scale by ${vec(s.by)}${off}`;
    case 'rotate':
      return `${stepSymbol(i)}: rotate by ${formatNumber(s.deg, 2)}° about ${typeof s.axis === 'string' ? s.axis : vec(s.axis)}${off}`;
    case 'matrix':
      return `${stepSymbol(i)}: a typed matrix${off}`;
  }
}

/** What decides a step's fields: its kind and, for a rotation, whether its axis is typed. Equal shapes keep their fields. */
const shapeOf = (steps: Steps) =>
  steps.map((s) => (s.kind === 'rotate' ? `r${typeof s.axis === 'string' ? 'a' : 'v'}` : s.kind)).join(',');

/** The button of a step's row or of the list: its text, its spoken label, what it does. */
function stepButton(text: string, label: string, onClick: () => void, cls = ''): HTMLButtonElement {
  const b = h('button', { type: 'button', class: `step-button ${cls}`, 'aria-label': label, title: label }, text);
  b.addEventListener('click', onClick);
  return b;
}

/** What a step's row needs of its list: the store, the list and its live region, and the list's actions. */
interface StepsList {
  store: Store;
  list: HTMLElement;
  said: HTMLElement;
  setSteps(steps: Steps, preview?: boolean): { ok: boolean };
  move(from: number, to: number): void;
  select(i: number | null): void;
  rebuild(force?: boolean): void;
  /** The fields' effects, let go when the list is built again. */
  disposers(): (() => void)[];
  /** Where the focus goes when the last step is removed. */
  firstAdd(): HTMLElement;
}

/**
 * Step i of n as a row of the list: its symbol and kind, on or off, moved by
 * its grip, its buttons or Alt+arrow, copied, removed, and its fields.
 */
function stepItem(s: ModelingStep, i: number, n: number, c: StepsList): HTMLElement {
  const on = h('input', { type: 'checkbox', 'aria-label': `${stepSymbol(i)} on (in the product)` });
  on.checked = isOn(s);
  on.addEventListener('change', () => {
    const steps = stepsOf(c.store.doc.peek());
    const { on: _, ...rest } = steps[i]!;
    c.setSteps(withStep(steps, i, (on.checked ? rest : { ...rest, on: false }) as ModelingStep));
  });
  const grip = h('span', { class: 'step-grip', 'aria-hidden': 'true', title: 'Drag to move the step' }, '⠿');
  grip.addEventListener('pointerdown', (e) => dragStep(e, c.list, i, c.move));
  const head = h(
    'div',
    { class: 'step-head' },
    grip,
    h('span', { class: 'step-symbol' }, stepSymbol(i)),
    h('span', { class: 'step-kind' }, KIND_WORD[s.kind]),
    h('label', { class: 'check step-on' }, on, ' on'),
    h(
      'span',
      { class: 'step-buttons' },
      stepButton('↑', `Move ${stepSymbol(i)} up`, () => c.move(i, i - 1)),
      stepButton('↓', `Move ${stepSymbol(i)} down`, () => c.move(i, i + 1)),
      stepButton('Copy', `Copy ${stepSymbol(i)}`, () => {
        const steps = stepsOf(c.store.doc.peek());
        const copy = structuredClone(steps[i]!) as ModelingStep;
        if (c.setSteps([...steps.slice(0, i + 1), copy, ...steps.slice(i + 1)]).ok) {
          c.rebuild(true);
          c.select(i + 1);
          (c.list.children[i + 1] as HTMLElement | undefined)?.focus();
          setText(c.said, `${stepSymbol(i)} duplicated: the copy is ${stepSymbol(i + 1)} of ${steps.length + 1}.`);
        }
      }),
      stepButton('✕', `Remove ${stepSymbol(i)}`, () => {
        const steps = stepsOf(c.store.doc.peek());
        if (!c.setSteps(steps.filter((_, j) => j !== i)).ok) return;
        c.rebuild(true);
        c.select(null);
        const next = (c.list.children[Math.min(i, steps.length - 2)] as HTMLElement | undefined) ?? c.firstAdd();
        next.focus();
        setText(c.said, `${describeStep(steps[i]!, i)} removed; ${steps.length - 1} steps left.`);
      }),
    ),
  );
  const li = h(
    'li',
    {
      class: 'step',
      tabindex: 0,
      'data-kind': s.kind,
      'aria-label': describeStep(s, i),
      'aria-posinset': i + 1,
      'aria-setsize': n,
    },
    head,
    h('div', { class: 'step-fields' }, ...stepFields(c.store, s, i, c.disposers())),
  );
  li.addEventListener('focusin', () => c.select(i));
  li.addEventListener('keydown', (e) => {
    // Escape on the step itself lets it go: the world view's handle is no step's (all of T · R · S, when M has that form).
    if (e.key === 'Escape' && e.target === li) {
      c.select(null);
      setText(c.said, `No step chosen: the world view's handle moves the whole model.`);
      return;
    }
    if (!e.altKey || (e.key !== 'ArrowUp' && e.key !== 'ArrowDown')) return;
    e.preventDefault();
    c.move(i, e.key === 'ArrowUp' ? i - 1 : i + 1);
  });
  return li;
}

/** The list's elements that follow the steps: the rows' labels, and the notes under the list. */
interface StepNotes {
  list: HTMLElement;
  empty: HTMLElement;
  order: HTMLElement;
  merge: HTMLElement;
  presetExplain: HTMLElement;
  limit: HTMLElement;
  addButtons: HTMLElement[];
}

/**
 * As the steps change: the rows are built again when their shape changed,
 * each row's label and on-box follow its step, and the notes say when M is
 * I, which Euler order three rotations are, which lesson the steps are, and
 * when no step can be added.
 */
function showStepNotes(steps: ReadonlySignal<Steps>, ui: StepNotes, rebuild: () => void): void {
  const { list, empty, order, merge, presetExplain, limit, addButtons } = ui;
  panelEffect(() => {
    const s = steps.value;
    rebuild();
    // The labels follow the values (the fields follow them by themselves).
    [...list.children].forEach((el, i) => {
      const st = s[i];
      if (!st) return;
      setAttr(el, 'aria-label', describeStep(st, i));
      el.classList.toggle('is-off', !isOn(st));
      const box = el.querySelector<HTMLInputElement>('.step-on input');
      if (box) box.checked = isOn(st);
    });
    setText(
      empty,
      s.length === 0
        ? 'No steps: M_object→world = I, the identity. The model stays where its own coordinates put it.'
        : s.every((st) => !isOn(st))
          ? 'Every step is off: M_object→world = I, the identity.'
          : '',
    );
    setFlag(empty, 'hidden', empty.textContent === '');
    const euler = eulerOrderOfSteps(s);
    setText(
      order,
      euler
        ? `${stepSymbol(euler.first)}·${stepSymbol(euler.first + 1)}·${stepSymbol(euler.first + 2)} is three.js's ` +
            `Euler order '${euler.order}' (Object3D.rotation.order): written left to right, the last acts first.`
        : '',
    );
    setFlag(order, 'hidden', !euler);
    setFlag(merge, 'hidden', !euler);
    const lesson = STEP_PRESETS.find((p) => JSON.stringify(p.steps) === JSON.stringify(s));
    setText(presetExplain, lesson?.explain ?? '');
    setFlag(presetExplain, 'hidden', !lesson);
    for (const b of addButtons) setFlag(b, 'disabled', s.length >= MAX_STEPS);
    setFlag(limit, 'hidden', s.length < MAX_STEPS);
  });
}

export function createModelingSteps(store: Store): HTMLElement {
  const setSteps = (steps: Steps, preview = false) => store.setState({ modeling: { steps } }, { preview });
  const list = h('ol', {
    class: 'step-list',
    'aria-label': 'Steps of M_object→world, in written order: the last step acts on the point first',
  });
  const said = h('p', { class: 'visually-hidden', 'aria-live': 'polite' });
  const empty = h('p', { class: 'note step-empty' });
  const order = h('p', { class: 'note step-order' });
  const limit = h('p', { class: 'note', hidden: true }, `At most ${MAX_STEPS} steps: remove one to add another.`);
  let disposers: (() => void)[] = [];
  let shape = '';

  /** Move step `from` to `to`, say so, and keep the focus on it. */
  const move = (from: number, to: number) => {
    const steps = stepsOf(store.doc.peek());
    if (to < 0 || to >= steps.length || from === to) return;
    const r = setSteps(moveStep(steps, from, to));
    if (!r.ok) return;
    rebuild(true);
    select(to);
    (list.children[to] as HTMLElement | undefined)?.focus();
    setText(
      said,
      `${describeStep(steps[from]!, to).replace(/^S\S+: /, '')} moved ${to < from ? 'up' : 'down'}: now ` +
        `${stepSymbol(to)} of ${steps.length}.`,
    );
  };
  const select = (i: number | null) => {
    if (store.steps.peek().selected !== i) store.steps.value = { ...store.steps.peek(), selected: i };
  };

  const rows: StepsList = {
    store,
    list,
    said,
    setSteps,
    move,
    select,
    rebuild: (force) => rebuild(force),
    disposers: () => disposers,
    firstAdd: () => addButtons[0]!,
  };
  const item = (s: ModelingStep, i: number, n: number) => stepItem(s, i, n, rows);

  /** Build the items again when the steps' shape changed (`force`: whatever it is, as after a move). */
  const rebuild = (force = false) => {
    const steps = stepsOf(store.doc.peek());
    const next = shapeOf(steps);
    if (!force && next === shape) return;
    shape = next;
    for (const d of disposers) d();
    disposers = [];
    list.replaceChildren(...steps.map((s, i) => item(s, i, steps.length)));
  };

  const add = (kind: StepKind) => {
    const steps = stepsOf(store.doc.peek());
    const sel = store.steps.peek().selected;
    const at = sel !== null && sel < steps.length ? sel + 1 : steps.length;
    if (!setSteps([...steps.slice(0, at), identityStep(kind), ...steps.slice(at)]).ok) return;
    rebuild(true);
    select(at);
    (list.children[at] as HTMLElement | undefined)?.focus();
    setText(
      said,
      `A ${KIND_WORD[kind]} step added as ${stepSymbol(at)} of ${steps.length + 1}; it does nothing until its fields are changed.`,
    );
  };
  const addButtons = (['translate', 'rotate', 'scale', 'matrix'] as const).map((k) =>
    stepButton(`+ ${KIND_WORD[k]}`, `Add a ${KIND_WORD[k]} step`, () => add(k), 'step-add'),
  );

  // Lessons in one choice, and the way out of gimbal lock: three rotations made one turn about an axis.
  const preset = h(
    'select',
    { id: 'steps-preset', 'aria-label': 'Start from a lesson’s steps' },
    h('option', { value: '' }, 'Start from a lesson…'),
    ...STEP_PRESETS.map((p) => h('option', { value: p.id }, p.title)),
  );
  const presetExplain = h('p', { class: 'note steps-preset-explain', 'aria-live': 'polite', hidden: true });
  preset.addEventListener('change', () => {
    const p = STEP_PRESETS.find((q) => q.id === preset.value);
    preset.value = '';
    if (!p || !setSteps(p.steps).ok) return;
    rebuild(true);
    select(null);
    setText(said, `${p.title}: ${p.steps.length} steps.`);
  });
  const merge = stepButton(
    'Make the three rotations one',
    'Make the three rotations one turn about an axis (the same M)',
    () => {
      const s = stepsOf(store.doc.peek());
      const run = eulerOrderOfSteps(s);
      if (!run || !setSteps(mergeRotations(s, run.first)).ok) return;
      rebuild(true);
      select(run.first);
      (list.children[run.first] as HTMLElement | undefined)?.focus();
      setText(said, `${stepSymbol(run.first)} is now one turn about an axis; M is the same.`);
    },
    'steps-merge',
  );

  showStepNotes(
    computed(() => stepsOf(store.doc.value)),
    { list, empty, order, merge, presetExplain, limit, addButtons },
    rebuild,
  );
  panelEffect(() => {
    const sel = store.steps.value.selected;
    for (const [i, el] of [...list.children].entries()) el.classList.toggle('is-selected', i === sel);
  });

  return h(
    'div',
    { class: 'modeling-steps' },
    h(
      'p',
      { class: 'note' },
      'M_object→world = S₁ · S₂ · … · Sₖ, in the order code calls them: the last step acts on the point first.',
    ),
    list,
    empty,
    h('div', { class: 'step-adds', role: 'group', 'aria-label': 'Add a step' }, ...addButtons),
    limit,
    order,
    merge,
    h('label', { class: 'select' }, preset),
    presetExplain,
    createStepsPlayer(store),
    said,
  );
}
