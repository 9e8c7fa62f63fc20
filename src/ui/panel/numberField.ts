/**
 * One parameter as a slider with a number field and its unit. The slider and
 * typing preview the change live; releasing the slider, Enter or leaving the
 * field commits it as one undo step; Escape goes back. A value that is not
 * valid shows why beside the field, and the last valid value stays.
 */
import { latestInTask, panelEffect } from '../../state/deferred';
import type { DocumentState } from '../../state/document';
import type { Store } from '../../state/store';
import { computed } from '@preact/signals-core';
import { h, setText, setValue } from '../dom';
import { formatNumber } from '../format';
import { parseNumber } from '../parse';

export interface FieldSpec {
  /** Unique id, also the stem of the elements' ids. */
  id: string;
  /** What a screen reader says, e.g. "n, distance to the near plane". */
  name: string;
  /** What is shown, in the handout's symbols, e.g. "n". */
  symbol: string;
  unit?: string;
  min: number;
  max: number;
  step: number;
  get(doc: DocumentState): number;
  patch(v: number): Record<string, unknown>;
}

/** `disposers`, when given, receives what stops the field following the store (for fields that are rebuilt). */
export function createNumberField(store: Store, spec: FieldSpec, disposers?: (() => void)[]): HTMLElement {
  const msgId = `${spec.id}-msg`;
  const slider = h('input', {
    type: 'range',
    min: spec.min,
    max: spec.max,
    step: spec.step,
    'aria-label': `${spec.name} (slider)`,
    'aria-describedby': msgId,
    class: 'param-slider',
  });
  const input = h('input', {
    type: 'text',
    inputmode: 'decimal',
    id: spec.id,
    'aria-label': spec.name,
    'aria-describedby': msgId,
    class: 'param-number',
    autocomplete: 'off',
    spellcheck: 'false',
  });
  const msg = h('span', { class: 'field-msg', id: msgId, role: 'status' });
  let editing = false;

  const show = (v: number) => {
    setValue(slider, String(Math.min(spec.max, Math.max(spec.min, v))));
    if (!editing) setValue(input, formatNumber(v, 6));
  };
  const fail = (message: string) => {
    setText(msg, `${message} It stays ${formatNumber(spec.get(store.doc.peek()), 6)}.`);
    input.setAttribute('aria-invalid', 'true');
  };
  const clear = () => {
    setText(msg, '');
    input.removeAttribute('aria-invalid');
  };
  /** Try a value as a preview; say why when it is refused. */
  const tryValue = (v: number): boolean => {
    const r = store.setState(spec.patch(v), { preview: true });
    if (r.ok) clear();
    else fail(r.errors.map((e) => e.message).join(' '));
    return r.ok;
  };

  // The panels follow an edit in the next frame: a key or a press that comes before it (an undo, then an arrow
  // key at once) moves the slider, and typing edits the field, from the store's value, not the one shown before.
  const fresh = () => show(spec.get(store.doc.peek()));
  slider.addEventListener('keydown', fresh);
  slider.addEventListener('pointerdown', fresh);
  input.addEventListener('focus', () => !editing && fresh());
  // A dragged slider sends an input per frame: the value is tried in a task after the frame's.
  const slide = latestInTask(() => tryValue(Number(slider.value)));
  slider.addEventListener('input', () => slide());
  slider.addEventListener('change', () => {
    slide.flush();
    store.commit();
  });
  input.addEventListener('input', () => {
    editing = true;
    const p = parseNumber(input.value);
    if (p.ok) tryValue(p.value);
    else fail(p.message);
  });
  const finish = () => {
    editing = false;
    store.commit();
    show(spec.get(store.doc.peek()));
  };
  input.addEventListener('change', finish);
  input.addEventListener('blur', finish);
  input.addEventListener('keydown', (e) => {
    if (e.key === 'Enter') {
      finish();
      input.select();
    } else if (e.key === 'Escape') {
      editing = false;
      store.cancel();
      clear();
      show(spec.get(store.doc.peek()));
    }
  });

  // Its own value only: an edit elsewhere does not touch this field.
  const value = computed(() => spec.get(store.doc.value));
  const stop = panelEffect(() => show(value.value));
  disposers?.push(stop);
  return h(
    'div',
    { class: 'param', 'data-field': spec.id },
    h('label', { for: spec.id, class: 'param-symbol' }, spec.symbol),
    slider,
    input,
    h('span', { class: 'param-unit', 'aria-hidden': 'true' }, spec.unit ?? ''),
    msg,
  );
}
