/**
 * Practice without a link: a folded card of the panel where a student (or a
 * teacher making a link to hand out) chooses the kinds of exercise, how many,
 * the level and the seed, and starts the set or copies its link. Starting
 * opens the set's `#practice=` fragment, as following the link does.
 */
import { LEVELS, PRACTICE_MODELS, type Level, type PracticeModel } from '../../core/practice/scene';
import { MAX_SEED, MAX_SET, encodePractice, type PracticeSet } from '../../core/practice/set';
import { PRACTICE_KINDS, type PracticeKind } from '../../core/practice/exercise';
import { MODEL_TITLES, type ModelId } from '../../core/models/models';
import { h, setText } from '../dom';
import { parseNumber } from '../parse';
import { copyText } from '../clipboard';

const KIND_TEXT: Record<PracticeKind, string> = {
  compute: 'compute a vertex’s coordinates',
  pixel: 'click where a vertex lands',
  clipped: 'kept or clipped, and by which plane',
  depth: 'a vertex’s window depth',
  matrix: 'which matrix made the picture',
  repair: 'find and fix a wrong matrix cell',
  setup: 'set the scene up to meet a goal',
  shader: 'fix a vertex shader with one line wrong',
  'after-step': 'where a vertex is after the last steps of M',
  order: 'which order of the steps made the picture',
  stack: 'where a child part’s vertex is in the world, through its parents',
};
const LEVEL_TEXT: Record<Level, string> = {
  1: '1 · one stage, round numbers',
  2: '2 · the whole chain, round numbers',
  3: '3 · asymmetric frustum or box, several APIs',
  4: '4 · as 3, with Vulkan’s y flip or reversed Z',
};

/** A whole number in [lo, hi] from a field, or the message to show beside it. */
function wholeIn(text: string, lo: number, hi: number): { value: number } | { message: string } {
  const p = parseNumber(text);
  if (!p.ok) return { message: p.message };
  if (!Number.isInteger(p.value) || p.value < lo || p.value > hi)
    return { message: `Type a whole number from ${lo} to ${hi}.` };
  return { value: p.value };
}

/** `shownModel()` is the model the views show: a set may be made on it (the student's own file, say) instead of the seed's models. */
/** `madeHere(value)` hears the set's `#practice=` value just before it starts (a set made here adapts to the student's mistakes). */
export function createPracticeLauncher(
  shownModel: () => ModelId,
  madeHere: (value: string) => void = () => {},
  randomSeed: () => number = () => Math.floor(Math.random() * 1e6),
): HTMLElement {
  const boxes = PRACTICE_KINDS.map((k) => h('input', { type: 'checkbox', value: k, checked: true }));
  const kinds = h(
    'fieldset',
    { class: 'practice-kinds' },
    h('legend', {}, 'Kinds of exercise'),
    ...PRACTICE_KINDS.map((k, i) => h('label', { class: 'check' }, boxes[i]!, ` ${KIND_TEXT[k]}`)),
  );
  const field = (id: string, label: string, value: string) => {
    const input = h('input', {
      type: 'text',
      inputmode: 'numeric',
      id,
      value,
      autocomplete: 'off',
      spellcheck: 'false',
      'aria-describedby': `${id}-msg`,
    });
    const msg = h('span', { class: 'field-msg', id: `${id}-msg`, role: 'status' });
    return { input, msg, row: h('label', { class: 'practice-launch-field' }, h('span', {}, label), input, msg) };
  };
  const count = field('practice-count', 'How many', '5');
  const seed = field('practice-seed', 'Seed (the same seed, the same questions)', String(randomSeed()));
  const level = h(
    'select',
    { id: 'practice-level', 'aria-label': 'Level' },
    ...LEVELS.map((l) => h('option', { value: String(l), selected: l === 2 }, LEVEL_TEXT[l])),
  );
  const kindsMsg = h('p', { class: 'field-msg', role: 'status' });
  const onShown = h('input', {
    type: 'checkbox',
    id: 'practice-on-shown',
    'aria-describedby': 'practice-on-shown-msg',
  });
  const onShownMsg = h('span', { class: 'field-msg', id: 'practice-on-shown-msg', role: 'status' });
  const onShownRow = h(
    'label',
    { class: 'check practice-on-shown' },
    onShown,
    ' On the model shown now (your own file, say; its vertex numbers are the file’s)',
    onShownMsg,
  );
  onShown.addEventListener('change', () => setText(onShownMsg, ''));
  const start = h('button', { type: 'submit', class: 'practice-start' }, 'Start');
  const copy = h('button', { type: 'button' }, 'Copy link');
  const status = h('p', { class: 'copy-status', role: 'status' });

  /** A field's whole number, its message shown beside it (or cleared). */
  const check = (f: typeof count, lo: number, hi: number) => {
    const r = wholeIn(f.input.value, lo, hi);
    setText(f.msg, 'message' in r ? r.message : '');
    f.input.toggleAttribute('aria-invalid', 'message' in r);
    return r;
  };
  const ranges = [
    [count, 1, MAX_SET],
    [seed, 0, MAX_SEED],
  ] as const;
  // A field that says what is wrong says so until it is right again, as it is typed.
  for (const [f, lo, hi] of ranges) f.input.addEventListener('input', () => f.msg.textContent && check(f, lo, hi));
  boxes.forEach((b) => {
    b.addEventListener('change', () => kindsMsg.textContent && b.checked && setText(kindsMsg, ''));
  });
  /** The set chosen, or null when a field says what is wrong. */
  const chosen = (): PracticeSet | null => {
    const ks = boxes.filter((b) => b.checked).map((b) => b.value as PracticeKind);
    setText(kindsMsg, ks.length ? '' : 'Choose at least one kind.');
    const [c, s] = ranges.map(([f, lo, hi]) => check(f, lo, hi));
    const shown = shownModel();
    const usable = (PRACTICE_MODELS as readonly string[]).includes(shown);
    setText(
      onShownMsg,
      onShown.checked && !usable ? ` ${MODEL_TITLES[shown]} is too large to practise on: choose another model.` : '',
    );
    if (!ks.length || 'message' in c! || 'message' in s! || (onShown.checked && !usable)) return null;
    return {
      kinds: ks,
      count: c!.value,
      level: Number(level.value) as Level,
      seed: s!.value,
      ...(onShown.checked ? { model: shown as PracticeModel } : {}),
    };
  };
  const fragment = (set: PracticeSet) => `#practice=${encodePractice(set)}`;
  const form = h(
    'form',
    { class: 'practice-launch-form', novalidate: true },
    kinds,
    kindsMsg,
    count.row,
    h('label', { class: 'practice-launch-field' }, h('span', {}, 'Level'), level),
    seed.row,
    onShownRow,
    h('div', { class: 'practice-buttons' }, start, copy),
    status,
  );
  form.addEventListener('submit', (e) => {
    e.preventDefault();
    const set = chosen();
    if (!set) return;
    madeHere(encodePractice(set));
    location.hash = fragment(set);
  });
  copy.addEventListener('click', async () => {
    const set = chosen();
    if (!set) return;
    const url = `${location.origin}${location.pathname}${fragment(set)}`;
    await copyText(
      url,
      status,
      'Link copied: every student who opens it gets the same questions.',
      `Copy this link: ${url}`,
    );
  });
  return h('details', { class: 'practice-launch card' }, h('summary', {}, 'Practise: check yourself'), form);
}
