/**
 * The scene's parts, in the modeling stage above the steps: the tree, each
 * part under its parent, and the part in hand's name and parent. A part is
 * chosen to edit its steps (the steps card and the world view's handles are
 * then its own); a child or a sibling is added, a part renamed, moved under
 * another parent (an earlier part: a parent comes before its children), or
 * removed with everything under it after a confirmation. A scene of parts
 * from the model menu has its lesson said here. Every change is one undo step.
 */
import { MODEL_TITLES } from '../../core/models/models';
import { MAX_PART_NAME, MAX_PARTS, type Part } from '../../core/parts/parts';
import { chainOf, freshName, subtreeOf, treeOrder, withoutSubtree } from '../../core/parts/tree';
import { panelEffect } from '../../state/deferred';
import type { DocumentState } from '../../state/document';
import { loadPartsSupport } from '../../state/partModels';
import type { Store } from '../../state/store';
import { h, setFlag, setText, setValue } from '../dom';
import './modelingParts.css';

type Parts = DocumentState['parts'];

/** A new part's own steps: beside its parent, at half its size (a part the same size would hide in it). */
const NEW_STEPS: Part['modeling']['steps'] = [
  { kind: 'translate', by: [2, 0, 0] },
  { kind: 'scale', by: [0.5, 0.5, 0.5] },
];

/** The tree's rows: each part under its parent, the part in hand pressed, each a button that chooses it. */
function treeItems(parts: Parts, part: number): HTMLElement[] {
  return treeOrder(parts).map(({ index, depth }) => {
    const p = parts[index]!;
    const pick = h(
      'button',
      {
        type: 'button',
        class: 'part-pick',
        'aria-pressed': String(index === part),
      },
      h('span', { class: 'part-name' }, p.name),
      ' ',
      h('span', { class: 'part-model' }, MODEL_TITLES[p.model]),
      h(
        'span',
        { class: 'visually-hidden' },
        `, ${p.parent === null ? 'in the world' : `in ${parts[p.parent]!.name}’s frame`}`,
      ),
    );
    // (Set through the CSSOM: the page's Content-Security-Policy refuses style attributes.)
    pick.style.setProperty('--depth', String(depth));
    pick.dataset.part = String(index);
    return h('li', {}, pick);
  });
}

/** The card's elements that follow the scene's parts. */
interface PartsView {
  list: HTMLElement;
  name: HTMLInputElement;
  parent: HTMLSelectElement;
  addChild: HTMLButtonElement;
  addSibling: HTMLButtonElement;
  remove: HTMLButtonElement;
  full: HTMLElement;
  stack: HTMLElement;
  aloneRow: HTMLElement;
  lesson: HTMLElement;
}

/**
 * As the parts change: the tree (made anew only when it reads otherwise),
 * the part in hand's name and parent, which buttons may act, the stack's
 * product, and the lesson of a scene from the model menu, once its chunk has
 * come.
 */
function followParts(store: Store, ui: PartsView): void {
  const { list, name, parent, addChild, addSibling, remove, full, stack, aloneRow, lesson } = ui;
  // A scene of parts from the model menu: its lesson, once its chunk has come.
  let presets: Awaited<ReturnType<typeof loadPartsSupport>>['PART_PRESETS'] | null = null;
  const sameTree = (a: readonly Part[], b: Parts) =>
    a.length === b.length && a.every((p, i) => p.name === b[i]!.name && p.parent === b[i]!.parent);

  let listed = '';
  panelEffect(() => {
    const d = store.doc.value;
    const { parts, part } = d;
    const inHand = parts[part]!;
    // The tree: each part under its parent, the part in hand pressed (made anew only when it reads otherwise).
    const shown = JSON.stringify([parts.map((p) => [p.name, p.model, p.parent]), part]);
    if (shown !== listed) {
      listed = shown;
      list.replaceChildren(...treeItems(parts, part));
    }
    if (document.activeElement !== name) setValue(name, inHand.name);
    // A parent is an earlier part (never one under this one: those all come later).
    parent.replaceChildren(
      h('option', { value: '' }, 'none: in the world'),
      ...parts.slice(0, part).map((p, i) => h('option', { value: String(i) }, p.name)),
    );
    setValue(parent, inHand.parent === null ? '' : String(inHand.parent));
    const room = parts.length < MAX_PARTS;
    setFlag(addChild, 'disabled', !room);
    setFlag(addSibling, 'disabled', !room);
    setFlag(full, 'hidden', room);
    // (The last part standing is the scene: it stays.)
    setFlag(remove, 'disabled', subtreeOf(parts, part).length === parts.length);
    addChild.title = `Add a part under ${inHand.name}`;
    addSibling.title = `Add a part beside ${inHand.name}`;
    remove.title = `Remove ${inHand.name} and what is under it`;
    const chain = chainOf(parts, part).map((i) => parts[i]!.name);
    setText(
      stack,
      parts.length === 1
        ? 'One part: its M_object→world is its steps’ product. Add a part under it to build a stack.'
        : `M_object→world of ${inHand.name} = ${chain.map((n) => `M_${n}`).join(' · ')}: its parents’ steps, then its own (below).`,
    );
    setFlag(aloneRow, 'hidden', inHand.parent === null);
    const match = presets?.find((q) => sameTree(q.parts, parts));
    setText(lesson, match?.explanation ?? '');
    setFlag(lesson, 'hidden', !match);
    if (parts.length > 1 && !presets)
      void loadPartsSupport().then((m) => {
        presets = m.PART_PRESETS;
        // (Said once it has come: the tree is the same, or has been said anew.)
        const now = store.doc.peek().parts;
        const found = presets.find((q) => sameTree(q.parts, now));
        setText(lesson, found?.explanation ?? '');
        setFlag(lesson, 'hidden', !found);
      });
  });
}

export function createModelingParts(store: Store): HTMLElement {
  const said = h('p', { class: 'visually-hidden', 'aria-live': 'polite' });
  const lesson = h('p', { class: 'note parts-lesson', hidden: true });
  const list = h('ol', {
    class: 'part-list',
    'aria-label': 'The scene’s parts, each under its parent: choose one to edit its steps',
  });
  const name = h('input', { type: 'text', id: 'part-name', maxlength: MAX_PART_NAME + 10, autocomplete: 'off' });
  const nameError = h('p', { class: 'field-error', id: 'part-name-error', role: 'alert', hidden: true });
  name.setAttribute('aria-describedby', 'part-name-error');
  const parent = h('select', { id: 'part-parent' });
  const addChild = h('button', { type: 'button' }, '+ child');
  const addSibling = h('button', { type: 'button' }, '+ sibling');
  const remove = h('button', { type: 'button' }, 'Remove…');
  const confirmText = h('span', { id: 'part-confirm-text' });
  const confirmYes = h('button', { type: 'button', class: 'danger' }, 'Remove');
  const confirmNo = h('button', { type: 'button' }, 'Keep');
  const confirm = h(
    'p',
    { class: 'part-confirm', role: 'alertdialog', 'aria-labelledby': 'part-confirm-text', hidden: true },
    confirmText,
    confirmYes,
    confirmNo,
  );
  const full = h('p', { class: 'note', hidden: true }, `At most ${MAX_PARTS} parts: remove one to add another.`);
  const stack = h('p', { class: 'note parts-stack' });
  // Its M alone against its M with its parents: the part placed by its own steps as if the world were its parent.
  const alone = h('input', { type: 'checkbox', id: 'part-alone' });
  const aloneRow = h(
    'label',
    { class: 'check part-alone' },
    alone,
    ' Show its own steps alone too: where M_own would put it without its parents',
  );
  alone.addEventListener('change', () => (store.steps.value = { ...store.steps.peek(), alone: alone.checked }));
  panelEffect(() => {
    alone.checked = store.steps.value.alone === true;
  });

  // One listener for the tree's buttons, which are made anew as the tree changes.
  list.addEventListener('click', (e) => {
    const pick = (e.target as HTMLElement).closest<HTMLElement>('.part-pick');
    if (pick?.dataset.part) choose(Number(pick.dataset.part));
  });
  const doc = () => store.doc.peek();
  const setParts = (parts: Parts, part: number) => store.setState({ parts, part });
  const choose = (i: number) => {
    if (i !== doc().part) store.setState({ part: i });
  };
  const named = (i: number) => doc().parts[i]?.name ?? `part ${i + 1}`;

  const add = (under: number | null) => {
    const d = doc();
    const part: Part = { name: freshName(d.parts), model: 'cube', parent: under, modeling: { steps: NEW_STEPS } };
    if (!setParts([...d.parts, part] as Parts, d.parts.length).ok) return;
    setText(said, `${part.name} added${under === null ? '' : ` under ${named(under)}`}; it is the part in hand.`);
    name.focus();
  };
  addChild.addEventListener('click', () => add(doc().part));
  addSibling.addEventListener('click', () => add(doc().parts[doc().part]!.parent));

  remove.addEventListener('click', () => {
    const d = doc();
    const under = subtreeOf(d.parts, d.part).length - 1;
    setText(
      confirmText,
      `Remove “${named(d.part)}”${under ? ` and the ${under === 1 ? 'part' : `${under} parts`} under it` : ''}? `,
    );
    setFlag(confirm, 'hidden', false);
    confirmNo.focus();
  });
  const closeConfirm = () => {
    setFlag(confirm, 'hidden', true);
    remove.focus();
  };
  confirmNo.addEventListener('click', closeConfirm);
  confirm.addEventListener('keydown', (e) => e.key === 'Escape' && closeConfirm());
  confirmYes.addEventListener('click', () => {
    const d = doc();
    const gone = named(d.part);
    const next = withoutSubtree(d.parts, d.part, d.part);
    setFlag(confirm, 'hidden', true);
    if (!setParts(next.parts as Parts, next.part).ok) return;
    setText(said, `${gone} removed; ${next.parts.length} ${next.parts.length === 1 ? 'part' : 'parts'} left.`);
    (list.querySelector<HTMLElement>('[aria-pressed="true"]') ?? remove).focus();
  });

  // The name is taken when it is done (Enter, or the field left); one that is refused is said beside it.
  const takeName = () => {
    const d = doc();
    if (name.value === d.parts[d.part]!.name) return setFlag(nameError, 'hidden', true);
    const parts = d.parts.map((p, i) => (i === d.part ? { ...p, name: name.value } : p)) as Parts;
    const r = setParts(parts, d.part);
    setText(nameError, r.ok ? '' : r.errors.map((e) => e.message).join(' '));
    setFlag(nameError, 'hidden', r.ok);
    name.setAttribute('aria-invalid', String(!r.ok));
  };
  name.addEventListener('change', takeName);
  name.addEventListener('keydown', (e) => e.key === 'Enter' && takeName());

  parent.addEventListener('change', () => {
    const d = doc();
    const to = parent.value === '' ? null : Number(parent.value);
    const parts = d.parts.map((p, i) => (i === d.part ? { ...p, parent: to } : p)) as Parts;
    if (setParts(parts, d.part).ok)
      setText(
        said,
        `${named(d.part)} is now ${to === null ? 'a part of its own, in the world' : `under ${named(to)}`}.`,
      );
  });

  followParts(store, { list, name, parent, addChild, addSibling, remove, full, stack, aloneRow, lesson });
  return h(
    'section',
    { class: 'modeling-parts', 'aria-labelledby': 'parts-title' },
    h('h4', { id: 'parts-title' }, 'Parts of the scene'),
    list,
    stack,
    lesson,
    h(
      'div',
      { class: 'part-edit' },
      h('label', { class: 'part-field' }, 'Name ', name),
      nameError,
      h('label', { class: 'part-field' }, 'Parent ', parent),
      h(
        'div',
        { class: 'part-buttons', role: 'group', 'aria-label': 'Add or remove parts' },
        addChild,
        addSibling,
        remove,
      ),
      confirm,
      full,
      aloneRow,
    ),
    said,
  );
}
