/** Undo, redo and reset, as buttons of the bar and as keys (Ctrl+Z, Ctrl+Shift+Z or Ctrl+Y). */
import { effect } from '@preact/signals-core';
import type { Store } from '../../state/store';
import { h, setFlag } from '../dom';

export function createToolbar(store: Store): HTMLElement {
  // The words go on a narrow bar; the names stay.
  const undo = h(
    'button',
    { type: 'button', 'aria-label': 'Undo', 'aria-keyshortcuts': 'Control+Z', title: 'Undo (Ctrl+Z)' },
    '↶',
    h('span', { class: 'bar-word' }, ' Undo'),
  );
  const redo = h(
    'button',
    {
      type: 'button',
      'aria-label': 'Redo',
      'aria-keyshortcuts': 'Control+Shift+Z Control+Y',
      title: 'Redo (Ctrl+Shift+Z or Ctrl+Y)',
    },
    '↷',
    h('span', { class: 'bar-word' }, ' Redo'),
  );
  const reset = h(
    'button',
    { type: 'button', 'aria-label': 'Reset scene', title: 'Back to the default scene (undo brings your scene back)' },
    '⟲',
    h('span', { class: 'bar-word' }, ' Reset'),
  );
  undo.addEventListener('click', () => store.undo());
  redo.addEventListener('click', () => store.redo());
  reset.addEventListener('click', () => store.reset());
  effect(() => {
    const u = store.undoable.value;
    setFlag(undo, 'disabled', !u.undo);
    setFlag(redo, 'disabled', !u.redo);
  });
  window.addEventListener('keydown', (e) => {
    // (A key the editor of the shader took, its own undo, is not the page's.)
    if (!(e.ctrlKey || e.metaKey) || e.altKey || e.defaultPrevented) return;
    const k = e.key.toLowerCase();
    if (k !== 'z' && k !== 'y') return;
    e.preventDefault();
    // A field being typed in loses its uncommitted text: the undo is of the document.
    if (document.activeElement instanceof HTMLInputElement) document.activeElement.blur();
    if (k === 'y' || e.shiftKey) store.redo();
    else store.undo();
  });
  return h('div', { class: 'toolbar', role: 'toolbar', 'aria-label': 'History' }, undo, redo, reset);
}
