/**
 * The presenter keys, for a lecture hall: 1–6 show one view full size (the
 * same key again, or Escape, goes back), space plays or pauses the division
 * morph, v shows the views alone (no bar, no panel), p opens or closes the
 * panel, f toggles full screen, ? shows the list. Arrow keys step the tour
 * (src/ui/panel/tour.ts). Keys are ignored while typing in a field. A chunk
 * of its own, loaded right after the first frame: the first frame has no
 * use for them.
 */
import type { Signal } from '@preact/signals-core';
import { SPACES, type Space } from '../core/pipeline/spaces';
import { h, typedIn } from './dom';
import { toggleFullscreen } from './presenter';

export interface PresenterActions {
  playMorph(): void;
  togglePanel(): void;
}

/** `focus` is the view shown full size (null: the views of the display); src/ui/display.ts lays it out. */
export function createPresenterKeys(
  root: HTMLElement,
  focus: Signal<Space | null>,
  viewsOnly: Signal<boolean>,
  act: PresenterActions,
): { help: HTMLElement; toggleHelp(): void } {
  // The list itself comes when it is first shown (src/ui/presenterHelp.ts): the first frame has no use for its text.
  const help = h(
    'div',
    { class: 'help', role: 'dialog', 'aria-modal': 'false', 'aria-labelledby': 'help-title', hidden: true },
    h('h2', { id: 'help-title' }, 'Keys'),
  );
  let filled = false;
  const toggleHelp = () => {
    help.hidden = !help.hidden;
    if (!help.hidden && !filled) {
      filled = true;
      void import('./presenterHelp').then((m) => m.fillHelp(help));
    }
  };
  const focusView = (space: Space | null) => (focus.value = space);
  window.addEventListener('keydown', (e) => {
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    const t = typedIn(e);
    if (t.text || t.element?.tagName === 'BUTTON') return;
    if (/^[1-6]$/.test(e.key)) {
      const space = SPACES[Number(e.key) - 1]!;
      focusView(focus.peek() === space ? null : space);
    } else if (e.key === 'Escape' && (focus.peek() || !help.hidden || viewsOnly.peek())) {
      focusView(null);
      help.hidden = true;
      viewsOnly.value = false;
    } else if (e.key === ' ') {
      act.playMorph();
    } else if (e.key === 'v') {
      viewsOnly.value = !viewsOnly.peek();
    } else if (e.key === 'p') {
      act.togglePanel();
    } else if (e.key === 'f') {
      toggleFullscreen(root);
    } else if (e.key === '?') {
      toggleHelp();
    } else return;
    e.preventDefault();
  });
  return { help, toggleHelp };
}
