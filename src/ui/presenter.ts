/**
 * Presenter keys, for a lecture hall: 1–6 show one view full size (the same
 * key again, or Escape, goes back), space plays or pauses the division
 * morph, f toggles full screen, ? shows the list. Arrow keys step the tour
 * (src/ui/panel/tour.ts). Keys are ignored while typing in a field.
 */
import type { Signal } from '@preact/signals-core';
import { SPACES, type Space } from '../core/spaces';
import { h } from './dom';

const KEYS: [string, string][] = [
  ['1 – 6', 'show one view full size (object, world, view, clip, NDC, screen); again or Esc to go back'],
  ['Space', 'play or pause the perspective division'],
  ['← →', 'previous / next step of the guided tour'],
  ['f', 'full screen on or off'],
  ['Ctrl+Z, Ctrl+Shift+Z', 'undo, redo'],
  ['W E R', 'move, rotate, scale the model (world view focused)'],
  ['?', 'this list'],
];

/** `focus` is the view shown full size (null: the views of the display); src/ui/display.ts lays it out. */
export function createPresenterKeys(root: HTMLElement, focus: Signal<Space | null>, playMorph: () => void): HTMLElement {
  const help = h(
    'div',
    { class: 'help', role: 'dialog', 'aria-modal': 'false', 'aria-labelledby': 'help-title', hidden: true },
    h('h2', { id: 'help-title' }, 'Keys'),
    h('table', {}, ...KEYS.map(([k, what]) => h('tr', {}, h('th', {}, k), h('td', {}, what)))),
    h('p', { class: 'note' }, 'Press ? or Esc to close.'),
  );
  const focusView = (space: Space | null) => (focus.value = space);
  window.addEventListener('keydown', (e) => {
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    const t = e.target as HTMLElement | null;
    if (t && (t.tagName === 'INPUT' || t.tagName === 'SELECT' || t.tagName === 'TEXTAREA' || t.tagName === 'BUTTON' || t.isContentEditable)) return;
    if (/^[1-6]$/.test(e.key)) {
      const space = SPACES[Number(e.key) - 1]!;
      focusView(focus.peek() === space ? null : space);
    } else if (e.key === 'Escape' && (focus.peek() || !help.hidden)) {
      focusView(null);
      help.hidden = true;
    } else if (e.key === ' ') {
      playMorph();
    } else if (e.key === 'f') {
      if (document.fullscreenElement) void document.exitFullscreen().catch(() => {});
      else void root.requestFullscreen?.().catch(() => {});
    } else if (e.key === '?') {
      help.hidden = !help.hidden;
    } else return;
    e.preventDefault();
  });
  return help;
}
